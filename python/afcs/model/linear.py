"""Exact linear models at a trim, and their modes.

The Jacobians are CasADi's algorithmic derivatives of the compiled model:
no finite differences. Latitude and longitude are replaced by north and east
displacements from the trim point (``x``, ``y``, m) so that all position
states are in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import control
import numpy as np

from ..errors import ParameterError
from ..units import FT
from . import planet
from .model import load
from .trim import TrimResult

#: Names of the rigid states in the linear model (lat/lon become x/y in m).
LINEAR_RIGID = ("x", "y", "h", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r")


def _rename(states):
    return tuple(LINEAR_RIGID[i] if i < len(LINEAR_RIGID) else s for i, s in enumerate(states))


def linearize(trim, inputs=None, outputs=None, params=None, states=None):
    """Linear model ``dx = A dx + B du, dy = C dx + D du`` at a trim.

    Parameters
    ----------
    trim : TrimResult
        The operating point (see :func:`afcs.model.trim`); the linear model
        is of its model, bare or not.
    inputs : sequence of str, optional
        Inputs of the linear model: the model's inputs by default. Any free
        property may be named, failure channels included.
    outputs : sequence of str, optional
        States, derived names (``alpha``, ``vt``...) or properties; the
        states by default.
    params : sequence of str, optional
        Parameters added as inputs after `inputs` (e.g. failure channels, so
        that a fault is an input of the linear model).
    states : sequence of str, optional
        States kept (e.g. leave out ``x``, ``y``, ``psi``); all by default.
        Dropped states are held at the trim.

    Returns
    -------
    control.StateSpace
        With named states, inputs and outputs (SI). Use :func:`modes` for
        eigenvalues, damping and the states that take part in each mode.
    """
    if not isinstance(trim, TrimResult):
        raise ParameterError("linearize needs a TrimResult (from afcs.model.trim)")
    model = trim.model
    wanted = list(inputs if inputs is not None else model.inputs) + list(params or ())
    values = dict(zip(model.inputs, trim.u))
    values.update(zip(model.params, trim.p))
    if set(wanted) != set(model.inputs) or list(wanted) != list(model.inputs):
        m2 = load(model.vehicle, inputs=tuple(wanted), bare=model.bare)
        u = np.array([values[n] for n in m2.inputs])
        p = np.array([values[n] for n in m2.params])
        model = m2
    else:
        u, p = trim.u, trim.p
    x = trim.x
    xs, us = ca.SX.sym("x", len(x)), ca.SX.sym("u", len(u))
    f = model.f(xs, us, p)
    names_out = list(outputs) if outputs is not None else None
    jac = ca.Function("lin_ab", [xs, us], [ca.jacobian(f, xs), ca.jacobian(f, us)])
    a, b = (np.array(m, dtype=float) for m in jac(x, u))
    if names_out is None:
        c = np.eye(len(x))
        d = np.zeros((len(x), len(u)))
    else:
        y = model.output_function(names_out)(xs, us, p)
        jy = ca.Function("lin_cd", [xs, us], [ca.jacobian(y, xs), ca.jacobian(y, us)])
        c, d = (np.array(m, dtype=float) for m in jy(x, u))
    # lat, lon (rad) -> north, east (m) from the trim point
    r_m, r_n = (float(v) * FT for v in planet.radii(x[0]))
    h = x[2]
    t = np.ones(len(x))
    t[0], t[1] = r_m + h, (r_n + h) * math.cos(x[0])
    a = (t[:, None] * a) / t[None, :]
    b = t[:, None] * b
    lin_states = _rename(model.states)
    try:
        keep = list(range(len(x))) if states is None else [lin_states.index(s) for s in states]
    except ValueError as exc:
        raise ParameterError(f"unknown state in {states}; states: {', '.join(lin_states)}") from exc
    a, b = a[np.ix_(keep, keep)], b[keep, :]
    if names_out is None:
        c, d = np.eye(len(keep)), np.zeros((len(keep), len(u)))
        out_names = [lin_states[k] for k in keep]
    else:
        c = (c / t[None, :])[:, keep]
        out_names = names_out
    return control.ss(a, b, c, d, states=[lin_states[k] for k in keep], inputs=list(model.inputs),
                      outputs=list(out_names), name=f"{model.vehicle}-linear")


@dataclass(frozen=True)
class Mode:
    """One eigenvalue (or complex pair) of a linear model.

    Attributes
    ----------
    eigenvalue : complex
    frequency_rad_s : float
        Magnitude of the eigenvalue (natural frequency).
    damping : float or None
        ``-Re / |lambda|``; None for a zero eigenvalue.
    time_constant_s : float or None
        ``-1 / Re``; None when the real part is zero.
    dominant_states : tuple of str
        States with the largest participation factors, largest first.
    participation : dict
        State -> normalised participation factor (sums to 1).
    """

    eigenvalue: complex
    frequency_rad_s: float
    damping: float | None
    time_constant_s: float | None
    dominant_states: tuple
    participation: dict

    def to_dict(self):
        return {"eigenvalue": [self.eigenvalue.real, self.eigenvalue.imag],
                "frequency_rad_s": self.frequency_rad_s, "damping": self.damping,
                "time_constant_s": self.time_constant_s, "dominant_states": list(self.dominant_states)}


def modes(sys, tol=1e-12):
    """Modes of a state-space model: eigenvalues, damping, dominant states.

    Participation factors ``|v_ki w_ik|`` (right and left eigenvectors) do
    not depend on the units of the states, so the dominant states of a mode
    are comparable across metres, radians and actuator units.

    Parameters
    ----------
    sys : control.StateSpace
    tol : float
        Imaginary parts below this are taken as real.

    Returns
    -------
    list of Mode
        Sorted by frequency; a complex pair appears once (positive imaginary part).
    """
    a = np.asarray(sys.A, dtype=float)
    names = list(sys.state_labels)
    lam, v = np.linalg.eig(a)
    try:
        w = np.linalg.inv(v)
    except np.linalg.LinAlgError:
        w = np.linalg.pinv(v)
    out = []
    for i, ev in enumerate(lam):
        if ev.imag < -tol:
            continue
        ev = complex(ev.real, 0.0 if abs(ev.imag) <= tol else ev.imag)
        part = np.abs(v[:, i] * w[i, :])
        total = part.sum()
        part = part / total if total > 0 else part
        order = np.argsort(-part)
        dom = tuple(names[k] for k in order[:4] if part[k] >= 0.25 * part[order[0]])
        mag = abs(ev)
        out.append(Mode(ev, mag, (-ev.real / mag) if mag > 0 else None,
                        (-1.0 / ev.real) if ev.real != 0 else None, dom,
                        {names[k]: float(part[k]) for k in order if part[k] > 1e-6}))
    out.sort(key=lambda m: (m.frequency_rad_s, m.eigenvalue.imag))
    return out
