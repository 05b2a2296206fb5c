"""The envelope of the identified aircraft (afcs.fdd.envelope): its equilibria are the aircraft's.

Given the failed B747RECOVER's exact regression (what a perfect identification would hold), an
equilibrium the linear envelope finds is put back into the compiled model, surfaces and thrusts
as found: its body accelerations are those of a steady flight, to within the linearisation."""

import math

import numpy as np
import pytest

from afcs.errors import ParameterError
from afcs.fdd.envelope import IdentifiedAircraft, IdentifiedEquilibria, identified_envelope
from afcs.model import load, trim
from afcs.model.trim import Condition, true_airspeed
from afcs.scenarios.recover import loading
from afcs.scenarios.recover_ftc import _engine_model, b747_effectors, geometry, identification_truth
from afcs.sim import Simulation
from afcs.units import FT

H = 3000 * FT
FAIL = {"failures/engine[3]/separated": 1, "failures/engine[4]/separated": 1,
        "failures/hydraulics[3]/lost": 1, "failures/hydraulics[4]/lost": 1,
        "failures/wing-right/leading-edge-damage": 1}


@pytest.fixture(scope="module")
def failed():
    """The Flight 1862 aircraft trimmed at 210 KIAS, flaps 10, and its exact regression there."""
    model = load("B747RECOVER")
    params = {**loading(300e3, model=model), **FAIL, "fcs/flap-cmd-deg": math.radians(10.0)}
    tr = trim(model, Condition(airspeed=true_airspeed(H, kcas=210.0), altitude=H, params=params,
                               free_sideslip=True, fixed={"fcs/rudder-cmd-norm": 0.3}))
    sim = Simulation("B747RECOVER", dt=1.0 / 120.0)
    sim.set_trim(tr)
    row = sim.run(0.1).timeseries.iloc[-1]
    eff = [e for e in b747_effectors(model) if e.kind != "engine"]
    theta, _ = identification_truth(model, tr, row, FAIL)
    lo = tuple(max(e.lower, -row[e.limit]) if e.limit else e.lower for e in eff)
    hi = tuple(min(e.upper, row[e.limit]) if e.limit else e.upper for e in eff)
    em = _engine_model(model, tr)
    ac = IdentifiedAircraft(np.nan_to_num(theta), geometry(model, tr), lo, hi,
                            tuple(float(row[e.position]) for e in eff), tuple(bool(row[e.power] > 0) for e in eff),
                            em.max_thrust, em.idle, (False, False, True, True))
    return model, tr, eff, ac, em


def _accelerations(model, tr, eff, em, pt, turn_rate=0.0):
    """Body accelerations of the compiled model at an equilibrium of the linear one (SI)."""
    x = np.array(tr.x, dtype=float)
    st = model.states
    v, a, b = pt["tas_mps"], pt["alpha_rad"], pt["beta_rad"]
    x[st.index("u"):st.index("w") + 1] = v * np.array([math.cos(a) * math.cos(b), math.sin(b),
                                                      math.sin(a) * math.cos(b)])
    phi = pt["bank_rad"]
    sg = math.sin(pt["gamma_rad"])
    # the pitch attitude that gives the flight-path angle found (the linear model's kinematics)
    ca_, sa, cb, sb = math.cos(a), math.sin(a), math.cos(b), math.sin(b)
    k1, k2 = ca_ * cb, math.sin(phi) * sb + math.cos(phi) * sa * cb
    r = math.hypot(k1, k2)
    theta = math.asin(sg / r) + math.atan2(k2, k1)
    x[st.index("phi")], x[st.index("theta")] = phi, theta
    kin = np.array([-math.sin(theta), math.sin(phi) * math.cos(theta), math.cos(phi) * math.cos(theta)])
    x[st.index("p"):st.index("r") + 1] = turn_rate * kin
    for e, d in zip(eff, pt["surfaces_rad"]):
        x[st.index(f"fcs/{e.position.replace('_', '-')}-pos-rad")] = d
    tmax = em.max_thrust(x[st.index("h")], v)
    for n, t in enumerate(pt["thrust_n"], start=1):
        if t > 0:
            x[st.index(f"propulsion/engine[{n}]/spool-norm")] = (t / tmax - em.idle) / (1 - em.idle)
    xdot = np.array(model.f(x, tr.u, tr.p), dtype=float).reshape(-1)
    return xdot[3:6], xdot[9:12]


def test_on_the_true_regression_the_envelope_points_are_equilibria_of_the_compiled_aircraft(failed):
    model, tr, eff, ac, em = failed
    tas = true_airspeed(H, kcas=210.0)
    eq = IdentifiedEquilibria(ac, H, math.radians(12.0))
    climb = eq.solve((0.0, -1.0, 0.0), speed=tas)
    assert climb is not None and abs(climb["bank_rad"]) <= math.radians(5.0) + 1e-7     # IPOPT relaxes bounds by 1e-8
    lin, rot = _accelerations(model, tr, eff, em, climb)
    # the linear model is exact at the trim; the climb moves alpha, beta and the surfaces a little
    assert np.abs(lin).max() < 0.05 and np.abs(rot).max() < math.radians(0.05), (lin, rot)
    # steeper than the optimum, the same equilibrium with the gradient held is infeasible
    assert eq.solve((0.0, 0.0, 0.0), speed=tas, gamma=climb["gamma_rad"] + math.radians(0.05)) is None
    assert eq.solve((0.0, 0.0, 0.0), speed=tas, gamma=climb["gamma_rad"] - math.radians(0.05)) is not None
    # a level turn at 15 deg (1.04 g: the linear model's alpha range); its largest bank, further from the
    # straight flight it was linearised at, is what docs/scenarios/recover.md compares with the truth
    turns = IdentifiedEquilibria(ac, H, math.radians(12.0), turn=True)
    left = turns.solve((0.0, 0.0, 0.0), speed=tas, gamma=0.0, bank_range=(-math.radians(15.0),) * 2)
    assert left is not None and left["turn_rate_rps"] < 0.0
    lin, rot = _accelerations(model, tr, eff, em, left, left["turn_rate_rps"])
    assert np.abs(lin).max() < 0.05 and np.abs(rot).max() < math.radians(0.05), (lin, rot)


def test_the_envelope_of_a_lost_surface_holds_it_where_it_is(failed):
    _, _, eff, ac, _ = failed
    tas = true_airspeed(H, kcas=210.0)
    env = identified_envelope(ac, H, tas, math.radians(12.0))
    assert env.min_speed < tas and env.bank_left < 0 < env.bank_right
    pt = env.points["max_climb"]
    for e, d, moving, pos in zip(eff, pt["surfaces_rad"], ac.moving, ac.position):
        if not moving:
            assert d == pytest.approx(pos), e.name
    # all its surfaces stuck where they are, the aircraft has less: a lower climb, shallower turns
    stuck = IdentifiedAircraft(ac.theta, ac.geometry, ac.lower, ac.upper, ac.position,
                               tuple(False for _ in ac.moving), ac.max_thrust, ac.idle, ac.engine_out)
    worse = identified_envelope(stuck, H, tas, math.radians(12.0))
    assert not worse.max_climb > env.max_climb
    with pytest.raises(ParameterError, match="theta"):
        IdentifiedAircraft(ac.theta[:-1], ac.geometry, ac.lower, ac.upper, ac.position, ac.moving,
                           ac.max_thrust, ac.idle, ac.engine_out)
