"""Book ch. 4 building blocks: the 4-DOF chain's modes (Table 2), orthonormal basis functions (eq. 12)
and RLS with the variable forgetting factor (eqs 19-23)."""

import numpy as np
import pytest

from afcs.design.sysid import RLS, LumpedChain, OrthonormalBasis, RLSSettings, chain_modes, fir_regressor
from afcs.design.sysid.orthonormal import allpass_realization
from afcs.errors import ParameterError

TABLE2_HZ = (4.1866, 7.8648, 11.3191, 13.1320)
TABLE2_PCT = (0.5261, 0.9883, 1.4224, 1.6502)


def test_chain_modes_are_table2_real_modes():
    f, z = chain_modes()
    assert np.allclose(f, TABLE2_HZ, atol=5e-5)
    assert np.allclose(100 * z, TABLE2_PCT, atol=5e-5)
    # the force-to-acceleration model has the same poles
    ss = LumpedChain().state_space(force_at=0, measure_at=-1)
    assert ss.nstates == 8 and ss.ninputs == 1 and ss.noutputs == 1


@pytest.mark.parametrize("blocks", [1, 2, 3])
def test_basis_is_orthonormal(blocks):
    f, z = chain_modes()
    basis = OrthonormalBasis.from_modes(f, z, dt=1 / 200, blocks=blocks)
    assert basis.size == 8 * blocks
    # lightly damped poles ring for long: 60000 samples (300 s) take the tails below 1e-10
    g = basis.gram(60000)
    assert np.max(np.abs(g - np.eye(basis.size))) < 1e-8


def test_allpass_is_all_pass():
    a, b, c, d = allpass_realization([0.9 * np.exp(0.3j), 0.9 * np.exp(-0.3j), -0.5])
    for w in np.linspace(0.01, 3.1, 25):
        q = np.exp(1j * w)
        h = c @ np.linalg.solve(q * np.eye(3) - a, b) + d
        assert abs(h[0, 0]) == pytest.approx(1.0, abs=1e-12)


def test_basis_at_the_origin_is_the_fir_delay_line():
    u = np.random.default_rng(1).standard_normal(50)
    basis = OrthonormalBasis([0.0], blocks=4)
    fir = fir_regressor(u, 5)
    assert np.allclose(basis.regressor(u), fir[:, 1:], atol=1e-12)  # B_k = q^-(k+1)


def test_bad_poles_are_refused():
    with pytest.raises(ParameterError):
        allpass_realization([1.2])
    with pytest.raises(ParameterError):
        allpass_realization([0.3 + 0.2j])  # without its conjugate


def _track(settings, theta1, theta2, n_jump=2000, n_after=2000, n_quiet=3000, noise=0.01, seed=0):
    rng = np.random.default_rng(seed)
    rls = RLS(len(theta1), settings)
    err, ptrace = [], []
    for t in range(n_jump + n_after + n_quiet):
        theta = theta1 if t < n_jump else theta2
        phi = rng.standard_normal(len(theta1)) if t < n_jump + n_after else np.zeros(len(theta1))
        rls.update(phi, phi @ theta + noise * rng.standard_normal())
        err.append(np.linalg.norm(rls.theta - theta))
        ptrace.append(np.trace(rls.p))
    return np.array(err), np.array(ptrace), rls


def test_variable_forgetting_tracks_a_jump_faster_and_does_not_wind_up():
    th1, th2 = np.array([1.0, -0.5, 0.25]), np.array([0.2, 0.8, -0.6])
    vff = RLSSettings(lambda_min=0.95, rho=100.0)
    fixed = RLSSettings(lambda_min=0.99, rho=0.0)
    e_v, p_v, _ = _track(vff, th1, th2)
    e_f, p_f, _ = _track(fixed, th1, th2)

    def settle(e, start, tol=0.05 * np.linalg.norm(th2 - th1)):
        after = e[start:start + 2000]
        return int(np.argmax(after < tol))

    t_v, t_f = settle(e_v, 2000), settle(e_f, 2000)
    assert t_v < t_f, (t_v, t_f)      # faster after the jump (measured: 160 against 291 samples)
    # in steady state the error is small, lambda -> 1: when the excitation stops P stays put
    # instead of growing as lambda^-t (measured: constant against x 1e13)
    assert p_v[-1] < 2 * p_v[3999]
    assert p_f[-1] > 1e6 * p_f[3999]


