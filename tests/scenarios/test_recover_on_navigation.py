"""RECOVER flown on the GNSS-aided INS (issue 21 part 5, -p nav=ins): the baseline autopilot and the pilot
model read position, velocity, attitude and rates from the navigation solution."""

import math

import numpy as np
import pytest

from afcs.errors import AfcsError, ParameterError
from afcs.laws.base import Law, vector_step_of
from afcs.nav.onboard import NAV_REPLACES, Navigator, NavSettings, OnNavigation
from afcs.scenarios import get_scenario


class _Probe(Law):
    rate_hz = 20.0
    measures = ("lat", "lon", "x", "y", "h", "psi", "phi", "vcas")
    commands = ()
    logs = ()

    def reset(self, t0, m):
        self.seen = [dict(m)]

    def step(self, t, m):
        self.seen.append(dict(m))
        return {}


def _truth(**over):
    m = {"lat": 0.9, "lon": 0.08, "h_ell": 950.0, "h": 900.0, "vn": 0.0, "ve": 100.0, "vd": 0.0, "phi": 0.0,
         "theta": 0.02, "psi": math.pi / 2, "sensors/imu/gyro-x-rad_sec": 0.0, "sensors/imu/gyro-y-rad_sec": 0.0,
         "sensors/imu/gyro-z-rad_sec": 0.0, "fx_cg": 0.0, "fy_cg": 0.0, "fz_cg": -9.81, "vcas": 100.0, "p": 0.0,
         "q": 0.0, "r": 0.0, "x": 120.0, "y": -40.0, "sensors/gnss/tracking-limit": 32.0}
    m.update(over)
    return m


def test_the_law_reads_the_navigation_solution_and_the_rest_as_it_was():
    nav = Navigator(NavSettings(imu_hz=40.0, gnss=None, seed=4))
    w = OnNavigation(_Probe(), nav)
    assert set(w.measures) >= set(nav.measures) and w.commands == () and w.every == 2
    m = _truth()
    w.reset(0.0, m)
    first = w.law.seen[0]
    st = nav.ekf.state
    # the initial errors drawn (a transfer alignment's): the law sees the solution, not the truth
    assert first["lat"] == st.lat != m["lat"] and first["psi"] == pytest.approx(st.euler[2] % (2 * math.pi))
    assert first["h"] == pytest.approx(m["h"] + st.h - m["h_ell"])
    # north and east of the start: the truth's moved by the solution's position error
    from afcs.nav.frames import radii
    mm, nn = radii(m["lat"])
    assert first["x"] == pytest.approx(m["x"] + (st.lat - m["lat"]) * (mm + m["h_ell"]), abs=1e-9)
    assert first["y"] == pytest.approx(m["y"] + (st.lon - m["lon"]) * (nn + m["h_ell"]) * math.cos(m["lat"]), abs=1e-9)
    assert abs(first["x"] - m["x"]) > 0.1                   # the initial error is metres, not nothing
    assert first["vcas"] == m["vcas"]                          # air data is not the INS's
    for k in range(1, 5):
        w.step(k / 40.0, m)
    assert len(w.law.seen) == 3                               # the law at its own 20 Hz
    assert set(NAV_REPLACES) >= {"lat", "lon", "x", "y", "h", "phi", "theta", "psi", "p", "q", "r"}
    with pytest.raises(ParameterError, match="whole divisor"):
        OnNavigation(type("Fast", (_Probe,), {"rate_hz": 80.0})(), nav)
    # what the solution replaces is not read from the truth (but north and east, which it moves)
    rates = OnNavigation(type("Rates", (_Probe,), {"measures": ("p", "q", "r", "hdot", "vground", "z", "x", "vcas")})(),
                         nav)
    assert not {"p", "q", "r", "hdot", "vground", "z"} & set(rates.measures) and {"x", "vcas"} <= set(rates.measures)


class _VectorProbe(_Probe):
    """The probe with a step on sequences, returning a command and a log."""

    commands = ("cmd",)
    logs = ("echo_lat",)

    def step(self, t, m):
        self.seen.append(dict(m))
        return {"cmd": m["phi"], "echo_lat": m["lat"]}

    @vector_step_of(step)
    def step_vector(self, t, v):
        return self.step(t, dict(zip(self.measures, v)))["cmd"], v[0]


