"""CH-47 (book ch. 6 Appendix A/B): hover and forward-flight trims in JSBSim, rotor physics."""

import math

import numpy as np
import pytest

from afcs.model import load, trim
from afcs.model.check import jsbsim_at
from afcs.model.trim import Condition
from afcs.sim import Simulation
from afcs.units import FT

KT = 1852.0 / 3600.0
MASS = 14968.6          # Appendix B


@pytest.fixture(scope="module")
def model():
    return load("CH47")


@pytest.fixture(scope="module")
def hover(model):
    return trim(model, Condition(hover=True, altitude=100.0))


def _out(model, r, names):
    return np.array(model.output_function(names)(r.x, r.u, r.p)).reshape(-1)


def test_hover_trim_holds_in_jsbsim(hover):
    fdm = jsbsim_at(hover)
    acc = [fdm[f"accelerations/{a}dot-ft_sec2"] * FT for a in "uvw"] + \
          [fdm[f"accelerations/{a}dot-rad_sec2"] for a in "pqr"]
    assert max(abs(a) for a in acc) < 1e-5
    h0 = fdm["position/h-sl-ft"] * FT
    for _ in range(10 * 120):
        fdm.run()
    assert abs(fdm["position/h-sl-ft"] * FT - h0) < 0.01
    assert fdm["velocities/vt-fps"] * FT < 0.01


def test_hover_rotor_state_is_momentum_theory(model, hover):
    """Each rotor's own inflow is Glauert's for its thrust; the thrusts carry the weight."""
    ct_f, ct_r, lam_f, lam_r, tf, tr, tilt_f, tilt_r = _out(model, hover, [
        "propulsion/ch47/front/CT", "propulsion/ch47/rear/CT", "propulsion/ch47/front/inflow",
        "propulsion/ch47/rear/inflow", "propulsion/ch47/front/thrust-N", "propulsion/ch47/rear/thrust-N",
        "propulsion/ch47/front/tilt-lon-rad", "propulsion/ch47/rear/tilt-lon-rad"])
    for ct, lam in ((ct_f, lam_f), (ct_r, lam_r)):
        assert lam == pytest.approx(math.sqrt(ct / 2.0), rel=1e-6)     # hover: lambda = sqrt(CT/2)
    weight = MASS * 9.81
    # vertical components of the thrusts and the fuselage's nil download at zero speed
    vertical = tf * math.cos(tilt_f) + tr * math.cos(tilt_r)
    assert vertical == pytest.approx(weight, rel=0.01)
    # blade loading of a heavy-lift tandem: C_T / sigma about 0.06
    assert 0.05 < ct_f / 0.08459 < 0.07
    coll = hover.inputs["fcs/ch47/collective-cm"] * 100.0
    theta75 = 0.734 * coll
    assert 8.0 < theta75 < 11.0          # deg, within the 0-16 deg range


def test_forward_flight_trim_starts_in_equilibrium(model):
    r = trim(model, Condition(airspeed=50 * KT, altitude=300.0))
    fdm = jsbsim_at(r)
    acc = [fdm[f"accelerations/{a}dot-ft_sec2"] * FT for a in "uvw"] + \
          [fdm[f"accelerations/{a}dot-rad_sec2"] for a in "pqr"]
    assert max(abs(a) for a in acc) < 1e-3
    theta0, v0 = fdm["attitude/theta-rad"], fdm["velocities/vt-fps"] * FT
    for _ in range(2 * 120):
        fdm.run()
    # the bare tandem is unstable in pitch at speed (a real mode near +0.45 1/s): a short hold
    assert abs(fdm["attitude/theta-rad"] - theta0) < math.radians(0.2)
    assert abs(fdm["velocities/vt-fps"] * FT - v0) < 0.05


def test_simulation_starts_the_inflow_integrators_at_the_trim(hover):
    sim = Simulation("CH47", dt=1.0 / 120.0)
    sim.set_trim(hover)
    res = sim.run(5.0, record_hz=10.0)
    df = res.timeseries
    assert res.completed
    assert (df["h"] - df["h"].iloc[0]).abs().max() < 0.01
    assert df["front.inflow"].iloc[-1] == pytest.approx(hover.state["propulsion/ch47/front/inflow-integral"], rel=1e-6)


def test_collective_climbs_and_pedal_yaws(model, hover):
    """Control sense: more collective lifts; right pedal yaws the nose right; aft stick pitches up."""
    x, u, p = hover.x, hover.u.copy(), hover.p
    base = np.array(model.f(x, u, p)).ravel()
    k = model.inputs.index("fcs/ch47/collective-cm")
    u1 = u.copy(); u1[k] += 0.01
    assert np.array(model.f(x, u1, p)).ravel()[5] < base[5] - 0.1        # w-dot: upwards
    k = model.inputs.index("fcs/ch47/pedal-cm")
    u2 = u.copy(); u2[k] += 0.01
    assert np.array(model.f(x, u2, p)).ravel()[11] > base[11] + 1e-3     # r-dot: nose right
    k = model.inputs.index("fcs/ch47/longitudinal-cm")
    u3 = u.copy(); u3[k] += 0.01
    assert np.array(model.f(x, u3, p)).ravel()[10] > base[10] + 1e-3     # q-dot: stick aft, nose up
    k = model.inputs.index("fcs/ch47/lateral-cm")
    u4 = u.copy(); u4[k] += 0.01
    assert np.array(model.f(x, u4, p)).ravel()[9] > base[9] + 1e-3       # p-dot: stick right, roll right


def test_dash_schedule_gives_the_stick_a_positive_gradient(model):
    """Bare, the trimmed stick comes back aft above 40 kt; with the DASH on its schedule it keeps going forward."""
    kt = 1852.0 / 3600.0
    speeds = [0.0, 20.0, 40.0, 60.0, 80.0, 100.0, 120.0]

    def stick(engaged):
        out = []
        for v in speeds:
            c = dict(hover=True) if v == 0 else dict(airspeed=v * kt)
            r = trim(model, Condition(altitude=300.0, params={"fcs/ch47/afcs-engage": engaged}, **c))
            out.append(r.inputs["fcs/ch47/longitudinal-cm"])
        return np.array(out)

    bare, dash = stick(0.0), stick(1.0)
    assert np.all(np.diff(dash) < 0)                   # forward (negative) with speed throughout
    assert bare[-1] - bare[2] > 0.01                   # bare: 1.4 cm back aft from 40 to 120 kt
    np.testing.assert_allclose(dash[:3], bare[:3], atol=1e-6)   # no DASH up to 40 kt
    # above 40 kt the stick follows 0.05 cm/kt
    np.testing.assert_allclose(np.diff(dash[2:]) / 20.0, -0.0005, rtol=0.1)
