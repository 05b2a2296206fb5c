"""The closed loop in compiled segments (afcs.sim.native): the interpreted loop's results bit for bit.

Every run here flies twice, compiled and interpreted, and compares the whole time series, the stop
reason and the instant it stopped at: a segment that took a law step one JSBSim step early, lost an
event, skipped a sample or a watched signal, or converted a unit differently would differ.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from afcs.laws import CascadedPID, Waypoints
from afcs.scenarios.qballx4 import hover_simulation
from afcs.sim import native
from afcs.sim.conditions import Condition
from afcs.sim.events import Event

pytestmark = pytest.mark.skipif(native.unavailable() is not None,
                                reason=f"compiled segments unavailable here: {native.unavailable()}")


def _fly(compiled, duration=4.0, build=None, pieces=None, law=True, record_hz=None):
    sim, geo = hover_simulation()
    sim.native_loop = compiled
    ref = Waypoints([0.0, duration], [(0.0, 0.0, -1.0), (1.0, 1.0, -1.5)])
    pid = CascadedPID(geo, ref) if law else None
    if build is not None:
        build(sim, pid)                   # before the law is added: its rate is taken then
    if pid is not None:
        sim.add_law(pid)
    run = sim.start(record_hz=record_hz)
    steps = int(round(duration / sim.dt))
    for n in pieces or [steps]:
        if run.advance(n):
            break
    res = run.finish()
    return res, run


def _same(build=None, **kw):
    (a, ra), (b, rb) = _fly(True, build=build, **kw), (_fly(False, build=build, **kw))
    assert ra.loop_reason is None, ra.loop_reason
    assert rb.loop_reason == "Simulation.native_loop is off"
    assert list(a.timeseries.columns) == list(b.timeseries.columns)
    A, B = a.timeseries.to_numpy(), b.timeseries.to_numpy()
    assert A.shape == B.shape
    assert np.array_equal(A, B, equal_nan=True), np.nanmax(np.abs(A - B))
    # and the signs of zeros too (a scale of 1 multiplied in would make -0.0 +0.0)
    assert np.array_equal(np.signbit(A), np.signbit(B))
    assert (a.reason, a.t_end) == (b.reason, b.t_end)
    return a


def test_a_waypoint_flight_is_the_interpreted_loops_bit_for_bit():
    res = _same(duration=6.0)
    assert res.reason == "completed" and len(res.timeseries) == 301
    # it flew: the reference moved it a metre north and east
    assert res.timeseries.x.iloc[-1] == pytest.approx(1.0, abs=0.05)


def test_events_between_samples_and_a_law_at_another_rate():
    """Events land at their own JSBSim step, not at the next sample: the rotor's loss shows from the first
    sample after 1.0037 s to the last before 2.5 s, and moves the flight off the healthy one."""
    def build(sim, pid):
        sim.add_event(Event(1.0037, {"failures/rotor[2]/effectiveness": 0.8}))   # not on a law step
        sim.add_event(Event(2.5, {"failures/rotor[2]/effectiveness": 1.0}))

    res = _same(build, duration=4.0, record_hz=40.0)
    ts = res.timeseries.set_index("t")
    eff = ts["failures/rotor[2]/effectiveness"]
    assert eff[1.0] == 1.0 and eff[1.025] == 0.8 and eff[2.475] == 0.8 and eff[2.5] == 1.0
    assert [e.t for e in res.events] == [1.0037, 2.5]
    healthy = _same(None, duration=4.0, record_hz=40.0).timeseries.set_index("t")
    assert (ts.loc[1.0, "phi"] == healthy.loc[1.0, "phi"]) and abs(ts.loc[1.5, "phi"] - healthy.loc[1.5, "phi"]) > 1e-4


def test_a_law_whose_period_does_not_divide_the_samples():
    """At 400/3 Hz the law writes its PWMs every third JSBSim step: recorded at every step, the commands
    change only on those (a segment stepping the law at another period would show it here)."""
    def build(sim, pid):
        pid.rate_hz = 400.0 / 3.0          # every 3 JSBSim steps against samples every 8

    res = _same(build, duration=1.0, record_hz=400.0)
    pwm = res.timeseries["pwm1"].to_numpy()
    changed = np.flatnonzero(np.diff(pwm)) + 1          # the rows (JSBSim steps) where the command moved
    assert len(changed) > 100
    assert set(changed % 3) == {0}
    # and at 50 Hz sampling, the same run bit for bit (the samples do not change the flight)
    coarse = _same(build, duration=1.0).timeseries
    fine = res.timeseries.set_index("t").loc[coarse["t"]]
    assert np.array_equal(coarse.drop(columns="t").to_numpy(), fine.to_numpy())


def test_a_crash_stops_both_at_the_same_step_with_the_same_row():
    """A rotor lost: the watch on the attitude finds the limit between two samples."""
    def build(sim, pid):
        sim.add_event(Event(0.5, {"failures/rotor[1]/effectiveness": 0.0}))

    res = _same(build, duration=5.0)
    assert res.reason.startswith(("attitude-limit", "ground-impact")), res.reason
    assert res.t_end < 5.0
    assert round(res.t_end * 400) % 8 != 0          # stopped between samples, by the watch


def test_a_condition_without_a_sample_envelope_is_checked_on_every_sample():
    class LateStop(Condition):
        name = "late"
        signals = ("x",)

        def check(self, t, values):
            return f"late: x = {values['x']:.3f} m at t = {t:.3f} s" if values["x"] > 0.3 else None

        def sample_envelope(self):
            return None

    res = _same(lambda sim, pid: sim.add_condition(LateStop()), duration=6.0)
    assert res.reason.startswith("late")


def test_samples_outside_an_envelope_are_checked_and_the_run_goes_on_until_one_stops_it():
    """A condition whose sample envelope is narrower than what stops it: the samples outside it come back
    from the compiled run one by one, are checked, and the flight goes on from each until one stops it."""
    checked = []

    class Far(Condition):
        name = "far"
        signals = ("x",)

        def check(self, t, values):
            checked.append(t)
            return f"far: x = {values['x']:.3f} m at t = {t:.3f} s" if values["x"] > 0.8 else None

        def sample_envelope(self):
            return {"x": (-math.inf, 0.5)}

    res = _same(lambda sim, pid: sim.add_condition(Far()), duration=6.0)
    assert res.reason.startswith("far") and res.timeseries.x.iloc[-1] > 0.8
    ts = res.timeseries
    noisy = ts.t[ts.x >= 0.5]
    # each sample outside the envelope was checked (in both runs), and only those
    assert len(noisy) > 10 and sorted(set(checked)) == sorted(noisy) and len(checked) == 2 * len(noisy)


def test_pieces_of_odd_lengths_as_a_learning_environment_advances():
    """A run advanced in pieces that end between samples and between law steps is the run in one go."""
    pieces = _same(pieces=[1, 7, 3, 13, 2, 400, 5, 169], duration=1.5)
    whole, _ = _fly(True, duration=1.5)
    assert len(pieces.timeseries) == 76 and pieces.reason == "completed"
    assert np.array_equal(pieces.timeseries.to_numpy(), whole.timeseries.to_numpy(), equal_nan=True)


def test_no_law():
    """With no law the commands stay where they were set (the hover PWMs) and the trimmed model hovers."""
    res = _same(law=False, duration=2.0)
    sim, geo = hover_simulation()
    ts = res.timeseries
    assert (ts[[f"pwm{i}" for i in range(1, 5)]] == geo.hover_pwm).all().all()
    assert res.reason == "completed" and ts.h.sub(1.0).abs().max() < 0.02


def test_a_mixed_run_switches_between_the_two_paths_and_stays_the_same():
    """The law's reference becomes one the segment cannot compile at 1 s (its native_step gives None
    from then on) and a Waypoints again at 2 s: the interpreter takes the instants in between."""
    class _Callable:
        def __init__(self, w):
            self.w = w

        def __call__(self, t):
            return self.w(t)

    def fly(compiled):
        sim, geo = hover_simulation()
        sim.native_loop = compiled
        w = Waypoints([0.0, 3.0], [(0.0, 0.0, -1.0), (1.0, 0.5, -1.5)])
        law = CascadedPID(geo, w)
        sim.add_law(law)
        run = sim.start()
        run.advance(400)                       # 1 s
        law.reference = _Callable(w)
        run.advance(401)                       # to an instant between samples
        law.reference = w
        run.advance(399)
        return run.finish(), run

    (a, ra), (b, _) = fly(True), fly(False)
    assert ra.loop_reason is None
    A, B = a.timeseries.to_numpy(), b.timeseries.to_numpy()
    assert np.array_equal(A, B, equal_nan=True)


def _profile(compiled, seconds, change=None):
    """The B747RECOVER's profile on its yaw damper and autopilot (two laws, composed into one segment),
    `change(yaw_damper)` applied halfway."""
    from afcs.scenarios.ins import profile_simulation

    sim = profile_simulation(None, seconds)
    sim.native_loop = compiled
    run = sim.start(record_hz=10)
    half = int(round(seconds / 2 / sim.dt))
    run.advance(half)
    if change is not None:
        change(sim._laws[0][0])
    run.advance(int(round(seconds / sim.dt)) - half)
    res = run.finish()
    return res, run, sim._laws[1][0]


def test_two_laws_in_one_segment_fly_the_interpreted_loops_flight():
    """The yaw damper and the autopilot at 40 Hz beside JSBSim at 120 Hz, composed, through the first
    turn's entry: the whole record bit for bit, and the phases' entry times the autopilot noted."""
    (a, ra, ap_a), (b, rb, ap_b) = _profile(True, 150.0), _profile(False, 150.0)
    assert ra.loop_reason is None and rb.loop_reason == "Simulation.native_loop is off"
    A, B = a.timeseries.to_numpy(), b.timeseries.to_numpy()
    assert A.shape == B.shape == (1501, len(b.timeseries.columns))
    assert np.array_equal(A, B, equal_nan=True) and np.array_equal(np.signbit(A), np.signbit(B))
    # the phases a segment entered are noted when read, in the order they were entered
    assert list(ap_a.events.items()) == list(ap_b.events.items())
    assert list(ap_a.events) == ["normal", "straight-and-level", "turn"] and 130.0 < ap_a.events["turn"] < 150.0
    # and it flew: the turn's bank command was followed, the yaw damper moved the rudder
    ts = a.timeseries
    assert ts.phi.abs().max() > np.radians(10.0) and ts.yaw_damper_cmd.abs().max() > 1e-4


def test_a_laws_parameters_changed_between_advances_reach_the_segment():
    """The yaw damper's gain, read at every step in the interpreter, is read at every sample by a
    segment: set between two advances it acts from the next step both ways."""
    def triple(law):
        law.gain *= 3.0

    (a, _, _), (b, _, _) = _profile(True, 150.0, triple), _profile(False, 150.0, triple)
    (c, _, _) = _profile(True, 150.0)
    A, B, C = (x.timeseries.to_numpy() for x in (a, b, c))
    assert np.array_equal(A, B, equal_nan=True)
    first = a.timeseries.t.ge(75.0).to_numpy()     # (the instant of the change steps after it)
    assert np.array_equal(A[~first], C[~first], equal_nan=True) and not np.array_equal(A[first], C[first])


@pytest.mark.parametrize("case, why", [
    ("off", "native_loop is off"),
    ("a law without a kernel beside one with", "Idle gives no compiled step"),
    ("sensors", "through sensors"),
    ("step replaced", "no compiled step"),
    ("instance's step_vector", "no compiled step"),
])
def test_runs_it_cannot_compile_say_why_and_run_interpreted(case, why):
    from afcs.laws.base import Law
    from afcs.sim.sensors import SensorGroup, SensorSpec, SensorSuite

    sim, geo = hover_simulation()
    ref = Waypoints([0.0, 1.0], [(0.0, 0.0, -1.0), (0.0, 0.0, -1.0)])
    if case == "off":
        sim.native_loop = False
        sim.add_law(CascadedPID(geo, ref))
    elif case == "a law without a kernel beside one with":
        class Idle(Law):
            rate_hz = 50.0
            measures = ("x",)

            def step(self, t, m):
                return {}

        sim.add_law(CascadedPID(geo, ref))
        sim.add_law(Idle())
    elif case == "sensors":
        suite = SensorSuite([SensorGroup("all", {n: SensorSpec() for n in CascadedPID.measures})])
        sim.add_law(CascadedPID(geo, ref), sensors=suite)
    elif case == "instance's step_vector":
        law = CascadedPID(geo, ref)
        law.step_vector = law.step_vector          # a learning environment's wrapper does so
        sim.add_law(law)
    else:
        class Logged(CascadedPID):
            def step(self, t, m):
                return super().step(t, m)

        sim.add_law(Logged(geo, ref))
    run = sim.start()
    assert why in run.loop_reason
    run.advance(40)
    assert run.finish().reason == "completed"


def test_the_process_switch(monkeypatch):
    monkeypatch.setenv("AFCS_NATIVE_LOOP", "0")
    assert native.unavailable() == "AFCS_NATIVE_LOOP is off"
    sim, geo = hover_simulation()
    sim.add_law(CascadedPID(geo, Waypoints([0.0, 1.0], [(0.0, 0.0, -1.0), (0.0, 0.0, -1.0)])))
    assert sim.start().loop_reason == "AFCS_NATIVE_LOOP is off"


@pytest.mark.parametrize("value", ["2", "of", "nein"])
def test_a_switch_value_that_is_neither_on_nor_off_is_refused(monkeypatch, value):
    from afcs import ParameterError

    monkeypatch.setenv("AFCS_NATIVE_LOOP", value)
    with pytest.raises(ParameterError, match=f"AFCS_NATIVE_LOOP='{value}': expected one of"):
        native.unavailable()
    monkeypatch.setenv("AFCS_NATIVE_LOOP", " Off ")
    assert native.unavailable() == "AFCS_NATIVE_LOOP is off"


@pytest.mark.parametrize("value", ["no", 0, None])
def test_native_loop_must_be_a_bool(value):
    from afcs import ParameterError

    sim, _ = hover_simulation()
    sim.native_loop = value
    with pytest.raises(ParameterError, match="native_loop must be True or False"):
        sim.start()


def test_numba_disabled_is_refused(monkeypatch):
    monkeypatch.setattr(native.numba.config, "DISABLE_JIT", True)
    assert "NUMBA_DISABLE_JIT" in native._probe.__wrapped__()[0]


def test_the_layout_checks_refuse_other_objects():
    import jsbsim

    sim, _ = hover_simulation()
    sim.initialize()
    assert native.exec_pointer(sim.fdm)
    with pytest.raises(RuntimeError, match="FGFDMExec"):
        native.exec_pointer(object())
    node = sim.fdm.get_property_manager().get_node("simulation/sim-time-sec", False)
    ptr = native.node_pointer(node)
    assert native.node_value(ptr) == node.get_double_value() == sim.fdm.get_sim_time()
    with pytest.raises(RuntimeError, match="FGPropertyNode"):
        native.node_pointer(sim.fdm)
    # a node read natively follows JSBSim as it steps
    sim.fdm.run()
    assert native.node_value(ptr) == sim.fdm.get_sim_time() > 0
    assert isinstance(sim.fdm, jsbsim.FGFDMExec)


def test_the_arrays_lay_out_each_kind_where_the_helpers_read_it():
    """Io's layout against the helpers: measurements read, commands written, a watched signal found
    outside its interval, a sample's row and its tests, on real nodes of a model."""
    sim, geo = hover_simulation()
    sim.initialize()
    b = {n: sim._bind(n) for n in ("h", "phi", "x", "pwm1", "pwm2")}
    node = {n: (b[n].node, b[n].scale, b[n].offset) for n in b}
    # two laws: the first reads h and phi (phi's conversion given as none) and writes pwm1 and pwm2,
    # with two logs; the second reads x, writes nothing and logs one thing
    io = native.Io(sim.fdm, 0.5, 0.25, [(3, [node["h"], (b["phi"].node, 1.0, 0.0)],
                                         [node["pwm1"], (b["pwm2"].node, 1.0, 0.0)], 4), (2, [node["x"]], [], 1)],
                   [(*node["h"], 5.0, math.inf)], [node["x"], node["h"]], [4, 2], [(2, 0.0, 0.5)])
    native.read_measures(io.ip, io.fp, io.meas, 0)
    assert list(io.meas) == [sim.get("h"), sim.get("phi"), 0.0]
    native.read_measures(io.ip, io.fp, io.meas, 1)
    assert list(io.meas) == [sim.get("h"), sim.get("phi"), sim.get("x")]
    m, o = native.law_views(io.ip, io.meas, io.out, 1)
    assert list(m) == [sim.get("x")] and len(o) == 1 and np.shares_memory(o, io.out)
    io.out[:] = [0.031, 0.032, 7.0, 8.0, 9.0]
    assert list(io.views[0]) == [0.031, 0.032, 7.0, 8.0] and list(io.views[1]) == [9.0]
    native.write_commands(io.ip, io.fp, io.out, 0)
    native.write_commands(io.ip, io.fp, io.out, 1)             # none: nothing written
    assert (sim.get("pwm1"), sim.get("pwm2")) == (0.031, 0.032)
    assert native.law_due(io.ip, 0, 6) and not native.law_due(io.ip, 0, 7)
    assert native.law_due(io.ip, 1, 4) and not native.law_due(io.ip, 1, 3)
    assert native.instant(io.fp, 4) == 0.5 + 4 * 0.25
    quiet = native.sample(io.ip, io.fp, io.row, io.out, 1.25)
    # the recorded logs in the order given: the second law's, then the first's first
    assert list(io.row) == [1.25, sim.get("x"), sim.get("h"), 9.0, 7.0]
    assert quiet is (0.0 < sim.get("h") < 0.5)
    # a scale of 1 and an offset of 0 are left out, as the interpreted loop leaves them out: -0.0 stays
    b["pwm2"].node.set_double_value(-0.0)
    zero = native.Io(sim.fdm, 0.0, 0.25, [(1, [(b["pwm2"].node, 1.0, 0.0)], [], 0)], [], [], [], [])
    native.read_measures(zero.ip, zero.fp, zero.meas, 0)
    assert math.copysign(1.0, zero.meas[0]) == math.copysign(1.0, sim.reader(["pwm2"])()[0]) == -1.0
    with pytest.raises(ValueError, match="places among the laws' 1 outputs"):
        native.Io(sim.fdm, 0.0, 0.25, [(1, [], [], 1)], [], [], [1], [])
    t = sim.fdm.get_sim_time()
    assert native.step_watched(io.ip, io.fp)          # h of about 1 m is outside (5, inf)
    assert sim.fdm.get_sim_time() == pytest.approx(t + sim.dt)


