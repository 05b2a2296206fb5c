"""Compiled per-step arithmetic of the fault detection and diagnosis filters (:func:`afcs.jit.jit`).

The fault-tolerant laws (:mod:`afcs.laws.ndi`) run the flight-path
reconstruction at 20 Hz and the effector monitor at 40 Hz on a handful of
numbers each; in the interpreter every one of their small operations costs
about a microsecond. Here the same formulas, in the same order of
evaluation (so that a run's results are bit for bit those of the
interpreted ones they replace), fill preallocated float64 arrays:

* :func:`kinematics` and :func:`measurement`: the reconstruction's state
  derivative, measurement prediction and their Jacobians
  (:mod:`afcs.fdd.reconstruction` gives the equations and the state and
  measurement orders);
* :func:`air_data`: true airspeed (m/s), angle of attack and sideslip (rad)
  of a reconstruction state;
* :func:`monitor_update`: one step of :class:`afcs.fdd.effectors.EffectorMonitor`;
* :func:`reconstruction_step`: the reconstruction filter's whole step, its
  covariance and gain too (by loops, so its last bits are not LAPACK's).

They are imported on first use (numba is not loaded to list the scenarios).
"""

from __future__ import annotations

import math

from ..jit import jit, maximum as _maximum, minimum as _minimum
from ..linalg import cholesky, solve_lower, solve_upper_t


@jit
def kinematics(x, imu, g, xdot, a, jacobian):
    """State derivative of the reconstruction, and its Jacobian, written into `xdot` and `a`.

    Parameters
    ----------
    x : numpy.ndarray
        State (15), SI: body ground velocity (m/s), Euler angles (rad),
        accelerometer biases (m/s^2), gyro biases (rad/s), wind (m/s).
    imu : numpy.ndarray
        Specific force (m/s^2) and body rates (rad/s), 6.
    g : float
        Gravity, m/s^2.
    xdot : numpy.ndarray
        Out: the derivative (15).
    a : numpy.ndarray
        Out, when `jacobian`: d(xdot)/dx (15 x 15; rows 6.. and columns
        12.. are left as they are, zero).
    jacobian : bool
    """
    u, v, w, phi, theta = x[0], x[1], x[2], x[3], x[4]
    fx, fy, fz = imu[0] - x[6], imu[1] - x[7], imu[2] - x[8]
    p, q, r = imu[3] - x[9], imu[4] - x[10], imu[5] - x[11]
    cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    tt = st / ct
    qs_rc = q * sf + r * cf
    qc_rs = q * cf - r * sf
    xdot[0] = fx - g * st - (q * w - r * v)
    xdot[1] = fy + g * ct * sf - (r * u - p * w)
    xdot[2] = fz + g * ct * cf - (p * v - q * u)
    xdot[3] = p + qs_rc * tt
    xdot[4] = qc_rs
    xdot[5] = qs_rc / ct
    for i in range(6, 15):
        xdot[i] = 0.0
    if not jacobian:
        return
    for i in range(6):
        for j in range(12):
            a[i, j] = 0.0
    a[0, 1], a[0, 2], a[0, 4], a[0, 6], a[0, 10], a[0, 11] = r, -q, -g * ct, -1.0, w, -v
    a[1, 0], a[1, 2], a[1, 3], a[1, 4], a[1, 7], a[1, 9], a[1, 11] = \
        -r, p, g * ct * cf, -g * st * sf, -1.0, -w, u
    a[2, 0], a[2, 1], a[2, 3], a[2, 4], a[2, 8], a[2, 9], a[2, 10] = \
        q, -p, -g * ct * sf, -g * st * cf, -1.0, v, -u
    a[3, 3], a[3, 4], a[3, 9], a[3, 10], a[3, 11] = qc_rs * tt, qs_rc / (ct * ct), -1.0, -sf * tt, -cf * tt
    a[4, 3], a[4, 10], a[4, 11] = -qs_rc, -cf, sf
    a[5, 3], a[5, 4], a[5, 10], a[5, 11] = qc_rs / ct, qs_rc * st / (ct * ct), -sf / ct, -cf / ct


@jit
def _rotation(phi, theta, psi, c):
    """Body-to-NED rotation C_nb of Euler angles (rad), row-major into `c` (9)."""
    cf, sf, ct, st, cp, sp = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), \
        math.cos(psi), math.sin(psi)
    c[0], c[1], c[2] = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
    c[3], c[4], c[5] = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
    c[6], c[7], c[8] = -st, sf * ct, cf * ct


@jit
def air_data(x, c):
    """True airspeed (m/s), angle of attack and sideslip (rad) of reconstruction state `x`.

    `c` (9) is scratch space for the rotation.
    """
    _rotation(x[3], x[4], x[5], c)
    wn, we, wd = x[12], x[13], x[14]
    ua = x[0] - (c[0] * wn + c[3] * we + c[6] * wd)
    va = x[1] - (c[1] * wn + c[4] * we + c[7] * wd)
    wa = x[2] - (c[2] * wn + c[5] * we + c[8] * wd)
    vt = math.sqrt(ua * ua + va * va + wa * wa)
    return vt, math.atan2(wa, ua), math.asin(va / vt)


