"""The navigation chain's per-step arithmetic, compiled (:func:`afcs.jit.jit`).

One source for the formulas that run at the IMU rate or the covariance
rate: rotations, the Earth's and the l-frame's rates, the mechanisation
(eqs 55-59, 62-63), the error model's F (eqs 84, 89-101), the covariance
step and the Kalman update, an IMU triad's errors (eqs 112, 118-119) and
the errors of a solution against the truth. The documented API calls them:
:mod:`afcs.nav.rotations`, :mod:`afcs.nav.frames`, :mod:`afcs.nav.strapdown`,
:mod:`afcs.nav.errors`, :mod:`afcs.nav.ekf` and :mod:`afcs.nav.imu`, whose
docstrings give the conventions; this module is arithmetic on float64
arrays only. Inside, the IMU-rate path works on tuples (``_cross3``,
``_mechanise3``, ...): a small numpy array costs a heap allocation per
operation, a tuple none; the array functions wrap the same formulas.

The onboard chain of :class:`afcs.nav.onboard.Navigator` runs on one
packed state (:data:`PACKED_PARTS`, the ``PK_`` header): :func:`onboard_batch`
runs the intervals queued since the last call, with the fixes of a receiver
without latency drawn and taken inside (:func:`onboard_fix_drawn`; the
receiver's own :meth:`~afcs.nav.gnss.GnssReceiver.measure` forms its fixes by
the same :func:`fix_drawn`), :func:`onboard_fix` a delayed fix and
:func:`onboard_log_packed` the diagnostics. For a law flying on the solution,
:func:`onboard_read` runs the queue and :func:`solution_measures` in one
call, and :func:`onboard_step_read` a step and the read.

A solution is an 11-array ``x = (lat, lon, h, ve, vn, vu, qw, qx, qy, qz, t)``
(rad, rad, m, ENU m/s, ``q_b^l`` scalar first, s), updated in place, as the
INS's increments of the previous interval ``prev = (dtheta, dv)`` (6).
"""

from __future__ import annotations

import math

import numpy as np

from ..earth import E2, OMEGA_E, radii_from_sin2, somigliana
from ..jit import jit
from ..linalg import cholesky, solve_lower, solve_upper_t

_gamma = jit(somigliana)
_radii_s2 = jit(radii_from_sin2)


# -- the Earth

@jit
def radii(lat):
    """``(M, N)``, m."""
    s = math.sin(lat)
    return _radii_s2(s * s)


@jit
def gravity(lat, h):
    """Normal gravity, m/s^2."""
    s, c = math.sin(lat), math.cos(lat)
    return _gamma(s * s, c * c, h)


@jit
def earth_rate(lat):
    """``omega_ie^l``, rad/s."""
    return np.array(_frame_rates(lat, 0.0, 0.0, 0.0)[0])


@jit
def transport_rate(lat, h, ve, vn):
    """``omega_el^l`` for the velocity (ve, vn), rad/s."""
    return np.array(_frame_rates(lat, h, ve, vn)[1])


@jit
def frame_rates_columns(lat, h, v):
    """``omega_ie^l`` and ``omega_el^l`` (k x 3 each) along k states: `lat`, `h` (k,), `v` (k x 3)."""
    k = lat.shape[0]
    w_ie, w_el = np.empty((k, 3)), np.empty((k, 3))
    for i in range(k):
        w_ie[i] = earth_rate(lat[i])
        w_el[i] = transport_rate(lat[i], h[i], v[i, 0], v[i, 1])
    return w_ie, w_el


# -- 3-vectors, matrices and quaternions as tuples: the IMU-rate path allocates no array per operation

@jit
def _add3(a, b):
    return a[0] + b[0], a[1] + b[1], a[2] + b[2]


@jit
def _cross3(a, b):
    """:func:`cross` on tuples."""
    return a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]


@jit
def _dcm9(w, x, y, z):
    """:func:`dcm_from_quat` as a row-major 9-tuple."""
    return (1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))


@jit
def _mul3(r, v):
    """``R v`` for a row-major 9-tuple R."""
    return (r[0] * v[0] + r[1] * v[1] + r[2] * v[2], r[3] * v[0] + r[4] * v[1] + r[5] * v[2],
            r[6] * v[0] + r[7] * v[1] + r[8] * v[2])


@jit
def _tmul3(r, v):
    """``R^T v`` for a row-major 9-tuple R."""
    return (r[0] * v[0] + r[3] * v[1] + r[6] * v[2], r[1] * v[0] + r[4] * v[1] + r[7] * v[2],
            r[2] * v[0] + r[5] * v[1] + r[8] * v[2])


@jit
def _skew9(v):
    """:func:`skew` as a row-major 9-tuple."""
    return 0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0


@jit
def _qmul4(p, q):
    """:func:`qmul` on tuples."""
    return (p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
            p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
            p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
            p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0])


@jit
def _quat_rv(a):
    """:func:`quat_from_rotvec` on a tuple."""
    n = math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2])
    if n < 1e-8:
        w, s = 1.0 - n * n / 8.0, 0.5 - n * n / 48.0
    else:
        w, s = math.cos(0.5 * n), math.sin(0.5 * n) / n
    return w, s * a[0], s * a[1], s * a[2]


@jit
def _frame_rates(lat, h, ve, vn):
    """``(omega_ie^l, omega_el^l)`` as tuples, rad/s (:func:`earth_rate`, :func:`transport_rate`)."""
    m, n = radii(lat)
    return ((0.0, OMEGA_E * math.cos(lat), OMEGA_E * math.sin(lat)),
            (-vn / (m + h), ve / (n + h), ve * math.tan(lat) / (n + h)))


# -- rotations

@jit
def cross(a, b):
    """``a x b``."""
    return np.array(_cross3((a[0], a[1], a[2]), (b[0], b[1], b[2])))


@jit
def skew(v):
    """``skew(v) @ b == cross(v, b)``."""
    return np.array(_skew9((v[0], v[1], v[2]))).reshape((3, 3))


@jit
def qmul(p, q):
    """Hamilton product ``p q``."""
    return np.array(_qmul4((p[0], p[1], p[2], p[3]), (q[0], q[1], q[2], q[3])))


@jit
def qmul_rows(p, q):
    """:func:`qmul` of k pairs, rows of `p` and `q` (k x 4)."""
    out = np.empty((p.shape[0], 4))
    for i in range(p.shape[0]):
        out[i] = qmul(p[i], q[i])
    return out


@jit
def quat_from_rotvec_rows(a):
    """:func:`quat_from_rotvec` of k rotation vectors, rows of `a` (k x 3)."""
    out = np.empty((a.shape[0], 4))
    for i in range(a.shape[0]):
        out[i] = quat_from_rotvec(a[i])
    return out


@jit
def quat_from_rotvec(a):
    """``(cos a/2, sin(a/2)/a alpha)``; below 1e-8 rad its series to a^4, exact to double precision."""
    return np.array(_quat_rv((a[0], a[1], a[2])))


@jit
def dcm_from_quat(q):
    """The rotation matrix of a unit quaternion."""
    return np.array(_dcm9(q[0], q[1], q[2], q[3])).reshape((3, 3))


@jit
def rotate(q, v):
    """``R(q) v``."""
    return dcm_from_quat(q) @ v


