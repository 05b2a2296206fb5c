"""``afcs/B747-Recover-v0``: hold the trimmed cruise through a RECOVER failure (book ch. 7)."""

from __future__ import annotations

import math

from ..assess.recover import RECOVER_CRITERIA
from ..scenarios.recover import FAILURES
from ..sim.conditions import AttitudeLimit, LoadLimit
from ..validation import check_real
from .core import AfcsEnv, Channel, FailureMode

DEG = math.pi / 180.0


def _threshold(metric):
    """The threshold of the RECOVER criterion on `metric` (a KeyError naming it if there is none)."""
    return {c.metric: c.threshold for phase in RECOVER_CRITERIA.values() for c in phase}[metric]


#: Tolerances that normalise the reward terms: the RECOVER criteria of the recovery and
#: straight-and-level phases (afcs.assess.recover.RECOVER_CRITERIA): bank 10 deg, height
#: 60 m (200 ft), speed 10 kt, body rates 2 deg/s.
TOLERANCES = {"bank": _threshold("straight-and-level.max_bank"),
              "height": _threshold("straight-and-level.end_height_error"),
              "speed": _threshold("straight-and-level.end_speed_error"), "rates": _threshold("recovery.end_rate")}
#: A normalised term counts at most this much (squared: 9 a second).
TERM_CAP = 3.0


def _channels(failure):
    """The failure channels of a RECOVER scenario's failure (:data:`afcs.scenarios.recover.FAILURES`)."""
    return tuple(FAILURES[failure][0])


