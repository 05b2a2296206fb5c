"""Compiled per-step arithmetic of the fault-tolerant laws (:mod:`afcs.laws.ndi`, :func:`afcs.jit.jit`).

The laws step at 40 Hz over some twenty effectors; where each effector is,
what it may do and which are out, and the allocation's problem over those
left, were some forty small array operations a step in the interpreter,
about a microsecond each. :func:`effector_step` (the effector monitor, the
engines' spool models, :func:`effector_bounds`, the engines found out),
:func:`allocation_problem` and :func:`effectiveness` compute them in one
pass each, in the same order of evaluation as the NumPy expressions they
replace, so that the results are bit for bit the same.
:func:`adaptive_inversion` (ANDI's inversion) replaces NumPy's BLAS
products by loops: its results equal theirs to rounding. Imported on first
use (numba is not loaded to list the scenarios).
"""

from __future__ import annotations

import numpy as np

from ..fdd.kernels import monitor_update
from ..jit import jit, maximum, minimum


@jit
def effector_bounds(lower, upper, rate, power, pos, is_eng, engine_out, limit_idx, limit_val, enable_idx,
                    enable_val, idle, tmax, window, engine_window, lo, hi, avail):
    """Travel and rate bounds of every effector about `pos`, and its availability, into `lo`, `hi`, `avail`.

    Parameters
    ----------
    lower, upper : numpy.ndarray
        Travel of each effector, rad (engines: replaced by ``idle tmax .. tmax``).
    rate : numpy.ndarray
        Nominal rates, rad/s (engines: fraction of the maximum thrust per s).
    power : numpy.ndarray
        Share of hydraulic power left (0..1); an effector without any is unavailable.
    pos : numpy.ndarray
        Positions the rate windows are about (rad; engines N).
    is_eng, engine_out : numpy.ndarray of bool
        Engines, and engines found out.
    limit_idx, limit_val : numpy.ndarray
        Effectors with a symmetric travel limit, and the limits (rad).
    enable_idx, enable_val : numpy.ndarray
        Effectors with a lockout signal, and its values (below 0.5: locked).
    idle : float
        Flight idle as a fraction of the maximum thrust.
    tmax : float
        One engine's maximum thrust now, N.
    window, engine_window : float
        How far (s) the rates let a surface, an engine move within one allocation.
    lo, hi : numpy.ndarray
        Out: the bounds.
    avail : numpy.ndarray of bool
        Out: the availability.
    """
    n = lower.shape[0]
    for i in range(n):
        lo[i], hi[i] = lower[i], upper[i]
        avail[i] = power[i] > 0.0
    for j in range(limit_idx.shape[0]):
        k, lim = limit_idx[j], limit_val[j]
        m = -lim
        lo[k] = m if m > lo[k] else lo[k]              # Python's max(lo, -lim), min(hi, lim)
        hi[k] = lim if lim < hi[k] else hi[k]
    for j in range(enable_idx.shape[0]):
        if enable_val[j] < 0.5:
            avail[enable_idx[j]] = False
    for i in range(n):
        if is_eng[i]:
            lo[i], hi[i] = idle * tmax, tmax
            step = rate[i] * tmax * engine_window
            avail[i] = not engine_out[i]
        else:
            p = power[i]
            p = maximum(p, 0.0)
            step = rate[i] * p * window
        lo[i] = maximum(lo[i], pos[i] - step)
        hi[i] = minimum(hi[i], pos[i] + step)


