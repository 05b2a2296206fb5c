"""ins-flight (issue 21): the loosely coupled INS on the B747RECOVER's truth, an outage over the turn."""

import math

import pytest

from afcs.nav.errors import STATES
from afcs.scenarios import get_scenario


def test_ins_flight_meets_its_criteria_and_the_turn_reveals_the_heading_error():
    sc = get_scenario("ins-flight")
    params = {p.name: p.default for p in sc.parameters}
    r = sc.simulate(params)
    assert all(v.passed for v in r.verdicts), [str(v) for v in r.verdicts if not v.passed]
    df = r.sim.timeseries
    # in straight flight the heading error is not observable (the initial 2 deg stays); the turn's
    # horizontal acceleration makes it so, and the first fixes after the outage take it out
    before = df.loc[(df["t"] > 80) & (df["t"] < 100), "nav_err_att"].mean()
    after = df.loc[df["t"] > 250, "nav_err_att"].mean()
    assert before > math.radians(0.5) and after < 0.3 * before
    figs = sc.figures(r)
    assert set(figs) == {"errors"}
    # the NEES and the error states over their sigmas at the checks: the navigator's at its own instant,
    # as its 10 Hz log has there its NEES over all 15 states and the north and east errors over sigmas
    for check, t in (("aided", 90.0), ("outage_end", 159.5), ("after", 220.0)):
        at = df.iloc[(df["t"] - t).abs().argmin()]
        assert abs(at["t"] - t) < 1e-6
        assert r.metrics[f"nees_at.{check}"] == pytest.approx(at["nav_nees"], rel=1e-9)
        assert r.metrics[f"z_at.{check}.dlat"] == pytest.approx(at["nav_err_n"] / at["nav_sig_n"], rel=1e-9)
        assert r.metrics[f"z_at.{check}.dlon"] == pytest.approx(at["nav_err_e"] / at["nav_sig_e"], rel=1e-9)
    z = [r.metrics[f"z_at.after.{s}"] for s in STATES]
    assert all(math.isfinite(v) for v in z) and max(abs(v) for v in z) < 5.0


def test_bad_navigation_parameters_are_exit_2_and_one_line(afcs_cli):
    # the command's entry point in this process (tests/test_cli.py runs `python -m afcs.cli` itself)
    for args, message in ((["-p", "imu=automotive"], "unknown IMU grade 'automotive'"),
                          (["-p", "gnss=galileo"], "unknown GNSS receiver 'galileo'"),
                          (["-p", "gnss_hz=3"], "not a divisor"),
                          (["-p", "imu_hz=50"], "not a divisor of the simulation's 120 Hz"),
                          (["-p", "outage_start=280", "-p", "duration=300"], "outside the run")):
        p = afcs_cli("run", "ins-flight", "--no-progress", *args)
        lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
        assert p.returncode == 2 and len(lines) == 1 and message in lines[0], (args, p.stderr)
