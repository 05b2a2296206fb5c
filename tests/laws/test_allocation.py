"""Control allocation: demands met within bounds, priorities when they cannot be, the shortfall reported."""

import numpy as np
import pytest
from scipy.optimize import lsq_linear

from afcs.errors import ParameterError
from afcs.laws.allocation import METHODS, Allocator

PRIORITIES = [(0, 2), (1,), (3,)]


def _problem(seed, n=15, scale=1.0):
    rng = np.random.default_rng(seed)
    B = rng.normal(size=(4, n))
    lo = -rng.uniform(0.1, 0.5, n)
    hi = rng.uniform(0.1, 0.5, n)
    v = rng.normal(size=4) * scale
    return B, v, lo, hi


@pytest.mark.parametrize("method", METHODS)
def test_an_attainable_demand_is_met_within_the_bounds(method):
    a = Allocator(method, PRIORITIES)
    for seed in range(20):
        B, _, lo, hi = _problem(seed)
        u_true = np.random.default_rng(100 + seed).uniform(lo * 0.7, hi * 0.7)
        v = B @ u_true                         # attainable by construction
        r = a.solve(B, v, lo, hi)
        assert np.all(r.u >= lo - 1e-12) and np.all(r.u <= hi + 1e-12)
        assert np.abs(r.shortfall).max() < 1e-4 * (1 + np.abs(v).max())


def test_qp_gives_each_priority_its_best_given_the_ones_before():
    a = Allocator("qp", PRIORITIES)
    for seed in range(20):
        B, v, lo, hi = _problem(seed, scale=8.0)       # far beyond the bounds
        r = a.solve(B, v, lo, hi)
        assert np.all(r.u >= lo - 1e-12) and np.all(r.u <= hi + 1e-12)
        assert np.allclose(r.shortfall, v - B @ r.u)
        # the first group's error is the best any allocation could do for it alone (found independently)
        top = [0, 2]
        best = lsq_linear(B[top], v[top], bounds=(lo, hi), tol=1e-14)
        assert np.sum(r.shortfall[top] ** 2) <= 2 * best.cost * (1 + 1e-3) + 1e-9     # to the solvers' tolerances


def test_rpi_keeps_the_first_group_and_gives_up_the_others_first():
    a = Allocator("rpi", PRIORITIES)
    B = np.array([[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [1.0, 1.0, 0.0], [0.2, 0.2, 1.0]])
    lo, hi = -np.ones(3), np.ones(3)
    v = np.array([0.5, 3.0, 0.5, 3.0])                 # pitch and thrust impossible, roll/yaw easy
    r = a.solve(B, v, lo, hi)
    assert abs(r.shortfall[0]) < 1e-9 and abs(r.shortfall[2]) < 1e-9
    assert abs(r.shortfall[1]) > 0.5


def test_preferred_positions_take_the_freedom_left():
    a = Allocator("qp", [(0,)])
    B = np.array([[1.0, 1.0]])
    r = a.solve(B, np.array([0.4]), -np.ones(2), np.ones(2), preferred=np.array([0.4, 0.0]),
                effort=np.array([1.0, 1.0]))
    assert r.u == pytest.approx([0.4, 0.0], abs=1e-3)


def test_bad_configuration_is_refused():
    with pytest.raises(ParameterError, match="method"):
        Allocator("lp", PRIORITIES)
    with pytest.raises(ParameterError, match="once"):
        Allocator("qp", [(0, 1), (1,)])
    a = Allocator("qp", PRIORITIES)
    with pytest.raises(ParameterError, match="sizes"):
        a.solve(np.zeros((3, 4)), np.zeros(3), np.zeros(4), np.ones(4))


def test_qp_gives_the_second_group_its_best_with_the_first_held():
    """The cascade's held rows: the second group's error is no worse than that of any allocation within
    the bounds that keeps the first group's attained values (one found independently, by SLSQP; its
    flag aside, it is checked to keep them), to the solvers' tolerances as above."""
    from scipy.optimize import minimize

    a = Allocator("qp", PRIORITIES)
    for seed in range(8):
        B, v, lo, hi = _problem(seed, n=8, scale=3.0)
        r = a.solve(B, v, lo, hi)
        top, held = [0, 2], r.attained[[0, 2]]
        best = minimize(lambda u: float(np.sum((B[1] @ u - v[1]) ** 2)), 0.5 * (lo + hi), method="SLSQP",
                        bounds=list(zip(lo, hi)), constraints={"type": "eq", "fun": lambda u: B[top] @ u - held},
                        options={"ftol": 1e-14, "maxiter": 500})
        assert np.abs(B[top] @ best.x - held).max() < 1e-9
        assert np.all(best.x >= lo - 1e-12) and np.all(best.x <= hi + 1e-12)
        assert r.shortfall[1] ** 2 <= best.fun * (1 + 1e-3) + 1e-9


def test_axis_weights_keep_an_attainable_demand_met():
    a = Allocator("qp", PRIORITIES, axis_weights=[2.0, 0.5, 1.0, 3.0])
    for seed in range(10):
        B, _, lo, hi = _problem(seed)
        v = B @ np.random.default_rng(200 + seed).uniform(lo * 0.7, hi * 0.7)
        r = a.solve(B, v, lo, hi)
        assert np.all(r.u >= lo) and np.all(r.u <= hi)
        assert np.abs(r.shortfall).max() < 1e-4 * (1 + np.abs(v).max())


def test_a_copied_allocator_solves_as_the_original():
    """The compiled method's workspace is made anew in a copy (copied, its views would be stale)."""
    import copy
    import pickle

    a = Allocator("qp", PRIORITIES)
    B, v, lo, hi = _problem(3, scale=8.0)
    a.solve(B, v, lo, hi)
    copies = [copy.deepcopy(a), pickle.loads(pickle.dumps(a))]
    for seed in (4, 5):
        B, v, lo, hi = _problem(seed, scale=4.0)
        want = a.solve(B, v, lo, hi).u
        for b in copies:
            assert np.array_equal(b.solve(B, v, lo, hi).u, want)


def test_preferred_positions_and_efforts_of_another_size_are_refused():
    a = Allocator("qp", PRIORITIES)
    B, v, lo, hi = _problem(1)
    with pytest.raises(ParameterError, match="preferred"):
        a.solve(B, v, lo, hi, preferred=np.zeros(14))
    with pytest.raises(ParameterError, match="effort"):
        a.solve(B, v, lo, hi, effort=np.ones(16))
