"""The transport's baseline laws, compiled (afcs.laws.transport_kernels), against the interpreted step they replaced.

The reference below is the interpreted arithmetic the B747RECOVER's Autopilot, ApproachGuidance and
YawDamper ran before their step was compiled; it lives only here, as what the compiled step is held to.
"""

import math

import numpy as np
import pytest

from afcs.earth import radii_of_curvature
from afcs.laws.transport import (PHASES, ApproachPath, ApproachPlan, Autopilot, AutopilotSettings, YawDamper,
                                 stabiliser_limits)
from afcs.units import G0

PATH = ApproachPath(math.radians(52.3), math.radians(4.76), math.radians(267.0), threshold_height=2.0)


def _clip(x, lo, hi):
    return lo if x < lo else (hi if x > hi else x)


def _wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def _deviations(path, lat, lon, h):
    """The interpreted ApproachPath.deviations."""
    r_m, r_n = radii_of_curvature(path.threshold_lat)
    dx = (lat - path.threshold_lat) * r_m
    dy = (lon - path.threshold_lon) * r_n * math.cos(0.5 * (lat + path.threshold_lat))
    c, s = math.cos(path.course), math.sin(path.course)
    along = -(dx * c + dy * s)
    cross = -dx * s + dy * c
    return (along, cross, math.atan2(cross, along + path.loc_offset),
            math.atan2(h - path.threshold_height, along + path.gs_offset) - path.glide_slope)


class _Guidance:
    """The interpreted ApproachGuidance; `hit` collects the branches and clamps a step went through."""

    def __init__(self, plan, s, flaps, gear):
        self.plan, self.s, self.flaps0, self.gear0 = plan, s, flaps, gear
        self.hit = set()

    def reset(self, t0, m):
        self.flaps, self.gear, self.phase = self.flaps0, self.gear0, "normal"
        self.events = {"normal": t0}
        self.hold_heading = m["psi"]

    def _enter(self, phase, t):
        if phase != self.phase:
            self.phase = phase
            self.events.setdefault(phase, t)

    def update(self, t, m):
        s, plan, hit = self.s, self.plan, self.hit
        along, cross, loc, gs = _deviations(plan.path, m["lat"], m["lon"], m["h"])
        course = plan.path.course
        cross_rate = -m["vn"] * math.sin(course) + m["ve"] * math.cos(course)
        if self.phase == "normal" and plan.fault_time is not None and t >= plan.fault_time:
            self._enter("recovery", t)
        if self.phase in ("normal", "recovery") and t >= plan.recovery_end:
            self._enter("straight-and-level", t)
        if self.phase == "straight-and-level" and cross <= plan.turn_cross_track:
            self._enter("turn", t)
        if self.phase == "turn":
            if abs(s.k_loc * cross + s.k_locdot * cross_rate) < plan.intercept_angle and cross < 3000.0:
                self._enter("localiser", t)
        if self.phase == "localiser" and gs >= 0.0:
            self._enter("glideslope", t)
        if self.phase == "glideslope" and along <= plan.final_distance:
            self._enter("final", t)
        hit.add(self.phase)
        vert = "gs" if self.phase in ("glideslope", "final") else "alt"
        if self.phase in ("normal", "recovery"):
            heading = self.hold_heading
        elif self.phase == "straight-and-level":
            heading = plan.heading
        elif self.phase == "turn":
            heading = course - plan.intercept_angle
        else:
            hit.add("drift" if m["vground"] > 10.0 else "no drift")
            drift = _wrap(math.atan2(m["ve"], m["vn"]) - m["psi"]) if m["vground"] > 10.0 else 0.0
            demand = s.k_loc * cross + s.k_locdot * cross_rate
            if abs(demand) > plan.intercept_angle:
                hit.add("track clamp")
            heading = course - drift - _clip(demand, -plan.intercept_angle, plan.intercept_angle)
        configure = self.phase in (("localiser", "glideslope", "final") if plan.configure_at == "localiser"
                                   else ("glideslope", "final"))
        speed = plan.approach_speed if configure else plan.cruise_speed
        if configure:
            self.flaps, self.gear = plan.approach_flaps, 1.0
        if vert == "alt":
            height = plan.altitude
            raw = s.k_h / s.k_hdot * (height - m["h"])
            if abs(raw) > s.hdot_limit:
                hit.add("climb-rate clamp")
            hdot_cmd = _clip(raw, -s.hdot_limit, s.hdot_limit)
        else:
            tan_g = math.tan(plan.path.glide_slope)
            height = plan.path.threshold_height + (along + plan.path.gs_offset) * tan_g
            hdot_cmd = -m["vground"] * tan_g + s.k_gs * (height - m["h"])
        raw = s.k_psi * _wrap(heading - m["psi"])
        if abs(raw) > s.bank_limit:
            hit.add("bank clamp")
        phi_cmd = _clip(raw, -s.bank_limit, s.bank_limit)
        return {"phase": float(PHASES.index(self.phase)), "heading_cmd": heading, "phi_cmd": phi_cmd,
                "hdot_cmd": hdot_cmd, "height_cmd": height, "speed_cmd": speed, "flaps": self.flaps,
                "gear": self.gear, "along_m": along, "cross_m": cross, "loc_dev": loc, "gs_dev": gs}