@jit
def dcm_from_euler(roll, pitch, yaw):
    """``R_b^l`` (body FRD to ENU) of the aerospace Euler angles: the NED rotation, rows swapped to ENU."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    r = np.empty((3, 3))
    # row east (NED's second), row north (its first), row up (minus its third)
    r[0, 0], r[0, 1], r[0, 2] = cp * sy, sr * sp * sy + cr * cy, cr * sp * sy - sr * cy
    r[1, 0], r[1, 1], r[1, 2] = cp * cy, sr * sp * cy - cr * sy, cr * sp * cy + sr * sy
    r[2, 0], r[2, 1], r[2, 2] = sp, 0.0 - sr * cp, 0.0 - cr * cp      # 0.0 - x: no negative zero
    return r


@jit
def euler_from_dcm(r):
    """Roll, pitch, yaw (rad) of ``R_b^l``; yaw in -pi..pi from north."""
    # NED rows: north is r[1], east r[0], down -r[2]
    s = min(1.0, max(-1.0, -r[2, 0]))
    return math.atan2(-r[2, 1], -r[2, 2]), -math.asin(s), math.atan2(r[0, 0], r[1, 0])


@jit
def quat_from_dcm(r):
    """The unit quaternion (w >= 0) of a rotation matrix (Shepperd's method, stable for any rotation)."""
    tr = r[0, 0] + r[1, 1] + r[2, 2]
    k, best = 0, tr
    for i in range(3):
        if r[i, i] > best:
            k, best = i + 1, r[i, i]
    q = np.zeros(4)
    if k == 0:
        w = 0.5 * math.sqrt(1.0 + tr)
        q[0] = w
        q[1], q[2], q[3] = (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w)
    else:
        i, j, m = k - 1, k % 3, (k + 1) % 3
        s = 0.5 * math.sqrt(1.0 + 2.0 * r[i, i] - tr)
        q[1 + i] = s
        q[0] = (r[m, j] - r[j, m]) / (4 * s)
        q[1 + j] = (r[j, i] + r[i, j]) / (4 * s)
        q[1 + m] = (r[m, i] + r[i, m]) / (4 * s)
    if q[0] < 0.0:
        q = -q
    return q


@jit
def misalignment(r_est, r_true):
    """epsilon^l of a computed attitude, ``R~ = (I + E) R`` (eq 85), rad."""
    def e(i, j):            # (R~ R^T)[i, j]
        return r_est[i, 0] * r_true[j, 0] + r_est[i, 1] * r_true[j, 1] + r_est[i, 2] * r_true[j, 2]

    return 0.5 * np.array([e(2, 1) - e(1, 2), e(0, 2) - e(2, 0), e(1, 0) - e(0, 1)])


# -- the mechanisation

@jit
def _compensate3(dth, dv, prev, has_prev):
    """:func:`compensate` on tuples (`prev` an array)."""
    c = _cross3(dth, dv)
    dvc = (dv[0] + 0.5 * c[0], dv[1] + 0.5 * c[1], dv[2] + 0.5 * c[2])
    if not has_prev:
        return dth, dvc
    pth, pdv = (prev[0], prev[1], prev[2]), (prev[3], prev[4], prev[5])
    c = _cross3(pth, dth)
    alpha = (dth[0] + c[0] / 12.0, dth[1] + c[1] / 12.0, dth[2] + c[2] / 12.0)
    a, b = _cross3(pth, dv), _cross3(pdv, dth)
    return alpha, (dvc[0] + (a[0] + b[0]) / 12.0, dvc[1] + (a[1] + b[1]) / 12.0, dvc[2] + (a[2] + b[2]) / 12.0)


@jit
def compensate(dth, dv, prev, has_prev):
    """The interval's rotation vector (two-sample coning) and its velocity increment in its start axes
    (rotation and sculling), from the raw sums; `prev` the previous interval's ``(dtheta, dv)``."""
    alpha, dvc = _compensate3((dth[0], dth[1], dth[2]), (dv[0], dv[1], dv[2]), prev, has_prev)
    return np.array(alpha), np.array(dvc)


@jit
def _mechanise3(x, alpha, dvc, dt, hold, hold_h, hold_vu):
    """:func:`mechanise` with the increments as tuples."""
    lat, lon, h = x[0], x[1], x[2]
    v = (x[3], x[4], x[5])
    q = (x[6], x[7], x[8], x[9])
    w_ie, w_el = _frame_rates(lat, h, v[0], v[1])
    zeta = ((w_ie[0] + w_el[0]) * dt, (w_ie[1] + w_el[1]) * dt, (w_ie[2] + w_el[2]) * dt)
    rf = _mul3(_dcm9(q[0], q[1], q[2], q[3]), dvc)
    # the specific force's increment in the l-frame, the frame's half-step rotation taken out
    c = _cross3(zeta, rf)
    df = (rf[0] - 0.5 * c[0], rf[1] - 0.5 * c[1], rf[2] - 0.5 * c[2])
    c = _cross3((2.0 * w_ie[0] + w_el[0], 2.0 * w_ie[1] + w_el[1], 2.0 * w_ie[2] + w_el[2]), v)
    v1 = (v[0] + df[0] - c[0] * dt, v[1] + df[1] - c[1] * dt, v[2] + df[2] - c[2] * dt - gravity(lat, h) * dt)
    if hold:
        v1 = (v1[0], v1[1], hold_vu)
    vm = (0.5 * (v[0] + v1[0]), 0.5 * (v[1] + v1[1]), 0.5 * (v[2] + v1[2]))
    m, _ = radii(lat)
    lat_m = lat + 0.5 * vm[1] / (m + h) * dt
    h_m = h + 0.5 * vm[2] * dt
    m, n = radii(lat_m)
    x[0] = lat + vm[1] / (m + h_m) * dt
    x[1] = lon + vm[0] / ((n + h_m) * math.cos(lat_m)) * dt
    x[2] = hold_h if hold else h + vm[2] * dt
    x[3], x[4], x[5] = v1
    # the l-frame's rotation at mid-step, then the body's increment
    w_ie, w_el = _frame_rates(lat_m, h_m, vm[0], vm[1])
    w = _add3(w_ie, w_el)
    q1 = _qmul4(_qmul4(_quat_rv((-w[0] * dt, -w[1] * dt, -w[2] * dt)), q), _quat_rv(alpha))
    nq = math.sqrt(q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2] + q1[3] * q1[3])
    x[6], x[7], x[8], x[9] = q1[0] / nq, q1[1] / nq, q1[2] / nq, q1[3] / nq


@jit
def mechanise(x, alpha, dvc, dt, hold, hold_h, hold_vu):
    """One step of eqs 55-59 and 63 on compensated increments, in place on `x`.

    With `hold` the height is held at `hold_h` and the vertical velocity at `hold_vu`.
    """
    _mechanise3(x, (alpha[0], alpha[1], alpha[2]), (dvc[0], dvc[1], dvc[2]), dt, hold, hold_h, hold_vu)


@jit
def _strapdown3(x, prev, has_prev, dth, dv, dt, coning, hold, hold_h):
    """:func:`strapdown_step` with the increments as tuples."""
    alpha, dvc = _compensate3(dth, dv, prev, has_prev and coning)
    _mechanise3(x, alpha, dvc, dt, hold, hold_h, 0.0)
    x[10] += dt
    prev[0], prev[1], prev[2] = dth
    prev[3], prev[4], prev[5] = dv


@jit
def strapdown_step(x, prev, has_prev, dth, dv, dt, coning, hold, hold_h):
    """Compensate the raw increments, mechanise, keep them as the next step's `prev` (in place)."""
    _strapdown3(x, prev, has_prev, (dth[0], dth[1], dth[2]), (dv[0], dv[1], dv[2]), dt, coning, hold, hold_h)


@jit
def mechanise_columns(xs, alphas, dvcs, dt, hold, hold_h, hold_vu):
    """:func:`mechanise` on k solutions, rows of `xs` (k x 11), in place; `hold_h`, `hold_vu` per row."""
    for i in range(xs.shape[0]):
        mechanise(xs[i], alphas[i], dvcs[i], dt, hold, hold_h[i], hold_vu[i])


@jit
def compensate_columns(dths, dvs, prevs, has_prev):
    """:func:`compensate` on k rows (k x 3, previous k x 6)."""
    k = dths.shape[0]
    alphas, dvcs = np.empty((k, 3)), np.empty((k, 3))
    for i in range(k):
        alphas[i], dvcs[i] = compensate(dths[i], dvs[i], prevs[i], has_prev)
    return alphas, dvcs


# -- the error model (eqs 84, 89-101): derived in afcs.nav.errors' docstring

@jit
def radii_slopes(lat):
    """``dM/dlat`` and ``dN/dlat`` of WGS84, m/rad."""
    m, n = radii(lat)
    s = math.sin(lat)
    sc = s * math.cos(lat)
    w2 = 1.0 - E2 * s * s
    return 3.0 * m * E2 * sc / w2, n * E2 * sc / w2


