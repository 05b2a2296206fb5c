"""The GARTEUR RECOVER flight scenario on the B747RECOVER model (book ch. 7, Fig. 11).

Normal flight, a failure, recovery, straight and level flight, a right turn
to intercept the localiser, localiser and glideslope capture and the final
approach to runway 27 at Amsterdam, with a sudden crosswind (the low-altitude
windshear of the benchmark) just before the threshold. Each phase gets a
verdict from :data:`afcs.assess.recover.RECOVER_CRITERIA`.

Geometry: the threshold of runway 27 is placed at the model's default
location (the Schiphol reference point, an approximation), final approach
course 267 deg true (runway 09/27's orientation, approximate), glide path
3 deg; the run starts 40 km east of the threshold along the extended
centreline and 22 km north of it, heading south at 3,000 ft.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..assess import evaluate
from ..assess.criteria import Criterion
from ..assess.recover import RECOVER_CRITERIA, phase_metrics, phase_windows
from ..errors import ParameterError
from ..laws.transport import PHASES, ApproachPath, ApproachPlan, Autopilot, YawDamper
from ..sim.events import Event
from ..sim.conditions import Condition, LoadLimit
from ..sim.results import SimResult
from ..units import FT, KT, LB, LBF
from .base import NAV_ONLY, Parameter, Scenario, ScenarioResult, navigation_parameters

COURSE = math.radians(267.0)
START_ALONG, START_CROSS = 40000.0, 22000.0

#: Failure scenarios: name -> (failure channel values, description).
FAILURES = {
    "flight1862": ({"failures/engine[3]/separated": 1, "failures/engine[4]/separated": 1,
                    "failures/hydraulics[3]/lost": 1, "failures/hydraulics[4]/lost": 1,
                    "failures/wing-right/leading-edge-damage": 1},
                   "Flight 1862: engines 3 and 4 separate, hydraulics 3 and 4 lost, right-wing damage"),
    "rudder-runaway": ({"failures/rudder-upper/runaway": 1},
                       "upper rudder runs away to its blow-down limit, trailing edge left"),
    "stabiliser-runaway": ({"failures/stabilizer/runaway": -1},
                           "stabiliser runs away at its trim rate to the nose-up limit"),
    "elevator-jam": ({f"failures/elevator-{s}/stuck": 1 for s in
                      ("left-inboard", "left-outboard", "right-inboard", "right-outboard")},
                     "all four elevator segments jam where they are"),
    "aileron-stuck": ({"failures/aileron-left-inboard/stuck": 1, "failures/aileron-left-outboard/stuck": 1},
                      "left inboard and outboard ailerons stuck where they are"),
    "vertical-tail-loss": ({"failures/vertical-tail/lost": 1}, "the fin and both rudders are lost"),
}

CONTROL_SETS = ("baseline", "andi", "indi")

#: The identified parameters each failure changes (afcs.laws.ndi.ID_LOGS): their convergence is the
#: identification's headline number.
FAILURE_PARAMETERS = {"flight1862": ("Cl0", "Cn0"),
                      "vertical-tail-loss": ("Cn_beta", "Cn_r", "Cn_dr", "CY_beta")}

#: Failures whose approach is flown clean until the glideslope: with two engines on one side
#: level flight with the gear down needs more thrust than the rudder's limit lets them give
#: (trim analysis in docs/scenarios/recover.md).
CONFIGURE_AT = {"flight1862": "glideslope"}


def empty_weight(model):
    """Operating empty mass of the compiled B747RECOVER (no fuel, no payload), kg."""
    p = model.p0(**{"inertia/fuel-lbs": 0.0, "inertia/payload-lbs": 0.0})
    return float(model.output_function(["inertia/weight-lbs"])(model.x0(h=1000.0), model.u0(), p)) / (LBF / LB)


def loading(weight, payload=None, model=None):
    """Payload and fuel parameters (SI) for an all-up weight, intact aircraft.

    The operating empty weight, the default payload and the fuel capacity are
    read from the compiled model (aircraft/B747RECOVER), not copied here.

    Parameters
    ----------
    weight : float
        All-up weight, kg.
    payload : float, optional
        Payload, kg; the model's default otherwise.
    model : afcs.model.Model, optional
        The compiled B747RECOVER.
    """
    from ..model import load

    m = model or load("B747RECOVER")
    g = LBF / LB                                 # N per kg of weight, as the model's lbs
    fuel_var, pay_var = m.variables["inertia/fuel-lbs"], m.variables["inertia/payload-lbs"]
    empty = empty_weight(m)
    pay = pay_var.default / g if payload is None else payload
    fuel = weight - empty - pay
    if not 0.0 <= fuel * g <= fuel_var.upper:
        raise ParameterError(f"weight {weight / 1000:.1f} t needs {fuel:.0f} kg of fuel: outside "
                             f"0-{fuel_var.upper / g:.0f} kg")
    return {"inertia/fuel-lbs": fuel * g, "inertia/payload-lbs": pay * g}


#: Engine ratings of the B747RECOVER, as fractions of TOGA thrust (systems/B747RECOVER-engines.xml).
RATINGS = {"toga": None, "mct": "propulsion/b747/mct-fraction", "max-cruise": "propulsion/b747/max-cruise-fraction"}


def rating_throttle(rating, model=None):
    """Throttle (fcs/throttle-cmd-norm, 0 idle .. 1 TOGA) that gives an engine rating's thrust.

    Parameters
    ----------
    rating : str
        ``"toga"``, ``"mct"`` (maximum continuous, also the maximum climb thrust
        at altitude) or ``"max-cruise"``.
    model : afcs.model.Model, optional
        The compiled B747RECOVER.
    """
    from ..model import load

    if rating not in RATINGS:
        raise ParameterError(f"unknown rating {rating!r}: one of {', '.join(RATINGS)}")
    if RATINGS[rating] is None:
        return 1.0
    m = model or load("B747RECOVER")
    idle = m.declared_value("propulsion/b747/idle-fraction")
    return (m.declared_value(RATINGS[rating]) - idle) / (1.0 - idle)


def cruise_ceiling(weight, mach, rating="mct", climb_rate=0.0, payload=None, model=None, params=None):
    """Thrust-limited ceiling of the intact B747RECOVER at a weight and Mach number.

    The highest altitude at which the model trims in a steady climb at
    `climb_rate` (level flight by default) with the four throttles at most at
    `rating` (:func:`rating_throttle`), standard day, CG at 25 % MAC.

    Parameters
    ----------
    weight : float
        All-up weight, kg.
    mach : float
    rating : str
        ``"mct"`` (default), ``"max-cruise"`` or ``"toga"``.
    climb_rate : float
        Residual rate of climb, m/s (1.524 m/s = 300 ft/min, the margin of
        BADA's and the airlines' "maximum altitude").
    payload : float, optional
        Payload, kg (see :func:`loading`).
    model : afcs.model.Model, optional
    params : dict, optional
        More parameters (SI), e.g. another take-off rating.

    Returns
    -------
    afcs.model.performance.Ceiling
        ``.altitude`` (height, m; :func:`afcs.model.performance.pressure_altitude`
        converts), ``.trim`` and ``.throttle`` at the ceiling.

    Examples
    --------
    >>> c = cruise_ceiling(300e3, 0.84)                 # doctest: +SKIP
    >>> round(c.altitude / 0.3048)                       # doctest: +SKIP
    """
    from ..model import load
    from ..model.performance import ceiling

    m = model or load("B747RECOVER")
    p = {**loading(weight, payload=payload, model=m), **(params or {})}
    return ceiling(m, mach, rating_throttle(rating, m), params=p, climb_rate=climb_rate)


#: The profile's start: 3,000 ft, flaps 10 (SI).
START_HEIGHT, START_FLAPS = 3000.0 * FT, math.radians(10.0)


def start_trim(model, weight_t, cruise_kias, cg_fore=0.5):
    """The trim the RECOVER profile starts from: straight and level at 3,000 ft heading south, flaps 10,
    at `cruise_kias` (kt) and `weight_t` (t), the payload's fore share `cg_fore`."""
    from ..model import trim
    from ..model.trim import Condition as TrimCondition, true_airspeed

    lat0, lon0 = approach_path().offset(START_ALONG, START_CROSS)
    return trim(model, TrimCondition(
        airspeed=true_airspeed(START_HEIGHT, kcas=cruise_kias), altitude=START_HEIGHT, heading=math.pi,
        lat=lat0, lon=lon0,
        params={**loading(weight_t * 1000.0, model=model), "fcs/flap-cmd-deg": START_FLAPS,
                "inertia/payload-fore-fraction": cg_fore}))