class B747RecoverEnv(AfcsEnv):
    """The B747RECOVER in the RECOVER profile's trimmed cruise: keep it there while a failure strikes.

    The start is the RECOVER scenario's trim (3,000 ft, 210 KIAS, flaps 10,
    328.85 t, heading south; ``afcs.scenarios.recover.start_trim``), trimmed
    once per environment. JSBSim at 120 Hz, the agent at 10 Hz, 60 s
    episodes, the failure at 5-15 s.

    Observations: calibrated airspeed (m/s), angle of attack and sideslip,
    roll, pitch, heading (rad), body rates (rad/s), height above ground (m),
    climb rate (m/s), normal load factor (g). Actions: column, wheel and
    pedals (-1..1) and the four throttles (0..1); in residual mode offsets
    on the baseline autopilot (pitch with auto-trim, heading and altitude
    hold, autothrottle) and yaw damper of the RECOVER scenarios (the pedals
    on their trim value).

    Failures (systems/B747RECOVER-failures.xml; the scenarios' set,
    ``afcs.scenarios.recover.FAILURES``): ``rudder-runaway`` (upper or
    lower rudder, either way), ``stabiliser-runaway`` (either way),
    ``elevator-jam``, ``aileron-stuck`` (left inboard and outboard),
    ``vertical-tail-loss`` (20-100 % of the fin), ``engine-separation`` (one
    engine), ``flight1862`` (engines 3 and 4, hydraulics 3 and 4, the
    right-wing damage).

    Reward per step: minus the step (s) times the sum of the squared
    deviations from the trim in bank, height, calibrated airspeed and body
    rate, each over its RECOVER tolerance (:data:`TOLERANCES`) and capped
    at 3. The episode ends past 60 deg of bank or 45 deg of pitch (an
    upset), outside -0.5..2.5 g, on the ground or at NaN; ending early costs
    the capped maximum, 36, for each second left.
    """

    observations = (
        Channel("vcas", 0.0, 260.0, "m/s", "calibrated airspeed"),
        Channel("alpha", -0.6, 0.8, "rad", "angle of attack"),
        Channel("beta", -0.6, 0.6, "rad", "sideslip"),
        Channel("phi", -60 * DEG, 60 * DEG, "rad", "roll (past 60 deg the episode ends)"),
        Channel("theta", -45 * DEG, 45 * DEG, "rad", "pitch"),
        Channel("psi", 0.0, 2.0 * math.pi, "rad", "heading"),
        Channel("p", -1.5, 1.5, "rad/s", "roll rate"),
        Channel("q", -1.5, 1.5, "rad/s", "pitch rate"),
        Channel("r", -1.5, 1.5, "rad/s", "yaw rate"),
        Channel("h", 0.0, 4000.0, "m", "height above the ground"),
        Channel("hdot", -150.0, 150.0, "m/s", "climb rate"),
        Channel("nz", -0.5, 2.5, "g", "normal load factor at the pilot"),
    )
    actions = (
        Channel("elevator_cmd", -1.0, 1.0, "1", "column, -1 pull .. 1 push"),
        Channel("aileron_cmd", -1.0, 1.0, "1", "wheel, -1 left .. 1 right"),
        Channel("rudder_cmd", -1.0, 1.0, "1", "pedals"),
    ) + tuple(Channel(f"throttle{n}", 0.0, 1.0, "1", f"throttle lever of engine {n}") for n in range(1, 5))
    residual_bounds = (0.3, 0.3, 0.3, 0.2, 0.2, 0.2, 0.2)
    failures = (
        FailureMode("rudder-runaway", (("failures/rudder-upper/runaway",), ("failures/rudder-lower/runaway",)),
                    (-1.0, 1.0), "a rudder runs to its limit, either way", values=(-1.0, 1.0)),
        FailureMode("stabiliser-runaway", (_channels("stabiliser-runaway"),), (-1.0, 1.0),
                    "the stabiliser runs at its trim rate to a limit, either way", values=(-1.0, 1.0)),
        FailureMode("elevator-jam", (_channels("elevator-jam"),), (1.0, 1.0), "all four elevator segments jam",
                    values=(1.0,)),
        FailureMode("aileron-stuck", (_channels("aileron-stuck"),), (1.0, 1.0),
                    "left inboard and outboard ailerons stuck", values=(1.0,)),
        FailureMode("vertical-tail-loss", (_channels("vertical-tail-loss"),), (0.2, 1.0),
                    "a fraction of the fin and rudders lost"),
        FailureMode("engine-separation", tuple((f"failures/engine[{n}]/separated",) for n in range(1, 5)),
                    (1.0, 1.0), "one engine and its pylon leave", values=(1.0,)),
        FailureMode("flight1862", (_channels("flight1862"),), (1.0, 1.0),
                    "Flight 1862: engines 3 and 4, hydraulics 3 and 4, right-wing damage", values=(1.0,)),
    )
    vehicle = "B747RECOVER"
    failure_time = (5.0, 15.0)
    control_hz = 10.0
    episode_s = 60.0
    worst_rate = 4 * TERM_CAP ** 2

    def __init__(self, residual_to=None, failures=None, no_failure_probability=0.0, render_mode=None,
                 weight_t=328.85, cruise_kias=210.0):
        super().__init__(residual_to, failures, no_failure_probability, render_mode)
        # the RECOVER scenario's own ranges for its start (its weight_t and cruise_kias parameters)
        from ..scenarios.recover import RecoverScenario

        ranges = {p.name: (p.min, p.max) for p in RecoverScenario.parameters}
        for name, value in (("weight_t", weight_t), ("cruise_kias", cruise_kias)):
            lo, hi = ranges[name]
            check_real(name, value, "t" if name == "weight_t" else "kt", lo, hi)
        self.weight_t, self.cruise_kias = float(weight_t), float(cruise_kias)
        self._trim = None

    def _build(self):
        from ..laws.transport import Autopilot, YawDamper
        from ..model import load
        from ..scenarios.recover import profile_plan, start_commands, start_trim
        from ..sim.conditions import GroundImpact, NotANumber
        from ..sim.simulation import Simulation
        from ..vehicles import get_vehicle

        if self._trim is None:           # the trim is the environment's, not an episode's
            self._trim = start_trim(load("B747RECOVER"), self.weight_t, self.cruise_kias)
        tr = self._trim
        sim = Simulation("B747RECOVER", dt=1.0 / 120.0)
        sim.set_trim(tr)
        sim.clear_conditions()
        v = get_vehicle("B747RECOVER")
        for cond in (NotANumber(), GroundImpact(min_height=v.resting_height - v.impact_margin,
                                               touch_height=v.resting_height + 0.02),
                     AttitudeLimit(max_roll=60 * DEG, max_pitch=45 * DEG), LoadLimit(min_nz=-0.5, max_nz=2.5)):
            sim.add_condition(cond)
        # the normal phase for the whole episode: heading held where it starts, altitude, cruise speed
        plan = profile_plan(self.cruise_kias, self.cruise_kias, math.inf)
        sim.initialize()
        self._hold = {"h": sim.get("h"), "vcas": sim.get("vcas")}
        return sim, [YawDamper(), Autopilot(plan, start_commands(tr))]

    def _reward(self, values, action):
        tol, cap = TOLERANCES, TERM_CAP

        def term(x, t):
            return -min(cap, abs(x) / t) ** 2 / self.control_hz

        rate = math.sqrt(values["p"] ** 2 + values["q"] ** 2 + values["r"] ** 2)
        return {"bank": term(values["phi"], tol["bank"]), "height": term(values["h"] - self._hold["h"], tol["height"]),
                "speed": term(values["vcas"] - self._hold["vcas"], tol["speed"]), "rates": term(rate, tol["rates"])}
