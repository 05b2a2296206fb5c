"""CH-47 and container in lock-step: slings carry the load; releases and breaks act."""

import math

import numpy as np
import pytest

from afcs.earth import normal_gravity
from afcs.model import load, trim
from afcs.model.trim import Condition
from afcs.sim import Simulation
from afcs.sim.coupled import CoupledSimulation
from afcs.model.slings import suspension


@pytest.fixture(scope="module")
def hover():
    return trim(load("CH47"), Condition(hover=True, altitude=100.0))


def _pair(hover, mass, points=2, rigging="level", hz=400.0):
    heli = Simulation("CH47", dt=1.0 / hz)
    heli.set_trim(hover)
    box = Simulation("Container", dt=1.0 / hz)
    box.set("inertia/container-kg", mass)
    pair = CoupledSimulation(heli, box, suspension(points, rigging))
    pair.hang = pair.hang_load()
    return pair


@pytest.mark.parametrize("mass,points,rigging", [(2000.0, 2, "level"), (6000.0, 3, "level"),
                                                 (10000.0, 2, "nose-down")])
def test_hanging_load_sling_forces_carry_its_weight(hover, mass, points, rigging):
    pair = _pair(hover, mass, points, rigging)
    pair.heli.initialize()
    pair.heli.fdm.suspend_integration()        # the helicopter held still: a fixed support
    res = pair.run(10.0)
    df = res.timeseries
    lat = pair.load.fdm["position/lat-geod-rad"]
    weight = mass * normal_gravity(lat, pair.load.fdm["position/h-sl-ft"] * 0.3048)
    late = df[df["t"] > 5.0]
    assert late["sling_fd"].mean() == pytest.approx(weight, rel=1e-3)
    assert abs(late["sling_fn"].mean()) < 1e-3 * weight and abs(late["sling_fe"].mean()) < 1e-3 * weight
    move = (df[["load_n", "load_e", "load_d"]].iloc[-1] - df[["load_n", "load_e", "load_d"]].iloc[0]).abs().max()
    assert move < 2e-3                          # it hangs where the static solution put it
    if points == 3:
        assert (df["tension.redundant-left"] == 0).all()     # the redundant slings stay slack


def test_nose_down_rigging_pitches_the_load_down(hover):
    level = _pair(hover, 6000.0, 2, "level").hang
    nose = _pair(hover, 6000.0, 2, "nose-down").hang
    assert nose[4] < level[4] - math.radians(4.0)       # pitch of the hanging container


def test_front_hook_release_drops_the_front_and_the_redundant_slings_catch_it(hover):
    pair = _pair(hover, 6000.0, points=3)
    pair.heli.initialize()
    pair.heli.fdm.suspend_integration()
    res = pair.run(4.0, events=[(1.0, lambda p: p.release("hook1"))])
    df = res.timeseries
    after = df[df["t"] > 1.05]
    assert (after["tension.front-left"] == 0).all() and (after["tension.front-right"] == 0).all()
    assert after["tension.redundant-left"].max() > 0           # the HUSLE takes up the load
    assert after["load_theta"].min() < math.radians(-10.0)    # the front swings down
    assert "front-left" in res.broken and res.broken["front-left"] == pytest.approx(1.0, abs=0.01)


def test_free_fall_with_slack_slings_has_no_relative_acceleration():
    """Rotors without blades (zero solidity) high in thin air: both bodies fall alike."""
    heli = Simulation("CH47", dt=1.0 / 400.0)
    heli.set("propulsion/ch47/solidity", 0.0)
    heli.set_initial(lat=0.9, lon=0.08, h=40000.0)
    box = Simulation("Container", dt=1.0 / 400.0)
    box.set_initial(lat=0.9, lon=0.08, h=40000.0 - 5.0)      # 5 m below the CG: slings slack
    pair = CoupledSimulation(heli, box, suspension(2))
    res = pair.run(1.0)
    df = res.timeseries
    assert (df[[c for c in df if c.startswith("tension.")]] == 0).all().all()
    assert df["heli_d"].iloc[-1] == pytest.approx(0.5 * 9.69 * 1.0, rel=0.01)    # free fall (g at 40 km)
    rel = (df["load_d"] - df["heli_d"]) - (df["load_d"] - df["heli_d"]).iloc[0]
    assert rel.abs().max() < 2e-4          # no relative motion (what is left: drag in the thin air)