@jit
def rate_partials(lat, h, ve, vn):
    """Partial derivatives of omega_ie^l and omega_el^l by (lat, lon, h), and of omega_el^l by v: three
    3 x 3 matrices as row-major 9-tuples."""
    m, n = radii(lat)
    dm, dn = radii_slopes(lat)
    c, s, t = math.cos(lat), math.sin(lat), math.tan(lat)
    die_dr = (0.0, 0.0, 0.0, -OMEGA_E * s, 0.0, 0.0, OMEGA_E * c, 0.0, 0.0)
    # omega_el = (-vn/(M+h), ve/(N+h), ve tan/(N+h)), the radii's change with latitude included (the
    # chapter holds them constant, eq 90: a 0.3 % difference in the latitude terms)
    del_dr = (vn * dm / (m + h) ** 2, 0.0, vn / (m + h) ** 2,
              -ve * dn / (n + h) ** 2, 0.0, -ve / (n + h) ** 2,
              ve / ((n + h) * c * c) - ve * t * dn / (n + h) ** 2, 0.0, -ve * t / (n + h) ** 2)
    del_dv = (0.0, -1.0 / (m + h), 0.0, 1.0 / (n + h), 0.0, 0.0, t / (n + h), 0.0, 0.0)
    return die_dr, del_dr, del_dv


@jit
def _mm9(a, b):
    """``a @ b`` of row-major 9-tuples."""
    return (a[0] * b[0] + a[1] * b[3] + a[2] * b[6], a[0] * b[1] + a[1] * b[4] + a[2] * b[7],
            a[0] * b[2] + a[1] * b[5] + a[2] * b[8], a[3] * b[0] + a[4] * b[3] + a[5] * b[6],
            a[3] * b[1] + a[4] * b[4] + a[5] * b[7], a[3] * b[2] + a[4] * b[5] + a[5] * b[8],
            a[6] * b[0] + a[7] * b[3] + a[8] * b[6], a[6] * b[1] + a[7] * b[4] + a[8] * b[7],
            a[6] * b[2] + a[7] * b[5] + a[8] * b[8])


@jit
def error_dynamics(lat, h, v, f_l, r_bl, gyro_tau, accel_tau):
    """The 15 x 15 F of eq (101); `gyro_tau`, `accel_tau` (3,) correlation times, s (inf: constants)."""
    m, n = radii(lat)
    c, t = math.cos(lat), math.tan(lat)
    ve, vn = v[0], v[1]
    w_ie, w_el = _frame_rates(lat, h, ve, vn)
    dm, dn = radii_slopes(lat)
    die_dr, del_dr, del_dv = rate_partials(lat, h, ve, vn)
    F = np.zeros((15, 15))
    # -- position (eq 91): lat' = vn/(M+h), lon' = ve/((N+h) cos lat), h' = vu
    F[0, 4], F[1, 3], F[2, 5] = 1.0 / (m + h), 1.0 / ((n + h) * c), 1.0
    F[0, 0], F[0, 2] = -vn * dm / (m + h) ** 2, -vn / (m + h) ** 2
    F[1, 0] = ve * t / ((n + h) * c) - ve * dn / ((n + h) ** 2 * c)
    F[1, 2] = -ve / ((n + h) ** 2 * c)
    # -- velocity (eq 84)
    sv = _skew9((v[0], v[1], v[2]))
    sf = _skew9((f_l[0], f_l[1], f_l[2]))
    sw = _skew9((2.0 * w_ie[0] + w_el[0], 2.0 * w_ie[1] + w_el[1], 2.0 * w_ie[2] + w_el[2]))
    svd = _mm9(sv, del_dv)
    svr = _mm9(sv, (2.0 * die_dr[0] + del_dr[0], 2.0 * die_dr[1] + del_dr[1], 2.0 * die_dr[2] + del_dr[2],
                    2.0 * die_dr[3] + del_dr[3], 2.0 * die_dr[4] + del_dr[4], 2.0 * die_dr[5] + del_dr[5],
                    2.0 * die_dr[6] + del_dr[6], 2.0 * die_dr[7] + del_dr[7], 2.0 * die_dr[8] + del_dr[8]))
    sl_ = _skew9(_add3(w_ie, w_el))
    for i in range(3):
        for j in range(3):
            k = 3 * i + j
            F[3 + i, 6 + j] = -sf[k]
            F[3 + i, 3 + j] = -sw[k] + svd[k]
            F[3 + i, j] = svr[k]
            # -- misalignment
            F[6 + i, 6 + j] = -sl_[k]
            F[6 + i, j] = -(die_dr[k] + del_dr[k])
            F[6 + i, 3 + j] = -del_dv[k]
            F[3 + i, 12 + j] = r_bl[i, j]
            F[6 + i, 9 + j] = r_bl[i, j]
    # normal gravity's gradients (eq 96's free-air term, about 2 g / R, and the latitude term), from
    # Somigliana's formula itself: gravity is (0, 0, -gamma)
    dl, dh = 1e-6, 1.0
    F[5, 0] -= (gravity(lat + dl, h) - gravity(lat - dl, h)) / (2.0 * dl)
    F[5, 2] -= (gravity(lat, h + dh) - gravity(lat, h - dh)) / (2.0 * dh)
    # -- sensor errors (eqs 99-100)
    for i in range(3):
        F[9 + i, 9 + i] = -1.0 / gyro_tau[i]
        F[12 + i, 12 + i] = -1.0 / accel_tau[i]
    return F

@jit
def _ekf_predict3(x, prev, has_prev, coning, hold, hold_h, gb, ab, acc, hist, ring, dth, dv, dt):
    """:func:`ekf_predict` with the increments as tuples."""
    th = (dth[0] - gb[0] * dt, dth[1] - gb[1] * dt, dth[2] - gb[2] * dt)
    dvb = (dv[0] - ab[0] * dt, dv[1] - ab[1] * dt, dv[2] - ab[2] * dt)
    r = _mul3(_dcm9(x[6], x[7], x[8], x[9]), dvb)
    acc[1] += r[0]
    acc[2] += r[1]
    acc[3] += r[2]
    acc[0] += dt
    _strapdown3(x, prev, has_prev, th, dvb, dt, coning, hold, hold_h)
    i = ring[0] % hist.shape[0]
    hist[i, 0] = x[10]
    for j in range(6):
        hist[i, 1 + j] = x[j]
    ring[0] += 1


@jit
def ekf_predict(x, prev, has_prev, coning, hold, hold_h, gb, ab, acc, hist, ring, dth, dv, dt):
    """One IMU interval of the filter, in place: its bias estimates out of the increments, the specific
    force in the l-frame summed for the covariance step (``acc = (T, dv_l)``), the INS stepped, and its
    time, position and velocity written to the ring buffer `hist` (rows of 7; ``ring[0]`` rows so far)."""
    _ekf_predict3(x, prev, has_prev, coning, hold, hold_h, gb, ab, acc, hist, ring, (dth[0], dth[1], dth[2]),
                  (dv[0], dv[1], dv[2]), dt)


@jit
def _add_row_products(a, b, rows, inner, cols, out):
    """``out[:rows, :cols] += a[:rows, :inner] @ b[:inner, :cols]``, in place, row by row (row i gathers rows k
    of `b`, an order the compiler can vectorise), skipping the zeros of `a`."""
    for i in range(rows):
        for k in range(inner):
            c = a[i, k]
            if c != 0.0:
                for j in range(cols):
                    out[i, j] += c * b[k, j]


@jit
def transition(x, acc, hold, taus):
    """``Phi = I + F T + (F T)^2 / 2`` over the summed interval ``T = acc[0]`` (the mean l-frame force)."""
    T = acc[0]
    F = error_dynamics(x[0], x[2], x[3:6], acc[1:4] / T, dcm_from_quat(x[6:10]), taus[0:3], taus[3:6])
    if hold:
        F[2, :] = 0.0
        F[5, :] = 0.0
    FT = F
    FT *= T
    # Phi = I + F T + (F T)^2 / 2, the square on F's structure: its sensor-error rows (9-14) are diagonal,
    # and most of its other entries are zero
    phi = np.zeros((15, 15))
    _add_row_products(FT, FT, 9, 9, 15, phi)
    for i in range(9):
        for j in range(9, 15):
            phi[i, j] += FT[i, j] * FT[j, j]
    for i in range(9, 15):
        phi[i, i] = FT[i, i] * FT[i, i]
    for i in range(15):
        for j in range(15):
            phi[i, j] = 0.5 * phi[i, j] + FT[i, j]
        phi[i, i] += 1.0
    return phi


