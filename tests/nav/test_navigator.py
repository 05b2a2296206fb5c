"""The navigation chain on JSBSim's truth (issue 21 part 2): the B747RECOVER's first 300 s of the RECOVER
profile (straight and level, then the right turn at about 133 s) with the baseline autopilot."""

import math

import numpy as np
import pytest

from afcs.errors import AfcsError, ParameterError
from afcs.nav.imu import GRADES
from afcs.nav.gnss import GnssReceiver
from afcs.nav.onboard import NAV_LOGS, Navigator, NavSettings
from afcs.scenarios.ins import fly_profile


def _fly(settings, duration=300.0):
    res = fly_profile(settings, duration)
    assert res.reason == "completed"
    return res.timeseries


@pytest.fixture(scope="module")
def perfect():
    return _fly(NavSettings(imu=GRADES["navigation"].scaled(0.0), gnss=None, initial_errors=False))


def _gravity_difference(lat, lon, h):
    """JSBSim's gravity (its J2 gravitation and the centrifugal term, as the CasADi model has them) less
    the INS's normal gravity (Somigliana), east-north-up, m/s^2."""
    import casadi as ca

    from afcs.model import planet
    from afcs.nav.frames import geodetic_to_ecef, gravity_l, rotation_e_l
    from afcs.units import FT

    r = geodetic_to_ecef(lat, lon, h)
    g = np.array(ca.DM(planet.gravitation_ecef(ca.DM(r / FT)))).ravel() * FT
    w = np.array([0.0, 0.0, planet.OMEGA])
    return rotation_e_l(lat, lon) @ (g - np.cross(w, np.cross(w, r))) - gravity_l(lat, h)


def test_with_a_perfect_imu_the_ins_follows_jsbsim_but_for_its_gravity_model(perfect):
    """Free inertial, exact increments of JSBSim's rates and specific force, 300 s with two turn entries:
    the INS parts from JSBSim only as the two gravity models do. JSBSim's J2 gravity has a north component
    of -4.6e-5 m/s^2 on the geodetic vertical (a 1 arcsec deflection) and is 3.1e-5 m/s^2 stronger than
    normal gravity at 52 deg; the INS knows neither. So the north error follows the Schuler response to
    that force, dg / ws^2 (1 - cos ws t), and to the velocity error v0 at the first record (0.1 s), v0 sin(ws t) / ws
    (1.78 m at 300 s): within 3 % at 200 and 300 s, with its sign. The down error follows the vertical
    channel's 0.5 dg t^2 + v0 t (1.40 m) within 10 %. The turns add nothing: the east error stays below
    0.1 m and the attitude within 3e-5 rad of JSBSim's, because the samples are placed where JSBSim's
    integrators apply them (:func:`afcs.nav.onboard.sample_weights`). Their trapezoid left the attitude
    half a step's roll rate off (7e-4 rad at the first turn's 0.15 rad/s), 0.5 m of east error and 0.27 m
    of north error at 200 s.

    The first interval's velocity error is below 1.5 mm/s: it was 4.1 mm/s while that interval took half
    of the specific force JSBSim reports at the initial condition, which is the IC's evaluation (0.25
    m/s^2 off), not the first step's (measured now 1.0 mm/s)."""
    df = perfect
    assert df["p"].abs().max() > 0.1 and df["phi"].abs().max() > math.radians(20.0)     # the turns were flown
    assert df["nav_err_v"].iloc[1] < 1.5e-3
    first, after = df.iloc[0], df.iloc[1]
    dg = _gravity_difference(first["nav_lat"], first["nav_lon"], first["nav_h"])
    assert -6e-5 < dg[1] < -3e-5 and 2e-5 < -dg[2] < 4e-5                     # the models' difference
    v0n, v0d = after["nav_vn"] - after["vn"], after["nav_vd"] - after["vd"]
    ws = math.sqrt(9.81 / 6.37e6)
    for t in (200.0, 300.0):
        at = df.iloc[(df["t"] - t).abs().argmin()]
        north = -dg[1] / ws ** 2 * (1.0 - math.cos(ws * at["t"])) + v0n * math.sin(ws * at["t"]) / ws
        assert at["nav_err_n"] == pytest.approx(north, rel=0.03)
    down = -0.5 * -dg[2] * at["t"] ** 2 + v0d * at["t"]          # stronger true gravity: the INS stays high
    assert at["nav_err_d"] == pytest.approx(down, rel=0.1)
    assert df["nav_err_e"].abs().max() < 0.1
    assert df["nav_err_att"].max() < 3e-5


