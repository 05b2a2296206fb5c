"""The check every settings object makes of its numbers: NaN never, infinity only where the default is.

Settings are dataclasses (``FTCSettings``, ``RLSSettings``...). Each calls
:func:`check_numbers` in its ``__post_init__``, before its own range checks,
so that no NaN gain or infinite time reaches a law or an estimator from any
entry point; ``tests/test_properties.py`` checks that every one of them does.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import MISSING, fields

from .errors import ParameterError


def _numbers(value):
    """The numbers in `value` (a number, or nested sequences of them); bools and strings are not."""
    if isinstance(value, (bool, str)) or value is None:
        return
    if isinstance(value, numbers.Real):          # Python and NumPy numbers alike
        yield float(value)
    elif hasattr(value, "__iter__") and not isinstance(value, dict):
        for v in value:
            yield from _numbers(v)


def check_numbers(obj):
    """Raise ParameterError if a numeric field of dataclass `obj` holds NaN, or an infinity where its
    default holds none (a default of ``math.inf`` means "no limit", which the user may keep) and its
    name is not in the class's ``UNBOUNDED`` (fields whose documentation says what infinity means).

    Examples
    --------
    >>> from dataclasses import dataclass
    >>> @dataclass
    ... class S:
    ...     gain: float = 1.0
    ...     def __post_init__(self):
    ...         check_numbers(self)
    >>> S(float("nan"))
    Traceback (most recent call last):
    ...
    afcs.errors.ParameterError: S.gain = nan: not a number
    """
    unbounded = getattr(type(obj), "UNBOUNDED", ())
    for f in fields(obj):
        value = getattr(obj, f.name)
        default = f.default if f.default is not MISSING else (
            f.default_factory() if f.default_factory is not MISSING else None)
        inf_ok = f.name in unbounded or any(math.isinf(v) for v in _numbers(default))
        for v in _numbers(value):
            if math.isnan(v):
                raise ParameterError(f"{type(obj).__name__}.{f.name} = {value!r}: not a number")
            if math.isinf(v) and not inf_ok:
                raise ParameterError(f"{type(obj).__name__}.{f.name} = {value!r}: must be finite")


def check_real(name, value, unit="", low=-math.inf, high=math.inf, *, open_low=False, open_high=False,
               nonzero=False):
    """`value` as a float if it is a finite real number in [low, high] (ends open on request), else
    ParameterError naming it, its value and unit, and the range.

    Parameters
    ----------
    name : str
        What the number is, for the message.
    value : object
    unit : str
        Its unit, for the message ("rad/s", "dB"); "" for a pure number.
    low, high : float
        Its range.
    open_low, open_high : bool
        Whether `low` (`high`) itself is excluded.
    nonzero : bool
        Whether 0 is refused (a zero at the origin of a normalised element).

    Examples
    --------
    >>> check_real("zero", 2.0, "rad/s", 1e-6, 1e9)
    2.0
    >>> check_real("mu", 0.4, "", 0.5, 1e6, open_low=True)
    Traceback (most recent call last):
    ...
    afcs.errors.ParameterError: mu = 0.4: must lie in (0.5, 1e+06]
    """
    if isinstance(value, (bool, str)) or not isinstance(value, numbers.Real):
        raise ParameterError(f"{name} = {value!r}: not a real number")
    try:
        x = float(value)
    except OverflowError:
        x = math.copysign(math.inf, value)
    unit_s = f" {unit}" if unit else ""
    if not math.isfinite(x):
        raise ParameterError(f"{name} = {value!r}{unit_s}: must be finite")
    if nonzero and x == 0.0:
        raise ParameterError(f"{name} = 0{unit_s}: must not be zero")
    below = x <= low if open_low else x < low
    above = x >= high if open_high else x > high
    if below or above:
        rng = f"{'(' if open_low else '['}{low:g}, {high:g}{')' if open_high else ']'}"
        raise ParameterError(f"{name} = {value!r}{unit_s}: must lie in {rng}{unit_s}")
    return x


__all__ = ["check_numbers", "check_real"]
