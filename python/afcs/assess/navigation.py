"""Threshold dispersion flown on the truth against flown on the navigation solution (book ch. 1 in the loop).

The campaign ``recover-navigation`` flies the RECOVER profile's approach at
seeded Monte Carlo conditions (weight, CG, wind, turbulence), each draw once
on the truth and once per INS grade, with the draw's number as the
navigation seed. The same conditions fly every navigation (common random
numbers), so the navigation's own share of the dispersion shows in paired
differences, draw by draw.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .montecarlo import wilson_interval

__all__ = ["bias_markdown", "bias_table", "consistency_markdown", "consistency_table", "dispersion_markdown",
           "dispersion_table", "navigation_labels"]

CROSS, HEIGHT = "metric.final.threshold_cross", "metric.final.threshold_height_error"


def navigation_labels(table):
    """What each run flew on: ``truth``, or ``ins <grade>``."""
    nav = table.get("param.nav", pd.Series("truth", index=table.index)).fillna("truth").astype(str)
    imu = table.get("param.nav_imu", pd.Series("", index=table.index)).fillna("").astype(str)
    return pd.Series(np.where(nav.eq("ins"), "ins " + imu, "truth"), index=table.index)


def dispersion_table(table, confidence=0.95):
    """One row per navigation: runs, criteria met (rate and interval), the threshold's lateral offset and
    height error (mean, standard deviation, 95th percentile of the magnitude), and, paired by draw with
    the truth run, the lateral offset's change (mean and spread) and the solution's error there.

    Parameters
    ----------
    table : pandas.DataFrame
        A ``recover-navigation`` campaign's results (``param.turbulence_seed``, the draw's number, pairs the runs).

    Returns
    -------
    pandas.DataFrame
    """
    t = table.copy()
    t["navigation"] = navigation_labels(t)
    truth = t[t["navigation"] == "truth"].set_index("param.turbulence_seed") if "param.turbulence_seed" in t else None
    rows = []
    for nav, d in t.groupby("navigation", sort=False):
        ok = d["passed"].astype(bool)
        lo, hi = wilson_interval(int(ok.sum()), len(d), confidence)
        reached = d[d.get("metric.reached_threshold", pd.Series(0.0, index=d.index)) == 1.0]
        x, y = reached.get(CROSS, pd.Series(dtype=float)), reached.get(HEIGHT, pd.Series(dtype=float))
        row = {"navigation": nav, "runs": len(d), "passed": int(ok.sum()), "rate": ok.mean(), "low": lo, "high": hi,
               "reached": len(reached), "cross_mean": x.mean(), "cross_std": x.std(ddof=1),
               "cross_p95": x.abs().quantile(0.95) if len(x) else np.nan, "height_mean": y.mean(),
               "height_std": y.std(ddof=1), "height_p95": y.abs().quantile(0.95) if len(y) else np.nan,
               "nav_error_at_threshold": reached.get("metric.nav.threshold_horizontal_error",
                                                     pd.Series(dtype=float)).mean()}
        if truth is not None and nav != "truth" and CROSS in truth:
            draws = reached["param.turbulence_seed"]
            paired = reached.set_index("param.turbulence_seed")[CROSS] - truth[CROSS].reindex(draws).to_numpy()
            row["cross_change_mean"], row["cross_change_std"] = paired.mean(), paired.std(ddof=1)
        rows.append(row)
    return pd.DataFrame(rows)


def dispersion_markdown(disp, confidence=0.95):
    """The dispersion table as Markdown, in metres."""
    lines = [f"| Flown on | Runs | All criteria ({100 * confidence:.0f} % interval) | Lateral offset, mean / std / "
             "95 % of magnitude | Height error, mean / std / 95 % | Offset change against the truth, mean / std | "
             "Solution error at the threshold |", "|---|---|---|---|---|---|---|"]
    for r in disp.itertuples():
        change = "-" if r.navigation == "truth" else f"{r.cross_change_mean:.2f} / {r.cross_change_std:.2f} m"
        nav_err = "-" if r.navigation == "truth" else f"{r.nav_error_at_threshold:.1f} m"
        lines.append(f"| {r.navigation} | {r.runs} | {100 * r.rate:.0f} % ({r.passed}; {100 * r.low:.0f}-"
                     f"{100 * r.high:.0f} %) | {r.cross_mean:.2f} / {r.cross_std:.2f} / {r.cross_p95:.2f} m | "
                     f"{r.height_mean:.2f} / {r.height_std:.2f} / {r.height_p95:.2f} m | {change} | {nav_err} |")
    return "\n".join(lines)


def consistency_table(table, dof=15, measurement_dof=6, confidence=0.99):
    """A navigation filter's consistency over a seeded Monte Carlo of ``ins-flight`` runs.

    At each check time the mean NEES over the N runs should lie inside the chi-square interval of
    ``dof N`` degrees of freedom over N; the NIS of all K fixes, inside that of ``measurement_dof K``
    over K (not judged when `measurement_dof` is None). Both intervals are two-sided at `confidence`.

    Parameters
    ----------
    table : pandas.DataFrame
        The campaign's results: ``metric.nees_at.<check>``, ``metric.nis_sum``, ``metric.nis_count``.

    Returns
    -------
    pandas.DataFrame
        ``statistic, runs, mean, low, high, inside``: one row per NEES check and one for the NIS.
    """
    from scipy.stats import chi2

    a = 0.5 * (1.0 - confidence)
    rows = []
    for col in sorted(c for c in table if c.startswith("metric.nees_at.")):
        x = table[col].dropna()
        n = len(x)
        if n == 0:
            continue
        lo, hi = chi2.ppf([a, 1.0 - a], dof * n) / n
        rows.append({"statistic": "NEES at " + col.rsplit(".", 1)[-1].replace("_", " "), "runs": n,
                     "mean": float(x.mean()), "low": lo, "high": hi, "inside": bool(lo < x.mean() < hi)})
    if measurement_dof is not None and "metric.nis_count" in table:
        k = float(table["metric.nis_count"].sum())
        if k > 0:
            mean = float(table["metric.nis_sum"].sum()) / k
            lo, hi = chi2.ppf([a, 1.0 - a], measurement_dof * k) / k
            rows.append({"statistic": "NIS of every fix", "runs": int(table["metric.nis_count"].notna().sum()),
                         "mean": mean, "low": lo, "high": hi, "inside": bool(lo < mean < hi)})
    return pd.DataFrame(rows)


def bias_table(table, confidence=0.99):
    """Errors common to the runs of a seeded Monte Carlo of ``ins-flight``, state by state.

    At each check time each error state's ratio to the filter's own sigma is a draw per run, the runs'
    seeds independent: for a filter with no error common to the runs its mean over the N runs is zero.
    Judged by Student's t, ``mean / (s / sqrt(N))`` against t(N - 1) two-sided at `confidence` (`s` the
    ratios' spread over the runs, 1 for a consistent filter, more where the NEES says it is
    over-confident: the test is of the mean alone). A mean outside says the runs share an error (an
    unmodelled force, a misplaced sample), and which state carries it, where the NEES only shows an
    excess. The 45 means of three checks are correlated (a bias error carries from check to check; the
    filters of one campaign share the IMU's seeds): one outside is a lead, not a verdict.

    Parameters
    ----------
    table : pandas.DataFrame
        The campaign's results: ``metric.z_at.<check>.<state>`` (runs without them are left out; a
        non-finite ratio too).

    Returns
    -------
    pandas.DataFrame
        ``check, state, runs, mean, std, bound, inside``: one row per check and state with two runs or
        more; `bound` the half-width the mean must lie inside (``t s / sqrt(N)``).
    """
    from scipy.stats import t as student

    rows = []
    for col in (c for c in table if c.startswith("metric.z_at.")):
        check, state = col[len("metric.z_at."):].split(".", 1)
        x = table[col][np.isfinite(table[col])]
        n = len(x)
        if n < 2:
            continue
        sd = float(x.std(ddof=1))
        bound = float(student.ppf(0.5 + 0.5 * confidence, n - 1)) * sd / math.sqrt(n)
        rows.append({"check": check.replace("_", " "), "state": state, "runs": n, "mean": float(x.mean()), "std": sd,
                     "bound": bound, "inside": bool(abs(x.mean()) <= bound)})
    return pd.DataFrame(rows, columns=["check", "state", "runs", "mean", "std", "bound", "inside"])


def bias_markdown(bias, confidence=0.99):
    """The states whose mean error over sigma lies outside its bound, as Markdown; a line saying none do,
    or that the runs have no ratios (stored before ins-flight reported them)."""
    if bias.empty:
        return ("No run has the error states over their sigmas (runs stored before ins-flight reported them: "
                "run the campaign into a new --out).")
    out = bias[~bias["inside"]]
    if out.empty:
        return f"No state's mean error over its sigma lies outside its {100 * confidence:.0f} % bound."
    lines = [f"| Check | State | Runs | Mean error / sigma | Spread | {100 * confidence:.0f} % bound |",
             "|---|---|---|---|---|---|"]
    for r in out.itertuples():
        lines.append(f"| {r.check} | {r.state} | {r.runs} | {r.mean:+.2f} | {r.std:.2f} | +-{r.bound:.2f} |")
    return "\n".join(lines)


def consistency_markdown(cons, confidence=0.99):
    """The consistency table as Markdown."""
    lines = [f"| Statistic | Runs | Mean | {100 * confidence:.0f} % chi-square interval | Inside |", "|---|---|---|---|---|"]
    for r in cons.itertuples():
        lines.append(f"| {r.statistic} | {r.runs} | {r.mean:.2f} | {r.low:.2f}-{r.high:.2f} | "
                     f"{'yes' if r.inside else 'no'} |")
    return "\n".join(lines)
