"""Property-based tests (Hypothesis) of the entry points: whatever comes in, a value in range is used and
anything else is refused with AfcsError (exit 2 and one line at the command line); never a traceback,
never a hang (each test runs under an alarm), never a run that started without its result files."""

import contextlib
import io
import math
import os
import signal
import socket
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from afcs.cli import main
from afcs.errors import AfcsError, ParameterError
from afcs.scenarios import SCENARIOS
from afcs.scenarios.qballx4 import hover_simulation
from afcs.sim import Event
from afcs.stream import FDMCodec, FlightGearStream, PilotInput, decode_ctrls, encode_ctrls
from afcs.stream.mapping import fields_for
from afcs.stream.pilot import FIELD_RANGES, PILOT_MAPS

#: Numbers as a person or a script types them: ordinary, huge, tiny, negative, NaN, infinities.
NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**30, 10**30),
                    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1e300, math.nan, math.inf, -math.inf]))
#: What can follow an option: those numbers as text, or text that is not a number at all.
TEXT = st.one_of(NUMBERS.map(repr), NUMBERS.map(str), st.text(max_size=12),
                 st.sampled_from(["", " ", "nan", "-inf", "1e999", "0x10", "1_000", "--", "=", "1,5"]))


#: AFCS_HYPOTHESIS_DEEP=K: K times the examples, new ones at every run (a search for defects, not CI).
DEEP = int(os.environ.get("AFCS_HYPOTHESIS_DEEP", "0") or 0)


def bounded(n):
    """`n` examples, the same ones on every machine (derandomized: CI never flakes on a new draw),
    no deadline per example (the alarm bounds the whole test), no example database left behind."""
    return settings(max_examples=n * max(DEEP, 1), deadline=None, derandomize=not DEEP, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.fixture(autouse=True)
def no_hang():
    """Each property test ends within 240 s (a hang fails it, instead of stalling the suite)."""
    def expired(*_):
        raise TimeoutError("a property test ran past 240 s: something hangs")

    old = signal.signal(signal.SIGALRM, expired)
    signal.alarm(240 * max(DEEP, 1))
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)


def _cli(args):
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(args)
    return rc, [ln for ln in err.getvalue().splitlines() if ln.strip()]


TRIM_OPTIONS = ["--alt", "--kcas", "--tas", "--mach", "--gamma", "--bank", "--heading", "--lat", "--lon",
                "--sideslip"]


@bounded(40)
@given(st.lists(st.tuples(st.sampled_from(TRIM_OPTIONS), TEXT), min_size=1, max_size=3))
def test_trim_options_are_used_or_refused_in_one_line(options):
    args = ["trim", "Aerosonde"]
    if not any(o in ("--kcas", "--tas", "--mach") for o, _ in options):
        args += ["--kcas", "45"]
    for opt, text in options:
        args += [f"{opt}={text}"]
    rc, err = _cli(args)
    assert rc in (0, 1, 2), (args, rc, err)          # 70 would be an unexpected exception
    if rc == 2:
        assert len(err) == 1 and err[0].startswith("afcs"), (args, err)


#: Names a linearisation may be asked for: the Aerosonde's states and inputs, and names that are not.
LIN_NAMES = st.sampled_from(["u", "w", "q", "theta", "h", "phi", "p", "r", "v", "fcs/elevator-cmd-norm",
                             "fcs/throttle-cmd-norm", "fcs/aileron-cmd-norm", "x", "", " ", "U", "fcs/nothing"])


@bounded(15)
@given(st.sampled_from(["--states", "--inputs", "--outputs"]), st.lists(LIN_NAMES, min_size=0, max_size=4))
def test_linearize_name_lists_are_used_or_refused_in_one_line(option, names):
    """Unknown, empty and duplicated names: exit 2 and one line; a good list linearises."""
    rc, err = _cli(["linearize", "Aerosonde", "--kcas", "45", option, ",".join(names)])
    assert rc in (0, 2), (option, names, rc, err)
    if rc == 2:
        assert len(err) == 1 and err[0].startswith("afcs"), (option, names, err)
    else:
        assert names and len(set(names)) == len(names)          # a duplicate is never accepted


