"""Overlaid time histories of compared runs (:func:`afcs.assess.compare.compare_runs`)."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from .angles import continuous_deg  # noqa: E402


def overlay_plot(comparison, signals, units=None, title=None, events=()):
    """One panel per signal, every run overlaid: a Figure.

    Parameters
    ----------
    comparison : afcs.assess.compare.Comparison
    signals : sequence of str
        Columns to draw (each in every run's time history).
    units : dict, optional
        Signal -> SI unit. Angles (``rad``, ``rad/s``) are drawn in degrees.
    title : str, optional
    events : sequence of (float, str)
        Times (s) and labels of what happened (a failure), drawn on every panel.
    """
    units = units or {}
    n = len(signals)
    cols = 1 if n <= 3 else 2
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, 2.1 * rows + 0.8), sharex=True, squeeze=False)
    for ax, sig in zip(axes.flat, signals):
        unit = units.get(sig, "")
        scale, shown = (180.0 / math.pi, unit.replace("rad", "deg")) if unit.startswith("rad") else (1.0, unit)
        for run in comparison.runs:
            ts = run.timeseries
            y = ts[sig].to_numpy(dtype=float) * scale
            if unit == "rad":
                y = continuous_deg(ts[sig].to_numpy(dtype=float))     # a heading without 360 deg jumps
            ax.plot(ts["t"], y, lw=1.0, label=run.label)
        for t_ev, label in events:
            ax.axvline(t_ev, color="tab:red", lw=0.8, ls="--")
            ax.annotate(label, (t_ev, 1.0), xycoords=("data", "axes fraction"), xytext=(3, -10),
                        textcoords="offset points", fontsize=7, color="tab:red")
        ax.set_ylabel(f"{sig} ({shown})" if shown else sig, fontsize=8)
        ax.grid(alpha=0.3)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    axes.flat[0].legend(fontsize=7, loc="best")
    fig.suptitle(title or "Runs compared: " + ", ".join(r.label for r in comparison.runs), fontsize=10)
    fig.tight_layout()
    return fig


__all__ = ["overlay_plot"]