class _Autopilot:
    """The interpreted Autopilot step, on _Guidance; `hit` collects the clamps and integrator stops."""

    def __init__(self, plan, trim, s, engines=(1, 2, 3, 4)):
        self.trim, self.s, self.engines = trim, s, engines
        self.guidance = _Guidance(plan, s, trim["flaps"], trim["gear"])
        self.hit = self.guidance.hit

    def reset(self, t0, m):
        self.i_hdot = self.i_speed = 0.0
        self.stab, self.throttle, self.theta0 = self.trim["stabilizer"], self.trim["throttle"], m["theta"]
        self.guidance.reset(t0, m)

    def step(self, t, m):
        s, dt, hit = self.s, 1.0 / self.s.rate_hz, self.hit
        g = self.guidance.update(t, m)
        e_hdot = g["hdot_cmd"] - m["hdot"]
        self.i_hdot = _clip(self.i_hdot + e_hdot * dt, -300.0, 300.0)
        if abs(self.i_hdot) == 300.0:
            hit.add("climb-rate integrator clamp")
        raw = self.theta0 + s.k_hdot * e_hdot + s.k_hi * self.i_hdot
        hit.update({"pitch clamp low"} if raw < s.theta_limits[0] else
                   {"pitch clamp high"} if raw > s.theta_limits[1] else ())
        theta_cmd = _clip(raw, *s.theta_limits)
        q_cmd = G0 / max(m["vcas"], 30.0) * math.sin(abs(m["phi"])) * math.tan(abs(m["phi"]))
        elev = -(s.k_theta * (theta_cmd - m["theta"]) + s.k_q * (q_cmd - m["q"]))
        if abs(elev) > 1.0:
            hit.add("column clamp")
        elev = _clip(elev, -1.0, 1.0)
        stab = self.stab + s.k_trim * elev * dt
        lo, hi = stabiliser_limits()
        hit.update({"stabiliser clamp low"} if stab < lo else {"stabiliser clamp high"} if stab > hi else ())
        self.stab = _clip(stab, lo, hi)
        wheel = s.k_phi * (g["phi_cmd"] - m["phi"]) - s.k_p * m["p"]
        if abs(wheel) > 1.0:
            hit.add("wheel clamp")
        wheel = _clip(wheel, -1.0, 1.0)
        e_v = g["speed_cmd"] - m["vcas"]
        thr = self.throttle + s.k_v * e_v + s.k_vi * self.i_speed
        if 0.0 < thr < 1.0 or (thr >= 1.0 and e_v < 0) or (thr <= 0.0 and e_v > 0):
            self.i_speed += e_v * dt
            if not 0.0 < thr < 1.0:
                hit.add("throttle integrator unwinding at a stop")
        else:
            hit.add("throttle integrator held at a stop")
        thr = _clip(thr, 0.0, 1.0)
        out = {"elevator_cmd": elev, "aileron_cmd": wheel, "stabilizer_cmd": self.stab, "flap_cmd": g["flaps"],
               "gear_cmd": g["gear"], "theta_cmd": theta_cmd}
        for k in ("phase", "phi_cmd", "heading_cmd", "height_cmd", "speed_cmd", "along_m", "cross_m", "loc_dev",
                  "gs_dev"):
            out[k] = g[k]
        for n in self.engines:
            out[f"throttle{n}"] = thr
        return out


def _plan(rng, fault=True):
    fault = float(rng.uniform(0.0, 2.0)) if fault else None
    return ApproachPlan(path=PATH, altitude=float(rng.uniform(300.0, 900.0)), heading=float(rng.uniform(0, 6.3)),
                        cruise_speed=float(rng.uniform(100.0, 130.0)), approach_speed=float(rng.uniform(70.0, 90.0)),
                        recovery_end=float(rng.uniform(3.0, 8.0)), fault_time=fault,
                        configure_at=str(rng.choice(["localiser", "glideslope"])))


