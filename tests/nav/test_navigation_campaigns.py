"""The navigation campaigns' runs and reports: recover-navigation (threshold dispersion, truth against the
INS, paired by draw) and ins-montecarlo (NEES and NIS against their chi-square intervals)."""

import math

import numpy as np
import pandas as pd
import pytest
from scipy.stats import chi2

from afcs.assess.navigation import consistency_table, dispersion_table, navigation_labels
from afcs.campaign.runner import get_campaign, montecarlo_conditions


def test_the_dispersion_campaign_flies_each_draw_on_every_navigation_with_common_conditions():
    runs = get_campaign("recover-navigation").runs()
    assert len(runs) == 60
    by_draw = {}
    for r in runs:
        by_draw.setdefault(r["turbulence_seed"], []).append(r)
    for i, rs in by_draw.items():
        cond = {k: v for k, v in montecarlo_conditions(i).items() if k != "fault_time"}
        assert [r.get("nav_imu", "truth") for r in rs] == ["truth", "tactical", "consumer"]
        for r in rs:
            assert {k: r[k] for k in cond} == cond                          # the same weather and weight
            assert r.get("nav_seed", i) == i
    assert len(get_campaign("recover-navigation").runs(quick=True)) == 2


def _table(cross):
    rows = []
    for nav, imu, offsets in cross:
        for i, x in enumerate(offsets):
            rows.append({"param.nav": nav, "param.nav_imu": imu, "param.turbulence_seed": i, "passed": abs(x) < 15,
                         "metric.reached_threshold": 1.0, "metric.final.threshold_cross": x,
                         "metric.final.threshold_height_error": 0.5 * x,
                         "metric.nav.threshold_horizontal_error": 2.0 if nav == "ins" else np.nan})
    return pd.DataFrame(rows)


def test_dispersion_pairs_each_ins_run_with_its_draws_truth_run():
    truth = [1.0, -2.0, 3.0, 0.5]
    ins = [1.5, -1.0, 3.5, 20.0]
    d = dispersion_table(_table([("truth", None, truth), ("ins", "tactical", ins)])).set_index("navigation")
    assert list(navigation_labels(_table([("truth", None, [0.0]), ("ins", "consumer", [0.0])]))) == \
        ["truth", "ins consumer"]
    change = np.subtract(ins, truth)
    assert d.loc["ins tactical", "cross_change_mean"] == pytest.approx(change.mean())
    assert d.loc["ins tactical", "cross_change_std"] == pytest.approx(change.std(ddof=1))
    assert d.loc["ins tactical", "cross_std"] == pytest.approx(np.std(ins, ddof=1))
    assert d.loc["truth", "passed"] == 4 and d.loc["ins tactical", "passed"] == 3
    assert d.loc["ins tactical", "nav_error_at_threshold"] == 2.0


def test_consistency_judges_the_mean_nees_and_nis_against_chi_square():
    """Draws of chi-square(15) NEES pass; the same scaled by 1.5 (an over-confident filter) fail."""
    rng = np.random.default_rng(3)
    n = 40
    good = pd.DataFrame({"metric.nees_at.aided": rng.chisquare(15, n), "metric.nis_count": 100.0,
                         "metric.nis_sum": [rng.chisquare(6, 100).sum() for _ in range(n)]})
    c = consistency_table(good).set_index("statistic")
    assert c["inside"].all(), c
    lo, hi = chi2.ppf([0.005, 0.995], 15 * n) / n
    assert c.loc["NEES at aided", "low"] == pytest.approx(lo) and c.loc["NEES at aided", "high"] == pytest.approx(hi)
    bad = good.assign(**{"metric.nees_at.aided": 1.5 * good["metric.nees_at.aided"],
                         "metric.nis_sum": 1.5 * good["metric.nis_sum"]})
    assert not consistency_table(bad)["inside"].any()
    assert "NIS of every fix" not in set(consistency_table(good, measurement_dof=None)["statistic"])


