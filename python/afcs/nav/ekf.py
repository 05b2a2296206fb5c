"""Loosely coupled GNSS/INS integration: the 15-state error-state EKF (book ch. 1 eqs 141-150).

The INS (:class:`afcs.nav.strapdown.Strapdown`) runs on the IMU increments
less the estimated sensor biases; the filter propagates the error model's
covariance (eq 142, ``Phi = I + F dt`` at the IMU rate, eq 150 to first
order) and, at each GNSS fix, updates the error state from the difference
of the INS and GNSS positions and velocities (eqs 143-144). Closed-loop
error feedback: the estimated position, velocity and attitude errors are
taken out of the INS and the bias errors added to the bias estimates, and
the error state returns to zero.

A fix refers to an earlier time than its delivery (the receiver's
latency): its innovation uses the INS solution stored at the fix's time,
and the correction is applied to the current solution (the error changes
little over the latency).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..validation import check_numbers
from . import kernels
from .frames import radii
from .imu import ImuGrade, get_grade
from .rotations import quat_from_rotvec, quat_multiply
from .strapdown import Strapdown, _vec

__all__ = ["LooseEKF", "LooseSettings", "misalignment", "nav_errors", "perturbed"]


@dataclass
class LooseSettings:
    """Initial uncertainty and noise of :class:`LooseEKF` (1 sigma, SI).

    Attributes
    ----------
    position, velocity : float
        Initial position (m, per axis) and velocity (m/s) uncertainty.
    tilt, heading : float
        Initial attitude uncertainty, rad (e.g. a static alignment's).
    gyro_bias, accel_bias : float, optional
        Initial bias uncertainty; the IMU grade's turn-on bias by default.
    gyro_walk, accel_walk : float
        Bias random-walk densities the filter assumes (rad/s/sqrt(s),
        m/s^2/sqrt(s)): a little freedom for the biases to drift.
    """

    position: float = 5.0
    velocity: float = 0.5
    tilt: float = math.radians(0.2)
    heading: float = math.radians(2.0)
    gyro_bias: float | None = None
    accel_bias: float | None = None
    gyro_walk: float = 1e-9
    accel_walk: float = 1e-6

    def __post_init__(self):
        check_numbers(self)
        for k in ("position", "velocity", "tilt", "heading"):
            if not getattr(self, k) > 0.0:
                raise ParameterError(f"initial {k} uncertainty {getattr(self, k)!r}: must be positive")
        for k in ("gyro_bias", "accel_bias", "gyro_walk", "accel_walk"):
            v = getattr(self, k)
            if v is not None and v < 0.0:
                raise ParameterError(f"{k} {v!r}: must not be negative")


def perturbed(state, settings, rng):
    """A copy of `state` with errors drawn from `settings`' initial uncertainty (a transfer alignment's).

    Parameters
    ----------
    state : afcs.nav.strapdown.NavState
    settings : LooseSettings
    rng : numpy.random.Generator
        Draws, in this order: north, east, up position, three velocities, three attitude angles.
    """
    s = settings
    m, n = radii(state.lat)
    out = state.copy()
    out.lat += rng.normal() * s.position / (m + state.h)
    out.lon += rng.normal() * s.position / ((n + state.h) * math.cos(state.lat))
    out.h += rng.normal() * s.position
    out.v = out.v + rng.normal(size=3) * s.velocity
    out.q = quat_multiply(quat_from_rotvec(rng.normal(size=3) * np.array([s.tilt, s.tilt, s.heading])), out.q)
    return out


def misalignment(r_est, r_true):
    """epsilon^l of a computed attitude (``R~ = (I + E) R``, eq 85), rad."""
    return kernels.misalignment(np.asarray(r_est, dtype=float), np.asarray(r_true, dtype=float))


_ZERO3 = np.zeros(3)
#: The history of a filter that has not predicted yet: no rows.
_NO_HISTORY = np.zeros((0, 7))


def _b(x):
    return _ZERO3 if x is None else np.asarray(x, dtype=float)


def nav_errors(state, truth, gyro_bias_est=None, accel_bias_est=None, gyro_bias=None, accel_bias=None):
    """The 15-state error of a solution against the truth, in the filter's states and units.

    Parameters
    ----------
    state, truth : NavState
    gyro_bias_est, accel_bias_est, gyro_bias, accel_bias : array_like, optional
        Estimated and true biases; the bias errors are true less estimated
        (the error of the compensated measurement), zero where the true
        biases are not given.
    """
    gb, ab = _b(gyro_bias), _b(accel_bias)
    return kernels.nav_errors(state.x, truth.x, _b(gyro_bias_est) if gyro_bias is not None else gb,
                              _b(accel_bias_est) if accel_bias is not None else ab, gb, ab)


class LooseEKF:
    """The loosely coupled filter around a strapdown INS.

    The INS solutions of the last :attr:`HISTORY_S` seconds are kept for
    delayed fixes (a receiver's latency is at most 2 s).

    Parameters
    ----------
    state : afcs.nav.strapdown.NavState
        The initial solution (aligned or given).
    imu : ImuGrade or str
        What the filter assumes of the IMU: its white noise and turn-on biases.
    settings : LooseSettings, optional
    hold_height : float, optional
        Passed to the mechanisation (an aided vertical channel).
    covariance_hz : float
        Rate of the covariance propagation (eq 142), Hz: the error model
        changes slowly, so ``Phi = I + F T`` over a few IMU intervals (the
        mean specific force over them) costs a fraction of propagating at
        the IMU rate; every fix propagates first to its time.

    Attributes
    ----------
    ins : Strapdown
    P : numpy.ndarray
        The error covariance, 15 x 15.
    gyro_bias, accel_bias : numpy.ndarray
        The bias estimates taken out of the IMU's increments.
    nis : float
        The last update's normalised innovation squared (NaN before one).
    """

    HISTORY_S = 2.5

    def __init__(self, state, imu, settings=None, hold_height=None, covariance_hz=10.0):
        self.grade = get_grade(imu) if isinstance(imu, str) else imu
        if not isinstance(self.grade, ImuGrade):
            raise ParameterError(f"imu {imu!r}: an ImuGrade or a grade name")
        self.s = settings or LooseSettings()
        self.ins = Strapdown(state.copy(), hold_height=hold_height)
        s, g = self.s, self.grade
        gb = g.gyro.bias if s.gyro_bias is None else s.gyro_bias
        ab = g.accel.bias if s.accel_bias is None else s.accel_bias
        lat, h = state.lat, state.h
        m, n = radii(lat)
        sig = [s.position / (m + h), s.position / ((n + h) * math.cos(lat)), s.position] + [s.velocity] * 3 + \
            [s.tilt, s.tilt, s.heading] + [max(gb, 1e-12)] * 3 + [max(ab, 1e-12)] * 3
        self.P = np.diag(np.square(sig))
        self.gyro_bias, self.accel_bias = np.zeros(3), np.zeros(3)
        self.nis = math.nan
        if not covariance_hz > 0.0:
            raise ParameterError(f"covariance rate {covariance_hz!r} Hz: must be positive")
        self.covariance_dt = 1.0 / covariance_hz
        self._acc = np.zeros(4)                  # (T, dv^l) since the last covariance step
        self._taus = np.full(6, math.inf)        # the biases are random constants
        self._qc = self._noise_density()
        self._hist, self._ring, self._hist_dt = None, np.zeros(1, dtype=np.int64), math.inf

    @property
    def state(self):
        return self.ins.state

    def predict(self, dtheta, dv, dt):
        """One IMU interval: the INS on the compensated increments; the covariance every few."""
        if not dt > 0.0:
            raise ParameterError(f"IMU interval {dt!r} s: must be positive")
        if dt < self._hist_dt:
            self._grow_history(dt)
        ins = self.ins
        hold = ins.hold_height is not None
        kernels.ekf_predict(self.state.x, ins._prev, ins.has_prev, ins.coning, hold,
                            float(ins.hold_height) if hold else 0.0, self.gyro_bias, self.accel_bias, self._acc,
                            self._hist, self._ring, _vec(dtheta, "dtheta"), _vec(dv, "dv"), float(dt))
        ins.has_prev = True
        if self._acc[0] >= self.covariance_dt - 1e-9:
            self.propagate()

    def _grow_history(self, dt):
        """A ring buffer of :attr:`HISTORY_S` seconds of solutions at intervals of `dt` (the rows kept)."""
        rows = int(math.ceil(self.HISTORY_S / dt)) + 8
        old = self._history_rows()
        self._hist, self._hist_dt = np.zeros((rows, 7)), dt
        self._hist[:len(old)] = old[-rows:]
        self._ring[0] = min(len(old), rows)

    def _history_rows(self):
        """The stored (t, lat, lon, h, ve, vn, vu) rows, oldest first."""
        if self._hist is None:
            return np.zeros((0, 7))
        n, size = int(self._ring[0]), len(self._hist)
        k = min(n, size)
        return self._hist[(n - k + np.arange(k)) % size]

    def propagate(self):
        """Propagate the covariance over the IMU intervals since the last time (eqs 142, 150)."""
        if self._acc[0] <= 0.0:
            return
        kernels.ekf_propagate(self.P, self.state.x, self._acc, self.ins.hold_height is not None, self._taus,
                              self._qc)

    def _transition(self):
        """The 15-state ``Phi`` over the summed interval (second order in ``F T``) and its ``Qc T``."""
        return kernels.transition(self.state.x, self._acc, self.ins.hold_height is not None, self._taus), \
            self._process_noise(self._acc[0])

    def _noise_density(self):
        """The diagonal of ``Qc`` (15): the IMU grade's white noise and the bias walks the filter assumes.

        Q = Phi G Qc G^T Phi^T T to first order (trapezoid): the white noise enters velocity and attitude
        in the l-frame, isotropic, so R Qc R^T = Qc.
        """
        g = self.grade
        qc = np.zeros(15)
        qc[3:6] = g.accel.noise ** 2
        qc[6:9] = g.gyro.noise ** 2
        qc[9:12] = self.s.gyro_walk ** 2
        qc[12:15] = self.s.accel_walk ** 2
        if self.ins.hold_height is not None:
            qc[5] = 0.0
        return qc

    def _process_noise(self, T):
        """``Qc T`` over `T` s (diagonal, 15 x 15)."""
        return np.diag(self._qc * T)

    def _hist_or_none(self):
        """The history ring buffer, or an empty one before the first prediction."""
        return _NO_HISTORY if self._hist is None else self._hist

    def _at(self, t):
        """The INS solution stored at time `t` (linear between samples)."""
        r = kernels.history_at(self._hist_or_none(), int(self._ring[0]), float(t), self.state.x)
        if len(r) == 0:
            raise ParameterError(f"fix at {t:.3f} s is older than the INS history kept "
                                 f"({self._history_rows()[0, 0]:.3f} s)")
        return r[0], r[1], r[2], r[3:6]

    def update(self, fix, noise):
        """A GNSS fix: position and velocity innovations, the update and the feedback.

        Parameters
        ----------
        fix : afcs.nav.gnss.GnssFix
        noise : numpy.ndarray
            The fix's 6 x 6 covariance in (lat, lon, h, ve, vn, vu) units
            (:meth:`afcs.nav.gnss.GnssReceiver.measurement_noise`).

        Returns
        -------
        numpy.ndarray
            The innovation, 6 values.
        """
        if self.ins.hold_height is None:
            # H = [I 0]: the compiled update on its structure (the same as _kalman's, to rounding)
            z = np.empty(6)
            v = np.asarray(fix.v, dtype=float)
            nis = kernels.fix_update(self.P, self.state.x, self.gyro_bias, self.accel_bias, self._hist_or_none(),
                                     int(self._ring[0]), self._acc, self._taus, self._qc, float(fix.t),
                                     float(fix.lat), float(fix.lon), float(fix.h), v[0], v[1], v[2],
                                     np.ascontiguousarray(noise, dtype=float), z)
            if math.isnan(nis):
                self._at(fix.t)             # raises: the fix is older than the history kept
            self.nis = float(nis)
            return z
        self.propagate()
        z = self._innovation(fix)
        H = np.zeros((6, 15))
        H[:, :6] = np.eye(6)
        H, zh, noise = np.delete(H, [2, 5], axis=0), np.delete(z, [2, 5]), np.delete(np.delete(noise, [2, 5], 0),
                                                                                      [2, 5], 1)
        self._feedback(self._kalman(zh, H, noise))
        return zh

    def _innovation(self, fix):
        """INS less fix at the fix's time: (lat, lon, h) in rad, rad, m, then ENU velocity in m/s."""
        lat, lon, h, v = self._at(fix.t)
        v_fix = np.asarray(fix.v, dtype=float)
        return kernels.fix_innovation(np.array([lat, lon, h, *v], dtype=float), float(fix.lat), float(fix.lon),
                                      float(fix.h), v_fix[0], v_fix[1], v_fix[2])

    def _kalman(self, z, H, noise):
        """The update of P by innovation `z` (``z = H x + noise``); the estimated error state. Sets :attr:`nis`."""
        dx, nis = kernels.kalman(self.P, np.asarray(z, dtype=float), np.ascontiguousarray(H, dtype=float),
                                 np.ascontiguousarray(noise, dtype=float))
        self.nis = float(nis)
        return dx

    def _feedback(self, x):
        """Take the estimated errors out of the INS (closed loop) and reset the error state."""
        # in place (a Navigator's compiled step holds these arrays); the stored history moves with the
        # solution, for the next delayed fix
        kernels.feedback_all(self.state.x, np.ascontiguousarray(x, dtype=float), self.ins.hold_height is not None,
                             self.gyro_bias, self.accel_bias, self._hist_or_none())

    def nees(self, truth, gyro_bias=None, accel_bias=None, states=slice(0, 15)):
        """Normalised estimation error squared against the truth, over `states`."""
        e = nav_errors(self.ins.state, truth, self.gyro_bias, self.accel_bias, gyro_bias, accel_bias)[states]
        return float(kernels.nees(np.ascontiguousarray(e), np.ascontiguousarray(self.P[states, states])))

    def sigma(self):
        """1-sigma of each error state (the square roots of P's diagonal)."""
        return np.sqrt(np.diag(self.P))

