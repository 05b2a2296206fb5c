"""The compiled passes of the fault-tolerant laws (afcs.laws.ndi_kernels) against the NumPy expressions they
replaced: bit for bit the same."""

import numpy as np

from afcs.laws.ndi_kernels import effector_bounds


def _bounds(lower, upper, rate, power, pos, is_eng, engine_out, limits, enables, idle, tmax, window, engine_window):
    """The interpreted bounds, as afcs.laws.ndi._FlightPathFTC computed them before its compiled effector pass."""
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


def _interpreted_effector_step(mon, vals, n, surf, eng, power_k, limit_k, enable_k, stab, elev, cmd, spool, lever,
                               timer, engine_out, a_spool, spool_step, tmax, dt, const, is_eng, idle, window,
                               engine_window):
    """The effector pass as afcs.laws.ndi._FlightPathFTC.step computed it in NumPy (before effector_step)."""
    pos = vals[:n].copy()
    power = np.ones(n)
    o = n
    power[power_k] = vals[o:o + len(power_k)]
    o += len(power_k)
    lim_v = vals[o:o + len(limit_k)]
    en_v = vals[o + len(limit_k):o + len(limit_k) + len(enable_k)]
    failed_s = mon.update(cmd[surf], pos[surf], power[surf])
    failed = np.zeros(n, bool)
    failed[surf] = failed_s
    spool[:] = spool + np.minimum(np.maximum(a_spool * (lever - spool), -spool_step), spool_step)
    est = pos.copy()
    est[surf] = mon.expected
    est[eng] = tmax * (idle + (1.0 - idle) * spool)
    lo, hi, avail = _bounds(const[0], const[1], const[2], power, est, is_eng, engine_out, zip(limit_k, lim_v),
                            zip(enable_k, en_v), idle, tmax, window, engine_window)
    for j, k in enumerate(eng):
        short = est[k] - pos[k] > 0.25 * tmax
        timer[j] = timer[j] + dt if short else 0.0
        if timer[j] >= 1.0:
            engine_out[k] = True
        if engine_out[k]:
            avail[k] = False
    avail &= ~failed
    stab_failed, elevator_left = bool(failed[stab].any()), bool(avail[elev].any())
    est[engine_out] = pos[engine_out]
    return (pos, power, est, lo, hi, avail, failed), (stab_failed, elevator_left, int(avail[eng].sum()))


