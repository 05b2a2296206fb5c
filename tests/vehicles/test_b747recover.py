"""B747RECOVER: trims over the envelope, CR-2144 modes, failure effects, Flight 1862 facts."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from afcs.model import TrimError, load, trim
from afcs.model.check import jsbsim_at
from afcs.model.linear import linearize, modes
from afcs.model.performance import height_of, pressure_altitude
from afcs.model.trim import Condition, true_airspeed
from afcs.scenarios import recover
from afcs.scenarios.recover import cruise_ceiling, rating_throttle
from afcs.units import FT, LBF

POD_LB = 12500.0
LB = 0.45359237


@pytest.fixture(scope="module")
def model():
    return load("B747RECOVER")


def loading(weight_t):
    """Parameters (SI) for an all-up weight in tonnes, intact: 40 % of the useful load as payload."""
    w = weight_t * 1000.0
    return recover.loading(w, payload=0.4 * (w - recover.empty_weight(load("B747RECOVER"))))


def flaps(deg, gear):
    return {"fcs/flap-cmd-deg": math.radians(deg), "fcs/gear-cmd-norm": float(gear)}


def out(model, r, names):
    return np.array(model.output_function(names)(r.x, r.u, r.p)).reshape(-1)


ENVELOPE = [  # weight t, altitude ft, KCAS or Mach, flaps, gear, gamma deg, bank deg
    (200, 40000, ("mach", 0.80), 0, 0, 0.0, 0.0),
    (275, 30000, ("mach", 0.84), 0, 0, 0.0, 0.0),
    (350, 20000, ("kcas", 300), 0, 0, 0.0, 0.0),
    (350, 2000, ("kcas", 185), 20, 0, 0.0, 0.0),
    (275, 2000, ("kcas", 150), 30, 1, -3.0, 0.0),
    (200, 10000, ("kcas", 250), 0, 0, 0.0, 30.0),
    (300, 5000, ("kcas", 220), 10, 0, 0.0, 0.0),
    (250, 3000, ("kcas", 160), 25, 1, 0.0, 15.0),
]


def _holds_in_jsbsim(r, v, gamma, compiled_path=False):
    """Start JSBSim at a trim and fly 20 s free: it stays on the trim's flight path.

    With `compiled_path` the height is compared with the compiled model's own 20 s flight
    from the trim instead of the straight path (a steady descent high up, where the density
    rises quickly enough along the path to bend it).
    """
    fdm = jsbsim_at(r)
    acc = [fdm[f"accelerations/{a}dot-ft_sec2"] * FT for a in "uvw"]
    assert max(abs(a) for a in acc) < 5e-3
    v0, phi0 = fdm["velocities/vt-fps"] * FT, fdm["attitude/phi-rad"]
    climb = 20.0 * v * math.sin(gamma)
    h0 = fdm["position/h-sl-ft"] * FT
    for _ in range(20 * 120):
        fdm.run()
    if compiled_path:
        sol = solve_ivp(lambda t, x: np.array(r.model.f(x, r.u, r.p)).ravel(), (0.0, 20.0), r.x,
                        rtol=1e-9, atol=1e-9)
        assert abs(fdm["position/h-sl-ft"] * FT - sol.y[2, -1]) < 0.1
        assert abs((sol.y[2, -1] - r.x[2]) - climb) < 0.15 * abs(climb)
    else:
        # 20 s free: height along the flight path within 1 m + 5 % of the climb, speed within
        # 0.5 m/s (a descent changes the density), bank within 0.5 deg
        assert abs(fdm["position/h-sl-ft"] * FT - h0 - climb) < 1.0 + 0.05 * abs(climb)
    assert abs(fdm["velocities/vt-fps"] * FT - v0) < 0.5
    assert abs(fdm["attitude/phi-rad"] - phi0) < math.radians(0.5)


@pytest.mark.parametrize("case", ENVELOPE, ids=lambda c: f"{c[0]}t-{c[1]}ft-{c[2][1]}-f{c[3]}")
def test_trim_holds_in_jsbsim_over_the_envelope(model, case):
    w, alt, (kind, val), flap, gear, gamma, bank = case
    h = alt * FT
    v = true_airspeed(h, **{kind: val})
    cond = Condition(airspeed=v, altitude=h, gamma=math.radians(gamma),
                     bank=math.radians(bank) if bank else None, params={**loading(w), **flaps(flap, gear)})
    r = trim(model, cond)
    assert r.success and max(abs(x) for x in r.residuals.values()) < 1e-8
    assert abs(out(model, r, ["inertia/weight-lbs"])[0] / LBF - w * 1000 / LB) < 1.0
    _holds_in_jsbsim(r, v, math.radians(gamma))


def test_below_stall_raises_with_the_lift_coefficient(model):
    h = 5000 * FT
    with pytest.raises(TrimError, match="below the stall speed"):
        trim(model, Condition(airspeed=true_airspeed(h, kcas=120), altitude=h, params=loading(350)))


def test_flight_level_400_is_beyond_the_thrust_at_heavy_weight(model):
    h = 40000 * FT
    with pytest.raises(TrimError, match="throttle-cmd-norm"):
        trim(model, Condition(airspeed=true_airspeed(h, mach=0.85), altitude=h, params=loading(350)))


# NASA CR-2144 (Heffley and Jewell, 1972), section IX, through the public transcription
# cited in docs/vehicles/B747RECOVER.md. Table IX-3: altitude (ft), Mach, weight (lb), trim
# alpha (deg); the configurations of FC1 (landing: flaps 30, gear down) and FC2 (power
# approach: flaps 20). Table IX-5: short period and phugoid (wn rad/s, zeta); table IX-9
# (aileron denominator, SAS off): spiral and roll roots 1/T (1/s; a negative spiral root
# diverges) and the Dutch roll (wn rad/s, zeta). Every condition's CG is at 25 % MAC (the
# model's with payload-fore-fraction 0.5); FC1-2 weigh 564,032 lb (80,000 lb of fuel),
# FC3-10 636,636 lb (152,604 lb).
CR2144 = {
    "FC1": dict(alt=0, mach=0.198, w=564032, flap=30, gear=1, alpha=8.5, sp=(0.771, 0.616), ph=(0.152, 0.0417),
                dr=(0.735, 0.0878), roll=1.11, spiral=0.0427),
    "FC2": dict(alt=0, mach=0.249, w=564032, flap=20, gear=0, alpha=5.7, sp=(0.910, 0.629), ph=(0.127, 0.0228),
                dr=(0.746, 0.107), roll=1.23, spiral=0.0465),
    "FC3": dict(alt=0, mach=0.45, w=636636, alpha=3.1),
    "FC4": dict(alt=0, mach=0.65, w=636636, alpha=0.0),
    "FC5": dict(alt=20000, mach=0.50, w=636636, alpha=6.8),
    "FC6": dict(alt=20000, mach=0.65, w=636636, alpha=2.5),
    "FC7": dict(alt=20000, mach=0.80, w=636636, alpha=0.0),
    "FC8": dict(alt=40000, mach=0.70, w=636636, alpha=7.3),
    "FC9": dict(alt=40000, mach=0.80, w=636636, alpha=4.6, sp=(0.964, 0.387), dr=(0.947, 0.0349), roll=0.562,
                spiral=0.00730),
    "FC10": dict(alt=40000, mach=0.90, w=636636, alpha=2.4, sp=(1.35, 0.351), dr=(1.02, 0.0929), roll=0.478,
                 spiral=-0.00777),
}
EMPTY_AND_PAYLOAD_LB = 360000 + 124032      # operating empty weight and the default payload


CG_IN = 1250.0                                # 25 % MAC, structural inches (aircraft/B747RECOVER)


def _cr2144_params(d, model=None):
    """Parameters of a CR-2144 condition: its weight, its configuration and the CG at 25 % MAC.

    The pods sit aft of the CG, so the default payload split leaves it 0.5 % MAC aft; the
    payload's fore share that puts it at 25 % is solved for (the CG is linear in that share).
    """
    p = {**flaps(d.get("flap", 0), d.get("gear", 0)), "inertia/fuel-lbs": (d["w"] - EMPTY_AND_PAYLOAD_LB) * LBF,
         "position/terrain-elevation-asl-ft": -500.0}
    m = model or load("B747RECOVER")
    f = m.output_function(["inertia/cg-x-in"])
    def cg(share):
        return float(f(m.x0(h=1000.0), m.u0(), m.p0(**p, **{"inertia/payload-fore-fraction": share}))) / 0.0254
    c0, c1 = cg(0.5), cg(0.6)
    p["inertia/payload-fore-fraction"] = 0.5 + 0.1 * (CG_IN - c0) / (c1 - c0)
    return p


def _full_thrust_path(model, h, v, params):
    """The steady flight path at `v` and `h` with the throttles at TOGA: where level flight needs more."""
    def excess(gamma):
        try:
            r = trim(model, Condition(airspeed=v, altitude=h, gamma=gamma, params=params))
            return r.inputs["fcs/throttle-cmd-norm[1]"] - 1.0
        except TrimError:
            return 1.0
    gamma = brentq(excess, -0.05, 0.0, xtol=1e-9) - 1e-7      # the side within the throttle's travel
    return trim(model, Condition(airspeed=v, altitude=h, gamma=gamma, params=params)), gamma


def _cr2144_trim(model, fc):
    """CR-2144's condition `fc` at its weight: level, or (FC10) on the full-thrust path."""
    d = CR2144[fc]
    h = d["alt"] * FT
    v = true_airspeed(h, mach=d["mach"])
    if fc == "FC10":
        return _full_thrust_path(model, h, v, _cr2144_params(d, model)) + (v,)
    return trim(model, Condition(airspeed=v, altitude=h, params=_cr2144_params(d, model))), 0.0, v


