"""Quadrotor figures in the style of book ch. 5: tracks, positions, attitude, PWM.

Each function takes a :class:`afcs.scenarios.ScenarioResult` (or anything
with a ``timeseries`` DataFrame and ``sim.events``) and returns a Figure.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .angles import continuous_deg, is_euler  # noqa: E402
from .marks import events_of, mark_events, mark_track_ends  # noqa: E402


def _mark_events(axes, result):
    """The run's events on every axes, named on the first."""
    mark_events(axes, events_of(result))


def _draw_track(ax, df, reason="completed"):
    """The path against the reference, with its start, and its end or where a condition stopped it."""
    ax.plot(df["y_ref"], df["x_ref"], "k--", lw=1, label="reference")
    ax.plot(df["y"], df["x"], "tab:blue", lw=1.2, label="Qball-X4")
    mark_track_ends(ax, df["y"].to_numpy(), df["x"].to_numpy(), reason)
    ax.set_xlabel("east y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)


def track_plot(result):
    """Path in the horizontal plane against the reference (book Fig. 6 style)."""
    fig, ax = plt.subplots(figsize=(4.5, 4.5))
    _draw_track(ax, result.timeseries, getattr(result, "reason", "completed"))
    ax.set_ylabel("north x [m]")
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return fig


def _against_reference(result, rows):
    """Stacked time plots; each row is (label, time series, reference or None)."""
    t = result.timeseries["t"]
    fig, axs = plt.subplots(len(rows), 1, sharex=True, figsize=(7, 2 * len(rows)))
    for ax, (label, measured, reference) in zip(axs, rows):
        if reference is not None:
            ax.plot(t, reference, "k--", lw=1, label="reference")
        ax.plot(t, measured, "tab:blue", lw=1.2, label="measured")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    _mark_events(axs, result)
    axs[0].legend(loc="best", fontsize=8)
    axs[-1].set_xlabel("time [s]")
    fig.tight_layout()
    return fig


def position_plot(result):
    """x, y and height against their references over time."""
    df = result.timeseries
    return _against_reference(result, [("north x [m]", df["x"], df["x_ref"]),
                                       ("east y [m]", df["y"], df["y_ref"]),
                                       ("height h [m]", df["h"], -df["z_ref"])])


def attitude_plot(result):
    """Roll and pitch against their commands, and heading, in degrees."""
    df = result.timeseries
    return _against_reference(result, [("roll [deg]", np.degrees(df["phi"]), np.degrees(df["phi_cmd"])),
                                       ("pitch [deg]", np.degrees(df["theta"]), np.degrees(df["theta_cmd"])),
                                       ("heading [deg]", continuous_deg(df["psi"]), None)])


def motor_plot(result):
    """PWM commands and rotor thrusts of the four rotors."""
    df = result.timeseries
    fig, axs = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    for i in range(1, 5):
        axs[0].plot(df["t"], df[f"pwm{i}"], lw=1, label=f"u{i}")
        axs[1].plot(df["t"], df[f"rotor{i}.thrust"], lw=1, label=f"T{i}")
    axs[0].set_ylabel("PWM command")
    axs[1].set_ylabel("thrust [N]")
    axs[1].set_xlabel("time [s]")
    for ax in axs:
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8, ncol=4)
    _mark_events(axs, result)
    fig.tight_layout()
    return fig


def cases_track_plot(result, cases=None):
    """One horizontal-plane panel per case of a comparison (book Fig. 6 style)."""
    names = list(cases or result.cases)
    fig, axs = plt.subplots(1, len(names), figsize=(3.4 * len(names), 3.6), squeeze=False)
    for ax, name in zip(axs[0], names):
        _draw_track(ax, result.cases[name].timeseries, getattr(result.cases[name], "reason", "completed"))
        ax.set_title(name, fontsize=9)
    axs[0][0].set_ylabel("north x [m]")
    axs[0][0].legend(loc="best", fontsize=7)
    fig.tight_layout()
    return fig


def cases_time_plot(result, columns, cases=None, reference=None, scale=1.0, ylabels=None):
    """Time histories of `columns` for every case, one row per column.

    Parameters
    ----------
    columns : sequence of str
        Timeseries columns (SI).
    reference : sequence of str, optional
        Reference column drawn dashed for each row (from the first case).
    scale : float
        Multiplier for display (e.g. 100 for cm); Euler angles (phi, theta, psi) are drawn in degrees,
        continuous, whatever `scale`.
    ylabels : sequence of str, optional
    """
    names = list(cases or result.cases)
    fig, axs = plt.subplots(len(columns), 1, sharex=True, figsize=(7, 2.0 * len(columns) + 0.4), squeeze=False)
    for k, (ax, col) in enumerate(zip(axs[:, 0], columns)):
        if reference is not None and reference[k] is not None:
            df0 = result.cases[names[0]].timeseries
            ax.plot(df0["t"], df0[reference[k]] * scale, "k--", lw=1, label="reference")
        for name in names:
            df = result.cases[name].timeseries
            # an Euler angle in degrees, continuous (the MPC's heading jumped 0 to 2 pi)
            y = continuous_deg(df[col]) if is_euler(col) else df[col] * scale
            ax.plot(df["t"], y, lw=1.1, label=name)
        ax.set_ylabel(ylabels[k] if ylabels else col)
        ax.grid(True, alpha=0.3)
    _mark_events(axs[:, 0], result)
    axs[0, 0].legend(loc="best", fontsize=7)
    axs[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    return fig