@jit
def propagated(P, phi, qd):
    """``P = Phi P Phi^T + (Phi Qd Phi^T + Qd) / 2`` for ``Qd = diag(qd)``, in place, on the 15-state
    error model's structure: the sensor-error rows of Phi (9-14) are diagonal (the errors' own
    Gauss-Markov decay; F has nothing else there), which halves the products, and P stays symmetric.

    The trapezoid's ``Phi Qd Phi^T / 2`` is folded into the product, ``Phi (P + Qd / 2) Phi^T + Qd / 2``,
    and the products run along rows (an order the compiler can vectorise)."""
    for i in range(15):
        P[i, i] += 0.5 * qd[i]
    M = np.zeros((9, 15))                   # rows 0-8 of Phi (P + Qd / 2)
    _add_row_products(phi, P, 9, 15, 15, M)
    pt = np.empty((15, 9))                  # rows 0-8 of Phi, transposed
    for k in range(15):
        for j in range(9):
            pt[k, j] = phi[j, k]
    top = np.zeros((9, 9))                  # M Phi[0:9]^T
    _add_row_products(M, pt, 9, 15, 9, top)
    for i in range(9, 15):
        for j in range(i, 15):
            P[i, j] = phi[i, i] * P[i, j] * phi[j, j]
            P[j, i] = P[i, j]
    for i in range(9):
        for j in range(9, 15):
            P[i, j] = M[i, j] * phi[j, j]
            P[j, i] = P[i, j]
        for j in range(i, 9):
            P[i, j] = top[i, j]
            P[j, i] = top[i, j]
    for i in range(15):
        P[i, i] += 0.5 * qd[i]


@jit
def ekf_propagate(P, x, acc, hold, taus, qc):
    """``P = Phi P Phi^T + (Phi Qd Phi^T + Qd) / 2`` with ``Qd = diag(qc) T`` (eqs 142, 150); resets `acc`."""
    T = acc[0]
    propagated(P, transition(x, acc, hold, taus), qc * T)
    acc[:] = 0.0


@jit
def kalman(P, z, H, R):
    """The update of P by innovation `z` (``z = H x + noise``, Joseph form): ``(K z, NIS)``; P in place."""
    HP = H @ P
    S = HP @ H.T + R
    K = np.linalg.solve(S, HP).T
    nis = z @ np.linalg.solve(S, z)
    ikh = np.eye(P.shape[0]) - K @ H
    P[:, :] = ikh @ P @ ikh.T + K @ R @ K.T
    return K @ z, nis


@jit
def kalman_fix(P, z, R):
    """:func:`kalman` for ``H = [I 0]`` (an update on the first ``len(z)`` states, a GNSS fix's position
    and velocity): S by its Cholesky factor, the Joseph form on H's structure. P in place, symmetric;
    ``(K z, NIS)``. A singular S goes to :func:`kalman`."""
    m, n = len(z), P.shape[0]
    S = P[:m, :m] + R
    L = cholesky(S)
    if L.shape[0] == 0:
        H = np.zeros((m, n))
        for i in range(m):
            H[i, i] = 1.0
        return kalman(P, z, H, R)
    # K^T = S^-1 H P (m x n) and S^-1 z, by the two triangular solves
    B = np.empty((m, n + 1))
    B[:, :n] = P[:m, :]
    B[:, n] = z
    for c in range(n + 1):
        solve_lower(L, B[:, c])
        solve_upper_t(L, B[:, c])
    nis = 0.0
    for i in range(m):
        nis += z[i] * B[i, n]
    dx = np.zeros(n)
    for i in range(n):
        a = 0.0
        for k in range(m):
            a += B[k, i] * z[k]
        dx[i] = a
    # (I - K H) P (I - K H)^T + K R K^T, K[i, k] = B[k, i]
    A = P.copy()
    for i in range(n):
        for j in range(n):
            a = 0.0
            for k in range(m):
                a += B[k, i] * P[k, j]
            A[i, j] -= a
    KR = np.zeros((n, m))
    for i in range(n):
        for b in range(m):
            a = 0.0
            for k in range(m):
                a += B[k, i] * R[k, b]
            KR[i, b] = a
    for i in range(n):
        for j in range(i, n):
            a = A[i, j]
            for k in range(m):
                a -= A[i, k] * B[k, j] - KR[i, k] * B[k, j]
            P[i, j] = a
            P[j, i] = a
    return dx, nis


@jit
def feedback(x, dx, hold):
    """Take the estimated errors (15) out of the solution, in place: closed-loop error feedback."""
    x[0] -= dx[0]
    x[1] -= dx[1]
    if not hold:
        x[2] -= dx[2]
    x[3:6] -= dx[3:6]
    # R~ = (I + E) R: the true attitude is exp(-E) R~
    q = qmul(quat_from_rotvec(-dx[6:9]), x[6:10])
    x[6:10] = q / math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])


@jit
def lon_difference(a, b):
    """``a - b`` of two longitudes (rad), wrapped to -pi..pi."""
    d = a - b
    return d - 2.0 * math.pi * round(d / (2.0 * math.pi))


@jit
def nav_errors(x, truth, gb_est, ab_est, gb, ab):
    """The 15 error states of solution `x` against `truth` (both 11-arrays); bias errors true less estimated."""
    e = np.zeros(15)
    e[0] = x[0] - truth[0]
    e[1] = lon_difference(x[1], truth[1])
    e[2] = x[2] - truth[2]
    e[3:6] = x[3:6] - truth[3:6]
    e[6:9] = misalignment(dcm_from_quat(x[6:10]), dcm_from_quat(truth[6:10]))
    e[9:12] = gb - gb_est
    e[12:15] = ab - ab_est
    return e


@jit
def nees(e, P):
    """``e^T P^-1 e``: by the Cholesky factor of P (a covariance), a solve where P is not positive definite."""
    L = cholesky(P)
    if L.shape[0] == 0:
        return e @ np.linalg.solve(P, e)
    # e^T P^-1 e = |y|^2 with L y = e
    y = e.copy()
    solve_lower(L, y)
    return y @ y


@jit
def _triad3(mat, bias, state, p, z, k, x):
    """:func:`triad_increment` on a tuple `x`, its draws from ``z[k]`` on; a tuple."""
    dt = p[0]
    mx = _mul3((mat[0, 0], mat[0, 1], mat[0, 2], mat[1, 0], mat[1, 1], mat[1, 2], mat[2, 0], mat[2, 1], mat[2, 2]),
               x)
    rate = (mx[0] + bias[0] + state[0] + state[3], mx[1] + bias[1] + state[1] + state[4],
            mx[2] + bias[2] + state[2] + state[5])
    if p[2] > 0.0:
        for i in range(3):
            state[i] = p[1] * state[i] + p[2] * z[k + i]
        k += 3
    if p[3] > 0.0:
        for i in range(3):
            state[3 + i] = state[3 + i] + p[3] * z[k + i]
        k += 3
    inc = (rate[0] * dt, rate[1] * dt, rate[2] * dt)
    if p[4] > 0.0:
        inc = (inc[0] + p[4] * z[k], inc[1] + p[4] * z[k + 1], inc[2] + p[4] * z[k + 2])
    if p[5] > 0.0:
        qn = p[5] * dt
        inc = (inc[0] + state[6], inc[1] + state[7], inc[2] + state[8])
        out = (np.rint(inc[0] / qn) * qn, np.rint(inc[1] / qn) * qn, np.rint(inc[2] / qn) * qn)
        state[6], state[7], state[8] = inc[0] - out[0], inc[1] - out[1], inc[2] - out[2]
        inc = out
    return inc


