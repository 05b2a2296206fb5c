"""Loosely coupled GNSS/INS integration: the 15-state error-state unscented Kalman filter.

The comparison variant of :class:`afcs.nav.ekf.LooseEKF`, with the same
states, units, settings, closed-loop feedback and delayed-fix handling; only
the covariance's propagation and the update's statistics differ. Instead of
the linear error model (``Phi = I + F T``), the 2n + 1 = 31 sigma points of
the error state (the scaled unscented transform: Julier, "The scaled
unscented transformation", ACC 2002; Wan and van der Merwe, "The unscented
Kalman filter for nonlinear estimation", 2000) each stand for a solution the
truth might be:

- at the start of each covariance interval, each sigma point's error is
  taken out of the INS solution there (as the feedback takes an estimate
  out: position and velocity subtracted, the attitude rotated by
  ``exp(-E)``, multiplicative; the bias errors added to the bias estimates);
- each of these solutions runs the nonlinear strapdown mechanisation over
  the interval's stored IMU increments, compensated by its own biases;
- its error is recovered against the INS solution at the interval's end
  (differences of position and velocity, the rotation vector of
  ``R~ R^T`` for the attitude), and the weighted mean and spread of the 31
  errors are the propagated error's mean and covariance. The mean (not zero
  when the errors are large enough for the mechanisation's nonlinearity to
  show) is fed back into the INS at once, so that the solution is the
  filter's estimate and the error state is zero again, as in the EKF.

The update forms the innovation as the EKF does and takes its statistics
from the sigma points' predicted measurements. The position and velocity
measurement is linear in the error state, for which the unscented transform
is exact: the update is then the EKF's (``tests/nav/test_loose_ukf.py``
checks it), and a nonlinear measurement (a lever arm through a large
attitude error, a range) needs only a different :meth:`LooseUKF.measure`.

The attitude error is the rotation vector of ``R~ R^T`` (``R~ = exp(E) R``),
not :func:`afcs.nav.ekf.misalignment`'s skew part: the two agree to third
order, but only the rotation vector inverts the feedback's rotation at tens
of degrees, where a sigma point of a large heading uncertainty lies.

The sigma points run a copy of :meth:`afcs.nav.strapdown.Strapdown.step` on
arrays (:func:`mechanise`, the 31 solutions at once, 0.2 ms a step; the
scalar mechanisation point by point would take 31 x 76 us = 2.4 ms);
``tests/nav/test_loose_ukf.py`` checks that the copy gives Strapdown's
numbers to rounding. The whole filter costs 12 ms per second flown with a
20 Hz IMU (the EKF 4.4 ms) and 42 ms at 100 Hz (the EKF 13 ms).

What it does not do: the update is one Gaussian step. With a heading
uncertainty of tens of degrees the prior through the turn is not Gaussian
(a banana in velocity), the update's posterior is an approximation, and the
filter stays over-confident for tens of seconds (mean NEES 30 at 10 s,
within its 99 % interval by 60 s, in the tests' S-turns at 30 deg; the
EKF's 1,000 and 200): an iterated or Gaussian-sum update would go further.
The sigma points are drawn anew from P at each covariance step, so only
the first two moments carry from one step to the next.
"""

from __future__ import annotations

import math

import numpy as np

from ..earth import GAMMA_A, GAMMA_B, GM, OMEGA_E, A, B, E2, F
from ..errors import ParameterError
from ..validation import check_real
from .ekf import LooseEKF
from .rotations import quat_multiply

__all__ = ["LooseUKF", "mechanise"]

#: The error state's dimension.
N_STATES = 15


# -- the mechanisation on arrays, components first (v is 3 x k, q 4 x k, a solution per column): the
#    formulas of afcs.earth, afcs.nav.frames, afcs.nav.rotations and Strapdown.step on arrays. Products
#    of vectors and of quaternions are single einsum calls over their structure constants (a numpy call
#    costs about a microsecond whatever the size, and a cross product written out takes ten)

#: Levi-Civita symbol: ``cross(a, b)_i = EPS_ijk a_j b_k``.
_EPS = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, _j, _k], _EPS[_i, _k, _j] = 1.0, -1.0
_CONJ = np.array([1.0, -1.0, -1.0, -1.0])[:, None]
#: Hamilton's product's structure constants, from rotations.quat_multiply itself: ``(p q)_i = QM_ijk p_j q_k``.
_QM = np.stack([np.stack([quat_multiply(a, b) for b in np.eye(4)], axis=1) for a in np.eye(4)], axis=1)