@jit
def effector_step(vals, surf, eng, power_k, limit_k, enable_k, stab, elev, cmd, spool, lever, engine_timer, engine_out,
                  a_spool, spool_step, tmax, dt, monitor, mon_k, mon_dt, mon_t, const, is_eng, idle, window,
                  engine_window, pos, power, est, lo, hi, avail, failed):
    """Where each effector is and what it may do this step: the monitor, the spools, the bounds, the engines out.

    One pass of what the fault-tolerant step did in a dozen array operations, in the same order of
    evaluation, so that the results are bit for bit theirs.

    Parameters
    ----------
    vals : numpy.ndarray
        The measured positions (one an effector, rad; engines N), then the power shares of `power_k`, the
        travel limits of `limit_k` (rad) and the lockout signals of `enable_k`, in that order.
    surf, eng, stab, elev : numpy.ndarray of int
        Indices of the surfaces, the engines, the stabilisers and the elevators among the effectors.
    power_k, limit_k, enable_k : numpy.ndarray of int
        Effectors with a power share, a travel limit, a lockout signal.
    cmd : numpy.ndarray
        The commands sent last step, one an effector (rad; engines N).
    spool : numpy.ndarray
        In and out: each engine's spool (0..1).
    lever : numpy.ndarray
        Each engine's lever (0..1).
    engine_timer : numpy.ndarray
        In and out: how long each engine has given a quarter of its maximum less than its spool says, s.
    engine_out : numpy.ndarray of bool
        In and out: the engines found out (latched), one an effector.
    a_spool, spool_step : float
        The spool's lag as a step's share, and its rate limit over a step (0..1).
    tmax : float
        One engine's maximum thrust now, N.
    dt : float
        The law's step, s.
    monitor : tuple
        The effector monitor's arrays, as :meth:`afcs.fdd.effectors.EffectorMonitor.arrays` gives them.
    mon_k, mon_dt, mon_t : int, float, float
        Its history row written last, its step (s) and the time of this step (s).
    const : numpy.ndarray
        3 x effectors: travel lower and upper bounds (rad), nominal rates.
    is_eng : numpy.ndarray of bool
        Engines among the effectors.
    idle, window, engine_window : float
        Flight idle (fraction of the maximum thrust); how far (s) the rates let a surface, an engine move.
    pos, power, est, lo, hi, avail, failed : numpy.ndarray
        Out, one an effector: measured positions, power shares, the positions the law's models say
        (surfaces: the monitor's actuator models; engines: the spool models, or where they are measured
        once out), the allocation's bounds, the availability and the surfaces the monitor found failed.

    Returns
    -------
    mon_k : int
        The monitor's new history row.
    stab_failed : bool
        Whether a stabiliser is among the failed.
    elevator_left : bool
        Whether an elevator is available.
    engines : int
        The engines available.
    """
    n = pos.shape[0]
    ns = surf.shape[0]
    for i in range(n):
        pos[i] = vals[i]
        power[i] = 1.0
    o = n
    for j in range(power_k.shape[0]):
        power[power_k[j]] = vals[o + j]
    o += power_k.shape[0]
    limit_v = vals[o:o + limit_k.shape[0]]
    o += limit_k.shape[0]
    enable_v = vals[o:o + enable_k.shape[0]]
    c_s, p_s, w_s = np.empty(ns), np.empty(ns), np.empty(ns)
    for j in range(ns):
        c_s[j], p_s[j], w_s[j] = cmd[surf[j]], pos[surf[j]], power[surf[j]]
    rate_dt, a, expected, hist, lag_steps, threshold, timer, confirm_eps, failed_s, failed_at = monitor
    mon_k = monitor_update(c_s, p_s, w_s, rate_dt, a, expected, hist, mon_k, lag_steps, threshold, timer, mon_dt,
                           confirm_eps, failed_s, failed_at, mon_t)
    for i in range(n):
        failed[i] = False
        est[i] = pos[i]
    for j in range(ns):
        failed[surf[j]] = failed_s[j]
        est[surf[j]] = expected[j]
    # the spools: lagged towards the levers, rate limited
    for j in range(eng.shape[0]):
        step = minimum(maximum(a_spool * (lever[j] - spool[j]), -spool_step), spool_step)
        spool[j] = spool[j] + step
        est[eng[j]] = tmax * (idle + (1.0 - idle) * spool[j])
    effector_bounds(const[0], const[1], const[2], power, est, is_eng, engine_out, limit_k, limit_v, enable_k,
                    enable_v, idle, tmax, window, engine_window, lo, hi, avail)
    for i in range(n):
        avail[i] = avail[i] and not failed[i]
    # an engine that gives a quarter of its maximum thrust less than its spool model for a second is out,
    # and is then where it is measured (the monitor fails surfaces only: an engine's availability is final)
    engines = 0
    for j in range(eng.shape[0]):
        k = eng[j]
        short = est[k] - pos[k] > 0.25 * tmax
        engine_timer[j] = engine_timer[j] + dt if short else 0.0
        if engine_timer[j] >= 1.0:
            engine_out[k] = True
        if engine_out[k]:
            avail[k] = False
            est[k] = pos[k]
        if avail[k]:
            engines += 1
    stab_failed = False
    for j in range(stab.shape[0]):
        stab_failed = stab_failed or failed[stab[j]]
    elevator_left = False
    for j in range(elev.shape[0]):
        elevator_left = elevator_left or avail[elev[j]]
    return mon_k, stab_failed, elevator_left, engines


