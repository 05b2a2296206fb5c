"""Figures of the navigation chain (book ch. 1): errors against the truth with 3-sigma bounds."""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np


def nav_errors_plot(df, outage=None):
    """North, east and down position errors with the filter's +-3 sigma, and velocity and attitude errors.

    Parameters
    ----------
    df : pandas.DataFrame
        A run with the :data:`afcs.nav.onboard.NAV_LOGS` columns.
    outage : tuple of float, optional
        A GNSS outage to shade, s.
    """
    fig, axes = plt.subplots(5, 1, figsize=(8, 10), sharex=True)
    t = df["t"]
    for ax, axis, label in zip(axes[:3], ("n", "e", "d"), ("north", "east", "down")):
        ax.plot(t, df[f"nav_err_{axis}"], lw=1.0, label=f"{label} error")
        s3 = 3.0 * df[f"nav_sig_{axis}"]
        ax.fill_between(t, -s3, s3, color="C1", alpha=0.2, label="filter's 3 sigma")
        ax.set_ylabel(f"{label} [m]")
        ax.legend(loc="upper left", fontsize=7)
    axes[3].plot(t, df["nav_err_v"], lw=1.0)
    axes[3].set_ylabel("velocity error [m/s]")
    axes[4].plot(t, np.degrees(df["nav_err_att"]), lw=1.0)
    axes[4].set_ylabel("attitude error [deg]")
    axes[4].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        if outage is not None and all(math.isfinite(v) for v in outage):
            ax.axvspan(*outage, color="0.85", zorder=0)
    if outage is not None:
        axes[0].text(outage[0], axes[0].get_ylim()[1], " GNSS outage", va="top", fontsize=7)
    fig.tight_layout()
    return fig



def ins_static_figures(t, errors, measured, theory, tolerance, noise_free=None, period_s=None,
                       period_theory_s=None):
    """The static INS (``ins-static``): alignment errors against theory; free inertial errors against the model.

    Parameters
    ----------
    t : array_like
        Free inertial time, s.
    errors : dict of array_like
        Per quantity ``north``, ``east`` (position errors, m) and ``vn``,
        ``ve`` (velocity errors, m/s): the flown noisy IMU's under the name
        itself, and ``NAME_noise_free``, ``NAME_model`` (the 15-state
        model's ``expm(F t) x0``) and ``NAME_sigma`` (its 1 sigma from the
        white noise) beside it.
    measured, theory, tolerance : array_like
        Roll, pitch and heading: the aligned attitude's errors, the
        first-order theory's, and the tolerance of their difference (rad).
    noise_free : array_like, optional
        The same errors of the IMU's noise-free twin (rad).
    period_s, period_theory_s : float, optional
        The fitted and the theoretical Schuler period (s), for the legend.

    Returns
    -------
    dict
        ``{"alignment": Figure, "free": Figure}``.
    """
    measured, theory, tolerance = (np.degrees(np.asarray(v, dtype=float)) for v in (measured, theory, tolerance))
    names = ("roll", "pitch", "heading")
    fig_a, axes = plt.subplots(1, 3, figsize=(10, 3.6))
    for k, ax in enumerate(axes):
        x = np.arange(2 if noise_free is None else 3)
        vals = [measured[k], theory[k]] + ([] if noise_free is None else [math.degrees(noise_free[k])])
        labels = ["measured", "theory"] + ([] if noise_free is None else ["noise-free\ntwin"])
        ax.bar(x, vals, color=["C0", "C1", "C2"][:len(x)], width=0.6)
        ax.errorbar([1], [theory[k]], yerr=[tolerance[k]], fmt="none", ecolor="k", capsize=6,
                    label="theory +- tolerance")
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.set_xticks(x)
        ax.set_xticklabels(labels, fontsize=8)
        ax.set_title(f"{names[k]}: measured - theory = {measured[k] - theory[k]:.2g} deg", fontsize=8)
        ax.set_ylabel(f"{names[k]} error [deg]")
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=7, loc="best")
    fig_a.tight_layout()

    t_h = np.asarray(t, dtype=float) / 3600.0
    fig_f, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for ax, key, label, unit in zip(axes.ravel(), ("north", "east", "vn", "ve"),
                                    ("north position", "east position", "north velocity", "east velocity"),
                                    ("m", "m", "m/s", "m/s")):
        model, s3 = np.asarray(errors[f"{key}_model"]), 3.0 * np.asarray(errors[f"{key}_sigma"])
        ax.fill_between(t_h, model - s3, model + s3, color="C1", alpha=0.2, label="model +- 3 sigma (white noise)")
        ax.plot(t_h, errors[key], color="C0", lw=0.9, label="flown, noisy IMU")
        ax.plot(t_h, errors[f"{key}_noise_free"], color="C2", lw=1.6, label="flown, noise-free twin")
        ax.plot(t_h, model, color="C1", lw=1.0, ls="--", label="15-state model expm(F t) x0")
        ax.set_ylabel(f"{label} error [{unit}]")
        ax.grid(alpha=0.3)
    if period_s is not None:
        text = f"fitted Schuler period {period_s / 60.0:.2f} min"
        if period_theory_s is not None:
            text += f" (theory {period_theory_s / 60.0:.2f} min)"
        axes[1, 1].text(0.02, 0.04, text, transform=axes[1, 1].transAxes, fontsize=8)
    axes[0, 0].legend(fontsize=7, loc="upper left")
    for ax in axes[1]:
        ax.set_xlabel("time since the alignment [h]")
    fig_f.tight_layout()
    return {"alignment": fig_a, "free": fig_f}