def test_the_samples_are_placed_by_jsbsims_integrators():
    """The end's weight in an interval's mean: the rates shifted by their integrator's lag, the forces one
    step the other way less theirs (1/2 - d / T); the trapezoid without the run's settings; some of them,
    or methods it does not know, refused by name. Flown under JSBSim's trapezoidal attitude integrator,
    whose rate lags a whole step (the trapezoid of the samples is then 1.4e-3 rad off through the first
    turn), the attitude still follows JSBSim's: the run's settings reached the Navigator."""
    from afcs.nav.onboard import SAMPLING, sample_weights

    def weights(dt, rot, trans, imu_dt):
        return sample_weights(dict(zip(SAMPLING, (dt, rot, trans))), imu_dt)

    assert weights(1 / 120, 1, 3, 1 / 40) == pytest.approx([1 / 3] * 3 + [5 / 6] * 3)     # the defaults
    assert weights(1 / 120, 1, 3, 1 / 120) == pytest.approx([0.0] * 3 + [1.5] * 3)        # Euler, AB2 itself
    assert weights(1 / 400, 4, 4, 1 / 100) == pytest.approx([0.5] * 3 + [0.75] * 3)
    assert weights(1 / 120, 2, 1, 1 / 120) == pytest.approx([-0.5] * 3 + [1.0] * 3)
    assert list(sample_weights({}, 0.025)) == [0.5] * 6
    with pytest.raises(AfcsError, match=r"attitude with method 0 \(none"):
        weights(1 / 120, 0, 3, 1 / 40)
    with pytest.raises(AfcsError, match=r"velocity with method 6 \(Buss 1, for the attitude only"):
        weights(1 / 120, 1, 6, 1 / 40)
    with pytest.raises(AfcsError, match="method nan"):
        weights(1 / 120, math.nan, 3, 1 / 40)
    with pytest.raises(ParameterError, match="all of them or none"):
        sample_weights({SAMPLING[0]: 1 / 120}, 0.025)
    for dt in (math.nan, 0.0, -1 / 120, 1 / 20):                  # not a step, or longer than the IMU's
        with pytest.raises(ParameterError, match="JSBSim's step"):
            weights(dt, 1, 3, 1 / 40)
    from afcs.scenarios.ins import profile_simulation

    sim = profile_simulation(NavSettings(imu=GRADES["navigation"].scaled(0.0), gnss=None, initial_errors=False,
                                         log_hz=None), 150.0)
    sim.fdm["simulation/integrator/position/rotational"] = 2
    df = sim.run(150.0, record_hz=10.0).timeseries
    assert df["p"].abs().max() > 0.1                                       # the roll into the turn
    assert df["nav_err_att"].max() < 3e-5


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
                            ({"outages": ((float("nan"), 10.0),)}, "outage"), ({"carry": "no"}, "True or False"),
                            ({"carry": False}, "the UKF's")):
        with pytest.raises(AfcsError, match=message):
            NavSettings(**kwargs)
    # the UKF's sigma points drawn anew at each step, from the settings
    nav = Navigator(NavSettings(estimator="ukf", carry=False))
    nav.reset(0.0, {n: 0.0 for n in Navigator.measures} | {"lat": 0.9, "h_ell": 900.0, "fz_cg": -9.8})
    assert nav.ekf.carry is False and Navigator(NavSettings(estimator="ukf")).s.carry is True
    from afcs.nav.ekf import LooseSettings
    with pytest.raises(ParameterError, match="must be positive"):
        LooseSettings(position=0.0)


