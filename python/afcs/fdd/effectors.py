"""Effector monitoring: which control surfaces still follow their commands.

Each surface has a position sensor. The monitor runs the surface's nominal
actuator (a first-order lag behind a rate limit, the rate scaled by the
share of its hydraulic systems left) on the commands the law sent, and
compares it with the measured position. A surface whose position stays
more than ``threshold`` away from that for ``confirm`` seconds is declared
failed: stuck, running away or driven by something else. A surface with no
hydraulic power at all is unavailable without waiting (it floats). Failed
and unpowered surfaces leave the allocation; their measured positions still
enter the moment balance, as known disturbances.

The decision is latched: a surface once failed stays failed (a jammed
actuator is not trusted again in flight).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..lazy import module_on_first_use
from ..validation import check_numbers


#: The compiled arithmetic (afcs.fdd.kernels), imported at the first step: numba is
#: not needed to list the scenarios.
_kernels = module_on_first_use(".kernels", __package__)


@dataclass(frozen=True)
class MonitorSettings:
    """Thresholds of :class:`EffectorMonitor`.

    Attributes
    ----------
    threshold : float
        Position mismatch that counts, rad (a few times the sensor noise and
        the model error of a healthy actuator).
    confirm : float
        How long the mismatch must last, s.
    delay : float
        The position sensor's delay, s: the model's output is compared with
        the measurement that many seconds later, so that a surface slewing
        at its rate does not look off by ``rate * delay``.
    """

    threshold: float = math.radians(1.5)
    confirm: float = 0.4
    delay: float = 0.0

    def __post_init__(self):
        check_numbers(self)
        if not (self.threshold > 0 and self.confirm >= 0 and self.delay >= 0):
            raise ParameterError("monitor threshold must be positive, confirm and delay >= 0")


class EffectorMonitor:
    """Health of `n` surfaces from their commands and measured positions.

    Parameters
    ----------
    lag : numpy.ndarray
        Actuator lag of each surface, 1/s.
    rate : numpy.ndarray
        Nominal rate limit of each, rad/s (scaled by the power share).
    dt : float
        Step, s.
    settings : MonitorSettings or sequence of MonitorSettings, optional
        One for all, or one per surface (a slow stabiliser wants a smaller
        threshold than a fast aileron).

    Examples
    --------
    A surface commanded to 5 deg that stays at 0: the model is 1.5 deg off
    after the first step, so it is declared failed 0.4 s later.

    >>> mon = EffectorMonitor(np.array([15.0]), np.array([0.7]), dt=0.025)
    >>> mon.reset(np.zeros(1))
    >>> for k in range(40):
    ...     failed = mon.update(np.array([0.0873]), np.zeros(1), np.ones(1))
    >>> bool(failed[0]), round(float(mon.failed_at[0]), 3)
    (True, 0.425)
    """

    def __init__(self, lag, rate, dt, settings=None):
        self.lag, self.rate = np.asarray(lag, dtype=float), np.asarray(rate, dtype=float)
        self.n = len(self.lag)
        self.dt = float(dt)
        sets = settings if isinstance(settings, (list, tuple)) else [settings or MonitorSettings()] * self.n
        if len(sets) != self.n:
            raise ParameterError("one MonitorSettings per surface, or one for all")
        self.threshold = np.array([s.threshold for s in sets])
        self.confirm = np.array([s.confirm for s in sets])
        self._lag_steps = np.array([int(round(s.delay / self.dt)) for s in sets])
        self._depth = int(self._lag_steps.max()) + 1
        self._a = 1.0 - np.exp(-self.lag * self.dt)
        self._confirm_eps = self.confirm - 1e-9
        self._rate_dt = self.rate * self.dt
        self.reset(np.zeros(self.n))

    def reset(self, position):
        """Start with every surface healthy at `position`."""
        self.expected = np.asarray(position, dtype=float).copy()
        self._hist = np.tile(self.expected, (self._depth, 1))
        self._k = 0
        self.timer = np.zeros(self.n)
        self.failed = np.zeros(self.n, bool)
        self.failed_at = np.full(self.n, np.nan)
        self.t = 0.0

    def update(self, command, position, power):
        """One step: the commands sent last step, the measured positions, the power shares (0..1), arrays.

        Returns
        -------
        numpy.ndarray of bool
            Failed surfaces (latched).
        """
        self.t += self.dt
        self._k = _kernels().monitor_update(
            np.asarray(command, dtype=float), np.asarray(position, dtype=float), np.asarray(power, dtype=float),
            self._rate_dt, self._a, self.expected, self._hist, self._k, self._lag_steps, self.threshold, self.timer,
            self.dt, self._confirm_eps, self.failed, self.failed_at, self.t)
        return self.failed

    def arrays(self):
        """The arrays :func:`afcs.fdd.kernels.monitor_update` steps in place, in its order: ``(rate_dt, a,
        expected, hist, lag_steps, threshold, timer, confirm_eps, failed, failed_at)``.

        For a compiled caller that runs the monitor inside its own step
        (:func:`afcs.laws.ndi_kernels.effector_step`), between :meth:`begin_step` and :meth:`end_step`.
        Each :meth:`reset` makes the state's anew (``expected``, ``hist``, ``timer``, ``failed``,
        ``failed_at``): take them after it.
        """
        return (self._rate_dt, self._a, self.expected, self._hist, self._lag_steps, self.threshold, self.timer,
                self._confirm_eps, self.failed, self.failed_at)

    def begin_step(self):
        """A step run by a compiled caller: the clock advanced; returns ``(k, dt, t)`` for the kernel."""
        self.t += self.dt
        return self._k, self.dt, self.t

    def end_step(self, k):
        """The step a compiled caller ran ends: `k` is the history row the kernel returned."""
        self._k = k


__all__ = ["EffectorMonitor", "MonitorSettings"]
