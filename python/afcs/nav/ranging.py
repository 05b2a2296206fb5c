"""Pseudoranges and pseudorange rates from the nominal GPS constellation, and the receiver's own fix.

What a receiver measures before it computes a position: for each satellite in
view, the range to it plus the receiver clock's bias (``rho = |r_s - r| + b``)
and the range rate plus the clock's drift (``rho' = u . (v_s - v) + d``, ``u``
the unit line of sight from the user). Tightly coupled integration
(:mod:`afcs.nav.tight`) uses these directly; loosely coupled integration uses
the receiver's least-squares fix (:meth:`RangingReceiver.solve`), which needs
four satellites or more. Both architectures can so be fed the same
measurements.

Modelled: the geometry (satellites from :mod:`afcs.nav.constellation`,
geometric range in the e-frame), the receiver clock as the two-state random
walk of a crystal oscillator, and white ranging noise. Not modelled: signal
transit time and the Earth's rotation during it (the Sagnac term), the
ionosphere and troposphere, multipath and satellite clock and ephemeris
errors. A receiver corrects most of the first ones, and the white noise
stands for what remains; the filters use the same measurement equation, so
nothing is hidden from them that a real receiver's corrections would reveal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, UnknownNameError
from ..validation import check_numbers
from .constellation import constellation, satellite_ecef, visible
from .frames import ecef_to_geodetic, geodetic_to_ecef, radii, rotation_e_l
from .gnss import GnssFix

__all__ = ["CLOCKS", "ClockModel", "Observation", "RangingReceiver", "RangingSettings", "satellite_velocity"]

C = 299_792_458.0   #: speed of light, m/s

#: Receiver oscillators as Allan-variance coefficients (h0, h-2) of the fractional frequency, from Brown
#: and Hwang, Introduction to Random Signals and Applied Kalman Filtering, 4th ed. (2012), Table 9.1
#: (their clock model, section 9.3: bias PSD S_f = h0/2, drift PSD S_g = 2 pi^2 h-2, times c^2 in m).
#: The flicker term h-1 is left out, as the two-state model must.
CLOCKS = {
    "tcxo": (2e-19, 2e-20),
    "ocxo": (2e-25, 6e-25),
}


@dataclass(frozen=True)
class ClockModel:
    """A receiver clock's two-state random walk in range units.

    Attributes
    ----------
    bias_psd, drift_psd : float
        White-noise densities driving the bias (m^2/s) and the drift (m^2/s^3).
    """

    bias_psd: float
    drift_psd: float

    @classmethod
    def named(cls, name):
        try:
            h0, h_2 = CLOCKS[name]
        except KeyError:
            raise UnknownNameError("receiver clock", name, sorted(CLOCKS)) from None
        return cls(h0 / 2.0 * C * C, 2.0 * math.pi ** 2 * h_2 * C * C)

    def transition(self, dt):
        """``Phi`` and the discrete process noise ``Q`` of (bias m, drift m/s) over `dt` s."""
        phi = np.array([[1.0, dt], [0.0, 1.0]])
        q = np.array([[self.bias_psd * dt + self.drift_psd * dt ** 3 / 3.0, self.drift_psd * dt ** 2 / 2.0],
                      [self.drift_psd * dt ** 2 / 2.0, self.drift_psd * dt]])
        return phi, q


def satellite_velocity(sat, t, h=0.5):
    """A satellite's e-frame velocity at `t` s after the epoch (central difference of its position), m/s."""
    return (satellite_ecef(sat, t + h) - satellite_ecef(sat, t - h)) / (2.0 * h)


@dataclass
class Observation:
    """One satellite's measurements at time `t`: its name, e-frame position and velocity, the pseudorange
    (m) and the pseudorange rate (m/s)."""

    t: float
    name: str
    position: np.ndarray
    velocity: np.ndarray
    pseudorange: float
    rate: float