@pytest.mark.parametrize("fc", list(CR2144))
def test_cr2144_conditions_trim_at_their_weight_and_hold_in_jsbsim(model, fc):
    d = CR2144[fc]
    r, gamma, v = _cr2144_trim(model, fc)
    assert r.success
    assert out(model, r, ["inertia/weight-lbs"])[0] / LBF == pytest.approx(d["w"], abs=1.0)
    assert out(model, r, ["inertia/cg-x-in"])[0] / 0.0254 == pytest.approx(CG_IN, abs=0.01)     # 25 % MAC
    # trim alpha near CR-2144's: the lift tables are fitted at FC1, FC2, FC5, FC6, FC9, FC10
    # and interpolated between them
    assert math.degrees(r.value("alpha")) == pytest.approx(d["alpha"], abs=1.0)
    assert r.inputs["fcs/throttle-cmd-norm[1]"] <= 1.0
    # FC10's full-thrust descent at 40,000 ft: 68 m in 20 s raise the density 1.1 %, which
    # flattens the path by about 6 m (8 %); JSBSim is held to the compiled model's flight there
    _holds_in_jsbsim(r, v, gamma, compiled_path=(fc == "FC10"))


def test_cr2144_fc10_is_beyond_level_flight_thrust_at_its_weight(model):
    """FC10 (M 0.9, 40,000 ft, 636,636 lb, in the drag rise) needs more than TOGA for level flight."""
    d = CR2144["FC10"]
    h = d["alt"] * FT
    with pytest.raises(TrimError, match=r"throttle-cmd-norm\[1\] at its upper limit"):
        trim(model, Condition(airspeed=true_airspeed(h, mach=d["mach"]), altitude=h, params=_cr2144_params(d, model)))
    r, gamma, v = _cr2144_trim(model, "FC10")
    assert -math.radians(1.5) < gamma < 0.0       # a shallow descent at full thrust


