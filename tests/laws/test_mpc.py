"""NMPC and the moving-horizon fault estimator on the compiled Qball-X4 model (book ch. 5 section 3.5)."""

import numpy as np
import pytest

from afcs.errors import ParameterError
from afcs.laws.mpc import (LocalFrame, MHESettings, MovingHorizonEstimator, discrete_dynamics, local_dynamics,
                           local_state)
from afcs.model import load
from afcs.scenarios import get_scenario
from afcs.scenarios.qballx4 import LAB_LAT, LAB_LON, hover_simulation


@pytest.fixture(scope="module")
def model():
    return load("QballX4", bare=True)


@pytest.fixture(scope="module")
def hp():
    """The PWM of each rotor in a hover, m g / (4 K), from the vehicle model."""
    return hover_simulation(2.0)[1].hover_pwm


def test_the_prediction_model_is_the_jsbsim_model(model):
    """The NMPC predicts with the XML compiled to CasADi: 1 s of an uneven PWM step agrees with JSBSim.

    JSBSim at 2 kHz: at 400 Hz its own integration error is 1.5 % of this fast tumble.
    """
    sim, geo = hover_simulation(2.0, dt=1.0 / 2000.0)
    sim.initialize()
    u = np.array([1.04, 0.98, 1.02, 0.97]) * geo.hover_pwm
    keys = ("x", "y", "h", "u", "v", "w", "phi", "theta", "psi", "p", "q", "r")
    m = {k: sim.get(k) for k in keys}
    x = local_state(model, m, [geo.hover_pwm] * 4)
    F = local_dynamics(discrete_dynamics(model, 0.1, substeps=4), model,
                       LocalFrame(sim.get("position/lat-geod-rad"), sim.get("position/long-gc-rad")))
    for i, v in enumerate(u, 1):
        sim.set(f"pwm{i}", v)
    for _ in range(10):
        x = np.array(F(x, u, np.ones(4))).ravel()
        for _ in range(200):
            sim.fdm.run()
    got = {k: sim.get(k) for k in keys}
    ix = {k: model.index("x", k) for k in model.states}
    assert abs(x[ix["h"]] - got["h"]) < 2e-3
    assert abs(x[ix["lat"]] - got["x"]) < 2e-3 and abs(x[ix["lon"]] - got["y"]) < 2e-3
    for k in ("phi", "theta", "p", "q", "r", "u", "v", "w"):
        assert abs(x[ix[k]] - got[k]) < 4e-3 * (1 + abs(got[k])), k
    d = x[ix["psi"]] - got["psi"]
    assert abs(np.arctan2(np.sin(d), np.cos(d))) < 2e-3
    assert abs(got["phi"]) > 0.05 and abs(got["theta"]) > 0.05       # the step did something


@pytest.mark.parametrize("alpha,seed", [((0.9, 0.7, 0.8, 1.0), 1), ((1.0, 0.55, 0.95, 0.75), 7)])
def test_mhe_finds_alpha_from_a_short_window(model, hp, alpha, seed):
    """Driven by small random PWMs about the hover, a 1 s window pins alpha down to 1e-3."""
    frame = LocalFrame(LAB_LAT, LAB_LON)
    est = MovingHorizonEstimator(model, 0.1, frame, MHESettings())
    F = local_dynamics(discrete_dynamics(model, 0.1), model, frame)
    x = local_state(model, dict(x=0, y=0, h=2, u=0, v=0, w=0, phi=0, theta=0, psi=0.3, p=0, q=0, r=0), [hp] * 4)
    rng = np.random.default_rng(seed)
    u_prev = None
    for k in range(15):
        a = est.update(0.1 * k, x, u_prev)
        u = hp / np.array(alpha) * (1 + 0.02 * rng.normal(size=4))
        x = np.array(F(x, u, np.array(alpha))).ravel()
        u_prev = u
    assert np.allclose(a, alpha, atol=2e-4)


@pytest.fixture(scope="module")
def mpc_case():
    return get_scenario("qballx4-mpc-fault").run()


def test_book_case_estimation_makes_the_difference(mpc_case):
    """Section 4.5, Fig. 11: without alpha the NMPC misses (2, 3, 4) m; with the MHE's alpha it reaches it."""
    m = mpc_case.metrics
    assert mpc_case.passed, [v for v in mpc_case.verdicts if not v.passed]
    assert m["estimated.final_error_m"] < 0.1 < 0.5 < m["no-estimate.final_error_m"]
    assert m["alpha_converged_s"] <= 1.5 and m["alpha_error_final"] < 0.005
    df = mpc_case.cases["estimated"].timeseries
    late = df[df["t"] > 15.0]
    assert np.allclose(late[["alpha1", "alpha2", "alpha3", "alpha4"]].iloc[-1], (0.9, 0.7, 0.8, 1.0), atol=0.005)
    assert (mpc_case.cases["fault-free"].timeseries["mpc_ok"] == 1.0).mean() > 0.95


