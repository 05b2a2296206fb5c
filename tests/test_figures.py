"""What a scenario declares before it runs (its criteria and figures), and what its figures show:
a title, labelled events, the ends of a track, legends that name what they draw."""

from types import SimpleNamespace

import numpy as np
import pandas as pd
import pytest

from afcs.cli import main
from afcs.scenarios import SCENARIOS
from afcs.scenarios.base import Scenario, ScenarioResult, figure_title


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_show_lists_each_criterion_and_figure_before_any_run(name, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scenario = SCENARIOS[name]
    params = scenario.resolve()
    criteria, figures = scenario.criteria(params), scenario.figure_names(params)
    assert criteria and figures, name
    assert len({c.name for c in criteria}) == len(criteria)          # names a verdict table can key on
    assert main(["show", name]) == 0
    text = capsys.readouterr().out
    for c in criteria:
        assert f"    {c}" in text
    for f in figures:
        assert f"{f}.png" in text and scenario.figure_titles[f] in text
    assert "listed here once it has run" in text


def test_criteria_follow_the_parameters_they_depend_on():
    square = SCENARIOS["qballx4-square"]
    assert "tracking" in {c.name for c in square.criteria(square.resolve())}
    assert "tracking" not in {c.name for c in square.criteria(square.resolve(loss=0.18))}   # fault-free only
    steps = SCENARIOS["uav-qft-lateral"]
    assert {c.name for c in steps.criteria(steps.resolve(phi_step_deg=0.0))} == {"beta-envelope", "beta-to-phi"}
    assert "recovery: reached" not in {c.name for c in SCENARIOS["recover-nominal"].criteria(None)}
    assert "recovery: reached" in {c.name for c in SCENARIOS["recover-flight1862"].criteria(None)}
    ch47 = SCENARIOS["ch47-cable-failure"]
    assert ch47.figure_names(ch47.resolve(control="afcs")) == ["helicopter", "load", "afcs"]
    assert ch47.figure_names(ch47.resolve()) == ["helicopter", "load"]


class _Drawn(Scenario):
    name = "drawn"
    figure_titles = {"a": "what a shows", "b": "what b shows"}

    def __init__(self, drawn):
        self.drawn = drawn

    def draw(self, result):
        import matplotlib.pyplot as plt

        figs = {}
        for n in self.drawn:
            figs[n], ax = plt.subplots()
            if n == "b":
                figs[n].suptitle("its own title")
        return figs


def test_a_scenario_draws_exactly_the_figures_it_declares_each_with_a_title():
    result = ScenarioResult("drawn", {}, None, {})
    figs = _Drawn(["a", "b"]).figures(result)
    assert figure_title(figs["a"]) == "drawn: what a shows"          # the declared title where it had none
    assert figure_title(figs["b"]) == "its own title"                # its own kept
    for drawn in (["a"], ["a", "b", "c"]):
        with pytest.raises(TypeError, match="declared"):
            _Drawn(drawn).figures(result)


def test_quadrotor_figures_have_titles_and_name_the_fault_once_above_the_traces():
    scenario = SCENARIOS["qballx4-square"]
    result = scenario.run(loss=0.18, fault_time=8.0, leg_time=1.0)
    figs = scenario.figures(result)
    for name, fig in figs.items():
        assert figure_title(fig) == f"qballx4-square: {scenario.figure_titles[name]}"
    axes = figs["position"].axes
    texts = [[t.get_text() for t in ax.texts] for ax in axes]
    assert texts[0] == ["18 % thrust loss, 8 s"] and texts[1:] == [[], []]
    for ax in axes:                                  # a line at the fault on every row
        assert any(list(ln.get_xdata()) == [8.0, 8.0] for ln in ax.lines)


def _recover_frame(n=50):
    t = np.linspace(0.0, 49.0, n)
    zero = np.zeros(n)
    return pd.DataFrame({"t": t, "along_m": 20000.0 - 300.0 * t, "cross_m": 10.0 * t, "h": 900.0 - t,
                         "height_cmd": zero + 900.0, "vcas": zero + 100.0, "speed_cmd": zero + 100.0,
                         "phi": zero, "phi_cmd": zero, "loc_dev": zero, "gs_dev": zero, "phase": zero})


@pytest.mark.parametrize("reason, marker, label", [("completed", "s", "end"),
                                                   ("load-limit: nz 2.61 above 2.5", "X", "stopped: load-limit")])
def test_the_recover_track_marks_its_start_its_end_or_stop_and_the_named_failure(reason, marker, label):
    from afcs.plots.transport import recover_plot, track_plot
    from afcs.sim import Event

    df = _recover_frame()
    fault = Event(20.0, {}, label="rudder-runaway")
    result = SimpleNamespace(timeseries=df, reason=reason, scenario="recover-rudder-runaway",
                             sim=SimpleNamespace(events=[fault]))
    ax = track_plot(result).axes[0]
    lines = {ln.get_label(): ln for ln in ax.lines}
    assert list(lines["start"].get_xydata()[0]) == [20.0, 0.0]                 # km along, km right
    assert lines[label].get_marker() == marker
    assert list(lines[label].get_xydata()[0]) == pytest.approx([df["along_m"].iloc[-1] / 1e3,
                                                                df["cross_m"].iloc[-1] / 1e3])
    assert "rudder-runaway, 20 s" in [t.get_text() for t in ax.texts]
    axes = recover_plot(result).axes
    assert [t.get_text() for t in axes[0].texts] == ["rudder-runaway, 20 s"]
    assert all(not ax.texts for ax in axes[1:])
    assert all(any(list(ln.get_xdata()) == [20.0, 20.0] for ln in ax.lines) for ax in axes)


def test_qft_legends_name_the_flight_states():
    from afcs.plots.qft import initial_condition_plot, lateral_steps_plot
    from afcs.scenarios.uav_qft import state_labels

    t = np.linspace(0.0, 20.0, 201)
    run = SimpleNamespace(timeseries=pd.DataFrame({"t": t, "beta": np.where(t > 1, 0.03, 0.0),
                                                   "phi": np.where(t > 1, 0.17, 0.0), "p": 0 * t, "r": 0 * t}))
    labels = state_labels()
    steps = SimpleNamespace(parameters={"duration": 20.0, "beta_step_deg": 2.0, "phi_step_deg": 10.0},
                            cases={"s0-beta": run, "s3-beta": run, "s0-phi": run, "s3-phi": run})
    legends = {t.get_text() for ax in lateral_steps_plot(steps, 1.0, labels).axes
               if ax.get_legend() for t in ax.get_legend().get_texts()}
    assert {"s0: 18 m/s at 300 m", "s3: 30 m/s at 2500 m"} <= legends and "s0" not in legends
    initial = SimpleNamespace(cases={"s1-phi0": run, "s1-beta0": run})
    legends = {t.get_text() for ax in initial_condition_plot(initial, labels).axes
               if ax.get_legend() for t in ax.get_legend().get_texts()}
    assert legends == {"s1: 22 m/s at 1500 m"}


@pytest.fixture(autouse=True)
def _close_figures():
    import matplotlib.pyplot as plt

    yield
    plt.close("all")


def test_run_name_help_gives_the_options_and_the_scenario(capsys):
    assert main(["run", "recover-flight1862", "--help"]) == 0
    text = capsys.readouterr().out
    assert "--strict" in text and "weight_t" in text and "final: localiser: final.max_loc_dev <= " in text
    assert "track.png" in text
