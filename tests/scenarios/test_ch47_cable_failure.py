"""ch47-cable-failure (book ch. 6 section 4): the front hook fails at 26 s under the PID pilot."""

import pytest

import numpy as np

from afcs.assess.criteria import ADS33_FAILURE_TRANSIENTS, ADS33_NO_RECOVERY_S, ads33_failure_level
from afcs.errors import ParameterError
from afcs.scenarios import get_scenario
from afcs.scenarios.ch47 import FAIL_TIME, ads33_level
from afcs.units import G0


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


def test_the_verdict_is_the_ads33_peak_change_over_every_step_of_the_3_s(book_case):
    """ADS-33E-PRF 3.1.14.4 limits the peak change of n_x, n_y, n_z: no average. The window is recorded at
    the integration rate, the peak is taken over it, and the verdict follows the standard's table."""
    m, df = book_case.metrics, book_case.timeseries
    w = df[(df["t"] >= FAIL_TIME - 1e-9) & (df["t"] <= FAIL_TIME + ADS33_NO_RECOVERY_S + 1e-9)]
    assert np.allclose(np.diff(w["t"]), 1.0 / 400.0)           # every step, not 50 Hz samples
    ref = df[df["t"] < FAIL_TIME].iloc[-1]
    peak = max((w[a] - ref[a]).abs().max() for a in ("heli_nx", "heli_ny", "heli_nz"))
    assert m["max_accel_change_g"] == pytest.approx(peak, rel=1e-12)
    assert m["max_accel_change_avg_g"] < m["max_accel_change_g"]      # our diagnostic, never the verdict
    assert m["ads33_level"] == ads33_failure_level(m["max_attitude_change_deg"], m["max_accel_change_g"])
    assert m["ads33_attitude_level"] == ads33_failure_level(m["max_attitude_change_deg"], float("nan"))
    level3_g = ADS33_FAILURE_TRANSIENTS[2][1]
    # the book case: the attitudes stay within Level 3, the load factor's peak does not, so it is
    # Level 4 and not recovered by the standard (the chapter finds it recoverable)
    assert m["ads33_attitude_level"] <= 3
    assert m["max_accel_change_g"] > level3_g
    assert m["ads33_level"] == 4 and m["recovered"] == 0.0
    assert not next(v for v in book_case.verdicts if v.metric == "recovered").passed


def test_the_load_factor_peak_is_the_slings_force_on_the_helicopter(book_case):
    """A snatch lasts a few hundredths of a second: the rotors' thrust (0.1 s inflow lag) does not follow,
    and the helicopter's load factor change is the change of the slings' pull over its weight. Their
    force alone is beyond Level 3 of ADS-33 (0.4 g): the verdict is the slings', not the pilot's."""
    m, df = book_case.metrics, book_case.timeseries
    mass = 14968.6                               # kg, the CH-47 of Appendix B (aircraft/CH47)
    ref = df[df["t"] < FAIL_TIME].iloc[-1]
    w = df[(df["t"] >= FAIL_TIME) & (df["t"] <= FAIL_TIME + ADS33_NO_RECOVERY_S)]
    # the slings' downward pull on the helicopter written at a step acts over the next one
    pull = -(w["sling_fd"] - ref["sling_fd"]).to_numpy()[:-1] / (mass * G0)
    dn = (w["heli_nz"] - ref["heli_nz"]).to_numpy()[1:]
    k = int(np.argmax(np.abs(dn)))
    assert abs(dn[k]) > ADS33_FAILURE_TRANSIENTS[2][1]
    assert dn[k] == pytest.approx(pull[k], abs=0.1 * abs(dn[k]))
    assert m["max_sling_load_factor_g"] > ADS33_FAILURE_TRANSIENTS[2][1]


def test_a_slower_pilot_lets_the_pitch_rate_grow(book_case):
    quick = get_scenario("ch47-cable-failure").run(reaction_s=0.0)
    slow = get_scenario("ch47-cable-failure").run(reaction_s=2.0)
    assert quick.metrics["peak_pitch_rate_deg_s"] <= book_case.metrics["peak_pitch_rate_deg_s"] + 1e-9
    assert book_case.metrics["peak_pitch_rate_deg_s"] <= slow.metrics["peak_pitch_rate_deg_s"] + 1e-9