# Tolerances of the modes. Short period and phugoid: those of the first checks (frequency
# 10 %, short-period damping 0.05; phugoid frequency 5 % at FC1/FC2). Lateral-directional:
# about three times the spread that the printed digits of CR-2144 alone allow (a Monte Carlo
# over the rounding of tables IX-1/IX-2 and IX-8, propagated through the fourth-order lateral
# equations, moves the Dutch roll damping by up to 0.004, its frequency by 0.3 %, the roll
# root by 0.8 % and the spiral root by 3 %).
DR_WN_REL, DR_ZETA_ABS, ROLL_REL, SPIRAL_REL = 0.02, 0.01, 0.03, 0.10


def _mode(ms, state, wn_range):
    cands = [m for m in ms if state in m.dominant_states[:2] and wn_range[0] < m.frequency_rad_s < wn_range[1]
             and m.damping < 0.999]
    assert cands, f"no mode dominated by {state} in {wn_range}"
    return cands[0]


def _real_mode(ms, state, tau_range):
    """A first-order mode dominated by `state`, its time constant's magnitude in `tau_range` (s)."""
    cands = [m for m in ms if m.eigenvalue.imag == 0.0 and m.time_constant_s is not None
             and state in m.dominant_states[:2] and tau_range[0] < abs(m.time_constant_s) < tau_range[1]
             and not any(s.startswith(("propulsion/", "fcs/", "gear/")) for s in m.dominant_states)]
    assert len(cands) == 1, f"{len(cands)} first-order modes of {state} in {tau_range}"
    return cands[0]


