"""Trim and linearisation on the compiled model, checked in JSBSim."""

import math

import numpy as np
import pytest

from afcs.model import TrimError, linearize, load, modes, trim
from afcs.model.check import jsbsim_at

ACC = ["accelerations/udot-ft_sec2", "accelerations/vdot-ft_sec2", "accelerations/wdot-ft_sec2",
       "accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2"]
SI = np.array([0.3048] * 3 + [1.0] * 3)
NO_DRAG = {"aero/qballx4/k-translation-N_sec_m": 0.0, "aero/qballx4/k-rotation-Nm_sec_rad": 0.0}


def _pwm(r):
    return np.array([r.inputs[f"fcs/rotor[{i}]/pwm-cmd"] for i in range(1, 5)])


def _mass_gravity(r):
    """Mass (kg) and apparent gravity (m/s^2) the compiled model sees at the trim point."""
    m = r.model
    mass = r.value("inertia/mass-slugs")
    x = r.x.copy()
    x[12:] = 0.0       # rotors off: the body accelerations are gravity alone
    xdot = np.array(m.f(x, np.zeros(4), r.p)).reshape(-1)
    return mass, float(np.linalg.norm(xdot[3:6]))


@pytest.mark.parametrize("lat", [0.0, 45.4972, 80.0])
def test_qballx4_hover_trim_is_mg_over_4k(lat):
    r = trim("QballX4", hover=True, altitude=1.0, lat=math.radians(lat))
    mass, g = _mass_gravity(r)
    k = r.model.p0()[r.model.index("p", "propulsion/qballx4/motor-gain-N")]
    assert np.all(np.abs(_pwm(r) - mass * g / (4 * k)) < 1e-9)
    assert max(abs(v) for v in r.residuals.values()) < 1e-8


def test_qballx4_rotor_loss_redistributes_thrust():
    r = trim("QballX4", hover=True, altitude=1.0, params={"failures/rotor[4]/effectiveness": 0.75})
    pwm = _pwm(r)
    assert max(abs(v) for v in r.residuals.values()) < 1e-8
    # roll and yaw balance need equal thrusts, so rotor 4 needs 1/0.75 the PWM
    assert pwm[3] == pytest.approx(pwm[2] / 0.75, rel=1e-9)
    thrust = [r.value(f"propulsion/rotor[{i}]/thrust-N") for i in range(1, 5)]
    assert np.ptp(thrust) < 1e-9


def test_qballx4_prop_damage_beyond_authority_raises():
    # every rotor at 10 % of its thrust, 0.8 N at most: 3.2 N cannot lift 13.7 N
    params = {f"failures/rotor[{i}]/prop-damage": 0.9 for i in range(1, 5)}
    with pytest.raises(TrimError) as err:
        trim("QballX4", hover=True, altitude=1.0, params=params)
    assert "w-dot" in err.value.reason


@pytest.mark.parametrize("params", [{}, {"failures/rotor[4]/effectiveness": 0.75}])
def test_qballx4_trim_holds_in_jsbsim(params):
    r = trim("QballX4", hover=True, altitude=2.0, params=params)
    fdm = jsbsim_at(r, dt=1.0 / 400.0)
    acc = np.abs(np.array([fdm[a] for a in ACC]) * SI)
    assert np.all(acc[:3] < 1e-3) and np.all(acc[3:] < 1e-4), acc


