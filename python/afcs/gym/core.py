"""The Gymnasium environment common to every vehicle: spaces, failures drawn at reset, the stepping.

An :class:`AfcsEnv` flies one :class:`~afcs.sim.Simulation` per episode. The
agent's action goes to the inputs the vehicle's laws command (``"direct"``),
or is added to what its baseline laws command (``residual_to="baseline"``);
either way a law of this module carries it into the closed loop, so the
episode runs through the Simulation's loop like any scenario: its failure
channels, its named termination conditions, its recorder (the episode's time
histories are :meth:`AfcsEnv.result`).

A subclass declares the task (docs/gym.md lists them):

* ``observations``, ``actions``: :class:`Channel` tuples, SI, with bounds;
* ``failures``: :class:`FailureMode` tuple, each with its declared range;
* ``failure_time``: the interval the failure instant is drawn from, s;
* ``control_hz``, ``episode_s``;
* ``_build()``: a fresh Simulation and its baseline laws for an episode;
* ``_reward(values, action)``: the reward terms (a dict, summed).

How an episode's model is driven is four hooks, a Simulation's by default:
``_add_law``, ``_schedule`` (the drawn failure), ``_start`` (the run, its
steps per env step, the observations' reader) and ``_result``; the CH-47
with its slung load (:mod:`afcs.gym.slung_load`) overrides them for its
coupled pair.
"""

from __future__ import annotations

import math
from abc import ABCMeta, abstractmethod
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from ..errors import ParameterError, UnknownNameError
from ..laws.base import Law, vector_step_of
from ..validation import check_real


@dataclass(frozen=True)
class Channel:
    """One named observation or action: a signal or command of the vehicle, in SI.

    Parameters
    ----------
    name : str
        The Simulation's signal (an observation) or command (an action) name.
    low, high : float
        Bounds of the space, SI.
    unit : str
    description : str
    """

    name: str
    low: float
    high: float
    unit: str
    description: str = ""


@dataclass(frozen=True)
class FailureMode:
    """A failure an episode may start with: channels set to a size drawn from a declared range.

    Parameters
    ----------
    name : str
        Name used in ``reset(options={"failure": name})``.
    channels : tuple of tuple of str
        Alternatives, one drawn uniformly: each the failure channels set
        together (e.g. one rotor's effectiveness, or the four elevators).
    size : (float, float)
        The uniform range the value set on the channels is drawn from; it
        must lie within each channel's declared range (checked by the
        Simulation when the failure is scheduled).
    description : str
    values : tuple of float, optional
        For a channel that takes only some values (a runaway's direction,
        a separation): the size is one of them, drawn uniformly.
    """

    name: str
    channels: tuple
    size: tuple
    description: str = ""
    values: tuple = ()

    def __post_init__(self):
        what = f"failure mode {self.name!r}"
        if not isinstance(self.name, str) or not self.name:
            raise ParameterError(f"failure mode name {self.name!r}: a non-empty string")
        # alternatives of channel sets: a flat tuple of names (or a name) would be read letter by letter
        if isinstance(self.channels, str) or not self.channels or any(
                isinstance(alt, str) or not alt or any(not isinstance(c, str) for c in alt) for alt in self.channels):
            raise ParameterError(f"{what}: channels {self.channels!r} must be alternatives, each a tuple of "
                                 f"channel names, e.g. (('failures/rotor[1]/effectiveness',),)")
        if isinstance(self.size, str) or len(self.size) != 2:
            raise ParameterError(f"{what}: size {self.size!r} must be a (low, high) range")
        lo, hi = (check_real(f"{what} size", v) for v in self.size)
        if not lo <= hi:
            raise ParameterError(f"{what}: size range {self.size} has its low end above its high end")
        for v in self.values:
            check_real(f"{what} value", v, "", lo, hi)


class _Held(Law):
    """The agent's action, held between its steps and written to the commands it names."""

    def __init__(self, names, rate_hz, action):
        self.commands, self.rate_hz, self._action = tuple(names), float(rate_hz), action

    def step(self, t, m):
        return dict(zip(self.commands, self._action))

    @vector_step_of(step, per_instance=True)
    def step_vector(self, t, v):
        return self._action


