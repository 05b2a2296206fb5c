"""RECOVER scenarios: the nominal profile passes every phase; failures run to a verdict."""

import math

import pytest

from afcs.cli import main
from afcs.errors import ParameterError
from afcs.scenarios import get_scenario
from afcs.scenarios.recover import FAILURES

TERMINATIONS = ("completed", "ground-impact", "attitude-limit", "load-limit", "nan")


@pytest.fixture(scope="module")
def nominal():
    return get_scenario("recover-nominal").run()


def test_nominal_passes_every_phase_with_the_baseline(nominal):
    assert nominal.reason == "completed"
    failed = [str(v) for v in nominal.verdicts if not v.passed]
    assert not failed, failed
    names = {v.name for v in nominal.verdicts}
    for phase in ("normal", "straight-and-level", "turn", "localiser", "glideslope", "final"):
        assert f"{phase}: reached" in names
    # the phases come in flight order
    starts = [nominal.metrics[f"{p}.start_s"] for p in ("normal", "straight-and-level", "turn", "localiser",
                                                         "glideslope", "final")]
    assert starts == sorted(starts)


def test_nominal_holds_at_another_weight_speed_and_crosswind():
    r = get_scenario("recover-nominal").run(weight_t=250.0, cruise_kias=250.0, approach_kias=160.0,
                                           windshear_mps=-12.0)
    assert r.passed, [str(v) for v in r.verdicts if not v.passed]


def test_windshear_displaces_the_aircraft_and_the_localiser_brings_it_back(nominal):
    df = nominal.timeseries
    t_shear = [e.t for e in nominal.sim.events if e.label == "windshear"][0]
    after = df[df["t"] > t_shear]
    assert after["cross_m"].abs().max() > 3.0          # a real displacement
    assert nominal.metrics["final.threshold_cross"] < 15.0


@pytest.mark.parametrize("failure", sorted(FAILURES))
def test_failure_scenarios_run_to_a_verdict(failure):
    r = get_scenario(f"recover-{failure}").run()
    assert r.reason.startswith(TERMINATIONS), r.reason
    assert r.verdicts and any(v.name == "recovery: reached" for v in r.verdicts)
    df = r.timeseries
    for channel, value in FAILURES[failure][0].items():
        assert df[df["t"] < 19.9][channel].eq(0).all()
        assert df[df["t"] > 20.1][channel].iloc[0] == value


def test_the_baseline_does_not_survive_flight1862():
    r = get_scenario("recover-flight1862").run()
    assert not r.passed
    # the wheel keeps the wings near level through the recovery, but with no rudder channel
    # against the asymmetric thrust the heading drifts and the aircraft departs later: a
    # named termination
    assert r.metrics["recovery.max_bank"] < math.radians(30)
    assert r.reason.startswith(("ground-impact", "attitude-limit", "load-limit"))
    assert r.metrics["straight-and-level.max_bank"] > math.radians(45)


