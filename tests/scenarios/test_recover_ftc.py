"""RECOVER with the fault-tolerant laws: every phase passed, the identification against the truth, the limits.

Each case flies the whole profile on noisy, biased, delayed sensors (seed 0).
"""

import math

import pytest

from afcs.model import load
from afcs.scenarios import get_scenario
from afcs.scenarios.recover import FAILURES, loading
from afcs.scenarios.recover_ftc import lateral_attainability

MUST_HOLD = ("rudder-runaway", "stabiliser-runaway", "elevator-jam", "aileron-stuck", "flight1862")
#: The control derivatives the adaptive law inverts: after the identification phase each is within
#: its tolerance of the failed aircraft's (afcs.scenarios.recover_ftc.ID_TOLERANCE).
CONTROL_DERIVATIVES = ("Cl_da", "Cm_de", "Cn_dr", "Cm_ih")


#: make test flies each law once on a must-hold failure (the adaptive law on Flight 1862, the README's
#: example; the incremental on the rudder runaway) and the adaptive law on the lost fin below; make
#: test-long flies the other eight (the suite's time on CI is what this trades against)
_MAKE_TEST = {("flight1862", "andi"), ("rudder-runaway", "indi")}
_LONG = {(f, law) for f in MUST_HOLD for law in ("andi", "indi")} - _MAKE_TEST
CASES = [pytest.param(f, law, marks=pytest.mark.long) if (f, law) in _LONG else (f, law)
         for f in MUST_HOLD for law in ("andi", "indi")]


def _protected_within_the_true_envelope(scenario, r):
    """Each envelope the adaptive law found from its identified model, against the failed aircraft's
    own at that moment (the same effectors, the compiled model's exact regression): the bank, speed
    and flight-path commands it let through until the next one lie inside the true envelope."""
    from dataclasses import replace

    import numpy as np

    from afcs.fdd.envelope import identified_envelope
    from afcs.scenarios.recover_ftc import identification_truth

    model, tr, law = scenario._ident_context
    df = r.timeseries
    ends = [e[0] for e in law.envelopes[1:]] + [math.inf]
    assert law.envelopes, "no envelope found"
    for (t, ac, h, tas, a_max, gamma, _), t_next in zip(law.envelopes, ends):
        row = df.iloc[(df["t"] - t).abs().argmin()]
        theta, _ = identification_truth(model, tr, row, FAILURES[scenario.failure][0], onboard=law.geo)
        truth = identified_envelope(replace(ac, theta=np.nan_to_num(theta)), h, tas, a_max, turn_gamma=gamma)
        w = df[(df["t"] > t + 0.5) & (df["t"] < t_next)]
        assert (w["phi_cmd"] <= truth.bank_right + 1e-9).all() and (w["phi_cmd"] >= truth.bank_left - 1e-9).all(), t
        assert (w["speed_cmd"] >= truth.min_speed).all(), t
        assert (w["gamma_cmd"] <= truth.max_climb).all(), t


@pytest.mark.parametrize("failure, law", CASES)
def test_the_fault_tolerant_laws_bring_the_failed_aircraft_to_the_threshold_passing_every_phase(failure, law):
    scenario = get_scenario(f"recover-{failure}")
    r = scenario.run(control=law)
    failed = [str(v) for v in r.verdicts if not v.passed]
    assert r.reason == "completed" and not failed, (r.reason, failed)
    assert r.metrics["phases_passed"] == r.metrics["phases_total"] == 7
    if law == "andi":
        # the identification found the failed aircraft's control derivatives
        for name in CONTROL_DERIVATIVES:
            assert r.metrics[f"id.{name}.error_ratio"] <= 1.0, (name, r.metrics[f"id.{name}.estimate"],
                                                                 r.metrics[f"id.{name}.true"])
        # the envelope protection kept its commands inside the failed aircraft's true envelope
        _protected_within_the_true_envelope(scenario, r)
    else:
        assert math.isnan(r.metrics.get("id.convergence_s", math.nan))      # INDI identifies nothing


def test_without_a_fin_the_adaptive_law_finds_the_rudders_gone_and_flies_the_profile():
    r = get_scenario("recover-vertical-tail-loss").run(control="andi")
    failed = [str(v) for v in r.verdicts if not v.passed]
    assert r.reason == "completed" and not failed, (r.reason, failed)
    m = r.metrics
    # the rudders' yaw effectiveness identified as gone (the truth is zero), the weathercock
    # stability as lost (Cn_beta < 0), each within its tolerance of the truth
    assert m["id.Cn_dr.true"] == pytest.approx(0.0, abs=1e-12)
    assert abs(m["id.Cn_dr.estimate"]) < 0.3 * abs(m["id.Cn_dr.prior"])
    assert m["id.Cn_beta.true"] < 0.0 and m["id.Cn_beta.estimate"] < 0.0 < m["id.Cn_beta.prior"]
    assert m["id.Cn_r.error_ratio"] <= 1.0