@pytest.fixture(scope="module")
def chain_frf():
    """Band-limited white noise (0-25 Hz) on mass 1, acceleration of mass 4 with 5 % measurement noise."""
    from afcs.design.sysid import frf_h1
    from afcs.scenarios.gust_4dof import chain_record

    fs = 100.0
    u, y, _ = chain_record(1800.0, fs, 0.05, seed=0)
    f, g = frf_h1(u, y, fs, nperseg=2 ** 15)
    keep = (f > 1.0) & (f < 20.0)
    return f[keep], g[keep], 1 / fs


def test_polymax_identifies_the_chain_modes(chain_frf):
    from afcs.design.sysid import stabilisation_diagram

    f, g, dt = chain_frf
    sd = stabilisation_diagram(f, g, range(2, 41), dt)
    picked = sd.select(band=(1.0, 20.0), min_orders=5)
    assert len(picked) == 4
    freq = np.array([p.frequency_hz for p in picked])
    damp = 100 * np.array([p.damping for p in picked])
    assert np.all(np.abs(freq / TABLE2_HZ - 1) < 0.005)      # the issue: within 0.5 %
    assert np.all(np.abs(damp / TABLE2_PCT - 1) < 0.20)      # and 20 % in damping
    # the markers of Table 3
    assert [p.marker for p in picked] == ["x", "x", "*", "*"]


def _least_squares_poles(f, h, order, dt):
    """The poles of PolyMAX's least-squares problem (A_na = I, one input) solved whole by SVD:
    numerator and denominator coefficients together, without reducing the numerator out."""
    omega = np.exp(1j * 2 * np.pi * f[:, None] * dt * np.arange(order + 1)[None, :])
    rows = []
    for o in range(h.shape[1]):
        blocks = [np.zeros_like(omega)] * h.shape[1]
        blocks[o] = omega
        rows.append(np.hstack(blocks + [-(omega * h[:, o, 0, None])]))
    a = np.vstack(rows)
    a = np.vstack([a.real, a.imag])
    coef = np.linalg.lstsq(a[:, :-1], -a[:, -1], rcond=None)[0]
    alpha = np.append(coef[-order:], 1.0)
    lam = np.log(np.roots(alpha[::-1]).astype(complex)) / dt
    return sorted(abs(v) / (2 * np.pi) for v in lam if v.real < 0 and v.imag > 0)


@pytest.mark.parametrize("order", [4, 8, 12])
def test_polymax_poles_are_those_of_its_least_squares_problem(chain_frf, order):
    """The reduced equations solved from the QR factor give the poles of the whole problem solved by
    SVD (formed as normal-equation products, a pole already differed by 0.9 % at order 12). Above
    that the monomial coefficients, and the mathematical poles with them, are ill-determined for
    any method: there the stabilisation diagram is what picks the modes (the test above)."""
    from afcs.design.sysid import polymax_poles

    f, g, dt = chain_frf
    ours = np.array([p.frequency_hz for p in polymax_poles(f, g, order, dt)])
    assert np.allclose(ours, _least_squares_poles(f, g, order, dt), rtol=1e-6)


def test_polymax_refuses_bad_input(chain_frf):
    from afcs.design.sysid import polymax_poles

    f, g, dt = chain_frf
    with pytest.raises(ParameterError):
        polymax_poles(f, g, 10, dt=0.05)        # 1/(2 dt) = 10 Hz: the band reaches Nyquist
    with pytest.raises(ParameterError):
        polymax_poles(f, g[:, 0, 0], 10, dt)    # not (f, outputs, inputs)


def test_fitted_models_run_as_state_space_exactly():
    from scipy import signal as sg

    from afcs.design.sysid import fit_fir, fit_ortfir
    from afcs.laws.qft import LinearFilter

    rng = np.random.default_rng(2)
    u = rng.standard_normal(4000)
    y = sg.lfilter([0.0, 0.4, 0.1], [1.0, -1.2, 0.6], u)
    basis = OrthonormalBasis.from_modes([4.0, 11.0], [0.05, 0.02], 0.01, blocks=3)
    for fit in (fit_ortfir(u, y, basis), fit_fir(u, y, 12)):
        a, b, c, d = fit.state_space()
        f = LinearFilter.from_state_space(a, b, c, d)
        assert np.max(np.abs(np.array([f(v) for v in u]) - fit.simulate(u))) < 1e-12
    assert fit_ortfir(u, y, basis).state_space()[3][0, 0] == 0.0   # an ORTFIR is strictly proper


def test_a_basis_refuses_poles_that_are_not_finite():
    import math

    from afcs.design.sysid import OrthonormalBasis
    from afcs.errors import ParameterError

    for bad in ([math.nan], [0.5, math.inf], [complex(0.2, math.nan)]):
        with pytest.raises(ParameterError, match="finite"):
            OrthonormalBasis(bad)
