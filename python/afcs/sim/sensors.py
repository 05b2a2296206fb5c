"""Sensors between the truth and a law: noise, bias, delay and quantisation, seeded.

A law given a :class:`SensorSuite` (``Simulation.add_law(law, sensors=suite)``)
measures what the suite's sensors report instead of JSBSim's truth: the same
signal names, each through its :class:`SensorSpec`::

    measured(t) = quantise(truth(t - delay) + bias + drift(t) + noise)

with ``drift`` a first-order Gauss-Markov error (a slowly wandering error,
such as a hybrid GPS/inertial position's).

Sensors come in groups (rate gyros, accelerometers, air data...); a law that
measures a signal no group of the suite provides is refused when it is added,
with the signal and the groups named. Every random number comes from the
suite's seed: the same seed gives the same measurements, bit for bit.

Delays are whole samples of the law's period (the nearest), since the law
only sees the sensors at its own steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from ..errors import ParameterError
from ..lazy import module_on_first_use


# the compiled measurement (numba's: loaded by a run, not to list the scenarios)
_kernels = module_on_first_use(".sensor_kernels", __package__)


@dataclass(frozen=True)
class SensorSpec:
    """Error model of one measured signal (SI units of the signal).

    Attributes
    ----------
    noise : float
        Standard deviation of the white noise of each sample.
    bias : float
        Fixed bias.
    bias_std : float
        Standard deviation of a bias drawn once per run from the seed (a
        turn-on bias), added to `bias`.
    delay : float
        Transport delay, s.
    markov : float
        Standard deviation of a first-order Gauss-Markov drift (0: none).
    markov_time : float
        Its correlation time, s.
    resolution : float
        Quantisation step (0: none).
    wrap : str, optional
        ``"pi"`` wraps the result to (-pi, pi], ``"2pi"`` to [0, 2 pi)
        (angles such as heading).
    """

    noise: float = 0.0
    bias: float = 0.0
    bias_std: float = 0.0
    delay: float = 0.0
    markov: float = 0.0
    markov_time: float = 60.0
    resolution: float = 0.0
    wrap: str | None = None

    def __post_init__(self):
        if not (math.isfinite(self.markov_time) and self.markov_time > 0):
            raise ParameterError(f"sensor markov_time must be positive, got {self.markov_time!r}")
        for name in ("noise", "bias_std", "delay", "markov", "resolution"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise ParameterError(f"sensor {name} must be a finite number >= 0, got {v!r}")
        if not math.isfinite(self.bias):
            raise ParameterError(f"sensor bias must be finite, got {self.bias!r}")
        if self.wrap not in (None, "pi", "2pi"):
            raise ParameterError(f"sensor wrap {self.wrap!r}: use None, 'pi' or '2pi'")


@dataclass(frozen=True)
class SensorGroup:
    """Sensors of one kind (rate gyros, air data...).

    Attributes
    ----------
    name : str
    specs : dict
        Signal name -> :class:`SensorSpec`.
    description : str
    source : str
        Where the numbers come from.
    passthrough : bool
        The truth itself, outside the suite's random streams: commands a
        person gives (the pilot's stick as a law reads it), not measured
        quantities. Adding such a group leaves every other sensor's noise
        and biases as they were for the same seed.
    """

    name: str
    specs: dict = field(default_factory=dict)
    description: str = ""
    source: str = ""
    passthrough: bool = False

    def scaled(self, noise=1.0, bias=1.0, delay=1.0):
        """The same group with noise, biases (and drifts) and delays multiplied by the factors (0: ideal)."""
        for k, v in (("noise", noise), ("bias", bias), ("delay", delay)):
            if not (math.isfinite(v) and v >= 0):
                raise ParameterError(f"sensor {k} scale must be a finite number >= 0, got {v!r}")
        return replace(self, specs={n: replace(s, noise=s.noise * noise, bias=s.bias * bias,
                                               bias_std=s.bias_std * bias, markov=s.markov * bias,
                                               delay=s.delay * delay)
                                    for n, s in self.specs.items()})


class SensorSuite:
    """The sensors one law flies on.

    Parameters
    ----------
    groups : sequence of SensorGroup
    seed : int
        Seed of the noise and the drawn biases.

    Examples
    --------
    >>> gyro = SensorGroup("gyros", {"p": SensorSpec(noise=0.01)})
    >>> suite = SensorSuite([gyro], seed=1)
    >>> suite.bind(("p",), rate_hz=50.0)
    >>> suite.reset([0.2])
    >>> a = suite.measure([0.2])
    >>> b = SensorSuite([gyro], seed=1)
    >>> b.bind(("p",), 50.0); b.reset([0.2])
    >>> a == b.measure([0.2])
    True
    """

    #: Steps of standard normals drawn at a time.
    BLOCK = 256

    def __init__(self, groups, seed=0):
        self.groups = tuple(groups)
        self.seed = int(seed)
        self.provides = {}
        for g in self.groups:
            for n in g.specs:
                if n in self.provides:
                    raise ParameterError(f"signal {n!r} is measured by both {self.provides[n]} and {g.name}")
                self.provides[n] = g.name
        self._names = ()

    def spec(self, name):
        """The :class:`SensorSpec` of signal `name`."""
        for g in self.groups:
            if name in g.specs:
                return g.specs[name]
        raise KeyError(name)

    def missing(self, names):
        """Names among `names` that no sensor of the suite measures."""
        return [n for n in names if n not in self.provides]

    def bind(self, names, rate_hz):
        """Fix the order of the signals (a law's measures) and the sample period.

        Raises
        ------
        afcs.ParameterError
            If a name has no sensor in the suite.
        """
        lost = self.missing(names)
        if lost:
            raise ParameterError(f"no sensor measures {', '.join(lost)} (sensors: "
                                 f"{', '.join(g.name for g in self.groups) or 'none'})")
        self._names = tuple(names)
        passthrough = {n for g in self.groups if g.passthrough for n in g.specs}
        # the channels the random streams are drawn for, in bound order
        self._drawn = np.array([k for k, n in enumerate(self._names) if n not in passthrough], dtype=int)
        specs = [self.spec(n) for n in self._names]
        self._noise = np.array([s.noise for s in specs])
        self._bias0 = np.array([s.bias for s in specs])
        self._bias_std = np.array([s.bias_std for s in specs])
        self._res = np.array([s.resolution for s in specs])
        self._delay = np.array([int(round(s.delay * rate_hz)) for s in specs], dtype=int)
        self._depth = int(self._delay.max()) + 1 if specs else 1
        dt = 1.0 / rate_hz
        tau = np.array([s.markov_time for s in specs])
        self._phi_m = np.exp(-dt / tau)
        self._q_m = np.array([s.markov for s in specs]) * np.sqrt(1.0 - self._phi_m ** 2)
        self._any_markov = bool(np.any(self._q_m > 0))
        self._any_noise = bool(np.any(self._noise > 0))
        self._cols = np.arange(len(specs))
        # the channels quantised and wrapped, as indices: measure() touches only those
        self._q_idx = np.flatnonzero(self._res > 0)
        self._q_res = self._res[self._q_idx]
        self._pi_idx = np.array([k for k, s in enumerate(specs) if s.wrap == "pi"], dtype=int)
        self._2pi_idx = np.array([k for k, s in enumerate(specs) if s.wrap == "2pi"], dtype=int)

    def reset(self, truth):
        """Start a run: draw the biases, fill the delay lines with `truth` (values in bound order)."""
        self._rng = np.random.default_rng(self.seed)
        n, d = len(self._names), self._drawn
        self.bias = self._bias0.copy()
        self.bias[d] += self._bias_std[d] * self._rng.standard_normal(d.size)
        sig = self._q_m / np.sqrt(np.maximum(1.0 - self._phi_m ** 2, 1e-300))
        self.drift = np.zeros(n)
        if self._any_markov:
            self.drift[d] = sig[d] * self._rng.standard_normal(d.size)
        x = np.asarray(truth, dtype=float)
        self._buf = np.tile(x, (self._depth, 1))
        self._k = 0
        # a step's standard normals (the drifts', then the noise's), drawn a block of steps at a time: the
        # sequence step-by-step draws make
        self._per_step = d.size * (int(self._any_markov) + int(self._any_noise))
        self._z, self._zi = np.zeros((0, self._per_step)), 0
        self._out = np.zeros(n)

    def measure(self, truth):
        """Measurements (a list, in bound order) from the truth now (a sequence in bound order)."""
        self._k = k = (self._k + 1) % self._depth
        self._buf[k] = truth
        zi = self._zi
        if zi >= len(self._z):
            self._z, zi = self._rng.standard_normal((self.BLOCK, self._per_step)), 0
        self._zi = zi + 1
        _kernels().measure(self._buf, k, self._delay, self.bias, self.drift, self._phi_m, self._q_m, self._noise,
                           self._drawn, self._any_markov, self._any_noise, self._z[zi], self._q_idx, self._q_res,
                           self._pi_idx, self._2pi_idx, self._out)
        return self._out.tolist()


__all__ = ["SensorGroup", "SensorSpec", "SensorSuite"]
