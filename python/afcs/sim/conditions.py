"""Termination conditions: named reasons to stop a run.

Each condition names the signals it needs and returns a reason string (with
the numbers) when the run must stop, else ``None``. They are checked at the
recording rate, on the values just recorded; a condition with an
:meth:`~Condition.envelope` is also watched at every JSBSim step between the
samples, so that what lasts less than a sample (a touchdown takes a few
milliseconds) still stops the run at the step it happens.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from dataclasses import dataclass


class Condition(ABC):
    """Base class. Subclasses set :attr:`signals` and implement :meth:`check`."""

    name = "condition"
    signals: tuple = ()

    @abstractmethod
    def check(self, t, values):
        """Return a reason string if the run must stop at time `t`, else None.

        Parameters
        ----------
        t : float
            Simulation time, s.
        values : dict
            Signal name -> SI value, for the names in :attr:`signals`.
        """

    def envelope(self):
        """Where the condition cannot fire: signal -> open interval ``(low, high)``, SI.

        While every signal lies strictly inside its interval, :meth:`check`
        returns None, so the run reads only these signals at each JSBSim step
        and calls :meth:`check` when one leaves. None (the default): checked
        on the recorded samples only.
        """
        return None

    def sample_envelope(self):
        """Where the condition cannot fire on a recorded sample: signal -> open interval, SI.

        The run calls :meth:`check` on a sample only when a signal lies outside
        (a generated comparison on the row costs less than building the values
        and calling every check). Default: :meth:`envelope`; None: checked on
        every sample.
        """
        return self.envelope()


@dataclass
class NotANumber(Condition):
    """Stop when any recorded state is NaN or infinite (the model diverged)."""

    name = "nan"
    signals: tuple = ("x", "y", "h", "phi", "theta", "psi", "p", "q", "r", "u", "v", "w")

    def check(self, t, values):
        for k in self.signals:
            v = values[k]
            if not math.isfinite(v):
                return f"nan: {k} = {v} at t = {t:.3f} s"
        return None

    def sample_envelope(self):
        # (-inf, inf) open: a NaN or an infinity lies outside; not watched between samples
        return dict.fromkeys(self.signals, (-math.inf, math.inf))


@dataclass
class GroundImpact(Condition):
    """Stop when the vehicle goes through the ground or hits it too fast.

    Parameters
    ----------
    min_height : float
        Height of the centre of mass below which the structure is through the
        ground, m.
    touch_height : float
        Height at or below which the vehicle touches the ground, m.
    max_sink : float
        Largest sink rate allowed when touching, m/s.
    """

    min_height: float = 0.0
    touch_height: float = 0.0
    max_sink: float = 2.0
    name = "ground-impact"
    signals: tuple = ("h", "vd")

    def check(self, t, values):
        h, vd = values["h"], values["vd"]
        if h < self.min_height:
            return f"ground-impact: height {h:.3f} m below {self.min_height:.3f} m at t = {t:.3f} s"
        if h <= self.touch_height and vd > self.max_sink:
            return (f"ground-impact: touched down at {vd:.2f} m/s sink "
                    f"(limit {self.max_sink:.2f} m/s) at t = {t:.3f} s")
        return None

    def envelope(self):
        return {"h": (max(self.min_height, self.touch_height), math.inf)}


@dataclass
class AttitudeLimit(Condition):
    """Stop when roll or pitch leaves its limit (loss of control).

    Parameters
    ----------
    max_roll, max_pitch : float
        Limits on |phi| and |theta|, rad.
    """

    max_roll: float = math.radians(80.0)
    max_pitch: float = math.radians(80.0)
    name = "attitude-limit"
    signals: tuple = ("phi", "theta")

    def check(self, t, values):
        phi, theta = values["phi"], values["theta"]
        if abs(phi) > self.max_roll:
            return (f"attitude-limit: roll {math.degrees(phi):.1f} deg beyond "
                    f"{math.degrees(self.max_roll):.1f} deg at t = {t:.3f} s")
        if abs(theta) > self.max_pitch:
            return (f"attitude-limit: pitch {math.degrees(theta):.1f} deg beyond "
                    f"{math.degrees(self.max_pitch):.1f} deg at t = {t:.3f} s")
        return None

    def envelope(self):
        return {"phi": (-self.max_roll, self.max_roll), "theta": (-self.max_pitch, self.max_pitch)}


@dataclass
class LoadLimit(Condition):
    """Stop when the normal load factor leaves [min_nz, max_nz] (g)."""

    min_nz: float = -1.0
    max_nz: float = 2.5
    name = "load-limit"
    signals: tuple = ("nz",)

    def check(self, t, values):
        nz = values["nz"]
        if not (self.min_nz <= nz <= self.max_nz):
            return (f"load-limit: load factor {nz:.2f} g outside [{self.min_nz:g}, "
                    f"{self.max_nz:g}] at t = {t:.3f} s")
        return None

    def envelope(self):
        return {"nz": (self.min_nz, self.max_nz)}


@dataclass
class AltitudeLimit(Condition):
    """Stop when the height above ground exceeds `max_height` (fly-away), m."""

    max_height: float = 100.0
    name = "altitude-limit"
    signals: tuple = ("h",)

    def check(self, t, values):
        h = values["h"]
        if h > self.max_height:
            return f"altitude-limit: height {h:.2f} m above {self.max_height:g} m at t = {t:.3f} s"
        return None

    def envelope(self):
        return {"h": (-math.inf, self.max_height)}


def default_conditions(vehicle):
    """The conditions every run checks unless told otherwise.

    Parameters
    ----------
    vehicle : afcs.vehicles.Vehicle
        Gives the resting height used for ground impact.
    """
    rest = vehicle.resting_height
    return [
        NotANumber(),
        GroundImpact(min_height=rest - vehicle.impact_margin, touch_height=rest + 0.02),
        AttitudeLimit(),
    ]
