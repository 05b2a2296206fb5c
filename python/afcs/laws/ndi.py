"""Fault-tolerant flight control by nonlinear dynamic inversion: adaptive (ANDI) and incremental (INDI).

Both laws fly a transport aircraft along :class:`afcs.laws.transport.ApproachGuidance`
(heading and localiser, altitude and glideslope, speed) through the same
cascade, and differ only in how the moments are turned into effector
positions:

1. **Flight-path loops** (both): the guidance's bank, climb-rate and
   airspeed targets become Euler-angle rates (bank error, flight-path-angle
   error with an integral, the turn rate of a coordinated turn), then body
   rates by the inverse of the Euler kinematics, with a sideslip correction
   on the yaw rate; the airspeed error becomes a thrust demand from the
   measured acceleration along the path.
2. **Rotational loop** (both): body-rate errors give the angular
   accelerations wanted, ``nu = K (omega_c - omega)``.
3. **Inversion**:

   * :class:`AdaptiveNDI` inverts the *identified* model: the moments wanted,
     ``J nu + omega x J omega``, as coefficients, less what the identified
     model (:class:`afcs.fdd.aero_id.AeroModelIdentification`) says the
     state, the failed surfaces and everything but the free effectors give;
     the free effectors' identified derivatives are the effectiveness.
   * :class:`IncrementalNDI` inverts only the *change*: the moment increment
     ``J (nu - omega_dot)`` from the filtered angular acceleration, with the
     a-priori control effectiveness, added to the filtered effector
     positions. It needs no model of the airframe, only of its controls.

4. **Control allocation** (both, :class:`afcs.laws.allocation.Allocator`):
   roll and yaw first, then pitch, then thrust, over every surface and
   engine still available. The :class:`afcs.fdd.effectors.EffectorMonitor`
   takes out surfaces that do not follow their commands (stuck, runaway),
   the hydraulic power shares take out floating ones and scale the rates,
   the blow-down limits bound the rudders; a stabiliser that runs away is
   stopped with its trim cutout switches. What cannot be attained is logged
   as the shortfall.

Measurements come through sensors (:mod:`afcs.sim.sensors`) and the
flight-path reconstruction (:mod:`afcs.fdd.reconstruction`) removes their
biases. Angles in rad, SI throughout.
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from ..fdd.aero_id import AeroIdentificationSettings, AeroModelIdentification, AircraftGeometry
from ..fdd.effectors import EffectorMonitor, MonitorSettings
from ..fdd.filters import SecondOrderBank
from ..fdd.reconstruction import FlightPathReconstruction, ReconstructionSettings
from ..lazy import module_on_first_use
from ..units import G0
from ..validation import check_numbers
from .allocation import Allocator
from .base import Law
from .transport import ApproachGuidance, AutopilotSettings


#: The compiled arithmetic (afcs.laws.ndi_kernels), imported at the first step: numba is
#: not needed to list the scenarios.
_kernels = module_on_first_use(".ndi_kernels", __package__)


def _clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


@dataclass(frozen=True)
class Effector:
    """A control effector as the fault-tolerant laws see it.

    Attributes
    ----------
    name : str
    position : str
        Signal of its measured position (surfaces: rad; engines: thrust, N).
    command : str
        Signal it is commanded through (surfaces: rad; engines: the thrust
        lever 0..1).
    lower, upper : float
        Travel, rad (engines: set from the engine model each step).
    rate : float
        Nominal rate, rad/s (engines: fraction of the maximum thrust per s).
    lag : float
        Actuator lag, 1/s (for the effector monitor).
    power : str, optional
        Signal of the share of its hydraulic power left (0..1).
    limit : str, optional
        Signal of a symmetric travel limit (a rudder's blow-down limit), rad.
    enable : str, optional
        Signal of a lockout (1 free, 0 locked).
    kind : {"surface", "stabilizer", "engine"}
    preferred : float, optional
        Position to keep when the demand leaves freedom; None: where it is
        (a trim surface takes over the steady moment slowly).
    effort : float
        Weight of the distance to `preferred` in the allocation.
    """

    name: str
    position: str
    command: str
    lower: float
    upper: float
    rate: float
    lag: float = 15.0
    power: str | None = None
    limit: str | None = None
    enable: str | None = None
    kind: str = "surface"
    preferred: float | None = 0.0
    effort: float = 1.0


@dataclass(frozen=True)
class EngineModel:
    """What the laws know of the engines: the thrust at full lever, and flight idle.

    Attributes
    ----------
    max_thrust : callable
        ``max_thrust(h, vt) -> N``: one engine's thrust with the lever at 1,
        at height `h` (m) and true airspeed `vt` (m/s).
    idle : float
        Flight-idle thrust as a fraction of `max_thrust`; the lever is linear
        in thrust between them.
    lag, rate : float
        The spool's response to the lever: a first-order lag (1/s) behind a
        rate limit (lever per s). The laws run it on their own lever
        commands to know the thrust they are getting without trusting the
        thrust indication's bias.
    """

    max_thrust: object
    idle: float = 0.05
    lag: float = 0.6667
    rate: float = 0.2


@dataclass
class EnvelopeProtection:
    """Margins of the envelope protection inside the identified envelope (SI).

    The identified envelope is the linear model's: against the failed
    aircraft's exact one at the same moment it was up to 0.75 deg optimistic
    in climb gradient, 3.2 deg in bank and 1.4 kt in minimum speed over the
    six RECOVER failures (docs/scenarios/recover.md, "The safe envelope");
    the margins cover those, so that a protected command is inside the true
    envelope too.

    Attributes
    ----------
    bank_margin : float
        The bank command stays this far (rad) inside the largest level-turn bank each way.
    gamma_margin : float
        The flight-path command stays this far (rad) below the largest climb gradient at full thrust.
    speed_margin : float
        The speed command stays this far (m/s, calibrated) above the minimum speed.
    every : float
        The envelope is found again this often (s): the flaps, gear, weight and identified model change.
    min_excitation : float
        The envelope is found only after the identification phase has
        excited the aircraft this long (s): about a period of its slowest
        sine (0.09 Hz). Without it (no thrust margin for the excitation's
        drag: Flight 1862 at 350 t) the identified model is little more than
        the intact prior, whose envelope was 14 deg optimistic in bank there;
        then there is no envelope and no protection.
    """

    bank_margin: float = math.radians(5.0)
    gamma_margin: float = math.radians(1.0)
    speed_margin: float = 5.0
    every: float = 30.0
    min_excitation: float = 10.0

    def __post_init__(self):
        check_numbers(self)
        if min(self.bank_margin, self.gamma_margin, self.speed_margin) < 0 or not self.every > 0:
            raise ParameterError("envelope protection: margins must be >= 0 and every > 0")


@dataclass
class FTCSettings:
    """Gains and options of the fault-tolerant laws (SI, rad).

    Attributes
    ----------
    rate_hz : float
    k_rate : tuple of float
        Rotational loop bandwidths for p, q, r, 1/s.
    k_phi : float
        Bank-angle loop, 1/s; `phi_rate_limit` its largest roll rate, rad/s.
    k_gamma, k_gamma_i : float
        Flight-path-angle loop: pitch rate (rad/s) per rad, and per rad s.
    k_gamma_dot : float
        Damping of that loop: pitch rate (rad/s) per rad/s of flight-path
        angle rate (from the accelerometers).
    q_limit : float
        Largest pitch rate command, rad/s.
    k_beta : float
        Yaw rate (rad/s) per rad of sideslip.
    sideslip_relief : tuple of float
        ``(rate, limit)``: with both rudders within 10 % of their limits the
        sideslip command moves at `rate` (rad/s), up to `limit` (rad), the
        way that helps them (the fin then carries part of the yawing moment,
        with the bank into the good engines that holds the side force); it
        returns to zero at the same rate when they have margin again.
    alpha_protection : tuple of tuple, optional
        ``((flaps rad, alpha rad), ...)``: angle of attack the pitch loop
        does not go beyond (interpolated in the flap position), e.g. a
        margin below the stall (:func:`afcs.scenarios.recover_ftc.alpha_protection`);
        beyond it the pitch rate command turns nose down at `k_alpha`.
    k_alpha : float
        Pitch rate (rad/s) per rad of angle of attack beyond the protection.
    slow_pitch : tuple of float
        ``(k_rate_q, k_gamma, k_gamma_i, q_limit)`` when no elevator is left
        and pitch is only the stabiliser's trim rate and the engines': the
        loops slow down to what those can follow.
    slow_yaw : tuple of float
        ``(k_rate_r, k_beta, fraction)``: when the rudders' identified yaw
        effectiveness falls below `fraction` of the a-priori one (a lost
        fin; ANDI only, INDI does not identify), yaw is left to the engines'
        differential thrust and the spoilers, and the yaw loops slow down.
    slow_turns : tuple of float
        ``(scale, bank, rate)``: then the guidance's bank command is scaled
        by `scale` (its heading loop slowed with the yaw) and limited to
        `bank` (rad), and the roll rate to `rate` (rad/s).
    k_speed, k_speed_i : float
        Airspeed loop: acceleration (m/s^2) per m/s and per m.
    allocation : {"qp", "rpi"}
    identification : bool, optional
        Run the online identification; by default ANDI does (it inverts the
        identified model) and INDI does not (it needs none). INDI with it
        inverts the identified control effectiveness (projected as ANDI's)
        instead of the a-priori one, and slows its yaw loops once the
        rudders are found gone.
    window : float
        How far (s) a rate limit lets an effector move within one
        allocation: the bound ``position +- rate * window``.
    engine_window : float
        The same for the engines (slow spool-up), s.
    engine_lead : float
        The lever goes to ``spool + engine_lead (target - spool)``, with the
        spool from the law's model: above 1, a lead that shortens the
        engines' lag (as a FADEC's acceleration schedule would).
    indi_filter : tuple of float
        Natural frequency (rad/s) and damping of INDI's filter.
    estimator_divisor : int
        The flight-path reconstruction and the identification run every
        that many law steps (they are the costliest part and follow slower
        changes); between, the IMU is corrected with their latest biases.
    nis_gate, nis_pause : float
        The identification pauses for `nis_pause` (s) when the
        reconstruction's normalised innovation squared exceeds `nis_gate`
        (the gate at which it reopens the wind's uncertainty,
        :class:`ReconstructionSettings`): a windshear front and the
        aircraft's first response to it (about a Dutch roll period, 8.4 s
        at CR-2144's approach condition FC2) are no data for the
        identification, whose few seconds of large closed-loop excursions
        otherwise outweigh its memory.
    stabilizer_cutout : bool
        Stop a stabiliser that runs away with its trim cutout switches.
    excitation : tuple, optional
        The identification phase (RECOVER's, after the recovery): ``(rate,
        surface, start, margin)``: body-rate multisines of `rate` (rad/s, in
        roll; 0.4 of it in pitch and yaw) and a dither of each free aileron,
        elevator and rudder of at most `surface` (rad) in the null space of
        their moments, from
        `start` s after the failure until `margin` s before the recovery
        phase ends (its last seconds are judged for stability). Empty: no
        excitation.
    pilot : tuple of float
        ``(roll_rate, gamma_rate, sideslip, deadband)``: a pilot flying
        through the law (the ``pilot_*`` signals, ``afcs fly -p
        control=andi``) commands a bank rate (rad/s at full stick) and a
        flight-path angle rate (rad/s at full pull) whose integrals the
        loops hold when the stick is centred (rate command, attitude hold),
        a sideslip with the pedals (rad at full pedal, right pedal nose
        right) and the total thrust with the lever; within `deadband` of
        centre the stick and pedals are centred. The bank target stays
        within 35 deg and the flight-path target within +-0.25 rad (and both
        inside the envelope protection), and neither runs further ahead of
        the aircraft than its loop follows unsaturated (``phi_rate_limit /
        k_phi`` and ``q_limit / k_gamma``); the speed is the pilot's, through
        the lever.
    protection : EnvelopeProtection, optional
        Envelope protection from the identified model (ANDI, or INDI with
        identification): after the identification phase, and again every
        `EnvelopeProtection.every` s, the safe envelope of the identified
        aircraft is found (:func:`afcs.fdd.envelope.identified_envelope`)
        and the guidance's bank, flight-path and speed commands are kept
        inside it. None: no protection.
    monitor : MonitorSettings
    stabilizer_monitor : MonitorSettings
    reconstruction : ReconstructionSettings
    identification_settings : AeroIdentificationSettings
    """

    rate_hz: float = 40.0
    k_rate: tuple = (1.5, 1.5, 1.2)
    k_phi: float = 0.7
    phi_rate_limit: float = math.radians(6.0)
    k_gamma: float = 0.8
    k_gamma_i: float = 0.08
    k_gamma_dot: float = 0.8
    q_limit: float = math.radians(4.0)
    k_beta: float = 1.0
    sideslip_relief: tuple = (math.radians(0.2), math.radians(4.0))
    k_speed: float = 0.25
    k_speed_i: float = 0.01
    alpha_protection: tuple = ()
    k_alpha: float = 1.0
    slow_pitch: tuple = (0.6, 0.25, 0.01, math.radians(1.5))
    slow_yaw: tuple = (0.3, 0.15, 0.3)
    slow_turns: tuple = (0.5, math.radians(20.0), math.radians(2.5))
    allocation: str = "qp"
    identification: bool | None = None
    window: float = 0.1
    engine_window: float = 0.5
    engine_lead: float = 3.0
    indi_filter: tuple = (20.0, 0.8)
    estimator_divisor: int = 2
    nis_gate: float = 100.0
    nis_pause: float = 10.0
    stabilizer_cutout: bool = True
    excitation: tuple = (math.radians(2.0), math.radians(2.0), 10.0, 12.0)
    pilot: tuple = (math.radians(10.0), math.radians(2.0), math.radians(5.0), 0.05)
    protection: EnvelopeProtection | None = field(default_factory=lambda: EnvelopeProtection())
    monitor: MonitorSettings = field(default_factory=lambda: MonitorSettings(delay=0.02))
    stabilizer_monitor: MonitorSettings = field(
        default_factory=lambda: MonitorSettings(threshold=math.radians(0.4), confirm=0.5, delay=0.02))
    reconstruction: ReconstructionSettings = field(default_factory=ReconstructionSettings)
    identification_settings: AeroIdentificationSettings = field(default_factory=AeroIdentificationSettings)

    def __post_init__(self):
        check_numbers(self)


#: Rate excitation of the identification phase: per axis (p, q, r) its share of the amplitude and
#: two frequencies (Hz), below the rate loops' bandwidth and apart from each other's.
_EXCITATION_RATES = ((1.0, 0.09, 0.23), (0.4, 0.11, 0.27), (0.4, 0.13, 0.19))

#: The identified envelope the laws log (NaN until it is found): minimum calibrated airspeed (m/s),
#: largest climb gradient (rad), largest level-turn bank right and left (rad).
ENVELOPE_LOGS = ("env_min_speed", "env_max_climb", "env_bank_right", "env_bank_left")

#: What a pilot flying through the laws commands them with (vehicle signals, afcs.stream.PILOT_MAPS).
PILOT_SIGNALS = ("pilot_engaged", "pilot_roll", "pilot_pitch", "pilot_yaw", "pilot_thrust")

#: Regressor and virtual-control layout.
_MOMENTS = (3, 4, 5)          # Cl, Cm, Cn among the identification's outputs
_PRIORITIES = ((0, 2), (1,), (3,))


#: Identified parameters the laws log (``id_<name>``): derivative of an output with respect to a
#: regressor, or a signed sum of surface derivatives (a differential aileron pair, both rudders).
ID_LOGS = ("Cl0", "Cm0", "Cn0", "Cl_beta", "Cn_beta", "CY_beta", "Cl_p", "Cn_r", "Cm_alpha", "Cm_q",
           "Cl_da", "Cm_de", "Cn_dr", "Cm_ih")
#: The logs of the identified parameters of a law without an identification.
_NO_ID_LOGS = {f"id_{name}": math.nan for name in ID_LOGS}
_ID_DEF = {
    "Cl0": ("Cl", "1"), "Cm0": ("Cm", "1"), "Cn0": ("Cn", "1"), "Cl_beta": ("Cl", "beta"),
    "Cn_beta": ("Cn", "beta"), "CY_beta": ("CY", "beta"), "Cl_p": ("Cl", "p_hat"), "Cn_r": ("Cn", "r_hat"),
    "Cm_alpha": ("Cm", "alpha"), "Cm_q": ("Cm", "q_hat"),
    "Cl_da": ("Cl", (("aileron_left_inboard", 1), ("aileron_right_inboard", -1))),
    "Cm_de": ("Cm", (("elevator_left_inboard", 1), ("elevator_left_outboard", 1), ("elevator_right_inboard", 1),
                     ("elevator_right_outboard", 1))),
    "Cn_dr": ("Cn", (("rudder_upper", 1), ("rudder_lower", 1))),
    "Cm_ih": ("Cm", (("stabilizer", 1),)),
}


def id_parameter(name, surfaces):
    """Where a logged identified parameter sits: ``(output index, regressor rows, signs)``.

    Parameters
    ----------
    name : str
        One of :data:`ID_LOGS`.
    surfaces : sequence of str
        Effector names of the surface regressors, in order.
    """
    from ..fdd.aero_id import OUTPUTS, STATE_REGRESSORS

    output, reg = _ID_DEF[name]
    if isinstance(reg, str):
        return OUTPUTS.index(output), [STATE_REGRESSORS.index(reg)], [1.0]
    rows = [6 + list(surfaces).index(sname) for sname, _ in reg if sname in surfaces]
    signs = [float(sg) for sname, sg in reg if sname in surfaces]
    return OUTPUTS.index(output), rows, signs


class _FlightPathFTC(Law):
    """The cascade shared by ANDI and INDI (see the module docstring)."""

    inversion = ""

    def __init__(self, plan, trim, effectors, geometry, prior, engines, settings=None, guidance=None):
        self.s = settings or FTCSettings()
        self.rate_hz = float(self.s.rate_hz)
        self.dt = 1.0 / self.rate_hz
        self.plan = plan
        self.eff = tuple(effectors)
        self.geo = geometry
        self.engine_model = engines
        self.prior = np.asarray(prior, dtype=float)
        gs = guidance or AutopilotSettings()
        self.guidance = ApproachGuidance(plan, gs, trim["flaps"], trim["gear"])
        self.surf = [k for k, e in enumerate(self.eff) if e.kind != "engine"]
        self.eng = [k for k, e in enumerate(self.eff) if e.kind == "engine"]
        self.stab = [k for k, e in enumerate(self.eff) if e.kind == "stabilizer"]
        n_reg = 6 + len(self.surf) + len(self.eng)
        if self.prior.shape != (n_reg, 6):
            raise ParameterError(f"prior must be {n_reg} x 6 (state regressors, surfaces, engines x outputs)")
        extra = ("vcas", "vt", "qbar", "h", "hdot", "vd", "flaps") + PILOT_SIGNALS
        sig = [e.position for e in self.eff] + [x for e in self.eff for x in (e.power, e.limit, e.enable) if x]
        self.measures = tuple(dict.fromkeys(ApproachGuidance.measures + FlightPathReconstruction.measures
                                            + extra + tuple(sig)))
        self.commands = tuple(e.command for e in self.eff) + ("flap_cmd", "gear_cmd")
        if self.stab and self.s.stabilizer_cutout:
            self.commands += ("stab_cutout2", "stab_cutout3")
        self.logs = ApproachGuidance.logs + (
            "p_cmd", "q_cmd", "r_cmd", "gamma_cmd", "thrust_cmd", "shortfall_roll", "shortfall_pitch",
            "shortfall_yaw", "shortfall_thrust", "effectors_failed", "stab_cut", "beta_cmd", "wind_n", "wind_e", "nis",
            "exciting", "piloted") + tuple(f"id_{name}" for name in ID_LOGS) + ENVELOPE_LOGS
        self.alloc = Allocator(self.s.allocation, _PRIORITIES)
        if int(self.s.estimator_divisor) < 1:
            raise ParameterError("estimator_divisor must be a whole number >= 1")
        est_dt = self.dt * int(self.s.estimator_divisor)
        self.fpr = FlightPathReconstruction(est_dt, self.s.reconstruction)
        mons = [self.s.stabilizer_monitor if self.eff[k].kind == "stabilizer" else self.s.monitor
                for k in self.surf]
        self.monitor = EffectorMonitor(np.array([self.eff[k].lag for k in self.surf]),
                                       np.array([self.eff[k].rate for k in self.surf]), self.dt, mons)
        # per-effector constants as arrays, for the compiled effector pass
        eff = self.eff
        self._is_eng = np.array([e.kind == "engine" for e in eff])
        # travel bounds (rad; engines: replaced by idle to maximum thrust) and nominal rates, one row each
        self._effector_const = np.array([[e.lower for e in eff], [e.upper for e in eff], [e.rate for e in eff]])
        self._lower, self._upper = self._effector_const[0], self._effector_const[1]
        self._pos_names = [e.position for e in eff]
        self._power_idx = [(k, e.power) for k, e in enumerate(eff) if e.power]
        self._limit_idx = [(k, e.limit) for k, e in enumerate(eff) if e.limit]
        self._enable_idx = [(k, e.enable) for k, e in enumerate(eff) if e.enable]
        self._limit_k = np.array([k for k, _ in self._limit_idx], dtype=np.int64)
        self._enable_k = np.array([k for k, _ in self._enable_idx], dtype=np.int64)
        self._elevators = [k for k in self.surf if eff[k].name.startswith("elevator")]
        # what a step's effector pass reads (positions, power shares, limits, lockouts) and works on
        reads = (*self._pos_names, *(n for _, n in self._power_idx), *(n for _, n in self._limit_idx),
                 *(n for _, n in self._enable_idx))
        # (one name twice if there is only one: itemgetter gives a tuple from two names; the kernel reads by
        # offsets and leaves the second)
        self._effector_reads = operator.itemgetter(*(reads if len(reads) > 1 else reads * 2))
        index = lambda ks: np.array(ks, dtype=np.int64)          # noqa: E731
        self._surf_a, self._eng_a = index(self.surf), index(self.eng)
        self._effector_index = (self._surf_a, self._eng_a, index([k for k, _ in self._power_idx]),
                                self._limit_k, self._enable_k, index(self.stab), index(self._elevators))
        # the compiled passes, loaded with the law (not at a run's first step)
        k = _kernels()
        self._effector_step, self._allocation_problem = k.effector_step, k.allocation_problem
        self._effectiveness_of, self._adaptive_inversion = k.effectiveness, k.adaptive_inversion
        self._pref = np.array([e.preferred if e.preferred is not None else 0.0 for e in eff])
        self._pref_free = np.array([e.preferred is None for e in eff])
        self._effort = np.array([e.effort for e in eff])
        self._rudders = [k for k in self.surf if eff[k].name.startswith("rudder")]
        # the commands in the outputs: each surface's position, each engine's lever (in self.eng's order)
        self._surface_commands = [(e.command, k) for k, e in enumerate(eff) if e.kind != "engine"]
        self._engine_commands = [(eff[k].command, k) for k in self.eng]
        # regressor of each effector in the identification: state terms, surfaces, engines
        reg = np.zeros(len(eff), dtype=int)
        reg[self._surf_a] = 6 + np.arange(len(self.surf))
        reg[self._eng_a] = 6 + len(self.surf) + np.arange(len(self.eng))
        self._reg_of_eff = reg
        # where each effector acts in the a-priori model: above 2 % of the largest effect on that axis
        ctl = np.abs(self.prior[6:, 3:6])
        acts = np.ones_like(self.prior, dtype=bool)
        acts[6:, 3:6] = ctl > 0.02 * ctl[:len(self.surf)].max(axis=0)
        acts[6 + len(self.surf):, 3:6] = True          # the engines' arms: every axis
        self._acts = acts
        self._projection = None
        self._id_values = None          # (theta, the logged identified parameters), made once per theta
        self._id_logs = {name: id_parameter(name, [self.eff[k].name for k in self.surf]) for name in ID_LOGS}
        self.ident = None
        identify = self.s.identification if self.s.identification is not None else self.inversion == "adaptive"
        if identify or self.inversion == "adaptive":
            self.ident = AeroModelIdentification(
                geometry, [self.eff[k].position for k in self.surf], [self.eff[k].position for k in self.eng],
                est_dt, self.prior, settings=self.s.identification_settings)
        self.events = {}

    # -- helpers ------------------------------------------------------------
    def reset(self, t0, m):
        self.guidance.reset(t0, m)
        self.events = self.guidance.events
        self.fpr.reset(m)
        pos = np.array([m[n] for n in self._pos_names])
        self.monitor.reset(pos[self.surf])
        self.cmd = pos.copy()
        self._engine_out = np.zeros(len(self.eff), bool)
        self._engine_timer = np.zeros(len(self.eng))
        em = self.engine_model
        tmax0 = float(em.max_thrust(m["h"], m["vt"]))
        self.spool = np.array([_clip((pos[k] / tmax0 - em.idle) / (1.0 - em.idle), 0.0, 1.0) for k in self.eng])
        self.lever = self.spool.copy()
        self._a_spool = 1.0 - math.exp(-em.lag * self.dt)
        self.i_gamma = 0.0
        self.i_speed = 0.0
        self._short_pitch = 0.0
        self.beta_c = 0.0
        self._k = 0
        self._rec = None
        self._null = None
        self._rudder_used = 0.0
        self._gate_until = -math.inf
        self._anchored = False
        self._pilot = None          # (bank, flight-path angle) the pilot's stick has set, while piloted
        self.envelope = None
        self.envelopes = []
        self.excited = 0.0          # s of identification excitation flown
        self._envelope_t = -math.inf
        self.cut = 0.0
        self.tmax = tmax0
        self._tmax_t = t0
        self.filt = SecondOrderBank(3 + len(self.eff), self.s.indi_filter[0], self.s.indi_filter[1], self.dt)
        # the alpha protection's table (flap deflection, alpha max) as arrays, for the run
        self._alpha_table = tuple(np.array(c, dtype=float) for c in zip(*self.s.alpha_protection)) \
            if self.s.alpha_protection else None
        self.filt.reset(np.concatenate([[m["p"], m["q"], m["r"]], pos]))
        if self.ident is not None:
            self.ident.reset()

    def step(self, t, m):
        s, dt, geo = self.s, self.dt, self.geo
        g = self.guidance.update(t, m, dt)
        # the estimators run every `estimator_divisor` steps; between, the IMU is corrected with
        # the latest bias estimates
        estimate = self._k % s.estimator_divisor == 0
        self._k += 1
        if estimate:
            rec = self._rec = self.fpr.update(m)
        else:
            rec = self.fpr.current(m, self._rec)
        if t - self._tmax_t >= 1.0:
            self.tmax = float(self.engine_model.max_thrust(m["h"], m["vt"]))
            self._tmax_t = t
        # where each effector is, as the law's actuator and spool models say (a position sensor's bias
        # must not walk a redundant surface away), what it may do, and which are out: one compiled pass
        # (the monitor, the spools, the bounds; an engine that gives a quarter of its maximum thrust
        # less than its spool model for a second is out, latched)
        em, mon = self.engine_model, self.monitor
        pos, power, est, lo, hi = (np.empty(len(self.eff)) for _ in range(5))
        avail, failed = np.empty(len(self.eff), bool), np.empty(len(self.eff), bool)
        mon_k, mon_dt, mon_t = mon.begin_step()
        mon_k, stab_failed, elevator_left, n_eng = self._effector_step(
            np.array(self._effector_reads(m), dtype=float), *self._effector_index, self.cmd, self.spool, self.lever,
            self._engine_timer, self._engine_out, self._a_spool, em.rate * dt, self.tmax, dt, mon.arrays(), mon_k,
            mon_dt, mon_t, self._effector_const, self._is_eng, em.idle, s.window, s.engine_window, pos, power, est,
            lo, hi, avail, failed)
        mon.end_step(mon_k)
        if self.stab and s.stabilizer_cutout and stab_failed:
            self.cut = 1.0
        qbar = m["qbar"]
        if self.ident is not None and estimate:
            # no identification while the reconstruction's model does not hold (its innovation
            # beyond its gate, and nis_pause after): a windshear front is no aerodynamics
            if rec.nis > s.nis_gate:
                self._gate_until = t + s.nis_pause
            if t >= self._gate_until:
                self.ident.update(rec, m, qbar)
            # once the identification phase is over, what it found is the model the forgetting
            # returns to: straight flight excites little, and the intact prior would come back
            if not self._anchored and self._identified(t):
                self.ident.anchor()
                self._anchored = True
            if (self._anchored and s.protection is not None and t - self._envelope_t >= s.protection.every
                    and self.excited >= s.protection.min_excitation):
                self.envelope = self._find_envelope(t, m, rec, pos, avail)
                self._envelope_t = t
        # -- flight-path loops: Euler-angle rates, then body rates
        om = rec.rates
        phi, theta = m["phi"], m["theta"]
        cf, sf, ct, st = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
        vt = max(rec.vt, 30.0)
        vg = math.hypot(m["vn"], m["ve"])
        gamma = math.atan2(-m["vd"], max(vg, 1.0))
        piloted = m["pilot_engaged"] > 0.5
        if piloted:
            # rate command, attitude hold: the stick moves the bank and flight-path targets the loops hold
            p_rate, g_rate, _, dead = s.pilot
            if self._pilot is None:
                self._pilot = [m["phi"], gamma]
            roll, pitch = m["pilot_roll"], m["pilot_pitch"]
            if abs(roll) > dead:
                self._pilot[0] = _clip(self._pilot[0] + roll * p_rate * dt, -math.radians(35.0), math.radians(35.0))
            if abs(pitch) > dead:
                self._pilot[1] = _clip(self._pilot[1] + pitch * g_rate * dt, -0.25, 0.25)
            # the targets run no further ahead of the aircraft than the loops follow unsaturated (the
            # bank loop's rate limit, the pitch-rate limit): a held stick does not wind a target up
            # that the aircraft reaches seconds after the stick is centred
            ahead_phi, ahead_g = s.phi_rate_limit / s.k_phi, s.q_limit / s.k_gamma
            self._pilot[0] = _clip(self._pilot[0], m["phi"] - ahead_phi, m["phi"] + ahead_phi)
            self._pilot[1] = _clip(self._pilot[1], gamma - ahead_g, gamma + ahead_g)
            g["phi_cmd"] = self._pilot[0]
        else:
            self._pilot = None
        env, prot = self.envelope, s.protection
        if env is not None:
            # envelope protection: the guidance's commands kept inside the identified envelope
            if math.isfinite(env.min_speed):
                g["speed_cmd"] = max(g["speed_cmd"], env.min_speed + prot.speed_margin)
            lo_b = min(env.bank_left + prot.bank_margin, 0.0) if math.isfinite(env.bank_left) else 0.0
            hi_b = max(env.bank_right - prot.bank_margin, 0.0) if math.isfinite(env.bank_right) else 0.0
            g["phi_cmd"] = _clip(g["phi_cmd"], lo_b, hi_b)
        gamma_c = math.asin(_clip(g["hdot_cmd"] / max(vg, 30.0), -0.25, 0.25))
        if piloted:
            gamma_c = self._pilot[1]
        if env is not None and math.isfinite(env.max_climb):
            gamma_c = min(gamma_c, env.max_climb - prot.gamma_margin)
        if piloted:
            # the targets stay where the protection holds them (no stick wind-up beyond the envelope)
            self._pilot[0], self._pilot[1] = g["phi_cmd"], gamma_c
        e_g = gamma_c - gamma
        # no elevator left: pitch only at the stabiliser's trim rate, so the loops slow down
        slow = bool(self._elevators) and not elevator_left
        k_q, k_g, k_gi, q_lim = s.slow_pitch if slow else (s.k_rate[1], s.k_gamma, s.k_gamma_i, s.q_limit)
        # flight-path angle rate from the specific force rotated to the vertical
        a_down = (-st * rec.specific_force[0] + sf * ct * rec.specific_force[1]
                  + cf * ct * rec.specific_force[2] + self.fpr.g)
        gamma_dot = -a_down / max(vg, 30.0)
        theta_dot = k_g * e_g + k_gi * self.i_gamma - s.k_gamma_dot * gamma_dot
        # the integral stops while the pitch demand is not attained (no wind-up behind a saturation)
        if abs(theta_dot) < q_lim and abs(self._short_pitch) < 1e-3:
            self.i_gamma = _clip(self.i_gamma + e_g * dt, -0.5, 0.5)
        if s.alpha_protection:
            a_max = float(np.interp(m["flaps"], *self._alpha_table))
            if rec.alpha > a_max - 0.5 * q_lim / s.k_alpha:
                theta_dot = min(theta_dot, s.k_alpha * (a_max - rec.alpha))
                self.i_gamma = min(self.i_gamma, 0.0)
        theta_dot = _clip(theta_dot, -q_lim, q_lim)
        k_r, k_b = s.k_rate[2], s.k_beta
        phi_c, phi_rate = g["phi_cmd"], s.phi_rate_limit
        if self.ident is not None and self._rudders and s.slow_yaw:
            prior_dr = abs(sum(self.prior[self._reg_of_eff[k], 5] for k in self._rudders))
            if abs(sum(self.ident.theta[self._reg_of_eff[k], 5] for k in self._rudders)) < s.slow_yaw[2] * prior_dr:
                # yaw on the spool-lagged differential thrust alone: slower yaw loops, and shallower,
                # slower turns, whose yaw rate the thrust can follow before the sideslip diverges (the
                # guidance's heading loop at full gain sustains a 26 s heading-sideslip oscillation)
                k_r, k_b = s.slow_yaw[0], s.slow_yaw[1]
                phi_c = _clip(s.slow_turns[0] * phi_c, -s.slow_turns[1], s.slow_turns[1])
                phi_rate = s.slow_turns[2]
        phi_dot = _clip(s.k_phi * (phi_c - phi), -phi_rate, phi_rate)
        psi_dot = G0 * math.tan(phi) / vt
        p_c = phi_dot - psi_dot * st
        q_c = theta_dot * cf + psi_dot * sf * ct
        beta_c = self._beta_relief(m, est, avail)
        if piloted and abs(m["pilot_yaw"]) > s.pilot[3]:
            beta_c -= m["pilot_yaw"] * s.pilot[2]           # right pedal: nose right, the sideslip negative
        r_c = -theta_dot * sf + psi_dot * cf * ct + k_b * (rec.beta - beta_c)
        # no excitation without thrust margin (the engines' mean lever, not a differential): its drag
        # would cost a speed the engines cannot give back
        live = self.lever[~self._engine_out[self._eng_a]] if self.eng else self.lever
        exciting = self._exciting(t) and (live.size == 0 or float(live.mean()) < 0.85)
        if exciting:
            self.excited += dt
            ep, eq, er = self._rate_excitation(t)
            # roll and yaw are excited only with yaw margin left (not when the rudders hold an engine-out)
            lateral = 1.0 if self._rudder_used < 0.8 else 0.0
            p_c, q_c, r_c = p_c + lateral * ep, q_c + eq, r_c + lateral * er
        nu = np.array((s.k_rate[0], k_q, k_r)) * (np.array([p_c, q_c, r_c]) - om)
        # -- speed: thrust from the acceleration along the air path
        cnb_g = G0 * np.array([-st, sf * ct, cf * ct])
        a_air = math.cos(rec.alpha) * math.cos(rec.beta), math.sin(rec.beta), math.sin(rec.alpha) * math.cos(rec.beta)
        vdot = float(np.dot(rec.specific_force + cnb_g, a_air))
        e_v = g["speed_cmd"] - m["vcas"]
        vdot_c = s.k_speed * e_v + s.k_speed_i * self.i_speed
        thrust_now = float(est[self._eng_a].sum()) if self.eng else 0.0       # NumPy's sum (pairwise from 8)
        t_cmd = thrust_now + geo.mass * (vdot_c - vdot) / max(math.cos(rec.alpha), 0.5)
        n_eng = max(n_eng, 1)
        t_lo, t_hi = n_eng * self.engine_model.idle * self.tmax, n_eng * self.tmax
        if piloted:
            # the lever sets the total thrust; the allocation shares it (and its differential) out
            t_cmd = t_lo + (t_hi - t_lo) * _clip(m["pilot_thrust"], 0.0, 1.0)
        elif t_lo < t_cmd < t_hi or (t_cmd >= t_hi and e_v < 0) or (t_cmd <= t_lo and e_v > 0):
            self.i_speed = _clip(self.i_speed + e_v * dt, -200.0, 200.0)
        # -- inversion and allocation
        qs = qbar * geo.area
        ref = qs * np.array([geo.span, geo.chord, geo.span])
        B, v, base = self._inversion(m, rec, om, nu, pos, est, avail, ref, qs, t_cmd)
        # surfaces that are out hold their measured position (no command to chase)
        cmd = pos.copy()
        res = None
        free, B_free, lower, upper, preferred, effort = self._allocation_problem(
            avail, est, base, lo, hi, B, self._pref, self._pref_free, self._is_eng, self._effort, t_cmd / n_eng)
        if free.size:
            res = self.alloc.solve(B_free, v, lower, upper, preferred=preferred, effort=effort)
            u = base[free] + res.u
            if exciting:
                u = self._surface_excitation(t, B, free, u, lo[free], hi[free])
            cmd[free] = u
        self.cmd = cmd
        values = cmd.tolist()
        out = {name: values[k] for name, k in self._surface_commands}
        spool, idle, tmax = self.spool.tolist(), self.engine_model.idle, max(self.tmax, 1.0)
        for j, (name, k) in enumerate(self._engine_commands):
            target = (values[k] / tmax - idle) / (1.0 - idle)
            # lead on the spool's lag: the lever goes past the target by what the lag holds back
            lever = spool[j] + s.engine_lead * (target - spool[j])
            out[name] = self.lever[j] = _clip(lever, 0.0, 1.0)
        out["flap_cmd"], out["gear_cmd"] = g["flaps"], g["gear"]
        if self.stab and s.stabilizer_cutout:
            out["stab_cutout2"] = out["stab_cutout3"] = self.cut
        for k in ApproachGuidance.logs:
            out[k] = g[k]
        sf_ = res.shortfall.tolist() if res is not None else [0.0] * 4
        self._short_pitch = sf_[1]
        out.update(p_cmd=p_c, q_cmd=q_c, r_cmd=r_c, gamma_cmd=gamma_c, thrust_cmd=t_cmd,
                   shortfall_roll=sf_[0], shortfall_pitch=sf_[1], shortfall_yaw=sf_[2], shortfall_thrust=sf_[3],
                   effectors_failed=float(np.count_nonzero(failed) + np.count_nonzero(self._engine_out)),
                   stab_cut=self.cut, beta_cmd=self.beta_c, wind_n=float(rec.wind[0]), wind_e=float(rec.wind[1]),
                   nis=rec.nis)
        out["exciting"] = 1.0 if exciting else 0.0
        out["piloted"] = 1.0 if piloted else 0.0
        envd = self.envelope
        for name, key in zip(ENVELOPE_LOGS, ("min_speed", "max_climb", "bank_right", "bank_left")):
            out[name] = getattr(envd, key) if envd is not None else math.nan
        idn = self.ident
        if idn is not None:
            theta = idn.theta
            cached = self._id_values
            if cached is None or cached[0] is not theta:
                th = theta.tolist()           # Python floats: the same sums, without numpy scalars
                cached = self._id_values = (theta, {
                    f"id_{name}": float(sum(sg * th[r][out_j] for r, sg in zip(rows, signs)))
                    for name, (out_j, rows, signs) in self._id_logs.items()})
            out.update(cached[1])
        else:
            out.update(_NO_ID_LOGS)
        return out

    # -- the envelope of the identified aircraft -----------------------------
    def _find_envelope(self, t, m, rec, pos, avail):
        """The identified aircraft's envelope at the present height, speed and configuration.

        Each is kept in :attr:`envelopes` with what it was found from, ``(t, IdentifiedAircraft,
        height, true airspeed, alpha_max, turn flight-path angle, IdentifiedEnvelope)``, so that
        it can be compared with the failed aircraft's own (the same effectors, the true model).
        """
        from ..fdd.envelope import IdentifiedAircraft, identified_envelope

        surf = self.surf
        lo, hi = self._lower.copy(), self._upper.copy()
        for k, name in self._limit_idx:
            lo[k], hi[k] = max(lo[k], -m[name]), min(hi[k], m[name])
        if self.s.alpha_protection:
            fl, al = zip(*self.s.alpha_protection)
            a_max = float(np.interp(m["flaps"], fl, al))
        else:
            a_max = math.radians(12.0)
        em = self.engine_model
        ac = IdentifiedAircraft(self.ident.theta, self.geo, tuple(lo[surf]), tuple(hi[surf]), tuple(pos[surf]),
                                tuple(bool(a) for a in avail[surf]), em.max_thrust, em.idle,
                                tuple(bool(self._engine_out[k]) for k in self.eng))
        # the turns at the present flight-path angle if descending (a level turn is the harder one)
        vg = math.hypot(m["vn"], m["ve"])
        gamma = min(0.0, math.atan2(-m["vd"], max(vg, 1.0)))
        env = identified_envelope(ac, m["h"], max(rec.vt, 30.0), a_max, turn_gamma=gamma)
        self.envelopes.append((t, ac, m["h"], max(rec.vt, 30.0), a_max, gamma, env))
        return env

    # -- the identification phase --------------------------------------------
    def _exciting(self, t):
        """Inside the identification phase (FTCSettings.excitation) after the failure."""
        exc = self.s.excitation
        if not exc or self.plan.fault_time is None or self.ident is None:
            return False
        return self.plan.fault_time + exc[2] <= t <= self.plan.recovery_end - exc[3]

    def _identified(self, t):
        """After the identification phase (FTCSettings.excitation) of a failure."""
        exc = self.s.excitation
        if not exc or self.plan.fault_time is None:
            return False
        return t > self.plan.recovery_end - exc[3]

    def _rate_excitation(self, t):
        """Body-rate multisines: two sines an axis, at frequencies no other axis uses."""
        amp = self.s.excitation[0]
        t0 = self.plan.fault_time
        out = []
        for axis, (scale, f1, f2) in enumerate(_EXCITATION_RATES):
            tau = t - t0
            out.append(amp * scale * 0.5 * (math.sin(2 * math.pi * f1 * tau + 0.7 * axis)
                                             + math.sin(2 * math.pi * f2 * tau + 1.9 * axis)))
        return out

    def _surface_excitation(self, t, B, free, u, lo, hi):
        """Each free surface's own sine, projected on the null space of its moments (no net moment)."""
        # not the spoilers (one-sided, and their drag costs the speed a damaged aircraft may not have)
        surf = np.array([self.eff[k].kind == "surface" and not self.eff[k].name.startswith("spoiler")
                         for k in free])
        if surf.sum() <= 3:
            return u
        Bs = B[0:3, free][:, surf]
        if self._null is None or self._null[0] != tuple(free) or t - self._null[2] > 1.0:
            _, sv, vt = np.linalg.svd(Bs)
            rank = int(np.sum(sv > 1e-6 * sv[0]))
            self._null = (tuple(free), vt[rank:].T, t)
        N = self._null[1]
        if N.shape[1] == 0:
            return u
        tau = t - self.plan.fault_time
        k = np.arange(N.shape[1])
        s_t = np.sin(2 * math.pi * (0.21 + 0.097 * k) * tau + 1.3 * k)
        d = N @ s_t
        d *= self.s.excitation[1] / max(np.max(np.abs(d)), 1e-9)
        out = u.copy()
        out[surf] = np.minimum(np.maximum(u[surf] + d, lo[surf]), hi[surf])
        return out


    def _beta_relief(self, m, est, avail):
        """Sideslip command that unloads saturated rudders (FTCSettings.sideslip_relief)."""
        rate, limit = self.s.sideslip_relief
        used = [est[k] / max(m[self.eff[k].limit] if self.eff[k].limit else self.eff[k].upper, 1e-6)
                for k in self._rudders if avail[k]]
        self._rudder_used = max((abs(u) for u in used), default=0.0)
        push = 0.0
        if used:
            if min(used) > 0.9:
                push = -1.0          # rudder trailing edge left at its limit: more nose-left yaw wanted
            elif max(used) < -0.9:
                push = 1.0
        b = self.beta_c
        if push:
            b = _clip(b + push * rate * self.dt, -limit, limit)
        else:
            b = b - math.copysign(min(abs(b), rate * self.dt), b)
        self.beta_c = b
        return b

    def _effectiveness(self, theta, qs):
        """Virtual controls (Cl, Cm, Cn and the thrust, as coefficients) per unit of each effector
        (:func:`afcs.laws.ndi_kernels.effectiveness`)."""
        B = np.zeros((4, len(self.eff)))
        self._effectiveness_of(theta, self._surf_a, self._eng_a, qs, B)
        return B

    def _projected(self, theta):
        """The identified model the inversion uses, projected on what damage can do to the controls.

        An effector keeps the prior's zero on an axis it does not act on by
        its geometry (an elevator segment's roll), and elsewhere its
        effectiveness may fall to nothing (a lost fin) but neither change
        sign nor grow past 1.5 times the prior's: a fit of the dither
        between near-twin surfaces (the two rudders) cannot make one of them
        a new roll effector for the allocation to lean on.
        """
        # the identification replaces its theta when it fits (never writes into it): between two
        # fits (the law runs at twice the estimators' rate) the projection is the one made before
        cached = self._projection
        if cached is not None and cached[0] is theta and cached[1] is self.prior:
            return cached[2]
        th = np.where(self._acts, theta, self.prior)
        ctl = th[6:6 + len(self.surf), 3:6]
        p0 = self.prior[6:6 + len(self.surf), 3:6]
        th = th.copy()
        th[6:6 + len(self.surf), 3:6] = np.clip(ctl, np.minimum(0.0, 1.5 * p0), np.maximum(0.0, 1.5 * p0))
        th.flags.writeable = False
        self._projection = (theta, self.prior, th)
        return th

    def _inversion(self, m, rec, om, nu, pos, est, avail, ref, qs, t_cmd):
        """The allocation problem: ``(B, v, base)``, effectors at ``base + u`` with ``B u = v``.

        Parameters: measurements, reconstruction, corrected rates (rad/s), wanted
        angular accelerations (rad/s^2), measured and modelled effector positions,
        availability, the moment reference ``qbar S (b, c, b)``, ``qbar S`` and the
        thrust wanted (N).
        """
        raise NotImplementedError


class AdaptiveNDI(_FlightPathFTC):
    """Nonlinear dynamic inversion of the online-identified aerodynamic model.

    Parameters
    ----------
    plan : afcs.laws.transport.ApproachPlan
    trim : dict
        ``flaps`` (rad) and ``gear`` at the start.
    effectors : sequence of Effector
    geometry : afcs.fdd.aero_id.AircraftGeometry
    prior : numpy.ndarray
        A-priori model, (6 + surfaces + engines) x 6
        (:func:`afcs.fdd.aero_id.model_derivatives` of the intact aircraft).
    engines : EngineModel
    settings : FTCSettings, optional
    guidance : afcs.laws.transport.AutopilotSettings, optional
        Gains of the guidance (the baseline's, by default).
    """

    inversion = "adaptive"

    def _inversion(self, m, rec, om, nu, pos, est, avail, ref, qs, t_cmd):
        # what the state and the effectors that are not free give by the identified model is taken from
        # the moments wanted; the identified model predicts the moments at the free effectors' positions,
        # the projected one only gives the sensitivity about them (else the projection's difference, which
        # the fit explains the data with, would be a moment the inversion does not know of): one compiled
        # call (afcs.laws.ndi_kernels.adaptive_inversion)
        geo, theta = self.geo, self.ident.theta
        B, v = self._adaptive_inversion(theta, self._projected(theta), geo.inertia, nu, om, ref, rec.alpha, rec.beta,
                                        max(rec.vt, 30.0), geo.span, geo.chord, pos, self._surf_a, self._eng_a,
                                        self._reg_of_eff, avail, qs, t_cmd)
        return B, v, np.zeros(len(self.eff))


class IncrementalNDI(_FlightPathFTC):
    """Incremental nonlinear dynamic inversion: sensor-based, from the filtered angular acceleration.

    Parameters are those of :class:`AdaptiveNDI`; the a-priori model gives
    only the control effectiveness (with ``FTCSettings.identification`` the
    online-identified one does).
    """

    inversion = "incremental"

    def _inversion(self, m, rec, om, nu, pos, est, avail, ref, qs, t_cmd):
        geo = self.geo
        y, ydot = self.filt.step(np.concatenate([om, est]))
        omdot_f = ydot[0:3]
        pos_f = y[3:]
        J = geo.inertia
        dc = (J @ (nu - omdot_f)) / ref
        # with the online identification on, the identified effectiveness (projected on what damage
        # can do, as ANDI's); otherwise the a-priori one
        B = self._effectiveness(self.prior if self.ident is None else self._projected(self.ident.theta), qs)
        thrust_f = float(pos_f[self.eng].sum()) if self.eng else 0.0
        v = np.concatenate([dc, [(t_cmd - thrust_f) / qs]])
        return B, v, pos_f


__all__ = ["AdaptiveNDI", "ENVELOPE_LOGS", "Effector", "EngineModel", "EnvelopeProtection", "FTCSettings", "ID_LOGS",
           "IncrementalNDI", "PILOT_SIGNALS", "id_parameter"]
