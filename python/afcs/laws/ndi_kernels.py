"""Compiled per-step arithmetic of the fault-tolerant laws (:mod:`afcs.laws.ndi`, :func:`afcs.jit.jit`).

The laws step at 40 Hz over some twenty effectors; the bounds of the
allocation are a dozen small array operations a step in the interpreter.
:func:`effector_bounds` computes them in one pass, in the same order of
evaluation as the NumPy expressions it replaces, so that the results are
bit for bit the same. Imported on first use (numba is not loaded to list
the scenarios).
"""

from __future__ import annotations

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
