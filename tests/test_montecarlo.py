"""The RECOVER Monte Carlo clearance (issue 20): seeded draws, success rates with Wilson intervals."""

import json
import math

import numpy as np
import pandas as pd
import pytest

from afcs.assess.montecarlo import success_rates, wilson_interval
from afcs.campaign import get_campaign
from afcs.campaign.runner import MONTECARLO_RANGES, _montecarlo_runs, montecarlo_conditions
from afcs.errors import ParameterError
from afcs.scenarios import get_scenario


def test_the_draws_are_seeded_in_their_ranges_and_the_same_for_every_law_and_failure():
    camp = get_campaign("recover-montecarlo")
    runs = camp.runs()
    assert runs == camp.runs()                                    # the same campaign, the same runs
    assert len(runs) == 20 * 6 * 3 and len(camp.runs(quick=True)) == 4
    for r in runs:
        for k, (lo, hi) in MONTECARLO_RANGES.items():
            assert lo <= r[k] <= hi, (k, r[k])
        assert ("seed" in r) == (r["control"] != "baseline")      # the baseline flies on the truth
        sc = get_scenario(r["scenario"])
        sc.resolve(**{k: v for k, v in r.items() if k != "scenario"})   # every value in its parameter's range
    by_draw = {}
    for r in runs:
        cond = {k: v for k, v in r.items() if k not in ("scenario", "control", "seed")}
        by_draw.setdefault(r["turbulence_seed"], []).append(cond)
    assert all(all(c == cs[0] for c in cs) for cs in by_draw.values())       # common random numbers
    assert len({json.dumps(cs[0], sort_keys=True) for cs in by_draw.values()}) == 20   # draws differ
    levels = [montecarlo_conditions(i)["turbulence"] for i in range(400)]
    assert 0.3 < levels.count("none") / 400 < 0.5 and 0.12 < levels.count("moderate") / 400 < 0.28


def test_the_wilson_interval_covers_the_true_rate_as_often_as_it_says():
    rng = np.random.default_rng(0)
    for n, p in ((20, 0.3), (20, 0.9), (50, 0.97)):
        ks = rng.binomial(n, p, size=4000)
        covered = np.mean([lo <= p <= hi for lo, hi in (wilson_interval(int(k), n) for k in ks)])
        assert covered > 0.93, (n, p, covered)
    lo, hi = wilson_interval(7, 20)
    assert lo < 7 / 20 < hi and hi - lo > wilson_interval(70, 200)[1] - wilson_interval(70, 200)[0]
    with pytest.raises(ParameterError):
        wilson_interval(3, 2)


def test_success_counts_an_errored_run_as_a_failure_and_says_which_stopped():
    table = pd.DataFrame({"scenario": ["recover-flight1862"] * 4, "param.control": ["andi"] * 4,
                          "passed": [True, True, False, False], "reason": ["completed", "completed",
                                                                          "load-limit: nz 2.6", "error"],
                          "error": ["", "", "", "ZeroDivisionError: x"]})
    r = success_rates(table).iloc[0]
    assert (r.runs, r.successes, r.stopped, r.errored) == (4, 2, 1, 1)
    assert r.low < 0.5 < r.high


@pytest.mark.long
def test_afcs_campaign_recover_montecarlo_quick_reports_rates_and_resumes(tmp_path):
    from afcs.cli import main

    out = tmp_path / "mc"
    assert main(["campaign", "recover-montecarlo", "--quick", "--workers", "2", "--out", str(out),
                 "--no-progress"]) == 0
    rates = json.loads((out / "success.json").read_text())
    assert len(rates) == 4 and all(r["runs"] == 1 for r in rates)
    for f in ("success.md", "success-vs-conditions.png", "threshold-dispersion.png", "results.parquet"):
        assert (out / f).stat().st_size > 0
    table = pd.read_parquet(out / "results.parquet")
    assert set(table["param.turbulence"]) <= {"none", "light", "moderate"} and math.isfinite(table["wall_s"].sum())
    assert main(["campaign", "recover-montecarlo", "--quick", "--workers", "2", "--out", str(out), "--json",
                 "--no-progress"]) == 0                           # all four stored: nothing runs again