def test_a_sling_pulled_beyond_its_breaking_tension_breaks(hover):
    """A 10 t load sent down at 15 m/s into its slings: the jerk exceeds 532 kN and they break."""
    from afcs.model.slings import BREAKING_TENSION

    heli = Simulation("CH47", dt=1.0 / 400.0)
    heli.set_trim(hover)
    box = Simulation("Container", dt=1.0 / 400.0)
    box.set("inertia/container-kg", 10000.0)
    pair = CoupledSimulation(heli, box, suspension(2))
    pair.hang_load()
    f = pair.load.fdm
    f["ic/w-fps"] = 15.0 / 0.3048
    f.run_ic()
    pair.heli.initialize()
    pair.heli.fdm.suspend_integration()
    res = pair.run(1.0)
    assert res.broken, "no sling broke"
    peak = res.timeseries[[c for c in res.timeseries if c.startswith("tension.")]].max().max()
    assert peak <= BREAKING_TENSION        # the tension recorded never exceeds the strength
    assert all(0.0 < t < 1.0 for t in res.broken.values())


@pytest.mark.parametrize("speed_kt", [0.0, 50.0])
def test_coupled_trim_with_a_2_t_load_holds_in_jsbsim(speed_kt):
    """Book ch. 6: trim at hover and 50 kt with the load hanging (CasADi, slings included)."""
    from afcs.model.slings import SlungLoad

    slings = suspension(2)
    cond = Condition(hover=True, altitude=100.0) if speed_kt == 0 else \
        Condition(airspeed=speed_kt * 1852.0 / 3600.0, altitude=300.0)
    r = trim(load("CH47"), cond, coupling=SlungLoad(slings, load("Container", inputs=()),
                                                   {"inertia/container-kg": 2000.0}))
    # the slings carry the load's weight (and its drag, in forward flight)
    assert sum(r.coupled["tension"].values()) > 2000.0 * 9.8
    # both legs of each V share it (the helicopter trims with a little roll and yaw)
    assert r.coupled["tension"]["front-left"] == pytest.approx(r.coupled["tension"]["front-right"], rel=0.01)
    pair = CoupledSimulation(Simulation("CH47", dt=1.0 / 400.0), Simulation("Container", dt=1.0 / 400.0), slings)
    pair.start_at(r)
    df = pair.run(5.0).timeseries
    t0 = df[[c for c in df if c.startswith("tension.")]].iloc[0]
    for name, value in r.coupled["tension"].items():
        assert t0[f"tension.{name}"] == pytest.approx(value, rel=0.01)
    # the bare helicopter is unstable: within 5 s it stays within 5 cm and 0.2 deg
    assert df["heli_d"].abs().max() < 0.05
    assert (df["heli_theta"] - df["heli_theta"].iloc[0]).abs().max() < math.radians(0.2)
    rel = np.hypot(df["load_n"] - df["heli_n"], df["load_e"] - df["heli_e"])
    assert abs(rel.iloc[-1] - rel.iloc[0]) < 0.01


def test_a_load_dropped_from_both_hooks_ends_the_run_when_it_hits_the_ground(hover):
    """Both hooks opened 100 m up: the container falls free and the run stops where it lands
    (the load's ground impact, seen between samples), not at the end of the duration."""
    pair = _pair(hover, 2000.0)
    pair.heli.initialize()
    pair.heli.fdm.suspend_integration()
    drop = [(0.5, lambda p: p.release("hook1")), (0.5, lambda p: p.release("hook2"))]
    res = pair.run(20.0, record_hz=5.0, events=drop)
    assert res.reason.startswith("load: ground-impact"), res.reason
    df = res.timeseries
    fall = df["load_d"].iloc[-1] - df["load_d"].iloc[0]
    t_end = df["t"].iloc[-1]
    # no sooner than a fall in vacuum, d = g t^2 / 2; the container's drag slows it a little
    vacuum = math.sqrt(2.0 * fall / 9.81)
    assert vacuum <= t_end - 0.5 < 1.15 * vacuum
    h = pair.load._bind("h").read()                 # where it stopped: on the ground
    assert -0.5 < h <= 1.2955 + 0.02             # at or through its resting height
    assert t_end % 0.2 > 1e-6                       # between two 5 Hz samples