@jit
def allocation_problem(avail, est, base, lo, hi, B, pref, pref_free, is_eng, effort, thrust_share):
    """The allocation's problem over the available effectors, each about the inversion's `base`.

    Parameters
    ----------
    avail : numpy.ndarray of bool
        The effectors the allocation may move.
    est, base, lo, hi : numpy.ndarray
        One an effector: where the law's models put it, the inversion's base (the solution is
        ``base + u``), the bounds (rad; engines N).
    B : numpy.ndarray
        The control effectiveness, virtual controls x effectors.
    pref : numpy.ndarray
        Preferred positions; those of `pref_free` prefer where they are (`est`), the engines
        `thrust_share` each.
    pref_free, is_eng : numpy.ndarray of bool
    effort : numpy.ndarray
        Each effector's weight in the allocation's effort.
    thrust_share : float
        The thrust wanted over the engines available, N.

    Returns
    -------
    free : numpy.ndarray of int
        The available effectors' indices.
    B_free, lower, upper, preferred, effort_free : numpy.ndarray
        :meth:`afcs.laws.allocation.Allocator.solve`'s arguments over them, about `base` (`B_free`
        column-major, as NumPy's ``B[:, free]``).
    """
    n = avail.shape[0]
    nf = 0
    for i in range(n):
        if avail[i]:
            nf += 1
    free = np.empty(nf, np.int64)
    j = 0
    for i in range(n):
        if avail[i]:
            free[j] = i
            j += 1
    rows = B.shape[0]
    # column-major, as NumPy's B[:, free] is: the "rpi" allocation's BLAS products sum by the layout
    B_t = np.empty((nf, rows))
    lower, upper, preferred, effort_free = np.empty(nf), np.empty(nf), np.empty(nf), np.empty(nf)
    for j in range(nf):
        k = free[j]
        for r in range(rows):
            B_t[j, r] = B[r, k]
        b = base[k]
        lower[j] = lo[k] - b
        upper[j] = hi[k] - b
        p = est[k] if pref_free[k] else pref[k]
        if is_eng[k]:
            p = thrust_share
        preferred[j] = p - b
        effort_free[j] = effort[k]
    return free, B_t.T, lower, upper, preferred, effort_free


@jit
def effectiveness(theta, surf, eng, qs, B):
    """The control effectiveness of model `theta` into `B` (4 x effectors, zeros elsewhere): each surface's
    Cl, Cm, Cn per rad, each engine's per N over ``qbar S`` (`qs`, N), and the thrust as a coefficient
    (``1 / qs`` per N), so that the four rows weigh alike.

    `theta` is the model's (6 + surfaces + engines) x 6 regression, its outputs' columns 3-5 the moments.
    """
    ns = surf.shape[0]
    for c in range(3):
        for j in range(ns):
            B[c, surf[j]] = theta[6 + j, 3 + c]
        for j in range(eng.shape[0]):
            B[c, eng[j]] = theta[6 + ns + j, 3 + c] / qs
    for j in range(eng.shape[0]):
        B[3, eng[j]] = 1.0 / qs