@dataclass
class RangingSettings:
    """A ranging receiver.

    Attributes
    ----------
    pseudorange, rate : float
        1-sigma white errors of a pseudorange (m) and a pseudorange rate (m/s). The default range
        error is the GPS SPS Performance Standard's (3rd ed., 2001) 6 m RMS signal-in-space range
        error; the rate error is a tracking loop's few cm/s, the 0.05 m/s velocity accuracy of the
        u-blox M8 (data sheet UBX-15031506) per line of sight.
    clock : str
        The oscillator (:data:`CLOCKS`).
    clock_bias, clock_drift : float
        1-sigma of the clock's bias (m) and drift (m/s) at the start.
    mask_deg : float
        Elevation mask, deg.
    gps_time0 : float
        GPS time at the run's start, s after the constellation's epoch
        (:mod:`afcs.nav.constellation`); it sets the geometry.
    """

    pseudorange: float = 6.0
    rate: float = 0.05
    clock: str = "tcxo"
    clock_bias: float = 100.0
    clock_drift: float = 1.0
    mask_deg: float = 5.0
    gps_time0: float = 0.0

    def __post_init__(self):
        check_numbers(self)
        for k in ("pseudorange", "rate", "clock_bias", "clock_drift"):
            if not getattr(self, k) > 0.0:
                raise ParameterError(f"ranging {k} {getattr(self, k)!r}: must be positive")
        if not 0.0 <= self.mask_deg < 90.0:
            raise ParameterError(f"elevation mask {self.mask_deg!r} deg: outside 0-90 deg")
        ClockModel.named(self.clock)


