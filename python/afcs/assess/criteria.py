"""Pass/fail criteria on a scenario's metrics.

A :class:`Criterion` compares one metric with a threshold and gives a
:class:`Verdict` that keeps the value, so a failed check says by how much.
"""

from __future__ import annotations

import math
import operator
from dataclasses import asdict, dataclass

_OPS = {"<=": operator.le, "<": operator.lt, ">=": operator.ge, ">": operator.gt, "==": operator.eq}

#: The unit a metric's name ends with (``rms_error_m``), for criteria that do not give one.
SUFFIX_UNITS = {"_m": "m", "_s": "s", "_deg": "deg", "_dps": "deg/s", "_deg_s": "deg/s", "_n": "N", "_g": "g",
                "_mps": "m/s", "_kt": "kt", "_pct": "%", "_hz": "Hz", "_rad": "rad", "_kg": "kg", "_cm": "cm",
                "_g2": "g^2"}


def unit_of(metric):
    """The unit in a metric's name, or "" (a ratio, a count, a flag)."""
    return next((u for suffix, u in sorted(SUFFIX_UNITS.items(), key=lambda kv: -len(kv[0]))
                 if metric.endswith(suffix)), "")


def with_unit(x, unit):
    """`x` with its unit, and in degrees beside radians where an engineer reads degrees.

    Examples
    --------
    >>> with_unit(0.0872665, "rad")
    '0.08727 rad (5 deg)'
    """
    if not isinstance(x, (int, float)) or isinstance(x, bool):
        return str(x)
    text = f"{x:.4g}" + (f" {unit}" if unit else "")
    if unit in ("rad", "rad/s") and math.isfinite(x):
        text += f" ({math.degrees(x):.3g} {unit.replace('rad', 'deg')})"
    return text


@dataclass(frozen=True)
class Criterion:
    """``metric op threshold``, e.g. ``Criterion("tracking", "rms_error_m", "<=", 0.05)``.

    Parameters
    ----------
    name : str
        Short name shown in verdict tables.
    metric : str
        Key in the metrics dict.
    op : str
        One of ``<=``, ``<``, ``>=``, ``>``, ``==``.
    threshold : float
        Value compared with.
    description : str
        What it checks and where the threshold comes from.
    """

    name: str
    metric: str
    op: str
    threshold: float
    description: str = ""
    unit: str = ""

    def __post_init__(self):
        if self.op not in _OPS:
            raise ValueError(f"criterion {self.name}: unknown operator {self.op!r}")

    def to_dict(self):
        """JSON-ready dict, the unit filled in from the metric's name when not given."""
        return dict(asdict(self), unit=self.unit or unit_of(self.metric))

    def __str__(self):
        """``name: metric op threshold unit``, e.g. ``tracking: rms_error_m <= 0.05 m``."""
        return f"{self.name}: {self.metric} {self.op} {with_unit(self.threshold, self.unit or unit_of(self.metric))}"

    def evaluate(self, metrics):
        """Return the :class:`Verdict` for `metrics` (a missing or NaN metric fails)."""
        value = metrics.get(self.metric, math.nan)
        ok = isinstance(value, (int, float)) and not math.isnan(value) and \
            bool(_OPS[self.op](value, self.threshold))
        return Verdict(self.name, ok, value, self.op, self.threshold, self.metric, self.description,
                       self.unit or unit_of(self.metric))


@dataclass(frozen=True)
class Verdict:
    """Outcome of one criterion."""

    name: str
    passed: bool
    value: float
    op: str
    threshold: float
    metric: str
    description: str = ""
    unit: str = ""

    def to_dict(self):
        """JSON-ready dict."""
        return asdict(self)

    def __str__(self):
        mark = "PASS" if self.passed else "FAIL"
        return (f"{mark}  {self.name}: {self.metric} = {with_unit(self.value, self.unit)} "
                f"(needs {self.op} {with_unit(self.threshold, self.unit)})")


def evaluate(criteria, metrics):
    """Evaluate each criterion on `metrics`; returns a list of :class:`Verdict`.

    Examples
    --------
    >>> [v.passed for v in evaluate([Criterion("c", "e", "<=", 1.0)], {"e": 0.5})]
    [True]
    """
    return [c.evaluate(metrics) for c in criteria]