class _Offset(Law):
    """Inputs no baseline law commands, in residual mode: their start value plus the action, bounded."""

    def __init__(self, names, rate_hz, action, index, start, low, high):
        self.commands, self.rate_hz = tuple(names), float(rate_hz)
        self._action, self._index, self._start = action, list(index), list(start)
        self._low, self._high = list(low), list(high)

    def step(self, t, m):
        return dict(zip(self.commands, self.step_vector(t, ())))

    @vector_step_of(step, per_instance=True)
    def step_vector(self, t, v):
        a = self._action
        return [min(h, max(lo, s + a[k])) for k, s, lo, h in zip(self._index, self._start, self._low, self._high)]


class _Residual(Law):
    """A baseline law with the agent's action added to its commands (then bounded as the commands are)."""

    def __init__(self, base, names, action, low, high):
        from ..sim.simulation import _vector_step, law_reset_measures

        self.base, self._action = base, action
        self.measures, self.commands, self.logs = tuple(base.measures), tuple(base.commands), tuple(base.logs)
        self.reset_measures = law_reset_measures(base)
        self.rate_hz = base.rate_hz
        self._index = [(self.commands.index(n), k, float(low[k]), float(high[k]))
                       for k, n in enumerate(names) if n in self.commands]
        self._vector = _vector_step(base)

    def reset(self, t0, m):
        self.base.reset(t0, m)

    def step(self, t, m):
        return dict(zip(self.commands + self.logs, self.step_vector(t, [m[n] for n in self.measures])))

    @vector_step_of(step, per_instance=True)
    def step_vector(self, t, v):
        if self._vector:
            out = list(self.base.step_vector(t, v))
        else:
            d = self.base.step(t, dict(zip(self.measures, v)))
            out = [d[n] for n in self.commands] + [d.get(n, math.nan) for n in self.logs]
        a = self._action
        for i, k, lo, hi in self._index:
            x = out[i] + a[k]
            out[i] = lo if x < lo else (hi if x > hi else x)
        return out


