"""ch47-cable-failure (book ch. 6 section 4): the front hook fails at 26 s under the PID pilot."""

import pytest

from afcs.errors import ParameterError
from afcs.scenarios import get_scenario
from afcs.scenarios.ch47 import ads33_level


@pytest.fixture(scope="module")
def book_case():
    return get_scenario("ch47-cable-failure").run(speed_kt=50.0, load_kg=2000.0, suspension=2, reaction_s=1.0)


def test_book_case_runs_and_reports(book_case):
    m = book_case.metrics
    for key in ("peak_pitch_rate_deg_s", "max_sling_tension_n", "ads33_level", "recovered"):
        assert key in m
    # the chapter: 8.6 deg/s for the PID pilot with a 1 s reaction
    assert m["peak_pitch_rate_deg_s"] == pytest.approx(8.6, rel=0.15)
    # after the front hook goes, the rear slings carry the load and snatch: more than its weight
    assert m["max_sling_tension_n"] > 2000.0 * 9.81 / 2
    assert m["load_carried"] == 1.0
    df = book_case.timeseries
    assert (df[df["t"] > 26.01]["tension.front-left"] == 0).all()


def test_a_slower_pilot_lets_the_pitch_rate_grow(book_case):
    quick = get_scenario("ch47-cable-failure").run(reaction_s=0.0)
    slow = get_scenario("ch47-cable-failure").run(reaction_s=2.0)
    assert quick.metrics["peak_pitch_rate_deg_s"] <= book_case.metrics["peak_pitch_rate_deg_s"] + 1e-9
    assert book_case.metrics["peak_pitch_rate_deg_s"] <= slow.metrics["peak_pitch_rate_deg_s"] + 1e-9


def test_ads33_levels():
    assert ads33_level(2.9, 0.04) == 1
    assert ads33_level(3.1, 0.04) == 2
    assert ads33_level(9.0, 0.3) == 3
    assert ads33_level(25.0, 0.1) == 4


@pytest.fixture(scope="module")
def afcs():
    return get_scenario("ch47-cable-failure").run(control="afcs")


def test_the_afcs_damps_the_pitch_rate_the_pid_pilot_lets_through(book_case, afcs):
    """Book: 8.6 deg/s with the PID pilot, 7.6 deg/s with the longitudinal AFCS (1 s reaction)."""
    assert afcs.metrics["peak_pitch_rate_deg_s"] < book_case.metrics["peak_pitch_rate_deg_s"]
    assert afcs.metrics["peak_pitch_rate_deg_s"] == pytest.approx(7.6, rel=0.15)
    assert afcs.metrics["recovered"] == 1.0


def test_the_dash_settles_on_its_schedule_while_the_pilot_flies(afcs):
    """Switched on at the trim, the DASH goes to its airspeed schedule and the pilot backs the stick off.

    The book: about 6.3 cm, settled in about 25 s (Fig. 9); ours, on our schedule, is
    smaller and quicker at 50 kt (docs/vehicles/CH47.md says why).
    """
    m, df = afcs.metrics, afcs.timeseries
    assert 0.0 < m["dash_settling_s"] < 25.0
    at = df[df["t"] <= 25.0]
    # the schedule at the flown airspeed (0.60 cm at 50 kt, 1.31 at 60 kt)
    v_kt = at["heli_vt"].iloc[-1] / (1852.0 / 3600.0)
    assert m["dash_settled_cm"] == pytest.approx(0.60 + (v_kt - 50.0) * 0.071, abs=0.05)
    # total longitudinal input unchanged: what the DASH adds the stick gives back
    total = at["longitudinal"] + at["afcs.dash"] + at["afcs.ilca"]
    assert abs(total.iloc[-1] - total.iloc[0]) < 0.1 * abs(at["afcs.dash"].iloc[-1])
    assert at["longitudinal"].iloc[-1] == pytest.approx(at["longitudinal"].iloc[0] - at["afcs.dash"].iloc[-1],
                                                        abs=1e-3)


def test_far_from_its_schedule_the_dash_moves_at_the_transition_rate():
    """At 120 kt it starts 5 cm out of step: 20 % of its 2.6 cm/s until within 1 cm (section 2)."""
    r = get_scenario("ch47-cable-failure").run(control="afcs", speed_kt=120.0)
    df = r.timeseries
    early = df[(df["t"] > 0.5) & (df["t"] < 5.0)]
    rate = early["afcs.dash"].diff() / early["t"].diff()
    assert rate.max() == pytest.approx(0.2 * 0.026, rel=0.05)
    assert r.metrics["dash_settled_cm"] > 4.0
    assert r.metrics["dash_settling_s"] > (r.metrics["dash_settled_cm"] - 1.0) / 0.52


