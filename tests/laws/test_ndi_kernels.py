"""The compiled effector bounds of the fault-tolerant laws (afcs.laws.ndi_kernels) against the NumPy
expressions they replaced: bit for bit the same."""

import numpy as np

from afcs.laws.ndi_kernels import effector_bounds


def _bounds(lower, upper, rate, power, pos, is_eng, engine_out, limits, enables, idle, tmax, window, engine_window):
    """The interpreted bounds, as afcs.laws.ndi._FlightPathFTC._limits computed them."""
    lo, hi = lower.copy(), upper.copy()
    for k, lim in limits:
        lo[k], hi[k] = max(lo[k], -lim), min(hi[k], lim)
    avail = power > 0.0
    for k, value in enables:
        if value < 0.5:
            avail[k] = False
    step = rate * np.maximum(power, 0.0) * window
    lo[is_eng], hi[is_eng] = idle * tmax, tmax
    step[is_eng] = rate[is_eng] * tmax * engine_window
    avail[is_eng] = ~engine_out[is_eng]
    return np.maximum(lo, pos - step), np.minimum(hi, pos + step), avail


def test_effector_bounds_are_the_interpreted_ones_bit_for_bit():
    rng = np.random.default_rng(5)
    n = 19
    is_eng = np.zeros(n, bool)
    is_eng[15:] = True
    lower = -rng.uniform(0.1, 0.5, n)
    upper = rng.uniform(0.1, 0.5, n)
    rate = rng.uniform(0.01, 1.2, n)
    lim_k, en_k = np.array([9, 10], dtype=np.int64), np.array([0, 3], dtype=np.int64)
    lo, hi, avail = np.empty(n), np.empty(n), np.empty(n, bool)
    for _ in range(3000):
        power = np.where(rng.uniform(size=n) < 0.1, rng.choice([0.0, 0.5], n), 1.0)
        pos = rng.normal(size=n) * 0.2
        pos[15:] = rng.uniform(1e4, 2e5, 4)
        engine_out = rng.uniform(size=n) < 0.1
        lim_v, en_v = rng.uniform(0.05, 0.6, 2), rng.choice([0.0, 1.0], 2)
        tmax = rng.uniform(1e5, 2.5e5)
        ref = _bounds(lower, upper, rate, power, pos, is_eng, engine_out, zip(lim_k, lim_v), zip(en_k, en_v),
                      0.05, tmax, 0.1, 0.5)
        effector_bounds(lower, upper, rate, power, pos, is_eng, engine_out, lim_k, lim_v, en_k, en_v, 0.05, tmax,
                        0.1, 0.5, lo, hi, avail)
        assert lo.tobytes() == ref[0].tobytes() and hi.tobytes() == ref[1].tobytes()
        assert (avail == ref[2]).all()
