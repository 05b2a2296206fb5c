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
from collections import deque
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..validation import check_numbers
from .errors import error_dynamics
from .frames import radii
from .imu import ImuGrade, get_grade
from .rotations import dcm_from_quat, quat_from_rotvec, quat_multiply
from .strapdown import Strapdown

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
    e = np.asarray(r_est) @ np.asarray(r_true).T
    return 0.5 * np.array([e[2, 1] - e[1, 2], e[0, 2] - e[2, 0], e[1, 0] - e[0, 1]])


def nav_errors(state, truth, gyro_bias_est=None, accel_bias_est=None, gyro_bias=None, accel_bias=None):
    """The 15-state error of a solution against the truth, in the filter's states and units.

    Parameters
    ----------
    state, truth : NavState
    gyro_bias_est, accel_bias_est, gyro_bias, accel_bias : array_like, optional
        Estimated and true biases; the bias errors are true less estimated
        (the error of the compensated measurement).
    """
    x = np.zeros(15)
    x[0:3] = [state.lat - truth.lat, math.remainder(state.lon - truth.lon, 2 * math.pi), state.h - truth.h]
    x[3:6] = state.v - truth.v
    x[6:9] = misalignment(state.dcm, truth.dcm)
    if gyro_bias is not None:
        x[9:12] = np.asarray(gyro_bias) - (np.zeros(3) if gyro_bias_est is None else gyro_bias_est)
    if accel_bias is not None:
        x[12:15] = np.asarray(accel_bias) - (np.zeros(3) if accel_bias_est is None else accel_bias_est)
    return x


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
        self._history = deque()
        if not covariance_hz > 0.0:
            raise ParameterError(f"covariance rate {covariance_hz!r} Hz: must be positive")
        self.covariance_dt = 1.0 / covariance_hz
        self._acc_t, self._acc_dv = 0.0, np.zeros(3)

    @property
    def state(self):
        return self.ins.state

    def predict(self, dtheta, dv, dt):
        """One IMU interval: the INS on the compensated increments; the covariance every few."""
        dth = np.asarray(dtheta, dtype=float) - self.gyro_bias * dt
        dvb = np.asarray(dv, dtype=float) - self.accel_bias * dt
        st = self.ins.state
        # the specific force in the l-frame, accumulated for the covariance's step
        self._acc_dv += dcm_from_quat(st.q) @ dvb
        self._acc_t += dt
        self.ins.step(dth, dvb, dt)
        hist = self._history
        hist.append((st.t, st.lat, st.lon, st.h, st.v.copy()))
        while st.t - hist[0][0] > self.HISTORY_S:
            hist.popleft()
        if self._acc_t >= self.covariance_dt - 1e-9:
            self.propagate()

    def propagate(self):
        """Propagate the covariance over the IMU intervals since the last time (eqs 142, 150)."""
        T = self._acc_t
        if T <= 0.0:
            return
        phi, qd = self._transition(T)
        self.P = phi @ self.P @ phi.T + 0.5 * (phi @ qd @ phi.T + qd)
        self._acc_t, self._acc_dv = 0.0, np.zeros(3)

    def _transition(self, T):
        """The 15-state ``Phi`` over `T` s (second order in ``F T``) and its ``Qc T`` (both 15 x 15)."""
        st = self.ins.state
        F = error_dynamics(st.lat, st.h, st.v, self._acc_dv / T, dcm_from_quat(st.q))
        if self.ins.hold_height is not None:
            F[2, :] = 0.0
            F[5, :] = 0.0
        phi = np.eye(15) + F * T + 0.5 * (F @ F) * T * T
        return phi, self._process_noise(T)

    def _process_noise(self, T):
        """``Qc T`` over `T` s (diagonal, 15 x 15): the IMU grade's white noise and the bias walks.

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
        return np.diag(qc) * T

    def _at(self, t):
        """The INS solution stored at time `t` (linear between samples)."""
        hist = self._history
        if not hist or t >= hist[-1][0]:
            st = self.ins.state
            return st.lat, st.lon, st.h, st.v
        if t <= hist[0][0]:
            raise ParameterError(f"fix at {t:.3f} s is older than the INS history kept ({hist[0][0]:.3f} s)")
        times = [h[0] for h in hist]
        k = int(np.searchsorted(times, t))
        (t0, *a), (t1, *b) = hist[k - 1], hist[k]
        w = (t - t0) / (t1 - t0)
        return tuple((1 - w) * np.asarray(x, dtype=float) + w * np.asarray(y, dtype=float) for x, y in zip(a, b))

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
        self.propagate()
        z = self._innovation(fix)
        H = np.zeros((6, 15))
        H[:, :6] = np.eye(6)
        if self.ins.hold_height is not None:
            H, z, noise = np.delete(H, [2, 5], axis=0), np.delete(z, [2, 5]), np.delete(np.delete(noise, [2, 5], 0),
                                                                                           [2, 5], 1)
        self._feedback(self._kalman(z, H, noise))
        return z

    def _innovation(self, fix):
        """INS less fix at the fix's time: (lat, lon, h) in rad, rad, m, then ENU velocity in m/s."""
        lat, lon, h, v = self._at(fix.t)
        return np.array([float(lat) - fix.lat, math.remainder(float(lon) - fix.lon, 2 * math.pi), float(h) - fix.h,
                         *(np.asarray(v, dtype=float) - fix.v)])

    def _kalman(self, z, H, noise):
        """The update of P by innovation `z` (``z = H x + noise``); the estimated error state. Sets :attr:`nis`."""
        S = H @ self.P @ H.T + noise
        K = np.linalg.solve(S, H @ self.P).T
        self.nis = float(z @ np.linalg.solve(S, z))
        # Joseph form: keeps P symmetric and positive with the rounding of many updates
        ikh = np.eye(len(self.P)) - K @ H
        self.P = ikh @ self.P @ ikh.T + K @ noise @ K.T
        return K @ z

    def _feedback(self, x):
        """Take the estimated errors out of the INS (closed loop) and reset the error state."""
        st = self.ins.state
        st.lat -= x[0]
        st.lon -= x[1]
        if self.ins.hold_height is None:
            st.h -= x[2]
        st.v = st.v - x[3:6]
        # R~ = (I + E) R: the true attitude is exp(-E) R~
        q = quat_multiply(quat_from_rotvec(-x[6:9]), st.q)
        st.q = q / np.linalg.norm(q)
        self.gyro_bias = self.gyro_bias + x[9:12]
        self.accel_bias = self.accel_bias + x[12:15]
        # the stored history moves with the solution, for the next delayed fix
        self._history = deque(((t, la - x[0], lo - x[1], hh - (0.0 if self.ins.hold_height is not None else x[2]),
                                vv - x[3:6]) for t, la, lo, hh, vv in self._history))

    def nees(self, truth, gyro_bias=None, accel_bias=None, states=slice(0, 15)):
        """Normalised estimation error squared against the truth, over `states`."""
        e = nav_errors(self.ins.state, truth, self.gyro_bias, self.accel_bias, gyro_bias, accel_bias)[states]
        P = self.P[states, states]
        return float(e @ np.linalg.solve(P, e))

    def sigma(self):
        """1-sigma of each error state (the square roots of P's diagonal)."""
        return np.sqrt(np.diag(self.P))

