"""Simulation: loading errors, binding, rates, events, termination, records."""

import math
import shutil

import pytest

from afcs import (AfcsError, FailureChannelError, ModelLoadError, PropertyError, SimulationDiverged,
                  UnknownNameError)
from afcs.laws import Law
from afcs.sim import Event, Simulation


class Recorder(Law):
    """Commands fixed PWMs and remembers when it ran."""

    measures = ("h", "phi")
    commands = ("pwm1", "pwm2", "pwm3", "pwm4")
    logs = ("calls",)

    def __init__(self, pwm, rate_hz=200.0):
        self.pwm, self.rate_hz, self.times = pwm, rate_hz, []

    def reset(self, t0, m):
        self.t0, self.h0 = t0, m["h"]

    def step(self, t, m):
        self.times.append(t)
        return {"pwm1": self.pwm[0], "pwm2": self.pwm[1], "pwm3": self.pwm[2], "pwm4": self.pwm[3],
                "calls": len(self.times)}


def test_unknown_vehicle():
    with pytest.raises(UnknownNameError, match="unknown vehicle 'Nope'"):
        Simulation("Nope")


def test_missing_and_broken_models_name_their_path(tmp_path, repo):
    from afcs.sim import Vehicle

    (tmp_path / "aircraft").mkdir()
    (tmp_path / "systems").mkdir()
    with pytest.raises(ModelLoadError, match="not found") as info:
        Simulation(Vehicle("Ghost", "no files"), root=tmp_path)
    assert "Ghost.xml" in str(info.value)
    shutil.copytree(repo / "systems", tmp_path / "systems", dirs_exist_ok=True)
    (tmp_path / "aircraft" / "Bad").mkdir()
    (tmp_path / "aircraft" / "Bad" / "Bad.xml").write_text("<fdm_config name='Bad'><metrics>")
    with pytest.raises(ModelLoadError) as info:
        Simulation(Vehicle("Bad", "broken XML"), root=tmp_path)
    assert "Bad.xml" in str(info.value)


def test_unknown_property_and_signal_are_errors_not_new_properties(hover):
    sim, _ = hover()
    with pytest.raises(PropertyError, match="fcs/rotor\\[1\\]/pwm-cmdd"):
        sim.set("fcs/rotor[1]/pwm-cmdd", 0.1)
    assert sim.fdm.get_property_manager().get_node("fcs/rotor[1]/pwm-cmdd", False) is None
    with pytest.raises(UnknownNameError, match="signal"):
        sim.get("altitude")
    with pytest.raises(AfcsError, match="read-only"):
        sim.set("phi", 0.1)


def test_failure_channels_are_checked(hover):
    sim, _ = hover()
    with pytest.raises(FailureChannelError, match="unknown failure channel"):
        sim.set_failure("failures/rotor[5]/effectiveness", 0.5)
    with pytest.raises(FailureChannelError, match="outside its range"):
        sim.set_failure("failures/rotor[4]/effectiveness", 1.5)
    with pytest.raises(FailureChannelError):
        sim.add_event(Event(1.0, {"failures/rotors/effectiveness": -0.1}))
    assert set(sim.failure_channels) >= {"failures/rotor[4]/effectiveness", "failures/rotor[4]/prop-damage",
                                         "failures/rotors/effectiveness"}


def test_laws_run_at_their_own_rate(hover):
    sim, geo = hover()
    fast, slow = Recorder([geo.hover_pwm] * 4, 200.0), Recorder([geo.hover_pwm] * 4, 50.0)
    slow.commands, slow.logs = (), ()
    sim.add_law(fast)
    sim.add_law(slow)
    res = sim.run(1.0)
    assert len(fast.times) == 201 and len(slow.times) == 51
    assert fast.times[1] - fast.times[0] == pytest.approx(0.005)
    assert res.timeseries["calls"].iloc[-1] == 201
    with pytest.raises(AfcsError, match="whole number"):
        sim.add_law(Recorder([0] * 4, 300.0))