def _cross(a, b):
    """Column-wise ``a x b`` of 3 x k arrays."""
    return np.einsum("ijk,jn,kn->in", _EPS, a, b)


def _qmul(p, q):
    """Column-wise Hamilton product ``p q`` of 4 x k arrays."""
    return np.einsum("ijk,jn,kn->in", _QM, p, q)


def _radii(lat):
    """WGS84 ``(M, N)`` of an array of latitudes, m (afcs.earth.radii_of_curvature)."""
    w = np.sqrt(1.0 - E2 * np.sin(lat) ** 2)
    return A * (1.0 - E2) / (w * w * w), A / w


def _gravity(lat, h):
    """Normal gravity's magnitude, m/s^2 (afcs.earth.normal_gravity)."""
    s2 = np.sin(lat) ** 2
    c2 = 1.0 - s2
    g0 = (A * GAMMA_A * c2 + B * GAMMA_B * s2) / np.sqrt(A * A * c2 + B * B * s2)
    m = OMEGA_E ** 2 * A * A * B / GM
    return g0 * (1.0 - 2.0 / A * (1.0 + F + m - 2.0 * F * s2) * h + 3.0 * h * h / (A * A))


def _frame_rates(lat, h, v):
    """``omega_ie^l``, ``omega_el^l`` (3 x k, rad/s) and the radii (m) at arrays of positions and velocities."""
    m, n = _radii(lat)
    c, s = np.cos(lat), np.sin(lat)
    w_ie = np.array([np.zeros_like(lat), OMEGA_E * c, OMEGA_E * s])
    w_el = np.array([-v[1] / (m + h), v[0] / (n + h), v[0] * (s / c) / (n + h)])
    return w_ie, w_el, m


def _quat_from_rotvec(alpha):
    """Quaternions (4 x k) of rotation vectors (3 x k): ``(cos a/2, sin(a/2)/a alpha)`` (rotations.quat_from_rotvec).

    Below 1e-8 rad ``sin(a/2)/a`` is 1/2 to double precision.
    """
    a = np.sqrt(alpha[0] * alpha[0] + alpha[1] * alpha[1] + alpha[2] * alpha[2])
    s = np.divide(np.sin(0.5 * a), a, out=np.full_like(a, 0.5), where=a > 1e-8)
    return np.concatenate([np.cos(0.5 * a)[None], s * alpha])


def _rotvec_from_quat(q):
    """Rotation vectors (3 x k, rad, at most pi) of unit quaternions (4 x k)."""
    q = np.where(q[0] < 0.0, -q, q)
    s = np.sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    small = s < 1e-8
    # angle / s -> 2 / w as s -> 0 (w -> 1): small rotations stay exact
    k = np.where(small, 2.0 / np.maximum(q[0], 0.5), 2.0 * np.arctan2(s, q[0]) / np.where(small, 1.0, s))
    return k * q[1:]


def _rotate(q, x):
    """``R(q) x`` for quaternions (4 x k) and vectors (3 x k): ``x + w t + u x t`` with ``t = 2 u x x``."""
    u = q[1:]
    t = 2.0 * _cross(u, x)
    return x + q[0] * t + _cross(u, t)


