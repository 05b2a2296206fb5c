"""Qball-X4 model physics (book ch. 5 eqs (7)-(9)) and its failure channels."""

import math

import pytest

from afcs.units import LBF_FT

T_STEP = 1.0 / 400.0


def moments(sim):
    """JSBSim total body moments, N m (roll, pitch, yaw)."""
    f = sim.fdm
    return tuple(f[f"moments/{a}-total-lbsft"] * LBF_FT for a in "lmn")


def test_hover_pwm_is_weight_over_four_k(hover):
    sim, geo = hover()
    assert geo.mass == pytest.approx(1.4, rel=1e-6)
    assert geo.motor_gain == 120.0
    assert geo.hover_pwm == pytest.approx(geo.mass * geo.gravity / (4 * 120.0), rel=1e-12)
    sim.initialize()
    thrust = sum(sim.get(f"rotor{i}.thrust") for i in range(1, 5))
    assert thrust == pytest.approx(geo.mass * geo.gravity, rel=1e-9)  # lags start trimmed


@pytest.mark.parametrize("lat_deg", [0.0, 45.4972, 80.0])
def test_hover_holds_within_a_centimetre_for_a_second(hover, lat_deg):
    sim, _ = hover(lat=math.radians(lat_deg))
    res = sim.run(1.0)
    df = res.timeseries
    assert res.completed
    drift = ((df.x - df.x[0]) ** 2 + (df.y - df.y[0]) ** 2 + (df.h - df.h[0]) ** 2) ** 0.5
    assert drift.max() < 0.01
    assert abs(df.phi).max() < 1e-6 and abs(df.theta).max() < 1e-6


def test_motor_lag_has_the_book_bandwidth(hover):
    sim, geo = hover()
    sim.initialize()
    sim.set("pwm1", 2 * geo.hover_pwm)
    n = round((1.0 / 15.0) / T_STEP)
    for _ in range(n):
        sim.fdm.run()
    frac = (sim.get("rotor1.thrust") / (geo.motor_gain * geo.hover_pwm)) - 1.0
    assert frac == pytest.approx(1 - math.exp(-n * T_STEP * 15.0), abs=0.01)


def test_rotor4_loss_gives_three_quarters_thrust_and_its_moments(hover):
    sim, geo = hover()
    sim.initialize()
    t_hover = geo.motor_gain * geo.hover_pwm
    sim.set_failure("failures/rotor[4]/effectiveness", 0.75)
    sim.fdm.run()
    assert sim.get("rotor4.thrust") == pytest.approx(0.75 * t_hover, rel=1e-12)
    for i in (1, 2, 3):
        assert sim.get(f"rotor{i}.thrust") == pytest.approx(t_hover, rel=1e-12)
    roll, pitch, yaw = moments(sim)
    # eq. (8): u_phi = L (T3 - T4); yaw: rotor 4 spins anticlockwise, so losing
    # it leaves the clockwise rotors' reaction: nose left (negative in NED).
    assert roll == pytest.approx(geo.arm * 0.25 * t_hover, rel=1e-6)
    assert pitch == pytest.approx(0.0, abs=1e-9)
    assert yaw == pytest.approx(-geo.torque_ratio * 0.25 * t_hover, rel=1e-6)
    assert geo.torque_ratio == pytest.approx(4.0 / 120.0)


def test_layout_and_spin_directions(hover):
    """Rotor 1 back, 2 front, 3 left, 4 right; 1 and 2 clockwise (ch. 5 sec. 2.3)."""
    sim, geo = hover()
    sim.initialize()
    u = geo.hover_pwm
    sim.set("pwm1", 1.2 * u)  # back rotor pushes harder: nose down, and yaw left
    sim.fdm.run()
    sim.fdm.run()
    _, pitch, yaw = moments(sim)
    assert pitch < 0 and yaw < 0
    sim.set("pwm1", u)
    sim.set("pwm3", 1.2 * u)  # left rotor: roll right, and yaw right
    for _ in range(400):
        sim.fdm.run()
    assert sim.get("phi") > 0 and sim.get("r") > 0


def test_prop_damage_costs_thrust_and_caps_it(hover):
    sim, geo = hover()
    sim.initialize()
    t_max = geo.motor_gain * geo.pwm_max
    assert t_max == pytest.approx(8.0)  # book section 4.6
    sim.set_failure("failures/rotor[2]/prop-damage", 0.25)
    sim.fdm.run()
    # less thrust at the same command ...
    assert sim.get("rotor2.thrust") == pytest.approx(0.75 * geo.motor_gain * geo.hover_pwm)
    # ... and at full command the top speed caps it
    sim.set("pwm2", 2 * geo.pwm_max)
    for _ in range(800):
        sim.fdm.run()
    assert sim.get("rotor2.thrust") == pytest.approx(0.75 * t_max, rel=1e-9)
    assert sim.get("rotor1.thrust") == pytest.approx(geo.motor_gain * geo.hover_pwm)


def test_total_thrust_loss_scales_all_four(hover):
    sim, geo = hover()
    sim.initialize()
    sim.set_failure("failures/rotors/effectiveness", 0.82)
    sim.fdm.run()
    for i in range(1, 5):
        assert sim.get(f"rotor{i}.thrust") == pytest.approx(0.82 * geo.motor_gain * geo.hover_pwm)
    assert moments(sim) == pytest.approx((0.0, 0.0, 0.0), abs=1e-9)


def test_pwm_limits(hover):
    sim, geo = hover()
    sim.initialize()
    sim.set("pwm1", 1.0)
    sim.set("pwm2", -1.0)
    sim.fdm.run()
    assert sim.get("rotor1.pwm") == pytest.approx(geo.pwm_max)
    assert sim.get("rotor2.pwm") == 0.0


def test_sits_on_the_ground_and_takes_off(hover):
    from afcs.sim import Simulation

    sim = Simulation("QballX4")
    sim.set_initial()  # resting on the ground
    res = sim.run(2.0)
    assert res.completed
    assert res.timeseries.h.iloc[-1] == pytest.approx(0.25, abs=0.01)
    assert abs(res.timeseries.x.iloc[-1]) < 1e-3
    sim2 = Simulation("QballX4")
    sim2.set_initial()
    for i in range(1, 5):
        sim2.set(f"pwm{i}", 0.035)  # 16.8 N against 13.7 N of weight
    res2 = sim2.run(2.0)
    assert res2.completed and res2.timeseries.h.iloc[-1] > 1.0