def start_commands(trim, flaps=START_FLAPS):
    """The commands the profile's laws start from (SI): the trim's stabiliser and throttle (the pilot
    model's thrust lever at the throttle's), `flaps`, the gear up."""
    u = trim.inputs
    return {"stabilizer": u["fcs/stabilizer-cmd-deg"], "throttle": u["fcs/throttle-cmd-norm[1]"],
            "thrust": u["fcs/throttle-cmd-norm[1]"], "flaps": flaps, "gear": 0.0}


def profile_plan(cruise_kias, approach_kias, recovery_end, **more):
    """The profile's :class:`afcs.laws.transport.ApproachPlan`: from 3,000 ft heading south to runway 27,
    at `cruise_kias` and then `approach_kias` (kt), the recovery phase ending at `recovery_end` (s);
    `more` its other fields (``fault_time``, ``configure_at``)."""
    return ApproachPlan(path=approach_path(), altitude=START_HEIGHT, heading=math.pi, cruise_speed=cruise_kias * KT,
                        approach_speed=approach_kias * KT, recovery_end=recovery_end, **more)


def approach_path():
    """The runway 27 geometry: threshold at the model's default location (Schiphol)."""
    from ..vehicles import get_vehicle

    lat, lon = get_vehicle("B747RECOVER").location
    return ApproachPath(threshold_lat=math.radians(lat), threshold_lon=math.radians(lon), course=COURSE)


