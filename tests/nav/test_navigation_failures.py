"""The navigation sensors' failure channels (systems/navigation-sensors.xml): a gyro bias step acts in
JSBSim and tilts the INS as the error model says; a GNSS outage stops the fixes; with three satellites
the loosely coupled receiver has no fix while the tightly coupled filter keeps updating."""

import math

import numpy as np
import pytest

from afcs.errors import FailureChannelError
from afcs.model import load
from afcs.nav.imu import GRADES
from afcs.nav.onboard import NavSettings
from afcs.scenarios.ins import fly_profile
from afcs.sim import Event, Simulation
from afcs.vehicles import VEHICLES

NAVIGATING = [v for v in VEHICLES if v != "Container"]


@pytest.mark.parametrize("vehicle", NAVIGATING)
def test_every_navigating_vehicle_has_the_channels_and_a_gyro_fault_acts_in_jsbsim(vehicle):
    """After a bias step on each axis the gyro output is the inertial rate plus the bias; out-of-range
    values are refused; the GNSS tracking limit is 0 in an outage and the satellite limit otherwise."""
    sim = Simulation(vehicle)
    sim.set_initial(h=500.0, u=20.0 if vehicle in ("QballX4", "CH47") else 60.0)
    bias = {"x": 0.01, "y": -0.02, "z": 0.03}
    for axis, b in bias.items():
        sim.set_failure(f"failures/imu/gyro-bias-{axis}-rad_sec", b)
    sim.set_failure("failures/gnss/satellites", 3)
    sim.run(0.05)
    for axis, rate in zip("xyz", ("pi", "qi", "ri")):
        got = sim.get(f"sensors/imu/gyro-{axis}-rad_sec") - sim.get(f"velocities/{rate}-rad_sec")
        assert got == pytest.approx(bias[axis], abs=1e-12), axis
    assert sim.get("sensors/gnss/tracking-limit") == 3.0
    sim.set_failure("failures/gnss/outage", 1)
    sim.run(0.05)
    assert sim.get("sensors/gnss/tracking-limit") == 0.0
    with pytest.raises(FailureChannelError):
        sim.set_failure("failures/imu/gyro-bias-x-rad_sec", 1.0)
    with pytest.raises(FailureChannelError):
        sim.set_failure("failures/gnss/satellites", 40)


def test_the_compiled_model_reads_the_gyro_outputs_as_jsbsim_does():
    """The CasADi model's sensors/imu outputs (its velocities/pi-rad_sec: the body rate plus the Earth's
    rotation in body axes) against JSBSim's in a banked, pitching flight with a fault set."""
    import jsbsim

    from afcs import jsbsim_root

    fdm = jsbsim.FGFDMExec(str(jsbsim_root()))
    fdm.set_debug_level(0)
    fdm.load_model("B747RECOVER")
    ic = {"ic/lat-geod-deg": 52.3, "ic/long-gc-deg": 4.8, "ic/h-sl-ft": 5000.0, "ic/u-fps": 400.0,
          "ic/phi-deg": 20.0, "ic/theta-deg": 3.0, "ic/psi-true-deg": 250.0, "ic/p-rad_sec": 0.05,
          "ic/q-rad_sec": -0.02, "ic/r-rad_sec": 0.03}
    for k, v in ic.items():
        fdm[k] = v
    fdm["failures/imu/gyro-bias-y-rad_sec"] = 0.004
    fdm.run_ic()
    fdm.run()
    props = ["sensors/imu/gyro-x-rad_sec", "sensors/imu/gyro-y-rad_sec", "sensors/imu/gyro-z-rad_sec"]
    want = np.array([fdm[p] for p in props])
    m = load("B747RECOVER")
    x = m.x0(lat=fdm["position/lat-geod-rad"], lon=fdm["position/long-gc-rad"], h=fdm["position/geod-alt-ft"] * 0.3048,
             phi=fdm["attitude/phi-rad"], theta=fdm["attitude/theta-rad"], psi=fdm["attitude/psi-rad"],
             u=fdm["velocities/u-fps"] * 0.3048, v=fdm["velocities/v-fps"] * 0.3048,
             w=fdm["velocities/w-fps"] * 0.3048, p=fdm["velocities/p-rad_sec"], q=fdm["velocities/q-rad_sec"],
             r=fdm["velocities/r-rad_sec"])
    p0 = m.p0()
    names = list(m.params)
    p0[names.index("failures/imu/gyro-bias-y-rad_sec")] = 0.004
    got = np.array(m.native_function(props)(x, m.u0(), p0)).reshape(-1)
    assert np.allclose(got, want, rtol=0, atol=1e-9), got - want


