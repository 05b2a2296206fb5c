"""The Simulation: one JSBSim FGFDMExec, laws at their own rates, events, records.

Configure, then run::

    sim = Simulation("QballX4", dt=1/400)      # loads the model
    sim.set_initial(h=1.0)                      # SI initial conditions
    sim.set("pwm1", 0.0286)                     # initial commands (trimmed lags)
    sim.add_law(law)                            # a Law at its own rate
    sim.add_event(Event(10.0, {"failures/rotor[4]/effectiveness": 0.75}))
    result = sim.run(20.0)                      # -> SimResult

Signals are bound once to property nodes; laws see SI names only.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
from itertools import repeat
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import AfcsError, ModelLoadError, ParameterError, PropertyError, SimulationDiverged, UnknownNameError
from .events import Event  # noqa: F401  (re-exported: afcs.sim.simulation.Event)
from .results import SimResult
from ..root import jsbsim_root
from ..units import FT, SLUG, SLUG_FT2
from .conditions import default_conditions
from .failures import failure_channels
from ..vehicles import get_vehicle

# JSBSim prints a banner and loading chatter unless told otherwise; it reads
# this variable when an FGFDMExec is created.
os.environ.setdefault("JSBSIM_DEBUG", "0")
import jsbsim  # noqa: E402


#: Recording rate of a run unless told otherwise, Hz (the nearest whole divisor of the JSBSim rate).
DEFAULT_RECORD_HZ = 50.0


class _Bound:
    """A signal bound to its node: SI value = raw * scale + offset."""

    __slots__ = ("name", "node", "get", "set", "scale", "offset", "signal")

    def __init__(self, name, node, scale, offset, signal=None):
        self.name, self.node, self.scale, self.offset = name, node, scale, offset
        self.get, self.set = node.get_double_value, node.set_double_value
        self.signal = signal

    def read(self):
        return self.get() * self.scale + self.offset

    def write(self, value):
        self.set((value - self.offset) / self.scale)


def _si_terms(items, ns):
    """Source of ``getter() * scale + offset`` for each (getter, scale, offset), the getters bound in `ns`.

    A scale of 1 and an offset of 0 are left out, the others written as literals (or bound in `ns`
    when not finite): the loop reads every signal of the recorder and of each law this way, in half
    the time of a comprehension over the tuples.
    """
    terms = []
    for g, scale, offset in items:
        name = f"g{len(ns)}"
        ns[name] = g
        term = f"{name}()"
        if scale != 1.0:
            term = f"{term} * {_constant(scale, ns)}"
        if offset != 0.0:
            term = f"{term} + {_constant(offset, ns)}"
        terms.append(term)
    return terms


def _constant(value, ns):
    """`value` as a literal of generated source, or a name bound in `ns` when it has none (inf, nan)."""
    if math.isfinite(value):
        return repr(float(value))
    name = f"c{len(ns)}"
    ns[name] = float(value)
    return name


def _compiled_list(items):
    """A function of no arguments returning ``[g() * s + o, ...]`` for (getter, scale, offset) `items`."""
    ns = {}
    return eval("lambda: [" + ", ".join(_si_terms(items, ns)) + "]", ns)  # noqa: S307 (our own source)


def _vector_step(law):
    """Whether the Simulation may call ``law.step_vector`` in place of ``law.step``.

    Yes when its class marks it as its step on sequences (:func:`afcs.laws.base.vector_step_of`),
    the law's ``step`` is still that one (not replaced by a subclass, on the class or on the
    instance) and its measures, commands and logs are the class's (not extended per instance),
    unless the mark says its vector step follows the instance's.
    """
    cls = type(law)
    vec = getattr(cls, "step_vector", None)
    if vec is None or "step" in vars(law) or getattr(vec, "stands_for", None) is not getattr(cls, "step", None):
        return False
    if getattr(vec, "per_instance", False):
        return True
    owner = next(c for c in cls.__mro__ if "step_vector" in c.__dict__)
    return all(tuple(getattr(law, a)) == tuple(getattr(owner, a)) for a in ("measures", "commands", "logs"))


def law_reset_measures(law):
    """A law's :attr:`~afcs.laws.Law.reset_measures` (a tuple of names; none when it has none).

    Raises
    ------
    afcs.ParameterError
        If they are not a sequence of names.
    """
    names = getattr(law, "reset_measures", ())
    if not isinstance(names, (tuple, list)) or not all(isinstance(n, str) for n in names):
        from ..errors import ParameterError

        raise ParameterError(f"law {type(law).__name__}: reset_measures {names!r} is not a sequence of names")
    return tuple(names)


def _compiled_law_step(law, vector, meas, cmds, sensors):
    """A function of `t` that steps `law` on its measurements and writes its commands; returns its result.

    The law's measurements are read, and its commands written, through generated expressions
    (:func:`_si_terms`); a law with a vector step gets a list and returns a sequence, any other a
    dict in and a dict out. A vector step with :attr:`afcs.laws.Law.brief_measures` gets only that
    many of its first measurements while the law's ``brief`` is true (not through sensors, which
    measure every signal at every step).
    """
    ns = {"law": law, "AfcsError": AfcsError, "name": type(law).__name__}
    items = [(b.get, b.scale, b.offset) for b in meas]
    terms = _si_terms(items, ns)
    names = tuple(b.name for b in meas)
    if sensors is not None:
        ns["measure"], ns["names"] = sensors.measure, names
        arg = "[" + ", ".join(terms) + "]"
        arg = f"measure({arg})" if vector else f"dict(zip(names, measure({arg})))"
    else:
        arg = ("[" + ", ".join(terms) + "]") if vector else ("{" + ", ".join(
            f"{n!r}: {t}" for n, t in zip(names, terms)) + "}")
        brief = getattr(law, "brief_measures", 0)
        if vector and 0 < brief < len(terms):
            # a law that says its next step needs only its first measurements gets only those read
            arg = f"[{', '.join(terms[:brief])}] if law.brief else {arg}"
    ns["step"] = law.step_vector if vector else law.step
    lines = ["def law_step(t):", f"    res = step(t, {arg})", "    try:"]
    for i, b in enumerate(cmds):
        w = f"w{len(ns)}"
        ns[w] = b.set
        v = f"res[{i}]" if vector else f"res[{b.name!r}]"
        if b.offset != 0.0:
            v = f"({v} - {_constant(b.offset, ns)})"
        if b.scale != 1.0:
            v = f"{v} / {_constant(b.scale, ns)}"
        lines.append(f"        {w}({v})")
    lines += ["        return res",
              "    except KeyError as exc:",
              "        raise AfcsError(f'law {name} did not return command {exc}') from None",
              "    except IndexError:",
              "        raise AfcsError(f'law {name} returned {len(res)} values, not its commands and logs') from None",
              "    except TypeError:",
              "        raise AfcsError(f'law {name} returned {res!r}, not a dict') from None"]
    exec("\n".join(lines), ns)  # noqa: S102 (our own source)
    return ns["law_step"]


def _inside(term, lo, hi, ns):
    """Source testing ``lo < term < hi``: a NaN is outside, and so is an infinite value where a bound is
    infinite (the envelopes of several conditions merge into one: NotANumber's -inf..inf must keep an
    infinite height outside where GroundImpact's bound below it is the one kept)."""
    return f"{_constant(lo, ns)} < {term} < {_constant(hi, ns)}"


def _envelopes(conds, envelope):
    """``(bounds, with_, without)``: the intersection of the conditions' envelopes (``envelope(cond)``:
    signal -> open interval, or None), per signal, and the conditions that have one and that have none."""
    bounds, with_, without = {}, [], []
    for cond in conds:
        env = envelope(cond)
        if not env:
            without.append(cond)
            continue
        with_.append(cond)
        for name, (lo, hi) in env.items():
            a, b = bounds.get(name, (-math.inf, math.inf))
            bounds[name] = (max(a, lo), min(b, hi))
    return bounds, with_, without


def _compiled_quiet(conds, index):
    """``(quiet, always)``: ``quiet(row)`` is true while every recorded signal of the conditions with a
    sample envelope lies inside it (none of them can fire on that row); `always` lists the conditions
    without one, which are checked on every row."""
    bounds, _, always = _envelopes(conds, lambda c: c.sample_envelope())
    ns = {}
    tests = [_inside(f"row[{index[n]}]", lo, hi, ns) for n, (lo, hi) in bounds.items()]
    return eval("lambda row: " + (" and ".join(tests) or "True"), ns), always  # noqa: S307 (our own source)


def _compiled_advance(run, watch):
    """A function ``advance(n)`` stepping JSBSim `n` times, watching each step's signals.

    It returns 0 after `n` steps inside every envelope, or the number of steps done when a watched
    signal (getter, scale, offset, low, high) left its open interval (low < value < high), which is
    checked as a generated expression (an infinite bound left out).
    """
    ns = {"run": run}
    tests = []
    for g, scale, offset, lo, hi in watch:
        tests.append("not " + _inside(_si_terms([(g, scale, offset)], ns)[0], lo, hi, ns))
    if not tests:
        src = "def advance(n):\n    for _ in repeat(None, n):\n        run()\n    return 0"
        ns["repeat"] = repeat
    else:
        src = ("def advance(n):\n    for i in range(n):\n        run()\n"
               f"        if {' or '.join(tests)}:\n            return i + 1\n    return 0")
    exec(src, ns)  # noqa: S102 (our own source)
    return ns["advance"]


class _Segments:
    """A run's compiled segments (:mod:`afcs.sim.native`): the arrays, and the laws' segment now."""

    #: Rows a call of the composed module's ``run`` fills at most (a sample a row).
    ROWS = 256

    def __init__(self, io, laws, divs):
        from .native import compose

        self.io, self.laws, self._compose = io, list(zip(laws, divs)), compose
        self.rows = np.zeros((self.ROWS, len(io.row)))

    def spec(self, span):
        """``(module, states)`` for the instant the run is at and the `span` JSBSim steps after it (the
        composed module: :func:`afcs.sim.native.compose`), or None to take the instant in the
        interpreter (a law gives no kernel there, or none that deep)."""
        kernels, states = [], ()
        for law, div in self.laws:
            got = law.native_step(span // div + 1)
            if got is None:
                return None
            kernels.append((got[0], len(got[1])))
            states += tuple(got[1])
        return self._compose(tuple(kernels)), states


def _take_outputs(law_out, views):
    """Before a compiled call: the laws' last outputs (commands and logs) of an interpreted step copied
    into the segments' views of them, which then stand for them."""
    for li, view in enumerate(views):
        if law_out[li] is not view:
            view[:] = law_out[li]
            law_out[li] = view


def _owner(cls, attr):
    return next((c for c in cls.__mro__ if attr in c.__dict__), None)


def native_refusal(law):
    """Why a law's :meth:`~afcs.laws.base.Law.native_step` may not stand for its step in a compiled
    segment (a sentence), or None: its class must give it beside the ``step_vector`` the loop would
    call, neither replaced on the instance. (Sensors, the Simulation's, are checked apart.)"""
    cls = type(law)
    if not _vector_step(law) or "native_step" in vars(law) or "step_vector" in vars(law) or (
            _owner(cls, "native_step") is not _owner(cls, "step_vector")):
        # (the base class's native_step, which gives none, is not a step_vector's class's)
        return f"{cls.__name__} gives no compiled step of the step the loop would call"
    return None


def _native_segments(sim, t0, watch, rec, conds):
    """``(segments, None)`` when the run's loop can be compiled (:mod:`afcs.sim.native`), else
    ``(None, why not)``: every law passes :func:`native_refusal` and has no sensors. (A law with brief
    measurements gets all of them at every step in a segment.)"""
    if not isinstance(sim.native_loop, (bool, np.bool_)):
        raise ParameterError(f"Simulation.native_loop must be True or False, got {sim.native_loop!r}")
    if not sim.native_loop:
        return None, "Simulation.native_loop is off"
    for law, div, meas, cmds, sensors in sim._laws:
        cls = type(law)
        if sensors is not None:
            return None, f"{cls.__name__} measures through sensors"
        why = native_refusal(law)
        if why:
            return None, why
    from . import native

    why = native.unavailable() or native.segments_unwritable()
    if why:
        return None, why
    laws, starts, at = [], [], 0
    for law, div, meas, cmds, _ in sim._laws:
        n_out = len(law.commands) + len(law.logs)
        laws.append((div, [(b.node, b.scale, b.offset) for b in meas], [(b.node, b.scale, b.offset) for b in cmds],
                     n_out))
        starts.append(at)
        at += n_out
    logs = [starts[li] + len(sim._laws[li][0].commands) + tuple(sim._laws[li][0].logs).index(key)
            for _, li, key in rec["logs"]]
    tests, _, _ = _envelopes(conds, lambda c: c.sample_envelope())
    try:
        io = native.Io(sim.fdm, t0, sim.dt, laws, [(b.node, b.scale, b.offset, lo, hi) for b, lo, hi in watch],
                       rec["nodes"], logs, [(rec["index"][n], lo, hi) for n, (lo, hi) in tests.items()])
    except RuntimeError as exc:
        return None, str(exc)
    return _Segments(io, [law for law, *_ in sim._laws], [div for _, div, *_ in sim._laws]), None


class Simulation:
    """Run one vehicle model in JSBSim with control laws, events and termination.

    Parameters
    ----------
    vehicle : str
        Vehicle name (see ``afcs list``).
    dt : float, optional
        JSBSim integration step, s (default 1/400). Set before the model loads,
        because JSBSim fixes filter and actuator coefficients at load.
    root : path-like, optional
        JSBSim root; default :func:`afcs.jsbsim_root`.

    Raises
    ------
    afcs.UnknownNameError
        Unknown vehicle.
    afcs.ModelLoadError
        The model file is missing or does not load (the path is in the message).
    """

    #: Callables ``f(simulation)`` run once when each Simulation starts its
    #: first run: how a stream (afcs.stream.streaming) joins runs it did not
    #: build, e.g. a scenario's.
    observers = []

    #: Whether a run may step JSBSim and its law in compiled segments between samples
    #: (:mod:`afcs.sim.native`; the same results bit for bit). Off for one simulation with
    #: ``sim.native_loop = False``, for a process with ``AFCS_NATIVE_LOOP=0``.
    native_loop = True


    def __init__(self, vehicle, dt=1.0 / 400.0, root=None):
        if not (dt > 0 and math.isfinite(dt)):
            raise AfcsError(f"dt must be a positive number of seconds, got {dt!r}")
        self.vehicle = get_vehicle(vehicle) if isinstance(vehicle, str) else vehicle
        self.root = Path(root) if root is not None else jsbsim_root()
        self.dt = float(dt)
        self.fdm = self._load()
        self._pm = self.fdm.get_property_manager()
        self._bound = {}
        self._laws = []
        self._events = []
        self._conditions = list(default_conditions(self.vehicle))
        self._failures = None
        self._initialized = False

    # -- loading and binding -------------------------------------------------

    def _load(self):
        name = self.vehicle.name
        path = self.root / "aircraft" / name / f"{name}.xml"
        if not path.is_file():
            raise ModelLoadError(f"model {name!r} not found", path)
        fdm = jsbsim.FGFDMExec(str(self.root))
        fdm.set_debug_level(0)
        fdm.set_dt(self.dt)
        try:
            ok = fdm.load_model(name)
        except Exception as exc:  # JSBSim raises its own types for bad XML
            raise self._model_error(exc, "failed to load") from None
        if not ok:
            raise ModelLoadError(f"model {name!r} failed to load", path)
        return fdm

    def _model_error(self, exc, what):
        """A JSBSim exception as a ModelLoadError that says where in the model's files the thing it
        names is (JSBSim prints the file and line, but its exception carries neither)."""
        name = self.vehicle.name
        msg = " ".join(str(exc).split())
        needle = None
        for pattern in (r"property (\S+) does not exist", r"got: (.+)$"):
            found = re.search(pattern, msg)
            if found:
                needle = found.group(1).strip()
                break
        where = []
        if needle:
            files = sorted((self.root / "aircraft" / name).glob("*.xml"))
            files += sorted((self.root / "systems").glob("*.xml")) + sorted((self.root / "engine").glob("*.xml"))
            for f in files:
                try:
                    lines = f.read_text(errors="replace").splitlines()
                except OSError:
                    continue
                for i, line in enumerate(lines, 1):
                    if f">{needle}<" in line or f'"{needle}"' in line:
                        where.append(f"{f.relative_to(self.root)}:{i}")
        at = f" (at {', '.join(where[:3])})" if where else ""
        return ModelLoadError(f"model {name!r} {what}: {msg}{at}", self.root / "aircraft" / name / f"{name}.xml")

    def node(self, prop):
        """Return the property node of `prop`; PropertyError if it does not exist.

        JSBSim silently creates a property on a mistyped write; binding through
        this method never does.
        """
        node = self._pm.get_node(prop, False)
        if node is None:
            raise PropertyError(prop, self.vehicle.name)
        return node

    def _bind(self, name):
        """Bind a signal name or a property path, once."""
        b = self._bound.get(name)
        if b is not None:
            return b
        if name in self.vehicle.all_signals:
            sig = self.vehicle.all_signals[name]
            node = self.node(sig.prop)
            scale = sig.scale(self.fdm) if callable(sig.scale) else float(sig.scale)
            b = _Bound(name, node, scale, 0.0, sig)
            if self._initialized and sig.origin:
                b.offset = -node.get_double_value() * scale
        elif "/" in name:
            b = _Bound(name, self.node(name), 1.0, 0.0)
        else:
            raise UnknownNameError("signal", name, sorted(self.vehicle.all_signals))
        self._bound[name] = b
        return b

    # -- configuration -------------------------------------------------------

    @property
    def failure_channels(self):
        """Failure channels of the vehicle: property -> FailureChannel."""
        if self._failures is None:
            self._failures = failure_channels(self.vehicle, self.root)
        return self._failures

    def set_initial(self, *, lat=0.0, lon=0.0, h=None, terrain=0.0, phi=0.0, theta=0.0,
                    psi=0.0, u=0.0, v=0.0, w=0.0, p=0.0, q=0.0, r=0.0):
        """Set the initial conditions, SI.

        Parameters
        ----------
        lat, lon : float
            Geodetic latitude and longitude, rad.
        h : float, optional
            Height of the centre of mass above ground, m. Default: resting on
            the ground (the vehicle's resting height).
        terrain : float
            Terrain elevation above sea level, m.
        phi, theta, psi : float
            Euler angles, rad.
        u, v, w : float
            Body-axis velocities relative to the ground, m/s.
        p, q, r : float
            Body rates, rad/s.
        """
        if self._initialized:
            raise AfcsError("initial conditions must be set before the run starts")
        h = self.vehicle.resting_height if h is None else h
        values = {
            "ic/lat-geod-rad": lat, "ic/long-gc-rad": lon, "ic/terrain-elevation-ft": terrain / FT,
            "ic/h-agl-ft": h / FT, "ic/phi-rad": phi, "ic/theta-rad": theta, "ic/psi-true-rad": psi,
            "ic/u-fps": u / FT, "ic/v-fps": v / FT, "ic/w-fps": w / FT,
            "ic/p-rad_sec": p, "ic/q-rad_sec": q, "ic/r-rad_sec": r,
        }
        for prop, val in values.items():
            if not math.isfinite(val):
                raise AfcsError(f"initial condition {prop} = {val!r} is not finite")
            self.node(prop).set_double_value(float(val))

    def set_trim(self, trim):
        """Start from a trim of the compiled model (:func:`afcs.model.trim`).

        Writes its state as the initial conditions and its inputs and
        parameters (failure channels, mass, flaps...) as property values, so
        the run starts in equilibrium; lags and actuators start on their
        inputs, and system states JSBSim cannot set (its integrators) start
        through the vehicle's initial-value parameters
        (:attr:`afcs.vehicles.Vehicle.state_ics`). Wind in the trim is
        set after initialisation (JSBSim clears it there).

        Parameters
        ----------
        trim : afcs.model.TrimResult
            A trim of this vehicle.
        """
        from ..model.check import write_trim

        if self._initialized:
            raise AfcsError("a trim must be set before the run starts")
        if trim.model.vehicle != self.vehicle.name:
            raise AfcsError(f"trim of {trim.model.vehicle} given to a simulation of {self.vehicle.name}")
        # a failure channel goes in range-checked, whatever made the trim
        for name, value in zip(trim.model.params, trim.p):
            ch = self.failure_channels.get(name)
            if ch is not None:
                ch.check(value)
        self._trim_wind = write_trim(self.fdm, trim)
        self._trim = trim

    def set(self, name, value):
        """Write a signal (SI), a failure channel (range-checked) or a property (raw).

        Raises
        ------
        afcs.UnknownNameError, afcs.PropertyError, afcs.FailureChannelError
        """
        if name.startswith("failures/"):
            self.set_failure(name, value)
            return
        b = self._bind(name)
        if b.signal is not None and not b.signal.writable:
            raise AfcsError(f"signal {name!r} is read-only (property {b.signal.prop})")
        try:
            value = float(value)
        except (TypeError, ValueError):
            raise AfcsError(f"{name} = {value!r}: not a number") from None
        if not math.isfinite(value):
            raise AfcsError(f"{name} = {value!r}: must be finite")
        b.write(value)

    def get(self, name):
        """Read a signal (SI) or a property (raw)."""
        return self._bind(name).read()

    def set_failure(self, channel, value):
        """Set a failure channel, e.g. ``("failures/rotor[4]/effectiveness", 0.75)``.

        Raises
        ------
        afcs.FailureChannelError
            Unknown channel, or a value out of its range.
        """
        from ..errors import FailureChannelError

        ch = self.failure_channels.get(channel)
        if ch is None:
            known = ", ".join(self.failure_channels) or "none"
            raise FailureChannelError(
                f"unknown failure channel {channel!r} for {self.vehicle.name}; known: {known}")
        self._bind(channel).write(ch.check(value))

    def add_law(self, law, sensors=None):
        """Add a control law; it runs every ``1/law.rate_hz`` s.

        Parameters
        ----------
        law : afcs.laws.Law
        sensors : afcs.sim.sensors.SensorSuite, optional
            The sensors the law flies on: every signal it measures comes
            through them (noise, bias, delay) instead of from the truth.

        Raises
        ------
        afcs.AfcsError
            If the law's period is not a whole number of JSBSim steps (and it is not
            ``rate_free``).
        afcs.UnknownNameError
            If it measures or commands an unknown signal.
        afcs.ParameterError
            If `sensors` has no sensor for a signal the law measures.
        """
        div = self._law_divisor(law)
        brief = getattr(law, "brief_measures", 0)
        if isinstance(brief, bool) or not isinstance(brief, int) or not 0 <= brief <= len(law.measures):
            from ..errors import ParameterError

            raise ParameterError(f"law {type(law).__name__}: brief_measures {brief!r} is not a count of its "
                                 f"{len(law.measures)} measurements")
        if sensors is not None:
            lost = sensors.missing(law.measures)
            if lost:
                from ..errors import ParameterError

                raise ParameterError(f"law {type(law).__name__} needs {', '.join(lost)}, which no sensor "
                                     f"measures (sensors: {', '.join(g.name for g in sensors.groups) or 'none'})")
            sensors.bind(tuple(law.measures), law.rate_hz)
        meas = [self._bind(n) for n in law.measures]
        for n in law_reset_measures(law):
            self._bind(n)
        cmds = []
        for n in law.commands:
            b = self._bind(n)
            if b.signal is not None and not b.signal.writable:
                raise AfcsError(f"law {type(law).__name__} commands read-only signal {n!r}")
            cmds.append(b)
        self._laws.append((law, div, meas, cmds, sensors))
        if self._initialized:
            law.reset(self.fdm.get_sim_time(), self._first_measurements(law, meas, sensors))
        return law

    def _first_measurements(self, law, meas, sensors):
        """What `law`'s reset is given: its measurements (through its sensors) and its reset_measures."""
        values = [b.read() for b in meas]
        if sensors is not None:
            sensors.reset(values)
            values = sensors.measure(values)
        once = {n: self._bind(n).read() for n in law_reset_measures(law)}
        return {**once, **dict(zip((b.name for b in meas), values))}

    def reader(self, names):
        """A callable returning the current SI values of `names` (signals or property paths) as a list.

        For observers that read only now and then (a stream sending at its own
        rate), instead of having every step's measurements built for them.
        """
        return _compiled_list([(b.get, b.scale, b.offset) for b in (self._bind(n) for n in names)])

    def add_event(self, event):
        """Schedule an :class:`Event` (its keys are checked now)."""
        for key, val in event.set.items():
            if key.startswith("failures/"):
                ch = self.failure_channels.get(key)
                if ch is None:
                    self.set_failure(key, val)  # raises with the known channels
                ch.check(val)
            self._bind(key)
        self._events.append(event)
        self._events.sort(key=lambda e: e.t)

    def add_condition(self, condition):
        """Add a termination condition (see :mod:`afcs.sim.conditions`)."""
        for n in condition.signals:
            self._bind(n)
        self._conditions.append(condition)

    def remove_condition(self, condition):
        """Remove a termination condition added before (e.g. one that marked a point of the run)."""
        self._conditions.remove(condition)

    def clear_conditions(self):
        """Remove all termination conditions, the defaults included."""
        self._conditions = []

    def _law_divisor(self, law):
        """Steps between two calls of `law`. A law with ``rate_free = True`` (no dynamics tied to its
        rate: a pilot's stream) runs at the whole divisor of the JSBSim rate nearest its ``rate_hz``,
        which is set to that rate; any other must ask for a divisor."""
        what = f"law {type(law).__name__}"
        if not getattr(law, "rate_free", False):
            return self._divisor(law.rate_hz, what)
        n = self._divisor(law.rate_hz, what, nearest=True)
        law.rate_hz = 1.0 / (n * self.dt)
        return n

    def _divisor(self, rate_hz, what, nearest=False):
        try:
            ok = float(rate_hz) > 0.0 and math.isfinite(float(rate_hz))
        except (TypeError, ValueError):
            ok = False
        if not ok:
            raise AfcsError(f"{what}: rate {rate_hz!r} Hz must be a positive, finite number")
        steps = 1.0 / (rate_hz * self.dt)
        n = round(steps)
        if nearest:
            return max(1, n)
        if n < 1 or abs(steps - n) > 1e-6 * steps:
            fits = sorted({1.0 / (k * self.dt) for k in (math.floor(steps), math.ceil(steps)) if k >= 1})
            raise AfcsError(
                f"{what}: rate {rate_hz:g} Hz is not the JSBSim rate {1 / self.dt:g} Hz "
                f"divided by a whole number (nearest that fit: {', '.join(f'{r:g} Hz' for r in fits)})")
        return n

    # -- vehicle data in SI --------------------------------------------------

    def mass_properties(self):
        """Mass (kg) and inertia tensor diagonal (kg m^2) of the loaded model.

        JSBSim computes inertia on its first pass: before the run starts this
        applies the initial conditions once (the run applies them again, so
        commands and failures set afterwards still start trimmed).

        Returns
        -------
        dict
            Keys ``mass``, ``ixx``, ``iyy``, ``izz``.
        """
        f = self.fdm
        if not self._initialized:
            f.run_ic()
        return {"mass": f["inertia/mass-slugs"] * SLUG, "ixx": f["inertia/ixx-slugs_ft2"] * SLUG_FT2,
                "iyy": f["inertia/iyy-slugs_ft2"] * SLUG_FT2, "izz": f["inertia/izz-slugs_ft2"] * SLUG_FT2}

    # -- running -------------------------------------------------------------

    def initialize(self):
        """Apply the initial conditions (done by :meth:`run` if needed).

        JSBSim actuators start in steady state with their input on this first
        pass, so commands set beforehand start trimmed.
        """
        if self._initialized:
            return
        f = self.fdm
        f.set_trim_status(True)  # actuators re-initialise on their inputs
        try:
            ok = f.run_ic()
        except jsbsim.BaseError as exc:     # late binding: a property the model reads does not exist
            raise self._model_error(exc, "does not run") from None
        finally:
            f.set_trim_status(False)
        if ok is False:
            raise AfcsError("JSBSim rejected the initial conditions")
        if getattr(self, "_trim", None) is not None:
            from ..model.check import settle_integrators

            settle_integrators(f, self._trim)
        for prop, val in getattr(self, "_trim_wind", {}).items():
            self.node(prop).set_double_value(val)
        self._initialized = True
        for b in self._bound.values():
            if b.signal is not None and b.signal.origin:
                b.offset = -b.get() * b.scale
        for law, _, meas, _, sensors in self._laws:
            law.reset(f.get_sim_time(), self._first_measurements(law, meas, sensors))

    def describe(self):
        """What this simulation flies, in a line: vehicle, laws, and the events still to come.

        Examples
        --------
        >>> from afcs.sim import Event, Simulation
        >>> sim = Simulation("QballX4", dt=1 / 400)
        >>> sim.add_event(Event(10.0, {"failures/rotors/effectiveness": 0.82}, label="18 % thrust loss"))
        >>> sim.describe()
        'QballX4, no law; 18 % thrust loss at 10 s'
        """
        laws = ", ".join(type(law).__name__ for law, *_ in self._laws) or "no law"
        t = self.fdm.get_sim_time() if self._initialized else 0.0
        events = [f"{e.label} at {e.t:g} s" for e in self._events if e.label and e.t >= t]
        return f"{self.vehicle.name}, {laws}" + (f"; {', '.join(events)}" if events else "")

    def run(self, duration, record_hz=None, progress=None, raise_on_stop=False):
        """Run for `duration` seconds, or until a termination condition stops it.

        Parameters
        ----------
        duration : float
            Length of the run, s.
        record_hz : float, optional
            Recording rate, Hz: a whole divisor of the JSBSim rate. Default:
            the divisor nearest 50 Hz (60 Hz on a 120 Hz vehicle).
        progress : callable, optional
            Called as ``progress(t, duration)`` about a hundred times; if it
            has a ``begin`` method, that is called first with
            :meth:`describe`'s text, so that a bar can say what it runs.
        raise_on_stop : bool, optional
            Raise :class:`afcs.SimulationDiverged` (with the partial result)
            instead of returning when a condition stops the run.

        Returns
        -------
        SimResult

        Raises
        ------
        afcs.AfcsError
            For a duration or recording rate that is not a positive number. An
            exception raised during the run (by a law, say) carries the samples
            recorded until then as its ``partial_result`` (a SimResult).
        """
        if not (duration > 0 and math.isfinite(duration)):
            raise AfcsError(f"duration must be a positive number of seconds, got {duration!r}")
        run = self.start(record_hz, progress=progress, duration=duration)
        run.advance(int(round(duration / self.dt)))
        result = run.finish()
        if raise_on_stop and result.reason != "completed":
            raise SimulationDiverged(result.reason, result)
        return result

    def start(self, record_hz=None, progress=None, duration=None):
        """Start a run to be advanced piece by piece (what :meth:`run` does in one go).

        Parameters
        ----------
        record_hz : float, optional
            As for :meth:`run`.
        progress : callable, optional
            As for :meth:`run`; needs `duration`.
        duration : float, optional
            The run's planned length, s, for `progress` only.

        Returns
        -------
        Run
            Advance it with :meth:`Run.advance`, end it with :meth:`Run.finish`.

        Examples
        --------
        >>> from afcs.scenarios.qballx4 import hover_simulation
        >>> sim, geo = hover_simulation()
        >>> run = sim.start()
        >>> run.advance(400), run.t                    # 400 steps of 1/400 s
        (None, 1.0)
        >>> run.finish().reason
        'completed'
        """
        return Run(self, record_hz, progress, duration)

    def _result(self, rows, rec, reason, t, applied):
        df = pd.DataFrame(np.array(rows, dtype=float).reshape(len(rows), len(rec["names"])),
                          columns=rec["names"])
        return SimResult(df, reason, t, applied, self.vehicle.name, self.dt)

    def _watch(self, conds):
        """The signals watched at every step: (bound signal, low, high), one per signal (the
        intersection of the conditions' envelopes), and the conditions they belong to."""
        bounds, watched, _ = _envelopes(conds, lambda c: c.envelope())
        return [(self._bind(name), lo, hi) for name, (lo, hi) in bounds.items()], watched

    def _recorder_columns(self):
        names = ["t"]
        getters, nodes = [], []
        for sname in self.vehicle.all_signals:
            b = self._bind(sname)
            names.append(sname)
            getters.append((b.get, b.scale, b.offset))
            nodes.append((b.node, b.scale, b.offset))
        for ch in self.failure_channels:
            b = self._bind(ch)
            names.append(ch)
            getters.append((b.get, 1.0, 0.0))
            nodes.append((b.node, 1.0, 0.0))
        logs = []
        for li, (law, _, _, _, _) in enumerate(self._laws):
            for key in getattr(law, "logs", ()):
                if key in names:
                    raise AfcsError(f"law {type(law).__name__} logs {key!r}, which is already a column")
                logs.append((len(names), li, key))
                names.append(key)
        index = {n: j for j, n in enumerate(names)}
        return {"names": names, "getters": getters, "nodes": nodes, "logs": logs, "index": index}


class Run:
    """A run in progress: the closed loop of a :class:`Simulation`, advanced a number of steps at a time.

    Made by :meth:`Simulation.start`. Between two calls of :meth:`advance` the
    model rests at an instant whose events, law steps and sample are still to
    come (the next call begins with them), so that a caller can read the state
    and change a law's inputs there: a learning environment sets its action so.

    Attributes
    ----------
    t : float
        Time of the instant the run rests at, s.
    reason : str or None
        Why the run stopped (a condition's reason), or None while it goes on.
    loop_reason : str or None
        Why the run's loop is the interpreter's, or None when JSBSim and its law step in compiled
        segments between samples (:mod:`afcs.sim.native`).
    """

    def __init__(self, sim, record_hz=None, progress=None, duration=None):
        self.sim = sim
        self._rec_div = sim._divisor(DEFAULT_RECORD_HZ if record_hz is None else record_hz, "recording",
                                     nearest=record_hz is None)
        sim.initialize()
        begin = getattr(progress, "begin", None)
        if begin is not None:
            begin(sim.describe())
        if not getattr(sim, "_observed", False):
            sim._observed = True
            for observe in list(Simulation.observers):
                observe(sim)
        self._progress, self._duration = progress, duration
        rec = self._rec = sim._recorder_columns()
        f = sim.fdm
        self._t0 = f.get_sim_time()
        self._k = 0
        self.t = self._t0
        self.reason = None
        self._rows = []
        self._events = list(sim._events)
        self._applied = []
        conds = self._conds = list(sim._conditions)
        self._cond_cols = sorted({(n, rec["index"][n]) for c in conds for n in c.signals})
        laws, law_out, log_terms = [], [], []
        for i, (law, div, meas, cmds, sensors) in enumerate(sim._laws):
            vector = _vector_step(law)
            laws.append((div, _compiled_law_step(law, vector, meas, cmds, sensors)))
            n_cmd = len(law.commands)
            law_out.append(tuple([math.nan] * (n_cmd + len(law.logs))) if vector else {})
            log_terms += [f"out[{i}][{n_cmd + tuple(law.logs).index(key)}]" if vector
                          else f"out[{i}].get({key!r}, nan)" for _, li, key in rec["logs"] if li == i]
        self._laws, self._law_out = laws, law_out
        self._record = _compiled_list(rec["getters"])
        self._logged = eval("lambda out: [" + ", ".join(log_terms) + "]", {"nan": math.nan})  # noqa: S307
        watch, self._watched = sim._watch(conds)
        self._advance = _compiled_advance(f.run, [(b.get, b.scale, b.offset, lo, hi) for b, lo, hi in watch])
        self._native, self.loop_reason = _native_segments(sim, self._t0, watch, rec, conds)
        self._quiet, self._always = _compiled_quiet(conds, rec["index"])
        # the same test on the signals now (Run.check): a row of just the conditions' signals
        now = list(dict.fromkeys([n for n, _ in self._cond_cols] +
                                 [k for c in conds for k in (c.sample_envelope() or {})]))
        read = _compiled_list([(b.get, b.scale, b.offset) for b in (sim._bind(n) for n in now)])
        quiet_now, _ = _compiled_quiet(conds, {n: i for i, n in enumerate(now)})
        self._quiet_now = lambda: quiet_now(read())
        self._base = math.gcd(self._rec_div, *[div for _, div, _, _, _ in sim._laws])

    def _sample(self, t):
        """Record the row at `t` and check the conditions on it; the stop reason or None."""
        row = [t]
        row += self._record()
        row += self._logged(self._law_out)
        self._rows.append(row)
        return self._check_row(t, row, self._quiet(row))

    def _check_row(self, t, row, quiet):
        """The conditions on a recorded `row` at `t`: those without a sample envelope if `quiet` (every
        signal inside the others' envelopes), else all; the stop reason or None."""
        checked = self._always if quiet else self._conds
        if checked:
            values = {n: row[j] for n, j in self._cond_cols}
            for cond in checked:
                msg = cond.check(t, values)
                if msg:
                    return msg
        return None

    def advance(self, steps, final=False):
        """Run `steps` JSBSim steps from the instant the run rests at (its events, laws and sample first).

        Parameters
        ----------
        steps : int
            JSBSim steps, >= 0.
        final : bool, optional
            Also take the instant reached (its events, law steps and a last
            sample), as the end of a run does.

        Returns
        -------
        str or None
            The reason a condition stopped the run (then :attr:`reason` too),
            else None. A stopped run does not advance.
        """
        if self.reason is not None:
            return self.reason
        steps = int(steps)
        if steps < 0:
            raise AfcsError(f"a run advances by a whole number of steps >= 0, got {steps}")
        dt, t0, rec_div, base = self.sim.dt, self._t0, self._rec_div, self._base
        k = self._k
        k_end = k + steps
        events, advance, record, logged, law_out = (self._events, self._advance, self._record, self._logged,
                                                    self._law_out)
        getters, cond_cols, watched = self._rec["getters"], self._cond_cols, self._watched
        laws, native = self._laws, self._native
        if native is not None:
            io = native.io
            ip, fp, meas, out, row, views, rows = io.ip, io.fp, io.meas, io.out, io.row, io.views, native.rows
            from .native import LAW as flags, NOISY, NOT_QUIET, REACHED, SAMPLE, TRIPPED
            always = self._always
            many = rows.shape[0] * rec_div
        progress, duration = self._progress, self._duration
        prog_every = max(base, (int(round(duration / dt)) // 100) // base * base) if progress and duration else 0
        reason = None
        t = t0 + k * dt
        try:
            while True:
                t = t0 + k * dt
                if k == k_end and not final:
                    break
                while events and events[0].t <= t + 0.5 * dt:
                    ev = events.pop(0)
                    for key, val in ev.set.items():
                        self.sim.set(key, val)
                    self._applied.append(ev)
                # (the run's first instant is the interpreter's: a model's JSBSim exception there is
                # reported, where inside a compiled segment it would end the process)
                seg, resumed = None, False
                if native is not None and k > 0:
                    if not always and k < k_end:
                        # several samples in one call, up to the next event, progress report or the end
                        k1 = min(k_end, k + many)
                        if events:
                            k_ev = int(math.ceil((events[0].t - t0) / dt - 0.5))
                            if k < k_ev < k1:
                                k1 = k_ev
                        if prog_every:
                            k1 = min(k1, (k // prog_every + 1) * prog_every)
                        seg = native.spec(k1 - k)
                        if seg is not None:
                            mod, state = seg
                            _take_outputs(law_out, views)
                            code, kq, n, done = mod.run(ip, fp, meas, out, rows, k, k1, rec_div, flags, *state)
                            if n:
                                self._rows.extend(rows[:n].tolist())
                            if code == REACHED:
                                if prog_every and k1 // prog_every != k // prog_every:
                                    progress(k1 * dt, duration)
                                k = k1
                                continue
                            # from the instant kq: its laws and sample taken (the sample checked when a
                            # condition might fire on it), then its steps, or the watch's finding in them
                            k, t = kq, t0 + kq * dt
                            k_next = min((k // rec_div + 1) * rec_div, k1)
                            if code == NOISY:
                                reason = self._check_row(t, self._rows[-1], False)
                                if reason:
                                    break
                            if code != TRIPPED:
                                done = mod.segment(ip, fp, meas, out, row, k, k_next, 0, *state)
                            seg, resumed = mod.segment, True
                    if seg is None:
                        seg = native.spec(rec_div)
                        if seg is not None:
                            seg = (seg[0].segment, seg[1])
                if not resumed:
                    sampled = k % rec_div == 0 or k == k_end
                    # JSBSim then steps up to the next instant something happens (the interpreter's laws'
                    # next step; a compiled segment's next sample, it takes the law's steps itself)
                    step = base if seg is None else rec_div
                    k_next = min((k // step + 1) * step, k_end)
                    if events:
                        k_ev = int(math.ceil((events[0].t - t0) / dt - 0.5))
                        if k < k_ev < k_next:
                            k_next = k_ev
                    if seg is None:
                        li = 0
                        for div, law_step in laws:
                            if k % div == 0:
                                law_out[li] = law_step(t)
                            li += 1
                        if sampled:
                            reason = self._sample(t)
                            if reason:
                                break
                        if k == k_end:
                            break
                        done = advance(k_next - k)
                    else:
                        seg, state = seg
                        _take_outputs(law_out, views)
                        # the law's step here, the sample, and the steps to k_next in one call, unless the
                        # sample must be checked before the steps
                        last = k == k_end or (sampled and always)
                        done = seg(ip, fp, meas, out, row, k, k if last else k_next, flags | sampled * SAMPLE,
                                   *state)
                        if sampled:
                            values = row.tolist()
                            self._rows.append(values)
                            if done == NOT_QUIET or always:
                                reason = self._check_row(t, values, done != NOT_QUIET)
                                if reason:
                                    break
                                if k == k_end:
                                    break
                                done = seg(ip, fp, meas, out, row, k, k_next, 0, *state)
                        if k == k_end:
                            break
                kk, stop = k, None
                while done:
                    # a watched signal left its envelope between samples: check there (reading
                    # only the conditions' signals: on the ground this happens at every step)
                    kk += done
                    tt = t0 + kk * dt
                    values = {n: getters[j - 1][0]() * getters[j - 1][1] + getters[j - 1][2]
                              for n, j in cond_cols}
                    stop = next((m for m in (c.check(tt, values) for c in watched) if m), None)
                    if stop:
                        self._rows.append([tt] + record() + logged(law_out))
                        break
                    if kk == k_next:
                        break
                    # resumed, a segment takes the law's step there
                    done = advance(k_next - kk) if seg is None else seg(ip, fp, meas, out, row, kk, k_next, flags,
                                                                        *state)
                if stop:
                    reason, k, t = stop, kk, tt
                    break
                if prog_every and k_next // prog_every != k // prog_every:
                    progress(k_next * dt, duration)
                k = k_next
        except BaseException as exc:
            self._k, self.t = k, t
            # nothing computed is lost: the samples so far travel with the exception
            try:
                partial = self.sim._result(self._rows, self._rec, f"error: {type(exc).__name__}: {exc}", t,
                                           self._applied)
            except Exception:  # noqa: BLE001 - the first error is the one to report
                partial = None
            if isinstance(exc, jsbsim.BaseError):
                err = self.sim._model_error(exc, "does not run")
                err.partial_result = partial
                raise err from None
            with contextlib.suppress(AttributeError, TypeError):
                exc.partial_result = partial
            raise
        self._k, self.t = k, t
        if reason:
            self.reason = reason
        return reason

    def check(self):
        """Check every condition on the signals now (between samples); the stop reason or None.

        For a caller that advances a run piece by piece and must know at once
        whether the instant reached ends it (the sample there is taken only
        by the next piece). A reason stops the run.
        """
        if self.reason is not None:
            return self.reason
        if not self._always and self._quiet_now():
            return None                   # every signal inside every condition's envelope
        getters = self._rec["getters"]
        values = {n: getters[j - 1][0]() * getters[j - 1][1] + getters[j - 1][2] for n, j in self._cond_cols}
        reason = next((m for m in (c.check(self.t, values) for c in self._conds) if m), None)
        if reason:
            self.reason = reason
            self._rows.append([self.t] + self._record() + self._logged(self._law_out))
        return reason

    def finish(self):
        """End the run: take the instant it rests at (a last sample), and return the :class:`SimResult`."""
        if self.reason is None:
            self.advance(0, final=True)
        if self._progress is not None and self._duration:
            self._progress(min(self._k * self.sim.dt, self._duration), self._duration)
        return self.result("completed")

    def result(self, going="running"):
        """The :class:`SimResult` of the samples so far (the run goes on); its reason the stop's, or
        `going` while none stopped it."""
        return self.sim._result(self._rows, self._rec, self.reason or going, self.t, self._applied)
