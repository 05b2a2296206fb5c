"""RECOVER figures: the ground track against the runway, and the time histories by phase.

Each function takes a :class:`afcs.scenarios.ScenarioResult` of a RECOVER
scenario and returns a Figure.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..laws.transport import PHASES  # noqa: E402
from .marks import event_text, events_of, mark_events, mark_track_ends  # noqa: E402


def _title(result):
    reason = result.reason if len(result.reason) <= 60 else result.reason.split(":")[0]
    return "reached the threshold" if reason == "completed" else f"stopped: {reason}"


def track_plot(result):
    """Ground track in runway axes: distance to the threshold against cross-track (Fig. 11 style)."""
    df = result.timeseries
    fig, ax = plt.subplots(figsize=(7.0, 4.0))
    ax.plot(df["along_m"] / 1000.0, df["cross_m"] / 1000.0, "tab:blue", lw=1.2, label=result.scenario)
    ax.axhline(0.0, color="k", lw=0.8, ls="--", label="extended centreline")
    ax.plot([0.0], [0.0], "k^", ms=6, label="threshold 27")
    mark_track_ends(ax, df["along_m"].to_numpy() / 1000.0, df["cross_m"].to_numpy() / 1000.0, result.reason)
    for ev in events_of(result):
        row = df.iloc[(df["t"] - ev.t).abs().argmin()]
        ax.plot(row["along_m"] / 1000.0, row["cross_m"] / 1000.0, "+", color="tab:red", ms=9, mew=1.5)
        ax.annotate(event_text(ev), (row["along_m"] / 1000.0, row["cross_m"] / 1000.0), xytext=(4, 4),
                    textcoords="offset points", fontsize=7, color="tab:red")
    ax.invert_xaxis()
    ax.set_xlabel("distance to the threshold [km]")
    ax.set_ylabel("right of the course [km]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(_title(result), fontsize=10)
    fig.tight_layout()
    return fig


def recover_plot(result):
    """Height, airspeed, bank, ILS deviations and phases against time."""
    df = result.timeseries
    t = df["t"]
    rows = [
        ("height [m]", [(df["h"], "h"), (df["height_cmd"], "target")]),
        ("CAS [kt]", [(df["vcas"] / 0.514444, "CAS"), (df["speed_cmd"] / 0.514444, "target")]),
        ("bank [deg]", [(np.degrees(df["phi"]), "phi"), (np.degrees(df["phi_cmd"]), "command")]),
        ("ILS [deg]", [(np.degrees(df["loc_dev"]), "localiser"), (np.degrees(df["gs_dev"]), "glideslope")]),
        ("phase", [(df["phase"], "phase")]),
    ]
    fig, axes = plt.subplots(len(rows), 1, figsize=(7.5, 9.0), sharex=True)
    for ax, (label, lines) in zip(axes, rows):
        for k, (y, name) in enumerate(lines):
            ax.plot(t, y, lw=1.1 if k == 0 else 0.9, ls="-" if k == 0 else "--", label=name)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        if len(lines) > 1:
            ax.legend(loc="best", fontsize=7)
    mark_events(axes, events_of(result))
    axes[-1].set_yticks(range(len(PHASES)))
    axes[-1].set_yticklabels(PHASES, fontsize=7)
    axes[-1].set_xlabel("time [s]")
    axes[0].set_title(_title(result), fontsize=10)
    fig.tight_layout()
    return fig


def failure_overlay_plot(failure, runs, fault_time=None):
    """One RECOVER failure flown by several laws: track, height, airspeed, bank and sideslip overlaid.

    Parameters
    ----------
    failure : str
        Title.
    runs : dict
        Law -> time history (DataFrame with ``t, along_m, cross_m, h, vcas,
        phi, beta``), one run each.
    fault_time : float, optional
        Drawn as a line, s.
    """
    fig = plt.figure(figsize=(10.0, 7.5))
    gs = fig.add_gridspec(3, 2)
    ax_track = fig.add_subplot(gs[0, :])
    axes = [fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1]), fig.add_subplot(gs[2, 0]),
            fig.add_subplot(gs[2, 1])]
    for law, df in runs.items():
        ax_track.plot(df["along_m"] / 1000.0, df["cross_m"] / 1000.0, lw=1.1, label=law)
        axes[0].plot(df["t"], df["h"], lw=1.0, label=law)
        axes[1].plot(df["t"], df["vcas"] / 0.514444, lw=1.0, label=law)
        axes[2].plot(df["t"], np.degrees(df["phi"]), lw=1.0, label=law)
        axes[3].plot(df["t"], np.degrees(df["beta"]), lw=1.0, label=law)
    ax_track.axhline(0.0, color="k", lw=0.8, ls="--")
    ax_track.plot([0.0], [0.0], "ks", ms=5)
    ax_track.invert_xaxis()
    ax_track.set_xlabel("distance to the threshold [km]")
    ax_track.set_ylabel("right of the course [km]")
    ax_track.legend(loc="best", fontsize=8)
    ax_track.set_title(f"RECOVER {failure}", fontsize=10)
    ax_track.grid(True, alpha=0.3)
    for ax, label in zip(axes, ("height [m]", "CAS [kt]", "bank [deg]", "sideslip [deg]")):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    if fault_time is not None:
        from types import SimpleNamespace

        # the failure named on the top row of the time plots
        mark_events(axes, [SimpleNamespace(t=fault_time, label=failure)], labelled=axes[:2])
    for ax in axes[2:]:
        ax.set_xlabel("time [s]")
    fig.tight_layout()
    return fig


__all__ = ["failure_overlay_plot", "recover_plot", "track_plot"]