class AfcsEnv(gym.Env, metaclass=ABCMeta):
    """Base of the AFCS Lab environments (see the module docstring and docs/gym.md).

    Parameters
    ----------
    residual_to : {None, "baseline"}
        None: the action is the commands themselves. ``"baseline"``: the
        action is added to what the vehicle's baseline laws command; its
        space is the residual's bounds.
    failures : sequence of str or FailureMode, optional
        The failure modes drawn from at reset (default: all of the
        environment's), or ``()`` for none. A :class:`FailureMode` of the
        caller's own (e.g. a narrower size range) is checked against the
        vehicle's declared failure channels and their ranges.
    no_failure_probability : float
        Probability that an episode has no failure, in [0, 1].
    render_mode : None
        No rendering (the time histories are :meth:`result`).
    """

    metadata = {"render_modes": []}
    #: The vehicle whose failure channels the failure modes set (None: the environment's own kind).
    vehicle = None
    observations: tuple = ()
    actions: tuple = ()
    residual_bounds: tuple = ()
    failures: tuple = ()
    failure_time: tuple = (1.0, 5.0)
    control_hz: float = 50.0
    episode_s: float = 10.0

    def __init__(self, residual_to=None, failures=None, no_failure_probability=0.0, render_mode=None):
        if residual_to not in (None, "baseline"):
            raise ParameterError(f"residual_to {residual_to!r}: None (direct commands) or 'baseline'")
        if render_mode is not None:
            raise ParameterError(f"render_mode {render_mode!r}: these environments do not render")
        check_real("no_failure_probability", no_failure_probability, "", 0.0, 1.0)
        if isinstance(failures, (str, FailureMode)):
            raise ParameterError(f"failures {failures!r}: a sequence of failure names or FailureModes")
        known = {f.name: f for f in type(self).failures}
        modes = []
        for n in (list(known) if failures is None else list(failures)):
            if isinstance(n, FailureMode):         # a distribution of the user's own
                known[n.name] = n
                modes.append(n)
            elif n in known:
                modes.append(known[n])
            else:
                raise UnknownNameError("failure", n, sorted(known))
        self._check_declared(modes)
        self.residual_to, self.render_mode = residual_to, render_mode
        self.failure_modes = tuple(modes)
        self._known_failures = known
        self.no_failure_probability = float(no_failure_probability)
        lo = np.array([c.low for c in self.observations], dtype=np.float64)
        hi = np.array([c.high for c in self.observations], dtype=np.float64)
        self._obs_low, self._obs_high = lo, hi
        self.observation_space = gym.spaces.Box(lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32)
        if residual_to is None:
            alo = np.array([c.low for c in self.actions])
            ahi = np.array([c.high for c in self.actions])
        else:
            alo = -np.array(self.residual_bounds, dtype=float)
            ahi = np.array(self.residual_bounds, dtype=float)
        self.action_space = gym.spaces.Box(alo.astype(np.float32), ahi.astype(np.float32), dtype=np.float32)
        self._cmd_low = np.array([c.low for c in self.actions])
        self._cmd_high = np.array([c.high for c in self.actions])
        self._action = [0.0] * len(self.actions)
        self._obs_names = tuple(c.name for c in self.observations)
        self._act_names = tuple(c.name for c in self.actions)
        self._run = None
        self._sim = None

    def _check_declared(self, modes):
        """Every mode's channels are the vehicle's failure channels and its size range lies within each
        one's declared range (systems/<vehicle>-failures.xml), or the mode is refused here, not at a reset."""
        if self.vehicle is None:
            return
        from ..sim.failures import failure_channels
        from ..vehicles import get_vehicle

        declared = failure_channels(get_vehicle(self.vehicle))
        for mode in modes:
            for alt in mode.channels:
                for ch in alt:
                    if ch not in declared:
                        raise UnknownNameError("failure channel", ch, list(declared))
                    d = declared[ch]
                    if not d.min <= mode.size[0] <= mode.size[1] <= d.max:
                        raise ParameterError(f"failure {mode.name!r}: its size range [{mode.size[0]:g}, "
                                             f"{mode.size[1]:g}] is outside {ch}'s declared range "
                                             f"[{d.min:g}, {d.max:g}]")

    # -- what a subclass provides ---------------------------------------------
    @abstractmethod
    def _build(self):
        """A fresh Simulation for an episode and its baseline laws: ``(sim, [law, ...])``."""

    @abstractmethod
    def _reward(self, values, action):
        """Reward terms at an env step from the observed `values` (name -> SI) and the action."""

    def _initial_action(self, sim):
        """Direct commands at the start (the trim): the action held until the first step."""
        return [sim.get(c.name) for c in self.actions]

    # -- Gymnasium API --------------------------------------------------------
    def _draw_failure(self, options):
        rng = self.np_random
        options = dict(options or {})
        unknown = set(options) - {"failure", "size", "time", "channels"}
        if unknown:
            raise ParameterError(f"unknown reset option(s) {', '.join(sorted(unknown))}: "
                                 "failure, size, time, channels")
        if "failure" in options:
            name = options["failure"]
            if name is None:
                return None
            if name not in self._known_failures:
                raise UnknownNameError("failure", name, sorted(self._known_failures))
            mode = self._known_failures[name]
        else:
            if not self.failure_modes or rng.random() < self.no_failure_probability:
                return None
            mode = self.failure_modes[int(rng.integers(len(self.failure_modes)))]
        lo, hi = mode.size
        if "size" in options:
            size = check_real(f"failure {mode.name!r} size", options["size"], "", lo, hi)
        elif mode.values:
            size = float(mode.values[int(rng.integers(len(mode.values)))])
        else:
            size = float(lo + (hi - lo) * rng.random())
        if mode.values and size not in mode.values:
            raise ParameterError(f"failure {mode.name!r}: size {size!r} is not one of {mode.values}")
        t_lo, t_hi = self.failure_time
        if "time" in options:
            t = check_real("failure time", options["time"], "s", 0.0, self.episode_s, open_high=True)
        else:
            t = float(t_lo + (t_hi - t_lo) * rng.random())
        if "channels" in options:
            channels = tuple(options["channels"])
            if channels not in mode.channels:
                raise ParameterError(f"failure {mode.name!r}: channels {channels} not among "
                                     f"{', '.join(map(str, mode.channels))}")
        else:
            channels = mode.channels[int(rng.integers(len(mode.channels)))]
        return {"name": mode.name, "channels": channels, "size": size, "time": t}

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        failure = self._draw_failure(options)
        sim, baseline = self._build()
        self._action[:] = [0.0] * len(self.actions)
        names = [c.name for c in self.actions]
        if self.residual_to is None:
            # the agent flies alone: no baseline law, every other input at its start value
            self._action[:] = self._initial_action(sim)
            self._add_law(sim, _Held(names, self.control_hz, self._action))
        else:
            covered = set()
            for law in baseline:
                self._add_law(sim, _Residual(law, names, self._action, self._cmd_low, self._cmd_high))
                covered |= set(law.commands)
            # an input no baseline law commands: its start value is the baseline, the action on top
            free = [k for k, n in enumerate(names) if n not in covered]
            if free:
                start = self._initial_action(sim)
                self._add_law(sim, _Offset([names[k] for k in free], self.control_hz, self._action, free,
                                           [start[k] for k in free], self._cmd_low[free], self._cmd_high[free]))
        if failure is not None:
            self._schedule(sim, failure)
        self._sim, self._failure = sim, failure
        self._run, self._steps, self._read = self._start(sim)
        self._n = 0
        self._max_steps = int(round(self.episode_s * self.control_hz))
        obs, values = self._observe()
        return obs, self._info(values, None, {})

    # -- how an episode's simulation is driven (a coupled pair overrides these) --
    def _add_law(self, sim, law):
        """Put a law (the agent's, or a baseline law carrying it) into the episode's closed loop."""
        sim.add_law(law)

    def _schedule(self, sim, failure):
        """Schedule the drawn failure (:meth:`_draw_failure`'s dict): its channels set at its time."""
        from ..sim.events import Event

        sim.add_event(Event(failure["time"], dict.fromkeys(failure["channels"], failure["size"]),
                            label=failure["name"]))

    def _start(self, sim):
        """Start the episode: ``(run, steps, read)``.

        `run` has ``t`` (s), ``advance(steps)`` and ``check()`` (the stop
        reason or None) as :class:`afcs.sim.simulation.Run`; `steps` is the
        JSBSim steps of an env step; ``read()`` the observations' SI values,
        a list in the order of :attr:`observations`.
        """
        steps = sim._divisor(self.control_hz, "control rate")
        run = sim.start(record_hz=self.control_hz)
        return run, steps, sim.reader([c.name for c in self.observations])

    def _result(self, run):
        """The episode's time histories so far, from its `run`."""
        return run.result()

    def _observe(self):
        raw = self._read()
        values = dict(zip(self._obs_names, raw))
        # clipped in float32 against the space's own float32 bounds: the observation lies in the space
        obs = np.array(raw, dtype=np.float32)
        np.maximum(obs, self.observation_space.low, out=obs)
        np.minimum(obs, self.observation_space.high, out=obs)
        return obs, values

    def _info(self, values, reason, terms):
        failure = None if self._failure is None else dict(self._failure)     # a new info every call
        return {"t": self._run.t, "reason": reason, "failure": failure, "reward_terms": terms,
                "observation_names": self._obs_names, "action_names": self._act_names, "values": values}

    def step(self, action):
        if self._run is None:
            raise ParameterError("call reset() before step()")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ParameterError(f"action of shape {a.shape}, expected {self.action_space.shape} "
                                 f"({', '.join(c.name for c in self.actions)})")
        if not np.all(np.isfinite(a)):
            raise ParameterError(f"action {a.tolist()} is not finite")
        a = np.minimum(np.maximum(a, self.action_space.low), self.action_space.high)
        self._action[:] = a.tolist()
        reason = self._run.advance(self._steps) or self._run.check()
        self._n += 1
        obs, values = self._observe()
        terms = self._reward(values, a)
        if reason:
            terms["termination"] = self._termination_penalty()
        reward = float(sum(terms.values()))
        terminated = reason is not None
        truncated = not terminated and self._n >= self._max_steps
        return obs, reward, terminated, truncated, self._info(values, reason, terms)

    def _termination_penalty(self):
        """What stopping early costs: the worst reward rate for the rest of the episode."""
        return -self.worst_rate * (self._max_steps - self._n) / self.control_hz

    #: Largest penalty per second of flight (what a terminated episode is charged per second left).
    worst_rate = 1.0

    def result(self):
        """The episode's time histories so far (a :class:`afcs.sim.SimResult`, recorded at the control rate)."""
        if self._run is None:
            raise ParameterError("no episode yet: call reset()")
        return self._result(self._run)