@jit
def triad_increment(mat, bias, state, p, z, x):
    """One triad's measured increment over an interval for the true mean rate `x` (eqs 112, 118-119).

    `state` is ``(gm, walk, residual)`` (9, in place), `p` ``(dt, phi, gm_drive, walk_drive, noise, lsb)``
    (the Gauss-Markov factor and the standard deviations of its, the walk's and the white noise's
    increments), `z` the interval's standard normal draws in that order, for the terms present.
    """
    return np.array(_triad3(mat, bias, state, p, z, 0, (x[0], x[1], x[2])))


@jit
def _lever3(f, w, w_prev, has_prev, lever, dt):
    """:func:`lever_force` on tuples `f`, `w` (`w_prev`, `lever` arrays)."""
    r = (lever[0], lever[1], lever[2])
    if has_prev:
        wdot = ((w[0] - w_prev[0]) / dt, (w[1] - w_prev[1]) / dt, (w[2] - w_prev[2]) / dt)
    else:
        wdot = (0.0, 0.0, 0.0)
    a, b = _cross3(wdot, r), _cross3(w, _cross3(w, r))
    return f[0] + a[0] + b[0], f[1] + a[1] + b[1], f[2] + a[2] + b[2]


@jit
def lever_force(f, w, w_prev, has_prev, lever, dt):
    """The specific force at a lever arm from the centre of mass: ``f + omega' x r + omega x (omega x r)``."""
    return np.array(_lever3((f[0], f[1], f[2]), (w[0], w[1], w[2]), w_prev, has_prev, lever, dt))


@jit
def imu_increments(mats, biases, states, ps, ndraw_g, z, w, f, out):
    """Both triads' increments into `out` (angle then velocity, 6) for the true mean rate `w` and force `f`:
    row 0 of `mats`, `biases`, `states`, `ps` the gyros', row 1 the accelerometers'; the gyros take the
    first `ndraw_g` draws of `z`."""
    g = _triad3(mats[0], biases[0], states[0], ps[0], z, 0, (w[0], w[1], w[2]))
    a = _triad3(mats[1], biases[1], states[1], ps[1], z, ndraw_g, (f[0], f[1], f[2]))
    out[0], out[1], out[2], out[3], out[4], out[5] = g[0], g[1], g[2], a[0], a[1], a[2]


# -- the onboard chain in one call

@jit
def compensated(x, inc, gb, ab, dt, out):
    """The rate gyros and accelerometers as a flight control computer uses them, into `out` (6): the last
    increments `inc` over their interval, less the estimated biases, the rates less the l-frame's rotation
    (the Earth and transport rates in body axes)."""
    w_ie, w_el = _frame_rates(x[0], x[2], x[3], x[4])
    r = _tmul3(_dcm9(x[6], x[7], x[8], x[9]), _add3(w_ie, w_el))
    for i in range(3):
        out[i] = inc[i] / dt - gb[i] - r[i]
        out[3 + i] = inc[3 + i] / dt - ab[i]


@jit
def interval_mean(wf, first):
    """The interval's mean rate and force (6) from the truth at its end (row 0 of `wf`) and start (row 1),
    the end weighted by row 2 (:func:`afcs.nav.onboard.sample_weights`), but on the first interval the
    force at its end only. The specific force JSBSim reports at the initial condition is the IC's
    evaluation (engines before their first update: 0.25 m/s^2 off on the B747RECOVER's trim), not the
    force of the first step, and its half would put 3 mm/s into the velocity."""
    w, f = _interval_mean6(wf, first)
    return np.array([w[0], w[1], w[2], f[0], f[1], f[2]])


@jit
def _interval_mean6(wf, first):
    """:func:`interval_mean` as two tuples, rate and force."""
    e, s, c = wf[0], wf[1], wf[2]
    w = (s[0] + c[0] * (e[0] - s[0]), s[1] + c[1] * (e[1] - s[1]), s[2] + c[2] * (e[2] - s[2]))
    if first:
        return w, (e[3], e[4], e[5])
    return w, (s[3] + c[3] * (e[3] - s[3]), s[4] + c[4] * (e[4] - s[4]), s[5] + c[5] * (e[5] - s[5]))


@jit
def onboard_step(mats, biases, states, ps, ndraw_g, z, lever, wf, first, x, prev, flags, hold_h, gb, ab, acc,
                 hist, ring, P, taus, qc, cov_dt, dt, inc, out, sensors=True):
    """One IMU interval of the onboard chain (:class:`afcs.nav.onboard.Navigator` on a LooseEKF), in place.

    `wf` holds the truth's rate and force at the interval's end (row 0) and start (row 1), averaged by
    :func:`interval_mean` with the end's weights (row 2). The lever arm (``lever = (r, omega_prev,
    has_lever, has_prev)``) moves the force to the IMU; the IMU samples its increments (`inc`, 6); the
    filter predicts, and propagates its covariance when `cov_dt` has run; `out` receives
    :func:`compensated` (with `sensors`: an interval whose sensors no one reads leaves it).
    ``flags = (has_prev, coning, hold)`` of the INS.
    """
    w, f = _interval_mean6(wf, first)
    if lever[6] != 0.0:
        f = _lever3(f, w, lever[3:6], lever[7] != 0.0, lever[0:3], ps[0, 0])
        lever[3], lever[4], lever[5] = w
        lever[7] = 1.0
    g = _triad3(mats[0], biases[0], states[0], ps[0], z, 0, w)
    a = _triad3(mats[1], biases[1], states[1], ps[1], z, ndraw_g, f)
    inc[0], inc[1], inc[2], inc[3], inc[4], inc[5] = g[0], g[1], g[2], a[0], a[1], a[2]
    _ekf_predict3(x, prev, flags[0] != 0, flags[1] != 0, flags[2] != 0, hold_h, gb, ab, acc, hist, ring, g, a, dt)
    flags[0] = 1
    if acc[0] >= cov_dt - 1e-9:
        ekf_propagate(P, x, acc, flags[2] != 0, taus, qc)
    if sensors:
        compensated(x, inc, gb, ab, dt, out)


#: The onboard chain's packed state (:func:`onboard_interval`): the header of its int64 array: the
#: interval count, the fix and log periods (intervals; 0: no fixes), the next row of the draws' block, the
#: gyros' draws per interval, the INS's flags ``(has_prev, coning, hold)``, the history's ring count, the
#: history's rows, whether the interval logs by itself (1: no delayed fix can be waiting), the next row of
#: the receiver's block of draws and its rows (0: the fixes are not taken inside, a receiver with a
#: latency), then the offsets into the float64 array of the parts of :data:`PACKED_PARTS`.
(PK_K, PK_FIX, PK_LOG, PK_Z, PK_NDRAW, PK_FLAGS, PK_RING, PK_ROWS, PK_SELF_LOG, PK_GZ, PK_GROWS,
 PK_OFFSETS) = 0, 1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13
#: The packed float64 parts, in order: the IMU's (``mats``, ``biases``, ``states``, ``ps``, ``lever``),
#: the truth's rate and force (``wf``), the INS's and filter's, the increments and compensated sensors
#: (``inc``, ``out``), ``scal = (hold_h, cov_dt, dt, fixed, nis, sigma_h, sigma_v, sigma_vel, last_nis)``
#: (``fixed`` and ``nis``: whether a fix came since the last log, and its NIS; then the receiver's
#: accuracy, m, m, m/s, and the last fix's NIS), the truth of the last log (``tm``, 9), the logs
#: (``log``: the 20 of :data:`afcs.nav.onboard.NAV_LOGS`), :class:`afcs.nav.onboard.NavStats`' ``sums``
#: and the receiver's standard normal draws (``gz``, 6 a fix).
PACKED_PARTS = ("mats", "biases", "states", "ps", "lever", "wf", "x", "prev", "gb", "ab", "acc", "hist", "P",
                "taus", "qc", "inc", "out", "scal", "tm", "log", "sums", "gz")