@bounded(60)
@given(st.sampled_from([(s, p) for s in sorted(SCENARIOS) for p in SCENARIOS[s].parameters
                        if p.type in (int, float, bool)]), TEXT)
def test_scenario_parameters_are_in_range_or_a_parameter_error(case, text):
    name, param = case
    try:
        value = param.parse(text)
    except ParameterError as exc:
        assert param.name in str(exc)
        return
    assert type(value) is param.type
    if param.type is not bool:
        assert math.isfinite(value) and param.min <= value <= param.max
    SCENARIOS[name].resolve(**{param.name: value})      # what parse accepts, resolve accepts


@bounded(8)
@given(st.sampled_from(["loss", "fault_time", "side", "height", "leg_time"]), TEXT)
def test_a_run_that_starts_leaves_its_results(tmp_path_factory, name, text):
    out = tmp_path_factory.mktemp("run")
    rc, err = _cli(["run", "qballx4-square", "--no-progress", "--out", str(out), "-p", f"{name}={text}"])
    assert rc in (0, 1, 2), (name, text, rc, err)
    if rc == 2:
        assert len(err) == 1, err
    else:
        assert (out / "metrics.json").is_file() and (out / "timeseries.csv").is_file()


@pytest.fixture(scope="module")
def hover():
    sim, geo = hover_simulation(1.0)
    return sim, geo


@bounded(150)
@given(st.sampled_from(["failures/rotor[1]/effectiveness", "failures/rotor[4]/prop-damage", "pwm1", "h"]),
       NUMBERS)
def test_simulation_writes_are_in_range_or_refused(hover, name, value):
    sim, _ = hover
    try:
        sim.set(name, value)
    except AfcsError:
        return
    assert math.isfinite(value)
    if name.startswith("failures/"):
        ch = sim.failure_channels[name]
        assert ch.min <= value <= ch.max and sim.get(name) == pytest.approx(value)


@bounded(60)
@given(NUMBERS, NUMBERS, NUMBERS)
def test_run_rates_durations_and_event_times_are_checked(t, rate, duration):
    try:
        Event(t=t, set={"pwm1": 0.0})
        assert math.isfinite(t)
    except AfcsError:
        assert not math.isfinite(t)
    sim, _ = hover_simulation(1.0)
    if math.isfinite(duration) and 0 < duration and duration > 0.05:
        duration = 0.05                                  # a short run is enough to see it is accepted
    try:
        res = sim.run(duration, record_hz=rate)
    except AfcsError as exc:
        assert "duration" in str(exc) or "rate" in str(exc)
        return
    assert duration > 0 and res.reason == "completed"


@bounded(120)
@given(st.fixed_dictionaries({f: NUMBERS for f in ("aileron", "elevator", "rudder", "flaps")}),
       st.lists(NUMBERS, min_size=4, max_size=4), st.sampled_from(sorted(PILOT_MAPS)))
def test_pilot_commands_stay_within_the_mapped_ranges(fields, throttle, vehicle):
    pilot = PilotInput(vehicle, 0, fg_host="127.0.0.1")
    try:
        tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        values = {k: float(v) for k, v in fields.items()} | {"throttle": [float(v) for v in throttle]}
        try:
            packet = encode_ctrls(values)
        except (OverflowError, ValueError):
            return                                       # not representable as a double: never on the wire
        tx.sendto(packet, ("127.0.0.1", pilot.port))
        tx.close()
        for _ in range(50):
            pilot._poll()
            if pilot.received:
                break
            time.sleep(0.002)
        m = {c: 0.0 if c in pilot.commands else 0.4 for c in pilot.measures}   # the travel properties 0.4 rad
        out = pilot.step(0.0, m)
        assert pilot.accepted + pilot.rejected == 1
        for (sig, field, _, _, off), scale in zip(PILOT_MAPS[vehicle], pilot.scales(m)):
            if field is None:
                continue
            lo, hi = sorted((off + scale * FIELD_RANGES[field][0], off + scale * FIELD_RANGES[field][1]))
            assert lo - 1e-12 <= out[sig] <= hi + 1e-12, (sig, out[sig])
    finally:
        pilot.close()