@pytest.mark.long
def test_the_incremental_law_flies_without_a_fin_once_it_identifies_the_control_effectiveness():
    """INDI's gap on the lost fin is what it knows: with the online identification's control
    effectiveness instead of the a-priori one it flies every phase (docs/scenarios/recover.md)."""
    r = get_scenario("recover-vertical-tail-loss").run(control="indi", identification="on")
    failed = [str(v) for v in r.verdicts if not v.passed]
    assert r.reason == "completed" and not failed, (r.reason, failed)
    assert abs(r.metrics["id.Cn_dr.estimate"]) < 0.3 * abs(r.metrics["id.Cn_dr.prior"])


def test_on_exact_sensors_the_identification_finds_the_flight1862_aircraft_within_seconds():
    """The method itself: with no sensor error every logged parameter ends within its tolerance, the
    damage's rolling and yawing moments within 40 s (on the default sensors their biases leave the
    steady moments 20-40 % off: docs/scenarios/recover.md)."""
    r = get_scenario("recover-flight1862").run(control="andi", duration=120.0, sensor_noise=0.0,
                                              sensor_bias=0.0, sensor_delay=0.0)
    m = r.metrics
    assert m["id.within"] == m["id.parameters"] == 14
    assert m["id.failure_convergence_s"] <= 40.0
    assert abs(m["id.Cl0.true"]) > 0.005                  # a real rolling moment to find (the prior says 0)


def test_without_a_fin_the_lateral_motion_is_unstable_but_stabilisable_within_the_limits():
    m = load("B747RECOVER")
    base = loading(328850.0, model=m)
    intact = lateral_attainability(m, base)
    assert not intact["unstable"]
    lost = lateral_attainability(m, {**base, **FAILURES["vertical-tail-loss"][0]})
    # two lateral modes diverge (Cn_beta < 0 without the fin), yet ailerons and the outboard engines
    # reach them; a 2 deg sideslip is taken out within the wheel's travel and the levers' rate
    assert len(lost["unstable"]) == 2 and min(lost["unstable"]) > 0.05
    assert lost["stabilisable"] and lost["attainable"]
    # a large sideslip (the windshear's 8 m/s across at 170 kt is 5 deg) asks more of the levers
    big = lateral_attainability(m, {**base, **FAILURES["vertical-tail-loss"][0]}, beta=math.radians(10.0))
    assert big["worst_ratio"] > lost["worst_ratio"]


@pytest.mark.parametrize("args, message", [
    (["-p", "control=ndi"], "control 'ndi': known baseline, andi, indi"),
    (["-p", "control=andi", "-p", "sensors_lost=airdata"], "needs vt, alpha, beta, vcas, qbar, hdot, which no sensor"),
    (["-p", "control=indi", "-p", "sensors_lost=radar"], "unknown sensor group 'radar'"),
    (["-p", "control=indi", "-p", "identification=yes"], "identification 'yes': known on, off"),
    (["-p", "control=andi", "-p", "identification=off"], "andi inverts the identified model"),
    (["-p", "identification=on", "-p", "seed=3"], "identification, seed: options of the fault-tolerant laws"),
    (["-p", "pilot=human"], "pilot 'human': none or model"),
    (["-p", "pilot_delay_s=0.5", "-p", "pilot_seed=2"], "pilot_delay_s, pilot_seed: options of the pilot model"),
    (["-p", "pilot=model", "-p", "pilot_delay_s=3"], "pilot_delay_s"),
])
def test_bad_input_is_exit_2_and_one_line(args, message, afcs_cli):
    # the command's own entry point in this process (tests/test_cli.py runs `python -m afcs.cli` itself):
    # each subprocess paid a second of imports for a refusal
    p = afcs_cli("run", "recover-nominal", "--no-progress", "-p", "duration=60", *args)
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert p.returncode == 2 and len(lines) == 1 and message in lines[0], p.stderr


def test_the_envelope_protection_holds_the_turn_inside_the_identified_envelope():
    """Flight 1862 into the right turn with a 15 deg margin inside the identified envelope (its right
    bank 28-34 deg): the guidance's 25 deg is cut to what the envelope allows, and the aircraft banks
    no further; without the protection it flies the 25 deg."""
    runs = {}
    for prot in ("on", "off"):
        runs[prot] = get_scenario("recover-flight1862").run(control="andi", duration=200.0, protection=prot,
                                                            bank_margin_deg=15.0).timeseries
    on, off = runs["on"], runs["off"]
    turn = on[(on["phase"] == 3) & on["env_bank_right"].notna()]
    assert len(turn) > 100                                                   # the turn is flown with an envelope
    cap = turn["env_bank_right"] - math.radians(15.0)
    assert (turn["phi_cmd"] <= cap + 1e-9).all()
    assert cap.max() < math.radians(24.0) and (turn["phi_cmd"] - cap).abs().min() < 1e-9    # it binds
    assert on["phi"].max() < cap.max() + math.radians(2.0)
    assert off["phi_cmd"].max() == pytest.approx(math.radians(25.0)) and off["phi"].max() > math.radians(22.0)
    assert off["env_bank_right"].isna().all()                                # off: none found, none logged