_O = {name: PK_OFFSETS + i for i, name in enumerate(PACKED_PARTS)}
(_MATS, _BIASES, _STATES, _PS, _LEVER, _WF, _X, _PREV, _GB, _AB, _ACC, _HIST, _P, _TAUS, _QC, _INC, _OUT, _SCAL,
 _TM, _LOG, _SUMS, _GZ) = (_O[n] for n in PACKED_PARTS)


@jit
def onboard_interval(buf, ints, z, lat, lon, h, vn, ve, vd, phi, theta, psi, tt, limit, w0, w1, w2, f0, f1, f2,
                     sensors=True):
    """One step of the onboard chain on its packed state (:class:`afcs.nav.onboard.Navigator`), in place.

    `buf` (float64) and `ints` (int64) hold every array :func:`onboard_step` takes, laid out as the
    ``PK_`` header of `ints` says; `z` is the block of standard normal draws, one row an interval. The
    truth's rate (``w``, rad/s) and specific force (``f``, m/s^2) at this step end the interval since the
    last; the first step (the reset's instant, whose truth the reset stored) has no interval. The truth's
    position, velocity and attitude (rad, m, m/s) are what a log compares against and a fix measures,
    at the run's time `tt` (s) with `limit` satellites trackable (0 in an outage). Without `sensors` the
    compensated sensors are left (an interval of a queue before its last).

    Returns
    -------
    int
        -1 when the IMU's draws' block is used up, -2 when the receiver's is and the step owes a fix
        taken inside (nothing done: call again with the next block), else the bits of what this step
        owed: 1 a log, 2 a fix, 4 the log written (:func:`onboard_log_packed`), 8 the fix taken
        (:func:`onboard_fix_drawn`, when ``ints[PK_GROWS]`` is set). The log is written when
        ``ints[PK_SELF_LOG]`` is set and the step owes no fix, or its fix was taken.
    """
    k = ints[PK_K]
    grows = ints[PK_GROWS]
    if grows > 0 and ints[PK_FIX] > 0 and k >= 1 and k % ints[PK_FIX] == 0 and ints[PK_GZ] >= grows:
        return -2
    if k > 0:
        zk = ints[PK_Z]
        if zk >= z.shape[0]:
            return -1
        o = ints[_WF]
        wf = buf[o:o + 18].reshape((3, 6))
        wf[1, :] = wf[0, :]
        wf[0, 0], wf[0, 1], wf[0, 2], wf[0, 3], wf[0, 4], wf[0, 5] = w0, w1, w2, f0, f1, f2
        rows = ints[PK_ROWS]
        o = ints[_SCAL]
        onboard_step(buf[ints[_MATS]:ints[_MATS] + 18].reshape((2, 3, 3)),
                     buf[ints[_BIASES]:ints[_BIASES] + 6].reshape((2, 3)),
                     buf[ints[_STATES]:ints[_STATES] + 18].reshape((2, 9)),
                     buf[ints[_PS]:ints[_PS] + 12].reshape((2, 6)), ints[PK_NDRAW], z[zk],
                     buf[ints[_LEVER]:ints[_LEVER] + 8], wf, k == 1, buf[ints[_X]:ints[_X] + 11],
                     buf[ints[_PREV]:ints[_PREV] + 6], ints[PK_FLAGS:PK_FLAGS + 3], buf[o],
                     buf[ints[_GB]:ints[_GB] + 3], buf[ints[_AB]:ints[_AB] + 3], buf[ints[_ACC]:ints[_ACC] + 4],
                     buf[ints[_HIST]:ints[_HIST] + 7 * rows].reshape((rows, 7)), ints[PK_RING:PK_RING + 1],
                     buf[ints[_P]:ints[_P] + 225].reshape((15, 15)), buf[ints[_TAUS]:ints[_TAUS] + 6],
                     buf[ints[_QC]:ints[_QC] + 15], buf[o + 1], buf[o + 2], buf[ints[_INC]:ints[_INC] + 6],
                     buf[ints[_OUT]:ints[_OUT] + 6], sensors)
        ints[PK_Z] = zk + 1
    k += 1
    ints[PK_K] = k
    code = 0
    if ints[PK_FIX] > 0 and k > 1 and (k - 1) % ints[PK_FIX] == 0:
        code |= 2
    if code & 2 and grows > 0:
        onboard_fix_drawn(buf, ints, tt, limit, lat, lon, h, vn, ve, vd)
        code |= 8
    if (k - 1) % ints[PK_LOG] == 0:
        code |= 1
        o = ints[_TM]
        buf[o], buf[o + 1], buf[o + 2], buf[o + 3], buf[o + 4], buf[o + 5] = lat, lon, h, vn, ve, vd
        buf[o + 6], buf[o + 7], buf[o + 8] = phi, theta, psi
        if ints[PK_SELF_LOG] and (code == 1 or code & 8):
            onboard_log_packed(buf, ints)
            code |= 4
    return code


@jit
def fix_drawn(lat, lon, h, ve, vn, vu, e, sigma_h, sigma_v, sigma_vel):
    """A receiver's fix of the truth (rad, rad, m; ENU velocity, m/s) with its white errors: the standard
    normal draws `e` (east, north and up position, then the ENU velocity) scaled by its 1-sigma accuracy
    (horizontal and vertical, m; velocity, m/s). ``(lat, lon, h, ve, vn, vu)``."""
    m, n = radii(lat)
    return (lat + sigma_h * e[1] / (m + h), lon + sigma_h * e[0] / ((n + h) * math.cos(lat)), h + sigma_v * e[2],
            ve + sigma_vel * e[3], vn + sigma_vel * e[4], vu + sigma_vel * e[5])


@jit
def fix_variances(lat, h, sigma_h, sigma_v, sigma_vel):
    """A fix's noise variances in the filter's units (rad^2, rad^2, m^2, then (m/s)^2 three times) at the
    latitude `lat` (rad) and height `h` (m), from the receiver's 1-sigma accuracy (m, m, m/s)."""
    m, n = radii(lat)
    v = sigma_vel * sigma_vel
    a, b = sigma_h / (m + h), sigma_h / ((n + h) * math.cos(lat))
    return a * a, b * b, sigma_v * sigma_v, v, v, v


@jit
def onboard_fix_drawn(buf, ints, tt, limit, lat, lon, h, vn, ve, vd):
    """The fix of a receiver without latency at the run's time `tt` (s) on the packed LooseEKF
    (:func:`onboard_fix`), its errors the next row of the receiver's draws (``gz``; the row is used in an
    outage too, as :meth:`afcs.nav.gnss.GnssReceiver.measure` uses it), none from fewer than four
    trackable satellites (`limit`). The truth is geodetic (rad, m) and NED velocity (m/s)."""
    row = ints[PK_GZ]
    ints[PK_GZ] = row + 1
    if round(limit) < 4:
        return
    o, sc = ints[_GZ] + 6 * row, ints[_SCAL]
    sh, sv, sw = buf[sc + 5], buf[sc + 6], buf[sc + 7]
    f = fix_drawn(lat, lon, h, ve, vn, -vd, buf[o:o + 6], sh, sv, sw)
    r = fix_variances(lat, h, sh, sv, sw)
    onboard_fix(buf, ints, tt, f[0], f[1], f[2], f[3], f[4], f[5], r[0], r[1], r[2], r[3], r[4], r[5])


@jit
def history_at(hist, n, t, x):
    """The INS's position and velocity (6) at time `t` from the ring buffer `hist` (rows of
    ``(t, lat, lon, h, ve, vn, vu)``, `n` written so far), linear between its rows; the current solution
    `x` at or after the newest row. Empty when `t` is older than the oldest row kept."""
    size = hist.shape[0]
    if n == 0 or t >= hist[(n - 1) % size, 0]:
        return x[0:6].copy()
    k = min(n, size)
    oldest = (n - k) % size
    if t <= hist[oldest, 0]:
        return np.zeros(0)
    j = n - 1
    while hist[(j - 1) % size, 0] >= t:
        j -= 1
    a, b = hist[(j - 1) % size], hist[j % size]
    w = (t - a[0]) / (b[0] - a[0])
    return ((1 - w) * a + w * b)[1:7]


