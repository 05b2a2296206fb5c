"""The navigation kernels written on the error model's structure against the dense formulas they stand
for (afcs.nav.kernels): the covariance step, the transition matrix, the fix's Kalman update and the NEES."""

import math

import numpy as np
import pytest

from afcs.nav import kernels


def _state(rng):
    """A solution array somewhere on the Earth, at speed, in some attitude."""
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return np.array([rng.uniform(-1.3, 1.3), rng.uniform(-3, 3), rng.uniform(0, 12000), *rng.normal(0, 150, 3),
                     *q, 0.0])


def _covariance(rng, n=15):
    a = rng.normal(size=(n, n)) * np.logspace(-7, -1, n)
    return a @ a.T + np.diag(np.logspace(-12, -4, n))


@pytest.mark.parametrize("seed", range(6))
def test_the_structured_covariance_step_is_the_dense_one(seed):
    """propagated (Phi P Phi^T + (Phi Qd Phi^T + Qd) / 2 on Phi's diagonal sensor rows) and transition
    (I + F T + (F T)^2 / 2 with the square on F's structure) against the dense products, with Gauss-Markov
    biases (finite correlation times) and random constants, and a held height."""
    rng = np.random.default_rng(seed)
    x = _state(rng)
    acc = np.array([0.1, *rng.normal(0, 1, 3)])
    taus = np.full(6, math.inf) if seed % 2 else rng.uniform(50, 3000, 6)
    hold = seed % 3 == 0
    F = kernels.error_dynamics(x[0], x[2], x[3:6], acc[1:4] / acc[0], kernels.dcm_from_quat(x[6:10]), taus[0:3],
                               taus[3:6])
    if hold:
        F[2, :] = 0.0
        F[5, :] = 0.0
    # the structure both rely on, which F must keep
    assert np.count_nonzero(F[9:, :] - np.diag(np.diag(F))[9:, :]) == 0
    FT = F * acc[0]
    phi_dense = np.eye(15) + FT + 0.5 * (FT @ FT)
    phi = kernels.transition(x, acc, hold, taus)
    assert np.abs(phi - phi_dense).max() < 1e-15
    P = _covariance(rng)
    qd = rng.uniform(0, 1e-6, 15)
    dense = phi @ P @ phi.T + 0.5 * (phi @ np.diag(qd) @ phi.T + np.diag(qd))
    out = P.copy()
    kernels.propagated(out, phi, qd)
    assert np.abs(out - dense).max() <= 1e-13 * np.abs(dense).max()
    assert np.array_equal(out, out.T)


@pytest.mark.parametrize("seed", range(6))
def test_the_fix_update_is_the_joseph_form_on_h_i_0(seed):
    """kalman_fix against kalman with H = [I 0] (a position and velocity fix): the same correction, NIS and
    covariance, to rounding; a covariance whose fix block is singular goes the general way (and fails as it
    does)."""
    rng = np.random.default_rng(seed)
    P = _covariance(rng)
    R = np.diag(rng.uniform(1e-14, 1.0, 6))
    if seed % 2:
        a = rng.normal(size=(6, 6))
        R = a @ a.T + np.eye(6) * 1e-3          # a full noise covariance too
    z = rng.normal(size=6) * np.sqrt(np.diag(P)[:6] + np.diag(R))
    H = np.zeros((6, 15))
    H[:, :6] = np.eye(6)
    p1, p2 = P.copy(), P.copy()
    dx1, nis1 = kernels.kalman(p1, z, H, R)
    dx2, nis2 = kernels.kalman_fix(p2, z, R)
    assert np.abs(dx2 - dx1).max() <= 1e-11 * np.abs(dx1).max()
    assert nis2 == pytest.approx(nis1, rel=1e-11)
    assert np.abs(p2 - p1).max() <= 1e-11 * np.abs(p1).max()
    assert np.array_equal(p2, p2.T)
    # the fix block singular (an exact fix of a state known exactly): the solve's way, its error
    P0, R0 = P.copy(), np.zeros((6, 6))
    P0[0, :], P0[:, 0] = 0.0, 0.0
    for update in (lambda p: kernels.kalman(p, z, H, R0), lambda p: kernels.kalman_fix(p, z, R0)):
        with pytest.raises(np.linalg.LinAlgError):
            update(P0.copy())


def test_nees_by_cholesky_is_the_solves():
    """nees by the Cholesky factor against e^T P^-1 e by a solve; a P not positive definite by the solve."""
    rng = np.random.default_rng(1)
    for _ in range(20):
        P, e = _covariance(rng), rng.normal(size=15) * 1e-3
        assert kernels.nees(e, P) == pytest.approx(e @ np.linalg.solve(P, e), rel=1e-9)
    P = np.diag([1.0, -1.0, 2.0])
    assert kernels.nees(np.array([1.0, 1.0, 1.0]), P) == pytest.approx(1.0 - 1.0 + 0.5)


def test_the_history_is_read_between_its_rows():
    """history_at against LooseEKF._at's interpolation: the current solution at or after the newest row,
    linear between rows across the ring's wrap, nothing older than the oldest row kept."""
    hist = np.zeros((5, 7))
    x = np.arange(11.0) + 100.0
    n = 8                                   # rows 3..7 kept, the ring wrapped
    for r in range(n):
        hist[r % 5] = [0.1 * r, *(np.arange(6.0) + r)]
    assert np.array_equal(kernels.history_at(hist, n, 0.1 * 7, x), x[0:6])
    assert np.array_equal(kernels.history_at(hist, n, 0.9, x), x[0:6])
    got = kernels.history_at(hist, n, 0.55, x)
    assert got == pytest.approx(np.arange(6.0) + 5.5)
    got = kernels.history_at(hist, n, 0.31, x)
    assert got == pytest.approx(np.arange(6.0) + 3.1)
    assert len(kernels.history_at(hist, n, 0.3, x)) == 0
    assert np.array_equal(kernels.history_at(hist, 0, 0.0, x), x[0:6])