@pytest.mark.parametrize("rate_hz", [20.0, 40.0])
@pytest.mark.parametrize("probe", [_Probe, _VectorProbe])
def test_at_every_law_step_the_law_reads_the_solution_of_that_step(probe, rate_hz):
    """OnNavigation's step on sequences (what a Simulation calls) and on dicts give the law the solution
    at the step it runs (its position, attitude, the compensated gyros), whether the law steps on dicts
    or on sequences, at every other navigator step or at every one (then the navigator's step and the
    read are one compiled call), and the same outputs, the navigator's logs after the law's."""
    probe = type(probe.__name__, (probe,), {"rate_hz": rate_hz})
    every = int(40.0 / rate_hz)
    def truth(k):
        return _truth(phi=0.2 * math.sin(k / 10.0), **{"sensors/imu/gyro-x-rad_sec": 0.02 * math.cos(k / 10.0)})

    flown = []
    for vector in (True, False):
        nav = Navigator(NavSettings(imu_hz=40.0, seed=4))
        w = OnNavigation(probe(), nav)
        w.reset(0.0, truth(0))
        outs = []
        for k in range(1, 81):
            m = truth(k)
            out = w.step_vector(k / 40.0, [m[n] for n in w.measures]) if vector else w.step(k / 40.0, m)
            outs.append(tuple(out) if vector else tuple(out[n] for n in w.commands + w.logs))
            if (k - 1) % every == 0:                # the law stepped here
                seen, st = w.law.seen[-1], nav.ekf.state
                assert seen["lat"] == st.lat and seen["phi"] == st.euler[0], k
                assert seen["psi"] == pytest.approx(st.euler[2] % (2 * math.pi), abs=1e-15)
                assert seen["vcas"] == m["vcas"]
        assert len(w.law.seen) == 1 + 80 // every and len(outs[-1]) == len(w.commands) + len(w.logs)
        flown.append(outs)
    assert np.array_equal(np.array(flown[0]), np.array(flown[1]), equal_nan=True)
    if issubclass(probe, _VectorProbe):
        assert w._law_vector and flown[0][-1][0] == w.law.seen[-1]["phi"]       # held between law steps


class _Everything(_Probe):
    """A probe measuring everything the solution replaces, at the navigator's rate."""

    rate_hz = 40.0
    measures = (*NAV_REPLACES, "vcas")


def test_what_the_law_reads_is_the_solution_by_the_formulas_and_a_pickled_wrapper_flies_on():
    """Every measurement the solution replaces, at every law step, against the formulas written out here
    from the navigator's state, compensated gyros and accelerometers (north and east of the truth's moved
    by the solution's position error, heights moved by its height error, ENU velocity to NED, Euler
    angles); and an OnNavigation pickled mid-flight steps on as the original."""
    import pickle

    from afcs.nav.frames import radii

    def truth(k):
        return _truth(phi=0.2 * math.sin(k / 10.0), ve=100.0 + k / 10.0, vd=-2.0,
                      **{"sensors/imu/gyro-x-rad_sec": 0.02 * math.cos(k / 10.0), "x": 120.0 + k, "y": -40.0 + k,
                         "z": -900.0, "hdot": 2.0, "vground": 100.0})

    nav = Navigator(NavSettings(imu_hz=40.0, seed=4))
    w = OnNavigation(_Everything(), nav)
    w.reset(0.0, truth(0))
    twin = None
    for k in range(1, 121):
        m = truth(k)
        out = w.step_vector(k / 40.0, [m[n] for n in w.measures])
        if twin is not None:
            assert np.array_equal(np.array(out), np.array(twin.step_vector(k / 40.0, [m[n] for n in w.measures])),
                                  equal_nan=True), k
        seen, st = w.law.seen[-1], nav.ekf.state
        v, (roll, pitch, yaw) = st.v, st.euler
        mm, nn = radii(m["lat"])
        h = m["h"] + st.h - m["h_ell"]
        want = {"lat": st.lat, "lon": st.lon, "x": m["x"] + (st.lat - m["lat"]) * (mm + m["h_ell"]),
                "y": m["y"] + (st.lon - m["lon"]) * (nn + m["h_ell"]) * math.cos(m["lat"]), "z": -h, "h": h,
                "vn": v[1], "ve": v[0], "vd": -v[2], "hdot": v[2], "vground": math.hypot(v[0], v[1]),
                "phi": roll, "theta": pitch, "psi": yaw % (2 * math.pi), "p": nav.rates[0], "q": nav.rates[1],
                "r": nav.rates[2], "fx_cg": nav.specific_force[0], "fy_cg": nav.specific_force[1],
                "fz_cg": nav.specific_force[2], "vcas": m["vcas"]}
        assert set(want) == set(seen)
        for name, value in want.items():
            assert seen[name] == pytest.approx(value, rel=1e-12, abs=1e-9), (k, name)
        if k == 60:
            twin = pickle.loads(pickle.dumps(w))
    assert twin.nav.ekf.state.lat == nav.ekf.state.lat