def test_a_gyro_bias_step_tilts_the_free_ins_at_the_bias_rate():
    """Perfect IMU, no GNSS: 0.5 deg/s on the roll gyro from 20 s. The attitude error, nil before,
    grows as the error model's eps' = -R b (its magnitude |b| t while the attitude changes little): 5 deg
    10 s after the step, within 3 %."""
    b = math.radians(0.5)
    df = fly_profile(NavSettings(imu=GRADES["navigation"].scaled(0.0), gnss=None, initial_errors=False), 30.0,
                     events=[Event(20.0, {"failures/imu/gyro-bias-x-rad_sec": b})]).timeseries
    before = df["nav_err_att"][df["t"] < 19.9]
    assert before.max() < math.radians(0.01)
    t = df["t"].to_numpy()
    k = int(np.argmin(abs(t - 30.0)))
    assert df["nav_err_att"].iloc[k] == pytest.approx(b * (t[k] - 20.0), rel=0.03)


@pytest.fixture(scope="module")
def gnss_failures():
    """Tactical IMU; from 60 to 100 s no GNSS at all, from 100 to 160 s three satellites tracked."""
    events = [Event(60.0, {"failures/gnss/outage": 1}), Event(100.0, {"failures/gnss/outage": 0,
                                                                      "failures/gnss/satellites": 3}),
              Event(160.0, {"failures/gnss/satellites": 32})]
    return {c: fly_profile(NavSettings(coupling=c), 200.0, events=events).timeseries for c in ("loose", "tight")}


def test_an_outage_channel_stops_the_fixes_of_both_architectures(gnss_failures):
    for c, df in gnss_failures.items():
        fix = df["nav_fix"]
        assert fix[(df["t"] > 61.0) & (df["t"] < 100.0)].sum() == 0.0, c
        assert fix[(df["t"] > 30.0) & (df["t"] < 60.0)].sum() >= 25, c
        assert fix[df["t"] > 165.0].sum() >= 30, c


def test_with_three_satellites_only_the_tight_filter_updates_and_stays_bounded(gnss_failures):
    """The loose receiver computes no fix from three satellites and its error keeps growing after the
    outage; the tight filter updates every second and brings the error back below 20 m."""
    loose, tight = gnss_failures["loose"], gnss_failures["tight"]
    window = lambda df, a, b: (df["t"] > a) & (df["t"] < b)                     # noqa: E731
    assert loose["nav_fix"][window(loose, 101.0, 160.0)].sum() == 0.0
    assert tight["nav_fix"][window(tight, 101.0, 160.0)].sum() >= 55
    h_l = np.hypot(loose["nav_err_n"], loose["nav_err_e"])
    h_t = np.hypot(tight["nav_err_n"], tight["nav_err_e"])
    assert h_l[window(loose, 150.0, 160.0)].max() > 2.0 * h_l[window(loose, 95.0, 100.0)].max()
    assert h_t[window(tight, 140.0, 160.0)].max() < 20.0
    assert h_t[window(tight, 140.0, 160.0)].max() < 0.5 * h_l[window(loose, 140.0, 160.0)].max()
