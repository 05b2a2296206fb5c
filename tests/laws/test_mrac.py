"""MRAC building blocks on plants with known answers, then on the JSBSim Qball-X4 (book ch. 5 section 3.2)."""

import numpy as np
import pytest

from afcs.laws.mrac import ConventionalMRAC, MITRuleMRAC, hover_channels, lqr_gain
from afcs.scenarios import get_scenario

A = np.array([[0.0, 1.0], [0.0, 0.0]])
B = np.array([[0.0], [1.0]])
C = np.array([[1.0, 0.0]])


def _mrac(gamma, lam=0.0):
    k = lqr_gain(A, B, np.diag((16.0, 5.0)), [[1.0]])
    return ConventionalMRAC(A - B @ k, B, C, -k, gamma, sigma=0.0, lam=lam)


def _fly_double_integrator(law, lam_true, f_true, t_end=30.0, dt=1e-3, r=1.0):
    """x'' = lam_true (u - f_true): the matched uncertainty of eq. (24)."""
    x = np.zeros(2)
    errs = []
    for _ in range(int(t_end / dt)):
        u = law(x, [r], dt)[0]
        x = x + dt * np.array([x[1], lam_true * (u - f_true)])
        errs.append(x[0] - r)
    return x, np.array(errs)


def test_the_fixed_gain_loop_is_the_reference_model():
    """gamma = 0 on the nominal plant: the LQR loop, and it tracks the reference exactly."""
    law = _mrac(0.0)
    x, _ = _fly_double_integrator(law, 1.0, 0.0, t_end=10.0)
    assert x[0] == pytest.approx(1.0, abs=1e-3)
    assert np.allclose(law.xm, x, atol=1e-6)


def test_conventional_mrac_recovers_tracking_under_a_loss_and_a_bias():
    """40 % loss of control effectiveness and a constant bias: the LQR keeps an error, the MRAC removes it."""
    _, e_lqr = _fly_double_integrator(_mrac(0.0), 0.6, 2.0)
    law = _mrac(200.0)
    x, e = _fly_double_integrator(law, 0.6, 2.0)
    assert abs(e_lqr[-1]) > 0.2
    assert abs(e[-1]) < 0.005
    # and the plant follows the reference model
    assert np.allclose(law.xm, x, atol=5e-3)


def test_modified_mrac_pulls_the_reference_model_toward_the_plant():
    """Eq. (32): with error feedback the model-following error is smaller during the transient."""
    c = _mrac(200.0)
    m = _mrac(200.0, lam=5.0)
    dt = 1e-3

    def worst_model_error(law):
        x, worst = np.zeros(2), 0.0
        for _ in range(5000):
            u = law(x, [1.0], dt)[0]
            x = x + dt * np.array([x[1], 0.6 * (u - 2.0)])
            worst = max(worst, abs(x[0] - law.xm[0]))
        return worst
    assert worst_model_error(m) < worst_model_error(c)


def _mit_following_error(gamma, b=0.6, t_end=120.0, dt=2e-3):
    """RMS of y - ym over the last 20 s, tracking a two-tone reference with y'' = b u."""
    law = MITRuleMRAC((8.3, 21.8, 18.4), (8.3, 21.8, 18.4), gamma=gamma)
    y = v = 0.0
    errs = []
    for k in range(int(t_end / dt)):
        t = k * dt
        u = law(y, v, np.sin(0.7 * t) + 0.5 * np.sin(1.9 * t), dt)
        v += dt * b * u
        y += dt * v
        if t > t_end - 20.0:
            errs.append(y - law.ym[0])
    return float(np.sqrt(np.mean(np.square(errs))))


def test_mit_rule_adaptation_improves_model_following():
    """A weaker actuator (b = 0.6 of nominal): the MIT rule's gradient shrinks the model-following error;
    the wrong sign of gamma grows it."""
    fixed = _mit_following_error(0.0)
    assert _mit_following_error(5.0) < 0.9 * fixed
    assert _mit_following_error(-5.0) > 1.2 * fixed


def test_reference_models_must_be_stable():
    with pytest.raises(ValueError, match="Hurwitz"):
        ConventionalMRAC(A, B, C, np.zeros((1, 2)), 1.0)
    with pytest.raises(ValueError, match="Hurwitz"):
        MITRuleMRAC((1.0, 1.0, 5.0), (0, 0, 0), 1.0)


def test_hover_channels_follow_our_sign_conventions():
    ch = hover_channels(9.81)
    assert ch["north"][0][1, 2] == -9.81     # nose-up pitch decelerates northward
    assert ch["east"][0][1, 2] == 9.81       # right roll accelerates east


@pytest.fixture(scope="module")
def thrust_loss():
    return get_scenario("qballx4-mrac-thrust-loss").run()


def test_book_case_conventional_mrac_loses_least_height(thrust_loss):
    """Section 4.2, Fig. 7: 30 % thrust loss at 40 s; every MRAC beats the LQR, the C-MRAC beats them all."""
    m = thrust_loss.metrics
    assert thrust_loss.passed, [v for v in thrust_loss.verdicts if not v.passed]
    loss = {k: m[f"{k}.max_height_loss_m"] for k in ("lqr", "mit", "mrac", "m-mrac")}
    assert loss["mrac"] < loss["m-mrac"] < loss["mit"] < loss["lqr"]
    # the LQR has no integral action: its height stays low; the adaptive laws come back
    df = thrust_loss.cases["lqr"].timeseries
    assert (df["z"] - df["z_ref"]).iloc[-1] > 0.3
    df = thrust_loss.cases["mrac"].timeseries
    assert abs((df["z"] - df["z_ref"]).iloc[-1]) < 0.01


@pytest.mark.parametrize("fault,severity", [("thrust", 0.4), ("propeller", 0.12), ("propeller", 0.16)])
def test_other_faults_keep_the_ordering(fault, severity):
    r = get_scenario("qballx4-mrac-thrust-loss").run(fault=fault, severity=severity, fault_time=12.0, after=10.0)
    assert r.passed, [v for v in r.verdicts if not v.passed]
    if fault == "propeller":
        # rotor 4 is the right one: the roll imbalance pushes the LQR sideways
        assert r.metrics["lqr.max_lateral_error_m"] > 3 * r.metrics["mrac.max_lateral_error_m"]