def test_a_composed_segment_is_named_for_its_kernels_alone():
    """The segment of the same kernels is the same file in every process (numba's cache of it is then
    used again): its name holds no address; other kernels give another."""
    import subprocess
    import sys

    src = ("from afcs.sim import native; from afcs.laws import transport_kernels as k; "
           "from afcs.nav import kernels as n; "
           "w = native.Wrap(n.on_navigation_pre, n.on_navigation_post, 10, k.autopilot_native); "
           "print(native.compose(((k.yaw_damper_native, 2), (w, 14))).__name__)")
    names = [subprocess.run([sys.executable, "-c", src], capture_output=True, text=True, check=True).stdout.strip()
             for _ in range(2)]
    assert names[0] == names[1] and names[0].startswith("afcs_native_segment_")
    from afcs.laws import transport_kernels as k

    other = native.compose(((k.yaw_damper_native, 2),)).__name__
    assert other != names[0]
    text = (native.segments_dir() / f"{names[0][len('afcs_native_'):]}.py").read_text()
    assert "0x" not in text and "autopilot_native" in text and "on_navigation_pre" in text


def test_a_kernel_not_at_a_modules_top_level_is_refused():
    from afcs.jit import jit

    @jit
    def local(meas, out, t):
        out[0] = meas[0]

    with pytest.raises(TypeError, match="module's top level"):
        native.compose(((local, 0),))
    from afcs.laws import transport_kernels as k

    with pytest.raises(TypeError, match="yaw_damper_native takes 2 state arrays, not 3"):
        native.compose(((k.yaw_damper_native, 3),))
    from afcs.nav import kernels as n

    with pytest.raises(TypeError, match="on_navigation_pre takes 10 state arrays, not 9"):
        native.compose(((native.Wrap(n.on_navigation_pre, n.on_navigation_post, 9, k.autopilot_native), 13),))


def test_a_cache_folder_that_cannot_be_written_leaves_the_run_to_the_interpreter(tmp_path, monkeypatch):
    """AFCS_CACHE naming a file: no segment can be written, the run says why and flies interpreted, the
    same flight."""
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("AFCS_CACHE", str(blocker))
    assert "cannot be made" in native.segments_unwritable()
    res, run = _fly(True, duration=1.0)
    assert "cannot be made" in run.loop_reason and res.reason == "completed"
    monkeypatch.delenv("AFCS_CACHE")
    other, _ = _fly(True, duration=1.0)
    assert res.timeseries.equals(other.timeseries)