@pytest.mark.parametrize("fc", [fc for fc in CR2144 if "sp" in CR2144[fc]])
def test_bare_airframe_modes_match_cr2144(model, fc):
    d = CR2144[fc]
    r, _, _ = _cr2144_trim(model, fc)
    ms = modes(linearize(r))
    sp = _mode(ms, "q", (0.4, 2.0)) if d["alt"] == 0 else _mode(ms, "w", (0.5, 2.0))
    assert sp.frequency_rad_s == pytest.approx(d["sp"][0], rel=0.10)
    assert sp.damping == pytest.approx(d["sp"][1], abs=0.05)
    if "ph" in d:
        ph = _mode(ms, "u", (0.05, 0.3))
        assert ph.frequency_rad_s == pytest.approx(d["ph"][0], rel=0.05)
        assert 0 < ph.damping < 0.1
    dr = _mode(ms, "v", (0.5, 2.0))
    assert dr.frequency_rad_s == pytest.approx(d["dr"][0], rel=DR_WN_REL)
    assert dr.damping == pytest.approx(d["dr"][1], abs=DR_ZETA_ABS)
    roll = _real_mode(ms, "p", (0.2, 5.0))
    assert roll.time_constant_s > 0
    assert 1.0 / roll.time_constant_s == pytest.approx(d["roll"], rel=ROLL_REL)
    spiral = _real_mode(ms, "phi", (5.0, 1000.0))
    assert 1.0 / spiral.time_constant_s == pytest.approx(d["spiral"], rel=SPIRAL_REL)


def test_lateral_derivatives_are_cr2144s_in_body_axes(model):
    """Table IX-8's body-axis dimensional derivatives from the stability-axis tables, rotated by alpha."""
    ix8 = {  # Y_v (1/s), L'_beta, N'_beta (1/s^2), L'_p, N'_p, L'_r, N'_r (1/s)
        "FC1": (-0.0890, -1.33, 0.168, -0.975, -0.166, 0.327, -0.217),
        "FC2": (-0.0997, -1.63, 0.247, -1.10, -0.125, 0.198, -0.229),
        "FC6": (-0.104, -2.96, 0.923, -0.804, -0.0531, 0.317, -0.193),
        "FC9": (-0.0558, -3.05, 0.598, -0.465, -0.0316, 0.388, -0.115),
    }
    for fc, ref in ix8.items():
        r, _, v = _cr2144_trim(model, fc)
        lin = linearize(r)
        a, s = np.asarray(lin.A), list(lin.state_labels)
        i = s.index
        ours = (a[i("v"), i("v")], a[i("p"), i("v")] * v, a[i("r"), i("v")] * v, a[i("p"), i("p")],
                a[i("r"), i("p")], a[i("p"), i("r")], a[i("r"), i("r")])
        for name, o, c in zip(("Yv", "Lb", "Nb", "Lp", "Np", "Lr", "Nr"), ours, ref):
            # 3 % (the tables hold 3 digits; trim alpha differs from CR-2144's by up to 0.15 deg),
            # or 0.003 1/s for the small N'_p
            assert o == pytest.approx(c, rel=0.03, abs=0.003 if name == "Np" else 0.0), (fc, name, o, c)


