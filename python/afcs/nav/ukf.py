"""Loosely coupled GNSS/INS integration: the 15-state error-state unscented Kalman filter.

The comparison variant of :class:`afcs.nav.ekf.LooseEKF`, with the same
states, units, settings, closed-loop feedback and delayed-fix handling; only
the covariance's propagation and the update's statistics differ. Instead of
the linear error model (``Phi = I + F T``), the 2n + 1 = 31 sigma points of
the error state (the scaled unscented transform: Julier, "The scaled
unscented transformation", ACC 2002; Wan and van der Merwe, "The unscented
Kalman filter for nonlinear estimation", 2000) each stand for a solution the
truth might be:

- after an update (and at the start), each sigma point's error is taken
  out of the INS solution (as the feedback takes an estimate out: position
  and velocity subtracted, the attitude rotated by ``exp(-E)``,
  multiplicative; the bias errors added to the bias estimates);
- each of these solutions runs the nonlinear strapdown mechanisation over
  each covariance interval's stored IMU increments, compensated by its own
  biases, from one update to the next (``carry``): through an outage they
  go through the whole manoeuvre, as the truths they stand for would;
- its error is recovered against the INS solution at the interval's end
  (differences of position and velocity, the rotation vector of
  ``R~ R^T`` for the attitude), and the weighted mean and spread of the 31
  errors are the propagated error's mean and covariance, to which the
  process noise since their draw adds, propagated beside them by the EKF's
  linear model (the noise is small: its own nonlinearity does not show).
  The mean (not zero when the errors are large enough for the
  mechanisation's nonlinearity to show) is fed back into the INS at once,
  so that the solution is the filter's estimate and the error state is
  zero again, as in the EKF.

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

The sigma points run the INS's own compiled mechanisation
(:func:`afcs.nav.strapdown.mechanise_columns`), the 31 solutions in one call
(37 us a step); ``tests/nav/test_loose_ukf.py`` checks that the rows give
each solution what one solution alone gives. The whole filter costs about
3 ms per second flown with a 20 Hz IMU (the EKF 0.4 ms) and 6-7 ms at
100 Hz (the EKF 1.2 ms), the IMU model, receiver and truth included: its
sigma points' moments and updates are numpy in the interpreter.

What it does not do: the update is one Gaussian step. With a heading
uncertainty of tens of degrees the prior through the turn is not Gaussian
(a banana in velocity), the update's posterior is an approximation, and the
filter stays over-confident for tens of seconds (mean NEES 23 at 10 s,
inside its 99 % interval at 60 s over the tests' 10 seeds of S-turns at
30 deg but not over 20, 19.6 against 12.0-18.3; the EKF's 1,000 and 200):
an iterated or Gaussian-sum update would go further. Drawn anew from P at
each covariance step instead (``carry=False``, the filter before
2026-12-21), the points carry only the first two moments from one step to
the next: through a turn without fixes with the default 2 deg heading
uncertainty the filter is then over-confident where the carried points are
not (``tests/nav/test_loose_ukf.py``).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import ParameterError
from ..validation import check_real
from .ekf import LooseEKF
from . import kernels
from .strapdown import mechanise_columns

__all__ = ["LooseUKF"]

#: The error state's dimension.
N_STATES = 15


_CONJ = np.array([1.0, -1.0, -1.0, -1.0])


def _rotvec_from_quat(q):
    """Rotation vectors (3 x k, rad, at most pi) of unit quaternions (4 x k)."""
    q = np.where(q[0] < 0.0, -q, q)
    s = np.sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    small = s < 1e-8
    # angle / s -> 2 / w as s -> 0 (w -> 1): small rotations stay exact
    k = np.where(small, 2.0 / np.maximum(q[0], 0.5), 2.0 * np.arctan2(s, q[0]) / np.where(small, 1.0, s))
    return k * q[1:]


class _Points:
    """Sigma points as the solutions they stand for (:meth:`LooseUKF.propagate`): ``xs`` (rows of
    ``NavState.x``), their bias errors against the filter's estimates (``bias``: gyro then accelerometer,
    rows of 6), their last compensated increments (``prevs``) and whether they have any (``has_prev``),
    their errors of a held height and vertical velocity (``held``, or None), the noise propagated beside
    them since their draw (``Pq``) and a copy of the covariance they gave (``P``)."""

    def __init__(self, xs, bias, prevs, has_prev, held):
        self.xs, self.bias, self.prevs, self.has_prev, self.held = xs, bias, prevs, has_prev, held
        self.Pq, self.P = np.zeros((N_STATES, N_STATES)), None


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
        uncertainty (20 seeds, mean NEES at 10 s, the EKF 1,150): carried,
        100 at 1e-3, 46 at 0.5, 35 at 0.6, 33 at 0.75; drawn anew at each
        step, 105, 30-33 at 0.45-0.5, 49 at 0.6, 69 at 0.75. At 45 deg 0.6
        does better than 0.5 (carried 45 against 64, drawn anew 50 against
        150), and alpha = 1 (3.9 sigma, 174 deg of heading, where rotation
        vectors wrap) diverges. The default stays at the Gauss-Hermite
        spread: a larger one overstates the fourth moments, which reads as
        margin in these turns.
    beta : float
        Prior knowledge of the distribution, >= 0; 2 is optimal for a
        Gaussian (the fourth-order term of the covariance).
    kappa : float
        Secondary scaling, > -15 (``n + kappa > 0``).
    carry : bool
        Carry the sigma points' solutions from one update to the next, the noise since their draw
        propagated beside them by the linear model (the default), or draw them anew from P at each
        covariance step. A P changed from outside (set, or changed in place) is drawn from at the next
        step.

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
                 kappa=0.0, carry=True):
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
        self.carry = bool(carry)
        self._carried = None             # the sigma points' solutions carried to the next update (carry)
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
            self._start = (st.copy(), self.ins.prev, dt if self._last_dt is None else self._last_dt)
        self._steps.append((np.array(dtheta, dtype=float), np.array(dv, dtype=float), dt))
        try:
            super().predict(dtheta, dv, dt)
        except Exception:
            self._steps.pop()            # a refused interval leaves nothing behind
            raise
        self._last_dt = dt

    def propagate(self):
        """Propagate the error's mean and covariance over the IMU intervals since the last time.

        Each sigma point's solution runs the mechanisation through the stored increments, and the propagated
        mean is fed back into the INS. With :attr:`carry` the points' solutions go on from where they are
        until the next update, and the noise since their draw is propagated beside them by the linear
        model (``Pq = Phi (Pq + Q/2) Phi^T + Q/2``, the EKF's trapezoid and transition), their spread
        and Pq summing to P; without, they are drawn anew from ``P + Q/2`` at each step and Q/2 added.
        """
        steps = self._steps
        if not steps:
            return
        T = sum(s[2] for s in steps)
        qd = self._process_noise(T)
        hold = self.ins.hold_height
        pts = self._carried
        if pts is None or not self.carry or not np.array_equal(pts.P, self.P):
            # new points (P changed from outside since the last step counts as an update)
            pts = self._draw(self.P if self.carry else self.P + 0.5 * qd)
        xs, prevs = pts.xs, pts.prevs
        k = xs.shape[0]
        hold_h = hold_vu = None
        if hold is not None:
            # the held height and vertical velocity are the external height's: each point holds its own
            # errors of them, constant (the EKF's rows of zeros), which still enter the other states
            # (its columns: Coriolis, the radii)
            hold_h, hold_vu = hold - pts.held[0], -pts.held[1]
        bg, ba = self.gyro_bias[None, :] + pts.bias[:, 0:3], self.accel_bias[None, :] + pts.bias[:, 3:6]
        has_prev = pts.has_prev
        for dth, dvb, dt in steps:
            th, dvp = dth[None, :] - bg * dt, dvb[None, :] - ba * dt
            alpha, dvc = kernels.compensate_columns(th, dvp, prevs, has_prev)
            mechanise_columns(xs, alpha, dvc, dt, hold_h, hold_vu)
            prevs[:, 0:3], prevs[:, 3:6] = th, dvp
            has_prev = True
        pts.has_prev = True
        # each point's error against the INS's own solution at the interval's end
        st = self.ins.state
        y = np.empty((N_STATES, k))
        y[0] = st.lat - xs[:, 0]
        y[1] = np.remainder(st.lon - xs[:, 1] + math.pi, 2.0 * math.pi) - math.pi
        y[2] = st.h - xs[:, 2]
        y[3:6] = st.v[:, None] - xs[:, 3:6].T
        # R~ = exp(E) R: exp(E) is q~ q^-1
        y[6:9] = _rotvec_from_quat(kernels.qmul_rows(np.tile(st.q, (k, 1)), xs[:, 6:10] * _CONJ).T)
        y[9:15] = pts.bias.T
        if hold is not None:
            y[2], y[5] = pts.held
        y = y.T
        mean, _, cov = self._moments(y, y)
        if self.carry:
            phi = kernels.transition(self.state.x, self._acc, hold is not None, self._taus)
            pts.Pq = phi @ (pts.Pq + 0.5 * qd) @ phi.T + 0.5 * qd
            P = cov + pts.Pq
        else:
            P = cov + 0.5 * qd
        self.P = 0.5 * (P + P.T)
        pts.P = self.P.copy()
        self._carried = pts if self.carry else None
        self._steps, self._start = [], None
        self._acc[:] = 0.0
        # the solution becomes the propagated mean: the error state is zero again, and the points' bias
        # errors are against the bias estimates it moves
        self._feedback(mean)
        pts.bias -= mean[9:15]

    def _draw(self, P):
        """The sigma points of covariance `P` as the solutions they stand for, at the start of the interval
        under way: :class:`_Points`."""
        start, prev, prev_dt = self._start
        chi = self.sigma_points(P)
        x = chi.T                        # components first, a sigma point per column
        k = x.shape[1]
        # the solutions the sigma points stand for, rows of NavState.x: their errors taken out of the INS,
        # as the feedback does
        xs = np.empty((k, 11))
        xs[:, 0], xs[:, 1], xs[:, 2] = start.lat - x[0], start.lon - x[1], start.h - x[2]
        xs[:, 3:6] = start.v[None, :] - chi[:, 3:6]
        xs[:, 10] = start.t
        held = None
        if self.ins.hold_height is not None:
            held = (x[2].copy(), x[5].copy())
            xs[:, 2], xs[:, 5] = self.ins.hold_height - held[0], -held[1]
        xs[:, 6:10] = kernels.qmul_rows(kernels.quat_from_rotvec_rows(np.ascontiguousarray(-chi[:, 6:9])),
                                        np.tile(start.q, (k, 1)))
        has_prev = prev is not None and self.ins.coning
        prevs = np.zeros((k, 6))
        if has_prev:
            # the INS's previous increments, compensated by each point's biases instead of the estimate's
            prevs[:, 0:3] = prev[None, 0:3] - chi[:, 9:12] * prev_dt
            prevs[:, 3:6] = prev[None, 3:6] - chi[:, 12:15] * prev_dt
        return _Points(xs, chi[:, 9:15].copy(), prevs, has_prev, held)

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
        self._carried = None             # the next step draws its points from the posterior
        return z[rows]