def test_events_apply_at_their_time(hover):
    sim, geo = hover()
    sim.add_event(Event(0.5, {"failures/rotor[4]/effectiveness": 0.75}, label="rotor 4"))
    res = sim.run(1.0, record_hz=400.0)
    df = res.timeseries
    eff = df["failures/rotor[4]/effectiveness"]
    assert eff[df.t < 0.5 - 1e-9].eq(1.0).all() and eff[df.t >= 0.5 - 1e-9].eq(0.75).all()
    assert [e.label for e in res.events] == ["rotor 4"]


def test_divergence_ends_with_a_reason_and_keeps_the_history(hover):
    sim, geo = hover()
    u = geo.hover_pwm
    sim.add_law(Recorder([u, u, 2 * u, 0.0]))  # a rolling moment nothing opposes
    res = sim.run(10.0)
    assert not res.completed
    assert res.reason.startswith("attitude-limit: roll")
    assert res.t_end < 10.0 and len(res.timeseries) > 10
    assert abs(res.timeseries.phi.iloc[-1]) > math.radians(80)


def test_ground_impact_and_raise_on_stop(hover):
    sim, _ = hover(h=3.0)
    sim.add_law(Recorder([0.0] * 4))  # motors off at 3 m
    with pytest.raises(SimulationDiverged) as info:
        sim.run(5.0, raise_on_stop=True)
    assert info.value.reason.startswith("ground-impact")
    assert info.value.result.timeseries.h.iloc[0] == pytest.approx(3.0)


def test_nan_is_caught(hover):
    sim, _ = hover()

    class Bad(Recorder):
        def step(self, t, m):
            out = super().step(t, m)
            if t > 0.2:
                out["pwm1"] = float("nan")
            return out

    sim.add_law(Bad([0.0286] * 4))
    res = sim.run(2.0)
    assert res.reason.startswith(("nan", "attitude-limit", "ground-impact"))
    assert res.t_end < 2.0


def test_law_missing_a_command_is_named(hover):
    sim, _ = hover()

    class Lazy(Recorder):
        def step(self, t, m):
            return {"pwm1": 0.0}

    sim.add_law(Lazy([0] * 4))
    with pytest.raises(AfcsError, match="Lazy did not return command 'pwm2'"):
        sim.run(0.1)


def test_positions_are_relative_to_the_start(hover):
    sim, _ = hover()
    res = sim.run(0.1)
    assert res.timeseries.x.iloc[0] == 0.0 and res.timeseries.y.iloc[0] == 0.0
    assert res.timeseries.h.iloc[0] == pytest.approx(1.0)


def test_load_and_altitude_limits(hover):
    from afcs.sim import AltitudeLimit, LoadLimit

    sim, geo = hover()
    sim.add_condition(LoadLimit(min_nz=0.5, max_nz=1.5))
    sim.add_law(Recorder([geo.pwm_max] * 4))  # full thrust: 32 N on 13.7 N of weight, 2.3 g
    res = sim.run(3.0)
    assert res.reason.startswith("load-limit") and res.t_end < 0.5
    sim, geo = hover()
    sim.add_condition(AltitudeLimit(max_height=3.0))
    sim.add_law(Recorder([1.1 * geo.hover_pwm] * 4))
    res = sim.run(10.0)
    assert res.reason.startswith("altitude-limit") and res.timeseries.h.iloc[-1] > 3.0


def test_a_touchdown_between_samples_stops_the_run_where_it_happens(hover):
    """Ground contact lasts a few milliseconds: at 10 samples a second the check on samples alone let a
    3.8 m/s touchdown pass as "completed" (the gear had stopped the fall by the next sample)."""
    sim, _ = hover(h=1.0)
    sim.add_law(Recorder([0.0] * 4))               # motors off at 1 m
    res = sim.run(3.0, record_hz=10.0)
    assert res.reason.startswith("ground-impact: touched down at 3.")
    assert res.t_end == pytest.approx(res.timeseries.t.iloc[-1])
    assert res.t_end % 0.1 > 1e-6                   # stopped at the JSBSim step, not on a sample
    assert res.timeseries.vd.iloc[-1] > 2.0


