"""The flight envelope of a fixed-wing aircraft, intact or failed, from its compiled model.

Each point is an optimisation over the model's equilibria: the trim
equations of :mod:`afcs.model.trim`, with the airspeed, the flight-path
angle and, in a turn, the turn rate among the unknowns. Every equilibrium
keeps

* the pilot's controls (the vehicle's trim controls: column or stabiliser,
  wheel, pedals, throttles) within their travel, and the throttles of the
  engines at or below a lever;
* the angle of attack below the model's angle of maximum lift at the flap
  setting, less a margin;
* in straight flight, the bank within a limit: 5 deg towards the live
  engines is what the minimum control speed's definition allows
  (CS 25.149(b) and 14 CFR 25.149(b));
* the sideslip within the vehicle's range, and the normal load factor at
  or below 2.5 g (the limit manoeuvring load factor of a transport
  aeroplane, CS 25.337(b) and 14 CFR 25.337(b)).

From these: the largest steady climb gradient against thrust and weight
(book ch. 7 Fig. 5's form), the minimum speed at a thrust (with the limit
that sets it: a control at its stop, or the angle of attack), the largest
steady bank either way at a speed, and the equilibrium that leaves the
lateral controls their largest margin. IPOPT solves each from a warm start;
an equilibrium that does not exist is a point with ``feasible`` False and
the reason, not an exception.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from scipy.optimize import brentq

from ..errors import ParameterError
from ..validation import check_numbers
from ..units import G0
from .trim import Condition, TrimResult, _Problem, check_failures, true_airspeed

#: Feasibility: largest residual of an equilibrium equation the optimum may leave (SI).
EQUATION_TOL = 1e-6


@dataclass
class EnvelopeSettings:
    """Limits of the equilibria the envelope is made of (SI).

    Attributes
    ----------
    bank_limit : float
        Largest bank in straight flight, rad (5 deg: CS/14 CFR 25.149(b)).
    stall_margin : float
        Margin below the angle of maximum lift, rad (2 deg: as the
        fault-tolerant laws' angle-of-attack protection).
    sideslip_limit : float, optional
        Largest sideslip magnitude, rad; the vehicle's range by default.
    load_factor_limit : float
        Largest normal load factor, g (2.5: CS/14 CFR 25.337(b)).
    throttle : str, optional
        The trim control of the throttles (the others follow it); by
        default the vehicle's control whose name has "throttle".
    lateral : tuple of str, optional
        The controls whose margins are reported and, in
        :func:`lateral_margins`, maximised; by default those with
        "aileron" (the wheel) and "rudder" (the pedals).
    redundant : str, optional
        The control (the pedals by default) searched over outside the optimisation: an asymmetric
        aircraft's straight-flight equilibria are a family (pedal against
        wheel, bank and sideslip), and a command beyond its surface's clip
        (a rudder at its blow-down limit) moves nothing, a kink no
        gradient-based solver crosses reliably. Each value of it within its
        effective travel is an inner optimisation over the rest.
    search_points : int
        Values of the redundant control tried across its travel before the
        best bracket is refined by golden section.
    speed_guess : float
        True airspeed the solver starts from when none is given, m/s.
    """

    bank_limit: float = math.radians(5.0)
    stall_margin: float = math.radians(2.0)
    sideslip_limit: float | None = None
    load_factor_limit: float = 2.5
    throttle: str | None = None
    lateral: tuple | None = None
    redundant: str | None = None
    search_points: int = 9
    speed_guess: float = 130.0

    def __post_init__(self):
        check_numbers(self)
        if not 0.0 < self.bank_limit < math.radians(80.0):
            raise ParameterError(f"bank_limit {self.bank_limit} rad must be in (0, 80 deg)")
        if not 0.0 <= self.stall_margin < math.radians(10.0):
            raise ParameterError(f"stall_margin {self.stall_margin} rad must be in [0, 10 deg)")
        if self.sideslip_limit is not None and not 0.0 < self.sideslip_limit < 0.6:
            raise ParameterError(f"sideslip_limit {self.sideslip_limit} rad must be in (0, 0.6)")
        if not 1.0 < self.load_factor_limit <= 10.0:
            raise ParameterError(f"load_factor_limit {self.load_factor_limit} g must be in (1, 10]")
        if not 3 <= self.search_points <= 50:
            raise ParameterError(f"search_points {self.search_points} must be in 3..50")
        if not 10.0 <= self.speed_guess <= 400.0:
            raise ParameterError(f"speed_guess {self.speed_guess} m/s must be in [10, 400]")


@dataclass
class EnvelopePoint:
    """One equilibrium of the envelope (SI), or why there is none.

    Attributes
    ----------
    feasible : bool
    reason : str
        Why it is not feasible ("" when it is).
    airspeed : float
        True airspeed, m/s.
    altitude : float
        m.
    gamma, bank, sideslip, alpha, turn_rate : float
        Flight-path angle, bank, sideslip and angle of attack (rad), turn rate (rad/s).
    inputs : dict
        Control -> value at the equilibrium.
    limits : list of str
        What holds the point where it is: the controls at a stop, the angle
        of attack or the bank at its limit.
    margins : dict
        Per lateral control, its travel left to the nearer end of its
        effective travel (a stop, or where its surface's clip begins), as a
        fraction of half that travel (1 at centre, 0 at the end).
    mass : float
        The aircraft's mass at the point, kg.
    trim : afcs.model.TrimResult, optional
        The equilibrium as a trim of the compiled model, to start a
        simulation from (:meth:`afcs.sim.Simulation.set_trim`).
    """

    feasible: bool
    reason: str = ""
    airspeed: float = math.nan
    altitude: float = math.nan
    gamma: float = math.nan
    bank: float = math.nan
    sideslip: float = math.nan
    alpha: float = math.nan
    turn_rate: float = 0.0
    inputs: dict = field(default_factory=dict)
    limits: list = field(default_factory=list)
    margins: dict = field(default_factory=dict)
    mass: float = math.nan
    trim: object = field(default=None, repr=False)

    @property
    def kcas(self):
        """Calibrated airspeed, kt."""
        return calibrated_airspeed(self.altitude, self.airspeed) if self.feasible else math.nan

    def to_dict(self):
        """JSON-ready, SI, with ``kcas`` and the angles in degrees beside."""
        out = {k: getattr(self, k) for k in ("feasible", "reason", "airspeed", "altitude", "gamma", "bank",
                                             "sideslip", "alpha", "turn_rate", "inputs", "limits", "margins",
                                             "mass")}
        out["kcas"] = self.kcas
        for k in ("gamma", "bank", "sideslip", "alpha"):
            out[f"{k}_deg"] = math.degrees(getattr(self, k))
        return out


def calibrated_airspeed(altitude, tas):
    """Calibrated airspeed (kt) of a true airspeed (m/s) at `altitude` (m): the inverse of
    :func:`afcs.model.trim.true_airspeed`.

    Examples
    --------
    >>> round(calibrated_airspeed(0.0, 51.444), 2)
    100.0
    """
    if not tas > 0:
        return 0.0
    return float(brentq(lambda k: true_airspeed(altitude, kcas=k) - tas, 1e-3, 2000.0, xtol=1e-9))


def max_lift_alpha(model, params=None, flaps=None, airspeed=100.0, altitude=1000.0):
    """Angle of attack of maximum lift of the compiled model at a flap setting, rad.

    Parameters
    ----------
    model : Model
    params : dict, optional
        Parameters (SI); their ``fcs/flap-cmd-deg`` is the flap setting unless `flaps` is given.
    flaps : float, optional
        Flap setting, rad.
    """
    lift = model.lift_coefficient_function()
    p = model.p0(**(params or {}))
    x = np.array(model.x0(h=altitude), dtype=float)
    iu, iw = model.states.index("u"), model.states.index("w")
    if "fcs/flap-pos-deg" in model.states:
        cmd = flaps if flaps is not None else float(p[model.index("p", "fcs/flap-cmd-deg")]) \
            if "fcs/flap-cmd-deg" in model.params else 0.0
        x[model.states.index("fcs/flap-pos-deg")] = cmd
    u = np.array(model.u0(), dtype=float)
    alphas = np.radians(np.arange(-2.0, 30.0, 0.05))
    cl = []
    for a in alphas:
        x[iu], x[iw] = airspeed * math.cos(a), airspeed * math.sin(a)
        cl.append(float(lift(x, u, p)))
    return float(alphas[int(np.argmax(cl))])


class Equilibria:
    """The equilibria of one model at one set of parameters and altitude, as an optimisation problem.

    Parameters
    ----------
    model : Model
        A compiled fixed-wing model with trim controls.
    params : dict
        Mass, failure and flap parameters (SI).
    altitude : float
        m.
    settings : EnvelopeSettings, optional
    turn : bool
        Steady turns (turn rate free) instead of straight flight.

    Notes
    -----
    One IPOPT solver is built per instance. A query (:meth:`solve`) holds
    the redundant control at each value of a search across its effective
    travel and optimises the rest, warm-started from the last feasible point.
    """

    def __init__(self, model, params, altitude, settings=None, turn=False):
        self.model, self.altitude, self.turn = model, float(altitude), bool(turn)
        self.s = with_controls(model, settings or EnvelopeSettings())
        check_failures(model, params)
        self.params = dict(params)
        V, gam = ca.SX.sym("V"), ca.SX.sym("gamma")
        om = ca.SX.sym("omega") if turn else None
        cond = Condition(airspeed=V, altitude=self.altitude, gamma=gam, turn_rate=om, free_sideslip=True,
                         params=self.params)
        syms = [V, gam] + ([om] if turn else [])
        prob = _Problem(model, cond, speed_ref=self.s.speed_guess, square=False, coordinated=False, symbols=syms)
        self.prob = prob
        missing = [c for c in {self.s.throttle, self.s.redundant, *self.s.lateral} if c not in prob.free_inputs]
        if missing:
            raise ParameterError(f"{model.vehicle}: {', '.join(sorted(missing))} not among its trim controls "
                                 f"({', '.join(prob.free_inputs)})")
        off = prob.z.numel() - len(prob.free_inputs) - int(prob.turn_unknown)
        self._iu = {n: off + k for k, n in enumerate(prob.free_inputs)}
        self._bounds = dict(zip(prob.free_inputs, prob.u_bounds))
        self.w = ca.vertcat(prob.z, *syms)
        self.n_z = prob.z.numel()
        out = model.output_function(["alpha", "beta"])(prob.x_of_z, prob.u_of_z, prob.p_of_z)
        self._ab = ca.Function("ab", [self.w], [out[0], out[1]])
        F, M = model.forces_moments(prob.x_of_z, prob.u_of_z, prob.p_of_z)[0:2]
        self._fm = ca.Function("fm", [self.w], [ca.vertcat(F, M)])
        self._mass = ca.Function("mass", [self.w], [model.output_function(["inertia/weight-lbs"])(
            prob.x_of_z, prob.u_of_z, prob.p_of_z) / G0])      # the weight output is in N (SI)
        cw = ca.SX.sym("c", 3)     # objective weights on V/100, gamma, bank
        f = cw[0] * V / 100.0 + cw[1] * gam + cw[2] * prob.x_of_z[6]
        self.n_eq = prob.g.numel()
        nz = -model.specific_force_function()(prob.x_of_z, prob.u_of_z, prob.p_of_z)[2] / G0
        g = ca.vertcat(prob.g, out[0], out[1], nz)
        self._g = ca.Function("g", [self.w], [g])
        self.solver = ca.nlpsol("envelope", "ipopt", {"x": self.w, "f": f, "g": g, "p": cw}, {
            "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_iter": 300,
            "ipopt.tol": 1e-9, "ipopt.constr_viol_tol": 1e-9, "show_eval_warnings": False})
        self.alpha_max = max_lift_alpha(model, self.params) - self.s.stall_margin
        self.alpha_min = prob.vehicle.envelope.alpha[0]
        self.beta_max = self.s.sideslip_limit if self.s.sideslip_limit is not None else max(
            abs(b) for b in prob.vehicle.envelope.beta)
        self._last = None
        self._lever = None

    def _x0(self, speed):
        z = self.prob.guess()
        a0 = 0.08
        z[0], z[2] = speed * math.cos(a0), speed * math.sin(a0)
        z[4] = a0
        return np.concatenate([z, [speed, 0.0] + ([0.0] if self.turn else [])])

    def effective_travel(self, name, w):
        """The part of a control's travel that moves the forces and moments at the point `w`.

        A command beyond its surface's clip (a rudder at its blow-down
        limit) changes nothing; the effective travel ends there.

        Returns
        -------
        (float, float)
        """
        lo, hi = self._bounds[name]
        k = self._iu[name]
        vals = np.linspace(lo, hi, 401)
        ws = np.repeat(np.asarray(w, dtype=float)[:, None], len(vals), axis=1)
        ws[k] = vals
        fm = np.array(self._fm.map(len(vals))(ws), dtype=float)
        moves = np.abs(np.diff(fm, axis=1)).max(axis=0) > 1e-9 * (1.0 + np.abs(fm).max())
        if not moves.any():
            return lo, hi            # it moves nothing anywhere (a lost surface): no clip to find
        i = np.flatnonzero(moves)
        return float(vals[i[0]]), float(vals[i[-1] + 1])

    def _inner(self, weights, lbx, ubx, lbg, ubg, v0):
        starts = ([self._last] if self._last is not None else []) + [self._x0(v0)]
        why = ""
        for x0 in starts:
            sol = self.solver(x0=np.clip(x0, lbx, ubx), lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg,
                              p=np.asarray(weights, dtype=float))
            w = np.array(sol["x"], dtype=float).reshape(-1)
            ok, reason = self._check(w, lbg, ubg, lbx, ubx)
            if ok:
                self._last = w
                return w, float(sol["f"])
            why = why or reason
        return None, why

    def solve(self, weights, speed=None, speed_range=None, gamma=None, gamma_range=(-0.35, 0.35),
              lever=None, lever_max=None, bank=None, bank_range=None, turn_rate=None, objective=None):
        """One optimum: minimise ``weights . (V/100, gamma, bank)`` over the equilibria.

        The redundant control (:class:`EnvelopeSettings`) is searched over its
        effective travel outside the optimisation; `objective`, a function
        of an :class:`EnvelopePoint` to minimise, ranks its values (by
        default the same weighted sum).

        Parameters
        ----------
        weights : sequence of 3 float
        speed, gamma, lever, bank, turn_rate : float, optional
            Held at these values (m/s, rad, throttle, rad, rad/s).
        speed_range, gamma_range : (float, float)
            Otherwise within these (the speeds by default the vehicle's
            airspeed range); an optimum on one of them is reported in
            ``limits`` as "at the search bound", not as the aircraft's limit.
        lever_max : float, optional
            Throttle at or below this (when `lever` is not given).
        bank_range : (float, float), optional
            Otherwise within this; in straight flight +- the settings' limit by default.
        objective : callable, optional

        Returns
        -------
        EnvelopePoint
        """
        prob = self.prob
        if speed_range is None:
            lo_v, hi_v = prob.vehicle.envelope.airspeed
            speed_range = (max(lo_v, 1.0), hi_v)
        lbx = np.concatenate([prob.lbz, [speed_range[0], gamma_range[0]] + ([-1.0] if self.turn else [])])
        ubx = np.concatenate([prob.ubz, [speed_range[1], gamma_range[1]] + ([1.0] if self.turn else [])])
        n = self.n_z
        if speed is not None:
            lbx[n] = ubx[n] = speed
        if gamma is not None:
            lbx[n + 1] = ubx[n + 1] = gamma
        if turn_rate is not None and self.turn:
            lbx[n + 2] = ubx[n + 2] = turn_rate
        it = self._iu[self.s.throttle]
        self._lever = lever if lever is not None else lever_max
        if lever is not None:
            lbx[it] = ubx[it] = lever
        elif lever_max is not None:
            ubx[it] = min(ubx[it], lever_max)
        if bank is not None:
            lbx[3] = ubx[3] = bank
        else:
            lo, hi = bank_range if bank_range is not None else (
                (-1.3, 1.3) if self.turn else (-self.s.bank_limit, self.s.bank_limit))
            lbx[3], ubx[3] = max(lbx[3], lo), min(ubx[3], hi)
        lbg = np.concatenate([np.zeros(self.n_eq), [self.alpha_min, -self.beta_max, -np.inf]])
        ubg = np.concatenate([np.zeros(self.n_eq), [self.alpha_max, self.beta_max, self.s.load_factor_limit]])
        v0 = speed if speed is not None else 0.5 * (lbx[n] + ubx[n])
        weights = np.asarray(weights, dtype=float)
        kr = self._iu[self.s.redundant]
        x_ref = np.clip(self._last if self._last is not None else self._x0(v0), lbx, ubx)
        travel = self.effective_travel(self.s.redundant, x_ref)
        cache = {}

        def value(r):
            r = float(np.clip(r, *travel))
            if r not in cache:
                lb, ub = lbx.copy(), ubx.copy()
                lb[kr] = ub[kr] = r
                w, f = self._inner(weights, lb, ub, lbg, ubg, v0)
                if w is None:
                    cache[r] = (math.inf, None, f)
                else:
                    cache[r] = (objective(self._point(w, full=False)) if objective is not None else f, w, "")
            return cache[r][0]

        grid = np.linspace(travel[0], travel[1], self.s.search_points)
        vals = [value(r) for r in grid]
        k = int(np.argmin(vals))
        if math.isinf(vals[k]):
            reasons = [c[2] for c in cache.values() if c[2]]
            return EnvelopePoint(False, reasons[0] if reasons else "no equilibrium", altitude=self.altitude)
        # golden section on the bracket about the best grid value
        a, b = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
        gr = (math.sqrt(5.0) - 1.0) / 2.0
        c, d = b - gr * (b - a), a + gr * (b - a)
        while b - a > 1e-3 * (travel[1] - travel[0]):
            if value(c) < value(d):
                b, d = d, c
                c = b - gr * (b - a)
            else:
                a, c = c, d
                d = a + gr * (b - a)
        best = min(cache.values(), key=lambda t: t[0])
        pt = self._point(best[1])
        w = best[1]
        for k, name, unit, scale in ((n, "airspeed", "m/s", 1.0), (n + 1, "flight-path angle", "deg", 180 / math.pi),
                                     (3, "bank", "deg", 180 / math.pi)):
            if lbx[k] < ubx[k] and (abs(w[k] - lbx[k]) < 1e-6 or abs(w[k] - ubx[k]) < 1e-6):
                pt.limits.append(f"{name} at the search bound {w[k] * scale:.3g} {unit}")
        return pt

    def _check(self, w, lbg, ubg, lbx, ubx):
        g = np.array(self._g(w), dtype=float).reshape(-1)
        if not np.all(np.isfinite(g)):
            return False, "no equilibrium (the solver diverged)"
        eq = np.abs(g[:self.n_eq])
        if eq.max() > EQUATION_TOL:
            k = int(np.argmax(eq))
            return False, f"no equilibrium within the limits: {self.prob.names[k]} residual {eq[k]:.3g}"
        tol = 1e-6
        if np.any(g[self.n_eq:] < lbg[self.n_eq:] - tol) or np.any(g[self.n_eq:] > ubg[self.n_eq:] + tol):
            return False, "no equilibrium within the angle-of-attack, sideslip or load-factor limits"
        if np.any(w < lbx - tol) or np.any(w > ubx + tol):
            return False, "no equilibrium within the bounds"
        return True, ""

    def _point(self, w, full=True):
        """The point at `w`; with `full` False only what ranks it (the lateral margins), not its limits."""
        prob = self.prob
        n = self.n_z
        syms = [w[n], w[n + 1]] + ([w[n + 2]] if self.turn else [])
        x, u = (np.array(a, dtype=float).reshape(-1) for a in prob.xfun(w[:n], *syms))
        alpha, beta = (float(v) for v in np.array(self._ab(w), dtype=float).ravel())
        inputs = dict(zip(self.model.inputs, map(float, u)))
        limits, margins = [], {}
        for name, (lo, hi) in self._bounds.items():
            if not full and name not in self.s.lateral:
                continue
            v = inputs[name]
            tol = 1e-4 * (hi - lo) if np.isfinite(hi - lo) else 1e-6
            elo, ehi = self.effective_travel(name, w) if np.isfinite(hi - lo) else (lo, hi)
            if v <= elo + tol or v >= ehi - tol:
                stop = lo if v <= elo + tol else hi
                limits.append(f"{name} at its stop {stop:g}" if abs(v - stop) < tol else
                              f"{name} at the end of its effective travel {elo if v <= elo + tol else ehi:.3g}")
            elif name == self.s.throttle and self._lever is not None and abs(v - self._lever) < tol:
                limits.append(f"{name} at the lever {v:.3f}")
            if name in self.s.lateral:
                margins[name] = float(max(0.0, min(v - elo, ehi - v)) / (0.5 * (ehi - elo))) if ehi > elo else 0.0
        mass = float(self._mass(w))
        trim = None
        if full:
            p = np.array(prob.pfun(w[:n], *syms), dtype=float).reshape(-1)
            res = np.array(prob.gfun(w[:n], *syms), dtype=float).reshape(-1)
            cond = Condition(airspeed=float(w[n]), altitude=self.altitude, gamma=float(w[n + 1]),
                             turn_rate=float(w[n + 2]) if self.turn else None, free_sideslip=not self.turn,
                             params=self.params)
            trim = TrimResult(self.model, cond, x, u, p, dict(zip(prob.names, map(float, res))), True,
                              "ipopt (envelope)", 0, 0.0)
        if alpha > self.alpha_max - 1e-5:
            limits.append(f"angle of attack at {math.degrees(self.alpha_max):.1f} deg "
                          f"(maximum lift less {math.degrees(self.s.stall_margin):g} deg)")
        if not self.turn and abs(abs(x[6]) - self.s.bank_limit) < 1e-5:
            limits.append(f"bank at {math.degrees(self.s.bank_limit):g} deg")
        if abs(abs(beta) - self.beta_max) < 1e-5:
            limits.append(f"sideslip at {math.degrees(self.beta_max):g} deg")
        nz = float(np.array(self._g(w), dtype=float).reshape(-1)[-1])
        if nz > self.s.load_factor_limit - 1e-5:
            limits.append(f"load factor at {self.s.load_factor_limit:g} g")
        return EnvelopePoint(True, "", float(w[n]), self.altitude, float(w[n + 1]), float(x[6]), beta, alpha,
                             float(w[n + 2]) if self.turn else 0.0, inputs, limits, margins, mass, trim)


def with_controls(model, settings):
    """`settings` with the throttle, lateral and redundant controls filled in from the vehicle's trim
    controls, after checking that the model is a winged aircraft an envelope can be found for.

    Raises
    ------
    afcs.ParameterError
        For a model without a wing in wind axes (a rotorcraft) or without a
        throttle, wheel and pedals among its trim controls.
    """
    from dataclasses import replace

    from ..vehicles import get_vehicle

    c = model._c
    if getattr(c, "aero_system", None) != "wind" or c.metrics.get("wingarea", 0.0) <= 0:
        raise ParameterError(f"{model.vehicle} has no wing with lift and drag: the envelope is for "
                             "fixed-wing aircraft")
    controls = [ct.prop for ct in get_vehicle(model.vehicle).controls]

    def find(word):
        hits = [n for n in controls if word in n]
        if not hits:
            raise ParameterError(f"{model.vehicle} has no {word} among its trim controls ({', '.join(controls)})")
        return hits[0]

    lateral = settings.lateral or (find("aileron"), find("rudder"))
    return replace(settings, throttle=settings.throttle or find("throttle"), lateral=tuple(lateral),
                   redundant=settings.redundant or lateral[-1])


def max_climb(model, params, altitude, kcas, lever=1.0, settings=None, _eq=None):
    """Largest steady straight climb gradient at a speed with the throttles at most `lever`.

    Parameters
    ----------
    model : Model
    params : dict
        Mass, failures, flaps (SI).
    altitude : float
        m.
    kcas : float
        Calibrated airspeed, kt.
    lever : float
        Throttle limit (1: TOGA).

    Returns
    -------
    EnvelopePoint
        Its ``gamma`` is the gradient (rad); not feasible when no straight
        flight at that speed holds within the limits at all.
    """
    eq = _eq or Equilibria(model, params, altitude, settings)
    return eq.solve((0.0, -1.0, 0.0), speed=true_airspeed(altitude, kcas=kcas), lever_max=lever)


def min_speed(model, params, altitude, lever=1.0, gamma=None, settings=None, _eq=None):
    """Lowest speed of steady straight flight, with its limiting factor.

    With `gamma` None the flight-path angle is free and the throttles are
    held at `lever` (1: TOGA on the live engines, the largest asymmetry):
    the minimum control speed of the failed aircraft in the sense of
    CS/14 CFR 25.149, or the stall limit where that comes first (``limits``
    says which). With `gamma` given (0: level flight) the throttles are
    free up to `lever`.

    Returns
    -------
    EnvelopePoint
    """
    eq = _eq or Equilibria(model, params, altitude, settings)
    if gamma is None:
        return eq.solve((1.0, 0.0, 0.0), lever=lever)
    return eq.solve((1.0, 0.0, 0.0), gamma=gamma, lever_max=lever)


def max_bank(model, params, altitude, kcas, side, lever=1.0, gamma=0.0, settings=None, _eq=None):
    """Largest steady bank of a turn to one `side` (+1 right, -1 left) at a speed.

    The turn need not be coordinated (the sideslip is within its limit),
    the throttles at most `lever`, the flight-path angle `gamma` (0: a level
    turn).

    Returns
    -------
    EnvelopePoint
        Its ``bank`` (rad, signed) and ``turn_rate``.
    """
    if side not in (1, -1):
        raise ParameterError(f"side {side!r}: +1 (right) or -1 (left)")
    eq = _eq or Equilibria(model, params, altitude, settings, turn=True)
    rng = (0.0, 1.3) if side > 0 else (-1.3, 0.0)
    return eq.solve((0.0, 0.0, -float(side)), speed=true_airspeed(altitude, kcas=kcas), gamma=gamma,
                    lever_max=lever, bank_range=rng)


def lateral_margins(model, params, altitude, kcas, gamma=0.0, lever=1.0, settings=None, _eq=None):
    """The straight-flight equilibrium that leaves the lateral controls their largest common margin.

    Of the equilibria at this speed and flight-path angle (an asymmetric
    aircraft has a family of them, rudder against bank and sideslip), the one
    whose wheel and pedals are furthest from their stops, the smaller of the
    two margins maximised: what a pilot keeps to counter a gust or a thrust
    change.

    Returns
    -------
    EnvelopePoint
        ``margins`` per lateral control, ``inputs`` with the throttle needed.
    """
    eq = _eq or Equilibria(model, params, altitude, settings)
    return eq.solve((0.0, 0.0, 0.0), speed=true_airspeed(altitude, kcas=kcas), gamma=gamma, lever_max=lever,
                    objective=lambda pt: -min(pt.margins.values()))


@dataclass
class FlightEnvelope:
    """The envelope of an aircraft in one or more loadings (:func:`flight_envelope`).

    Attributes
    ----------
    vehicle : str
    altitude : float
        m.
    kcas : float
        Speed of the climbs and turns, kt.
    levers : tuple of float
        Throttle limits of the climb curves.
    cases : dict
        Label -> ``{"climb": [EnvelopePoint per lever], "min_control_speed": EnvelopePoint,
        "min_level_speed": EnvelopePoint, "bank_right": EnvelopePoint, "bank_left": EnvelopePoint}``.
    """

    vehicle: str
    altitude: float
    kcas: float
    levers: tuple
    cases: dict

    def to_dict(self):
        """JSON-ready: every point with its units (SI, kt, deg beside)."""
        def pts(v):
            return [p.to_dict() for p in v] if isinstance(v, list) else v.to_dict()
        return {"vehicle": self.vehicle, "altitude_m": self.altitude, "kcas": self.kcas,
                "levers": list(self.levers),
                "cases": {k: {q: pts(v) for q, v in c.items()} for k, c in self.cases.items()}}

    def summary(self, label):
        """One case in numbers an engineer reads: speeds in kt, angles in deg, NaN where infeasible."""
        c = self.cases[label]
        top = c["climb"][-1]
        return {"mass_kg": top.mass if top.feasible else c["min_control_speed"].mass,
                "min_control_speed_kcas": c["min_control_speed"].kcas,
                "min_level_speed_kcas": c["min_level_speed"].kcas,
                "max_climb_deg": math.degrees(top.gamma), "max_bank_right_deg": math.degrees(c["bank_right"].bank),
                "max_bank_left_deg": math.degrees(c["bank_left"].bank)}


def flight_envelope(model, cases, altitude, kcas, levers=(0.85, 0.9, 0.95, 1.0), settings=None, progress=None):
    """The envelope of `model` in each loading of `cases`.

    Per case: the largest straight climb gradient at `kcas` for each
    throttle limit in `levers` (book ch. 7 Fig. 5's form), the minimum
    control speed (throttles at the last lever, flight-path angle free),
    the minimum speed of level flight, and the largest bank of a level turn
    at `kcas` to either side.

    Parameters
    ----------
    model : Model
    cases : dict
        Label -> parameters (mass, failures, flaps; SI).
    altitude : float
        m.
    kcas : float
        kt.
    levers : sequence of float
        Increasing throttle limits, the last the largest (1: TOGA).
    settings : EnvelopeSettings, optional
    progress : callable, optional
        Called with a line of text as each case is done.

    Returns
    -------
    FlightEnvelope
    """
    levers = tuple(float(v) for v in levers)
    if not levers or any(not 0.0 < v <= 1.0 for v in levers) or list(levers) != sorted(levers):
        raise ParameterError(f"levers {levers}: increasing values in (0, 1]")
    if not 0.0 < kcas < 1000.0:
        raise ParameterError(f"kcas {kcas} must be in (0, 1000) kt")
    out = {}
    for label, params in cases.items():
        straight = Equilibria(model, params, altitude, settings)
        climb = [max_climb(model, params, altitude, kcas, lv, _eq=straight) for lv in levers]
        vmc = min_speed(model, params, altitude, levers[-1], _eq=straight)
        vlevel = min_speed(model, params, altitude, levers[-1], gamma=0.0, _eq=straight)
        turns = Equilibria(model, params, altitude, settings, turn=True)
        right = max_bank(model, params, altitude, kcas, +1, levers[-1], _eq=turns)
        left = max_bank(model, params, altitude, kcas, -1, levers[-1], _eq=turns)
        out[label] = {"climb": climb, "min_control_speed": vmc, "min_level_speed": vlevel,
                      "bank_right": right, "bank_left": left}
        if progress is not None:
            progress(f"{label}: done")
    return FlightEnvelope(model.vehicle, float(altitude), float(kcas), levers, out)


__all__ = ["EnvelopePoint", "EnvelopeSettings", "Equilibria", "FlightEnvelope", "calibrated_airspeed",
           "flight_envelope", "with_controls", "lateral_margins",
           "max_bank", "max_climb", "max_lift_alpha", "min_speed"]