class RangingReceiver:
    """Seeded pseudoranges and rates of the satellites in view, with a drifting receiver clock.

    Parameters
    ----------
    settings : RangingSettings, optional
    rate_hz : float
        Measurement rate, 0.1-20 Hz.
    blockages : sequence of (float, float, int)
        Windows ``(start s, end s, n)`` in which only the `n` highest satellites are tracked
        (terrain, a canyon, jamming); ``n = 0`` is a full outage.
    seed : int

    Attributes
    ----------
    clock : numpy.ndarray
        The true clock bias (m) and drift (m/s).
    """

    def __init__(self, settings=None, rate_hz=1.0, blockages=(), seed=0):
        self.s = settings or RangingSettings()
        if not 0.1 <= rate_hz <= 20.0:
            raise ParameterError(f"ranging rate {rate_hz} Hz: outside 0.1-20 Hz")
        self.rate_hz = float(rate_hz)
        self.blockages = []
        for a, b, n in blockages:
            a, b = float(a), float(b)
            if not (math.isfinite(a) and math.isfinite(b) and a < b):
                raise ParameterError(f"blockage ({a}, {b}, {n}): finite, its start before its end")
            if not (isinstance(n, (int, np.integer)) or (isinstance(n, float) and n.is_integer())) or n < 0:
                raise ParameterError(f"blockage ({a}, {b}, {n!r}): the satellites tracked, a whole number >= 0")
            self.blockages.append((a, b, int(n)))
        self.blockages = tuple(self.blockages)
        self.model = ClockModel.named(self.s.clock)
        self.rng = np.random.default_rng([int(seed), 5])
        self.clock = self.rng.normal(size=2) * [self.s.clock_bias, self.s.clock_drift]
        self._t = 0.0
        self._sats = constellation()

    def tracked(self, t):
        """How many satellites the receiver may track at `t` (None: all in view)."""
        n = [k for a, b, k in self.blockages if a <= t < b]
        return min(n) if n else None

    def advance(self, t):
        """Run the receiver clock's random walk on to run time `t`, s."""
        dt = t - self._t
        if dt < 0.0:
            raise ParameterError(f"ranging at {t} s, before the last measurement at {self._t} s")
        if dt > 0.0:
            phi, q = self.model.transition(dt)
            self.clock = phi @ self.clock + np.linalg.cholesky(q + 1e-30 * np.eye(2)) @ self.rng.normal(size=2)
            self._t = t

    def measure(self, t, lat, lon, h, v_l, limit=None):
        """The observations at run time `t` of an antenna at (lat, lon, h) moving at `v_l` (ENU, m/s).

        `limit` caps the satellites tracked (the highest), beside the blockages (a failure channel's).

        Returns
        -------
        list of Observation
            Highest satellite first; fewer in a blockage, none in an outage.
        """
        self.advance(t)
        user = geodetic_to_ecef(lat, lon, h)
        v_e = rotation_e_l(lat, lon).T @ np.asarray(v_l, dtype=float)
        gps_t = self.s.gps_time0 + t
        sats = visible(user, gps_t, self.s.mask_deg, self._sats)
        # the noise is drawn for every satellite in view, so a blockage does not shift the others' draws
        noise = self.rng.normal(size=(len(sats), 2)) * [self.s.pseudorange, self.s.rate]
        keep = self.tracked(t)
        if limit is not None:
            keep = max(0, int(limit)) if keep is None else min(keep, max(0, int(limit)))
        out = []
        for (sat, _el, _az, rng, p), e in zip(sats, noise):
            vs = satellite_velocity(sat, gps_t)
            u = (p - user) / rng
            out.append(Observation(t, sat.name, p, vs, rng + self.clock[0] + e[0],
                                   float(u @ (vs - v_e)) + self.clock[1] + e[1]))
        return out if keep is None else out[:keep]

    def solve(self, obs, guess=None, iterations=8):
        """The receiver's own fix from its observations: iterated least squares (Gauss-Newton) on
        position and clock bias, then velocity and drift, weighted by the ranging noise.

        Parameters
        ----------
        obs : list of Observation
        guess : array_like, optional
            e-frame position to start from, m (the Earth's centre by default: the iteration converges
            from there for satellites above the horizon).

        Returns
        -------
        tuple of (GnssFix, numpy.ndarray) or None
            The fix and its 6 x 6 covariance in the loose filter's units (lat, lon, h in rad, rad, m;
            ENU velocity in m/s, :meth:`afcs.nav.ekf.LooseEKF.update`); None with fewer than four
            satellites, where the solution does not exist.
        """
        if len(obs) < 4:
            return None
        r = np.zeros(3) if guess is None else np.asarray(guess, dtype=float).copy()
        b = 0.0
        P = np.array([o.position for o in obs])
        rho = np.array([o.pseudorange for o in obs])
        for _ in range(iterations):
            d = P - r
            rng = np.linalg.norm(d, axis=1)
            G = np.hstack([-d / rng[:, None], np.ones((len(obs), 1))])
            dx = np.linalg.lstsq(G, rho - (rng + b), rcond=None)[0]
            r, b = r + dx[:3], b + dx[3]
            if np.linalg.norm(dx[:3]) < 1e-4:
                break
        d = P - r
        u = d / np.linalg.norm(d, axis=1)[:, None]
        G = np.hstack([-u, np.ones((len(obs), 1))])
        rate = np.array([o.rate - u_k @ o.velocity for o, u_k in zip(obs, u)])
        vd = np.linalg.lstsq(G, rate, rcond=None)[0]
        cov = np.linalg.inv(G.T @ G)              # DOP matrix: the solution's covariance per unit noise
        lat, lon, h = ecef_to_geodetic(r)
        rel = rotation_e_l(lat, lon)
        v_l = rel @ vd[:3]
        m, n = radii(lat)
        scale = np.diag([1.0 / (m + h), 1.0 / ((n + h) * math.cos(lat)), 1.0])
        perm = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])   # ENU -> (north, east, up)
        c_pos = scale @ perm @ rel @ cov[:3, :3] @ rel.T @ perm.T @ scale * self.s.pseudorange ** 2
        c_vel = rel @ cov[:3, :3] @ rel.T * self.s.rate ** 2
        noise = np.zeros((6, 6))
        noise[:3, :3], noise[3:, 3:] = c_pos, c_vel
        return GnssFix(obs[0].t, lat, lon, h, v_l), noise