def test_rates_and_event_times_must_be_positive_finite_numbers(hover):
    sim, _ = hover()
    for bad in (0.0, -50.0, math.nan, math.inf, "fast"):
        with pytest.raises(AfcsError, match="rate"):
            sim.run(0.1, record_hz=bad)
        with pytest.raises(AfcsError, match="rate"):
            sim.add_law(Recorder([0.0] * 4, rate_hz=bad))
    for bad in (math.nan, math.inf, "soon", None):
        with pytest.raises(AfcsError, match="time"):
            Event(t=bad, set={"pwm1": 0.0})
    with pytest.raises(AfcsError, match="dict"):
        Event(t=1.0, set=[("pwm1", 0.0)])
    for bad in (math.nan, math.inf, "full"):
        with pytest.raises(AfcsError, match="pwm1"):
            sim.set("pwm1", bad)
    assert sim.run(0.1).completed                  # nothing bad was kept


def test_a_law_that_raises_leaves_the_samples_so_far_on_the_exception(hover):
    sim, geo = hover()

    class Breaks(Recorder):
        def step(self, t, m):
            if t >= 0.5:
                raise RuntimeError("sensor bus down")
            return super().step(t, m)

    sim.add_law(Breaks([geo.hover_pwm] * 4))
    with pytest.raises(RuntimeError, match="sensor bus down") as info:
        sim.run(2.0)
    part = info.value.partial_result
    assert part.reason == "error: RuntimeError: sensor bus down"
    assert part.timeseries.t.iloc[-1] == pytest.approx(0.48) and len(part.timeseries) == 25


def _broken_qballx4(tmp_path, repo, line, old, new):
    """A JSBSim root with the Qball-X4's drag system edited on one line."""
    for d in ("aircraft/QballX4", "systems", "engine"):
        if (repo / d).exists():
            shutil.copytree(repo / d, tmp_path / d)
    f = tmp_path / "systems" / "QballX4-drag.xml"
    lines = f.read_text().splitlines()
    assert old in lines[line - 1]
    lines[line - 1] = lines[line - 1].replace(old, new)
    f.write_text("\n".join(lines) + "\n")
    return tmp_path


@pytest.mark.parametrize("line, old, new, message", [
    (25, "velocities/u-aero-fps", "velocities/u-aero-fpz", "does not run: .*u-aero-fpz does not exist"),
    (20, 'value="0.01"', 'value="abc"', "failed to load: .*numeric .*abc"),
])
def test_a_broken_model_file_is_a_model_error_that_names_file_and_line(tmp_path, repo, line, old, new, message):
    """JSBSim's own exceptions (its late binding of a misspelt property, a non-numeric attribute) reach
    users as ModelLoadError with the file and line, and the CasADi compiler says the same."""
    from afcs.model import CompileError, load

    root = _broken_qballx4(tmp_path, repo, line, old, new)
    with pytest.raises(ModelLoadError, match=message) as info:
        Simulation("QballX4", root=root).run(0.1)
    assert f"systems/QballX4-drag.xml:{line}" in str(info.value)
    with pytest.raises(CompileError, match=f"QballX4-drag.xml:{line}:"):
        load("QballX4", root=root)


def test_the_generated_readers_and_writers_convert_as_the_bound_signals_do():
    """The loop reads through generated expressions (scale and offset written as literals, the 1s and 0s
    left out): every signal of a vehicle, origin offsets included, reads as Simulation.get reads it, and a
    law's command lands on its property in the vehicle's units."""
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.laws.base import Law
    from afcs.sim.simulation import _Bound, _compiled_law_step

    sim, geo = hover_simulation(2.0)
    sim.run(0.5)                          # initialised, moved off the origin a little
    names = sorted(sim.vehicle.all_signals)
    assert sim.reader(names)() == [sim.get(n) for n in names]
    scaled = [n for n in names if sim._bind(n).scale != 1.0]
    assert scaled, "no signal with a unit conversion to check"
    pwm = _Bound("pwm1", sim._bind("pwm1").node, 2.0, 0.5)      # a command in scaled, offset units
    seen = {}

    class AsDict(Law):
        measures, commands = ("phi", "z"), ("pwm1",)

        def step(self, t, m):
            seen["dict"] = m
            return {"pwm1": 0.6}

    class AsVector(AsDict):
        def step_vector(self, t, v):
            seen["vector"] = v
            return (0.8,)

    meas = [sim._bind("phi"), sim._bind("z")]
    _compiled_law_step(AsDict(), False, meas, [pwm], None)(0.0)
    assert sim.fdm["fcs/rotor[1]/pwm-cmd"] == pytest.approx((0.6 - 0.5) / 2.0)
    assert seen["dict"] == {"phi": sim.get("phi"), "z": sim.get("z")}
    _compiled_law_step(AsVector(), True, meas, [pwm], None)(0.0)
    assert sim.fdm["fcs/rotor[1]/pwm-cmd"] == pytest.approx((0.8 - 0.5) / 2.0)
    assert seen["vector"] == [sim.get("phi"), sim.get("z")]