@bounded(100)
@given(st.lists(NUMBERS, min_size=1, max_size=1))
def test_streamed_states_are_sent_or_counted_never_raised(hover, scale):
    sim, _ = hover
    stream = FlightGearStream("127.0.0.1", 9, rate_hz=50.0).prepare(sim)
    try:
        read = sim.reader(sorted({p for _, parts in fields_for(sim) for p, _ in parts}))
        base = read()
        stream._read = lambda: [v * scale[0] if k % 2 else v + scale[0] for k, v in enumerate(base)]
        stream.reset(0.0, {})
        stream.step(0.0, {})
        assert stream.sent + stream.errors + stream.unpackable == 1
    finally:
        stream.close()


@bounded(200)
@given(st.binary(min_size=0, max_size=800))
def test_decoders_refuse_what_is_not_a_packet(data):
    for decode in (decode_ctrls, FDMCodec(24).decode, FDMCodec(25).decode):
        try:
            out = decode(data)
        except ValueError:
            continue
        assert isinstance(out, dict)


def _allocation_case(draw):
    """A random allocation problem: 1-4 virtual controls in priority groups, 2-8 effectors with bounds."""
    import numpy as np

    m = draw(st.integers(1, 4))
    n = draw(st.integers(2, 8))
    vals = st.floats(-10.0, 10.0, allow_nan=False)
    B = np.array(draw(st.lists(vals, min_size=m * n, max_size=m * n))).reshape(m, n)
    a = np.array(draw(st.lists(st.floats(-2.0, 2.0), min_size=n, max_size=n)))
    w = np.array(draw(st.lists(st.floats(0.0, 3.0), min_size=n, max_size=n)))
    order = draw(st.permutations(list(range(m))))
    cut = draw(st.integers(1, m))
    groups = [tuple(order[:cut])] + ([tuple(order[cut:])] if cut < m else [])
    return B, a, a + w, groups


@bounded(150)
@given(st.data())
def test_allocation_stays_in_its_bounds_and_attains_what_is_attainable(data):
    """Any finite problem: the positions lie in their bounds and `attained` is what they give; a demand
    made from positions inside the bounds is met by the QP (it exists, so the allocator must find it)."""
    import numpy as np

    from afcs.laws.allocation import Allocator

    B, lo, hi, groups = _allocation_case(data.draw)
    u0 = lo + np.array(data.draw(st.lists(st.floats(0.0, 1.0), min_size=len(lo), max_size=len(lo)))) * (hi - lo)
    attainable = B @ u0
    wild = attainable + np.array(data.draw(st.lists(st.floats(-50.0, 50.0), min_size=len(attainable),
                                                    max_size=len(attainable))))
    for method in ("qp", "rpi"):
        alloc = Allocator(method, groups)
        for v in (attainable, wild):
            r = alloc.solve(B, v, lo, hi)
            assert np.all(r.u >= lo - 1e-9) and np.all(r.u <= hi + 1e-9), (method, r.u, lo, hi)
            assert np.allclose(r.attained, B @ r.u) and np.allclose(r.shortfall, v - r.attained)
        if method == "qp":
            r = alloc.solve(B, attainable, lo, hi)
            scale = 1.0 + np.abs(B).sum(axis=1) * np.max(hi - lo, initial=0.0)
            assert np.all(np.abs(r.shortfall) <= 1e-4 * scale), (B, attainable, r.shortfall)


