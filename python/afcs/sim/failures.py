"""Failure channels, read from the vehicle's systems files.

A failure channel is a property under ``failures/`` declared in a systems
file with its range::

    <property value="1" min="0" max="1" unit="1">failures/rotor[4]/effectiveness</property>

JSBSim ignores the extra attributes; afcs reads them to list the channels and
to reject out-of-range values before they reach the model.
"""

from __future__ import annotations

import math

import xml.etree.ElementTree as ET
from dataclasses import dataclass

from ..errors import FailureChannelError, ModelLoadError
from ..root import jsbsim_root


@dataclass(frozen=True)
class FailureChannel:
    """One failure channel of a vehicle.

    Parameters
    ----------
    prop : str
        Property path, e.g. ``failures/rotor[4]/effectiveness``.
    nominal : float
        Value of the healthy vehicle.
    min, max : float
        Allowed range (inclusive).
    unit : str
        Unit of the value.
    """

    prop: str
    nominal: float
    min: float
    max: float
    unit: str = "1"

    def check(self, value):
        """Return `value` as float, or raise FailureChannelError if out of range."""
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise FailureChannelError(f"{self.prop}: {value!r} is not a number") from None
        if not (self.min <= v <= self.max):
            raise FailureChannelError(
                f"{self.prop}: {v:g} is outside its range [{self.min:g}, {self.max:g}]")
        return v


def declared_value(fname, name, root=None):
    """The value a systems file declares for property `name` (its ``<property value=...>``).

    For a number the model owns that a Python object needs before any model is loaded
    (an action space's bound, say), so that it is read from the XML, not typed again.

    Examples
    --------
    >>> declared_value("QballX4-motors.xml", "propulsion/qballx4/motor-gain-N")
    120.0
    """
    path = (jsbsim_root() if root is None else root) / "systems" / fname
    for prop, el in _declared(path, name):
        if prop == name:
            try:
                return float(el.get("value", "0"))
            except ValueError:
                raise ModelLoadError(f"{name} = {el.get('value')!r} is not a number", path) from None
    raise ModelLoadError(f"{name} is not declared", path)


def _declared(path, what):
    """``(name, element)`` of each property a systems file declares: the system's own children, not the
    properties read inside its functions. A file that does not parse is a ModelLoadError about `what`."""
    try:
        tree = ET.parse(path)
    except (OSError, ET.ParseError) as exc:
        raise ModelLoadError(f"cannot read {what} ({exc})", path) from None
    for el in tree.getroot().findall("property"):
        yield (el.text or "").strip(), el


def failure_channels(vehicle, root=None):
    """List the failure channels of a vehicle.

    Parameters
    ----------
    vehicle : afcs.vehicles.Vehicle
        The vehicle.
    root : path-like, optional
        JSBSim root; default :func:`afcs.jsbsim_root`.

    Returns
    -------
    dict
        Property path -> :class:`FailureChannel`, in file order.

    Examples
    --------
    >>> from afcs.vehicles import get_vehicle
    >>> ch = failure_channels(get_vehicle("QballX4"))["failures/rotor[4]/effectiveness"]
    >>> (ch.nominal, ch.min, ch.max)
    (1.0, 0.0, 1.0)
    """
    root = jsbsim_root() if root is None else root
    out = {}
    for fname in vehicle.failure_systems:
        path = root / "systems" / fname
        for name, el in _declared(path, "failure channels"):
            if not name.startswith("failures/"):
                continue
            try:
                nominal, lo, hi = float(el.get("value", "0")), float(el.get("min")), float(el.get("max"))
            except (TypeError, ValueError):
                raise ModelLoadError(f"failure channel {name} lacks numeric min/max", path) from None
            # the nominal value is where every run starts: it must lie in the range the channel declares
            if not all(math.isfinite(v) for v in (nominal, lo, hi)) or not lo <= nominal <= hi:
                raise ModelLoadError(f"failure channel {name}: nominal value {nominal:g} outside its range "
                                     f"[{lo:g}, {hi:g}] (or not finite)", path)
            out[name] = FailureChannel(name, nominal, lo, hi, el.get("unit", "1"))
    return out