def test_a_law_s_vector_step_stands_in_for_its_step_only_where_it_is_the_same_law():
    """The Simulation calls step_vector in place of step only when the class that defines it defines or
    inherits that step and the law has that class's measures, commands and logs: a subclass overriding step
    alone (a gain-scheduled PID), a law whose step was replaced and one whose measures were extended keep
    their own step."""
    from afcs.laws import CascadedPID, Waypoints
    from afcs.laws.gspid import GainScheduledPID
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.sim.simulation import _vector_step

    sim, geo = hover_simulation()
    ref = Waypoints([0.0, 1.0], [(0.0, 0.0, -1.0), (0.5, 0.0, -1.0)])
    law = CascadedPID(geo, ref)
    assert _vector_step(law)
    assert "step_vector" not in GainScheduledPID.__dict__ and "step" in GainScheduledPID.__dict__

    class Stepped(CascadedPID):
        def step(self, t, m):
            return super().step(t, m)

    assert not _vector_step(Stepped(geo, ref))
    extended = CascadedPID(geo, ref)
    extended.measures = CascadedPID.measures + ("h",)
    assert not _vector_step(extended)
    patched = CascadedPID(geo, ref)
    patched.step = lambda t, m: {}                 # replaced on the instance: obeyed
    assert not _vector_step(patched)


def test_the_vector_step_flies_the_run_the_dict_step_flies():
    """A CascadedPID run through its vector step and the same law forced through its dict step (a subclass
    overriding step) record the same run, bit for bit, law logs included."""
    from afcs.laws import CascadedPID, Waypoints
    from afcs.scenarios.qballx4 import hover_simulation

    class Stepped(CascadedPID):
        def step(self, t, m):
            return super().step(t, m)

    ref = Waypoints([0.0, 2.0, 4.0], [(0.0, 0.0, -1.0), (1.0, -0.5, -1.4), (0.2, 0.3, -1.0)])
    runs = []
    for cls in (CascadedPID, Stepped):
        sim, geo = hover_simulation()
        sim.add_law(cls(geo, ref))
        runs.append(sim.run(5.0).timeseries)
    assert runs[0]["x"].abs().max() > 0.5, "the reference did not move the vehicle"
    assert runs[0].equals(runs[1])


def test_a_run_advanced_in_pieces_is_the_run_in_one_go():
    """Simulation.start and Run.advance: the same flight, law, event and samples included, advanced in
    uneven pieces (some not on a sample) records bit for bit what run() records in one go; between pieces the
    model rests at the instant reached."""
    from afcs.laws import CascadedPID, Waypoints
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.sim import Event

    ref = Waypoints([0.0, 2.0], [(0.0, 0.0, -1.0), (0.6, -0.4, -1.3)])
    results = []
    for pieces in ((1200,), (3, 397, 8, 1, 791)):
        sim, geo = hover_simulation()
        sim.add_law(CascadedPID(geo, ref))
        sim.add_event(Event(1.01, {"failures/rotor[2]/effectiveness": 0.8}))
        run = sim.start()
        for n in pieces:
            assert run.advance(n) is None
        assert run.t == pytest.approx(3.0) and sim.fdm.get_sim_time() == pytest.approx(3.0)
        results.append(run.finish())
    a, b = (r.timeseries for r in results)
    assert len(a) == 151 and a.equals(b)
    assert results[1].events and results[1].events[0].t == 1.01