def test_cli_strict_exit_status(tmp_path):
    assert main(["run", "recover-nominal", "--strict", "--no-progress", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "track.png").is_file() and (tmp_path / "metrics.json").is_file()


def test_unknown_law_set_is_a_clear_error():
    with pytest.raises(ParameterError, match="control"):
        get_scenario("recover-nominal").run(control="ndi")


def _weather(seed, turbulence="moderate"):
    """60 s of the nominal profile with the approach's wind and turbulence from its fifth second."""
    r = get_scenario("recover-nominal").run(duration=60.0, turbulence=turbulence, turbulence_seed=seed,
                                            wind_mps=8.0, wind_from_deg=300.0, approach_along_m=39900.0)
    ev = next(e for e in r.sim.events if e.label == "approach weather")
    return r.timeseries, ev


def test_the_approach_turbulence_shakes_the_aircraft_the_same_way_for_a_seed():
    df, ev = _weather(1)
    # the wind from 300 deg true, 8 m/s, blows towards 120 deg: south-east
    assert ev.set["atmosphere/wind-north-fps"] * 0.3048 == pytest.approx(-8.0 * math.cos(math.radians(300.0)))
    assert ev.set["atmosphere/wind-east-fps"] * 0.3048 == pytest.approx(-8.0 * math.sin(math.radians(300.0)))
    assert ev.set["atmosphere/turbulence/milspec/severity"] == 4.0            # moderate: 1e-3 exceedance
    before, after = df[df["t"] < ev.t], df[df["t"] > ev.t + 5.0]
    assert after["nz"].std() > 3.0 * before["nz"].std()
    again, _ = _weather(1)
    other, _ = _weather(2)
    assert again["nz"].equals(df["nz"])                                       # bit for bit
    assert not other["nz"].equals(df["nz"])
    calm, calm_ev = _weather(1, "none")
    assert "atmosphere/turb-type" not in calm_ev.set
    assert calm[calm["t"] > ev.t + 5.0]["nz"].std() < 0.5 * after["nz"].std()


def test_the_cg_parameter_moves_the_trimmed_cg_forward():
    from afcs.model import load
    from afcs.scenarios.recover import loading

    model = load("B747RECOVER")
    cg = model.output_function(["inertia/cg-x-in"])
    x = []
    for fore in (0.3, 0.7):
        p = model.p0(**{**loading(300e3, model=model), "inertia/payload-fore-fraction": fore})
        x.append(float(cg(model.x0(h=1000.0), model.u0(), p)))
    assert x[1] < x[0] - 1.0              # SI, x aft positive: 40 % of the payload (50,000 lb) forward, 2 m
    with pytest.raises(ParameterError, match="turbulence"):
        get_scenario("recover-nominal").run(turbulence="stormy")


@pytest.mark.parametrize("course_deg, along", [(267.0, 0.0), (267.0, 5000.0), (87.0, 1000.0), (300.0, -200.0)])
def test_the_threshold_conditions_sample_envelope_holds_no_stop(course_deg, along):
    """Inside the envelope the along-track distance is above the stop's, at the band's corners on the
    longitude bound and at random points; just outside the bound it can be at or below (so the
    envelope is not a band left wide open)."""
    import numpy as np

    from afcs.laws.transport import ApproachPath
    from afcs.scenarios.recover import _Reached, approach_path

    base = approach_path()
    path = ApproachPath(threshold_lat=base.threshold_lat, threshold_lon=base.threshold_lon,
                        course=math.radians(course_deg))
    env = _Reached(path=path, along=along).sample_envelope()
    (la, lb), (oa, ob) = env["lat"], env["lon"]
    edge = np.nextafter(oa, math.inf) if math.isfinite(oa) else np.nextafter(ob, -math.inf)
    rng = np.random.default_rng(7)
    lats = np.r_[np.nextafter(la, math.inf), np.nextafter(lb, -math.inf), rng.uniform(la, lb, 3000)]
    far = (edge + 0.3) if math.isfinite(oa) else (edge - 0.3)
    lons = np.r_[edge, edge, rng.uniform(min(edge, far), max(edge, far), 3000)]
    a = np.array([path.deviations(x, y, 0.0)[0] for x, y in zip(lats, lons)])
    assert (a > along).all()
    # at the band's middle the bound is the stop plus the band's worst case (the latitude's share of the
    # along-track distance at the band's edge) and no more
    mid = path.deviations(0.5 * (la + lb), edge, 0.0)[0]
    assert along < mid < along + abs(math.cos(path.course)) * 6.4e6 * _Reached.BAND + 500.0
    # a course near north or south has none
    north = ApproachPath(threshold_lat=base.threshold_lat, threshold_lon=base.threshold_lon, course=math.radians(10.0))
    assert _Reached(path=north, along=along).sample_envelope() is None


def test_the_envelope_changes_nothing_but_how_often_the_stop_is_checked(nominal, monkeypatch):
    """recover-nominal with the threshold's sample envelope (many samples a compiled call) and without it
    (a call and a check each sample): the same record bit for bit, the same stop and verdicts."""
    from afcs.scenarios.recover import _Reached
    from afcs.sim import native
    from afcs.sim.simulation import _Segments

    spans, spec = [], _Segments.spec
    monkeypatch.setattr(_Segments, "spec", lambda self, span: spans.append(span) or spec(self, span))
    get_scenario("recover-nominal").run(duration=120.0)
    if native.unavailable() is None:            # (the envelope lets a call take many samples)
        assert max(spans) > 12
    spans.clear()
    monkeypatch.setattr(_Reached, "sample_envelope", lambda self: None)
    plain = get_scenario("recover-nominal").run()
    assert not spans or max(spans) == 12        # a sample a call: the stop checked at every sample
    assert nominal.timeseries.equals(plain.timeseries)
    assert nominal.reason == plain.reason and nominal.metrics == plain.metrics
    assert [(v.name, v.passed) for v in nominal.verdicts] == [(v.name, v.passed) for v in plain.verdicts]
