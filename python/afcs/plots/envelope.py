"""Figures of a flight envelope (:func:`afcs.model.envelope.flight_envelope`).

The functions take the envelope (and the approach points, if any) and what
to mark; they read nothing else.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def _label(env, case):
    """The case by the aircraft's mass at the points (after any separation), and its own label beside."""
    m = env.summary(case)["mass_kg"]
    return f"{m / 1000:.0f} t ({case})" if math.isfinite(m) else case


def envelope_plot(env, marks=None, approach=None, title=None):
    """Climb capability against thrust (book ch. 7 Fig. 5's form), turns and speeds, lateral margins.

    Parameters
    ----------
    env : afcs.model.envelope.FlightEnvelope
    marks : dict, optional
        Throttle ratings to mark on the thrust axis, e.g. ``{"MCT": 0.853, "TOGA": 1.0}``.
    approach : dict, optional
        Case -> ``[(label, EnvelopePoint)]`` of straight flights whose
        throttle and lateral margins are compared (the low-drag approach
        against the cruise): a third panel.
    title : str, optional
    """
    cases = list(env.cases)
    ncol = 3 if approach else 2
    fig, axes = plt.subplots(1, ncol, figsize=(5.0 * ncol, 4.4))
    ax = axes[0]
    for c in cases:
        pts = env.cases[c]["climb"]
        x = [lv for lv, p in zip(env.levers, pts) if p.feasible]
        y = [math.degrees(p.gamma) for p in pts if p.feasible]
        ax.plot(x, y, "o-", ms=4, label=_label(env, c))
        for lv, p in zip(env.levers, pts):
            if not p.feasible:
                ax.plot([lv], [0.0], "x", color="tab:red", ms=7)
    ax.axhline(0.0, color="k", lw=0.8)
    for name, lv in (marks or {}).items():
        ax.axvline(lv, color="0.4", lw=0.8, ls="--")
        ax.annotate(name, (lv, 1.0), xycoords=("data", "axes fraction"), xytext=(2, -3), textcoords="offset points",
                    fontsize=7, va="top", rotation=90, color="0.3")
    ax.set_xlabel("throttle limit (0 idle .. 1 TOGA)")
    ax.set_ylabel("largest steady climb gradient [deg]")
    ax.set_title(f"straight flight at {env.kcas:g} KIAS, {env.altitude / 0.3048:,.0f} ft", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")

    ax = axes[1]
    ys = np.arange(len(cases))
    for k, c in enumerate(cases):
        s = env.summary(c)
        for side, val, color in (("right", s["max_bank_right_deg"], "tab:blue"),
                                 ("left", s["max_bank_left_deg"], "tab:orange")):
            if math.isfinite(val):
                ax.barh(k, val, color=color, alpha=0.7, label=f"bank {side}" if k == 0 else None)
            else:
                ax.plot([0.0], [k], "x", color="tab:red", ms=8)
        text = ", ".join(f"{n} {s[key]:.0f} kt" for n, key in (("Vmc", "min_control_speed_kcas"),
                                                              ("Vmin level", "min_level_speed_kcas"))
                         if math.isfinite(s[key]))
        ax.annotate(text or "no straight flight", (0.0, k), xytext=(0, 9), textcoords="offset points",
                    fontsize=7, ha="center")
    ax.axvline(0.0, color="k", lw=0.8)
    ax.set_yticks(ys, [_label(env, c) for c in cases], fontsize=7)
    ax.set_xlabel("largest steady bank of a level turn [deg] (left negative)")
    ax.set_title(f"turns at {env.kcas:g} KIAS, thrust up to {env.levers[-1]:g}", fontsize=9)
    ax.grid(True, axis="x", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")

    if approach:
        ax = axes[2]
        width = 0.8 / max(len(cases), 1)
        labels = [lab for lab, _ in approach[cases[0]]]
        for k, c in enumerate(cases):
            pts = dict(approach[c])
            xs = np.arange(len(labels)) + k * width
            marg = [min(pts[lab].margins.values()) if pts[lab].feasible else np.nan for lab in labels]
            thr = [pts[lab].inputs.get(next(iter(n for n in pts[lab].inputs if "throttle" in n)), np.nan)
                   if pts[lab].feasible else np.nan for lab in labels]
            ax.bar(xs, marg, width, alpha=0.75, label=f"{_label(env, c)}: lateral margin")
            ax.plot(xs, thr, "k_", ms=12, mew=2, label="throttle" if k == 0 else None)
        ax.set_xticks(np.arange(len(labels)) + 0.4 - width / 2, labels, fontsize=7)
        ax.set_ylim(0.0, 1.05)
        ax.set_ylabel("smaller of the wheel and pedal margins; throttle")
        ax.set_title("lateral control margins and thrust", fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=6, loc="best")
    fig.suptitle(title or f"{env.vehicle}: flight envelope", fontsize=10)
    fig.tight_layout()
    return fig


__all__ = ["envelope_plot"]