def test_a_helicopter_that_falls_to_the_ground_ends_the_run():
    """Rotors without blades 30 m up, the load released high above: the helicopter's ground impact."""
    heli = Simulation("CH47", dt=1.0 / 400.0)
    heli.set("propulsion/ch47/solidity", 0.0)
    heli.set_initial(lat=0.9, lon=0.08, h=30.0)
    box = Simulation("Container", dt=1.0 / 400.0)
    box.set_initial(lat=0.9, lon=0.08, h=200.0)
    pair = CoupledSimulation(heli, box, suspension(2))
    free = [(0.0, lambda p: p.release("hook1")), (0.0, lambda p: p.release("hook2"))]
    res = pair.run(10.0, events=free)
    assert res.reason.startswith("helicopter: ground-impact"), res.reason
    # 28 m of free fall to its resting height: 2.4 s
    assert res.timeseries["t"].iloc[-1] == pytest.approx(math.sqrt(2.0 * 28.0 / 9.81), abs=0.1)


def test_the_load_pitching_past_80_deg_on_one_hook_does_not_stop_the_run():
    box = Simulation("Container", dt=1.0 / 400.0)
    heli = Simulation("CH47", dt=1.0 / 400.0)
    CoupledSimulation(heli, box, suspension(2))
    names = {type(c).__name__ for c in box._conditions}
    assert "AttitudeLimit" not in names and "GroundImpact" in names
    assert "AttitudeLimit" in {type(c).__name__ for c in heli._conditions}


def _snatch(hover, mass, v, hz):
    """A container at its static hang sent down at `v` (m/s), the helicopter held still: its largest
    downward pull on the helicopter (N), and the slings' vertical stiffness (N/m) and damping (N s/m)
    and the load's weight (N) there."""
    from afcs.sim.coupled import _state

    pair = _pair(hover, mass, hz=hz)
    f = pair.load.fdm
    f["ic/w-fps"] = v / 0.3048
    f.run_ic()
    pair.heli.initialize()
    pair.heli.fdm.suspend_integration()
    # the slings' directions at the hang: their vertical share of stiffness and damping
    ref = pair._reference()
    t, force, _ = pair.fn(*_state(pair.heli.fdm, ref), *_state(pair.load.fdm, ref), pair.active)
    cz = np.array(force, dtype=float)[2] / np.array(t, dtype=float).reshape(-1)
    k_v = sum(s.stiffness * c * c for s, c in zip(pair.slings, cz))
    c_v = sum(s.damping * c * c for s, c in zip(pair.slings, cz))
    weight = mass * normal_gravity(ref[0], pair.load.fdm["position/h-sl-ft"] * 0.3048)
    df = pair.run(0.3, dense_from=0.0).timeseries
    return df["sling_fd"].max(), k_v, c_v, weight


def test_a_snatch_peaks_as_a_damped_spring_mass_on_the_slings_stiffness(hover):
    """The snatch load of book ch. 6's slings (eqs 27-28): a 2 t container at its static hang sent down at
    1 m/s. Its slings act along their directions as one vertical spring k_v = sum k cos^2 with damping
    c_v = sum c cos^2 (Appendix B's k = 7.25e5 N/m; our damping, afcs.model.slings.C_DAMP): their pull
    peaks at the weight plus the damped oscillation's peak, max(k_v x + c_v x') with
    x = v/w_d exp(-zeta w t) sin(w_d t). So the peak tension is the stiffness times the speed the load
    meets its slings with, sqrt(k_v m) v for light damping. At 1600 Hz the run agrees within 1 %; the
    scenario's 400 Hz overshoots it by less than 5 % (the explicit coupling of the two bodies)."""
    mass, v = 2000.0, 1.0
    fine, k_v, c_v, weight = _snatch(hover, mass, v, 1600.0)
    w = math.sqrt(k_v / mass)
    zeta = c_v / (2.0 * math.sqrt(k_v * mass))
    wd = w * math.sqrt(1.0 - zeta ** 2)
    tt = np.linspace(0.0, math.pi / wd, 20001)
    x = v / wd * np.exp(-zeta * w * tt) * np.sin(wd * tt)
    xd = v * np.exp(-zeta * w * tt) * (np.cos(wd * tt) - zeta * w / wd * np.sin(wd * tt))
    expected = weight + (k_v * x + c_v * xd).max()
    assert 0.01 < zeta < 0.1                     # lightly damped: it rings and rebounds
    assert fine == pytest.approx(expected, rel=0.01)
    assert expected - weight == pytest.approx(math.sqrt(k_v * mass) * v, rel=0.1)
    coarse = _snatch(hover, mass, v, 400.0)[0]
    assert expected < coarse < 1.05 * expected


