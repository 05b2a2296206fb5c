"""Comparable runs: each afcs run keeps its own folder, and afcs compare puts runs side by side."""

import json
import os

import numpy as np
import pytest

from afcs.cli import main


def _run(args, capsys):
    rc = main(args)
    out = capsys.readouterr()
    return rc, out.out, out.err


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    """The Qball-X4 square fault-free (in a stamped folder) and with the 18 % loss (in --out)."""
    root = tmp_path_factory.mktemp("runs")
    cwd = os.getcwd()
    os.chdir(root)
    try:
        assert main(["run", "qballx4-square", "--no-progress"]) == 0
        assert main(["run", "qballx4-square", "--no-progress"]) == 0
        assert main(["run", "qballx4-square", "-p", "loss=0.18", "--no-progress", "--out", "sq18"]) == 0
    finally:
        os.chdir(cwd)
    return root


def test_a_run_never_overwrites_another(two_runs, capsys):
    parent = two_runs / "out" / "qballx4-square"
    stamped = sorted(p for p in parent.iterdir() if p.is_dir() and not p.is_symlink())
    assert len(stamped) == 2                                   # two runs, two folders
    assert (parent / "latest").resolve() == stamped[-1].resolve()
    for p in stamped:
        assert (p / "metrics.json").is_file() and (p / "timeseries.csv").is_file()
    # an --out that holds a run is refused, and kept as it was, unless --force
    before = (two_runs / "sq18" / "metrics.json").read_text()
    rc, _, err = _run(["run", "qballx4-square", "--no-progress", "--out", str(two_runs / "sq18")], capsys)
    assert rc == 2 and "holds an earlier run" in err and "--force" in err
    assert (two_runs / "sq18" / "metrics.json").read_text() == before


def test_force_replaces_the_results_of_an_out_folder(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["run", "qballx4-square", "-p", "loss=0.18", "--no-progress", "--out", str(out)]) == 0
    (out / "stale.png").write_bytes(b"old figure")
    assert main(["run", "qballx4-square", "--no-progress", "--out", str(out), "--force"]) == 0
    info = json.loads((out / "metrics.json").read_text())
    assert info["parameters"]["loss"] == 0.0 and not (out / "stale.png").exists()


def test_compare_puts_metrics_verdicts_and_time_histories_side_by_side(two_runs, tmp_path, capsys):
    from afcs.assess.compare import compare_runs

    nominal, loss = two_runs / "out" / "qballx4-square" / "latest", two_runs / "sq18"
    rc, text, err = _run(["compare", str(nominal), str(loss), "--labels", "nominal,loss18",
                          "--signals", "z,phi,psi", "--out", str(tmp_path / "c")], capsys)
    assert rc == 0, err
    assert "loss" in text.split("parameters that differ")[1].split("metrics")[0]
    assert "rms_error_m" in text and "tracking" in text and (tmp_path / "c" / "compare.png").is_file()
    c = compare_runs([nominal, loss], ["nominal", "loss18"])
    a, b = (json.loads((p / "metrics.json").read_text())["metrics"] for p in (nominal, loss))
    assert c.metrics.loc["rms_error_m", "nominal"] == a["rms_error_m"]
    assert c.metrics.loc["rms_error_m", "loss18"] == b["rms_error_m"] > 3 * a["rms_error_m"]
    assert np.isnan(c.metrics.loc["max_height_loss_m", "nominal"])      # reported by one run only
    assert c.verdicts.loc["tracking", "nominal"] == "PASS" and c.verdicts.loc["tracking", "loss18"] == ""
    assert list(c.parameters.index) == ["loss"]                          # only what differs
    assert {"z", "phi", "psi", "x"} <= set(c.common_signals)


def test_the_overlay_draws_each_run_in_degrees_without_wraps(two_runs):
    from afcs.assess.compare import compare_runs
    from afcs.plots.compare import overlay_plot

    c = compare_runs([two_runs / "out" / "qballx4-square" / "latest", two_runs / "sq18"])
    fig = overlay_plot(c, ["z", "psi"], {"z": "m", "psi": "rad"})
    z_ax, psi_ax = fig.axes[:2]
    assert len(z_ax.lines) == len(psi_ax.lines) == 2
    for line, run in zip(z_ax.lines, c.runs):
        assert np.array_equal(line.get_ydata(), run.timeseries["z"].to_numpy())
    for line in psi_ax.lines:                    # a heading near north: about 0 deg, not 360
        y = np.asarray(line.get_ydata())
        assert -180.0 < y[0] <= 180.0 and np.max(np.abs(np.diff(y))) < 90.0
    assert "psi (deg)" == psi_ax.get_ylabel()


@pytest.mark.parametrize("args, message", [
    (["compare", "nowhere"], "two run folders"),
    (["compare", "nowhere", "elsewhere"], "no metrics.json"),
])
def test_compare_refuses_what_is_not_two_runs(args, message, capsys):
    rc, _, err = _run(args, capsys)
    assert rc == 2 and message in err


def test_compare_refuses_a_signal_not_every_run_recorded(two_runs, capsys):
    rc, _, err = _run(["compare", str(two_runs / "out" / "qballx4-square" / "latest"), str(two_runs / "sq18"),
                       "--signals", "z,no_such_signal"], capsys)
    assert rc == 2 and "no_such_signal" in err


def test_make_demo_overlays_the_runs_it_compares_and_says_what_the_fault_is(tmp_path, capsys):
    rc, text, _ = _run(["demo", "--out", str(tmp_path / "demo")], capsys)
    assert rc == 0
    assert "the fault: 18 % of total thrust lost at t = 10 s" in text
    assert (tmp_path / "demo" / "compare.png").is_file()
    for loss in ("0.00", "0.18"):
        assert (tmp_path / "demo" / f"loss-{loss}" / "report.html").is_file()