@dataclass
class _Reached(Condition):
    """Stop when the along-track distance to the threshold falls below `along`."""

    path: ApproachPath = None
    along: float = 0.0
    label: str = "threshold"
    signals: tuple = ("lat", "lon", "h")
    name = "reached"

    #: Half the latitude band of the sample envelope, rad (about 55 km each side of the threshold).
    BAND = math.radians(0.5)

    def check(self, t, values):
        a, _, _, _ = self.path.deviations(values["lat"], values["lon"], values["h"])
        if a <= self.along:
            return f"{self.label}: {a:.0f} m before the threshold at t = {t:.2f} s"
        return None

    def sample_envelope(self):
        """Where a sample cannot be at or past the stop: the latitude within :attr:`BAND` of the
        threshold's, and the longitude beyond the bound that keeps the along-track distance above
        `along` over the whole band; None for a course within 30 deg of north or south, along which
        the longitude says little (then every sample is checked).

        In the threshold's tangent plane (:func:`afcs.laws.transport_kernels.ils_deviations`) the
        along-track distance is ``-(dx cos c + dy sin c)``, ``dx = dlat r_m``, ``dy = dlon r_n cos(mid)``
        with ``mid`` the mean latitude: over the band ``dx cos c`` is at most ``|cos c| r_m BAND`` and
        ``cos(mid)`` at least ``cos(|lat0| + BAND / 2)``; a metre is added for rounding.
        """
        lat0, lon0, cos_c, sin_c, r_m, r_n = self.path._frame[:6]
        s = -sin_c                              # along grows with dy times s
        if abs(s) < 0.5:
            return None
        band = self.BAND
        d = (self.along + abs(cos_c) * r_m * band + 1.0) / abs(s)     # |dy| beyond which along > `along`
        c_min = math.cos(abs(lat0) + 0.5 * band)
        dlon = d / (r_n * c_min) if d > 0.0 else d / r_n
        lon = (lon0 + dlon, math.inf) if s > 0.0 else (-math.inf, lon0 - dlon)
        return {"lat": (lat0 - band, lat0 + band), "lon": lon}


#: Turbulence levels of MIL-F-8785C (3.7.2): the wind speed at 20 ft (kt) that sets the intensity
#: below 1,000 ft, and the probability-of-exceedance curve above 2,000 ft as JSBSim indexes it
#: (3: 1e-2, light; 4: 1e-3, moderate; 6: 1e-5, severe); JSBSim's milspec model blends between.
TURBULENCE = {"none": None, "light": (15.0, 3), "moderate": (30.0, 4), "severe": (45.0, 6)}


#: Parameters only the fault-tolerant laws use.
_FTC_ONLY = ("allocation", "identification", "seed", "sensor_noise", "sensor_bias", "sensor_delay", "sensors_lost",
             "protection", "bank_margin_deg")