def test_ads33_levels():
    """ADS-33E-PRF 3.1.14.4 as the chapter's Table 1: 3 / 10 / 24 deg and 0.05 / 0.2 / 0.4 g."""
    assert ads33_level(2.9, 0.04) == 1
    assert ads33_level(3.1, 0.04) == 2
    assert ads33_level(9.0, 0.3) == 3
    assert ads33_level(25.0, 0.1) == 4
    assert ads33_level(2.0, 0.41) == 4                  # the acceleration alone decides it
    assert ads33_failure_level(9.0, float("nan")) == 2   # the attitudes alone (a diagnostic)


@pytest.fixture(scope="module")
def afcs():
    return get_scenario("ch47-cable-failure").run(control="afcs")


def test_the_afcs_damps_the_pitch_rate_the_pid_pilot_lets_through(book_case, afcs):
    """Book: 8.6 deg/s with the PID pilot, 7.6 deg/s with the longitudinal AFCS (1 s reaction)."""
    assert afcs.metrics["peak_pitch_rate_deg_s"] < book_case.metrics["peak_pitch_rate_deg_s"]
    assert afcs.metrics["peak_pitch_rate_deg_s"] == pytest.approx(7.6, rel=0.15)
    # the verdict is the standard's, with the AFCS as without it
    m = afcs.metrics
    assert m["recovered"] == float(m["ads33_level"] <= 3 and m["load_carried"] == 1.0)


def test_the_afcs_changes_the_loads_roll_and_yaw_as_fig_11_says(book_case, afcs):
    """Book Fig. 11 (section 4): with the longitudinal AFCS the container's roll rate goes further negative
    and its yaw rate swings wider after the failure. Body rates over the 5 s after it, at the scenario's
    400 Hz. (Their size is not converged in the step: see the long test below.)"""
    pid, on = book_case.metrics, afcs.metrics
    assert on["load_min_roll_rate_deg_s"] < pid["load_min_roll_rate_deg_s"]
    assert on["load_peak_yaw_rate_deg_s"] > pid["load_peak_yaw_rate_deg_s"]
    assert on["load_rms_yaw_rate_deg_s"] > pid["load_rms_yaw_rate_deg_s"]


@pytest.fixture(scope="module")
def finer():
    """The book case, PID and AFCS, at 800 and 1600 Hz."""
    sc = get_scenario("ch47-cable-failure")
    return {(hz, c): sc.run(control=c, rate_hz=hz).metrics for hz in (800.0, 1600.0) for c in ("pid", "afcs")}


@pytest.mark.long
def test_the_snatch_converges_in_the_step_and_the_loads_roll_and_yaw_do_not(book_case, finer):
    """The failure transient (peak load factor, attitude, pitch rate) is the same within 3 % at 400, 800
    and 1600 Hz, the peak sling tension within the 5 % a snatch overshoots by at 400 Hz
    (tests/sim/test_coupled.py). The container's roll and yaw are not: it tumbles on slings that snatch
    taut and slack, and its lateral motion grows out of small asymmetries at a rate that depends on the
    step (its RMS roll rate changes by more than a quarter from one step to the next)."""
    runs = [book_case.metrics, finer[(800.0, "pid")], finer[(1600.0, "pid")]]
    for key in ("max_accel_change_g", "max_attitude_change_deg", "peak_pitch_rate_deg_s", "max_sling_tension_n"):
        tol = 0.05 if key == "max_sling_tension_n" else 0.03
        assert runs[0][key] == pytest.approx(runs[2][key], rel=tol), key
        assert runs[1][key] == pytest.approx(runs[2][key], rel=0.03), key
    roll = [m["load_rms_roll_rate_deg_s"] for m in runs]
    assert all(abs(a - b) > 0.25 * b for a, b in zip(roll, roll[1:]))