def test_unknown_control_is_refused():
    with pytest.raises(ParameterError, match="pid or afcs"):
        get_scenario("ch47-cable-failure").run(control="ndi")


def test_afcs_holds_a_trimmed_flight_with_the_stick_fixed():
    """Attitude and airspeed hold through the DASH, rate damping through the ILCA: 35 s at 50 kt."""
    import math

    from afcs.laws.helicopter import PIDPilot
    from afcs.model import load, trim
    from afcs.model.trim import Condition
    from afcs.sim import Event, Simulation

    kt = 1852.0 / 3600.0
    r = trim(load("CH47"), Condition(airspeed=50 * kt, altitude=300.0))
    sim = Simulation("CH47", dt=1.0 / 400.0)
    sim.set_trim(r)
    u = r.inputs
    pilot = PIDPilot({"collective": u["fcs/ch47/collective-cm"], "longitudinal": u["fcs/ch47/longitudinal-cm"],
                      "lateral": u["fcs/ch47/lateral-cm"], "pedal": u["fcs/ch47/pedal-cm"],
                      "theta": r.state["theta"], "speed": 50 * kt, "heading": r.state["psi"], "height": r.state["h"]})
    sim.add_law(pilot)
    # switched on at the start (the DASH settles with the pilot flying), handed over at 25 s
    sim.add_event(Event(0.0, {"fcs/ch47/afcs-engage": 1.0}))
    pilot.hand_over_longitudinal(25.0)
    sim.add_event(Event(25.0, {"fcs/ch47/afcs/speed-ref-fps": r.value("vt") / 0.3048,
                               "fcs/ch47/afcs/theta-ref-rad": r.state["theta"], "fcs/ch47/afcs/hold-engage": 1.0}))
    df = sim.run(60.0, record_hz=10.0).timeseries
    late = df[df["t"] > 25.0]
    assert (late["theta"] - r.state["theta"]).abs().max() < math.radians(0.5)
    assert (late["u"] - late["u"].iloc[0]).abs().max() < 0.3
    assert late["afcs.dash"].abs().max() < 0.065         # within its authority
    assert abs(late["afcs.dash"].iloc[-1] - late["afcs.dash"].iloc[-50]) < 1e-4   # settled


def test_a_run_that_stops_before_the_failure_is_not_recovered_and_raises_nothing():
    """A coupled run ended by a condition before the hook opens (26 s): no transient to assess."""
    import math

    import pandas as pd

    from afcs.model.slings import suspension
    from afcs.scenarios.ch47 import CableFailureScenario

    df = pd.DataFrame({"t": [0.0, 0.02, 0.04]})
    m = CableFailureScenario.assess(df, suspension(2), {})
    assert m["recovered"] == 0.0 and math.isnan(m["ads33_level"])


def test_on_a_tactical_ins_the_pilot_recovers_as_on_the_truth(book_case):
    """nav=ins: the PID pilot holds speed, height and heading on the GNSS-aided INS's solution through the
    front-hook failure. The verdicts are the truth run's, the peak pitch rate within 5 % of it (the
    failure transient is the aircraft's, not the navigation's), and the solution stays within metres and a
    few degrees of the truth (the initial heading error of a transfer alignment, 2 deg 1 sigma)."""
    ins = get_scenario("ch47-cable-failure").run(speed_kt=50.0, load_kg=2000.0, suspension=2, reaction_s=1.0,
                                                  nav="ins")
    m, ref = ins.metrics, book_case.metrics
    assert [v.passed for v in ins.verdicts] == [v.passed for v in book_case.verdicts]
    assert m["peak_pitch_rate_deg_s"] == pytest.approx(ref["peak_pitch_rate_deg_s"], rel=0.05)
    assert 0.1 < m["nav.max_horizontal_error"] < 6.0
    assert m["nav.max_attitude_error"] < 0.1
    # the pilot flew on the solution: its small errors moved the flight (not bit for bit the truth run)
    assert m["max_sling_tension_n"] != ref["max_sling_tension_n"]


def test_navigation_options_are_refused_on_the_truth_and_unknown_grades_anywhere():
    sc = get_scenario("ch47-cable-failure")
    with pytest.raises(ParameterError, match="nav=ins"):
        sc.run(nav_imu="consumer")
    with pytest.raises(ParameterError):
        sc.run(nav="gps")
    with pytest.raises(Exception, match="IMU grade"):
        sc.run(nav="ins", nav_imu="quantum")