def _settings_classes():
    """Every settings dataclass of the package (discovered, so that a new one is checked too)."""
    import dataclasses
    import importlib
    import pkgutil

    import afcs

    found = {}
    for info in pkgutil.walk_packages(afcs.__path__, "afcs."):
        if info.name.startswith(("afcs.gym", "afcs.plots")):
            continue
        mod = importlib.import_module(info.name)
        for name, obj in vars(mod).items():
            if isinstance(obj, type) and dataclasses.is_dataclass(obj) and name.endswith("Settings") \
                    and obj.__module__ == mod.__name__:
                found[f"{obj.__module__}.{name}"] = obj
    return [found[k] for k in sorted(found)]


SETTINGS = _settings_classes()


def _numeric_fields(cls):
    import dataclasses

    out = []
    for f in dataclasses.fields(cls):
        default = f.default if f.default is not dataclasses.MISSING else (
            f.default_factory() if f.default_factory is not dataclasses.MISSING else None)
        if isinstance(default, (int, float)) and not isinstance(default, bool):
            out.append((f.name, default))
    return out


def test_every_settings_class_is_found_and_makes_its_defaults():
    assert len(SETTINGS) >= 14
    for cls in SETTINGS:
        cls()                                     # the defaults pass their own checks


@pytest.mark.parametrize("cls", SETTINGS, ids=lambda c: c.__name__)
def test_no_settings_class_takes_a_nan_or_an_infinity_its_default_is_not(cls):
    """The validation layer of every settings object (afcs.validation.check_numbers), each numeric field
    in turn: a NaN gain, an infinite time never reaches a law or an estimator."""
    fields = _numeric_fields(cls)
    assert fields, cls
    for name, default in fields:
        for bad in (math.nan, math.inf, -math.inf):
            if math.isinf(bad) and (math.isinf(default) or name in getattr(cls, "UNBOUNDED", ())):
                continue                          # "no limit": an infinity is a setting there
            with pytest.raises(ParameterError, match=name):
                cls(**{name: bad})


# -- the QFT design tools (afcs.design.qft) ---------------------------------------------------------
def _qft_call(fn, *args, **kwargs):
    """`fn(...)`: refused with ParameterError, or a result whose numbers are all finite."""
    import control
    import numpy as np

    try:
        out = fn(*args, **kwargs)
    except ParameterError:
        return None
    values = out if isinstance(out, tuple) else (out,)
    for v in values:
        if isinstance(v, control.TransferFunction):
            coeffs = np.concatenate([np.ravel(v.num[0][0]), np.ravel(v.den[0][0])])
            assert np.all(np.isfinite(coeffs)), (fn.__name__, args, kwargs, v)
            assert np.any(v.den[0][0] != 0), (fn.__name__, args, kwargs, v)
        elif isinstance(v, dict):
            assert all(np.all(np.isfinite(x)) for x in v.values()), (fn.__name__, args, kwargs, v)
        elif isinstance(v, (float, int, np.ndarray)):
            assert np.all(np.isfinite(v)), (fn.__name__, args, kwargs, v)
    return out


def _inside(x, lo, hi, open_lo=False, open_hi=False):
    """Whether `x` is a finite real in the range: the documented domain of a QFT input."""
    try:
        v = float(x)
    except OverflowError:
        return False
    if not math.isfinite(v):
        return False
    return (v > lo if open_lo else v >= lo) and (v < hi if open_hi else v <= hi)


def _corner_ok(w):
    return _inside(w, -1e9, 1e9) and abs(float(w)) >= 1e-6


def _built(fn, *args, **kwargs):
    """True when `fn(...)` built a result (all its numbers finite, asserted), False when it refused
    with ParameterError; anything else propagates and fails the test."""
    return _qft_call(fn, *args, **kwargs) is not None


