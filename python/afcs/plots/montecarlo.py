"""Figures of a Monte Carlo clearance: success against each drawn condition, and the threshold clouds.

They take the campaign's table and the names of the drawn parameters; they read nothing else.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

_UNITS = {"fault_time": "s", "weight_t": "t", "cg_fore": "payload fore share", "wind_mps": "m/s",
          "wind_from_deg": "deg"}


def success_plot(table, variables, bins=4):
    """Success rate of each law against each drawn variable (binned), one panel a variable."""
    laws = list(dict.fromkeys(table["param.control"]))
    fig, axes = plt.subplots(1, len(variables), figsize=(3.2 * len(variables), 3.4), sharey=True, squeeze=False)
    ok = table["passed"].astype(bool)
    for ax, var in zip(axes[0], variables):
        col = table[f"param.{var}"]
        if not pd.api.types.is_numeric_dtype(col):
            levels = list(dict.fromkeys(col))
            centres, groups = np.arange(len(levels)), [col == lv for lv in levels]
            ax.set_xticks(centres, levels, fontsize=7)
        else:
            edges = np.linspace(col.min(), col.max(), bins + 1)
            centres = 0.5 * (edges[1:] + edges[:-1])
            groups = [(col >= a) & (col <= b) for a, b in zip(edges[:-1], edges[1:])]
        for law in laws:
            mine = table["param.control"] == law
            rate = [ok[g & mine].mean() if (g & mine).any() else np.nan for g in groups]
            ax.plot(centres, rate, "o-", ms=4, label=law)
        ax.set_xlabel(f"{var} [{_UNITS.get(var, '-')}]", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("success rate")
    axes[0][0].set_ylim(-0.05, 1.05)
    axes[0][-1].legend(fontsize=7)
    fig.suptitle("Success against each drawn condition (all failures)", fontsize=10)
    fig.tight_layout()
    return fig


def threshold_plot(table, by="param.control"):
    """Where each run crossed the threshold: lateral offset against height error, per value of column `by`
    (the law, or what the run flew on)."""
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    x, y = "metric.final.threshold_cross", "metric.final.threshold_height_error"
    for law, d in table.groupby(by, sort=False):
        if x in d and y in d:
            ok = d["passed"].astype(bool)
            ax.plot(d.loc[ok, x], d.loc[ok, y], "o", ms=4, label=f"{law}: passed")
            ax.plot(d.loc[~ok, x], d.loc[~ok, y], "x", ms=6, label=f"{law}: failed")
    ax.axvline(15.0, color="tab:red", lw=0.8, ls="--")
    ax.axhline(15.0, color="tab:red", lw=0.8, ls="--")
    ax.set_xlabel("lateral offset at the threshold [m] (limit 15)")
    ax.set_ylabel("height error at the threshold [m] (limit 15)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle("Threshold dispersion of the runs that reached it", fontsize=10)
    fig.tight_layout()
    return fig


__all__ = ["success_plot", "threshold_plot"]