def _weaving(t):
    """A weaving, climbing, accelerating truth at `t` s, three satellites from 20 to 23 s."""
    return {"lat": 0.9 + 1e-6 * t, "lon": 0.08 + 2e-6 * t, "h_ell": 900.0 + 3.0 * t, "vn": -100.0 + t,
            "ve": 5.0 * math.sin(0.3 * t), "vd": -3.0, "phi": 0.3 * math.sin(0.5 * t), "theta": 0.05,
            "psi": 3.1 + 0.1 * math.sin(0.2 * t), "sensors/imu/gyro-x-rad_sec": 0.15 * math.cos(0.5 * t),
            "sensors/imu/gyro-y-rad_sec": 0.02 * math.sin(t), "sensors/imu/gyro-z-rad_sec": 0.02,
            "fx_cg": 0.5 * math.sin(0.7 * t), "fy_cg": 0.2, "fz_cg": -9.8 - math.cos(0.5 * t),
            "sensors/gnss/tracking-limit": 3.0 if 20.0 <= t < 23.0 else 12.0}


@pytest.mark.parametrize("lever_arm, latency, block, log_hz", [((0.0, 0.0, 0.0), 0.0, None, 10.0),
                                                               ((12.0, -1.5, 2.0), 0.0, 4, 10.0),
                                                               ((0.0, 0.0, 0.0), 0.3, None, 10.0),
                                                               ((0.0, 0.0, 0.0), 0.0, 4, 3.0)])
def test_the_compiled_step_is_the_modules_step(lever_arm, latency, block, log_hz, monkeypatch):
    """The Navigator's compiled chain (afcs.nav.kernels.onboard_interval: the IMU, the filter's prediction and
    its covariance, queued from step to step and run when a step owes a log or a fix or the solution is read;
    the fixes of a receiver without latency drawn and taken inside it, onboard_fix_drawn; onboard_fix,
    onboard_log_packed) flies what the documented modules do step by step (Imu.sample, GnssReceiver.measure,
    then LooseEKF.predict and update): a weaving, climbing, accelerating truth with fixes at 1 Hz (delivered
    late with a latency), an outage and a stretch with three satellites, a consumer IMU (scale, cross-axis,
    quantisation) at a lever arm, over 30 s, the receiver's draws in blocks of 4 fixes or its own, the logs at
    10 Hz or at 3 Hz (most fixes between two logs); the same
    logs at every step, and the same solution, covariance, biases, NIS and sensors wherever they are read."""
    if block is not None:
        monkeypatch.setattr(GnssReceiver, "BLOCK", block)
    def truth(k):
        return _weaving(k / 50.0)
    navs = []
    for fast in (True, False):
        nav = Navigator(NavSettings(imu="consumer", imu_hz=50.0, lever_arm=lever_arm, seed=4, latency=latency,
                                    outages=((11.5, 14.5),), log_hz=log_hz))
        nav.reset(0.0, truth(0))
        nav._fast = fast
        navs.append(nav)
    a, b = navs
    worst, fixes = 0.0, 0
    for k in range(1, 1502):
        outs = [nav.step(k / 50.0, truth(k)) for nav in navs]
        assert outs[0] == pytest.approx(outs[1], rel=1e-9, abs=1e-12, nan_ok=True), k
        fixes += (k - 1) % a._log_every == 0 and outs[0]["nav_fix"] == 1.0     # a log marks the fixes since the last
        if k % 37 == 0:
            # read between the steps that owe something: the queue runs first
            worst = max(worst, np.abs(a.rates - b.rates).max(), np.abs(a.specific_force - b.specific_force).max())
            assert np.abs(a.ekf.state.x - b.ekf.state.x).max() < 1e-12, k
            assert a.ekf.nis == pytest.approx(b.ekf.nis, rel=1e-9, nan_ok=True), k
    assert a.ekf.ins.has_prev and a._fast and not b._fast
    assert worst < 1e-10
    assert np.abs(a.ekf.state.x - b.ekf.state.x).max() < 1e-12
    assert np.allclose(a.ekf.P, b.ekf.P, rtol=1e-9, atol=0.0)
    assert np.abs(a.ekf.gyro_bias - b.ekf.gyro_bias).max() < 1e-13
    assert np.abs(a._sensors - b._sensors).max() < 1e-10
    assert np.array_equal(a.imu.states, b.imu.states)
    # it flew: the fixes moved the solution and the biases; none came in the outage or from three satellites
    assert np.abs(a.ekf.gyro_bias).max() > 1e-4
    # the last fix (at the last step, 30 s) is logged only when that step logs and it is not delivered late
    assert fixes == 30 - 3 - 3 - (0 if not latency and 1500 % a._log_every == 0 else 1)