@pytest.mark.long
@pytest.mark.parametrize("hz", [800.0, 1600.0])
def test_the_afcs_widens_the_loads_yaw_swing_at_finer_steps(finer, hz):
    """Fig. 11's larger yaw-rate amplitude with the AFCS holds at every step tried."""
    pid, on = finer[(hz, "pid")], finer[(hz, "afcs")]
    assert on["load_peak_yaw_rate_deg_s"] > pid["load_peak_yaw_rate_deg_s"]
    assert on["load_rms_yaw_rate_deg_s"] > pid["load_rms_yaw_rate_deg_s"]


@pytest.mark.long
@pytest.mark.parametrize("hz", [800.0, pytest.param(1600.0, marks=pytest.mark.xfail(
    strict=True, reason="at 1600 Hz the PID run's most negative roll rate is the larger one"))])
def test_the_afcs_drives_the_loads_roll_rate_further_negative_at_finer_steps(finer, hz):
    """Fig. 11's more negative roll rate with the AFCS: not at every step (the claim is not robust here)."""
    assert finer[(hz, "afcs")]["load_min_roll_rate_deg_s"] < finer[(hz, "pid")]["load_min_roll_rate_deg_s"]


@pytest.fixture(scope="module")
def three_point():
    return get_scenario("ch47-cable-failure").run(speed_kt=50.0, load_kg=2000.0, suspension=3, reaction_s=1.0)


def test_two_and_three_points_carry_the_load_differently_after_the_failure(book_case, three_point):
    """On two points the rear V pair alone catches the container, which swings nose-down past the pitch
    it would hang at from its rear top edge (its centre l/2 ahead of and h/2 below that edge: -67 deg).
    On three points the redundant pair from the centre hook takes it by the middle of its top edges,
    below which its centre lies, the rear pair goes slack, and it never pitches that far; the
    helicopter's pitch reaction is milder (the chapter: less violent reactions with the redundant HUSLE).
    Both are Level 4 by the load factor's peak; by their attitudes three points are the better."""
    from afcs.model.slings import H_L, L_L

    hang = -np.degrees(np.arctan2(L_L / 2, H_L / 2))
    two, three = book_case.timeseries, three_point.timeseries
    a2, a3 = two[two["t"] > FAIL_TIME], three[three["t"] > FAIL_TIME]

    def impulse(df, names):                      # N s carried by the named slings after the failure
        return float(np.trapezoid(df[names].sum(axis=1), df["t"]))

    rear = ["tension.rear-left", "tension.rear-right"]
    red = ["tension.redundant-left", "tension.redundant-right"]
    assert impulse(a3, red) > 2.0 * impulse(a3, rear)
    assert impulse(a2, rear) > 0.9 * 2000.0 * 9.81 * (a2["t"].iloc[-1] - FAIL_TIME)   # the weight, and more
    m2, m3 = book_case.metrics, three_point.metrics
    assert m2["load_min_pitch_deg"] < hang - 10.0 < hang < m3["load_min_pitch_deg"]
    assert m3["peak_pitch_rate_deg_s"] < 0.5 * m2["peak_pitch_rate_deg_s"]
    assert m3["max_attitude_change_deg"] < m2["max_attitude_change_deg"]
    assert m2["ads33_level"] == m3["ads33_level"] == 4
    assert m3["ads33_attitude_level"] < m2["ads33_attitude_level"]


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

    from afcs.model import load, trim
    from afcs.model.trim import Condition
    from afcs.scenarios.ch47 import trim_pilot
    from afcs.sim import Event, Simulation

    kt = 1852.0 / 3600.0
    r = trim(load("CH47"), Condition(airspeed=50 * kt, altitude=300.0))
    sim = Simulation("CH47", dt=1.0 / 400.0)
    sim.set_trim(r)
    pilot = trim_pilot(r, 50 * kt)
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
    assert math.isnan(m["load_rms_yaw_rate_deg_s"]) and math.isnan(m["max_accel_change_avg_g"])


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