def test_a_stopped_run_stays_stopped_and_steps_are_counted_whole():
    """A run a condition stopped returns its reason and does not advance; a negative number of steps is
    refused with a clear error."""
    from afcs.errors import AfcsError
    from afcs.scenarios.qballx4 import hover_simulation

    sim, geo = hover_simulation()
    sim.set("pwm1", 0.0)                              # no lift on a rotor: it rolls over
    run = sim.start()
    reason = run.advance(4000)
    assert reason and reason.startswith("attitude-limit") and run.reason == reason
    t = run.t
    assert run.advance(400) == reason and run.t == t
    assert run.finish().reason == reason
    with pytest.raises(AfcsError, match="whole number of steps"):
        sim.start().advance(-1)


def test_run_check_stops_at_the_instant_reached_and_a_per_instance_vector_step_is_taken():
    """Run.check() judges the conditions on the signals now (the sample there belongs to the next piece): a
    condition that fires from 0.11 s does not stop a piece ending at 0.12 s, but check() there does, with the
    stopping row recorded. A law whose commands are set per instance takes the vector path when its mark says
    the vector step follows them."""
    from afcs.laws.base import Law, vector_step_of
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.sim.conditions import Condition
    from afcs.sim.simulation import _vector_step

    class Hold(Law):
        def __init__(self, names, value):
            self.commands, self.value, self.rate_hz = tuple(names), value, 200.0

        def step(self, t, m):
            return dict.fromkeys(self.commands, self.value)

        @vector_step_of(step, per_instance=True)
        def step_vector(self, t, v):
            return [self.value] * len(self.commands)

    class Late(Condition):
        signals = ("h",)

        def check(self, t, values):
            return f"late at {t:.3f} s" if t > 0.11 else None

    sim, geo = hover_simulation()
    law = Hold(("pwm1", "pwm2", "pwm3", "pwm4"), geo.hover_pwm)
    assert _vector_step(law)
    sim.add_law(law)
    sim.add_condition(Late())
    run = sim.start()
    assert run.advance(48) is None and run.t == pytest.approx(0.12)
    assert run.check() == "late at 0.120 s" and run.reason == "late at 0.120 s"
    assert run.advance(8) == run.reason and run.t == pytest.approx(0.12)
    res = run.finish()
    assert res.reason == "late at 0.120 s" and res.timeseries["t"].iloc[-1] == pytest.approx(0.12)
    assert res.timeseries["pwm1"].iloc[-1] == pytest.approx(geo.hover_pwm)   # the vector step wrote it


def test_a_merged_envelope_keeps_an_infinite_height_outside():
    """NotANumber's envelope (-inf, inf) and GroundImpact's (touch, inf) on the height merge into one bound
    per signal: a row with an infinite height must still not count as quiet (NotANumber would stop the run
    on it), nor a NaN, while a finite height above the ground is quiet."""
    import math

    from afcs.sim.conditions import GroundImpact, NotANumber
    from afcs.sim.simulation import _compiled_quiet

    nan_cond = NotANumber()
    conds = [nan_cond, GroundImpact(min_height=0.0, touch_height=0.2)]
    names = sorted(set(nan_cond.signals) | {"vd"})
    index = {n: i for i, n in enumerate(names)}
    quiet, always = _compiled_quiet(conds, index)
    assert always == []
    row = [1.0] * len(names)
    assert quiet(row)
    for bad in (math.inf, -math.inf, math.nan):
        r = list(row)
        r[index["h"]] = bad
        assert not quiet(r), bad
        assert nan_cond.check(0.0, dict(zip(names, r)))
    r = list(row)
    r[index["h"]] = 0.1                     # below the touch height: GroundImpact's to look at
    assert not quiet(r)