@jit
def feedback_all(x, dx, hold, gb, ab, hist):
    """Closed-loop feedback of a LooseEKF's estimated errors `dx` (15), in place: out of the solution
    (:func:`feedback`), into the bias estimates `gb`, `ab`, and out of the stored history `hist` (rows of
    ``(t, lat, lon, h, ve, vn, vu)``; the height left where `hold`), for the next delayed fix."""
    feedback(x, dx, hold)
    for i in range(3):
        gb[i] += dx[9 + i]
        ab[i] += dx[12 + i]
    for i in range(hist.shape[0]):
        hist[i, 1] -= dx[0]
        hist[i, 2] -= dx[1]
        if not hold:
            hist[i, 3] -= dx[2]
        hist[i, 4] -= dx[3]
        hist[i, 5] -= dx[4]
        hist[i, 6] -= dx[5]


@jit
def fix_innovation(ins, lat, lon, h, ve, vn, vu):
    """INS less fix: ``(lat, lon, h)`` in rad, rad, m (the longitude wrapped to +-pi), then ENU velocity in
    m/s, from the INS's position and velocity `ins` (6) at the fix's time."""
    z = np.empty(6)
    z[0] = ins[0] - lat
    z[1] = lon_difference(ins[1], lon)
    z[2] = ins[2] - h
    z[3], z[4], z[5] = ins[3] - ve, ins[4] - vn, ins[5] - vu
    return z


@jit
def fix_update(P, x, gb, ab, hist, n, acc, taus, qc, t, lat, lon, h, ve, vn, vu, R, z):
    """A GNSS position and velocity fix into a LooseEKF without a held height, in place (what
    :meth:`afcs.nav.ekf.LooseEKF.update` does): the covariance propagated to now over `acc`, the
    innovation (into `z`, 6) against the INS at the fix's time `t` from the history `hist` (`n` rows
    written), the update by ``H = [I 0]`` with noise `R` (:func:`kalman_fix`), the feedback
    (:func:`feedback_all`).

    Returns
    -------
    float
        The update's NIS; NaN, with nothing done, when the fix is older than the history kept.
    """
    ins = history_at(hist, n, t, x)
    if len(ins) == 0:
        return math.nan
    if acc[0] > 0.0:
        ekf_propagate(P, x, acc, False, taus, qc)
    z[:] = fix_innovation(ins, lat, lon, h, ve, vn, vu)
    dx, nis = kalman_fix(P, z, R)
    feedback_all(x, dx, False, gb, ab, hist)
    return nis


@jit
def onboard_fix(buf, ints, t, lat, lon, h, ve, vn, vu, r0, r1, r2, r3, r4, r5):
    """:func:`fix_update` on the packed LooseEKF of :func:`onboard_interval`, with the diagonal noise `r`
    (variances in the filter's units: rad^2, rad^2, m^2, then (m/s)^2 for the east, north and up
    velocity); then the compensated sensors again (after the first interval) and the fix marked for the
    next log. The NIS, or NaN for a fix older than the history kept."""
    rows = ints[PK_ROWS]
    x = buf[ints[_X]:ints[_X] + 11]
    gb, ab = buf[ints[_GB]:ints[_GB] + 3], buf[ints[_AB]:ints[_AB] + 3]
    R = np.zeros((6, 6))
    R[0, 0], R[1, 1], R[2, 2], R[3, 3], R[4, 4], R[5, 5] = r0, r1, r2, r3, r4, r5
    nis = fix_update(buf[ints[_P]:ints[_P] + 225].reshape((15, 15)), x, gb, ab,
                     buf[ints[_HIST]:ints[_HIST] + 7 * rows].reshape((rows, 7)), ints[PK_RING], buf[ints[_ACC]:ints[_ACC] + 4],
                     buf[ints[_TAUS]:ints[_TAUS] + 6], buf[ints[_QC]:ints[_QC] + 15], t, lat, lon, h, ve, vn, vu, R,
                     np.empty(6))
    if math.isnan(nis):
        return nis
    o = ints[_SCAL]
    if ints[PK_K] > 1:
        compensated(x, buf[ints[_INC]:ints[_INC] + 6], gb, ab, buf[o + 2], buf[ints[_OUT]:ints[_OUT] + 6])
    buf[o + 3], buf[o + 4], buf[o + 8] = 1.0, nis, nis
    return nis


@jit
def onboard_batch(buf, ints, z, queue, start):
    """:func:`onboard_interval` on the steps queued since the last call: `queue` holds each step's truth
    rate and specific force (6 a step, rad/s then m/s^2), then, when the last step owes a log or a fix,
    its truth's position, velocity and attitude (9: lat, lon, h, vn, ve, vd, phi, theta, psi, in rad, m,
    m/s), the run's time (s) and the satellites trackable (0 in an outage). The steps from `start` on
    are taken; only the last may owe something.

    Returns
    -------
    (int, int, int)
        The steps done (all of them, or fewer when a block of draws ran out: then the code is -1 for the
        IMU's, -2 for the receiver's, and the call goes again from there with the next block), the last
        step's code (:func:`onboard_interval`) and the count of the next step that owes a log or a fix
        (1: the reset's instant).
    """
    truth = len(queue) % 6 == 5
    n = (len(queue) - 11) // 6 if truth else len(queue) // 6
    t = 6 * n
    code = 0
    for i in range(start, n):
        j = 6 * i
        if i < n - 1 or not truth:
            code = onboard_interval(buf, ints, z, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, queue[j],
                                    queue[j + 1], queue[j + 2], queue[j + 3], queue[j + 4], queue[j + 5], i == n - 1)
        else:
            code = onboard_interval(buf, ints, z, queue[t], queue[t + 1], queue[t + 2], queue[t + 3], queue[t + 4],
                                    queue[t + 5], queue[t + 6], queue[t + 7], queue[t + 8], queue[t + 9],
                                    queue[t + 10], queue[j], queue[j + 1], queue[j + 2], queue[j + 3], queue[j + 4],
                                    queue[j + 5])
        if code < 0:
            return i, code, 0
    return n, code, next_due(ints)


@jit
def next_due(ints):
    """The count of the next step that owes a log or a fix, after the packed state's last step."""
    k, log_every, fix_every = ints[PK_K], ints[PK_LOG], ints[PK_FIX]
    due = k + log_every - (k - 1) % log_every
    if fix_every > 0:
        due = min(due, k + fix_every - (k - 1) % fix_every)
    return due


@jit
def _packed_measures(buf, ints, lat, lon, h_ell, h, north, east):
    """:func:`solution_measures` of the packed state's solution and compensated sensors."""
    o, so = ints[_X], ints[_OUT]
    return solution_measures(buf[o:o + 11], buf[so:so + 6], lat, lon, h_ell, h, north, east)


@jit
def onboard_step_read(buf, ints, z, lat_t, lon_t, h_t, vn, ve, vd, phi, theta, psi, tt, limit, w0, w1, w2, f0, f1,
                      f2, h, north, east):
    """One step of the onboard chain with nothing queued before it (:func:`onboard_interval`, what it owes
    taken: a log, a fix of a receiver without latency), then :func:`solution_measures` of the solution it
    leaves: a law reading the solution at every step. The truth (position, NED velocity, attitude, the
    run's time, the satellites trackable, rate and specific force) as :func:`onboard_batch`'s due step
    has it; `h`, `north`, `east` the truth's height above ground and position for the substitution.
    ``(code, next due, measures)``; a negative code: nothing done (a block of draws ran out)."""
    code = onboard_interval(buf, ints, z, lat_t, lon_t, h_t, vn, ve, vd, phi, theta, psi, tt, limit, w0, w1, w2,
                            f0, f1, f2, True)
    return code, next_due(ints), _packed_measures(buf, ints, lat_t, lon_t, h_t, h, north, east)


@jit
def onboard_read(buf, ints, z, queue, lat, lon, h_ell, h, north, east):
    """:func:`onboard_batch` on `queue` from its start, then :func:`solution_measures` of the solution
    it leaves, with the truth's `lat` ... `east`: ``(steps done, code, next due, measures)``, the
    measures of a partial batch (a negative code) not to be used."""
    i, code, due = onboard_batch(buf, ints, z, queue, 0)
    return i, code, due, _packed_measures(buf, ints, lat, lon, h_ell, h, north, east)