def test_the_step_and_read_generated_for_the_wrapper_flies_what_the_separate_calls_fly(monkeypatch):
    """A law at the navigator's rate: the navigator's step and read generated on the wrapper's measurements
    (Navigator.step_reader, one compiled call) give the outputs, solution and covariance that the step then
    the read give, through fixes, an outage and three satellites; and the generated path did the steps it
    can."""
    from afcs.nav.gnss import GnssReceiver

    monkeypatch.setattr(GnssReceiver, "BLOCK", 4)

    def truth(k):
        limit = 3.0 if 200 <= k < 320 else 32.0
        return _truth(phi=0.2 * math.sin(k / 10.0), ve=100.0 + k / 10.0, vd=-2.0,
                      **{"sensors/imu/gyro-x-rad_sec": 0.02 * math.cos(k / 10.0), "x": 120.0 + k, "y": -40.0 + k,
                         "z": -900.0, "hdot": 2.0, "vground": 100.0, "sensors/gnss/tracking-limit": limit})

    outs, reads = [], []
    for fused in (True, False):
        nav = Navigator(NavSettings(imu_hz=40.0, seed=6, outages=((4.0, 6.5),)))
        w = OnNavigation(_Everything(), nav)
        if not fused:
            monkeypatch.setattr(Navigator, "step_reader", lambda self, at: None)
        w.reset(0.0, truth(0))
        done = []
        if fused:
            read = w._read

            def counted(t, v):
                r = read(t, v)
                done.append(r is not None)
                return r
            w._read = counted
        outs.append([tuple(w.step_vector(k / 40.0, [truth(k)[n] for n in w.measures])) for k in range(1, 601)])
        reads.append((nav.ekf.state.x.copy(), nav.ekf.P.copy(), sum(done)))
    assert np.array_equal(np.array(outs[0]), np.array(outs[1]), equal_nan=True)
    assert np.array_equal(reads[0][0], reads[1][0]) and np.array_equal(reads[0][1], reads[1][1])
    # the fix marks of the 10 Hz logs: at 1 Hz from 1.025 s, none in the outage (4.025, 5.025, 6.025 s) or from
    # three satellites (7.025 s)
    assert sum(o[-2] == 1.0 for o in outs[0][::4]) == 14 - 3 - 1
    # one call at every step but the first and those where a block of draws ran out (the receiver's every 4
    # fixes here)
    assert 590 <= reads[0][2] < 600 and reads[1][2] == 0


def test_the_bench_flight_flown_on_the_ins_wraps_the_autopilot():
    """ins.profile_simulation's two flights with a navigator (afcs bench --nav): beside the autopilot, a
    Navigator of its own; flown on it, the autopilot inside OnNavigation and no other Navigator."""
    from afcs.laws.transport import Autopilot, YawDamper
    from afcs.scenarios.ins import profile_simulation

    beside = [law for law, *_ in profile_simulation(NavSettings(), 10.0)._laws]
    flown = [law for law, *_ in profile_simulation(NavSettings(), 10.0, flown=True)._laws]
    assert [type(x) for x in beside] == [YawDamper, Autopilot, Navigator]
    assert [type(x) for x in flown] == [YawDamper, OnNavigation]
    assert isinstance(flown[1].law, Autopilot) and isinstance(flown[1].nav, Navigator)


def test_the_autopilot_flies_the_profile_on_a_tactical_ins():
    sc = get_scenario("recover-nominal")
    p = {x.name: x.default for x in sc.parameters}
    p.update(nav="ins")
    r = sc.simulate(p)
    assert all(v.passed for v in r.verdicts), [str(v) for v in r.verdicts if not v.passed]
    m = r.metrics
    # the solution it flew on: within a few metres all the way, and at the threshold
    assert m["nav.max_horizontal_error"] < 5.0 and m["nav.threshold_horizontal_error"] < 3.0
    df = r.sim.timeseries
    assert np.hypot(df["nav_err_n"], df["nav_err_e"]).iloc[-1] == pytest.approx(m["nav.threshold_horizontal_error"])


@pytest.mark.long
def test_on_an_uncalibrated_consumer_imu_the_attitude_error_shows_in_the_real_bank():
    sc = get_scenario("recover-nominal")
    p = {x.name: x.default for x in sc.parameters}
    p.update(nav="ins", nav_imu="consumer")
    r = sc.simulate(p)
    # 5 deg/s of gyro offset, 60 mg of accelerometer offset: the solution's attitude is degrees off, and the
    # autopilot holding its wings level banks the real aircraft
    assert r.metrics["nav.max_attitude_error"] > math.radians(5.0)
    assert r.metrics["normal.max_bank"] > math.radians(3.0)


@pytest.mark.long
def test_the_pilot_model_flies_on_a_tactical_ins_as_on_the_truth():
    """The crossover-model pilot's displays on the navigation solution: every verdict the truth run's (on
    recover-nominal it banks 11 deg on the final either way, against the 10 deg criterion), the threshold
    within 15 m, and the solution within metres of the truth there."""
    sc = get_scenario("recover-nominal")
    p = {x.name: x.default for x in sc.parameters}
    p.update(pilot="model")
    truth = sc.simulate(p)
    p.update(nav="ins")
    ins = sc.simulate(p)
    assert [v.passed for v in ins.verdicts] == [v.passed for v in truth.verdicts]
    assert abs(ins.metrics["final.threshold_cross"]) < 15.0
    assert ins.metrics["nav.threshold_horizontal_error"] < 5.0
    assert ins.metrics["final.threshold_cross"] != truth.metrics["final.threshold_cross"]   # it flew on the INS