def test_a_brief_law_is_read_only_its_first_measurements_when_it_says_so():
    """A law with brief_measures gets only that many of its first measurements on the steps after it set
    ``brief`` (the values a full read gives at the same instant), the whole sequence on the others; through
    sensors, or with a dict step, it is read in full every step."""
    from afcs.laws.base import Law, vector_step_of
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.sim.sensors import SensorGroup, SensorSpec, SensorSuite

    names = ("h", "phi", "vn", "p")

    class Brief(Law):
        rate_hz, measures, brief_measures = 100.0, names, 2

        def reset(self, t0, m):
            self.seen, self.brief = [], False

        def step(self, t, m):
            return dict(zip((), self.step_vector(t, [m[n] for n in self.measures])))

        @vector_step_of(step)
        def step_vector(self, t, v):
            self.seen.append((t, list(v)))
            self.brief = len(self.seen) % 3 != 0          # two brief steps, then a full one
            return ()

    class Full(Brief):
        brief_measures = 0

    class Dict(Brief):
        def step(self, t, m):
            self.seen.append((t, [m[n] for n in self.measures]))
            self.brief = True
            return {}

    sim, _ = hover_simulation()
    brief, full, as_dict, sensed = Brief(), Full(), Dict(), Brief()
    for law in (brief, full, as_dict):
        sim.add_law(law)
    sim.add_law(sensed, sensors=SensorSuite([SensorGroup("exact", {n: SensorSpec() for n in names})]))
    sim.run(0.5)
    lengths = [len(v) for _, v in brief.seen]
    assert len(lengths) == 51 and lengths == [4 if (i % 3 == 0) else 2 for i in range(51)]
    assert all(tb == tf and vb == vf[:len(vb)] for (tb, vb), (tf, vf) in zip(brief.seen, full.seen))
    assert {len(v) for _, v in full.seen} == {len(v) for _, v in as_dict.seen} == {len(v) for _, v in sensed.seen} \
        == {4}
    assert any(v[0] != full.seen[0][1][0] for _, v in full.seen), "the height never moved: nothing compared"
    # a count of its measurements, nothing else
    from afcs.errors import ParameterError

    for bad in (-1, 5, 2.0, True, float("nan"), "2"):
        law = Brief()
        law.brief_measures = bad
        with pytest.raises(ParameterError, match="brief_measures"):
            hover_simulation()[0].add_law(law)


def test_a_law_is_given_its_reset_measures_at_its_reset_only():
    """reset_measures are read once, when the law is reset (at the run's start, or when it is added to a
    run under way), beside its measurements, and never in a step; a name also measured keeps the
    sensors' value. Bad names are refused when the law is added."""
    from afcs.errors import ParameterError, PropertyError
    from afcs.laws.base import Law
    from afcs.scenarios.qballx4 import hover_simulation
    from afcs.sim.sensors import SensorGroup, SensorSpec, SensorSuite

    class Once(Law):
        rate_hz, measures, reset_measures = 100.0, ("h",), ("simulation/dt", "simulation/integrator/rate/translational",
                                                           "h")

        def reset(self, t0, m):
            self.at_reset, self.steps = dict(m), []

        def step(self, t, m):
            self.steps.append(dict(m))
            return {}

    sim, _ = hover_simulation()
    law = sim.add_law(Once())
    biased = sim.add_law(Once(), sensors=SensorSuite([SensorGroup("h", {"h": SensorSpec(bias=0.5)})]))
    sim.run(0.05)
    assert law.at_reset["simulation/dt"] == pytest.approx(sim.dt) and law.at_reset[
        "simulation/integrator/rate/translational"] == 3.0                      # JSBSim's default, AB2
    assert biased.at_reset["h"] == pytest.approx(law.at_reset["h"] + 0.5)       # the measured one
    assert len(law.steps) == 6 and all(set(m) == {"h"} for m in law.steps)
    # added to a run under way, it is reset at once, on the settings of that moment
    sim.fdm["simulation/integrator/rate/translational"] = 4
    late = sim.add_law(Once())
    assert late.at_reset["simulation/integrator/rate/translational"] == 4.0 and not late.steps
    for bad, err, match in (("simulation/dt", ParameterError, "not a sequence of names"),
                            ((1.0,), ParameterError, "not a sequence of names"),
                            (("no/such-property",), PropertyError, "no/such-property")):
        one = Once()
        one.reset_measures = bad
        with pytest.raises(err, match=match):
            hover_simulation()[0].add_law(one)