@jit
def navigator_step(meas, at, t, buf, ints, z, par, outages, logs):
    """One step of the onboard chain inside a compiled segment of the closed loop (:mod:`afcs.sim.native`):
    :func:`onboard_interval` on the truth at the places `at` of `meas` (the 16 of
    :attr:`afcs.nav.onboard.Navigator.measures`), at the run's time ``t - par[0]`` (s), with no
    satellite inside an outage (`outages`: rows of start and end, s, of a receiver's outages), and the
    logs into `logs` (20) when it wrote them. A block of draws found used up is counted in ``par[1]``
    (the navigator tops its blocks up before each segment, so that it never is); returns the code."""
    tt = t - par[0]
    limit = meas[at[15]]
    for i in range(outages.shape[0]):
        if outages[i, 0] <= tt and tt < outages[i, 1]:
            limit = 0.0
            break
    code = onboard_interval(buf, ints, z, meas[at[6]], meas[at[7]], meas[at[8]], meas[at[9]], meas[at[10]],
                            meas[at[11]], meas[at[12]], meas[at[13]], meas[at[14]], tt, limit, meas[at[0]], meas[at[1]],
                            meas[at[2]], meas[at[3]], meas[at[4]], meas[at[5]], True)
    if code < 0:
        par[1] += 1.0
    elif code & 4:
        o = ints[_LOG]
        for i in range(20):
            logs[i] = buf[o + i]
    return code


@jit
def navigator_native(meas, out, t, buf, ints, z, par, outages, at):
    """:class:`afcs.nav.onboard.Navigator`'s step as a law's kernel of a compiled segment
    (:func:`navigator_step`; its logs into `out`)."""
    navigator_step(meas, at, t, buf, ints, z, par, outages, out)


@jit
def on_navigation_pre(meas, out, t, lmeas, lout, buf, ints, z, par, outages, at, src, wi):
    """:class:`afcs.nav.onboard.OnNavigation`'s step in a compiled segment, before its law's: the
    navigator's step (:func:`navigator_step`; `at` its 16 measurements' places in `meas`, then the truth's
    height above ground and north and east, -1 for those not measured), its logs into `out` after the
    law's ``wi[3]`` outputs; then, when the law is due (every ``wi[0]`` steps, or it has not stepped:
    ``wi[2]`` 0), the law's measurements into `lmeas`: the solution's :data:`NAV_REPLACES` ``-1 - src[i]``
    where ``src[i] < 0``, else ``meas[src[i]]``. ``wi[1]`` counts the steps. Returns whether the law is
    due."""
    n = wi[3]
    navigator_step(meas, at, t, buf, ints, z, par, outages, out[n:])
    due = wi[1] % wi[0] == 0 or wi[2] == 0
    wi[1] += 1
    if not due:
        return False
    north = meas[at[17]] if at[17] >= 0 else 0.0
    east = meas[at[18]] if at[18] >= 0 else 0.0
    sol = _packed_measures(buf, ints, meas[at[6]], meas[at[7]], meas[at[8]], meas[at[16]], north, east)
    for i in range(len(src)):
        j = src[i]
        lmeas[i] = sol[-1 - j] if j < 0 else meas[j]
    return True


@jit
def on_navigation_post(meas, out, t, lmeas, lout, buf, ints, z, par, outages, at, src, wi):
    """After the law's step (:func:`on_navigation_pre`): its outputs `lout` into the first ``wi[3]`` of
    `out`, and ``wi[2]`` set (it has stepped)."""
    for i in range(wi[3]):
        out[i] = lout[i]
    wi[2] = 1


@jit
def onboard_log_packed(buf, ints):
    """:func:`onboard_log` on the packed state against the truth stored at the last log step; the fix
    mark and NIS (the logs' last two, kept in ``scal[3:5]`` from the fixes since the last log) start again
    at 0 and NaN."""
    o = ints[_BIASES]
    log = buf[ints[_LOG]:ints[_LOG] + 20]
    onboard_log(buf[ints[_X]:ints[_X] + 11], buf[ints[_TM]:ints[_TM] + 9], buf[ints[_GB]:ints[_GB] + 3],
                buf[ints[_AB]:ints[_AB] + 3], buf[o:o + 3], buf[o + 3:o + 6],
                buf[ints[_P]:ints[_P] + 225].reshape((15, 15)), log[0:18], buf[ints[_SUMS]:ints[_SUMS] + 6])
    o = ints[_SCAL]
    log[18], log[19] = buf[o + 3], buf[o + 4]
    buf[o + 3], buf[o + 4] = 0.0, math.nan


@jit
def onboard_log(x, truth_m, gb_est, ab_est, gb, ab, P, out, sums):
    """The diagnostics of :data:`afcs.nav.onboard.NAV_LOGS` (its first 18, into `out`) against the truth
    ``truth_m = (lat, lon, h, vn, ve, vd, phi, theta, psi)``, added to the running `sums` of
    :class:`afcs.nav.onboard.NavStats`; returns the truth as a solution array."""
    t = np.zeros(11)
    t[0], t[1], t[2] = truth_m[0], truth_m[1], truth_m[2]
    t[3], t[4], t[5] = truth_m[4], truth_m[3], -truth_m[5]
    t[6:10] = quat_from_dcm(dcm_from_euler(truth_m[6], truth_m[7], truth_m[8]))
    e = nav_errors(x, t, gb_est, ab_est, gb, ab)
    m, n = radii(t[0])
    roll, pitch, yaw = euler_from_dcm(dcm_from_quat(x[6:10]))
    out[0], out[1], out[2] = x[0], x[1], x[2]
    out[3], out[4], out[5] = x[4], x[3], -x[5]
    out[6], out[7], out[8] = roll, pitch, yaw % (2.0 * math.pi)
    out[9] = e[0] * (m + t[2])
    out[10] = e[1] * (n + t[2]) * math.cos(t[0])
    out[11] = -e[2]
    out[12] = math.sqrt(e[3] * e[3] + e[4] * e[4] + e[5] * e[5])
    out[13] = math.sqrt(e[6] * e[6] + e[7] * e[7] + e[8] * e[8])
    out[14] = math.sqrt(P[0, 0]) * (m + t[2])
    out[15] = math.sqrt(P[1, 1]) * (n + t[2]) * math.cos(t[0])
    out[16] = math.sqrt(P[2, 2])
    out[17] = nees(e, P)
    add_stats(sums, out[9], out[10], out[11], out[13])
    return t


@jit
def solution_measures(x, sensors, lat, lon, h_ell, h, north, east):
    """What a law flying on the navigation solution reads instead of the truth, in the order of
    :data:`afcs.nav.onboard.NAV_REPLACES`: from the solution `x` (11) and the compensated sensors
    (`sensors`: rates, rad/s, then specific force, m/s^2), with the truth's geodetic position (rad, rad,
    ellipsoidal height m), height above ground `h` (m) and position north and east of the start
    (`north`, `east`, m) moved by the INS's errors."""
    hn = h + (x[2] - h_ell)
    m, n = radii(lat)
    d = lon_difference(x[1], lon)
    roll, pitch, yaw = euler_from_dcm(dcm_from_quat(x[6:10]))
    ve, vn, vu = x[3], x[4], x[5]
    return (x[0], x[1], north + (x[0] - lat) * (m + h_ell), east + d * (n + h_ell) * math.cos(lat), -hn, hn,
            vn, ve, -vu, vu, math.hypot(ve, vn), roll, pitch, yaw % (2.0 * math.pi), sensors[0], sensors[1],
            sensors[2], sensors[3], sensors[4], sensors[5])


@jit
def add_stats(sums, err_n, err_e, err_d, err_att):
    """One log into :class:`afcs.nav.onboard.NavStats`' running sums (in place)."""
    e = math.sqrt(err_n * err_n + err_e * err_e)
    sums[0] += 1.0
    sums[1] += e * e
    sums[2] = max(sums[2], e)
    sums[3] = max(sums[3], abs(err_d))
    sums[4] = max(sums[4], err_att)
    sums[5] = e
