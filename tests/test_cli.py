"""The afcs command: listings, runs, bad input, bench."""

import json
import math
import subprocess
import sys

import pytest

from afcs.cli import main


def afcs(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "afcs.cli", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_list_json(capsys):
    assert main(["list", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert set(data) == {"vehicles", "scenarios", "failure_channels", "campaigns"}
    assert {v["name"] for v in data["vehicles"]} == {"QballX4", "Aerosonde", "B747RECOVER", "CH47", "Container",
                                                          "FA18AAW", "X15Glider"}
    sq = {s["name"]: s for s in data["scenarios"]}["qballx4-square"]
    loss = {p["name"]: p for p in sq["parameters"]}["loss"]
    assert loss["default"] == 0.0 and loss["min"] == 0.0 and loss["max"] == 1.0 and loss["type"] == "float"
    ch = {c["channel"]: c for c in data["failure_channels"]}
    assert ch["failures/rotor[4]/effectiveness"]["max"] == 1.0


def test_run_writes_results_and_json(tmp_path, afcs_cli):
    out = tmp_path / "r"
    p = afcs_cli("run", "qballx4-square", "-p", "loss=0.18", "--out", str(out), "--json", "--no-progress")
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert data["parameters"]["loss"] == 0.18
    assert data["metrics"]["min_height_m"] > 0.45
    assert {v["name"] for v in data["verdicts"]} == {"completed", "airborne"}
    for f in ("timeseries.csv", "metrics.json", "track.png", "position.png", "attitude.png", "motors.png"):
        assert (out / f).stat().st_size > 0
    import pandas as pd

    df = pd.read_csv(out / "timeseries.csv")
    assert {"t", "x", "x_ref", "pwm4", "failures/rotors/effectiveness"} <= set(df.columns)


def test_run_without_figures_writes_everything_else(tmp_path):
    """--no-figures: the same results and page, no PNG, and matplotlib never imported."""
    out = tmp_path / "r"
    code = ("import sys; from afcs.cli import main; rc = main(['run', 'qballx4-square', '--out', sys.argv[1], "
            "'--no-progress', '--no-figures', '--json']); print('MPL', 'matplotlib' in sys.modules); sys.exit(rc)")
    p = subprocess.run([sys.executable, "-c", code, str(out)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip().endswith("MPL False")
    assert not list(out.glob("*.png"))
    for f in ("timeseries.csv", "metrics.json", "report.html"):
        assert (out / f).stat().st_size > 0


def test_strict_fails_on_a_failed_criterion(tmp_path):
    # --no-figures: the claim is the exit status and the FAIL line, which the figures (about 1 s a run)
    # have no part in; the second run replaces the first
    args = ["run", "qballx4-square", "-p", "side=3", "-p", "leg_time=1", "--out", str(tmp_path), "--no-progress",
            "--force", "--no-figures"]
    p = afcs(*args, "--strict")
    assert p.returncode == 1, p.stdout + p.stderr
    assert "FAIL" in p.stdout
    assert afcs(*args).returncode == 0


@pytest.mark.parametrize("args, text", [
    (["run", "nope"], "unknown scenario 'nope'"),
    (["run", "qballx4-square", "-p", "loss=2"], "outside"),
    (["run", "qballx4-square", "-p", "loss=x"], "not a float"),
    (["run", "qballx4-square", "-p", "speed=1"], "no parameter 'speed'"),
    (["run", "qballx4-square", "-p", "loss"], "NAME=VALUE"),
    (["frobnicate"], "invalid choice"),
])
def test_bad_input_exits_2_with_one_line(args, text):
    p = afcs(*args)
    assert p.returncode == 2
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and text in lines[0] and "Traceback" not in p.stderr


def test_bench_json(afcs_cli):
    p = afcs_cli("bench", "--json", "--duration", "2")
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert set(data) >= {"raw_steps_per_s", "closed_loop_steps_per_s", "ratio"}
    assert data["raw_steps_per_s"] > 0 and 0 < data["ratio"]
    assert data["ratio"] == pytest.approx(data["closed_loop_steps_per_s"] / data["raw_steps_per_s"])
    assert data["stream_ratio"] == pytest.approx(data["streamed_steps_per_s"] / data["closed_loop_steps_per_s"])
    assert data["no_law_ratio"] == pytest.approx(data["no_law_steps_per_s"] / data["raw_steps_per_s"])
    # the NMPC's step times in the loop (its default rate: the real-time iteration's 50 Hz) and a fresh
    # afcs list's start
    from afcs.laws.mpc import MPCSettings

    assert data["nmpc_rate_hz"] == MPCSettings().rate_hz == 50.0
    assert 0 < data["nmpc_median_ms"] <= data["nmpc_p95_ms"] <= data["nmpc_max_ms"]
    assert data["cli_start_s"] > 0 and "scenarios" not in data



def test_bench_gym_json(afcs_cli):
    """afcs bench --gym: every env in both action modes, its JSBSim steps/s what its env steps/s say, its ratio
    what the two speeds say; gymnasium-jsbsim's env at the B747 env's rates, or its absence reported."""
    import importlib.util

    from afcs.bench import GYM_JSBSIM_MISSING
    from afcs.gym import ENVIRONMENTS

    p = afcs_cli("bench", "--gym", "--json", "--duration", "2", "--repeat", "2")
    assert p.returncode == 0, p.stderr
    data = json.loads(p.stdout)
    assert set(data) == {"rows", "repeat", "skipped", "gymnasium_jsbsim", "simulated_s"}
    assert data["repeat"] == 2 and data["simulated_s"] == 2.0
    rows = {(r["env"], r["mode"]): r for r in data["rows"]}
    rates = {"afcs/QballX4-Hover-v0": (400.0, 50.0), "afcs/B747-Recover-v0": (120.0, 10.0),
             "afcs/CH47-SlungLoad-v0": (400.0, 50.0)}
    assert set(rates) == set(ENVIRONMENTS)
    for env_id in ENVIRONMENTS:               # each measured in both modes
        assert {m for (e, m) in rows if e == env_id} == {"direct", "residual"}
    for (env_id, mode), hz in ((k, rates[k[0]]) for k in rows if k[0] in rates):
        r = rows[env_id, mode]
        assert (r["jsbsim_hz"], r["agent_hz"]) == pytest.approx(hz)
    for r in data["rows"]:
        per = r["jsbsim_steps_per_env_step"]
        assert per == round(r["jsbsim_hz"] / r["agent_hz"]) and r["env_steps"] == round(2.0 * r["agent_hz"])
        assert r["env_steps_per_s"] > 0 and r["raw_steps_per_s"] > 0
        assert r["jsbsim_steps_per_s"] == pytest.approx(r["env_steps_per_s"] * per)
        assert r["ratio_to_raw"] == pytest.approx(r["jsbsim_steps_per_s"] / r["raw_steps_per_s"])
        assert r["env_overhead_us"] == pytest.approx(1e6 * (1 / r["env_steps_per_s"] - per / r["raw_steps_per_s"]))
        assert r["make_ms"] >= 0 and r["first_reset_cold_ms"] > 0 and r["first_reset_ms"] > 0 and r["reset_ms"] > 0
    theirs = [r for r in data["rows"] if r["package"] == "gymnasium-jsbsim"]
    if importlib.util.find_spec("gymnasium_jsbsim") is not None:
        (r,) = theirs
        assert data["gymnasium_jsbsim"] and GYM_JSBSIM_MISSING not in data["skipped"]
        b747 = rows["afcs/B747-Recover-v0", "direct"]      # compared at the same JSBSim and agent rates
        assert (r["jsbsim_hz"], r["agent_hz"], r["jsbsim_steps_per_env_step"]) == pytest.approx(
            (b747["jsbsim_hz"], b747["agent_hz"], b747["jsbsim_steps_per_env_step"]))
    else:
        assert not theirs and data["gymnasium_jsbsim"] is None and GYM_JSBSIM_MISSING in data["skipped"]
    # where it does not import, the rest runs and its absence is said (here: its import blocked)
    code = ("import sys; sys.modules['gymnasium_jsbsim'] = None; from afcs.cli import main; "
            "sys.exit(main(['bench', '--gym', '--json', '--duration', '1', '--repeat', '1']))")
    q = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert q.returncode == 0, q.stderr
    data = json.loads(q.stdout)
    assert data["gymnasium_jsbsim"] is None and GYM_JSBSIM_MISSING in data["skipped"]
    assert {r["package"] for r in data["rows"]} == {"afcs"} and data["rows"][0]["first_reset_ms"] is None


def test_the_trim_anchor_is_fgtrim_where_it_can_work(capfd):
    """afcs bench --trim's anchor: FGTrim trims JSBSim's bundled B747 at our cruise condition (it cannot drive
    our models, which have no JSBSim engines), and its iteration report stays off stdout (--json)."""
    import math

    import jsbsim

    from afcs.bench import _fgtrim
    from afcs.model.trim import true_airspeed

    h = 10000 * 0.3048
    outcome, ms = _fgtrim("B747", {"airspeed": true_airspeed(h, kcas=250.0), "altitude": h,
                                   "bank": math.radians(25.0)}, jsbsim.get_default_root_dir(), 0.0)
    assert outcome == "trim" and ms > 0
    assert capfd.readouterr().out == ""


def test_bench_b747_json(afcs_cli):
    """The B747RECOVER's loop against raw JSBSim: its steps are the scenario's, its ratio what the times say."""
    p = afcs_cli("bench", "--b747", "--json", "--repeat", "1")
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert r["scenario"] == "recover-nominal" and r["steps"] > 120 * 400     # the profile flies 577 s at 120 Hz
    assert r["repeat"] == 1
    assert r["ratio"] == pytest.approx(r["raw_us_per_step"] / r["closed_loop_us_per_step"])


def test_bench_scenarios_json(afcs_cli):
    """The real-time factor is the simulated seconds of every case over the runs' wall time."""
    p = afcs_cli("bench", "--scenarios", "qballx4-square", "--json", "--duration", "1", "--no-figures")
    assert p.returncode == 0, p.stderr
    (row,) = json.loads(p.stdout)["scenarios"]
    assert row["scenario"] == "qballx4-square" and row["cases"] == 1 and row["figures_s"] is None
    assert row["simulated_s"] == pytest.approx(31.0, abs=0.1)      # the default square's run
    assert row["real_time_factor"] == pytest.approx(row["simulated_s"] / row["wall_s"])


def test_bench_nav_json(afcs_cli):
    p = afcs_cli("bench", "--nav", "--json", "--duration", "5")
    assert p.returncode == 0, p.stderr
    rows = json.loads(p.stdout)["rows"]
    assert [r["imu_hz"] for r in rows] == [100.0, 200.0, 400.0]
    for r in rows:
        assert r["steps"] == 5 * int(r["imu_hz"]) and r["chain_steps_per_s"] > 0 and r["mechanisation_steps_per_s"] > 0
        # no comparison of the two speeds: over 100-400 steps the compiled chain and the strapdown alone
        # are within each other's run-to-run spread (a clean clone once timed the chain the faster)
        assert r["real_time_factor"] == pytest.approx(r["chain_steps_per_s"] / r["imu_hz"])
    loop = json.loads(p.stdout)["in_loop"]
    assert [r["imu_hz"] for r in loop] == [40.0, 120.0]
    for r in loop:
        # times are the benchmark's to report, not a test's to compare (the chain costs a tenth to a third
        # of the loop, within a chunk's run-to-run spread): the share is the median of the chunks' ratios
        # (5 s in chunks of 2 s: three), inside their spread, and a ratio of CPU times (above -100 %)
        assert r["cpu_with_s"] > 0 and r["cpu_without_s"] > 0 and r["chunks"] == 3
        assert math.isfinite(r["share"]) and -1.0 < r["share_p10"] <= r["share"] <= r["share_p90"]
        # an IMU interval at 40 or 120 Hz over 5 s, with logs at 10 Hz among them
        assert r["steps"] == 5 * int(r["imu_hz"]) + 1 and 0 < r["navigator_wall_s"]
        assert r["plain_step_us"] > 0 and r["log_step_us"] > 0
        # the autopilot flown on the solution: its share measured as the Navigator's beside it
        assert math.isfinite(r["flown_share"])
        assert -1.0 < r["flown_share_p10"] <= r["flown_share"] <= r["flown_share_p90"]
    # a fault-tolerant law on the INS for the RECOVER scenarios' shortest run, 60 s: the chain's time inside
    # the run, a part of it
    f = json.loads(p.stdout)["flown_ftc"]
    assert f["control"] == "indi" and f["simulated_s"] == pytest.approx(60.0, abs=0.01) and f["steps"] >= 60 * 40
    # the law's own time taken out (about a tenth of its step is the chain's)
    assert 0.0 < f["navigation_cpu_s"] < f["law_cpu_s"] < f["wrapper_cpu_s"] < f["cpu_s"]
    assert f["navigation_cpu_s"] == pytest.approx(f["wrapper_cpu_s"] - f["law_cpu_s"])
    assert f["share"] == pytest.approx(f["navigation_cpu_s"] / (f["cpu_s"] - f["navigation_cpu_s"]))


def test_check_trim_linearize_json(capsys):
    assert main(["check", "QballX4", "--n", "3", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["max_relative_error"] < 1e-9
    assert main(["trim", "QballX4", "--hover", "--alt", "1", "--fail", "failures/rotor[4]/effectiveness=0.75",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] and set(out) >= {"state", "inputs", "residuals", "time_s"}
    assert out["inputs"]["fcs/rotor[4]/pwm-cmd"] > out["inputs"]["fcs/rotor[3]/pwm-cmd"]
    assert main(["linearize", "Aerosonde", "--kcas", "50", "--alt", "1000", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]
    assert {"eigenvalue", "frequency_rad_s", "damping", "time_constant_s", "dominant_states"} <= set(modes[0])


def test_trim_without_solution_exits_1(capsys):
    assert main(["trim", "Aerosonde", "--tas", "9", "--json"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["success"] is False and "stall" in out["reason"]


def test_trim_bad_input_exits_2(capsys):
    assert main(["trim", "Aerosonde"]) == 2           # no speed
    assert main(["trim", "QballX4", "--fail", "failures/nothing=1"]) == 2
    assert "failures/nothing: not a failure channel of QballX4" in capsys.readouterr().err


@pytest.mark.parametrize("command", [["run", "qballx4-square"], ["campaign", "recover-ftc", "--quick"],
                                     ["fly", "qballx4-square", "--fg", "127.0.0.1:5550", "--ctrls", "5551"],
                                     ["demo"], ["design", "lateral"]])
@pytest.mark.parametrize("where", ["/proc/afcs-out", "FILE", "/dev/null", ""])
def test_an_out_that_cannot_be_written_is_exit_2_before_anything_runs(command, where, tmp_path, capsys):
    from afcs.cli import main

    if where == "FILE":
        where = str(tmp_path / "a-file")
        (tmp_path / "a-file").write_text("x")
    assert main([*command, "--out", where]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("afcs: --out"), err
    assert not (tmp_path / "a-file").is_dir()


@pytest.mark.parametrize("args, text", [
    (["trim", "B747RECOVER", "--kcas", "nan"], "--kcas: 'nan' is not finite"),
    (["trim", "B747RECOVER", "--kcas", "-50"], "--kcas: -50 kt is not above 0 kt"),
    (["trim", "B747RECOVER", "--tas", "nan"], "--tas: 'nan' is not finite"),
    (["trim", "B747RECOVER", "--mach", "nan"], "--mach: 'nan' is not finite"),
    (["trim", "B747RECOVER", "--mach", "0.8", "--alt", "1e300"], "--alt: 1e+300 m is above 100000 m"),
    (["trim", "B747RECOVER", "--mach", "0.8", "--bank", "nan"], "--bank: 'nan' is not finite"),
    (["trim", "B747RECOVER", "--mach", "0.8", "--gamma", "nan"], "--gamma: 'nan' is not finite"),
    (["trim", "B747RECOVER", "--mach", "0.8", "--heading", "inf"], "--heading: 'inf' is not finite"),
    (["trim", "B747RECOVER", "--mach", "0.8", "--lat", "999"], "--lat: 999 deg is above 90 deg"),
    (["trim", "QballX4", "--hover", "--kcas", "20"], "--hover takes no speed"),
    (["linearize", "B747RECOVER", "--mach", "0.8", "--states", "u,u,w"], "--states: u given twice"),
    (["check", "QballX4", "--n", "0"], "--n: 0 is below 1"),
    (["check", "QballX4", "--seed", "-1"], "--seed: -1 is below 0"),
    (["bench", "--duration", "-1"], "--duration: -1 s is not above 0 s"),
    (["bench", "--duration", "nan"], "--duration: 'nan' is not finite"),
    (["bench", "--trim", "--repeat", "0"], "--repeat: 0 is below 1"),
    (["bench", "--scenarios", "qballx4-square,nope"], "unknown scenario 'nope'"),
    (["bench", "--campaign", "nope"], "unknown campaign 'nope'"),
    (["fly", "qballx4-square", "--fg", "127.0.0.1:5550", "--ctrls", "70000"], "--ctrls: 70000 is above 65535"),
    (["run", "qballx4-square", "--realtime"], "--realtime paces a FlightGear stream"),
    (["run", "qballx4-square", "--fg-rate", "0"], "--fg-rate: 0 Hz is not above 0 Hz"),
    (["campaign", "ch47-envelope", "--workers", "0"], "--workers: 0 is below 1"),
    (["campaign", "ch47-envelope", "--scheduler", "notaurl"], "Dask scheduler 'notaurl': cannot connect"),
])
def test_bad_numbers_and_combinations_are_exit_2_with_one_line(args, text, tmp_path, capsys):
    """Every numeric option passes one gate (finite, in range, units in the message)."""
    from afcs.cli import main

    if args[0] == "campaign":
        args = [*args, "--out", str(tmp_path)]
    assert main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and text in err[0], err


def test_an_unexpected_exception_is_one_line_and_a_traceback_file(monkeypatch, capsys):
    from afcs import cli

    def boom(*args, **kwargs):
        raise ZeroDivisionError("a defect")

    monkeypatch.setattr("afcs.model.check", boom)     # what `afcs check` calls
    assert cli.main(["check", "QballX4"]) == cli.INTERNAL_ERROR
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "internal error, ZeroDivisionError: a defect" in err[0]
    path = err[0].rsplit("traceback in ", 1)[1].rstrip(")")
    text = open(path).read()
    assert "Traceback" in text and "ZeroDivisionError" in text and "afcs check QballX4" in text


def test_a_coupled_stream_refuses_the_last_port():
    """The load goes to PORT + 1: at 65535 that would be port 0."""
    from afcs.sim import Simulation
    from afcs.stream import streaming
    from afcs.stream.flightgear import StreamError

    with streaming("127.0.0.1", 65535) as _:
        observer = Simulation.observers[-1]
        with pytest.raises(StreamError, match="below 65535"):
            observer.coupled(None)


@pytest.mark.parametrize("value", ["1.5", "nan", "inf", "-3"])
def test_a_failure_value_outside_its_range_is_refused_by_trim(value, capsys):
    from afcs.cli import main

    assert main(["trim", "QballX4", "--hover", "--fail", f"failures/rotor[4]/effectiveness={value}"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "failures/rotor[4]/effectiveness" in err[0] and "range [0, 1]" in err[0], err


def test_fail_takes_only_failure_channels(capsys):
    from afcs.cli import main

    assert main(["trim", "QballX4", "--hover", "--fail", "inertia/payload-lbs=1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not a failure channel of QballX4 (other properties: --set)" in err[0]


def test_simulation_set_trim_checks_the_failure_channels():
    import numpy as np

    from afcs.errors import FailureChannelError
    from afcs.model import trim
    from afcs.sim import Simulation

    r = trim("QballX4", hover=True, altitude=1.0, params={"failures/rotor[4]/effectiveness": 0.8})
    k = list(r.model.params).index("failures/rotor[4]/effectiveness")
    r.p = np.array(r.p, dtype=float)
    r.p[k] = 1.5                                   # a trim changed after the fact
    with pytest.raises(FailureChannelError, match="outside its range"):
        Simulation("QballX4").set_trim(r)


def test_a_run_that_raises_leaves_what_it_recorded(tmp_path, monkeypatch, capsys):
    """Nothing lost on failure: a law that raises mid-run (here at 12 s) leaves the samples until then."""
    import pandas as pd

    from afcs.laws.quadrotor import CascadedPID

    step = CascadedPID.step

    def breaks(self, t, m):
        if t >= 12.0:
            raise RuntimeError("flight computer reset")
        return step(self, t, m)

    monkeypatch.setattr(CascadedPID, "step", breaks)
    out = tmp_path / "run"
    assert main(["run", "qballx4-square", "--no-progress", "--out", str(out)]) == 70
    err = capsys.readouterr().err
    assert "stopped at t = 12.00 s" in err and "flight computer reset" in err
    ts = pd.read_csv(out / "timeseries.csv")
    assert ts["t"].iloc[-1] == pytest.approx(11.98) and len(ts) == 600
    meta = json.loads((out / "metrics.json").read_text())
    assert meta["partial"] and meta["reason"] == "error: RuntimeError: flight computer reset"


def test_set_takes_a_model_parameter_and_refuses_nan_and_repeats(capsys):
    """--set still reaches the model's parameters (--fail takes only failure channels); a value that is
    not finite, or a name given twice, is bad input."""
    k = "aero/qballx4/k-translation-N_sec_m"
    assert main(["trim", "QballX4", "--hover", "--set", f"{k}=0.02", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["success"] is True
    for args, text in ([["--set", f"{k}=nan"], "not finite"], [["--set", f"{k}=inf"], "not finite"],
                       [["--set", f"{k}=0.02", "--set", f"{k}=0.03"], "given twice"],
                       [["--fail", "failures/rotor[4]/effectiveness=0.5", "--set",
                         "failures/rotor[4]/effectiveness=0.6"], "already given"]):
        assert main(["trim", "QballX4", "--hover", *args]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and text in err[0], err


def test_list_is_a_short_table_and_show_gives_one_in_full(tmp_path, capsys, monkeypatch):
    from afcs.scenarios import SCENARIOS

    assert main(["list"]) == 0
    text = capsys.readouterr().out
    assert len(text.splitlines()) < 45                        # one line per entry, not every parameter
    for name in SCENARIOS:
        assert f"  {name} " in text
    assert "ch47-envelope" in text and "recover-ftc" in text  # the campaigns too
    assert main(["list", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {c["name"] for c in data["campaigns"]} == {"ch47-envelope", "recover-ftc", "recover-montecarlo",
                                                      "recover-piloted", "recover-navigation", "ins-montecarlo"}

    monkeypatch.chdir(tmp_path)
    assert main(["show", "qballx4-square"]) == 0
    text = capsys.readouterr().out
    assert "fault_time       10.0       s      [0, 10000]" in text and "docs/vehicles/QballX4.md" in text
    assert "listed here once it has run" in text
    assert "airborne: min_height_above_rest_m >= 0.2 m" in text and "track.png" in text
    assert main(["run", "qballx4-square", "-p", "loss=0.18", "--no-progress"]) == 0
    capsys.readouterr()
    assert main(["show", "qballx4-square"]) == 0
    text = capsys.readouterr().out
    assert "PASS  airborne: min_height_above_rest_m = " in text and "the run took" in text
    assert "    min_height_m " in text and "figures: attitude.png, motors.png" in text
    assert main(["show", "CH47"]) == 0
    text = capsys.readouterr().out
    assert "collective" in text and "failures/gnss/outage" in text and "ch47-cable-failure" in text
    assert main(["show", "ch47-envelope"]) == 0
    assert "360 runs" in capsys.readouterr().out
    assert main(["show", "no-such-thing"]) == 2


def test_progress_into_a_log_is_a_few_named_lines_not_bar_redraws(tmp_path):
    # --no-figures: the claim is the progress lines of the simulations, drawn before any figure (about 1 s
    # a run saved); the runs are the default ones, flown in full
    p = afcs("run", "qballx4-square", "--out", str(tmp_path / "r"), "--no-figures")
    assert p.returncode == 0
    lines = [ln for ln in p.stderr.splitlines() if "qballx4-square (simulation" in ln]
    assert "\r" not in p.stderr and 2 <= len(lines) <= 5, p.stderr
    assert "100 %" in lines[-1]
    assert all("(simulation 1: QballX4, CascadedPID)" in ln for ln in lines), lines   # what it flies
    p = afcs("run", "qballx4-gspid-thrust-loss", "--out", str(tmp_path / "g"), "--no-figures")
    assert p.returncode == 0, p.stderr
    # each case names its law and its fault, if any
    cases = sorted({ln.split("(simulation ")[1].split(")")[0] for ln in p.stderr.splitlines()
                    if "(simulation " in ln})
    assert cases == ["1: QballX4, GainScheduledPID", "2: QballX4, GainScheduledPID; 18 % thrust loss at 9 s",
                     "3: QballX4, GainScheduledPID; 18 % thrust loss at 9 s"], cases


def test_printed_numbers_carry_units_and_angles_show_degrees(capsys):
    from afcs.assess.criteria import Criterion

    assert main(["trim", "CH47", "--hover", "--alt", "100"]) == 0
    text = capsys.readouterr().out
    line = next(ln for ln in text.splitlines() if "collective-cm" in ln)
    value = float(line.split()[1])
    assert line.rstrip().endswith(f"m  ({100 * value:.4g} cm)")
    lat = next(ln for ln in text.splitlines() if ln.strip().startswith("lat "))
    assert "rad  (51.57 deg)" in lat
    v = Criterion("bank", "phase.max_bank", "<=", 0.0872665, unit="rad").evaluate({"phase.max_bank": 0.02})
    assert str(v) == "PASS  bank: phase.max_bank = 0.02 rad (1.15 deg) (needs <= 0.08727 rad (5 deg))"
    v = Criterion("tracking", "rms_error_m", "<=", 0.05).evaluate({"rms_error_m": 0.1})
    assert str(v) == "FAIL  tracking: rms_error_m = 0.1 m (needs <= 0.05 m)"        # the unit from the name


@pytest.mark.parametrize("args, says", [(["--box", "1,0,0,1,0,1"], "lower edge below its upper"),
                                        (["--box", "1,2,3"], "six numbers"),
                                        (["--eta", "2"], "above 1"),
                                        (["--tolerance", "10"], "narrower than the error tolerance")])
def test_tune_refuses_bad_input_in_one_line(args, says, capsys):
    """afcs tune glider-alpha: an empty gain box, a box of the wrong size, an eta larger than the box and
    a tube narrower than the error tolerance end with exit 2 and one line, before any approximation."""
    try:
        code = main(["tune", "glider-alpha", "--quick", "--workers", "1", *args])
    except SystemExit as exc:          # argparse's own refusal of a value out of range
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err and says in err[-1]


def test_bench_gym_without_gymnasium_is_one_line_and_exit_2(monkeypatch, capsys):
    """gymnasium is an optional extra: without it `afcs bench --gym` says so in one line, exit 2."""
    for name in [m for m in sys.modules if m == "afcs.gym" or m.startswith("afcs.gym.")]:
        monkeypatch.delitem(sys.modules, name)
    monkeypatch.setitem(sys.modules, "gymnasium", None)
    assert main(["bench", "--gym", "--duration", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["afcs bench --gym: afcs.gym needs gymnasium: pip install 'afcs[gym]'"]


def test_a_state_vectors_worth_of_metrics_is_printed_on_one_line(capsys):
    """15 or more metrics in a row under one dotted prefix (ins-flight's error states at a check) are one
    line of name and value pairs; smaller groups (14 here, the RECOVER envelope's 12) and plain metrics
    stay one a line."""
    from types import SimpleNamespace

    from afcs.cli import _print_verdicts

    metrics = {"mean_nees": 15.0, **{f"z_at.after.s{i}": i / 10 for i in range(15)},
               **{f"nav.m{i}": float(i) for i in range(14)}}
    _print_verdicts(SimpleNamespace(scenario="x", reason="completed", metrics=metrics, verdicts=[], passed=True),
                    "out/x")
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 1 + 1 + 1 + 14 + 1
    grouped = [ln for ln in lines if ln.strip().startswith("z_at.after")]
    assert len(grouped) == 1 and "s0 0, s1 0.1," in grouped[0] and grouped[0].endswith("s14 1.4")
    assert sum(ln.strip().startswith("nav.m") for ln in lines) == 14