# Normal cruise of a 747-100/200 (FL310-FL370 at M 0.80-0.86, 250-330 t; FL390-FL410 when
# light) and what published data say it can reach: BADA 3's B742 (747-200F) maximum altitude,
# 33,180 ft at its 356,000 kg MTOW with a mass gradient of 0.06561 ft/kg (ISA, allowing about
# 300 ft/min of residual climb at maximum climb thrust; EUROCONTROL BADA 3 OPF, read through
# a public transcription).
def bada_max_altitude_ft(weight_kg):
    return min(45000.0, 33180.0 + 0.06561 * (356000.0 - weight_kg))


CRUISE = [(w, fl, mach) for w in (250, 290, 330) for fl in (310, 330, 350, 370, 390, 410)
          for mach in (0.80, 0.84, 0.86) if fl * 100 <= bada_max_altitude_ft(w * 1000.0)] \
    + [(250, 410, mach) for mach in (0.80, 0.84, 0.86)]


@pytest.mark.parametrize("case", CRUISE, ids=lambda c: f"{c[0]}t-FL{c[1]}-M{c[2]}")
def test_normal_cruise_trims_below_maximum_continuous_thrust(model, case):
    w, fl, mach = case
    h = height_of(fl * 100 * FT)
    r = trim(model, Condition(airspeed=true_airspeed(h, mach=mach), altitude=h, params=loading(w)))
    assert r.inputs["fcs/throttle-cmd-norm[1]"] < rating_throttle("mct", model)


@pytest.mark.parametrize("w", [290, 330])
def test_beyond_the_toga_ceiling_the_trim_names_the_throttle_at_its_limit(model, w):
    mct, mach = rating_throttle("mct", model), 0.84
    c = cruise_ceiling(w * 1000.0, mach, rating="toga", model=model)
    assert c.limited and c.throttle <= 1.0
    below, above = c.altitude - 300.0, c.altitude + 300.0
    r = trim(model, Condition(airspeed=true_airspeed(below, mach=mach), altitude=below, params=loading(w)))
    assert mct < r.inputs["fcs/throttle-cmd-norm[1]"] < 1.0       # between MCT and TOGA just below it
    with pytest.raises(TrimError, match=r"throttle-cmd-norm\[1\] at its upper limit"):
        trim(model, Condition(airspeed=true_airspeed(above, mach=mach), altitude=above, params=loading(w)))
    # and it lies above BADA's maximum altitude (which keeps 300 ft/min at maximum climb thrust)
    assert pressure_altitude(c.altitude) / FT > bada_max_altitude_ft(w * 1000.0)


@pytest.mark.parametrize("weight_lb", [650000, 700000, 750000, 785000])
def test_thrust_limited_ceiling_against_bada(model, weight_lb):
    """Maximum altitude at maximum climb thrust (the model's MCT) with 300 ft/min left, M 0.84.

    BADA's B742 has the thrust of a 53,000 lbf JT9D-7Q (its maximum-cruise thrust at FL350,
    12,050 lbf an engine, is the -7Q's published 11,950 within 1 %), so the model is given that
    take-off rating here. Tolerance 1,500 ft: the model's ceiling moves about 270 ft per 1 % of
    thrust or drag, and its maximum-climb line is 2.8-3.1 % below BADA's at FL310-FL350, its cruise
    drag within 2 % of BADA's polar, the engine class uncertain by 3 % (-7Q against -7R4G2).
    """
    kg = weight_lb * LB
    c = cruise_ceiling(kg, 0.84, rating="mct", climb_rate=300 * FT / 60, model=model,
                       params={"propulsion/b747/takeoff-thrust-lbs": 53000 * LBF})
    assert c.limited
    assert pressure_altitude(c.altitude) / FT == pytest.approx(bada_max_altitude_ft(kg), abs=1500.0)


