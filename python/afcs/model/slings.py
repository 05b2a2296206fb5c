"""Slings between two bodies: massless linear springs with damping (book ch. 6, eqs 26-28).

One CasADi Function computes every sling's tension and force from the two
bodies' states; the lock-step run (:mod:`afcs.sim.coupled`) evaluates it
numerically each step and a coupled trim can use it symbolically, so the sling
physics is written once.

Geometry and data: book ch. 6, Appendix B (hooks fs, hs; stiffness k =
7.25e5 N/m; damping 10 kg/s; normal slings 4 m, redundant 5.2 m) and Fig. A6-A7
(V pairs from the front and rear hooks to the container's top corners).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from .planet import body_to_ned

# the slings' data live with the vehicles (light: what a listing reads, no CasADi)
from ..vehicles.slings import (BOL_FACTOR, BREAKING_TENSION, C_DAMP, DESIGN_LOAD, H_L, HOOKS, K_REDUNDANT,  # noqa: F401
                               K_SLING, L_L, L_NORMAL, L_REDUNDANT, LOAD_POINTS, W_L)


@dataclass(frozen=True)
class Sling:
    """One sling: a hook on the first body, a point on the second, its unstretched length.

    Parameters
    ----------
    name : str
    hook, point : str
        External-force names on the helicopter and on the load.
    length : float
        Length at zero tension, m.
    stiffness : float
        N/m.
    damping : float
        N s/m, along the sling, while it is taut.
    """

    name: str
    hook: str
    point: str
    length: float
    stiffness: float = K_SLING
    damping: float = C_DAMP


def suspension(points=2, rigging="level"):
    """The slings of a two-point (front and rear V pairs) or three-point suspension.

    Parameters
    ----------
    points : {2, 3}
        Three adds the redundant HUSLE: a V pair of 5.2 m from the centre hook
        to the middles of the container's long top edges, slack until a
        normal sling or hook fails.
    rigging : {"level", "nose-down"}
        Nose-down rigging lengthens the front pair so the container hangs
        about 5 deg nose down (our choice of 4.57 m: the chapter gives no number).

    Returns
    -------
    tuple of Sling
    """
    if points not in (2, 3):
        raise ValueError(f"a suspension has 2 or 3 points, not {points!r}")
    if rigging not in ("level", "nose-down"):
        raise ValueError(f"rigging is 'level' or 'nose-down', not {rigging!r}")
    front = L_NORMAL if rigging == "level" else 4.57
    out = [Sling("front-left", "hook1", "sling-front-left", front),
           Sling("front-right", "hook1", "sling-front-right", front),
           Sling("rear-left", "hook2", "sling-rear-left", L_NORMAL),
           Sling("rear-right", "hook2", "sling-rear-right", L_NORMAL)]
    if points == 3:
        out += [Sling("redundant-left", "hook3", "sling-middle-left", L_REDUNDANT, K_REDUNDANT),
                Sling("redundant-right", "hook3", "sling-middle-right", L_REDUNDANT, K_REDUNDANT)]
    return tuple(out)


def _dcm(e):
    """Body-to-NED rotation from Euler angles (phi, theta, psi)."""
    return body_to_ned(e[0], e[1], e[2])


def sling_function(slings):
    """CasADi Function of the sling forces.

    Inputs (SI, NED and body axes): ``ph, eh, vh, wh`` (helicopter CG position
    in a local NED frame, Euler angles, body velocity, body rates), ``pl, el,
    vl, wl`` (the load's), ``active`` (1 per sling: 0 once released or
    broken). Outputs: ``tension`` (N per sling), ``force`` (3 x n: the force
    each sling puts on the helicopter, NED, N; the load feels the opposite),
    ``length`` (m per sling).
    """
    sym = {n: ca.SX.sym(n, 3) for n in ("ph", "eh", "vh", "wh", "pl", "el", "vl", "wl")}
    active = ca.SX.sym("active", len(slings))
    rh, rl = _dcm(sym["eh"]), _dcm(sym["el"])
    tension, force, length = [], [], []
    for k, s in enumerate(slings):
        a = ca.DM(HOOKS[s.hook])
        b = ca.DM(LOAD_POINTS[s.point])
        pa = sym["ph"] + ca.mtimes(rh, a)
        pb = sym["pl"] + ca.mtimes(rl, b)
        va = ca.mtimes(rh, sym["vh"] + ca.cross(sym["wh"], a))
        vb = ca.mtimes(rl, sym["vl"] + ca.cross(sym["wl"], b))
        d = pb - pa
        ln = ca.sqrt(ca.dot(d, d))
        e = d / ln
        rate = ca.dot(e, vb - va)
        pull = s.stiffness * (ln - s.length) + s.damping * rate
        t = active[k] * ca.if_else(ln > s.length, ca.fmax(pull, 0.0), 0.0)
        tension.append(t)
        force.append(t * e)
        length.append(ln)
    ins = [sym[n] for n in ("ph", "eh", "vh", "wh", "pl", "el", "vl", "wl")] + [active]
    return ca.Function("slings", ins, [ca.vertcat(*tension), ca.horzcat(*force), ca.vertcat(*length)],
                       ["ph", "eh", "vh", "wh", "pl", "el", "vl", "wl", "active"], ["tension", "force", "length"])


def flat_sling_function(fn):
    """`fn` (:func:`sling_function`) on one vector in and one out, for a numerical call at every step.

    In: the eight 3-vectors ``ph, eh, vh, wh, pl, el, vl, wl`` then ``active``, end to end. Out:
    ``tension`` (n), ``force`` by columns (3 n: sling k's force at ``3 k .. 3 k + 2``), ``length`` (n).
    The same expressions (`fn` called on slices of the input), so the same numbers; a call from
    Python costs a sixth of `fn`'s nine inputs and three outputs (33 against 197 us), which is most
    of what a lock-step run spends on the slings.
    """
    n = fn.size1_in(8)
    x = ca.SX.sym("x", 24 + n)
    tension, force, length = fn(*[x[3 * i:3 * i + 3] for i in range(8)], x[24:])
    return ca.Function("slings_flat", [x], [ca.vertcat(tension, ca.vec(force), length)], ["x"], ["out"])




#: Force (N) below which a sling force's magnitude and direction are smoothed in trim.
_EPS = 1e-3


class SlungLoad:
    """A load hanging from the vehicle on slings, for :func:`afcs.model.trim` (straight flight or hover).

    Adds six unknowns (the load's CG from the vehicle's, NED, m, and its
    Euler angles) and six equations (its force and moment balances, with its
    own compiled model: weight, aerodynamics and the sling forces), and sets
    the vehicle's hook forces (``external_reactions/<hook>/magnitude`` and
    direction, local frame) from the slings. The load moves with the
    vehicle's velocity and does not rotate.

    Parameters
    ----------
    slings : sequence of Sling
    load_model : afcs.model.Model
        The load's compiled model (``load("Container")``).
    params : dict, optional
        The load's parameters (SI), e.g. ``{"inertia/container-kg": 6000.0}``.
    """

    n = 6

    def __init__(self, slings, load_model, params=None):
        self.slings = tuple(slings)
        self.load = load_model
        self.params = dict(params or {})
        self.fn = sling_function(self.slings)

    def bounds(self):
        return [-20.0, -20.0, 0.5, -1.2, -1.2, -10.0], [20.0, 20.0, 20.0, 1.2, 1.2, 10.0]

    def guess(self, prob):
        # just below the static hang, so that the slings start taut (a slack sling has no
        # force direction for the hook)
        drop = 1.3 + 0.93 * max(s.length for s in self.slings) + H_L / 2
        return [0.0, 0.0, drop, 0.0, 0.0, prob.cond.heading]

    def _geometry(self, x, zc):
        eh, vh, wh = x[6:9], x[3:6], x[9:12]
        el = zc[3:6]
        v_ned = ca.mtimes(_dcm(eh), vh)
        vl = ca.mtimes(_dcm(el).T, v_ned)
        return eh, vh, wh, zc[0:3], el, vl

    def build(self, prob, x, u, zc):
        from ..earth import radii_of_curvature
        from ..units import LBF

        vehicle = prob.model
        eh, vh, wh, pl, el, vl = self._geometry(x, zc)
        zero = ca.DM.zeros(3, 1)
        t, f, _ = self.fn(zero, eh, vh, wh, pl, el, vl, zero, ca.DM.ones(len(self.slings)))
        p = ca.SX(ca.DM(prob.p))
        per_hook, per_point = {}, {}
        for k, s in enumerate(self.slings):
            per_hook[s.hook] = per_hook.get(s.hook, 0) + f[:, k]
            per_point[s.point] = per_point.get(s.point, 0) - f[:, k]
        def put(model, vec_p, name, vec):
            # magnitude and direction of a force that may vanish (a slack sling):
            # smoothed by EPS newtons so that the Jacobian stays finite
            base = f"external_reactions/{name}"
            vec_p[model.index("p", f"{base}/magnitude")] = (ca.sqrt(ca.dot(vec, vec) + _EPS ** 2) - _EPS) / LBF
            d = vec + ca.DM([0.0, 0.0, _EPS])
            d = d / ca.norm_2(d)          # JSBSim uses a written direction as it is: a unit vector
            for j, a in enumerate("xyz"):
                vec_p[model.index("p", f"{base}/{a}")] = d[j]

        for hook, vec in per_hook.items():
            put(vehicle, p, hook, vec)
        lm = self.load
        pl_vec = ca.SX(ca.DM(lm.p0(**self.params)))
        for point, vec in per_point.items():
            put(lm, pl_vec, point, vec)
        lat, h = float(ca.evalf(x[0])), float(ca.evalf(x[2]))
        r_m, r_n = radii_of_curvature(lat)
        xl = [x[0] + pl[0] / (r_m + h), x[1] + pl[1] / ((r_n + h) * math.cos(lat)), x[2] - pl[2],
              vl[0], vl[1], vl[2], el[0], el[1], el[2], 0.0, 0.0, 0.0]
        xl += [0.0] * (len(lm.states) - len(xl))
        acc = lm.f(ca.vertcat(*xl), ca.DM.zeros(len(lm.inputs), 1), pl_vec)
        eqs = [acc[3], acc[4], acc[5], acc[9], acc[10], acc[11]]
        names = [f"load: {a} balance" for a in ("u-dot (axial force", "v-dot (side force", "w-dot (normal force",
                                                "p-dot (rolling moment", "q-dot (pitching moment",
                                                "r-dot (yawing moment")]
        names = [n + ")" for n in names]
        self._tension = ca.Function("tension", [prob.z], [t])
        return p, eqs, names

    def result(self, prob, z):
        """The load's solved state: NED offset, Euler angles, body velocity, sling tensions."""
        zc = np.array(z[-self.n:], dtype=float)
        x = np.array(prob.xfun(z)[0], dtype=float).reshape(-1)
        el = zc[3:6]
        v_ned = np.array(ca.mtimes(_dcm(ca.DM(x[6:9])), ca.DM(x[3:6])), dtype=float).reshape(-1)
        vl = np.array(ca.mtimes(_dcm(ca.DM(el)).T, ca.DM(v_ned)), dtype=float).reshape(-1)
        tension = np.array(self._tension(z), dtype=float).reshape(-1)
        return {"load_offset_ned": zc[0:3].tolist(), "load_euler": el.tolist(), "load_body_velocity": vl.tolist(),
                "tension": dict(zip((s.name for s in self.slings), tension.tolist())),
                "load_params": dict(self.params)}


__all__ = ["BREAKING_TENSION", "HOOKS", "LOAD_POINTS", "Sling", "SlungLoad", "sling_function", "suspension"]