def test_the_load_figure_draws_its_attitude_without_wrap_jumps_or_gimbal_lock_flips():
    """A container hanging still: first level at a heading through north, then nose-down at the
    gimbal lock, where JSBSim's roll and yaw flip by 180 deg together. Its figure shows flat lines."""
    from types import SimpleNamespace

    import pandas as pd

    from afcs.plots.angles import continuous_deg
    from afcs.plots.helicopter import load_plot

    t = np.linspace(0.0, 20.0, 1001)
    level = t < 10.0
    flip = np.sin(3 * t) > 0
    psi = np.where(level, np.mod(0.01 * np.sin(t), 2 * np.pi), np.where(flip, 0.3 + np.pi, 0.3))
    phi = np.where(level, 0.0, np.where(flip, 0.1 - np.pi, 0.1))          # roll and yaw flip together
    theta = np.where(level, 0.02, -np.pi / 2 + 1e-6)
    df = pd.DataFrame({"t": t, "load_psi": psi, "load_phi": phi, "load_theta": theta})
    fig = load_plot(SimpleNamespace(timeseries=df, scenario="ch47-cable-failure"))
    for ax in fig.axes[:2]:
        for line in [ln for ln in ax.lines if len(ln.get_xdata()) == len(t)]:      # the traces
            y = np.asarray(line.get_xydata())[:, 1]
            jumps = np.abs(np.diff(y))[1:]
            # one step where the level part meets the hanging part; nowhere a flip
            assert np.sort(jumps)[-2] < 1.0, line.get_label()
    assert continuous_deg([6.2, 6.28, 0.01])[0] == pytest.approx(np.degrees(6.2) - 360.0)


def test_the_envelope_figure_shows_not_recovered_loads_as_such_not_as_zero_knots():
    import pandas as pd

    from afcs.plots.helicopter import envelope_plot

    rows = []
    for speed in (10.0, 30.0, 50.0):
        for mass, ok in ((2000.0, 1.0), (6000.0, 1.0 if speed < 40 else 0.0), (10000.0, 0.0)):
            rows.append({"param.suspension": 2, "param.control": "pid", "param.reaction_s": 1.0,
                         "param.speed_kt": speed, "param.load_kg": mass, "metric.recovered": ok,
                         "reason": "completed"})
    fig = envelope_plot(pd.DataFrame(rows), 2)
    ax = fig.axes[0]
    env = next(ln for ln in ax.lines if ln.get_label().endswith("envelope"))
    y = np.asarray(env.get_ydata(), dtype=float)
    assert y[0] == 50.0 and y[1] == 30.0 and np.isnan(y[2])     # 10 t: no point, not 0 kt
    crosses = [ln for ln in ax.lines if ln.get_marker() == "x" and len(ln.get_xdata())]
    assert sum(len(ln.get_xdata()) for ln in crosses) == 4      # 6 t at 50 kt, 10 t at all three
    assert ax.get_ylim()[0] > 0.0                               # the panel is the tested band


def test_force_touches_only_run_folders(tmp_path, capsys):
    """A folder of other files is not a run: --out there runs (nothing refused, nothing deleted)."""
    (tmp_path / "notes.png").write_bytes(b"a figure of mine")
    assert main(["run", "qballx4-square", "--no-progress", "--out", str(tmp_path), "--force"]) == 0
    assert (tmp_path / "notes.png").read_bytes() == b"a figure of mine"


def test_case_figures_draw_a_heading_through_north_without_a_two_pi_jump():
    from types import SimpleNamespace

    import pandas as pd

    from afcs.plots.quadrotor import cases_time_plot

    t = np.linspace(0.0, 5.0, 251)
    df = pd.DataFrame({"t": t, "psi": np.mod(0.02 * np.sin(2 * t), 2 * np.pi), "x": t})
    case = SimpleNamespace(timeseries=df)
    result = SimpleNamespace(cases={"a": case, "b": case}, sim=SimpleNamespace(events=[]), scenario="s")
    fig = cases_time_plot(result, ["x", "psi"])
    for line in fig.axes[1].lines:
        y = np.asarray(line.get_ydata())
        assert np.max(np.abs(y)) < 2.0 and np.max(np.abs(np.diff(y))) < 0.5     # about 0 deg, no jump
    assert np.array_equal(fig.axes[0].lines[0].get_ydata(), t)                  # other columns as they are


def test_tracks_mark_their_start_and_where_a_condition_stopped_them():
    from types import SimpleNamespace

    import pandas as pd

    from afcs.plots.quadrotor import track_plot

    df = pd.DataFrame({"t": [0.0, 1.0, 2.0], "x": [0.0, 0.5, 0.9], "y": [0.0, 0.1, 0.2],
                       "x_ref": [0.0, 0.5, 1.0], "y_ref": [0.0, 0.0, 0.0]})
    for reason, marker, label in (("completed", "s", "end"),
                                  ("ground-impact: touched down at 3.78 m/s", "X", "stopped: ground-impact")):
        ax = track_plot(SimpleNamespace(timeseries=df, reason=reason, scenario="s")).axes[0]
        lines = {ln.get_label(): ln for ln in ax.lines}
        assert list(lines["start"].get_xydata()[0]) == [0.0, 0.0]
        assert lines[label].get_marker() == marker and list(lines[label].get_xydata()[0]) == [0.2, 0.9]
