"""The navigation chain on JSBSim's truth (issue 21 part 2): the B747RECOVER's first 300 s of the RECOVER
profile (straight and level, then the right turn at about 133 s) with the baseline autopilot."""

import math

import numpy as np
import pytest

from afcs.errors import AfcsError, ParameterError
from afcs.nav.imu import GRADES
from afcs.nav.onboard import Navigator, NavSettings
from afcs.scenarios.ins import fly_profile


def _fly(settings, duration=300.0):
    res = fly_profile(settings, duration)
    assert res.reason == "completed"
    return res.timeseries


@pytest.fixture(scope="module")
def perfect():
    return _fly(NavSettings(imu=GRADES["navigation"].scaled(0.0), gnss=None, initial_errors=False))


def test_with_a_perfect_imu_the_ins_follows_jsbsim_through_the_turn(perfect):
    """Free inertial, exact increments of JSBSim's rates and specific force: after 300 s, a 25 deg turn
    among them, the INS is within 2.5 m of JSBSim horizontally and 0.1 deg in attitude (the vertical
    channel, unaided, within 3 m).

    The first interval's velocity error is below 1.5 mm/s: it was 4.1 mm/s while that interval took half
    of the specific force JSBSim reports at the initial condition, which is the IC's evaluation (0.25
    m/s^2 off), not the first step's. Measured now 1.0 mm/s there and 1.99 m after 300 s (0.26 m before
    the turn), at a 40 and at a 120 Hz IMU alike. The 1.1 m measured before was that start error and the
    turn's of opposite sign; what the turn adds (a velocity error of about 2 cm/s) is not explained yet
    (docs/nav.md)."""
    df = perfect
    assert df["phi"].abs().max() > math.radians(20.0)                       # the turn was flown
    assert df["nav_err_v"].iloc[1] < 1.5e-3
    assert np.hypot(df["nav_err_n"], df["nav_err_e"]).max() < 2.5
    assert df["nav_err_d"].abs().max() < 3.0
    assert df["nav_err_att"].max() < math.radians(0.1)
    assert df["nav_err_v"].max() < 0.05


def test_aided_a_tactical_ins_stays_inside_its_bounds_and_an_outage_grows_and_recovers():
    """Tactical IMU and a 1 Hz M8 receiver, 60 s outage over the turn (100-160 s): the errors stay
    within 3 sigma nearly always, grow in the outage and come back after it."""
    df = _fly(NavSettings(outages=((100.0, 160.0),)))
    horiz = np.hypot(df["nav_err_n"], df["nav_err_e"])
    inside = ((df["nav_err_n"].abs() <= 3 * df["nav_sig_n"]) & (df["nav_err_e"].abs() <= 3 * df["nav_sig_e"]))
    assert inside.mean() > 0.95
    aided = horiz[(df["t"] > 40.0) & (df["t"] < 100.0)]
    at_end = horiz[(df["t"] > 155.0) & (df["t"] < 160.0)]
    after = horiz[(df["t"] > 250.0)]
    assert np.sqrt(np.mean(aided ** 2)) < 2.5
    sig_end = np.hypot(df["nav_sig_n"], df["nav_sig_e"])[(df["t"] > 155.0) & (df["t"] < 160.0)].mean()
    sig_aided = np.hypot(df["nav_sig_n"], df["nav_sig_e"])[(df["t"] > 40.0) & (df["t"] < 100.0)].mean()
    assert sig_end > 3.0 * sig_aided
    assert at_end.max() < 3.0 * sig_end
    assert np.sqrt(np.mean(after ** 2)) < 2.5
    assert df.loc[(df["t"] > 100.5) & (df["t"] < 160.0), "nav_fix"].sum() == 0.0     # no fix in the outage


def test_bad_navigation_settings_are_refused():
    with pytest.raises(ParameterError, match="not a divisor"):
        NavSettings(imu_hz=40.0, gnss_hz=3.0)
    with pytest.raises(ParameterError, match="outside the run"):
        Navigator(NavSettings(outages=((250.0, 400.0),)), duration=300.0)
    # checked where they are given, not at the run's first step
    for kwargs, message in (({"imu": "automotive"}, "unknown IMU grade"), ({"gnss": "galileo"}, "unknown GNSS"),
                            ({"gnss_hz": 0.0}, "outside 0.1-20 Hz"), ({"imu_hz": float("nan")}, "not a number"),
                            ({"latency": 5.0}, "latency"), ({"lever_arm": (0.0, float("inf"), 0.0)}, "lever"),
                            ({"outages": ((float("nan"), 10.0),)}, "outage")):
        with pytest.raises(AfcsError, match=message):
            NavSettings(**kwargs)
    from afcs.nav.ekf import LooseSettings
    with pytest.raises(ParameterError, match="must be positive"):
        LooseSettings(position=0.0)
