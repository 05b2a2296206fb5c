"""The DTFT-2-like profile on the X15Glider, its tuning problem, and afcs tune glider-alpha's pipeline."""

import math

import numpy as np
import pytest

from afcs.design.tuning import Box
from afcs.model.simulate import Flight
from afcs.scenarios.glider import OUTPUTS, TUNED, glider_problem


@pytest.fixture(scope="module")
def problem():
    return glider_problem()


def test_the_profile_is_the_dtft2_s(problem):
    """Released at 24 km nose down at 15 m/s: M 0.7 after 20 s (the book's analysis starts at 21.55 s), the
    alpha ramp to 8 deg, M 1.2 reached and the Mach hold with its alpha sweep, then alpha 10 deg in low
    subsonic flight; the phases in order."""
    f = problem.flight
    times = f.times
    assert times["ramp"] < times["analysis"] < times["hold"] < times["final"] < times["end"]
    assert 15.0 < times["analysis"] < 25.0
    ts = f.result.timeseries
    assert ts["h"].iloc[0] == pytest.approx(24000.0, abs=1.0)
    assert ts["mach"].max() >= 1.2
    hold = ts[(ts["t"] > times["hold"]) & (ts["t"] < times["final"])]
    assert np.ptp(hold["alpha_ref"]) > math.radians(3.0)          # the sweep
    end = ts[(ts["t"] > times["final"] + 10.0) & (ts["t"] < times["end"])]
    assert np.abs(end["alpha"] - math.radians(10.0)).max() < math.radians(0.5)
    assert end["mach"].max() < 0.85 and end["mach"].iloc[-1] < 0.5


def test_the_compiled_model_flies_the_profile_as_jsbsim_did(problem):
    """From the analysis epoch on the nominal gains, the compiled model (the tuning's nonlinear system) and
    JSBSim fly the recorded reference alike: alpha within 0.1 deg over 90 s of dive, pull-out, sweep and
    final hold (0.045 measured); the nominal RMS alpha error 0.25 deg."""
    ts = problem.flight.result.timeseries
    y = problem.simulate(problem.nominal)
    alpha_jsbsim = np.interp(problem.times, ts["t"], ts["alpha"])
    assert np.abs(y[:, 0] - alpha_jsbsim).max() < math.radians(0.1)
    rms = math.sqrt(np.mean((y[:, 0] - problem.reference) ** 2))
    assert math.radians(0.1) < rms < math.radians(0.4)


def test_the_discrete_sensitivities_are_cvodes_s(problem):
    """The tuning's LTV models (variational equations discretised exactly at 8 substeps) against CVODES'
    forward sensitivities over the profile: within 1 % of each output's largest sensitivity (0.5-0.7 %
    measured), at the nominal gains and away from them.

    The outputs' reference is CVODES at 1e-8 without sensitivities; the sensitivities' at 1e-6, which are
    within 2.6e-4 of each output's largest sensitivity of those at 1e-8 (measured at the nominal gains),
    forty times inside the 1 % checked, in half the time."""
    cv_y = Flight(problem.model, problem.times, problem.inputs, OUTPUTS, tol=1e-8)
    cv_s = Flight(problem.model, problem.times, problem.inputs, OUTPUTS, vary=TUNED, tol=1e-6)
    for g in (problem.nominal, problem.nominal * np.array([1.5, 0.5, 1.2])):
        lin = problem.linearise(g)
        assert np.abs(lin.y0 - cv_y(problem.x0, problem._p(g)).y).max() < 1e-5
        ref = cv_s(problem.x0, problem._p(g))
        scale = np.abs(ref.S).max(axis=0)
        assert np.all(np.abs(lin.S - ref.S).max(axis=0) < 0.01 * scale)


def test_tuning_on_a_small_domain_clears_gains_that_fly_in_the_tubes():
    """The whole pipeline (approximation on the mapper, clearance, selection, validation by sampling) on a
    +-25 % box about the nominal gains at one bisection level: most of it approximates, the final tube's
    inner enclosure is not empty, and every gain drawn in it meets the tube on the nonlinear system."""
    from afcs.campaign.glider_tuning import tune_glider

    nom = glider_problem().nominal
    lo, hi = nom * 0.75, nom * 1.25
    box = Box(tuple(np.minimum(lo, hi)), tuple(np.maximum(lo, hi)))
    res = tune_glider(workers=1, domain=box, eta=8.0 ** -1, samples=8)
    d = res.to_dict()
    assert d["approximated"] > 0.5
    final = res.clearances["final"]
    assert final.inner
    v = d["validation"]["final"]
    assert v["inner_draws"] == 8 and v["inner_meet"] == 8
    assert v["rejected_violate"] == v["rejected_draws"]
    sel = d["selected"]["final"]
    assert final.in_inner(sel["gains"])[0] and sel["meets"]["final"]


def _pid(x):
    import os

    return x * x, os.getpid()


def test_the_dask_mapper_runs_tasks_on_worker_processes_in_order():
    """dask_mapper(2): the results in the tasks' order, computed in other processes; one worker runs here."""
    import os

    from afcs.campaign.mapping import dask_mapper

    with dask_mapper(2) as mapper:
        out = mapper(_pid, list(range(12)))
        assert mapper(_pid, []) == []
    assert [v for v, _ in out] == [x * x for x in range(12)]
    assert os.getpid() not in {p for _, p in out}
    with dask_mapper(1) as mapper:
        assert {p for _, p in mapper(_pid, [1, 2])} == {os.getpid()}


@pytest.mark.long
def test_afcs_tune_quick_on_two_workers(tmp_path):
    """afcs tune glider-alpha --quick --workers 2 --json (90 s): the partition stored, both tubes' enclosures,
    every inner draw meeting its tube, the selection meeting both tubes in JSBSim with a smaller RMS alpha
    error than the nominal gains; resumed from its store, the approximation is skipped."""
    import json
    import subprocess
    import sys

    cmd = [sys.executable, "-m", "afcs.cli", "tune", "glider-alpha", "--quick", "--workers", "2", "--json",
           "--out", str(tmp_path)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert (tmp_path / "partition" / "partition.json").is_file()
    for fig in ("partition.png", "clearance-tracking.png", "clearance-final.png", "tubes.png"):
        assert (tmp_path / fig).stat().st_size > 10000
    assert 0.0 < d["tubes"]["tracking"]["inner"] <= d["tubes"]["tracking"]["outer"] <= 1.0
    for v in d["validation"].values():
        assert v["inner_meet"] == v["inner_draws"] > 0
    sel = d["selected"]["tracking"]
    assert all(sel["jsbsim_meets"].values()) and sel["jsbsim_rms_alpha"] < d["nominal"]["jsbsim_rms_alpha"]
    again = json.loads(subprocess.run(cmd, capture_output=True, text=True, timeout=900).stdout)
    assert again["timings"]["approximation_s"] < 5.0 and again["blocks"] == d["blocks"]