@bounded(150)
@given(st.lists(NUMBERS, min_size=7, max_size=7), st.integers(-3, 5))
def test_qft_compensator_elements_are_built_or_refused(x, integrators):
    """Built exactly when every input is in its documented domain (corner frequencies 1e-6 to 1e9
    rad/s either sign, |damping| <= 100, |gain| <= 1e12, 0-4 integrators), refused otherwise."""
    from afcs.design.qft import shaping

    gain, z, p, wz, zz, wp, zp = x
    pair_ok = [_inside(w, 1e-6, 1e9) and _inside(d, -100.0, 100.0) for w, d in ((wz, zz), (wp, zp))]
    valid = _inside(gain, -1e12, 1e12) and _corner_ok(z) and _corner_ok(p) and all(pair_ok) \
        and 0 <= integrators <= 4
    assert _built(shaping.controller, gain, zeros=(z,), poles=(p,), integrators=integrators,
                  complex_zeros=((wz, zz),), complex_poles=((wp, zp),)) == valid
    assert _built(shaping.lead_lag, z, p) == (_corner_ok(z) and _corner_ok(p))
    assert _built(shaping.complex_pole, wp, zp) == pair_ok[1]


@bounded(150)
@given(st.lists(NUMBERS, min_size=5, max_size=5))
def test_qft_specs_and_tracking_models_are_built_or_refused(x):
    """Built exactly when the inputs are in their documented domains, refused otherwise."""
    from afcs.design.qft import specs

    mu, overshoot, settling, zero, lower = x
    mu_ok = _inside(mu, 0.5, 1e6, open_lo=True)
    assert _built(specs.stability_margins, mu) == mu_ok
    assert _built(specs.RobustStability, mu) == mu_ok
    overshoot_ok = _inside(overshoot, 0.0, 1.0, open_lo=True, open_hi=True)
    assert _built(specs.damping_for_overshoot, overshoot) == overshoot_ok
    tracking_ok = overshoot_ok and _inside(settling, 1e-3, 1e6) and _inside(zero, 1e-6, 1e9) \
        and _inside(lower, 1e-6, 1e9)
    assert _built(specs.tracking_models, overshoot, settling, zero=zero, lower_pole=lower,
                  lower_extra=(lower,)) == tracking_ok
    for cls in (specs.OutputDisturbance, specs.InputDisturbance, specs.ControlEffort):
        assert _built(cls, mu) == _inside(mu, 0.0, math.inf, open_lo=True)


@pytest.fixture(scope="module")
def qft_plants():
    import control

    from afcs.design.qft import PlantSet

    return PlantSet([control.tf([1], [1, 1, 0]), control.tf([10], [1, 10, 0])])


@bounded(60)
@given(st.lists(NUMBERS, min_size=1, max_size=3), NUMBERS, NUMBERS)
def test_qft_bounds_peaks_and_contours_are_computed_or_refused(qft_plants, w, mu, m_db):
    import control
    import numpy as np

    from afcs.design.qft import RobustStability, compute_bounds, gain_for_peak, m_contour
    from afcs.design.qft.specs import OutputDisturbance

    try:
        specs = [RobustStability(mu), OutputDisturbance(mu, name="od")]
    except ParameterError:
        specs = [RobustStability(1.1)]
    try:
        b = compute_bounds(qft_plants, specs, w)
    except ParameterError:
        pass
    else:
        assert np.all(np.isfinite(b.w)) and np.all(b.w > 0)
        for a in b.allowed():
            assert a.dtype == bool
    _qft_call(gain_for_peak, control.tf([1], [1, 1, 0]), m_db)
    try:
        up, lo = m_contour(mu, [m_db, -180.0])
    except ParameterError:
        pass
    else:                                    # NaN where the contour does not reach a phase (documented)
        assert not np.any(np.isinf(up)) and not np.any(np.isinf(lo))
        if mu > 1:                           # the closed contour around (-180 deg, 0 dB) reaches -180
            assert np.isfinite(up[1]) and np.isfinite(lo[1])


@bounded(100)
@given(NUMBERS, NUMBERS, st.integers(-2, 6), st.sampled_from(["grid", "edges", "random", "cube"]))
def test_qft_plant_sets_are_built_or_refused(lo, hi, n, kind):
    import control

    from afcs.design.qft import plant_set

    try:
        ps = plant_set(lambda k: control.tf([k], [1, 1, 0]), {"k": (lo, hi)}, kind=kind, n=n)
    except ParameterError:
        return
    assert len(ps) >= 1