class RecoverScenario(Scenario):
    """The RECOVER profile with the baseline laws, one failure (or none)."""

    vehicle = "B747RECOVER"
    failure = None
    parameters = (
        Parameter("control", "baseline", "law set: " + ", ".join(CONTROL_SETS)),
        Parameter("weight_t", 328.85, "all-up weight before any failure (Flight 1862: 725,000 lb)", "t",
                  220.0, 350.0),
        Parameter("fault_time", 20.0, "time of the failure", "s", 1.0, 300.0),
        Parameter("recovery_s", 60.0, "length of the recovery phase", "s", 10.0, 300.0),
        Parameter("cruise_kias", 210.0, "speed before the localiser", "kt", 160.0, 300.0),
        Parameter("approach_kias", 170.0, "approach speed (flaps 20, gear down)", "kt", 140.0, 230.0),
        Parameter("configure_at", "", "when gear and approach flaps go out: localiser or glideslope "
                  "(default: glideslope for the engine-out failure, localiser otherwise)"),
        Parameter("windshear_mps", 8.0, "crosswind step near the threshold, towards the right of the course (negative: left)", "m/s", -25.0, 25.0),
        Parameter("windshear_along_m", 2000.0, "distance before the threshold where it starts", "m",
                  200.0, 10000.0),
        Parameter("cg_fore", 0.5, "share of the payload on its fore point: sets the CG (0.5: 0.5 % MAC aft of "
                  "25 %; each 0.1 moves it 1.05 ft per 100,000 lb of payload over the all-up weight)", "1", 0.0, 1.0),
        Parameter("wind_mps", 0.0, "steady wind on the approach, from the approach distance on", "m/s", 0.0, 25.0),
        Parameter("wind_from_deg", 270.0, "where that wind blows from, true (270: down runway 27)", "deg",
                  0.0, 360.0),
        Parameter("turbulence", "none", "Dryden turbulence on the approach (MIL-F-8785C, JSBSim's milspec model): "
                  "none, light, moderate or severe"),
        Parameter("turbulence_seed", 0, "seed of the turbulence", "", 0, 2**31 - 1),
        Parameter("approach_along_m", 30000.0, "distance before the threshold where the approach's wind and "
                  "turbulence begin", "m", 2500.0, 60000.0),
        Parameter("duration", 900.0, "longest run", "s", 60.0, 3000.0),
        Parameter("allocation", "qp", "control allocation of the fault-tolerant laws: qp or rpi"),
        Parameter("identification", "", "online identification of the fault-tolerant laws: on or off "
                  "(default: on for andi, which inverts it; off for indi, which then inverts the a-priori "
                  "control effectiveness, and on it the identified one)"),
        Parameter("seed", 0, "seed of the sensor noise and biases (fault-tolerant laws)", "", 0, 2**31 - 1),
        Parameter("sensor_noise", 1.0, "scale of the sensors' noise (0: none)", "", 0.0, 10.0),
        Parameter("sensor_bias", 1.0, "scale of the sensors' biases (0: none)", "", 0.0, 10.0),
        Parameter("sensor_delay", 1.0, "scale of the sensors' delays (0: none)", "", 0.0, 10.0),
        Parameter("sensors_lost", "", "sensor groups left out, comma-separated (e.g. airdata)"),
        Parameter("protection", "on", "envelope protection from the identified model (fault-tolerant laws "
                  "that identify): on or off"),
        Parameter("bank_margin_deg", 5.0, "the protection's bank margin inside the identified envelope", "deg",
                  0.0, 60.0),
        Parameter("pilot", "none", "who flies the profile: none (the laws' own guidance) or model (a "
                  "crossover-model pilot: alone on the controls with the baseline, through the law's pilot inputs "
                  "with andi or indi)"),
        Parameter("pilot_delay_s", 0.3, "the pilot model's effective time delay", "s", 0.0, 1.0),
        Parameter("pilot_remnant", 0.0, "the pilot model's remnant, RMS share of each control's travel", "1",
                  0.0, 0.5),
        Parameter("pilot_seed", 0, "seed of the pilot model's remnant", "", 0, 2**31 - 1),
        *navigation_parameters("the law set"),
    )

    def simulate(self, params, progress=None):
        import pandas as pd

        from ..model import load
        from ..sim.simulation import Simulation

        from .recover_pilot import PILOT_ONLY

        if params["control"] not in CONTROL_SETS:
            raise ParameterError(f"control {params['control']!r}: known {', '.join(CONTROL_SETS)}")
        if params["pilot"] not in ("none", "model"):
            raise ParameterError(f"pilot {params['pilot']!r}: none or model")
        if params["pilot"] == "none":
            self.refuse_unused(params, PILOT_ONLY, "the pilot model (-p pilot=model)")
        if params["nav"] not in ("truth", "ins"):
            raise ParameterError(f"nav {params['nav']!r}: truth or ins")
        if params["nav"] == "truth":
            self.refuse_unused(params, NAV_ONLY, "the navigation solution (-p nav=ins)")
        if params["control"] == "baseline":
            # the baseline laws fly with no allocation or identification: an option of the
            # fault-tolerant laws given to them would be silently ignored
            self.refuse_unused(params, _FTC_ONLY, "the fault-tolerant laws (-p control=andi or indi), not of "
                                                  "the baseline")
        flaps0 = START_FLAPS
        model = load(self.vehicle)
        tr = start_trim(model, params["weight_t"], params["cruise_kias"], params["cg_fore"])
        fault_time = params["fault_time"] if self.failure else None
        configure = params["configure_at"] or CONFIGURE_AT.get(self.failure, "localiser")
        plan = profile_plan(params["cruise_kias"], params["approach_kias"], params["fault_time"] + params["recovery_s"],
                            fault_time=fault_time, configure_at=configure)
        sim = Simulation(self.vehicle, dt=1.0 / 120.0)
        sim.set_trim(tr)
        self._ident_context = None
        start = start_commands(tr, flaps0)
        self.pilot = None
        if params["control"] == "baseline":
            yd = YawDamper()
            sim.add_law(yd)
            if params["pilot"] == "model":
                ap = self.pilot = self._pilot_model(params, tr, plan, start, "direct", yaw_damper=yd)
            else:
                ap = Autopilot(plan, start)
            sim.add_law(self._on_navigation(ap, params) if params["nav"] == "ins" else ap)
        else:
            ap = self._ftc_law(params, model, tr, plan, flaps0, sim)
            if params["pilot"] == "model":
                # briefed to keep off the controls while the law flies its identification manoeuvre and
                # the aircraft settles after it (to the end of the recovery phase, judged on its last 10 s)
                exc = ap.s.excitation
                off = ((plan.fault_time + exc[2], plan.recovery_end),) \
                    if exc and ap.ident is not None and plan.fault_time is not None else ()
                self.pilot = self._pilot_model(params, tr, plan, start, "ftc", ftc=ap.s, hands_off=off)
                sim.add_law(self.pilot)
        sim.add_condition(LoadLimit(min_nz=-0.5, max_nz=2.5))
        if self.failure:
            sim.add_event(Event(params["fault_time"], dict(FAILURES[self.failure][0]), label=self.failure))
        if params["turbulence"] not in TURBULENCE:
            raise ParameterError(f"turbulence {params['turbulence']!r}: one of {', '.join(TURBULENCE)}")
        sim.set("atmosphere/randomseed", float(params["turbulence_seed"]))
        sim.add_condition(_Reached(path=plan.path, along=0.0, label="threshold"))
        # the approach's weather and the windshear, each where its distance is reached
        stages = [(params["windshear_along_m"], "windshear", self._windshear)]
        if params["wind_mps"] > 0.0 or params["turbulence"] != "none":
            stages.append((params["approach_along_m"], "approach weather", self._approach_weather))
        stages.sort(key=lambda st: -st[0])
        reached = {label: _Reached(path=plan.path, along=along, label=label) for along, label, _ in stages}
        for cond in reached.values():
            sim.add_condition(cond)
        parts = [sim.run(params["duration"], record_hz=10.0, progress=progress)]
        while True:
            label = next((lb for lb in reached if parts[-1].reason.startswith(lb)), None)
            if label is None:
                break
            sim.remove_condition(reached.pop(label))
            setter = next(fn for _, lb, fn in stages if lb == label)
            values = setter(sim, plan.path, params)
            parts[-1].events.append(Event(parts[-1].t_end, values, label=label))
            rest = params["duration"] - parts[-1].t_end
            if rest <= 1.0:
                break
            parts.append(sim.run(rest, record_hz=10.0, progress=progress))
        df = pd.concat([parts[0].timeseries] + [p.timeseries.iloc[1:] for p in parts[1:]], ignore_index=True)
        last = parts[-1]
        reason = "completed" if last.reason.startswith("threshold") else last.reason
        res = SimResult(df, reason, last.t_end, sum((p.events for p in parts), []), self.vehicle, sim.dt)
        metrics, verdicts = self.assess(res, ap, plan)
        return ScenarioResult(self.name, params, res, metrics, verdicts)

    @staticmethod
    def _windshear(sim, path, params):
        """The crosswind step, towards the right of the course, on top of any wind there is."""
        c, s = math.cos(path.course), math.sin(path.course)
        w = params["windshear_mps"]
        values = {"atmosphere/wind-north-fps": sim.get("atmosphere/wind-north-fps") - s * w / FT,
                  "atmosphere/wind-east-fps": sim.get("atmosphere/wind-east-fps") + c * w / FT}
        for k, val in values.items():
            sim.set(k, val)
        return values

    @staticmethod
    def _approach_weather(sim, path, params):
        """The steady wind and the Dryden turbulence of the approach."""
        frm = math.radians(params["wind_from_deg"])
        w = params["wind_mps"]
        values = {"atmosphere/wind-north-fps": -w * math.cos(frm) / FT,
                  "atmosphere/wind-east-fps": -w * math.sin(frm) / FT}
        level = TURBULENCE[params["turbulence"]]
        if level is not None:
            w20, severity = level
            values.update({"atmosphere/turb-type": 3.0,
                           "atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps": w20 * KT / FT,
                           "atmosphere/turbulence/milspec/severity": float(severity)})
        for k, val in values.items():
            sim.set(k, val)
        return values

    @staticmethod
    def _on_navigation(law, params, sensors=None):
        """`law` flying on the GNSS-aided INS's solution (afcs.nav) instead of the truth.

        With a sensor suite (the fault-tolerant laws'), also the suite it then flies on: without the
        groups the INS replaces (gyros, accelerometers, attitude, position), and with the truth the
        Navigator reads passed through exactly.
        """
        from ..nav.onboard import NAV_REPLACES, Navigator, NavSettings, OnNavigation
        from ..sim.sensors import SensorGroup, SensorSpec, SensorSuite

        nav = NavSettings(imu=params["nav_imu"], imu_hz=law.rate_hz, gnss=params["nav_gnss"], seed=params["nav_seed"])
        flown = OnNavigation(law, Navigator(nav, params["duration"]))
        if sensors is None:
            return flown
        replaced = ("gyros", "accelerometers", "attitude", "position")
        groups = [g for g in sensors.groups if g.name not in replaced]
        kept = {n for g in groups for n in g.specs}
        exact = [n for n in dict.fromkeys((*flown.nav.measures, *NAV_REPLACES, "h")) if n not in kept]
        groups.append(SensorGroup("navigation", {n: SensorSpec() for n in exact},
                                  "the Navigator's truth inputs and what its solution replaces", passthrough=True))
        return flown, SensorSuite(groups, seed=sensors.seed)

    @staticmethod
    def _pilot_model(params, tr, plan, start, mode, ftc=None, yaw_damper=None, hands_off=()):
        """The crossover-model pilot, equalised on the intact aircraft at the start and keeping its
        margins in the approach configuration too (:mod:`afcs.scenarios.recover_pilot`)."""
        from ..laws.pilot import CrossoverPilot, HumanSettings, PilotSettings
        from ..model import trim
        from ..model.trim import Condition as TrimCondition, true_airspeed
        from .recover_pilot import pilot_elements

        h = 1000.0 * FT
        approach = trim(tr.model, TrimCondition(
            airspeed=true_airspeed(h, kcas=params["approach_kias"]), altitude=h, heading=plan.path.course,
            gamma=-plan.path.glide_slope, lat=tr.condition.lat, lon=tr.condition.lon,
            params={**loading(params["weight_t"] * 1000.0, model=tr.model),
                    "fcs/flap-cmd-deg": plan.approach_flaps, "fcs/gear-cmd-norm": 1.0,
                    "inertia/payload-fore-fraction": params["cg_fore"]}))
        human = HumanSettings(delay=params["pilot_delay_s"], remnant=params["pilot_remnant"],
                              seed=params["pilot_seed"])
        elements = pilot_elements([tr, approach], mode, ftc=ftc, yaw_damper=yaw_damper)
        return CrossoverPilot(plan, mode, elements, start, PilotSettings(human=human), hands_off=hands_off)

    def _ftc_law(self, params, model, tr, plan, flaps0, sim):
        """Engage the fault-tolerant control path and add the law, on its sensors."""
        from ..laws.ndi import EnvelopeProtection, FTCSettings
        from .recover_ftc import b747_sensors, make_law, trim_positions

        if params["allocation"] not in ("qp", "rpi"):
            raise ParameterError(f"allocation {params['allocation']!r}: known qp, rpi")
        choices = {"": None, "on": True, "off": False}
        if params["identification"] not in choices:
            raise ParameterError(f"identification {params['identification']!r}: known on, off")
        ident = choices[params["identification"]]
        if ident is False and params["control"] == "andi":
            raise ParameterError("identification off: andi inverts the identified model")
        lost = tuple(g.strip() for g in params["sensors_lost"].split(",") if g.strip())
        sensors = b747_sensors(params["seed"], params["sensor_noise"], params["sensor_bias"],
                               params["sensor_delay"], lost)
        if params["protection"] not in ("on", "off"):
            raise ParameterError(f"protection {params['protection']!r}: on or off")
        protection = EnvelopeProtection(bank_margin=math.radians(params["bank_margin_deg"])) \
            if params["protection"] == "on" else None
        from ..laws.pilot import pilot_director

        # under the pilot model the law's guidance runs on the pilot's flight-director gains, so that both
        # see the same phases
        law = make_law(params["control"], model, tr, plan, flaps0, 0.0,
                       FTCSettings(allocation=params["allocation"], identification=ident, protection=protection),
                       guidance=pilot_director() if params["pilot"] == "model" else None)
        sim.set("ftc_engaged", 1.0)
        for name, value in trim_positions(model, tr, law.eff).items():
            sim.set(name, value)
        if params["nav"] == "ins":
            # the INS takes the place of the inertial reference and hybrid position sensors; the Navigator
            # reads the truth (its own IMU and receiver models add their errors), the rest of the suite stays
            flown, sensors = self._on_navigation(law, params, sensors)
        else:
            flown = law
        sim.add_law(flown, sensors=sensors)
        self._ident_context = (model, tr, law) if law.ident is not None else None
        return law

    def assess(self, res, ap, plan):
        """Metrics and verdicts per phase; a phase not reached fails."""
        df = res.timeseries
        windows = phase_windows(df, ap.events, res.t_end)
        h_fault = float(df[df["t"] <= (plan.fault_time or 0.0)]["h"].iloc[-1]) if plan.fault_time else plan.altitude
        metrics = phase_metrics(df, windows, {"altitude": plan.altitude, "h0": h_fault,
                                              "threshold_height": plan.path.gs_offset
                                              * math.tan(plan.path.glide_slope)})
        metrics["reached_threshold"] = 1.0 if res.reason == "completed" else 0.0
        for name, (t0, t1) in windows.items():
            metrics[f"{name}.start_s"] = t0
        for phase in PHASES:
            if phase != "recovery" or plan.fault_time is not None:
                metrics[f"{phase}.reached"] = 1.0 if phase in windows else 0.0
        verdicts = evaluate(self.criteria(None), metrics)
        # one line of the comparison table: phases passed, the failure's transients, identification
        by_phase = {}
        for v in verdicts:
            phase = v.name.split(":")[0].replace("straight and level", "straight-and-level")
            phase = "final" if phase in ("threshold", "threshold reached") else phase
            by_phase.setdefault(phase, []).append(v.passed)
        metrics["phases_total"] = float(len(by_phase))
        metrics["phases_passed"] = float(sum(all(p) for p in by_phase.values()))
        metrics.update(transient_metrics(df, plan))
        if "final" in windows:
            at = df.iloc[(df["along_m"]).abs().argmin()]
            if abs(at["along_m"]) < 200.0:
                metrics["final.threshold_speed_error"] = float(abs(at["vcas"] - at["speed_cmd"]))
        if "nav_err_n" in df:
            horiz = np.hypot(df["nav_err_n"], df["nav_err_e"])
            metrics["nav.max_horizontal_error"] = float(horiz.max())
            metrics["nav.rms_horizontal_error"] = float(np.sqrt(np.mean(horiz ** 2)))
            metrics["nav.max_height_error"] = float(df["nav_err_d"].abs().max())
            metrics["nav.max_attitude_error"] = float(df["nav_err_att"].max())
            metrics["nav.threshold_horizontal_error"] = float(horiz.iloc[-1])
        pilot = getattr(self, "pilot", None)
        if pilot is not None:
            # the pilot model's loops as it equalised them: crossover (rad/s), lead and lag (s)
            for name, eq in pilot.equalisation.items():
                metrics[f"pilot.{name}.crossover"] = eq.crossover
                metrics[f"pilot.{name}.lead"] = eq.lead
                metrics[f"pilot.{name}.lag"] = eq.lag
        if getattr(self, "_ident_context", None) is not None and "id_Cl0" in df and df["id_Cl0"].notna().any():
            metrics.update(self._identification_metrics(df, plan))
        return metrics, verdicts

    def _identification_metrics(self, df, plan):
        """Identified parameters against the failed aircraft's at the end of the identification phase."""
        from .recover_ftc import geometry, identification_convergence, identification_truth

        from ..laws.ndi import id_parameter

        model, tr, law = self._ident_context
        exc = law.s.excitation
        out = {}
        if plan.fault_time is None or not exc:
            return out
        t1 = min(plan.recovery_end - exc[3], float(df["t"].iloc[-1]))
        # not beyond a departure from the linear range, where a linear model is no truth
        after = df[df["t"] >= plan.fault_time]
        gone = after[(after["beta"].abs() > math.radians(10.0)) | (after["phi"].abs() > math.radians(45.0))]
        if not gone.empty:
            t1 = min(t1, float(gone["t"].iloc[0]))
        if t1 <= plan.fault_time:
            return out
        row = df.iloc[(df["t"] - t1).abs().argmin()]
        _, truth = identification_truth(model, tr, row, FAILURES[self.failure][0] if self.failure else {},
                                        onboard=geometry(model, tr))
        conv, ratio = identification_convergence(df, truth, plan.fault_time, t1)
        out["id.convergence_s"] = conv
        out["id.end_s"] = t1 - plan.fault_time
        out["id.within"] = float(sum(r <= 1.0 for r in ratio.values()))
        out["id.parameters"] = float(len(ratio))
        changed = FAILURE_PARAMETERS.get(self.failure, ())
        if changed:
            conv_f, _ = identification_convergence(df, {k: truth[k] for k in changed}, plan.fault_time, t1)
            out["id.failure_convergence_s"] = conv_f
            out["id.failure_parameters"] = float(len(changed))
        names = [law.eff[k].name for k in law.surf]
        for name, r in ratio.items():
            j, rows, signs = id_parameter(name, names)
            out[f"id.{name}.error_ratio"] = r
            out[f"id.{name}.true"] = truth[name]
            out[f"id.{name}.estimate"] = float(row[f"id_{name}"])
            out[f"id.{name}.prior"] = float(sum(sg * law.prior[k, j] for k, sg in zip(rows, signs)))
        out.update(self._envelope_metrics(df, law))
        return out

    def _envelope_metrics(self, df, law):
        """The first envelope the law found from the identified model, beside the failed aircraft's
        own from the same effectors: the compiled model's exact regression at that moment."""
        from dataclasses import replace

        import numpy as np

        from ..fdd.envelope import identified_envelope
        from ..model.envelope import calibrated_airspeed
        from .recover_ftc import identification_truth

        if not getattr(law, "envelopes", None):
            return {"envelope.found": 0.0, "envelope.excited_s": float(getattr(law, "excited", 0.0))}
        model, tr, _ = self._ident_context
        t, ac, h, tas, a_max, gamma, env = law.envelopes[0]
        row = df.iloc[(df["t"] - t).abs().argmin()]
        theta, _ = identification_truth(model, tr, row, FAILURES[self.failure][0] if self.failure else {},
                                        onboard=law.geo)
        truth = identified_envelope(replace(ac, theta=np.nan_to_num(theta)), h, tas, a_max, turn_gamma=gamma)
        out = {"envelope.found": 1.0, "envelope.excited_s": float(law.excited), "envelope.t_s": float(t),
               "envelope.kcas": calibrated_airspeed(h, tas)}
        for key, scale, unit in (("min_speed", 1.0 / KT, "kcas"), ("max_climb", 180.0 / math.pi, "deg"),
                                 ("bank_right", 180.0 / math.pi, "deg"), ("bank_left", 180.0 / math.pi, "deg")):
            out[f"envelope.{key}_{unit}"] = getattr(env, key) * scale
            out[f"envelope.truth_{key}_{unit}"] = getattr(truth, key) * scale
        return out

    def criteria(self, params):
        """Per phase flown (the recovery only with a failure): reached, then its RECOVER criteria;
        the threshold reached without a loss-of-control termination."""
        out = []
        for phase in PHASES:
            if phase == "recovery" and not self.failure:
                continue
            out.append(Criterion(f"{phase}: reached", f"{phase}.reached", "==", 1.0, "the phase is flown"))
            out += RECOVER_CRITERIA[phase]
        out.append(Criterion("threshold reached", "reached_threshold", "==", 1.0,
                             "no loss-of-control termination before the threshold"))
        return out

    figure_titles = {"track": "Ground track in runway axes, with the failure and the ends",
                     "recover": "Height, airspeed, bank and ILS deviations against their targets, and the phase"}

    def draw(self, result):
        from ..plots.transport import recover_plot, track_plot

        return {"track": track_plot(result), "recover": recover_plot(result)}