def test_a_run_in_uneven_pieces_is_the_run_in_one_go_bit_for_bit(hover):
    """run(..., last=False) leaves the instant reached to the next call: pieces of 7, 1, 0, 13, 40 and
    the rest of 160 steps, then the last instant alone, give the samples, laws and release of one run."""
    import pandas as pd

    from afcs.scenarios.ch47 import trim_pilot

    def flown():
        pair = _pair(hover, 2000.0)
        pair.add_law(trim_pilot(hover, 0.0))
        return pair

    events = [(0.1025, lambda p: p.release("hook1"))]       # between two pilot steps, inside a piece
    kw = {"record_hz": 50.0, "signals": ("collective", "longitudinal"), "dense_from": 0.2}
    whole = flown()
    one = whole.run(0.4, events=events, **kw)
    pair = flown()
    frames, done = [], 0
    for steps in (7, 1, 0, 13, 40, 160 - 61):
        # an event goes to the call that takes its instant: those not yet taken
        todo = [e for e in events if e[0] > pair.t - 0.5 * pair.dt]
        frames.append(pair.run(steps * pair.dt, events=todo, last=False, **kw).timeseries)
        done += steps
        assert pair.t == done * pair.dt                  # it rests where the piece ended, untaken
        assert not len(frames[-1]) or frames[-1]["t"].iloc[-1] < pair.t
    frames.append(pair.run(0.0, **kw).timeseries)
    pieces = pd.concat(frames, ignore_index=True)
    assert pair.t == whole.t == 160 * pair.dt
    assert one.broken == pair.broken and one.broken["front-left"] == pytest.approx(0.1025, abs=pair.dt)
    assert list(pieces.columns) == list(one.timeseries.columns) and len(pieces) == len(one.timeseries)
    assert np.array_equal(pieces.to_numpy(), one.timeseries.to_numpy())     # bit for bit
    # a run started anew after a finished one takes its first instant again (as before pieces existed)
    again = pair.run(0.0, **kw)
    assert again.timeseries["t"].iloc[0] == pair.t


def test_the_flat_sling_function_gives_the_sling_function_s_numbers_bit_for_bit():
    """flat_sling_function is sling_function on one vector in and one out (the call a lock-step run makes
    at every step): over random states of both bodies, some slings slack or released, the same tensions,
    forces and lengths, to the bit."""
    import numpy as np

    from afcs.model.slings import flat_sling_function, sling_function, suspension

    rng = np.random.default_rng(5)
    taut = slack = False
    for points in (2, 3):
        slings = suspension(points)
        fn = sling_function(slings)
        flat = flat_sling_function(fn)
        n = len(slings)
        for _ in range(50):
            parts = [rng.normal(0.0, s, 3) for s in (1.0, 0.3, 5.0, 0.5)]
            parts += [parts[0] + np.array([0.0, 0.0, 8.5]) + rng.normal(0.0, 1.0, 3),
                      rng.normal(0.0, 0.3, 3), rng.normal(0.0, 5.0, 3), rng.normal(0.0, 0.5, 3)]
            active = (rng.random(n) > 0.2).astype(float)
            t, f, ln = (np.array(v, dtype=float) for v in fn(*parts, active))
            out = flat(np.concatenate(parts + [active])).full().ravel()
            assert np.array_equal(out[:n], t.ravel()) and np.array_equal(out[4 * n:], ln.ravel())
            assert np.array_equal(out[n:4 * n].reshape(n, 3).T, f.reshape(3, n))
            taut, slack = taut or bool((t > 0).any()), slack or bool((t == 0).any())
    assert taut and slack, "no taut and slack slings to compare"