def test_without_the_estimate_it_is_an_offset_not_a_drift(mpc_case):
    """Problem 1 after the fault comes to rest far from the set point with the PWMs the damaged vehicle
    needs to hover (hover / alpha, 1.11, 1.43, 1.25, 1.0): the optimum of the nominal model at that
    state is the faulty hover. A steady offset of an MPC with no disturbance model, not a divergence."""
    df = mpc_case.cases["no-estimate"].timeseries
    end = df.iloc[-1]
    hover = mpc_case.cases["fault-free"].timeseries[[f"pwm{i}" for i in range(1, 5)]].iloc[-1].to_numpy()
    assert np.allclose(end[[f"pwm{i}" for i in range(1, 5)]].to_numpy() / hover,
                       1.0 / np.array((0.9, 0.7, 0.8, 1.0)), rtol=0.02)
    assert mpc_case.metrics["no-estimate.final_speed_m_s"] < 0.15
    assert mpc_case.metrics["no-estimate.final_error_m"] > 10.0


@pytest.mark.long
def test_a_collective_loss_leaves_the_offset_in_height_only(model):
    """The offset's cause is the mismatch, through the input cost measured from the nominal hover: a
    loss on all rotors alike (no moment mismatch) leaves the vehicle on its horizontal set point and
    low by metres, at the PWMs 1/alpha of the hover."""
    from afcs.laws.mpc import NonlinearMPC
    from afcs.scenarios.qballx4 import qballx4_geometry
    from afcs.sim import Event, Simulation

    sim = Simulation("QballX4", dt=1.0 / 400.0)
    sim.set_initial(lat=LAB_LAT, lon=LAB_LON)
    geo = qballx4_geometry(sim, 4.0)
    sim.add_law(NonlinearMPC(model, geo, (2.0, 3.0, 4.0, sim.get("psi")), LocalFrame(LAB_LAT, LAB_LON)))
    sim.add_event(Event(5.0, {f"failures/rotor[{i}]/effectiveness": 0.8 for i in range(1, 5)}))
    end = sim.run(20.0).timeseries.iloc[-1]
    assert np.hypot(end["x"] - 2.0, end["y"] - 3.0) < 0.3
    assert 4.0 - end["h"] > 1.0
    assert np.allclose([end[f"pwm{i}"] / geo.hover_pwm for i in range(1, 5)], 1.25, rtol=0.03)


def test_alpha_parameter_is_checked():
    with pytest.raises(ParameterError, match="four"):
        get_scenario("qballx4-mpc-fault").run(alpha="0.9,0.7")


def test_compiled_stages_are_the_interpreted_ones(model, hp, monkeypatch):
    """The C-compiled stage and its Jacobians give the interpreted SX functions' numbers; with no compiler
    found the stages fall back to the interpreted functions, and those also match a finite difference."""
    import afcs.laws.mpc as mpc

    frame = LocalFrame(LAB_LAT, LAB_LON)
    x = local_state(model, dict(x=0.3, y=-0.2, h=2, u=0.4, v=-0.1, w=0.05, phi=0.1, theta=-0.05, psi=0.3, p=0.2,
                                q=-0.1, r=0.05), [hp] * 4)
    u, a = hp * np.array([1.1, 0.9, 1.05, 0.95]), np.array([0.9, 0.7, 0.8, 1.0])
    monkeypatch.setattr(mpc, "_STAGES", {})
    monkeypatch.setattr(mpc, "find_compiler", lambda: None)
    f_mpc, f_mhe, compiled = mpc.stages(model, frame)
    assert not compiled
    ref = [np.array(v) for v in f_mpc(x, u, a, 0.1)] + [np.array(f_mhe(x, u, a, 0.1)[2])]
    # the interpreted Jacobian against central differences of x_next in u (not the north and east rows:
    # through the geodetic latitude and longitude a small step there is lost to rounding)
    e = 1e-4 * hp
    fd = np.column_stack([(np.array(f_mpc(x, u + e * np.eye(4)[k], a, 0.1)[0]) -
                           np.array(f_mpc(x, u - e * np.eye(4)[k], a, 0.1)[0])).ravel() / (2 * e) for k in range(4)])
    rows = [k for k in range(len(model.states)) if model.states[k] not in ("lat", "lon")]
    assert np.allclose(ref[2][rows], fd[rows], rtol=1e-5, atol=1e-6 * np.abs(fd).max())
    assert np.abs(ref[2]).max() > 1.0                                     # the PWMs move the state
    monkeypatch.undo()                    # the interpreted stages were forced: no compiler to find
    if mpc.find_compiler() is None:
        pytest.skip("no C compiler ($CC, gcc or cc) to compile the stages the interpreted ones are compared with")
    monkeypatch.setattr(mpc, "_STAGES", {})
    # the machine's cache, which the book case's runs share: compiling anew here would cost 16-23 s a run
    c_mpc, c_mhe, compiled = mpc.stages(model, frame)
    assert compiled and list(mpc.cache_dir().glob("qballx4_stages-*.so"))
    got = [np.array(v) for v in c_mpc(x, u, a, 0.1)] + [np.array(c_mhe(x, u, a, 0.1)[2])]
    for g, r in zip(got, ref):
        assert np.allclose(g, r, rtol=1e-12, atol=1e-12 * (1 + np.abs(r).max()))