def mechanise(lat, lon, h, v, q, dtheta, dv, dt, prev=None, hold_height=None, hold_vu=0.0):
    """One strapdown step of k solutions at once: :meth:`afcs.nav.strapdown.Strapdown.step` on arrays.

    Arrays are components first (a solution per column), so that the scalar library's elementwise
    functions apply as they are.

    Parameters
    ----------
    lat, lon, h : numpy.ndarray
        Positions, (k,), rad, rad, m.
    v : numpy.ndarray
        ENU velocities, 3 x k, m/s.
    q : numpy.ndarray
        Attitudes ``q_b^l``, 4 x k.
    dtheta, dv : numpy.ndarray
        Each solution's compensated angle (rad) and velocity (m/s) increments, 3 x k.
    dt : float
        The interval, s.
    prev : tuple of numpy.ndarray, optional
        The previous interval's ``(dtheta, dv)``, 3 x k each, for the two-sample coning and sculling
        corrections; without it only the rotation correction applies (a strapdown's first step).
    hold_height : float or numpy.ndarray, optional
        The height held (m; one for all or one per solution), as Strapdown's `hold_height`.
    hold_vu : float or numpy.ndarray
        The vertical velocity held with it, m/s: zero in Strapdown; a sigma point holds its own error's.

    Returns
    -------
    tuple of numpy.ndarray
        ``(lat, lon, h, v, q)`` at the end of the interval (new arrays).
    """
    if not dt > 0.0:
        raise ParameterError(f"IMU interval {dt!r} s: must be positive")
    dvc = dv + 0.5 * _cross(dtheta, dv)
    alpha = dtheta
    if prev is not None:
        pth, pdv = prev
        alpha = dtheta + _cross(pth, dtheta) / 12.0
        dvc = dvc + (_cross(pth, dv) + _cross(pdv, dtheta)) / 12.0
    w_ie, w_el, m = _frame_rates(lat, h, v)
    zeta = (w_ie + w_el) * dt
    rf = _rotate(q, dvc)
    df = rf - 0.5 * _cross(zeta, rf)
    v1 = v + df - _cross(2.0 * w_ie + w_el, v) * dt
    v1[2] -= _gravity(lat, h) * dt
    if hold_height is not None:
        v1[2] = hold_vu
    vm = 0.5 * (v + v1)
    lat_m = lat + 0.5 * vm[1] / (m + h) * dt
    h_m = h + 0.5 * vm[2] * dt
    m, n = _radii(lat_m)
    lat1 = lat + vm[1] / (m + h_m) * dt
    lon1 = lon + vm[0] / ((n + h_m) * np.cos(lat_m)) * dt
    h1 = np.broadcast_to(hold_height, h.shape).astype(float) if hold_height is not None else h + vm[2] * dt
    w_ie, w_el, _ = _frame_rates(lat_m, h_m, vm)
    q1 = _qmul(_qmul(_quat_from_rotvec(-(w_ie + w_el) * dt), q), _quat_from_rotvec(alpha))
    q1 /= np.sqrt(q1[0] * q1[0] + q1[1] * q1[1] + q1[2] * q1[2] + q1[3] * q1[3])
    return lat1, lon1, h1, v1, q1


