"""The safe envelope of the identified aircraft: RECOVER's identification phase, its second result.

After the failure the online identification (:mod:`afcs.fdd.aero_id`) holds
the six body-axis coefficients linear in the regressors (angles, rates,
every surface, every engine's thrust). This module finds the equilibria of
that model as :mod:`afcs.model.envelope` finds those of the compiled one:
steady straight flight and steady turns of a rigid body,

    m (omega x v) = qbar S C_F + m g,      omega x (J omega) = qbar S diag(b, c, b) C_M,

over the angle of attack and sideslip, the attitude, the turn rate, each
surface that still moves (within its travel; the others held where they
are) and each live engine's thrust (between flight idle and the lever's
share of its maximum at that speed). The limits are those of the compiled
model's envelope: the angle of attack at most the laws' protection, the
sideslip, the bank in straight flight (5 deg, CS 25.149) and the normal load
factor (2.5 g, CS 25.337). The model is what the identification knows: its
mass and inertia are the on-board ones, and it is linear, valid near the
angles of attack it was identified at.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..errors import ParameterError
from ..units import FT, G0
from ..validation import check_numbers

#: Density of 1 slug/ft^3 in kg/m^3.
_SLUG_FT3 = 14.593902937206364 / FT ** 3


@dataclass
class IdentifiedAircraft:
    """The identified model and what the laws know of the effectors (SI).

    Attributes
    ----------
    theta : numpy.ndarray
        Regression parameters, (6 + surfaces + engines) x 6
        (:class:`afcs.fdd.aero_id.AeroModelIdentification` order).
    geometry : afcs.fdd.aero_id.AircraftGeometry
    lower, upper : sequence of float
        Each surface's travel, rad.
    position : sequence of float
        Each surface's present position, rad: where one that no longer
        moves stays.
    moving : sequence of bool
        Per surface, whether it still moves (powered, not stuck).
    max_thrust : callable
        ``max_thrust(h, vt) -> N``: one engine at full lever.
    idle : float
        Flight idle as a fraction of the maximum.
    engine_out : sequence of bool
        Per engine, True for one that gives nothing (separated, shut down).
    """

    theta: np.ndarray
    geometry: object
    lower: tuple
    upper: tuple
    position: tuple
    moving: tuple
    max_thrust: object
    idle: float
    engine_out: tuple

    def __post_init__(self):
        self.theta = np.asarray(self.theta, dtype=float)
        ns, ne = len(self.lower), len(self.engine_out)
        if not (len(self.upper) == len(self.position) == len(self.moving) == ns):
            raise ParameterError("lower, upper, position and moving need one value per surface")
        if self.theta.shape != (6 + ns + ne, 6) or not np.all(np.isfinite(self.theta)):
            raise ParameterError(f"theta must be a finite {6 + ns + ne} x 6 array")
        if not 0.0 <= self.idle < 1.0:
            raise ParameterError(f"idle {self.idle} must be in [0, 1)")


@dataclass
class IdentifiedEnvelope:
    """Limits of the identified aircraft at one altitude, and the equilibria behind them (SI).

    Attributes
    ----------
    min_speed : float
        Lowest calibrated airspeed of steady straight flight at full lever
        (any flight-path angle), m/s; NaN if none.
    max_climb : float
        Largest straight climb gradient at the reference speed at full lever, rad.
    bank_right, bank_left : float
        Largest steady bank of a turn at the reference speed (level, or the
        flight-path angle given), rad (left negative); NaN if none.
    points : dict
        Name -> the equilibrium's values (or its reason for none).
    """

    min_speed: float = math.nan
    max_climb: float = math.nan
    bank_right: float = math.nan
    bank_left: float = math.nan
    points: dict = field(default_factory=dict)

    def to_dict(self):
        return {"min_speed_mps": self.min_speed, "max_climb_rad": self.max_climb, "bank_right_rad": self.bank_right,
                "bank_left_rad": self.bank_left, "points": self.points}


@dataclass
class IdentifiedEnvelopeSettings:
    """Limits of the equilibria (as :class:`afcs.model.envelope.EnvelopeSettings`), SI."""

    bank_limit: float = math.radians(5.0)
    sideslip_limit: float = 0.2
    load_factor_limit: float = 2.5

    def __post_init__(self):
        check_numbers(self)


def _density(h):
    from ..model import planet

    return float(ca.evalf(planet.atmosphere(ca.SX(h / FT))[2])) * _SLUG_FT3


class IdentifiedEquilibria:
    """The equilibria of an :class:`IdentifiedAircraft` at one altitude (one IPOPT solver).

    Parameters
    ----------
    aircraft : IdentifiedAircraft
    altitude : float
        m.
    alpha_max : float
        Largest angle of attack, rad (the laws' protection at the flap setting).
    settings : IdentifiedEnvelopeSettings, optional
    turn : bool
        Steady turns instead of straight flight.
    """

    def __init__(self, aircraft, altitude, alpha_max, settings=None, turn=False):
        self.ac, self.h, self.turn = aircraft, float(altitude), bool(turn)
        self.s = settings or IdentifiedEnvelopeSettings()
        self.alpha_max = float(alpha_max)
        g = aircraft.geometry
        ns, ne = len(aircraft.lower), len(aircraft.engine_out)
        self.ns, self.ne = ns, ne
        rho = _density(self.h)
        V, a, b, phi, th, om = (ca.SX.sym(n) for n in ("V", "alpha", "beta", "phi", "theta", "omega"))
        d = ca.SX.sym("delta", ns)
        T = ca.SX.sym("T", ne)
        qs = 0.5 * rho * V * V * g.area
        ca_, sa, cb, sb = ca.cos(a), ca.sin(a), ca.cos(b), ca.sin(b)
        cf, sf, ct, st = ca.cos(phi), ca.sin(phi), ca.cos(th), ca.sin(th)
        vb = V * ca.vertcat(ca_ * cb, sb, sa * cb)
        kin = ca.vertcat(-st, sf * ct, cf * ct)
        wb = (om if turn else 0.0) * kin
        reg = ca.vertcat(1.0, a, b, wb[0] * g.span / (2 * V), wb[1] * g.chord / (2 * V), wb[2] * g.span / (2 * V),
                         d, T / qs)
        C = ca.mtimes(ca.DM(aircraft.theta.T), reg)
        J = ca.DM(g.inertia)
        force = g.mass * ca.cross(wb, vb) - qs * C[0:3] - g.mass * G0 * kin
        moment = ca.cross(wb, ca.mtimes(J, wb)) - qs * ca.vertcat(g.span * C[3], g.chord * C[4], g.span * C[5])
        self.sin_gamma = ca_ * cb * st - (sf * sb + cf * sa * cb) * ct
        nz = -qs * C[2] / (g.mass * G0)
        self.w = ca.vertcat(V, a, b, phi, th, om, d, T) if turn else ca.vertcat(V, a, b, phi, th, d, T)
        self._iV, self._ia, self._ib, self._iphi, self._ith = 0, 1, 2, 3, 4
        self._id = 6 if turn else 5
        self._iT = self._id + ns
        # scaled: forces per weight, moments per weight x span
        eqs = ca.vertcat(force / (g.mass * G0), moment / (g.mass * G0 * g.span))
        self.n_eq = 6
        cw = ca.SX.sym("c", 4)    # weights on V/100, gamma (its sine), bank, and the target gamma's sine
        reg_pull = ca.sumsqr((d - ca.DM(aircraft.position)) / ca.DM(np.maximum(np.subtract(aircraft.upper,
                                                                                           aircraft.lower), 1e-3)))
        f = cw[0] * V / 100.0 + cw[1] * self.sin_gamma + cw[2] * phi + 1e-6 * reg_pull
        gcon = ca.vertcat(eqs, self.sin_gamma - cw[3], nz)
        self._g = ca.Function("g", [self.w, cw], [gcon])
        self.solver = ca.nlpsol("id_envelope", "ipopt", {"x": self.w, "f": f, "g": gcon, "p": cw}, {
            "ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_iter": 300,
            "ipopt.tol": 1e-10, "show_eval_warnings": False})
        self._last = None

    def solve(self, weights, speed=None, gamma=None, lever=1.0, bank_range=None, speed_range=(40.0, 300.0)):
        """An optimum of ``weights . (V/100, sin gamma, bank)``; None when no equilibrium exists.

        `speed` (true airspeed, m/s) and `gamma` (rad) are held if given; the
        engines' thrust is at most the `lever`'s share of its maximum (at the
        held speed, or at the solution's).
        """
        ac = self.ac
        n = self.w.numel()
        lbx, ubx = np.full(n, -np.inf), np.full(n, np.inf)
        lbx[self._iV], ubx[self._iV] = (speed, speed) if speed is not None else speed_range
        lbx[self._ia], ubx[self._ia] = -0.2, self.alpha_max
        lbx[self._ib], ubx[self._ib] = -self.s.sideslip_limit, self.s.sideslip_limit
        lo, hi = bank_range if bank_range is not None else (
            (-1.3, 1.3) if self.turn else (-self.s.bank_limit, self.s.bank_limit))
        lbx[self._iphi], ubx[self._iphi] = lo, hi
        lbx[self._ith], ubx[self._ith] = -0.6, 0.6
        if self.turn:
            lbx[5], ubx[5] = -0.5, 0.5
        for k in range(self.ns):
            i = self._id + k
            if ac.moving[k]:
                lbx[i], ubx[i] = ac.lower[k], ac.upper[k]
            else:
                lbx[i] = ubx[i] = ac.position[k]
        # sin(gamma) - target: held at 0 for a given gamma, free (within +-1) otherwise
        target = math.sin(gamma) if gamma is not None else 0.0
        free = 0.0 if gamma is not None else 1.0
        lbg = np.concatenate([np.zeros(self.n_eq), [-free, -np.inf]])
        ubg = np.concatenate([np.zeros(self.n_eq), [free, self.s.load_factor_limit]])
        v_ref = speed if speed is not None else (float(self._last[self._iV]) if self._last is not None
                                                 else 0.5 * sum(speed_range))
        sol_w = None
        for _ in range(2 if speed is None else 1):           # the thrust limit at the solution's speed
            tmax = float(ac.max_thrust(self.h, v_ref))
            for k in range(self.ne):
                i = self._iT + k
                if ac.engine_out[k]:
                    lbx[i] = ubx[i] = 0.0
                else:
                    lbx[i], ubx[i] = ac.idle * tmax, tmax * (ac.idle + (1.0 - ac.idle) * lever)
            starts = ([self._last] if self._last is not None else []) + [self._guess(v_ref)]
            for x0 in starts:
                sol = self.solver(x0=np.clip(x0, lbx, ubx), lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg,
                                  p=[*weights, target])
                w = np.array(sol["x"], dtype=float).reshape(-1)
                g = np.array(self._g(w, [*weights, target]), dtype=float).reshape(-1)
                ok = self.solver.stats()["success"] and np.all(np.isfinite(g)) and np.abs(g[:self.n_eq]).max() < 1e-7
                if ok:
                    break
            if not ok:
                return None
            sol_w, v_ref = w, float(w[self._iV])
        self._last = sol_w
        return self._values(sol_w)

    def _guess(self, v):
        x = np.zeros(self.w.numel())
        x[self._iV], x[self._ia], x[self._ith] = v, 0.08, 0.08
        x[self._id:self._iT] = self.ac.position
        x[self._iT:] = 0.5 * float(self.ac.max_thrust(self.h, v))
        return x

    def _values(self, w):
        sg = float(ca.evalf(ca.substitute(self.sin_gamma, self.w, ca.DM(w))))
        out = {"tas_mps": float(w[self._iV]), "alpha_rad": float(w[self._ia]), "beta_rad": float(w[self._ib]),
               "bank_rad": float(w[self._iphi]), "gamma_rad": math.asin(max(-1.0, min(1.0, sg))),
               "surfaces_rad": [float(v) for v in w[self._id:self._iT]], "thrust_n": [float(v) for v in w[self._iT:]]}
        if self.turn:
            out["turn_rate_rps"] = float(w[5])
        return out


def identified_envelope(aircraft, altitude, tas, alpha_max, settings=None, turn_gamma=0.0):
    """Minimum speed, climb gradient and steady-turn banks of the identified aircraft.

    Parameters
    ----------
    aircraft : IdentifiedAircraft
    altitude : float
        m.
    tas : float
        Reference true airspeed of the climb and the turns, m/s.
    alpha_max : float
        rad.
    turn_gamma : float
        Flight-path angle of the turns, rad (0: level turns).

    Returns
    -------
    IdentifiedEnvelope
    """
    from ..model.envelope import calibrated_airspeed

    if not tas > 0:
        raise ParameterError(f"tas {tas} m/s must be positive")
    straight = IdentifiedEquilibria(aircraft, altitude, alpha_max, settings)
    env = IdentifiedEnvelope()
    # the climb at the reference speed first: its equilibrium starts the minimum-speed search
    climb = straight.solve((0.0, -1.0, 0.0), speed=tas)
    vmin = straight.solve((1.0, 0.0, 0.0), speed_range=(0.3 * tas, 1.5 * tas))
    turns = IdentifiedEquilibria(aircraft, altitude, alpha_max, settings, turn=True)
    right = turns.solve((0.0, 0.0, -1.0), speed=tas, gamma=turn_gamma, bank_range=(0.0, 1.3))
    left = turns.solve((0.0, 0.0, 1.0), speed=tas, gamma=turn_gamma, bank_range=(-1.3, 0.0))
    for name, pt in (("min_speed", vmin), ("max_climb", climb), ("bank_right", right), ("bank_left", left)):
        env.points[name] = pt if pt is not None else {"reason": "no equilibrium of the identified model"}
    if vmin is not None:
        env.min_speed = calibrated_airspeed(altitude, vmin["tas_mps"]) * 1852.0 / 3600.0
    if climb is not None:
        env.max_climb = climb["gamma_rad"]
    if right is not None:
        env.bank_right = right["bank_rad"]
    if left is not None:
        env.bank_left = left["bank_rad"]
    return env


__all__ = ["IdentifiedAircraft", "IdentifiedEnvelope", "IdentifiedEnvelopeSettings", "IdentifiedEquilibria",
           "identified_envelope"]