def _measurements(rng, plan, bias):
    """Random measurements around the approach: positions where each phase's capture can happen, climb
    rates and speeds held off their commands by `bias` (so that the integrators wind up)."""
    lat, lon = PATH.offset(float(rng.uniform(0.0, 40000.0)), float(rng.uniform(-5000.0, 10000.0)))
    vn, ve = rng.normal(0.0, 60.0, 2)
    return {"lat": lat, "lon": lon, "h": float(rng.uniform(-50.0, 1500.0)),
            "hdot": float(bias[0] + rng.normal(0.0, 3.0)),
            "vcas": float(plan.cruise_speed + bias[1] + rng.normal(0.0, 5.0)),
            "vground": float(math.hypot(vn, ve) if rng.random() < 0.9 else rng.uniform(0.0, 10.0)),
            "vn": float(vn), "ve": float(ve), "theta": float(rng.normal(0.0, 0.15)),
            "phi": float(rng.normal(0.0, 0.4)), "psi": float(rng.uniform(0.0, 2 * math.pi)),
            "p": float(rng.normal(0.0, 0.1)), "q": float(rng.normal(0.0, 0.1)), "r": float(rng.normal(0.0, 0.1))}


def _force_phase(law, ref, phase):
    """Put both laws in `phase` (an index of PHASES) without entering it, as a mid-approach state would be."""
    law.guidance._state[0] = phase
    ref.guidance.phase = PHASES[phase]


def _force_state(law, ref, rng):
    """Give both laws the same random integrators (m, m/s s) and a stabiliser near one of its limits (rad)."""
    i_hdot, i_speed = rng.uniform(-300.0, 300.0, 2)
    stab = float(rng.choice(stabiliser_limits()) + rng.uniform(-0.004, 0.004))
    law._state[:3] = ref.i_hdot, ref.i_speed, ref.stab = float(i_hdot), float(i_speed), stab


@pytest.mark.parametrize("seed", range(6))
def test_the_compiled_autopilot_is_the_interpreted_one(seed):
    """Over random plans, trims, measurements, phases and states, 2000 steps of the compiled Autopilot (through its
    dict and its vector step, alternately) equal the interpreted step's to rounding: commands, logs,
    integrators, the phase entry times, flaps and gear. Every phase, clamp and integrator stop is met."""
    rng = np.random.default_rng(seed)
    plan = _plan(rng, fault=seed % 3 != 0)     # a third with no failure: no recovery phase
    trim = {"stabilizer": float(rng.uniform(-0.2, 0.05)), "throttle": float(rng.uniform(0.2, 0.9)),
            "flaps": float(rng.uniform(0.0, 0.2)), "gear": 0.0}
    s = AutopilotSettings()
    law, ref = Autopilot(plan, trim, s), _Autopilot(plan, trim, s)
    m = _measurements(rng, plan, (0.0, 0.0))
    law.reset(0.0, m)
    ref.reset(0.0, m)
    dt = 1.0 / s.rate_hz
    names = law.commands + law.logs
    for k in range(2000):
        if k % 300 == 0:                   # a steady climb-rate and speed error for a while
            bias = (float(rng.choice([-40.0, 0.0, 40.0])), float(rng.choice([-40.0, 0.0, 40.0])))
        if k % 97 == 96:
            _force_phase(law, ref, int(rng.integers(len(PHASES))))
        if k % 131 == 130:
            _force_state(law, ref, rng)
        m = _measurements(rng, plan, bias)
        t = k * dt
        got = law.step(t, m) if k % 2 else dict(zip(names, law.step_vector(t, [m[n] for n in law.measures])))
        want = ref.step(t, m)
        assert got.keys() == want.keys()
        assert [got[n] for n in names] == pytest.approx([want[n] for n in names], rel=1e-12, abs=1e-12), k
        assert law._state[:3] == pytest.approx([ref.i_hdot, ref.i_speed, ref.stab], rel=1e-12, abs=1e-12)
        assert law.events == ref.guidance.events and list(law.events) == list(ref.guidance.events)
        assert (law.guidance.phase, law.guidance.flaps, law.guidance.gear) == (
            ref.guidance.phase, ref.guidance.flaps, ref.guidance.gear)
    phases = set(PHASES) - ({"recovery"} if plan.fault_time is None else set())
    expected = phases | {"drift", "no drift", "track clamp", "climb-rate clamp", "bank clamp",
                         "climb-rate integrator clamp", "pitch clamp low", "pitch clamp high", "column clamp",
                         "stabiliser clamp low", "stabiliser clamp high", "wheel clamp",
                         "throttle integrator unwinding at a stop", "throttle integrator held at a stop"}
    assert expected <= ref.hit, f"not exercised: {sorted(expected - ref.hit)}"


