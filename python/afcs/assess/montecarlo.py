"""Monte Carlo clearance: success rates with confidence intervals, per law and failure.

A run succeeds when every criterion of its scenario passed (``passed`` in a
campaign's table); an errored run is counted as a failure of the run, never
dropped. Intervals are Wilson score intervals, which stay inside [0, 1] and
keep their coverage at the few tens of draws a clearance affords, where the
normal approximation's does not (Brown, Cai and DasGupta, Statistical
Science 16(2), 2001).
"""

from __future__ import annotations

import math

import pandas as pd
from scipy.stats import norm

from ..errors import ParameterError


def wilson_interval(successes, n, confidence=0.95):
    """Wilson score interval of a success probability from `successes` out of `n`.

    Examples
    --------
    >>> [round(v, 4) for v in wilson_interval(0, 10)]
    [0.0, 0.2775]
    >>> [round(v, 4) for v in wilson_interval(10, 10)]
    [0.7225, 1.0]
    """
    if not (isinstance(n, int) and n > 0 and 0 <= successes <= n):
        raise ParameterError(f"need 0 <= successes <= n and n > 0 (got {successes} of {n})")
    if not 0.0 < confidence < 1.0:
        raise ParameterError(f"confidence {confidence} must be in (0, 1)")
    z = float(norm.ppf(0.5 + confidence / 2.0))
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def success_rates(table, confidence=0.95):
    """One row per failure and law: runs, successes, rate and its interval, and why the others failed.

    Parameters
    ----------
    table : pandas.DataFrame
        A campaign's results (``scenario``, ``param.control``, ``passed``, ``reason``, ``error``).

    Returns
    -------
    pandas.DataFrame
        ``failure, law, runs, successes, rate, low, high, stopped, errored``.
    """
    rows = []
    for (scen, law), d in table.groupby(["scenario", "param.control"], sort=False):
        errored = d["error"].fillna("").astype(str).str.len().gt(0) if "error" in d else pd.Series(False, index=d.index)
        ok = d["passed"].astype(bool) & ~errored
        n, k = len(d), int(ok.sum())
        lo, hi = wilson_interval(k, n, confidence)
        stopped = int((~d["reason"].astype(str).eq("completed") & ~errored).sum())
        rows.append({"failure": scen.replace("recover-", ""), "law": law, "runs": n, "successes": k, "rate": k / n,
                     "low": lo, "high": hi, "stopped": stopped, "errored": int(errored.sum())})
    return pd.DataFrame(rows)


def success_markdown(rates, confidence=0.95):
    """The success table as Markdown, rates in percent with their interval."""
    lines = [f"| Failure | Law | Runs | Success | {100 * confidence:.0f} % interval | Stopped early | Errored |",
             "|---|---|---|---|---|---|---|"]
    for r in rates.itertuples():
        lines.append(f"| {r.failure} | {r.law} | {r.runs} | {100 * r.rate:.0f} % ({r.successes}) | "
                     f"{100 * r.low:.0f}-{100 * r.high:.0f} % | {r.stopped} | {r.errored} |")
    return "\n".join(lines)


__all__ = ["success_markdown", "success_rates", "wilson_interval"]