def _flight1862():
    return {"failures/engine[3]/separated": 1, "failures/engine[4]/separated": 1,
            "failures/hydraulics[3]/lost": 1, "failures/hydraulics[4]/lost": 1,
            "failures/wing-right/leading-edge-damage": 1, "inertia/fuel-lbs": 240968 * LBF}


def test_flight1862_needs_full_rudder_most_wheel_and_thrust_between_mct_and_toga(model):
    """Book ch. 7: 317,460 kg, 260 KIAS: level flight between MCT and TOGA, full rudder, 60-70 % wheel.

    A calibration, not a check of the model: the leading-edge damage's increments (dCL, dCD) were
    sized so that this throttle (93 % of TOGA) and this wheel (65 %) come out, so the test guards the
    sizing against later changes of the model under it. Only the full rudder (no zero-sideslip trim)
    was not sized. The checks the sizing did not use are in tests/model/test_flight_envelope.py (the
    3.5 deg low-drag approach, its margins against thrust variations, the lower weights)."""
    h = 6500 * FT
    v = true_airspeed(h, kcas=260)
    with pytest.raises(TrimError):   # the rudder cannot hold zero sideslip
        trim(model, Condition(airspeed=v, altitude=h, params=_flight1862()))
    r = trim(model, Condition(airspeed=v, altitude=h, params=_flight1862(), free_sideslip=True,
                              fixed={"fcs/rudder-cmd-norm": 1.0}))
    u = r.inputs
    weight, idle = out(model, r, ["inertia/weight-lbs", "propulsion/b747/idle-fraction"])
    mct = jsbsim_at(r)["propulsion/b747/mct-fraction"]
    assert weight / LBF * LB == pytest.approx(317460, rel=1e-3)
    thr = u["fcs/throttle-cmd-norm[1]"]
    share = idle + (1 - idle) * thr            # thrust as a fraction of TOGA
    assert mct < share < 1.0
    assert 0.60 <= abs(u["fcs/aileron-cmd-norm"]) <= 0.70
    # the wheel is to the left: the right wing's lost lift outweighs the CG moving left
    assert u["fcs/aileron-cmd-norm"] < 0
    assert out(model, r, ["propulsion/engine[3]/thrust-lbs"])[0] == 0.0


def test_engine_separation_removes_mass_and_moves_the_cg_left(model):
    x, u = model.x0(h=2000.0, u=150.0), model.u0()
    names = ["inertia/weight-lbs", "inertia/cg-y-in", "inertia/ixx-slugs_ft2"]
    intact = np.array(model.output_function(names)(x, u, model.p0())).ravel()
    sep = np.array(model.output_function(names)(x, u, model.p0(**{"failures/engine[3]/separated": 1,
                                                                    "failures/engine[4]/separated": 1}))).ravel()
    assert (intact[0] - sep[0]) / LBF == pytest.approx(2 * POD_LB, rel=1e-9)
    assert sep[1] < -0.02 < intact[1] + 1e-9          # metres: CG left of the centre line
    assert sep[2] < intact[2]


def _run(fdm, seconds, record):
    out_ = []
    for _ in range(int(round(seconds * 120))):
        fdm.run()
        out_.append([fdm[p] for p in record])
    return np.array(out_)


@pytest.fixture(scope="module")
def cruise(model):
    h = 10000 * FT
    return trim(model, Condition(airspeed=true_airspeed(h, kcas=280), altitude=h, params=loading(300)))


def test_rudder_runaway_reaches_its_blowdown_limit_at_the_maximum_rate(cruise):
    fdm = jsbsim_at(cruise)
    fdm["failures/rudder-upper/runaway"] = 1
    rec = _run(fdm, 2.0, ["fcs/rudder-upper-pos-rad", "hydraulics/rudder-upper/blowdown-rad",
                          "fcs/b747/rudder-rate-rad_sec", "fcs/rudder-lower-pos-rad"])
    pos, limit, rate = rec[:, 0], rec[-1, 1], rec[0, 2]
    speed = np.diff(pos) * 120
    assert speed.max() == pytest.approx(rate, rel=1e-6)      # at its rate limit
    assert pos[-1] == pytest.approx(limit, rel=1e-3)         # and at its limit
    t_reach = np.argmax(pos > 0.99 * limit) / 120
    assert t_reach < limit / rate + 0.4
    assert abs(rec[-1, 3]) < 1e-3                            # the lower rudder is not affected