def test_the_bias_check_finds_an_error_common_to_the_runs_and_which_state_carries_it():
    """Standard normal ratios pass at Student's 99 % bound t(N-1) s / sqrt(N) but for about 1 % of the
    states; the same with one state's moved by one sigma in every run (an unmodelled force, a misplaced
    sample) fail there too; ratios spread twice as wide (an over-confident filter) but centred fail no
    more. Runs without ratios
    (stored before they were reported) and non-finite ones are left out, and an empty report says so."""
    from scipy.stats import t as student

    from afcs.assess.navigation import bias_markdown, bias_table
    from afcs.nav.errors import STATES

    rng = np.random.default_rng(5)
    n = 20
    good = pd.DataFrame({f"metric.z_at.{c}.{s}": rng.standard_normal(n) for c in ("aided", "after") for s in STATES})
    b = bias_table(good)
    assert len(b) == 30 and np.allclose(b["bound"], student.ppf(0.995, n - 1) * b["std"] / math.sqrt(n))
    # 1 % each by chance: of 30 states, one here (aided dlon, its draws' mean -0.45 with a spread of 0.69)
    chance = set(zip(*bias_table(good).query("not inside")[["check", "state"]].to_numpy().T))
    assert len(chance) <= 2
    assert "No state" in bias_markdown(b[b["inside"]])
    bad = good.assign(**{"metric.z_at.after.eps_e": good["metric.z_at.after.eps_e"] + 1.0})
    out = set(zip(*bias_table(bad).query("not inside")[["check", "state"]].to_numpy().T))
    assert out == chance | {("after", "eps_e")} and ("after", "eps_e") not in chance
    assert "| after | eps_e | 20 |" in bias_markdown(bias_table(bad))
    assert set(zip(*bias_table(2.0 * good).query("not inside")[["check", "state"]].to_numpy().T)) == chance
    stored = pd.concat([good, pd.DataFrame({"metric.nees_at.aided": [15.0] * 3})], ignore_index=True)
    stored.loc[0, "metric.z_at.after.dh"] = np.inf
    c = bias_table(stored).set_index(["check", "state"])
    assert c.loc[("after", "dh"), "runs"] == n - 1 and c.loc[("aided", "dh"), "runs"] == n
    assert "No run has" in bias_markdown(bias_table(pd.DataFrame({"metric.nees_at.aided": [15.0]})))


def test_the_error_probe_takes_each_time_at_the_navigators_nearest_step():
    """Within half an IMU interval of the time, at the nearest step (a time between two steps goes to the
    nearer); two times near one step both taken there; a time before the run or a NaN never."""
    from afcs.scenarios.ins import ErrorProbe

    class Nav:
        rate_hz = 15.0

        def __init__(self):
            self.at = []

        def state_errors(self, m):
            self.at.append(m["t"])
            return np.full(15, 2.0), 4.0 * np.eye(15)

    nav = Nav()
    probe = ErrorProbe(nav, {"a": 1.0, "b": 1.02, "c": 1.04, "early": -5.0, "none": math.nan, "late": 99.0})
    probe.reset(0.0, {})
    for k in range(0, 31):
        probe.step(k / 15.0, {"t": k / 15.0})
    # steps at 0.9333, 1.0 and 1.0667 s: 1.0 and 1.02 at 1.0, 1.04 at 1.0667
    assert set(probe.ratios) == set(probe.nees) == {"a", "b", "c"}
    assert nav.at == pytest.approx([1.0, 1.0, 16 / 15])
    assert list(probe.ratios["a"]) == [1.0] * 15 and probe.nees["a"] == pytest.approx(15.0)


def test_the_consistency_campaign_flies_three_filters_on_the_same_seeds():
    runs = get_campaign("ins-montecarlo").runs()
    kinds = {}
    for r in runs:
        kinds.setdefault((r["coupling"], r.get("estimator", "ekf")), set()).add(r["seed"])
    assert kinds == {("loose", "ekf"): set(range(20)), ("loose", "ukf"): set(range(20)),
                     ("tight", "ekf"): set(range(20))}


def test_the_ukf_is_loosely_coupled_and_named_estimators_only():
    from afcs.errors import ParameterError
    from afcs.nav.onboard import NavSettings

    with pytest.raises(ParameterError, match="loosely coupled"):
        NavSettings(coupling="tight", estimator="ukf")
    with pytest.raises(ParameterError, match="'ekf' or 'ukf'"):
        NavSettings(estimator="particle")


@pytest.mark.long
def test_the_carried_ukf_is_consistent_on_jsbsims_truth_through_the_outage_and_after():
    """ins-flight over ins-montecarlo's 20 seeds with the UKF: mean NEES inside its 99 % interval aided, at
    the outage's end (after the turn without fixes) and 60 s after (the roll into the next turn), NIS too.
    60 s after, it was 21.5 while the IMU took the trapezoid of the truth's samples (docs/campaigns.md)."""
    from afcs.scenarios import get_scenario

    sc = get_scenario("ins-flight")
    rows = [{f"metric.{k}": v for k, v in sc.run(seed=seed, estimator="ukf").metrics.items()} for seed in range(20)]
    c = consistency_table(pd.DataFrame(rows)).set_index("statistic")
    assert set(c.index) == {"NEES at aided", "NEES at outage end", "NEES at after", "NIS of every fix"}
    assert c["inside"].all(), c
