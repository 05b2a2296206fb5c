"""The compiled steps of the baseline laws (afcs.laws.kernels) against the building blocks they compile."""

import math

import numpy as np
import pytest

from afcs.laws import PID, CascadedPID, CascadedPIDSettings, QuadrotorGeometry, Waypoints
from afcs.laws.kernels import minimum_jerk
from afcs.laws.quadrotor import thrust_and_attitude

GEO = QuadrotorGeometry(mass=1.4, gravity=9.80, ixx=0.03, iyy=0.03, izz=0.04, arm=0.2, motor_gain=120.0,
                        torque_ratio=1 / 30, pwm_max=0.0667)


def _by_blocks(settings, geo, psi_ref, eff, pids, ref, m):
    """One CascadedPID step composed from the interpreted blocks: PID, thrust_and_attitude, mix, clip_pwm."""
    (xr, yr, zr), (vxr, vyr, vzr), (axr, ayr, azr) = ref
    a = (axr + pids[0](xr - m["x"], vxr - m["vn"]), ayr + pids[1](yr - m["y"], vyr - m["ve"]),
         azr + pids[2](zr - m["z"], vzr - m["vd"]))
    lift, phi_c, theta_c = thrust_and_attitude(a, m["psi"], geo.gravity, settings.max_tilt)
    d = psi_ref - m["psi"]
    u = geo.mix(geo.tilted_thrust(lift, m["phi"], m["theta"]), geo.ixx * pids[3](phi_c - m["phi"], -m["p"]),
                geo.iyy * pids[4](theta_c - m["theta"], -m["q"]),
                geo.izz * pids[5](math.atan2(math.sin(d), math.cos(d)), -m["r"]))
    return geo.clip_pwm(u, eff) + (phi_c, theta_c)


@pytest.mark.parametrize("seed", range(5))
def test_the_compiled_cascaded_pid_is_the_composition_of_its_blocks(seed):
    """Over random states, references and a partial effectiveness, 300 steps of the compiled law equal the
    blocks' step to rounding, integrals included (a steady part of the error saturates some)."""
    rng = np.random.default_rng(seed)
    s = CascadedPIDSettings()
    psi_ref = float(rng.uniform(-3, 3))
    law = CascadedPID(GEO, lambda t: None, s, heading=psi_ref)
    law.effectiveness = eff = float(rng.uniform(0.6, 1.0))
    dt = 1.0 / s.rate_hz
    pids = [PID(g, dt) for g in (s.horizontal, s.horizontal, s.vertical, s.attitude, s.attitude, s.yaw)]
    offset = rng.normal(0.0, 3.0, 3)
    for _ in range(300):
        ref = (tuple(offset + rng.normal(0.0, 1.0, 3)),) + tuple(tuple(rng.normal(0.0, 1.0, 3)) for _ in range(2))
        m = dict(zip(CascadedPID.measures, rng.normal(0.0, 0.4, 12)))
        law.reference = lambda t, ref=ref: ref
        got = law.step(0.0, m)
        want = _by_blocks(s, GEO, psi_ref, eff, pids, ref, m)
        keys = ("pwm1", "pwm2", "pwm3", "pwm4", "phi_cmd", "theta_cmd")
        assert [got[k] for k in keys] == pytest.approx(want, rel=1e-12, abs=1e-15)
    assert any(abs(p.integral) == p.i_max for p in pids), "no integral reached its bound: the clamp is untested"


def test_minimum_jerk_passes_its_waypoints_at_rest_with_consistent_derivatives():
    """The compiled reference reaches each waypoint at its time with zero velocity and acceleration, holds
    the ends outside the times, and its velocity and acceleration are its position's derivatives."""
    times = np.array([0.0, 2.0, 3.5, 6.0])
    pts = np.array([(0.0, 0.0, -1.0), (1.0, -0.5, -1.5), (1.2, 0.4, -1.1), (0.0, 0.0, -1.0)])
    for t, p in zip(times, pts):
        v = minimum_jerk(times, pts, float(t))
        assert v[0:3] == pytest.approx(p, abs=1e-12) and v[3:9] == pytest.approx([0.0] * 6, abs=1e-12)
    assert minimum_jerk(times, pts, -1.0)[0:3] == tuple(pts[0])
    assert minimum_jerk(times, pts, 9.0)[0:3] == tuple(pts[-1])
    h = 1e-5
    for t in (0.7, 2.9, 4.2):
        lo, mid, hi = (np.array(minimum_jerk(times, pts, t + d)) for d in (-h, 0.0, h))
        assert mid[3:6] == pytest.approx((hi[0:3] - lo[0:3]) / (2 * h), rel=1e-6, abs=1e-8)
        assert mid[6:9] == pytest.approx((hi[3:6] - lo[3:6]) / (2 * h), rel=1e-6, abs=1e-7)
    # the reference flies the textbook minimum-jerk blend between its waypoints, rest to rest
    tau = (2.9 - 2.0) / 1.5
    blend = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
    assert Waypoints(times, pts)(2.9).pos == pytest.approx(tuple(pts[1] + (pts[2] - pts[1]) * blend), abs=1e-12)


def test_a_waypoints_reference_flies_as_any_other_callable_does():
    """CascadedPID evaluates a Waypoints reference inside its compiled step; wrapped in a plain callable
    (the interpreted path) the same reference gives the same commands."""
    ref = Waypoints([0.0, 2.0], [(0.0, 0.0, -1.0), (1.0, 1.0, -1.5)])
    a, b = CascadedPID(GEO, ref, heading=0.0), CascadedPID(GEO, lambda t: ref(t), heading=0.0)
    assert a._waypoints is not None and b._waypoints is None
    rng = np.random.default_rng(3)
    for t in np.linspace(0.0, 2.5, 30):
        m = dict(zip(CascadedPID.measures, rng.normal(0.0, 0.3, 12)))
        assert a.step(float(t), m) == b.step(float(t), m)


def test_use_gains_keeps_the_integrals_within_their_new_bounds():
    """Switching gains keeps each integral but clamps it to the new bound, as PID.set_gains does."""
    law = CascadedPID(GEO, lambda t: ((5.0, 5.0, 5.0), (0.0,) * 3, (0.0,) * 3), heading=0.0)
    m = dict.fromkeys(CascadedPID.measures, 0.0)
    for _ in range(2000):
        law.step(0.0, m)                       # a large, steady error winds every position integral up
    s = CascadedPIDSettings()
    assert law._integral[0] == pytest.approx(s.horizontal.i_limit / s.horizontal.ki)
    tight = CascadedPIDSettings(horizontal=type(s.horizontal)(kp=4.0, ki=4.0, kd=3.6, i_limit=2.0))
    law.use_gains(tight)
    assert law._integral[0] == pytest.approx(2.0 / 4.0) and law._integral[2] == pytest.approx(
        s.vertical.i_limit / s.vertical.ki)


def test_the_mixing_s_effectiveness_is_a_number_in_0_1():
    """The PWMs are divided by the effectiveness: 0, a negative, above 1, a NaN or a string is refused."""
    from afcs.errors import ParameterError

    law = CascadedPID(GEO, Waypoints([0.0], [(0.0, 0.0, -1.0)]), heading=0.0)
    law.effectiveness = 0.6
    assert law.effectiveness == 0.6
    for bad in (0.0, -0.5, 1.2, float("nan"), "half"):
        with pytest.raises(ParameterError, match="effectiveness"):
            law.effectiveness = bad
    assert law.effectiveness == 0.6