def test_the_fault_tolerant_laws_fly_the_ins_in_place_of_their_inertial_sensors():
    """With nav=ins the fault-tolerant laws' suite loses the gyros, accelerometers, attitude and position
    groups (the INS replaces them: the compensated gyros and accelerometers, the solution), keeps the air
    data, surfaces and engines with their errors, and passes the Navigator's truth inputs through exactly."""
    from afcs.scenarios.recover import RecoverScenario
    from afcs.scenarios.recover_ftc import b747_sensors

    class _Law(_Probe):
        measures = ("phi", "p", "fx_cg", "lat", "vcas", "alpha", "hdot")

    suite = b747_sensors(seed=3)
    p = {"nav_imu": "tactical", "nav_gnss": "m8", "nav_seed": 3, "duration": 100.0}
    flown, ins_suite = RecoverScenario._on_navigation(_Law(), p, suite)
    names = {g.name: g for g in ins_suite.groups}
    assert not {"gyros", "accelerometers", "attitude", "position"} & set(names)
    assert {"airdata", "surfaces", "engines"} <= set(names) and ins_suite.seed == suite.seed
    nav = names["navigation"]
    assert nav.passthrough and {"sensors/imu/gyro-x-rad_sec", "fx_cg", "lat", "phi", "p"} <= set(nav.specs)
    assert "vcas" not in nav.specs                                    # air data keeps its sensor
    assert not ins_suite.missing(flown.measures)


@pytest.mark.long
def test_incremental_ndi_flies_the_stuck_ailerons_on_a_tactical_ins():
    """INDI with its sensor suite's inertial part replaced by the tactical INS: every verdict passes on the
    left ailerons stuck (measured: threshold 1.1 m, the solution 1.7 m off there)."""
    sc = get_scenario("recover-aileron-stuck")
    p = {x.name: x.default for x in sc.parameters}
    p.update(control="indi", nav="ins")
    r = sc.simulate(p)
    assert all(v.passed for v in r.verdicts), [str(v) for v in r.verdicts if not v.passed]
    assert r.metrics["nav.threshold_horizontal_error"] < 5.0


@pytest.mark.parametrize("params, message", [
    ({"nav": "gps"}, "nav 'gps': truth or ins"),
    ({"nav_imu": "consumer"}, "nav_imu: options of the navigation solution"),
])
def test_bad_navigation_options_are_refused(params, message):
    sc = get_scenario("recover-nominal")
    p = {x.name: x.default for x in sc.parameters}
    p.update(params, duration=60.0)
    with pytest.raises(ParameterError, match=message):
        sc.simulate(p)


def test_a_dict_law_on_the_navigation_gives_its_commands_and_logs_in_order_a_missing_log_nan():
    """A law on dicts flown on the solution: its commands and logs come out in commands + logs order
    (picked at once), a log it leaves out is NaN, a command it leaves out is refused by name."""

    class _Commanding(Law):
        rate_hz = 40.0
        measures = ("phi", "vcas")
        commands = ("aileron_cmd", "elevator_cmd")
        logs = ("roll_seen", "speed_seen")

        def reset(self, t0, m):
            self.drop = None

        def step(self, t, m):
            out = {"elevator_cmd": -m["vcas"] / 100.0, "aileron_cmd": 2.0 * m["phi"], "speed_seen": m["vcas"],
                   "roll_seen": m["phi"], "extra": 1.0}
            if self.drop:
                del out[self.drop]
            return out

    w = OnNavigation(_Commanding(), Navigator(NavSettings(imu_hz=40.0, gnss=None, seed=2)))
    m = _truth()
    w.reset(0.0, m)
    n = len(w.law.commands) + len(w.law.logs)
    out = w.step_vector(0.0, [m[k] for k in w.measures])[:n]
    phi = w.law.step(0.0, {"phi": w.nav.ekf.state.euler[0], "vcas": 100.0})["roll_seen"]
    assert out == (2.0 * phi, -1.0, phi, 100.0)
    w.law.drop = "roll_seen"
    out = w.step_vector(0.025, [m[k] for k in w.measures])[:n]
    assert out[1] == -1.0 and math.isnan(out[2]) and out[3] == 100.0
    w.law.drop = "elevator_cmd"
    with pytest.raises(AfcsError, match="_Commanding did not return command 'elevator_cmd'"):
        w.step_vector(0.05, [m[k] for k in w.measures])