def test_qballx4_hover_linear_model_is_ch5_model_6():
    r = trim(load("QballX4", bare=True), hover=True, altitude=1.0, params=NO_DRAG)
    lags = [f"propulsion/rotor[{i}]/pwm-lagged" for i in range(1, 5)]
    sys = linearize(r)
    s = list(sys.state_labels)
    a = np.asarray(sys.A)
    mass, g = _mass_gravity(r)
    jx = r.value("inertia/ixx-slugs_ft2")
    jz = r.value("inertia/izz-slugs_ft2")
    arm = -r.value("external_reactions/rotor2/location-x-in")
    p = r.p
    k = p[r.model.index("p", "propulsion/qballx4/motor-gain-N")]
    kpsi = p[r.model.index("p", "propulsion/qballx4/yaw-torque-gain-Nm")]
    ix = {n: s.index(n) for n in s}
    # x'' = -g theta, y'' = g phi in JSBSim axes (the book's (6) with its y left, z up)
    assert a[ix["u"], ix["theta"]] == pytest.approx(-g, rel=1e-6)
    assert a[ix["v"], ix["phi"]] == pytest.approx(g, rel=1e-6)
    for lag in lags:
        assert a[ix["w"], ix[lag]] == pytest.approx(-k / mass, rel=1e-9)       # z'' = u_z/m - g
        assert a[ix[lag], ix[lag]] == pytest.approx(-15.0, rel=1e-12)          # eq. (7)
    assert a[ix["p"], ix[lags[2]]] == pytest.approx(k * arm / jx, rel=1e-9)    # J_x phi'' = u_phi
    assert a[ix["q"], ix[lags[1]]] == pytest.approx(k * arm / r.value("inertia/iyy-slugs_ft2"), rel=1e-9)
    assert a[ix["r"], ix[lags[2]]] == pytest.approx(kpsi / jz, rel=1e-9)       # J_z psi'' = u_psi
    # double integrators: every rigid mode is at the origin but for the Earth's own
    # (Schuler 1.2e-3, gravity gradient 1.8e-3, Earth rate 7.3e-5 rad/s)
    rigid = [m for m in modes(sys) if not set(m.dominant_states) & set(lags)]
    assert all(m.frequency_rad_s < 2e-3 for m in rigid)
    assert sum(1 for m in modes(sys) if abs(m.eigenvalue + 15.0) < 1e-9) == 4


AERO = dict(airspeed=25.0, altitude=500.0)


@pytest.mark.parametrize("cond", [
    dict(AERO), dict(AERO, gamma=math.radians(4)), dict(AERO, gamma=math.radians(-3)),
    dict(AERO, bank=math.radians(30)), dict(AERO, sideslip=math.radians(4)),
    dict(airspeed=32.0, altitude=2500.0, heading=math.radians(120))])
def test_aerosonde_trims_hold_in_jsbsim(cond):
    r = trim("Aerosonde", **cond)
    assert r.time_s < 1.0
    fdm = jsbsim_at(r)
    acc = np.abs(np.array([fdm[a] for a in ACC]) * SI)
    assert np.all(acc[:3] < 1e-3) and np.all(acc[3:] < 1e-4), acc
    if "bank" in cond:
        assert r.state["phi"] == pytest.approx(cond["bank"], abs=1e-9)
        assert abs(float(r.model.specific_force_function()(r.x, r.u, r.p)[1])) < 1e-8
    if "sideslip" in cond:
        assert r.value("beta") == pytest.approx(cond["sideslip"], abs=1e-9)


def test_aerosonde_level_trim_stays_level_for_60_s():
    r = trim("Aerosonde", **AERO)
    fdm = jsbsim_at(r)
    h0, v0 = fdm["position/h-sl-ft"], fdm["velocities/vt-fps"]
    dh = dv = 0.0
    while fdm.get_sim_time() < 60.0:
        fdm.run()
        dh = max(dh, abs(fdm["position/h-sl-ft"] - h0) * 0.3048)
        dv = max(dv, abs(fdm["velocities/vt-fps"] - v0) * 0.3048)
    assert dh < 3.0 and dv < 0.5


def test_aerosonde_below_stall_raises_with_the_reason():
    with pytest.raises(TrimError) as err:
        trim("Aerosonde", airspeed=10.0, altitude=500.0)
    assert "lift coefficient" in err.value.reason and "stall" in err.value.reason


def _jsbsim_acc(model, x, u, p, dt=1.0 / 120.0):
    """JSBSim's body accelerations (SI) at rigid state x and inputs u."""
    from types import SimpleNamespace

    t = SimpleNamespace(model=model, state=dict(zip(model.states, x)), u=u, p=p)
    fdm = jsbsim_at(t, dt)
    fdm.suspend_integration()
    fdm.run()
    fdm.run()
    return np.array([fdm[a] for a in ACC]) * SI


