"""Baseline flight control of a large transport (book ch. 7): yaw damper, autopilot, autothrottle.

The laws of the B747RECOVER model's baseline set, as a conventional analogue
autopilot would fly the RECOVER profile:

* :class:`YawDamper`: washed-out yaw rate to the series rudder command;
* :class:`Autopilot`: pitch attitude with stabiliser auto-trim, altitude hold
  and glideslope tracking; bank attitude, heading hold and localiser
  tracking; an autothrottle on calibrated airspeed. Its modes follow a
  :class:`ApproachPlan` (straight and level, right turn to an intercept
  heading, localiser then glideslope capture, final approach).

Sign conventions are the model's: elevator and aileron commands -1..1
(push and right wing down positive), the rudder positive trailing edge left
(nose left). All measurements are SI; angles in rad.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from functools import cached_property

from ..earth import radii_of_curvature
from ..errors import ParameterError
from ..lazy import module_on_first_use
from ..validation import check_numbers
from .base import Law, vector_step_of

#: Phase codes the autopilot logs (``phase``), in flight order.
PHASES = ("normal", "recovery", "straight-and-level", "turn", "localiser", "glideslope", "final")


@functools.cache
def stabiliser_limits():
    """The B747RECOVER's stabiliser travel, rad (low, high): the model's own limits,
    ``fcs/b747/stabilizer-min-rad`` and ``-max-rad`` of systems/B747RECOVER-controls.xml, read once."""
    from ..sim.failures import declared_value

    return tuple(declared_value("B747RECOVER-controls.xml", f"fcs/b747/stabilizer-{end}-rad") for end in ("min", "max"))


def _clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


# the compiled steps (afcs.laws.transport_kernels): numba's, loaded with the first law, not to list the scenarios
_kernels = module_on_first_use(".transport_kernels", __package__)


@dataclass(frozen=True)
class ApproachPath:
    """A runway's ILS geometry, on the WGS84 Earth.

    Deviations are computed in the tangent plane at the threshold, with the
    meridian and prime-vertical radii there, so that they hold over the
    tens of kilometres of an approach.

    Parameters
    ----------
    threshold_lat, threshold_lon : float
        Geodetic latitude and longitude of the threshold, rad.
    course : float
        Final approach course (runway heading, true), rad.
    glide_slope : float
        Glide path angle, rad.
    gs_offset : float
        Distance of the glideslope origin past the threshold, m (300 m: the
        usual siting, for a 15 m threshold crossing height at 3 deg).
    loc_offset : float
        Distance of the localiser antenna past the threshold, m (beyond the
        far end of the runway).
    threshold_height : float
        Height of the threshold above the terrain the run measures from, m.
    """

    threshold_lat: float
    threshold_lon: float
    course: float
    glide_slope: float = math.radians(3.0)
    gs_offset: float = 300.0
    loc_offset: float = 3600.0
    threshold_height: float = 0.0

    def offset(self, along, cross):
        """Latitude and longitude (rad) of the point `along` m before the threshold, `cross` m right."""
        c, s = math.cos(self.course), math.sin(self.course)
        north = -along * c - cross * s
        east = -along * s + cross * c
        r_m, r_n = radii_of_curvature(self.threshold_lat)
        lat = self.threshold_lat + north / r_m
        return lat, self.threshold_lon + east / (r_n * math.cos(0.5 * (lat + self.threshold_lat)))

    def deviations(self, lat, lon, h):
        """Along-track distance to the threshold, cross-track, localiser and glideslope deviations.

        Parameters
        ----------
        lat, lon : float
            Geodetic latitude and longitude, rad.
        h : float
            Height, m.

        Returns
        -------
        tuple
            ``(along, cross, loc, gs)``: along (m, positive before the
            threshold), cross (m, positive right of the course), localiser
            deviation (rad, positive right of the centreline as seen
            inbound), glideslope deviation (rad, positive above the path).
        """
        return _kernels().ils_deviations(float(lat), float(lon), float(h), *self._frame)

    @cached_property
    def _frame(self):
        """The arguments of afcs.laws.transport_kernels.ils_deviations after the position: the
        threshold, the course's cosine and sine, the radii at the threshold, the path's offsets."""
        r_m, r_n = radii_of_curvature(self.threshold_lat)
        return (float(self.threshold_lat), float(self.threshold_lon), math.cos(self.course), math.sin(self.course),
                float(r_m), float(r_n), float(self.loc_offset), float(self.gs_offset), float(self.glide_slope),
                float(self.threshold_height))


@dataclass
class ApproachPlan:
    """The RECOVER profile flown by the autopilot (times in s, SI values).

    Parameters
    ----------
    path : ApproachPath
    altitude : float
        Altitude held until the glideslope, m above the terrain.
    heading : float
        Heading of the straight-and-level leg, rad.
    cruise_speed, approach_speed : float
        Calibrated airspeeds, m/s, before and after the localiser capture.
    recovery_end : float
        Time the recovery phase ends and straight-and-level flight starts, s.
    fault_time : float or None
        Time of the failure (the normal phase ends), s.
    turn_cross_track : float
        Cross-track distance at which the right turn to the intercept heading
        starts, m (right of the course).
    intercept_angle : float
        Intercept angle to the localiser, rad.
    approach_flaps : float
        Flap setting selected at localiser capture, rad.
    configure_at : {"localiser", "glideslope"}
        When gear and approach flaps go out: at localiser capture (normal),
        or at glideslope capture, so that the level legs are flown clean
        (an engine-out approach: level flight with the gear down needs more
        thrust than the remaining engines give under the rudder's limit).
    """

    path: ApproachPath
    altitude: float
    heading: float
    cruise_speed: float
    approach_speed: float
    recovery_end: float
    fault_time: float | None = None
    turn_cross_track: float = 7000.0
    intercept_angle: float = math.radians(30.0)
    approach_flaps: float = math.radians(20.0)
    final_distance: float = 12000.0
    configure_at: str = "localiser"

    def __post_init__(self):
        if self.configure_at not in ("localiser", "glideslope"):
            raise ParameterError(f"configure_at {self.configure_at!r}: localiser or glideslope")


@dataclass
class AutopilotSettings:
    """Gains and limits of :class:`Autopilot` (SI; norm = command -1..1)."""

    rate_hz: float = 40.0
    k_theta: float = 4.0          # elevator norm per rad of pitch error
    k_q: float = 4.0              # elevator norm per rad/s of pitch rate
    k_trim: float = 0.01          # stabiliser rad/s per elevator norm (auto-trim)
    k_h: float = 0.0012           # pitch rad per m of height error
    k_hdot: float = 0.012         # pitch rad per m/s of climb-rate error
    k_hi: float = 0.0008          # pitch rad per (m/s s) of integrated climb-rate error
    theta_limits: tuple = (math.radians(-8.0), math.radians(15.0))
    hdot_limit: float = 12.0      # largest commanded climb or sink rate, m/s
    k_phi: float = 2.5            # wheel norm per rad of bank error
    k_p: float = 2.5              # wheel norm per rad/s of roll rate
    k_psi: float = 1.2            # bank rad per rad of heading error
    bank_limit: float = math.radians(25.0)
    k_loc: float = 0.0025         # track rad per m of cross-track
    k_locdot: float = 0.04        # track rad per m/s of cross-track rate
    k_v: float = 0.04             # throttle per m/s of speed error
    k_vi: float = 0.004           # throttle per (m/s s)
    k_gs: float = 0.05            # climb rate (m/s) per m of height error from the glide path

    def __post_init__(self):
        check_numbers(self)


class YawDamper(Law):
    """Washed-out yaw rate to the series rudder: ``delta = k s tau/(tau s + 1) r``.

    One formula, :func:`afcs.laws.transport_kernels.yaw_damper_native`, for its
    interpreted step and inside a compiled segment. The gain, washout, limit
    and rate are read at every interpreted step, and at the start of every
    compiled call.

    Parameters
    ----------
    gain : float
        Rudder (rad) per yaw rate (rad/s); positive: a yaw to the right
        gives trailing-edge-left rudder.
    washout : float
        Washout time constant, s (lets steady turns through).
    limit : float
        Authority, rad.
    rate_hz : float
        Law rate, Hz.
    """

    measures = ("r",)
    commands = ("yaw_damper_cmd",)

    def __init__(self, gain=1.5, washout=3.0, limit=math.radians(6.0), rate_hz=40.0):
        import numpy as np

        self.gain, self.washout, self.limit, self.rate_hz = gain, washout, limit, rate_hz
        # the washout's low-pass (rad/s), the parameters as the compiled step reads them, and the
        # interpreted step's measurement and command
        self._st, self._par, self._io = np.zeros(1), np.zeros(4), np.zeros(2)

    def reset(self, t0, measurements):
        self._st[0] = measurements["r"]

    def _params(self):
        p = self._par
        p[0], p[1], p[2], p[3] = self.gain, self.washout, self.limit, self.rate_hz
        return p

    def native_step(self, steps=1):
        """:meth:`step_vector` compiled: ``(afcs.laws.transport_kernels.yaw_damper_native, its arrays)``,
        the gain, washout, limit and rate as they are now."""
        return _kernels().yaw_damper_native, (self._st, self._params())

    def step(self, t, measurements):
        return {"yaw_damper_cmd": YawDamper.step_vector(self, t, (measurements["r"],))[0]}

    @vector_step_of(step)
    def step_vector(self, t, v):
        """:meth:`step` on a sequence: the yaw rate (rad/s) in, the rudder command (rad) out, as a
        1-tuple. What a Simulation calls."""
        io = self._io
        io[0] = v[0]
        _kernels().yaw_damper_native(io[0:1], io[1:2], t, self._st, self._params())
        return (float(io[1]),)


class ApproachGuidance:
    """The RECOVER profile's phase logic and targets: what to fly, not how.

    Shared by the baseline :class:`Autopilot` and the fault-tolerant laws
    (:mod:`afcs.laws.ndi`): the phase, the heading and bank to fly (heading
    hold, right turn, localiser as a ground-track demand corrected by the
    measured drift), the climb rate (altitude hold or glideslope), the
    calibrated airspeed, and flaps and gear.

    The arithmetic is compiled
    (:func:`afcs.laws.transport_kernels.approach_guidance`); the plan and the
    settings are read at :meth:`reset`.

    Parameters
    ----------
    plan : ApproachPlan
    settings : AutopilotSettings
        The guidance gains (``k_h``, ``k_hdot``, ``k_psi``, ``bank_limit``,
        ``k_loc``, ``k_locdot``, ``k_gs``, ``hdot_limit``).
    flaps, gear : float
        Settings at the start (rad, 0..1).

    Attributes
    ----------
    events : dict
        Phase name -> time it was first entered (s), in flight order; one
        dict per run (:meth:`reset` makes a new one), filled in as the run
        goes.
    """

    measures = ("lat", "lon", "h", "vground", "vn", "ve", "psi")
    logs = ("phase", "phi_cmd", "heading_cmd", "height_cmd", "speed_cmd", "hdot_cmd",
            "along_m", "cross_m", "loc_dev", "gs_dev")
    #: The keys of :meth:`update`'s dict, in the order the compiled guidance returns them.
    targets = ("phase", "heading_cmd", "phi_cmd", "hdot_cmd", "height_cmd", "speed_cmd", "flaps", "gear",
               "along_m", "cross_m", "loc_dev", "gs_dev")

    def __init__(self, plan, settings, flaps, gear):
        self.plan, self.s = plan, settings
        self.flaps0, self.gear0 = flaps, gear
        self.events = {}
        _kernels()                                      # loaded with the law, not at a run's first step

    def reset(self, t0, m):
        import numpy as np

        names = _kernels().GUIDANCE_STATE
        self._first = names.index("entered_normal")
        st = np.full(len(names), math.nan)
        st[[names.index(n) for n in ("phase", "hold_heading", "flaps", "gear")]] = (
            PHASES.index("normal"), m["psi"], self.flaps0, self.gear0)
        st[self._first] = t0
        self._state, self._par = st, self._params()
        self._noted = PHASES.index("normal")         # the last phase whose entry is in events
        self.events = {"normal": t0}

    def _params(self):
        """The compiled guidance's parameters (layout: afcs.laws.transport_kernels.GUIDANCE_PARAMS)."""
        import numpy as np

        plan, s, path = self.plan, self.s, self.plan.path
        lat0, lon0, cos_c, sin_c, r_m, r_n = path._frame[:6]
        vals = {"threshold_lat": lat0, "threshold_lon": lon0, "course": path.course, "cos_course": cos_c,
                "sin_course": sin_c, "r_m": r_m, "r_n": r_n, "loc_offset": path.loc_offset,
                "gs_offset": path.gs_offset, "glide_slope": path.glide_slope,
                "tan_glide_slope": math.tan(path.glide_slope), "threshold_height": path.threshold_height,
                "altitude": plan.altitude, "heading": plan.heading, "cruise_speed": plan.cruise_speed,
                "approach_speed": plan.approach_speed, "recovery_end": plan.recovery_end,
                "has_fault": float(plan.fault_time is not None),
                "fault_time": math.nan if plan.fault_time is None else plan.fault_time,
                "turn_cross_track": plan.turn_cross_track, "intercept_angle": plan.intercept_angle,
                "approach_flaps": plan.approach_flaps, "final_distance": plan.final_distance,
                "configure_at_localiser": float(plan.configure_at == "localiser"),
                **{n: getattr(s, n) for n in ("k_h", "k_hdot", "k_psi", "bank_limit", "k_loc", "k_locdot", "k_gs",
                                              "hdot_limit")}}
        return np.array([vals[n] for n in _kernels().GUIDANCE_PARAMS], dtype=float)

    def _value(self, name):
        return float(self._state[_kernels().GUIDANCE_STATE.index(name)])

    def _set(self, name, value):
        self._state[_kernels().GUIDANCE_STATE.index(name)] = value

    @property
    def phase(self):
        """The current phase, one of :data:`PHASES`."""
        return PHASES[int(self._value("phase"))]

    @property
    def hold_heading(self):
        """Heading held in the normal and recovery phases (the heading at reset), rad."""
        return self._value("hold_heading")

    @hold_heading.setter
    def hold_heading(self, value):
        self._set("hold_heading", float(value))

    @property
    def flaps(self):
        """Flap setting asked for, rad."""
        return self._value("flaps")

    @property
    def gear(self):
        """Gear asked for, 0 (up) .. 1 (down)."""
        return self._value("gear")

    def _note(self, phase):
        """Copy into :attr:`events` the entry times of the phases entered since the last note.

        Called when the phase differs from the one last noted (rarely: a handful of times a
        run); each phase's first entry time is kept, and the phases entered in one step are
        added in flight order, the order they were entered in.
        """
        st, first = self._state, self._first
        # by entry time (those of one step in flight order): a compiled segment notes after many steps
        entered = sorted((float(st[first + i]), i) for i in range(len(PHASES)) if not math.isnan(st[first + i]))
        for t, i in entered:
            self.events.setdefault(PHASES[i], t)
        self._noted = int(phase)

    def update(self, t, m, dt):
        """Targets at `t` from measurements `m`, for a law stepping every `dt` s.

        Returns
        -------
        dict
            ``phase`` (index in :data:`PHASES`), ``heading_cmd``, ``phi_cmd``
            (rad), ``hdot_cmd`` (m/s), ``height_cmd`` (m), ``speed_cmd``
            (calibrated, m/s), ``flaps`` (rad), ``gear``, and the path
            deviations ``along_m``, ``cross_m``, ``loc_dev``, ``gs_dev``.
        """
        res = _kernels().approach_guidance(
            self._state, self._par, float(t), float(m["lat"]), float(m["lon"]), float(m["h"]),
            float(m["vground"]), float(m["vn"]), float(m["ve"]), float(m["psi"]))
        if res[0] != self._noted:
            self._note(res[0])
        return dict(zip(ApproachGuidance.targets, res))


def _autopilot_commands(engines):
    return ("elevator_cmd", "aileron_cmd", "stabilizer_cmd", "flap_cmd", "gear_cmd") + \
        tuple(f"throttle{n}" for n in engines)


class Autopilot(Law):
    """Pitch, roll, altitude, heading, localiser, glideslope and autothrottle on a plan.

    The phase logic and targets are :class:`ApproachGuidance`'s; this law
    closes them with a conventional autopilot: climb-rate error to pitch
    attitude (PI), pitch attitude and rate to the column with stabiliser
    auto-trim, bank to the wheel, and an autothrottle on calibrated airspeed.
    The guidance and the loops are one compiled step
    (:func:`afcs.laws.transport_kernels.autopilot`); the plan, trim and
    settings are read at :meth:`reset`.

    Parameters
    ----------
    plan : ApproachPlan
    trim : dict
        Starting commands (SI): ``stabilizer``, ``throttle``, ``flaps``,
        ``gear`` from the trim the run starts at.
    settings : AutopilotSettings, optional
    engines : tuple of int
        Engines whose levers it moves.
    """

    measures = ("lat", "lon", "h", "hdot", "vcas", "vground", "vn", "ve", "theta", "phi", "psi", "p", "q", "r")
    #: The commands of the four-engine default; an instance's name its own engines' levers.
    commands = _autopilot_commands((1, 2, 3, 4))
    logs = ("phase", "theta_cmd", "phi_cmd", "heading_cmd", "height_cmd", "speed_cmd",
            "along_m", "cross_m", "loc_dev", "gs_dev")

    def __init__(self, plan, trim, settings=None, engines=(1, 2, 3, 4)):
        self.plan, self.trim = plan, dict(trim)
        self.s = settings or AutopilotSettings()
        self.rate_hz = self.s.rate_hz
        self.engines = tuple(engines)
        self.commands = _autopilot_commands(self.engines)
        self.guidance = ApproachGuidance(plan, self.s, self.trim["flaps"], self.trim["gear"])

    @property
    def events(self):
        """Phase -> entry time, s (the phases a compiled segment entered noted first)."""
        g = self.guidance
        if hasattr(g, "_state"):            # (after a reset; a phase left again inside a segment too)
            g._note(g._value("phase"))
        return g.events

    def reset(self, t0, m):
        import numpy as np

        k, s = _kernels(), self.s
        self.guidance.reset(t0, m)
        state = {"i_hdot": 0.0, "i_speed": 0.0, "stabilizer": self.trim["stabilizer"], "theta0": m["theta"]}
        self._state = np.array([state[n] for n in k.AUTOPILOT_STATE], dtype=float)
        par = {"dt": 1.0 / s.rate_hz, "theta_lo": s.theta_limits[0], "theta_hi": s.theta_limits[1],
               "stab_lo": stabiliser_limits()[0], "stab_hi": stabiliser_limits()[1], "throttle0": self.trim["throttle"],
               **{n: getattr(s, n) for n in ("k_theta", "k_q", "k_trim", "k_hdot", "k_hi", "k_phi", "k_p", "k_v",
                                             "k_vi")}}
        self._par = np.array([par[n] for n in k.AUTOPILOT_PARAMS], dtype=float)
        # what step_vector passes, looked up once: its call costs about as much as the arithmetic
        self._kernel = k.autopilot
        self._arrays = (self.guidance._state, self.guidance._par, self._state, self._par)
        self._levers = len(self.engines)

    def step(self, t, m):
        out = Autopilot.step_vector(self, float(t), [float(m[n]) for n in Autopilot.measures])
        return dict(zip(self.commands + Autopilot.logs, out))

    @vector_step_of(step)
    def step_vector(self, t, v):
        """:meth:`step` on a sequence: the measurements in :attr:`measures` order in, the commands
        then the logs (:attr:`commands` + :attr:`logs` order) out. What a Simulation calls."""
        res = self._kernel(*self._arrays, t, *v)
        if res[6] != self.guidance._noted:               # a phase was entered: its time goes to events
            self.guidance._note(res[6])
        return res[:5] + (res[5],) * self._levers + res[6:]

    def native_step(self, steps=1):
        """:meth:`step_vector` compiled: ``(afcs.laws.transport_kernels.autopilot_native, its arrays)``
        (:attr:`events` notes the phases it entered when read)."""
        return _kernels().autopilot_native, self._arrays


__all__ = ["ApproachGuidance", "ApproachPath", "ApproachPlan", "Autopilot", "AutopilotSettings", "PHASES", "YawDamper"]
