"""Runs side by side: what an engineer looks at to compare a baseline with a fault-tolerant law, or two
parameter sets, from the folders ``afcs run`` wrote.

Sketch::

    c = compare_runs(["out/recover-flight1862/latest", "out/fl1862-andi"])
    c.metrics            # metric x run, the numbers
    c.verdicts           # criterion x run, "PASS" / "FAIL" / "" (not evaluated there)
    c.common_signals     # the time histories every run recorded
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from ..errors import AfcsError


@dataclass
class RunRecord:
    """One run as ``afcs run`` left it.

    Attributes
    ----------
    folder : pathlib.Path
    label : str
        Its name in tables and legends (the folder's, or a stamped folder's parent and stamp).
    summary : dict
        ``metrics.json``: scenario, parameters, reason, passed, metrics, verdicts.
    timeseries : pandas.DataFrame
        ``timeseries.csv`` (SI, ``t`` in s).
    """

    folder: Path
    label: str
    summary: dict
    timeseries: pd.DataFrame


def load_run(folder, label=None):
    """The run stored in `folder` (AfcsError naming what is missing or unreadable)."""
    folder = Path(folder)
    meta, ts = folder / "metrics.json", folder / "timeseries.csv"
    if not meta.is_file():
        raise AfcsError(f"{folder}: no metrics.json (not a run folder of afcs run)")
    try:
        summary = json.loads(meta.read_text())
    except (OSError, ValueError) as exc:
        raise AfcsError(f"{meta}: does not read ({exc})") from None
    try:
        frame = pd.read_csv(ts) if ts.is_file() else pd.DataFrame({"t": []})
    except (OSError, ValueError) as exc:
        raise AfcsError(f"{ts}: does not read ({exc})") from None
    if label is None:
        real = folder.resolve()
        label = f"{real.parent.name}/{real.name}" if real.name[:8].isdigit() else real.name
    return RunRecord(folder, label, summary, frame)


@dataclass
class Comparison:
    """Runs side by side.

    Attributes
    ----------
    runs : list of RunRecord
    parameters : pandas.DataFrame
        Parameter x run; only those that differ when `differing_only`.
    metrics : pandas.DataFrame
        Metric x run (NaN where a run did not report it).
    verdicts : pandas.DataFrame
        Criterion x run: ``"PASS"``, ``"FAIL"``, or ``""`` where not evaluated.
    reasons : dict
        Run label -> why it stopped (``"completed"`` or the condition).
    common_signals : list of str
        Columns every run's time history has (``t`` aside).
    """

    runs: list
    parameters: pd.DataFrame
    metrics: pd.DataFrame
    verdicts: pd.DataFrame
    reasons: dict
    common_signals: list = field(default_factory=list)

    def to_dict(self):
        """JSON-ready: the tables as nested dicts (run -> name -> value)."""
        def table(df):
            return {c: {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
                        for k, v in df[c].items()} for c in df.columns}

        return {"runs": [r.label for r in self.runs], "reasons": self.reasons,
                "parameters": table(self.parameters), "metrics": table(self.metrics),
                "verdicts": table(self.verdicts), "common_signals": self.common_signals}


def compare_runs(folders, labels=None, differing_only=True):
    """Load the runs in `folders` and put their parameters, metrics and verdicts side by side.

    Parameters
    ----------
    folders : sequence of path-like
        Two or more run folders.
    labels : sequence of str, optional
        Names for the runs (default: from the folders; repeated names get ``#2``, ``#3``).
    differing_only : bool
        Keep only the parameters whose values differ between the runs.

    Returns
    -------
    Comparison
    """
    folders = list(folders)
    if len(folders) < 2:
        raise AfcsError("compare needs two run folders or more")
    if labels is not None and len(labels) != len(folders):
        raise AfcsError(f"{len(labels)} labels for {len(folders)} runs")
    runs = [load_run(f, None if labels is None else labels[i]) for i, f in enumerate(folders)]
    seen = {}
    for r in runs:                                   # unique legend names
        n = seen.get(r.label, 0) + 1
        seen[r.label] = n
        if n > 1:
            r.label = f"{r.label}#{n}"
    cols = [r.label for r in runs]
    params = pd.DataFrame({r.label: pd.Series(r.summary.get("parameters", {}), dtype=object) for r in runs},
                          columns=cols)
    if differing_only and len(params):
        params = params[params.astype(str).nunique(axis=1) > 1]
    metrics = pd.DataFrame({r.label: pd.Series({k: v for k, v in r.summary.get("metrics", {}).items()
                                                if isinstance(v, (int, float)) or v is None}, dtype=float)
                            for r in runs}, columns=cols)
    verdicts = pd.DataFrame({r.label: pd.Series({v["name"]: "PASS" if v["passed"] else "FAIL"
                                                 for v in r.summary.get("verdicts", [])}, dtype=object)
                             for r in runs}, columns=cols).fillna("")
    reasons = {r.label: r.summary.get("reason", "") for r in runs}
    common = [c for c in runs[0].timeseries.columns
              if c != "t" and all(c in r.timeseries.columns for r in runs[1:])]
    return Comparison(runs, params, metrics, verdicts, reasons, common)


__all__ = ["Comparison", "RunRecord", "compare_runs", "load_run"]