@jit
def measurement(x, h, H):
    """Predicted measurements of state `x` and their Jacobian, into `h` (9) and `H` (9 x 15).

    Only the Jacobian's non-zero entries are written: `H` must start at zero
    (its zeros are never overwritten).
    """
    phi, theta, psi = x[3], x[4], x[5]
    cf, sf, ct, st, cp, sp = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta), \
        math.cos(psi), math.sin(psi)
    c0, c1, c2 = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
    c3, c4, c5 = ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp
    c6, c7, c8 = -st, sf * ct, cf * ct
    # d C_nb / d phi, d theta, d psi (row-major); their zeros enter the sums below as the
    # interpreted formulas' did (0.0 times a term), so that the results agree bit for bit
    p0, p1, p2 = 0.0, cf * st * cp + sf * sp, -sf * st * cp + cf * sp
    p3, p4, p5 = 0.0, cf * st * sp - sf * cp, -sf * st * sp - cf * cp
    p6, p7, p8 = 0.0, cf * ct, -sf * ct
    t0, t1, t2 = -st * cp, sf * ct * cp, cf * ct * cp
    t3, t4, t5 = -st * sp, sf * ct * sp, cf * ct * sp
    t6, t7, t8 = -ct, -sf * st, -cf * st
    s0, s1, s2 = -ct * sp, -sf * st * sp - cf * cp, -cf * st * sp + sf * cp
    s3, s4, s5 = ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp
    s6, s7, s8 = 0.0, 0.0, 0.0
    u, v, w = x[0], x[1], x[2]
    wn, we, wd = x[12], x[13], x[14]
    ua = u - (c0 * wn + c3 * we + c6 * wd)
    va = v - (c1 * wn + c4 * we + c7 * wd)
    wa = w - (c2 * wn + c5 * we + c8 * wd)
    uw2 = ua * ua + wa * wa
    vt2 = uw2 + va * va
    vt = math.sqrt(vt2)
    k = 1.0 / (vt2 * math.sqrt(uw2))
    # rows of d(vt, alpha, beta)/d(ua, va, wa)
    d00, d01, d02 = ua / vt, va / vt, wa / vt
    d10, d11, d12 = -wa / uw2, 0.0, ua / uw2
    d20, d21, d22 = -ua * va * k, uw2 * k, -wa * va * k
    # d(C_bn w)/d(phi, theta, psi): the transposed derivatives times the wind
    wp0, wp1, wp2 = p0 * wn + p3 * we + p6 * wd, p1 * wn + p4 * we + p7 * wd, p2 * wn + p5 * we + p8 * wd
    wt0, wt1, wt2 = t0 * wn + t3 * we + t6 * wd, t1 * wn + t4 * we + t7 * wd, t2 * wn + t5 * we + t8 * wd
    ws0, ws1, ws2 = s0 * wn + s3 * we + s6 * wd, s1 * wn + s4 * we + s7 * wd, s2 * wn + s5 * we + s8 * wd
    h[0], h[1], h[2] = vt, math.atan2(wa, ua), math.asin(va / vt)
    h[3], h[4], h[5] = phi, theta, psi
    h[6], h[7], h[8] = c0 * u + c1 * v + c2 * w, c3 * u + c4 * v + c5 * w, c6 * u + c7 * v + c8 * w
    for i in range(3):
        if i == 0:
            r0, r1, r2 = d00, d01, d02
        elif i == 1:
            r0, r1, r2 = d10, d11, d12
        else:
            r0, r1, r2 = d20, d21, d22
        H[i, 0], H[i, 1], H[i, 2] = r0, r1, r2
        H[i, 3] = -(r0 * wp0 + r1 * wp1 + r2 * wp2)
        H[i, 4] = -(r0 * wt0 + r1 * wt1 + r2 * wt2)
        H[i, 5] = -(r0 * ws0 + r1 * ws1 + r2 * ws2)
        H[i, 12] = -(r0 * c0 + r1 * c1 + r2 * c2)
        H[i, 13] = -(r0 * c3 + r1 * c4 + r2 * c5)
        H[i, 14] = -(r0 * c6 + r1 * c7 + r2 * c8)
    H[3, 3] = H[4, 4] = H[5, 5] = 1.0
    H[6, 0], H[6, 1], H[6, 2] = c0, c1, c2
    H[7, 0], H[7, 1], H[7, 2] = c3, c4, c5
    H[8, 0], H[8, 1], H[8, 2] = c6, c7, c8
    # d(C_nb v)/d(phi, theta, psi), one column per angle
    H[6, 3], H[7, 3], H[8, 3] = p0 * u + p1 * v + p2 * w, p3 * u + p4 * v + p5 * w, p6 * u + p7 * v + p8 * w
    H[6, 4], H[7, 4], H[8, 4] = t0 * u + t1 * v + t2 * w, t3 * u + t4 * v + t5 * w, t6 * u + t7 * v + t8 * w
    H[6, 5], H[7, 5], H[8, 5] = s0 * u + s1 * v + s2 * w, s3 * u + s4 * v + s5 * w, s6 * u + s7 * v + s8 * w


