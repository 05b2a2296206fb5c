"""A GNSS receiver's position and velocity fixes (loosely coupled aiding, book ch. 1 section 5.4).

Each fix is the true antenna position and velocity plus white noise of the
receiver's accuracy, stamped with the time it refers to and delivered
`latency` s later; no fix comes during an outage. Errors are white from fix
to fix: real receivers' position errors are correlated over minutes
(ionosphere, ephemeris), which a filter tuned on white noise would treat as
information; the presets' noise is their published accuracy, not a
correlated-error model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, UnknownNameError
from ..validation import check_numbers

__all__ = ["GNSS_PRESETS", "GnssAccuracy", "GnssFix", "GnssReceiver", "get_gnss"]


@dataclass(frozen=True)
class GnssAccuracy:
    """1-sigma accuracy of a receiver's fixes (m, m/s) and where it comes from."""

    horizontal: float
    vertical: float
    velocity: float
    source: str = ""

    def __post_init__(self):
        check_numbers(self)
        if min(self.horizontal, self.vertical, self.velocity) < 0.0:
            raise ParameterError("GNSS accuracy must not be negative")


#: Receiver accuracies, 1 sigma per axis.
GNSS_PRESETS = {
    # u-blox MAX-M8 data sheet UBX-15031506: 2.5 m CEP horizontal (GPS), velocity 0.05 m/s. CEP is the
    # 50 % circle: 1.1774 sigma of a circular Gaussian. No vertical figure: 1.7 times the horizontal,
    # the ratio of the SPS performance standard's global 95 % figures below.
    "m8": GnssAccuracy(2.5 / 1.1774, 1.7 * 2.5 / 1.1774, 0.05, "u-blox MAX-M8 data sheet UBX-15031506"),
    # GPS SPS Performance Standard, 3rd ed. (2001), tables 3-5/3-6: 13 m horizontal and 22 m vertical,
    # 95 %, global average. 95 % horizontal is 2.448 sigma (circular), vertical 1.96 sigma; no velocity
    # figure: the receiver's 0.05 m/s above.
    "sps": GnssAccuracy(13.0 / 2.448, 22.0 / 1.96, 0.05, "GPS SPS Performance Standard, 3rd ed., 2001"),
}


def get_gnss(name):
    """The receiver preset called `name` (:data:`GNSS_PRESETS`)."""
    try:
        return GNSS_PRESETS[name]
    except KeyError:
        raise UnknownNameError("GNSS receiver", name, sorted(GNSS_PRESETS)) from None


@dataclass
class GnssFix:
    """One fix: the time it refers to (s), geodetic position (rad, rad, m), ENU velocity (m/s)."""

    t: float
    lat: float
    lon: float
    h: float
    v: np.ndarray


class GnssReceiver:
    """Seeded fixes from the truth at a fixed rate, with latency and outages.

    Parameters
    ----------
    accuracy : GnssAccuracy or str
    rate_hz : float
        Fix rate, 1-10 Hz (up to 20: a receiver's limit).
    latency : float
        Delay from the fix's time to its delivery, s.
    outages : sequence of (float, float)
        Windows (s) without fixes.
    seed : int
    """

    #: Fixes' draws taken from the generator at a time.
    BLOCK = 256

    def __init__(self, accuracy="m8", rate_hz=1.0, latency=0.0, outages=(), seed=0):
        self.accuracy = get_gnss(accuracy) if isinstance(accuracy, str) else accuracy
        if not 0.1 <= rate_hz <= 20.0:
            raise ParameterError(f"GNSS rate {rate_hz} Hz: outside 0.1-20 Hz")
        if not 0.0 <= latency <= 2.0:
            raise ParameterError(f"GNSS latency {latency} s: outside 0-2 s")
        self.rate_hz, self.latency = float(rate_hz), float(latency)
        self.outages = tuple((float(a), float(b)) for a, b in outages)
        for a, b in self.outages:
            if not a < b:
                raise ParameterError(f"GNSS outage ({a}, {b}): its start must come before its end")
        self.rng = np.random.default_rng([int(seed), 2])
        self._draws, self._k = np.zeros((0, 6)), 0
        self._pending = []

    def in_outage(self, t):
        return any(a <= t < b for a, b in self.outages)

    def measure(self, t, lat, lon, h, v, available=True):
        """Take a fix of the truth at `t` (call at the fix times); it is delivered `latency` s later.

        `available` False drops it (a failure: too few satellites, no signal), as an outage does."""
        from . import kernels          # numba's: not a listing's import

        a = self.accuracy
        # drawn in an outage too: the other fixes keep their noise; in blocks of fixes, the same sequence
        # as one fix at a time
        if self._k >= len(self._draws):
            self._draws, self._k = self.rng.standard_normal((self.BLOCK, 6)), 0
        e = self._draws[self._k]
        self._k += 1
        v = np.asarray(v, dtype=float)
        f = kernels.fix_drawn(lat, lon, h, v[0], v[1], v[2], e, a.horizontal, a.vertical, a.velocity)
        fix = GnssFix(t, f[0], f[1], f[2], np.array(f[3:6]))
        if available and not self.in_outage(t):
            self._pending.append(fix)

    def due(self, t):
        """The fixes delivered by time `t`, oldest first (removed from the queue)."""
        if not self.latency and (not self._pending or self._pending[-1].t <= t + 1e-9):
            # without latency every fix taken by now is due
            out, self._pending = self._pending, []
            return out
        out = [f for f in self._pending if f.t + self.latency <= t + 1e-9]
        self._pending = [f for f in self._pending if f.t + self.latency > t + 1e-9]
        return out

    def noise_variances(self, lat, h):
        """The diagonal of :meth:`measurement_noise` (6 floats)."""
        from . import kernels

        a = self.accuracy
        return kernels.fix_variances(lat, h, a.horizontal, a.vertical, a.velocity)

    def measurement_noise(self, lat, h):
        """The fix's covariance in the filter's units: (lat, lon, h) in rad, rad, m; velocity m/s."""
        return np.diag(self.noise_variances(lat, h))