def test_the_compiled_guidance_is_the_interpreted_one_through_update():
    """ApproachGuidance.update (what the fault-tolerant laws and the pilot model call) returns the interpreted
    guidance's dict, and keeps its events dict (the one handed out at reset) filled in as phases are entered."""
    from afcs.laws.transport import ApproachGuidance

    rng = np.random.default_rng(11)
    plan, s = _plan(rng), AutopilotSettings()
    g, ref = ApproachGuidance(plan, s, 0.1, 0.0), _Guidance(plan, s, 0.1, 0.0)
    m = _measurements(rng, plan, (0.0, 0.0))
    g.reset(0.0, m)
    ref.reset(0.0, m)
    events = g.events
    assert g.hold_heading == m["psi"] and g.phase == "normal"
    for k in range(600):
        m = _measurements(rng, plan, (0.0, 0.0))
        got, want = g.update(k * 0.025, m, 0.025), ref.update(k * 0.025, m)
        assert list(got) == list(want)
        assert list(got.values()) == pytest.approx(list(want.values()), rel=1e-12, abs=1e-12)
    assert g.events is events and events == ref.events and list(events) == list(ref.events)
    assert set(events) >= {"normal", "straight-and-level", "turn", "localiser", "glideslope", "final"}


def test_the_compiled_deviations_are_the_interpreted_ones():
    """ApproachPath.deviations, compiled, against its interpreted formula, over points around the approach."""
    rng = np.random.default_rng(5)
    for _ in range(200):
        lat, lon = PATH.offset(float(rng.uniform(-3000.0, 60000.0)), float(rng.uniform(-20000.0, 20000.0)))
        h = float(rng.uniform(0.0, 3000.0))
        assert PATH.deviations(lat, lon, h) == pytest.approx(_deviations(PATH, lat, lon, h), rel=1e-12, abs=1e-9)


def test_the_yaw_damper_is_its_interpreted_washout():
    """YawDamper's step (dict and vector) against the interpreted washout, with its authority reached."""
    rng = np.random.default_rng(2)
    yd = YawDamper(gain=float(rng.uniform(1.0, 3.0)), washout=float(rng.uniform(1.0, 5.0)))
    r0 = float(rng.normal(0.0, 0.05))
    yd.reset(0.0, {"r": r0})
    lp, dt, clamped = r0, 1.0 / yd.rate_hz, 0
    for k in range(1000):
        r = float(rng.normal(0.0, 0.08))
        lp += (r - lp) * dt / yd.washout
        raw = yd.gain * (r - lp)
        clamped += abs(raw) > yd.limit
        got = yd.step(k * dt, {"r": r})["yaw_damper_cmd"] if k % 2 else yd.step_vector(k * dt, [r])[0]
        assert got == _clip(raw, -yd.limit, yd.limit)
    assert clamped > 10, "the authority was never reached"


def _recover_run(monkeypatch, through_dict):
    """A short RECOVER run (a rudder runaway at 20 s: the normal and recovery phases, then level flight)
    with the baseline laws through their vector step, or through their dict step (a patched step is
    obeyed); returns the time histories, the autopilot's events and which laws went through step_vector."""
    import afcs.sim.simulation as simulation
    from afcs.scenarios import get_scenario

    if through_dict:
        for cls in (Autopilot, YawDamper):
            monkeypatch.setattr(cls, "step", lambda self, t, m, step=cls.step: step(self, t, m))
    chosen = {}
    vector_step = simulation._vector_step

    def spy(law):
        chosen[type(law).__name__] = vector_step(law)
        return chosen[type(law).__name__]

    monkeypatch.setattr(simulation, "_vector_step", spy)
    res = get_scenario("recover-rudder-runaway").run(duration=120.0)
    monkeypatch.undo()
    return res.timeseries, res.metrics, chosen


def test_the_vector_step_flies_the_recover_run_the_dict_step_flies(monkeypatch):
    """The Autopilot and YawDamper through their vector step and forced through their dict step record
    the same RECOVER run, bit for bit, the autopilot's logs included."""
    vec, vec_metrics, chosen = _recover_run(monkeypatch, through_dict=False)
    assert chosen == {"Autopilot": True, "YawDamper": True}
    dic, dic_metrics, chosen = _recover_run(monkeypatch, through_dict=True)
    assert chosen == {"Autopilot": False, "YawDamper": False}
    assert set(vec["phase"]) >= {0.0, 1.0, 2.0}, "the run did not pass the recovery"
    assert vec["elevator_cmd"].abs().max() > 0.0 and vec["yaw_damper_cmd"].abs().max() > 0.0
    assert vec.equals(dic)
    assert vec_metrics == dic_metrics


def test_the_stabiliser_limits_are_the_model_s():
    """The autopilot's and the pilot model's stabiliser travel is what the model declares (read from its
    XML, not typed again): -12 and +3 deg."""
    from afcs.sim.failures import declared_value

    lo, hi = stabiliser_limits()
    assert (lo, hi) == (declared_value("B747RECOVER-controls.xml", "fcs/b747/stabilizer-min-rad"),
                        declared_value("B747RECOVER-controls.xml", "fcs/b747/stabilizer-max-rad"))
    assert math.degrees(lo) == pytest.approx(-12.0, abs=1e-5) and math.degrees(hi) == pytest.approx(3.0, abs=1e-5)