def transient_metrics(df, plan, window=10.0):
    """Peak transients in the `window` s after the failure (SI): bank, sideslip, load factor, height, speed.

    The window ends before the fault-tolerant laws' identification phase
    starts (its excitation is deliberate, not the failure's).

    Parameters
    ----------
    df : pandas.DataFrame
        A RECOVER run's time history.
    plan : afcs.laws.transport.ApproachPlan
    window : float
        Seconds after the failure, s.
    """
    if plan.fault_time is None:
        return {}
    before = df[df["t"] <= plan.fault_time]
    d = df[(df["t"] >= plan.fault_time) & (df["t"] <= plan.fault_time + window)]
    if d.empty or before.empty:
        return {}
    at = before.iloc[-1]
    return {"transient.max_bank": float(d["phi"].abs().max()), "transient.max_beta": float(d["beta"].abs().max()),
            "transient.max_nz": float(d["nz"].max()), "transient.min_nz": float(d["nz"].min()),
            "transient.height_loss": float(max(0.0, at["h"] - d["h"].min())),
            "transient.max_speed_change": float((d["vcas"] - at["vcas"]).abs().max())}


def _make(name, failure):
    desc = "RECOVER profile, no failure" if failure is None else f"RECOVER profile: {FAILURES[failure][1]}"
    return type(f"Recover_{name}", (RecoverScenario,), {"name": f"recover-{name}", "failure": failure,
                                                        "description": desc})()


RECOVER_SCENARIOS = [_make("nominal", None)] + [_make(k, k) for k in FAILURES]

__all__ = ["FAILURES", "RECOVER_SCENARIOS", "RecoverScenario", "approach_path", "empty_weight", "loading",
           "profile_plan", "start_commands", "start_trim", "transient_metrics"]
