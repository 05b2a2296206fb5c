import math

import pytest

from afcs.laws import PID, PIDGains, Waypoints


def test_waypoints_are_smooth_and_hit_their_points():
    w = Waypoints([0.0, 2.0, 5.0], [(0, 0, 0), (1, 2, -1), (1, 2, -1)])
    assert w(2.0).pos == pytest.approx((1, 2, -1))
    assert w(-1.0).pos == (0, 0, 0) and w(9.0).pos == (1, 2, -1)
    # velocity is the derivative of position, acceleration of velocity
    h = 1e-6
    for t in (0.3, 1.0, 1.7):
        dp = [(a - b) / (2 * h) for a, b in zip(w(t + h).pos, w(t - h).pos)]
        dv = [(a - b) / (2 * h) for a, b in zip(w(t + h).vel, w(t - h).vel)]
        assert dp == pytest.approx(list(w(t).vel), rel=1e-5, abs=1e-6)
        assert dv == pytest.approx(list(w(t).acc), rel=1e-4, abs=1e-6)
    # minimum-jerk peak speed is 15/8 of the mean speed
    assert w(1.0).vel[0] == pytest.approx(15 / 8 * 0.5)


def test_waypoints_reject_bad_input():
    with pytest.raises(ValueError):
        Waypoints([0.0, 0.0], [(0, 0, 0), (1, 0, 0)])
    with pytest.raises(ValueError):
        Waypoints([0.0], [(0, 0)])


def test_pid_integral_clamps_and_derivative_acts_on_rate():
    pid = PID(PIDGains(kp=1.0, ki=2.0, kd=0.5, i_limit=1.0), dt=0.01)
    assert pid(0.0, -2.0) == pytest.approx(-1.0)
    for _ in range(1000):
        out = pid(1.0, 0.0)
    assert out == pytest.approx(1.0 + 1.0)
    pid.reset()
    assert pid(0.0, 0.0) == 0.0
    assert not math.isnan(PID(PIDGains(kp=1.0), 0.01)(1.0, 0.0))


def test_circle_derivatives_are_consistent():
    import numpy as np

    from afcs.laws.references import Circle

    c = Circle((1.0, 2.0, -3.0), radius=1.5, period=8.0, t_start=1.0, ramp=2.0, start_angle=0.7)
    assert c(0.0).pos == (1.0, 2.0, -3.0) and c(0.5).vel == (0.0, 0.0, 0.0)
    h = 1e-5
    for t in (1.5, 2.5, 3.0, 6.0):
        v = (np.array(c(t + h).pos) - np.array(c(t - h).pos)) / (2 * h)
        a = (np.array(c(t + h).vel) - np.array(c(t - h).vel)) / (2 * h)
        assert np.allclose(v, c(t).vel, atol=1e-8) and np.allclose(a, c(t).acc, atol=1e-7)
    # on the circle at every time, at full rate once spun up
    for t in (2.0, 4.0, 9.0):
        p = c(t).pos
        assert np.hypot(p[0] - c.centre[0], p[1] - c.centre[1]) == pytest.approx(1.5)
    assert np.hypot(*c(5.0).vel[:2]) == pytest.approx(1.5 * 2 * np.pi / 8.0)


def test_command_filter_tracks_with_its_derivatives():
    from afcs.laws.quadrotor import CommandFilter

    f = CommandFilter(omega=40.0)
    f.reset(0.0)
    for _ in range(400):
        y, dy, ddy = f(1.0, 0.005)
    assert y == pytest.approx(1.0, abs=1e-6) and abs(dy) < 1e-4


def test_command_filter_refuses_a_step_it_would_blow_up_at():
    from afcs.laws.quadrotor import CommandFilter

    f = CommandFilter(omega=40.0)
    for _ in range(300):
        y, _, _ = f(1.0, 0.02)          # w dt = 0.8: still stable
    assert y == pytest.approx(1.0, abs=1e-6)
    with pytest.raises(ValueError, match="step below"):
        f(1.0, 0.025)                   # w dt = 1: diverges with zeta = 1