@jit
def adaptive_inversion(theta, projected, J, nu, om, ref, alpha, beta, vt, span, chord, pos, surf, eng, reg, avail, qs,
                       t_cmd):
    """ANDI's allocation problem: the inversion of the identified model (:class:`afcs.laws.ndi.AdaptiveNDI`).

    Parameters
    ----------
    theta, projected : numpy.ndarray
        The identified model, and its projection on what damage can do to the controls (the allocation's
        sensitivities), each (6 + surfaces + engines) x 6.
    J : numpy.ndarray
        Inertia, kg m^2 (3 x 3).
    nu, om : numpy.ndarray
        Wanted angular accelerations (rad/s^2) and the body rates (rad/s).
    ref : numpy.ndarray
        ``qbar S (b, c, b)``, N m.
    alpha, beta, vt : float
        Angles of attack and sideslip (rad), true airspeed (m/s, at least 30).
    span, chord : float
        m.
    pos : numpy.ndarray
        Each effector's measured position (rad; engines N).
    surf, eng, reg : numpy.ndarray of int
        The surfaces and engines among the effectors, and each effector's regressor.
    avail : numpy.ndarray of bool
        The effectors the allocation may move.
    qs : float
        ``qbar S``, N.
    t_cmd : float
        The thrust wanted, N.

    Returns
    -------
    B : numpy.ndarray
        4 x effectors, :func:`effectiveness` of `projected`.
    v : numpy.ndarray
        4: the moment coefficients wanted less what the effectors that are not free, the state and the
        free effectors' difference between the two models give at their positions; the thrust.
    """
    n = pos.shape[0]
    ns = surf.shape[0]
    # the moment coefficients wanted: J nu + om x J om over the reference
    jn, jo = np.empty(3), np.empty(3)
    for i in range(3):
        jn[i] = J[i, 0] * nu[0] + J[i, 1] * nu[1] + J[i, 2] * nu[2]
        jo[i] = J[i, 0] * om[0] + J[i, 1] * om[1] + J[i, 2] * om[2]
    c_req = np.empty(3)
    c_req[0] = (jn[0] + (om[1] * jo[2] - om[2] * jo[1])) / ref[0]
    c_req[1] = (jn[1] + (om[2] * jo[0] - om[0] * jo[2])) / ref[1]
    c_req[2] = (jn[2] + (om[0] * jo[1] - om[1] * jo[0])) / ref[2]
    # the regressors: the state's, the surfaces' positions, the engines' thrusts as coefficients
    k = theta.shape[0]
    phi = np.empty(k)
    phi[0], phi[1], phi[2] = 1.0, alpha, beta
    phi[3], phi[4], phi[5] = om[0] * span / (2 * vt), om[1] * chord / (2 * vt), om[2] * span / (2 * vt)
    for j in range(ns):
        phi[6 + j] = pos[surf[j]]
    for j in range(eng.shape[0]):
        phi[6 + ns + j] = pos[eng[j]] / qs
    free = np.zeros(k, np.bool_)
    for i in range(n):
        if avail[i]:
            free[reg[i]] = True
    B_id, B = np.zeros((4, n)), np.zeros((4, n))
    effectiveness(theta, surf, eng, qs, B_id)
    effectiveness(projected, surf, eng, qs, B)
    v = np.empty(4)
    for c in range(3):
        rest = 0.0
        for i in range(k):
            if not free[i]:
                rest += phi[i] * theta[i, 3 + c]
        # the identified model's moments at the free effectors' positions; the projected one gives only
        # the sensitivity about them
        d = 0.0
        for i in range(n):
            if avail[i]:
                d += (B_id[c, i] - B[c, i]) * pos[i]
        v[c] = c_req[c] - (rest + d)
    v[3] = t_cmd / qs
    return B, v