@pytest.mark.parametrize("log_hz", [10.0, 3.0])
def test_a_step_and_its_read_in_one_call_are_the_step_then_the_read(monkeypatch, log_hz):
    """Navigator.step_and_read (the step and the solution's substitution in one compiled call, for a law
    reading the solution at every step) gives what step_vector then solution_measures give, step by step:
    the logs, the substituted measures, the solution and covariance, through fixes, an outage, three
    satellites, and the receiver's and the IMU's blocks of draws running out (4 fixes, 63 intervals), with
    the logs at 10 Hz or at 3 Hz (every 13 steps: most fixes fall on steps that do not log)."""
    from afcs.nav.imu import Imu

    monkeypatch.setattr(GnssReceiver, "BLOCK", 4)
    monkeypatch.setattr(Imu, "BLOCK", 63)

    def truth(k):
        return _weaving(k / 40.0)
    navs = [Navigator(NavSettings(imu="consumer", imu_hz=40.0, seed=3, outages=((9.5, 12.5),), log_hz=log_hz))
            for _ in range(2)]
    for nav in navs:
        nav.reset(0.0, truth(0))
    a, b = navs
    fixes, marked, done = 0, NAV_LOGS.index("nav_fix"), 0
    for k in range(1, 1201):
        m = truth(k)
        v = [m[n] for n in Navigator.measures]
        h, north, east = 850.0 + k * 0.1, 3.0 * k, -k
        if k == 2:
            # the one call generated at the first use; its steps counted
            reader = a._own_reader
            assert callable(reader)

            def counted(t, w):
                nonlocal done
                r = reader(t, w)
                done += r is not None
                return r
            a._own_reader = counted
        logs_a, meas_a = a.step_and_read(k / 40.0, v, h, north, east)
        logs_b = b.step_vector(k / 40.0, v)
        meas_b = b.solution_measures(m["lat"], m["lon"], m["h_ell"], h, north, east)
        assert logs_a == pytest.approx(logs_b, rel=0, abs=0, nan_ok=True), k
        assert meas_a == meas_b, k
        every = a._log_every
        fixes += (k - 1) % every == 0 and logs_a[marked] == 1.0
    assert np.array_equal(a.ekf.state.x, b.ekf.state.x) and np.array_equal(a.ekf.P, b.ekf.P)
    assert a.ekf.nis == b.ekf.nis and a._due == b._due
    # in one call but where a block ran out and is drawn: the IMU's every 63 of the 1,199 intervals, the
    # receiver's every 4 of the 29 fixes (those in the outage draw their row too), the first of each included
    assert done == 1199 - math.ceil(1199 / 63) - math.ceil(29 / 4)
    # the first step is the reset's instant, so the fixes fall at 1.025 ... 29.025 s: none in the outage or
    # from three satellites
    assert fixes == 29 - 3 - 3