def test_linearisation_matches_jsbsim_finite_differences():
    r = trim("Aerosonde", **AERO)
    m = r.model
    sys = linearize(r)
    a, b = np.asarray(sys.A), np.asarray(sys.B)
    labels = list(sys.state_labels)
    rows = [labels.index(n) for n in ("u", "v", "w", "p", "q", "r")]
    cols = {"u": 0.05, "v": 0.05, "w": 0.05, "p": 0.005, "q": 0.005, "r": 0.005, "phi": 0.005, "theta": 0.005}
    for name, step in cols.items():
        k = m.states.index(name)
        xp, xm = r.x.copy(), r.x.copy()
        xp[k] += step
        xm[k] -= step
        fd = (_jsbsim_acc(m, xp, r.u, r.p) - _jsbsim_acc(m, xm, r.u, r.p)) / (2 * step)
        exact = a[rows, labels.index(name)]
        big = np.abs(exact) > 1e-2 * np.abs(exact).max()
        assert np.allclose(fd[big], exact[big], rtol=1e-3), (name, fd, exact)
    for j, name in enumerate(m.inputs[:3]):
        up, um = r.u.copy(), r.u.copy()
        up[j] += 0.01
        um[j] -= 0.01
        fd = (_jsbsim_acc(m, r.x, up, r.p) - _jsbsim_acc(m, r.x, um, r.p)) / 0.02
        exact = b[rows, j]
        big = np.abs(exact) > 1e-2 * np.abs(exact).max()
        assert np.allclose(fd[big], exact[big], rtol=1e-3), (name, fd, exact)


def test_aerosonde_modes_are_the_classical_ones():
    sys = linearize(trim("Aerosonde", **AERO), states=["u", "w", "q", "theta", "v", "p", "r", "phi"])
    ms = modes(sys)
    osc = [m for m in ms if m.eigenvalue.imag > 0]
    assert len(osc) == 3                           # phugoid, short period, Dutch roll
    assert all(m.eigenvalue.real < 0 for m in ms)
    phugoid, short, dutch = sorted(osc, key=lambda m: m.frequency_rad_s)
    assert {"theta", "u"} & set(phugoid.dominant_states)
    assert {"w", "q"} & set(short.dominant_states)
    assert {"v", "r"} & set(dutch.dominant_states)


def test_faults_can_be_linear_model_inputs():
    r = trim("QballX4", hover=True, altitude=1.0)
    sys = linearize(r, params=["failures/rotor[4]/effectiveness"])
    assert sys.input_labels[-1] == "failures/rotor[4]/effectiveness"
    b = np.asarray(sys.B)
    lag4 = list(sys.state_labels).index("propulsion/rotor[4]/pwm-lagged")
    p_row = list(sys.state_labels).index("p")
    # losing rotor 4 effectiveness does not move its lag, it rolls through A
    assert b[lag4, -1] == 0.0
    assert np.asarray(sys.A)[p_row, lag4] < 0


def test_bare_model_leaves_out_the_flight_control_systems():
    """bare=True leaves out the systems marked flight-control (the CH-47's AFCS and its states)."""
    full, bare = load("CH47"), load("CH47", bare=True)
    assert any(s.startswith("fcs/ch47/afcs/") for s in full.states)
    assert not any(s.startswith("fcs/ch47/afcs/") for s in bare.states)
    r = trim(load("QballX4", bare=True), hover=True, altitude=1.0)
    assert len(linearize(r).state_labels) == 16


def test_a_channel_off_until_engaged_is_left_out_and_its_switch_is_no_parameter():
    """The Qball-X4 stabiliser's channels run only while ap/qballx4/engage is set (execute=): the compiled
    model, the vehicle as loaded, has none of its states, says why, and does not offer the switch as an input
    (engaging it there would engage nothing)."""
    from afcs.errors import UnknownNameError

    full = load("QballX4")
    assert not any(s.startswith("ap/") for s in full.states)
    assert sum("off until ap/qballx4/engage" in e for e in full.excluded) == 4
    assert "ap/qballx4/engage" not in full.params
    with pytest.raises(UnknownNameError):
        load("QballX4", inputs=("ap/qballx4/engage",))


def test_linearize_stays_the_function_whichever_import_comes_first():
    """``afcs.model.linearize`` (and the other names the package exports on first use) is the function even
    after every submodule was imported by its own name first: a submodule called like one of them binds
    its name on the package then, and a later ``from afcs.model import linearize`` got the module (a
    scenario failed depending on what ran before it). In a fresh interpreter."""
    import subprocess
    import sys

    code = ("import importlib, pkgutil, types\n"
            "import afcs.model as m\n"
            "for sub in pkgutil.iter_modules(m.__path__):\n"
            "    importlib.import_module('afcs.model.' + sub.name)\n"
            "from afcs.model import Mode, linearize, modes\n"
            "from afcs.model import linear\n"
            "for name, obj in (('Mode', Mode), ('linearize', linearize), ('modes', modes)):\n"
            "    assert not isinstance(obj, types.ModuleType) and obj is getattr(linear, name), (name, obj)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