@jit
def monitor_update(command, position, power, rate_dt, a, expected, hist, k, lag_steps, threshold, timer, dt,
                   confirm_eps, failed, failed_at, t):
    """One step of the effector monitor, in place; returns the new history index.

    Parameters
    ----------
    command, position, power : numpy.ndarray
        Commands sent last step (rad), measured positions (rad), power shares (0..1).
    rate_dt : numpy.ndarray
        Each surface's nominal rate times the step, rad.
    a : numpy.ndarray
        Each actuator model's lag as a step's share, ``1 - exp(-lag dt)``.
    expected : numpy.ndarray
        In and out: the actuator models' positions, rad.
    hist : numpy.ndarray
        In and out: the latest expectations, one row a step (ring buffer).
    k : int
        Row of `hist` written last.
    lag_steps : numpy.ndarray
        Each surface's sensor delay, steps.
    threshold, timer, confirm_eps : numpy.ndarray
        Mismatch threshold (rad); in and out, how long each has been off (s); the time that confirms (s).
    dt : float
        Step, s.
    failed, failed_at : numpy.ndarray
        In and out: the latched failures, and when each was found (s).
    t : float
        Time of this step, s.
    """
    n = expected.shape[0]
    depth = hist.shape[0]
    for i in range(n):
        lim = rate_dt[i] * power[i]
        expected[i] = expected[i] + _minimum(_maximum(a[i] * (command[i] - expected[i]), -lim), lim)
    k = (k + 1) % depth
    for i in range(n):
        hist[k, i] = expected[i]
    for i in range(n):
        seen = hist[(k - lag_steps[i]) % depth, i]
        off = abs(position[i] - seen) > threshold[i] and power[i] > 0
        timer[i] = timer[i] + dt if off else 0.0
        if timer[i] >= confirm_eps[i] and not failed[i]:
            failed_at[i] = t
            failed[i] = True
        # a failed surface's expectation follows its measurement (it no longer tells anything)
        if failed[i] or power[i] <= 0:
            expected[i] = position[i]
            for j in range(depth):
                hist[j, i] = position[i]
    return k


@jit
def _gain(P, H, R):
    """``(P H', L)``: the cross covariance and the Cholesky factor of the innovation covariance
    ``S = H P H' + R`` (an empty L where S is not positive definite)."""
    PHt = P @ H.T
    return PHt, cholesky(H @ PHt + R)


@jit
def reconstruction_step(x0, P0, imu, meas, g, d, Q, R, wind_gate, wind_reset, k1, k2, a, h, H):
    """One step of the flight-path reconstruction's filter: predict with the IMU, correct with the
    measurements (:class:`afcs.fdd.reconstruction.FlightPathReconstruction.update` gives the model).

    Heun's method on :func:`kinematics` for the state, ``F P F' + Q`` with ``F = I + d a`` for the
    covariance, then the Kalman update on :func:`measurement`'s prediction (the heading's innovation
    wrapped). Where the normalised innovation squared passes `wind_gate`, the wind's variance is
    reopened by ``wind_reset**2`` before the gain is formed.

    Returns
    -------
    x : numpy.ndarray
        The updated state (15), heading wrapped to (-pi, pi].
    P : numpy.ndarray
        Its covariance (15 x 15), symmetrised.
    y : numpy.ndarray
        The innovation (9).
    nis : float
        The normalised innovation squared (NaN from a NaN measurement, as the state then is).
    ok : bool
        False where the innovation covariance is not positive definite (then `x` and `P` are the
        inputs').
    """
    kinematics(x0, imu, g, k1, a, True)
    kinematics(x0 + d * k1, imu, g, k2, a, False)
    xp = x0 + 0.5 * d * (k1 + k2)                       # Heun's method
    AP = a @ P0
    P = P0 + d * (AP + AP.T) + (d * d) * (AP @ a.T) + Q
    measurement(xp, h, H)
    y = meas - h
    y[5] = math.atan2(math.sin(y[5]), math.cos(y[5]))  # heading wraps
    PHt, L = _gain(P, H, R)
    if L.shape[0] == 0:
        return x0, P0, y, math.nan, False
    z = y.copy()
    solve_lower(L, z)
    nis = z @ z
    if nis > wind_gate:
        # the model does not hold: the air moved faster than the wind's random walk allows (a windshear
        # front); the wind's uncertainty reopened takes the surprise, not the attitude and velocity
        for i in range(12, 15):
            P[i, i] += wind_reset * wind_reset
        PHt, L = _gain(P, H, R)
        if L.shape[0] == 0:
            return x0, P0, y, math.nan, False
    # K = P H' S^-1, by its transpose S K' = H P, column by column
    Kt = PHt.T.copy()
    for c in range(Kt.shape[1]):
        col = Kt[:, c].copy()
        solve_lower(L, col)
        solve_upper_t(L, col)
        Kt[:, c] = col
    K = Kt.T
    x = xp + K @ y
    x[5] = math.atan2(math.sin(x[5]), math.cos(x[5]))
    P = P - K @ PHt.T
    return x, 0.5 * (P + P.T), y, nis, True