class LooseUKF(LooseEKF):
    """The loosely coupled filter as an error-state unscented Kalman filter around a strapdown INS.

    Parameters
    ----------
    state, imu, settings, hold_height, covariance_hz
        As :class:`~afcs.nav.ekf.LooseEKF`: the sigma points are propagated
        once per covariance interval, through the IMU increments it holds.
    alpha : float
        Spread of the sigma points, in (0, 1]: they lie ``alpha sqrt(n +
        kappa)`` standard deviations from the mean. The default 0.5 puts
        them at 1.9 sigma, near the +-sqrt(3) sigma of the three-point
        Gauss-Hermite rule (each axis' fourth moment right). A small alpha
        (1e-3, often quoted) shrinks them to the mean and the filter towards
        a second-order EKF, which misses most of a large heading error's
        nonlinearity. Measured in the tests' S-turns with a 30 deg heading
        uncertainty (20 seeds, mean NEES at 10 s): 105 at 1e-3, 30-33 at
        0.45-0.5, 49 at 0.6, 69 at 0.75, the EKF 1,150; at 45 deg 0.6 does
        better than 0.5 (50 against 150), and alpha = 1 (3.9 sigma, 174 deg
        of heading, where rotation vectors wrap) diverges.
    beta : float
        Prior knowledge of the distribution, >= 0; 2 is optimal for a
        Gaussian (the fourth-order term of the covariance).
    kappa : float
        Secondary scaling, > -15 (``n + kappa > 0``).

    Attributes
    ----------
    ins : Strapdown
        The INS: the filter's estimate, the propagated mean fed back.
    P : numpy.ndarray
        The error covariance, 15 x 15, in the EKF's states and units.
    gyro_bias, accel_bias : numpy.ndarray
        The bias estimates taken out of the IMU's increments.
    nis : float
        The last update's normalised innovation squared (NaN before one).
    wm, wc : numpy.ndarray
        The sigma points' weights of the mean and of the covariance (31 each).
    """

    def __init__(self, state, imu, settings=None, hold_height=None, covariance_hz=10.0, alpha=0.5, beta=2.0,
                 kappa=0.0):
        self.alpha = check_real("UKF alpha", alpha, "", 0.0, 1.0, open_low=True)
        self.beta = check_real("UKF beta", beta, "", 0.0)
        self.kappa = check_real("UKF kappa", kappa, "", -N_STATES, open_low=True)
        super().__init__(state, imu, settings, hold_height, covariance_hz)
        n = N_STATES
        lam = self.alpha ** 2 * (n + self.kappa) - n
        self._gamma = math.sqrt(n + lam)
        self.wm = np.full(2 * n + 1, 0.5 / (n + lam))
        self.wm[0] = lam / (n + lam)
        self.wc = self.wm.copy()
        self.wc[0] += 1.0 - self.alpha ** 2 + self.beta
        self._steps = []                 # the raw increments of the covariance interval under way
        self._start = None               # the INS solution and its last increments where it began
        self._last_dt = None

    # -- the unscented transform

    def sigma_points(self, P=None):
        """The 31 sigma points of a zero-mean error with covariance `P` (this filter's by default), rows.

        Point 0 is zero; points ``1..15`` and ``16..30`` are plus and minus ``gamma`` times the columns of
        a square root of P.
        """
        P = self.P if P is None else P
        # the states span 13 orders of magnitude (1e-13 rad^2 of latitude, m^2 of height): the Cholesky
        # factor of the correlation matrix, scaled back, keeps the small ones as accurate as the large
        d = np.sqrt(np.maximum(np.diag(P), 0.0))
        d[d == 0.0] = 1.0
        try:
            L = np.linalg.cholesky(P / np.outer(d, d)) * d[:, None]
        except np.linalg.LinAlgError:
            # rounding can leave an eigenvalue a hair below zero: the symmetric root of the clipped matrix
            w, u = np.linalg.eigh(0.5 * (P + P.T))
            L = u * np.sqrt(np.maximum(w, 0.0))
        s = self._gamma * L.T
        return np.concatenate([np.zeros((1, N_STATES)), s, -s])

    def _moments(self, a, b):
        """Means of the sigma points' `a` and `b` (rows) and their weighted cross-covariance.

        Written about point 0, ``sum_i>0 W da_i db_i^T + (beta - alpha^2) c_a c_b^T`` with ``d = y - y_0``
        and ``c`` the mean's offset from point 0: the same as ``sum W_c (a - a_bar)(b - b_bar)^T``, whose
        large opposite weights for a small alpha cancel here analytically, not in rounding; positive
        semidefinite for a = b (beta >= alpha^2).
        """
        da, db = a[1:] - a[0], b[1:] - b[0]
        w = self.wm[1]
        ca, cb = w * da.sum(axis=0), w * db.sum(axis=0)
        cov = w * (da.T @ db) + (self.beta - self.alpha ** 2) * np.outer(ca, cb)
        return a[0] + ca, b[0] + cb, cov

    # -- propagation

    def predict(self, dtheta, dv, dt):
        """One IMU interval: the INS on the compensated increments; the sigma points every few."""
        if not self._steps:
            st = self.ins.state
            # the previous increments' interval, for their bias compensation (this one's if unknown: a
            # filter put on a running INS)
            self._start = (st.copy(), self.ins._prev, dt if self._last_dt is None else self._last_dt)
        self._steps.append((np.array(dtheta, dtype=float), np.array(dv, dtype=float), dt))
        try:
            super().predict(dtheta, dv, dt)
        except Exception:
            self._steps.pop()            # a refused interval leaves nothing behind
            raise
        self._last_dt = dt

    def propagate(self):
        """Propagate the error's mean and covariance over the IMU intervals since the last time.

        Each sigma point's solution runs the mechanisation through the stored increments; the noise
        enters as the EKF's trapezoid (``Phi (P + Q/2) Phi^T + Q/2`` with Phi the nonlinear flow), and the
        propagated mean is fed back into the INS.
        """
        steps = self._steps
        if not steps:
            return
        start, prev, prev_dt = self._start
        T = sum(s[2] for s in steps)
        qd = self._process_noise(T)
        chi = self.sigma_points(self.P + 0.5 * qd)
        x = chi.T                        # components first, a sigma point per column
        k = x.shape[1]
        hold = self.ins.hold_height
        # the solutions the sigma points stand for: their errors taken out of the INS, as the feedback does
        lat = start.lat - x[0]
        lon = start.lon - x[1]
        v = start.v[:, None] - x[3:6]
        h = start.h - x[2]
        if hold is not None:
            # the held height and vertical velocity are the external height's: each point holds its own
            # errors of them, constant (the EKF's rows of zeros), which still enter the other states
            # (its columns: Coriolis, the radii)
            h, v[2] = hold - x[2], -x[5]
        q = _qmul(_quat_from_rotvec(-x[6:9]), np.broadcast_to(start.q[:, None], (4, k)))
        bg, ba = self.gyro_bias[:, None] + x[9:12], self.accel_bias[:, None] + x[12:15]
        coning = self.ins.coning
        if prev is not None and coning:
            # the INS's previous increments, compensated by each point's biases instead of the estimate's
            prev = (prev[0][:, None] - x[9:12] * prev_dt, prev[1][:, None] - x[12:15] * prev_dt)
        else:
            prev = None
        for dth, dvb, dt in steps:
            th, dvc = dth[:, None] - bg * dt, dvb[:, None] - ba * dt
            lat, lon, h, v, q = mechanise(lat, lon, h, v, q, th, dvc, dt, prev, None if hold is None else h,
                                          -x[5])
            prev = (th, dvc)
        # each point's error against the INS's own solution at the interval's end
        st = self.ins.state
        y = np.empty_like(x)
        y[0] = st.lat - lat
        y[1] = np.remainder(st.lon - lon + math.pi, 2.0 * math.pi) - math.pi
        y[2] = st.h - h
        y[3:6] = st.v[:, None] - v
        # R~ = exp(E) R: exp(E) is q~ q^-1
        y[6:9] = _rotvec_from_quat(_qmul(np.broadcast_to(st.q[:, None], (4, k)), q * _CONJ))
        y[9:15] = x[9:15]
        if hold is not None:
            y[2], y[5] = x[2], x[5]
        y = y.T
        mean, _, cov = self._moments(y, y)
        P = cov + 0.5 * qd
        self.P = 0.5 * (P + P.T)
        self._steps, self._start = [], None
        self._acc_t, self._acc_dv = 0.0, np.zeros(3)
        # the solution becomes the propagated mean: the error state is zero again
        self._feedback(mean)

    # -- update

    def measure(self, chi):
        """The measurement each sigma point's error predicts: the INS less the truth, position and velocity.

        Parameters
        ----------
        chi : numpy.ndarray
            Sigma points of the error, rows of 15.

        Returns
        -------
        numpy.ndarray
            Rows of 6, in the innovation's units (rad, rad, m, m/s): linear here; a subclass measuring
            something else (a lever arm's position, ranges) overrides this and the innovation.
        """
        return chi[:, :6].copy()

    def update(self, fix, noise):
        """A GNSS fix: the innovation as the EKF's, its statistics from the sigma points, the feedback.

        Parameters
        ----------
        fix : afcs.nav.gnss.GnssFix
        noise : numpy.ndarray
            The fix's 6 x 6 covariance in (lat, lon, h, ve, vn, vu) units.

        Returns
        -------
        numpy.ndarray
            The innovation, 6 values (4 with a held height: no height or vertical velocity).
        """
        noise = np.asarray(noise, dtype=float)
        if noise.shape != (6, 6):
            raise ParameterError(f"fix covariance of shape {noise.shape}: must be 6 x 6")
        self.propagate()
        z = self._innovation(fix)
        rows = [0, 1, 3, 4] if self.ins.hold_height is not None else list(range(6))
        chi = self.sigma_points()
        zs = self.measure(chi)[:, rows]
        x_bar, z_bar, pxz = self._moments(chi, zs)
        _, _, pzz = self._moments(zs, zs)
        S = pzz + noise[np.ix_(rows, rows)]
        K = np.linalg.solve(S, pxz.T).T
        nu = z[rows] - z_bar
        self.nis = float(nu @ np.linalg.solve(S, nu))
        P = self.P - K @ S @ K.T
        self.P = 0.5 * (P + P.T)
        self._feedback(x_bar + K @ nu)
        return z[rows]