def test_stabilizer_runaway_trims_nose_down_at_its_trim_rate(cruise):
    fdm = jsbsim_at(cruise)
    s0 = fdm["fcs/stabilizer-pos-rad"]
    fdm["failures/stabilizer/runaway"] = 1
    rec = _run(fdm, 5.0, ["fcs/stabilizer-pos-rad", "fcs/b747/stabilizer-rate-rad_sec"])
    rate = (rec[-1, 0] - rec[-61, 0]) / 0.5
    assert rate == pytest.approx(rec[0, 1], rel=1e-3)        # 0.5 deg/s on two motors
    fdm2 = jsbsim_at(cruise)
    fdm2["failures/hydraulics[3]/lost"] = 1
    fdm2["failures/stabilizer/runaway"] = 1
    rec2 = _run(fdm2, 5.0, ["fcs/stabilizer-pos-rad"])
    assert (rec2[-1, 0] - rec2[-61, 0]) / 0.5 == pytest.approx(rate / 2, rel=1e-3)   # one motor: half rate
    assert rec[-1, 0] > s0


def test_losing_hydraulics_3_and_4_floats_the_right_elevators_and_keeps_the_left(cruise):
    fdm = jsbsim_at(cruise)
    fdm["fcs/elevator-cmd-norm"] = -0.3
    _run(fdm, 1.0, [])
    e0 = fdm["fcs/elevator-left-outboard-pos-rad"]
    fdm["failures/hydraulics[3]/lost"] = 1
    fdm["failures/hydraulics[4]/lost"] = 1
    rec = _run(fdm, 3.0, ["fcs/elevator-right-outboard-pos-rad", "fcs/elevator-right-inboard-pos-rad",
                          "fcs/elevator-left-outboard-pos-rad", "fcs/b747/float-rate-rad_sec"])
    float_rate = rec[0, 3]
    assert np.diff(rec[:, 0]).max() * 120 == pytest.approx(float_rate, rel=1e-6)   # floats back
    assert abs(rec[-1, 0]) < 1e-6 and abs(rec[-1, 1]) < 1e-6
    assert rec[-1, 2] == pytest.approx(e0, rel=1e-6)                               # system 1 holds it


def test_stuck_aileron_holds_while_the_wheel_moves(cruise):
    fdm = jsbsim_at(cruise)
    fdm["fcs/aileron-cmd-norm"] = 0.5
    _run(fdm, 1.0, [])
    a0 = fdm["fcs/aileron-left-inboard-pos-rad"]
    fdm["failures/aileron-left-inboard/stuck"] = 1
    fdm["fcs/aileron-cmd-norm"] = -0.5
    rec = _run(fdm, 1.0, ["fcs/aileron-left-inboard-pos-rad", "fcs/aileron-right-inboard-pos-rad"])
    assert np.all(rec[:, 0] == a0)               # held from the pass the failure comes
    assert rec[-1, 1] == pytest.approx(0.5 * 0.3490659, rel=1e-3)


def test_vertical_tail_loss_makes_the_aircraft_directionally_unstable(model, cruise):
    x = cruise.x.copy()
    f = model.output_function(["aero/moment/yaw"])
    def cn_beta(p):
        dv = 1.0
        xp = x.copy()
        xp[4] += dv
        return float(f(xp, cruise.u, p)) - float(f(x, cruise.u, p))
    intact = cn_beta(cruise.p)
    lost = cn_beta(model.p0(**{k: v for k, v in zip(model.params, cruise.p)} | {"failures/vertical-tail/lost": 1.0}))
    assert intact > 0 > lost