def test_interpreted_fallback_flies_the_law(model, monkeypatch):
    """With no compiler the real-time law runs on the interpreted stages and still climbs from the floor
    toward (2, 3, 4) m inside its tilt bound: 3 s of the book case at 50 Hz."""
    import afcs.laws.mpc as mpc
    from afcs.laws.mpc import NonlinearMPC
    from afcs.scenarios.qballx4 import qballx4_geometry
    from afcs.sim import Simulation

    monkeypatch.setattr(mpc, "_STAGES", {})
    monkeypatch.setattr(mpc, "find_compiler", lambda: None)
    sim = Simulation("QballX4", dt=1.0 / 400.0)
    sim.set_initial(lat=LAB_LAT, lon=LAB_LON)
    geo = qballx4_geometry(sim, 4.0)
    law = NonlinearMPC(model, geo, (2.0, 3.0, 4.0, sim.get("psi")), LocalFrame(LAB_LAT, LAB_LON))
    assert not law.compiled and law.settings.solver == "rti" and law.rate_hz == 50.0
    sim.add_law(law)
    df = sim.run(3.0).timeseries
    assert (df["mpc_ok"] == 1.0).all()
    assert df["h"].iloc[-1] > 1.5 and df["x"].iloc[-1] > 0.2 and df["y"].iloc[-1] > 0.3
    assert np.abs(df[["phi", "theta"]].to_numpy()).max() < 0.3 + 0.02


def test_rti_and_ipopt_agree_on_the_first_move(model):
    """From the same state on the floor, the real-time iteration's cold start (iterated to convergence)
    and IPOPT with the exact Hessian find the same optimal first PWMs, on the same 0.1 s grid."""
    from afcs.laws.mpc import MPCSettings, NonlinearMPC
    from afcs.scenarios.qballx4 import qballx4_geometry
    from afcs.sim import Simulation

    sim = Simulation("QballX4", dt=1.0 / 400.0)
    sim.set_initial(lat=LAB_LAT, lon=LAB_LON)
    geo = qballx4_geometry(sim, 4.0)
    m = dict(x=0.0, y=0.0, h=1.0, u=0, v=0, w=0, phi=0, theta=0, psi=0.0, p=0, q=0, r=0)
    out = {}
    for name, s in (("rti", MPCSettings(rate_hz=10.0, first_iterations=30)), ("ipopt", MPCSettings.ipopt())):
        law = NonlinearMPC(model, geo, (2.0, 3.0, 4.0, 0.0), LocalFrame(LAB_LAT, LAB_LON), s)
        res = law.step(0.0, m)
        assert res["mpc_ok"] == 1.0
        out[name] = np.array([res[f"pwm{i}"] for i in range(1, 5)])
    assert np.abs(out["rti"] - geo.hover_pwm).max() > 0.02 * geo.hover_pwm      # it does move
    assert np.allclose(out["rti"], out["ipopt"], rtol=2e-3)


def test_settings_are_checked():
    from afcs.laws.mpc import MPCSettings

    with pytest.raises(ParameterError, match="solver"):
        MPCSettings(solver="newton")
    with pytest.raises(ParameterError, match="qp_solver"):
        MPCSettings(qp_solver="nope")
    with pytest.raises(ParameterError, match="interval"):
        MPCSettings(interval=-0.1)
    with pytest.raises(ParameterError, match="interval"):
        MovingHorizonEstimator(load("QballX4", bare=True), 0.03, LocalFrame(LAB_LAT, LAB_LON))
    with pytest.raises(ParameterError, match="solver"):
        get_scenario("qballx4-mpc-fault").run(solver="newton")
    for bad in ("0.1", float("nan"), 0.0):
        with pytest.raises(ParameterError, match="interval"):
            MPCSettings(interval=bad)
    for bad in (None, 3):
        with pytest.raises(ParameterError, match="qp_solver"):
            MPCSettings(qp_solver=bad)
    # IPOPT needs no QP solver: a missing conic plugin does not stop it
    assert MPCSettings.ipopt(qp_solver="nope").solver == "ipopt"
    # an MHE interval shorter than a law step is no whole number of steps either
    from afcs.laws.mpc import MHESettings

    with pytest.raises(ParameterError, match="MHESettings.interval"):
        MHESettings(interval="0.1")
    with pytest.raises(ParameterError, match="whole number"):
        MovingHorizonEstimator(load("QballX4", bare=True), 0.02, LocalFrame(LAB_LAT, LAB_LON),
                               MHESettings(interval=0.01))