@pytest.mark.parametrize("copy", ["pickle", "deepcopy"])
def test_a_copied_navigator_flies_on_as_the_original(copy):
    """A Navigator pickled or deep-copied mid-run (intervals queued) holds its packed state as one again:
    the copy and the original step on to the same logs, solution and covariance."""
    import copy as copying
    import pickle

    def truth(k):
        t = k / 40.0
        return {"lat": 0.9, "lon": 0.08 + 2e-6 * t, "h_ell": 900.0, "vn": -100.0, "ve": 1.0, "vd": 0.0,
                "phi": 0.1 * math.sin(t), "theta": 0.05, "psi": 3.1, "sensors/imu/gyro-x-rad_sec": 0.1 * math.cos(t),
                "sensors/imu/gyro-y-rad_sec": 0.0, "sensors/imu/gyro-z-rad_sec": 0.0, "fx_cg": 0.0, "fy_cg": 0.0,
                "fz_cg": -9.8, "sensors/gnss/tracking-limit": 12.0}
    nav = Navigator(NavSettings(imu="consumer", imu_hz=40.0, seed=2))
    assert nav.ekf is None and nav.imu is None      # before the reset (a scenario may ask)
    from afcs.nav.onboard import SAMPLING

    nav.reset(0.0, truth(0) | dict(zip(SAMPLING, (1 / 120, 1.0, 3.0))))     # JSBSim's defaults: weights kept
    assert list(nav._wf[2]) == pytest.approx([1 / 3] * 3 + [5 / 6] * 3)
    for k in range(1, 63):                  # 2 steps queued past the last log
        nav.step(k / 40.0, truth(k))
    assert nav._queue
    twin = pickle.loads(pickle.dumps(nav)) if copy == "pickle" else copying.deepcopy(nav)
    assert twin._ekf.P.base is twin._buf and twin._ekf.state.x.base is twin._buf
    for k in range(63, 200):
        a, b = nav.step(k / 40.0, truth(k)), twin.step(k / 40.0, truth(k))
        assert list(a) == list(b) and np.array_equal(list(a.values()), list(b.values()), equal_nan=True), k
    assert np.array_equal(nav.ekf.state.x, twin.ekf.state.x) and np.array_equal(nav.ekf.P, twin.ekf.P)
    assert np.array_equal(twin._wf, nav._wf) and twin._wf.base is twin._buf


@pytest.mark.parametrize("imu_hz, flown", [(40.0, False), (120.0, True)])
def test_brief_steps_fly_the_flight_full_reads_fly(imu_hz, flown):
    """A Navigator beside the autopilot, and the autopilot flying on one at a third of its rate: the
    Simulation reading only the rates and forces on the steps that merely queue an interval (brief) records
    the flight it records reading every measurement at every step, bit for bit, logs and truth alike; and
    those steps were brief."""
    from afcs.laws.base import vector_step_of
    from afcs.nav.onboard import OnNavigation
    from afcs.scenarios.ins import RECORD_HZ, profile_simulation

    runs, lengths = [], []
    cls = OnNavigation if flown else Navigator
    inner = cls.step_vector

    @vector_step_of(cls.step, per_instance=flown)
    def counted(self, t, v):
        lengths[-1].append(len(v))
        return inner(self, t, v)

    for brief in (True, False):
        sim = profile_simulation(NavSettings(imu_hz=imu_hz, seed=5), 12.0, flown=flown)
        sim.native_loop = False             # brief reads are the interpreter's (a segment reads all)
        law = next(law for law, *_ in sim._laws if isinstance(law, cls))
        if not brief:
            law.brief_measures = 0          # read in full at every step
        lengths.append([])
        cls.step_vector = counted
        try:
            runs.append(sim.run(12.0, record_hz=RECORD_HZ).timeseries)
        finally:
            cls.step_vector = inner
    assert runs[0].equals(runs[1]) and runs[0]["nav_err_n"].abs().max() > 0.0
    n = int(round(12.0 * imu_hz)) + 1            # the steps at 0 ... 12 s, both ends taken
    # brief: after the reset's instant, the steps between the 10 Hz logs (the 1 Hz fixes fall on logs); flown
    # at 120 Hz, of those the two in three on which the autopilot does not run
    plain = sum(1 for j in range(1, n) if j % int(round(imu_hz / 10.0)) and (not flown or j % 3))
    assert len(lengths[0]) == len(lengths[1]) == n and lengths[1].count(6) == 0
    assert lengths[0].count(6) == plain > n // 2