def test_the_effector_pass_is_the_interpreted_one_bit_for_bit():
    """effector_step (the monitor, the spools, the bounds, the engines out in one pass) against the NumPy
    expressions it replaced, on two monitors stepped alike: surfaces that stop following their commands
    (found failed, a stabiliser among them), engines that fall short of their spools (found out), power
    shares and lockouts that come and go, NaN positions; the effectors in a shuffled order (a surface's
    or an engine's index is not its place among its kind)."""
    from afcs.fdd.effectors import EffectorMonitor, MonitorSettings
    from afcs.laws.ndi_kernels import effector_step

    rng = np.random.default_rng(11)
    n, ns = 19, 15
    order = rng.permutation(n)
    surf, eng = order[:ns], order[ns:]
    stab, elev = surf[[14]], surf[[4, 5, 6, 7]]
    is_eng = np.zeros(n, bool)
    is_eng[eng] = True
    const = np.vstack([-rng.uniform(0.1, 0.5, n), rng.uniform(0.1, 0.5, n), rng.uniform(0.01, 1.2, n)])
    power_k, limit_k, enable_k = np.array([0, 1, 4, 5, 8, 14]), np.array([9, 10]), np.array([0, 3])
    dt, tmax, idle = 0.025, 2.0e5, 0.05
    sets = [MonitorSettings(threshold=0.01, confirm=0.3, delay=0.05)] * (ns - 1) + [MonitorSettings(threshold=0.002)]
    lag, rate = rng.uniform(5, 20, ns), rng.uniform(0.02, 1.0, ns)
    mons = [EffectorMonitor(lag, rate, dt, sets) for _ in range(2)]
    start = rng.normal(size=ns) * 0.05
    for mon in mons:
        mon.reset(start)
    state = [(rng.uniform(0.3, 0.6, 4), np.zeros(4), np.zeros(n, bool)) for _ in range(2)]
    state[1] = tuple(a.copy() for a in state[0])
    stuck = rng.normal(size=ns) * 0.05
    thrust = np.full(4, 1.0e5)
    found = {"failed": 0, "out": 0, "stab": 0}
    for k in range(2000):
        cmd = np.empty(n)
        cmd[surf], cmd[eng] = rng.normal(size=ns) * 0.1, rng.uniform(1e4, 2e5, 4)
        lever = rng.uniform(0.0, 1.0, 4)
        pos = cmd.copy()
        pos[surf] = np.where(np.arange(ns) % 5 == k // 400, stuck, cmd[surf] + rng.normal(size=ns) * 1e-3)
        thrust = np.where(np.arange(4) == 2, 0.0, thrust + rng.normal(size=4) * 1e3) if k > 600 else thrust
        pos[eng] = thrust
        if k % 97 == 0:
            pos[surf[3]] = np.nan
        vals = np.concatenate([pos, np.where(rng.uniform(size=6) < 0.05, 0.0, 1.0), rng.uniform(0.05, 0.6, 2),
                               rng.choice([0.0, 1.0], 2)])
        spool, timer, out = state[0]
        ref, flags = _interpreted_effector_step(mons[0], vals, n, surf, eng, power_k, limit_k, enable_k, stab, elev,
                                                cmd, spool, lever, timer, out, 0.3, 0.1 * dt, tmax, dt, const,
                                                is_eng, idle, 0.1, 0.5)
        spool, timer, out = state[1]
        got = tuple(np.empty(n) for _ in range(5)) + (np.empty(n, bool), np.empty(n, bool))
        mon = mons[1]
        mk, mdt, mt = mon.begin_step()
        mk, *flags2 = effector_step(vals, surf, eng, power_k, limit_k, enable_k, stab, elev, cmd, spool, lever,
                                    timer, out, 0.3, 0.1 * dt, tmax, dt, mon.arrays(), mk, mdt, mt, const, is_eng,
                                    idle, 0.1, 0.5, *got)
        mon.end_step(mk)
        for a, b in zip(ref, got):
            assert a.tobytes() == b.tobytes(), k
        assert tuple(flags2) == flags, k
        for a, b in zip(state[0], state[1]):
            assert a.tobytes() == b.tobytes(), k
        assert mons[0].expected.tobytes() == mon.expected.tobytes() and mons[0]._k == mon._k
        assert np.array_equal(mons[0].failed_at, mon.failed_at, equal_nan=True) and mons[0].t == mon.t
        found["failed"] = max(found["failed"], int(ref[6].sum()))
        found["out"] = max(found["out"], int(state[0][2].sum()))
        found["stab"] |= flags[0]
    # the cases were there to be compared: surfaces found failed, a stabiliser among them, an engine out
    assert found["failed"] >= 3 and found["out"] >= 1 and found["stab"]


def test_the_allocation_problem_is_the_interpreted_one_bit_for_bit():
    """allocation_problem (the available effectors' problem about the inversion's base) against the NumPy
    fancy indexing it replaced."""
    from afcs.laws.ndi_kernels import allocation_problem

    rng = np.random.default_rng(12)
    n = 19
    is_eng = np.zeros(n, bool)
    is_eng[15:] = True
    pref, pref_free = rng.normal(size=n), rng.uniform(size=n) < 0.5
    effort = rng.uniform(0.1, 2.0, n)
    for k in range(500):
        avail = rng.uniform(size=n) < (0.0 if k == 0 else 0.8)
        est, base, lo, hi = (rng.normal(size=n) for _ in range(4))
        B = rng.normal(size=(4, n))
        share = rng.uniform(1e4, 2e5)
        free = np.flatnonzero(avail)
        p = np.where(pref_free[free], est[free], pref[free])
        p[is_eng[free]] = share
        ref = (free, B[:, free], lo[free] - base[free], hi[free] - base[free], p - base[free], effort[free])
        got = allocation_problem(avail, est, base, lo, hi, B, pref, pref_free, is_eng, effort, share)
        for a, b in zip(ref, got):
            # the same layout too (the "rpi" allocation's BLAS products sum by it)
            assert a.shape == b.shape and a.flags.f_contiguous == b.flags.f_contiguous, k
            assert a.flags.c_contiguous == b.flags.c_contiguous and a.tobytes("A") == b.tobytes("A"), k


def _interpreted_effectiveness(theta, surf, eng, qs, n):
    """The effectiveness as afcs.laws.ndi._FlightPathFTC._effectiveness built it in NumPy before the kernel."""
    ns = len(surf)
    B = np.zeros((4, n))
    B[0:3, surf] = theta[6:6 + ns, 3:6].T
    B[0:3, eng] = theta[6 + ns:, 3:6].T / qs
    B[3, eng] = 1.0 / qs
    return B


def _interpreted_adaptive_inversion(theta, projected, J, nu, om, ref, alpha, beta, vt, span, chord, pos, surf, eng,
                                    reg, avail, qs, t_cmd):
    """ANDI's inversion as afcs.laws.ndi.AdaptiveNDI._inversion computed it in NumPy before the kernel."""
    n = len(pos)
    c_req = (J @ nu + np.cross(om, J @ om)) / ref
    phi = np.concatenate([(1.0, alpha, beta, om[0] * span / (2 * vt), om[1] * chord / (2 * vt),
                           om[2] * span / (2 * vt)), pos[surf], pos[eng] / qs])
    B_id = _interpreted_effectiveness(theta, surf, eng, qs, n)
    B = _interpreted_effectiveness(projected, surf, eng, qs, n)
    mask = np.ones(len(phi), bool)
    mask[reg[avail]] = False
    c_rest = phi[mask] @ theta[mask, 3:6] + (B_id[0:3, avail] - B[0:3, avail]) @ pos[avail]
    return B, np.concatenate([c_req - c_rest, [t_cmd / qs]])


def test_the_effectiveness_and_andi_s_inversion_are_the_interpreted_ones():
    """The effectiveness bit for bit; ANDI's inversion (J nu + om x J om, the regression of what is not free,
    the two models' difference at the free effectors) to rounding: NumPy's products go through BLAS, whose
    sums run in another order."""
    from afcs.laws.ndi_kernels import adaptive_inversion, effectiveness

    rng = np.random.default_rng(13)
    ns, ne = 15, 4
    n = ns + ne
    order = rng.permutation(n)                 # shuffled: an effector's index is not its regressor's place
    surf, eng = order[:ns], order[ns:]
    reg = np.empty(n, np.int64)
    reg[surf], reg[eng] = 6 + np.arange(ns), 6 + ns + np.arange(ne)
    J = np.array([[2.4e7, 0.0, -1.2e6], [0.0, 4.5e7, 0.0], [-1.2e6, 0.0, 6.7e7]])
    for k in range(300):
        theta = rng.normal(size=(6 + n, 6))
        projected = np.where(rng.uniform(size=theta.shape) < 0.8, theta, 0.0)
        projected.flags.writeable = False      # as the law's projection is
        qs = rng.uniform(1e5, 5e6)
        B = np.zeros((4, n))
        effectiveness(theta, surf, eng, qs, B)
        assert B.tobytes() == _interpreted_effectiveness(theta, surf, eng, qs, n).tobytes()
        nu, om = rng.normal(size=3) * 0.1, rng.normal(size=3) * 0.1
        ref = qs * np.array([59.6, 8.3, 59.6])
        pos = np.concatenate([rng.normal(size=ns) * 0.2, rng.uniform(1e4, 2e5, ne)])
        avail = rng.uniform(size=n) < (1.0 if k == 0 else 0.7)
        args = (theta, projected, J, nu, om, ref, rng.normal() * 0.1, rng.normal() * 0.05, rng.uniform(30, 150),
                59.6, 8.3, pos, surf, eng, reg, avail, qs, rng.uniform(1e5, 8e5))
        got, ref_ = adaptive_inversion(*args), _interpreted_adaptive_inversion(*args)
        assert got[0].tobytes() == ref_[0].tobytes()
        scale = np.abs(ref_[1]).max()
        assert np.abs(got[1] - ref_[1]).max() <= 1e-14 * scale, k
