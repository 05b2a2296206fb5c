"""Seeded trials of the integration filters on an exact reference flight, fed the same measurements.

:func:`coupling_trial` flies :func:`afcs.nav.truth.steady_parallel` with an
IMU and a ranging receiver (:mod:`afcs.nav.ranging`), and runs one
architecture on them:

* ``"loose"``: :class:`~afcs.nav.ekf.LooseEKF` on the receiver's own
  least-squares fixes, which need four satellites;
* ``"tight"``: :class:`~afcs.nav.tight.TightEKF` on the pseudoranges and
  rates of every satellite tracked.

The same seed gives both the same IMU samples, satellite measurements and
initial errors, so a difference between them is the architecture's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .ekf import LooseEKF, LooseSettings, nav_errors, perturbed
from .frames import radii
from .imu import Imu
from .ranging import RangingReceiver, RangingSettings
from .tight import TightEKF
from .truth import steady_parallel

__all__ = ["CouplingTrial", "coupling_trial"]


@dataclass
class CouplingTrial:
    """A trial's record at each measurement time.

    Attributes
    ----------
    t : numpy.ndarray
        Times, s.
    horizontal, sigma_horizontal : numpy.ndarray
        Horizontal position error against the truth and its filter 1-sigma, m.
    nees : numpy.ndarray
        NEES over the states the architecture has (15 loose, 17 tight with the clock).
    satellites : numpy.ndarray
        Satellites tracked.
    dof : int
        NEES degrees of freedom.
    """

    t: np.ndarray
    horizontal: np.ndarray
    sigma_horizontal: np.ndarray
    nees: np.ndarray
    satellites: np.ndarray
    dof: int

    def at(self, t):
        """The index of the last record at or before `t`."""
        return int(np.searchsorted(self.t, t + 1e-9)) - 1


def coupling_trial(arch, seed=0, seconds=400.0, blockage=(100.0, 400.0, 3), imu="tactical", imu_hz=20.0,
                   ranging=None, lat=math.radians(52.3), lon=math.radians(4.8), h=900.0, speed=100.0,
                   hold_height=False):
    """One seeded flight east along a parallel, with the satellites reduced over a window.

    Parameters
    ----------
    arch : {"loose", "tight"}
    seed : int
        Draws the initial errors, the IMU's and the receiver's noise, and the geometry: the run starts
        ``3000 seed`` s after :attr:`RangingSettings.gps_time0`.
    seconds : float
        Length, s.
    blockage : tuple of (float, float, int)
        ``(start, end, n)``: only the `n` highest satellites are tracked in the window.
    imu : str
        IMU grade.
    imu_hz : float
        IMU rate, Hz; the receiver measures at 1 Hz.
    ranging : RangingSettings, optional
    lat, lon, h, speed : float
        Start (rad, rad, m) and ground speed east (m/s).
    hold_height : bool
        Aid the vertical channel with the true height (a barometric altimeter's role).

    Returns
    -------
    CouplingTrial
    """
    if arch not in ("loose", "tight"):
        raise ParameterError(f"architecture {arch!r}: 'loose' or 'tight'")
    if not (math.isfinite(seconds) and seconds > 0.0):
        raise ParameterError(f"trial length {seconds!r} s: positive and finite")
    if not (imu_hz > 0.0 and float(imu_hz).is_integer()):
        raise ParameterError(f"IMU rate {imu_hz!r} Hz: a whole number of samples per second")
    r0 = ranging or RangingSettings()
    rs = RangingSettings(**{**r0.__dict__, "gps_time0": r0.gps_time0 + 3000.0 * seed})
    truth = steady_parallel(lat, lon, h, speed)
    s = LooseSettings()
    rng = np.random.default_rng([int(seed), 9])
    t0, w_b, f_b = truth(0.0)
    m, n = radii(lat)
    start = perturbed(t0, s, rng)             # the initial solution: the truth with drawn errors
    sensor = Imu(imu, imu_hz, seed=seed)
    rx = RangingReceiver(rs, blockages=(blockage,), seed=seed)
    hold = h if hold_height else None
    clock0 = rx.clock + rng.normal(size=2) * [rs.clock_bias, rs.clock_drift]
    f = TightEKF(start, imu, s, rs, clock=clock0, hold_height=hold) if arch == "tight" else \
        LooseEKF(start, imu, s, hold_height=hold)
    dt, every = 1.0 / imu_hz, int(imu_hz)
    rows = []
    for k in range(int(round(seconds * imu_hz))):
        t = (k + 1) * dt
        f.predict(*sensor.sample(w_b, f_b), dt)
        if (k + 1) % every:
            continue
        tr, _, _ = truth(t)
        obs = rx.measure(t, tr.lat, tr.lon, tr.h, tr.v)
        if arch == "tight":
            f.update(obs)
        else:
            sol = rx.solve(obs)
            if sol is not None:
                f.update(*sol)
            else:
                f.propagate()
        e = nav_errors(f.state, tr, f.gyro_bias, f.accel_bias, sensor.gyro_bias, sensor.accel_bias)
        sig = f.sigma()
        states = [i for i in range(15) if not (hold and i in (2, 5))]
        if arch == "tight":
            e = np.concatenate([e, f.clock - rx.clock])
            states += [15, 16]
        es, Ps = e[states], f.P[np.ix_(states, states)]
        rows.append((t, math.hypot(e[0] * (m + h), e[1] * (n + h) * math.cos(lat)),
                     math.hypot(sig[0] * (m + h), sig[1] * (n + h) * math.cos(lat)),
                     float(es @ np.linalg.solve(Ps, es)), len(obs)))
    a = np.array(rows)
    return CouplingTrial(a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4].astype(int), len(states))
