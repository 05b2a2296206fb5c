"""Compiled arithmetic of the bounded least-squares allocation (:class:`afcs.laws.allocation.Allocator`, "qp").

The fault-tolerant laws allocate at 40 Hz over about twenty effectors, and
after a failure nearly every step runs the priority cascade: four DAQP
solves a step. Around each solve the interpreter spent some twenty small
array operations (scaling, the Hessian and gradient, the rows held, the
check of what was attained), 140 us a step in flight against 60 us of DAQP
itself (issue 24). Here the same arithmetic is a few compiled calls on one
workspace; DAQP, a C library behind a Python interface, is called between
them from Python.

The workspace is one float64 array laid out by :func:`layout` for ``m``
virtual controls and ``n`` effectors; the Allocator hands DAQP views of it.
Elementwise steps follow the NumPy expressions they replace in order of
evaluation; the small matrix products are loops, so their last bits may
differ from BLAS's (as BLAS's own do with the arrays' alignment), and the
distance to the preferred positions, a diagonal product before, is taken
entry by entry (a NaN in one stays in its own entry of the gradient).
"""

from __future__ import annotations

import numpy as np

from ..jit import jit, maximum, minimum

#: The workspace's parts in order, and their sizes for ``m`` virtual controls and ``n`` effectors.
PARTS = ("up", "mid", "span", "scale", "hi", "lo", "ps", "wd", "wpref", "vs", "kept", "Bs", "H", "f", "A", "bu",
         "bl")


def layout(m, n):
    """``{part: (offset, size)}`` of the workspace for ``m`` virtual controls and ``n`` effectors, and its
    length."""
    sizes = {"Bs": m * n, "H": n * n, "A": m * n, "bu": n + m, "bl": n + m, "vs": m, "kept": m}
    out, o = {}, 0
    for part in PARTS:
        size = sizes.get(part, n)
        out[part] = (o, size)
        o += size
    return out, o


@jit
def _views(ws, m, n):
    """The workspace's parts as views: the nine n-vectors and two m-vectors of :data:`PARTS` as a tuple,
    then Bs, H, f, A, bu, bl."""
    vec = (ws[0:n], ws[n:2 * n], ws[2 * n:3 * n], ws[3 * n:4 * n], ws[4 * n:5 * n], ws[5 * n:6 * n],
           ws[6 * n:7 * n], ws[7 * n:8 * n], ws[8 * n:9 * n], ws[9 * n:9 * n + m], ws[9 * n + m:9 * n + 2 * m])
    o = 9 * n + 2 * m
    Bs = ws[o:o + m * n].reshape((m, n))
    o += m * n
    H = ws[o:o + n * n].reshape((n, n))
    o += n * n
    f = ws[o:o + n]
    o += n
    A = ws[o:o + m * n].reshape((m, n))
    o += m * n
    bu = ws[o:o + n + m]
    o += n + m
    bl = ws[o:o + n + m]
    return vec, Bs, H, f, A, bu, bl


@jit
def prepare(ws, B, v, lower, upper, preferred, has_pref, effort, has_effort, w, gamma, eff):
    """The scaled problem, and the weighted least squares' QP ``min 1/2 x'Hx + f'x`` on its bounds.

    Every effector is scaled by its range (``scale``: the span, or 1 where it is none) about the middle
    of its bounds, the virtual controls by their weights `w`; the demand's error is weighed by each
    group's `gamma`, the distance to the preferred positions (the middle without `has_pref`; clipped to
    the bounds) by ``eff * effort`` (1 without `has_effort`):

    ``H = 2 (Bs' diag(gamma) Bs + W)``, ``f = -2 (Bs' diag(gamma) vs + W ps)``.
    """
    m, n = B.shape
    (up, mid, span, scale, hi, lo, ps, wd, wpref, vs, kept), Bs, H, f, A, bu, bl = _views(ws, m, n)
    for j in range(n):
        u = maximum(upper[j], lower[j])
        up[j] = u
        mid[j] = 0.5 * (lower[j] + u)
        p = minimum(maximum(preferred[j], lower[j]), u) if has_pref else mid[j]
        span[j] = u - lower[j]
        scale[j] = span[j] if span[j] > 1e-9 else 1.0
        hi[j] = 0.5 * span[j] / scale[j]
        lo[j] = -hi[j]
        ps[j] = (p - mid[j]) / scale[j]
        wd[j] = (effort[j] if has_effort else 1.0) * eff
        wpref[j] = wd[j] * ps[j]
    for i in range(m):
        s = 0.0
        for j in range(n):
            Bs[i, j] = B[i, j] * scale[j] * w[i]
            s += B[i, j] * mid[j]
        vs[i] = (v[i] - s) * w[i]
    for j in range(n):
        for k in range(j, n):
            s = 0.0
            for i in range(m):
                s += Bs[i, j] * gamma[i] * Bs[i, k]
            H[j, k] = 2.0 * (s + wd[j]) if k == j else 2.0 * s
            H[k, j] = H[j, k]
        s = 0.0
        for i in range(m):
            s += Bs[i, j] * gamma[i] * vs[i]
        f[j] = -2.0 * (s + wpref[j])


@jit
def attains(ws, x, m, n):
    """Whether `x` meets the whole scaled demand (to ``1e-5 (1 + max |vs|)``)."""
    (_, _, _, _, _, _, _, _, _, vs, _), Bs, _, _, _, _, _ = _views(ws, m, n)
    err, big = 0.0, 0.0
    for i in range(m):
        s = 0.0
        for j in range(n):
            s += Bs[i, j] * x[j]
        # NumPy's max: a NaN, once met, is kept (a NaN residual attains nothing)
        r, a = abs(s - vs[i]), abs(vs[i])
        if r != r or r > err:
            err = r
        if a != a or a > big:
            big = a
    return err <= 1e-5 * (1.0 + big)


@jit
def group_problem(ws, m, n, order, start, stop, u):
    """The QP of the priority group ``order[start:stop]`` with the groups before it (``order[:start]``)
    held, to a slack of ``1e-7 (1 + |kept|)``, at what `u` (the previous group's solution) attains of
    them: H and f in place, the held rows in ``A[:start]``, their bounds after the effectors' in ``bu``,
    ``bl``. Returns the count of constraints, ``n + start``."""
    (_, _, _, _, hi, lo, _, wd, wpref, vs, kept), Bs, H, f, A, bu, bl = _views(ws, m, n)
    for r in range(start):
        i = order[r]
        s = 0.0
        for j in range(n):
            A[r, j] = Bs[i, j]
            s += Bs[i, j] * u[j]
        kept[r] = s
        slack = 1e-7 * (1.0 + abs(s))
        bu[n + r], bl[n + r] = s + slack, s - slack
    for j in range(n):
        bu[j], bl[j] = hi[j], lo[j]
        for k in range(j, n):
            s = 0.0
            for r in range(start, stop):
                i = order[r]
                s += Bs[i, j] * Bs[i, k]
            H[j, k] = 2.0 * (s + wd[j]) if k == j else 2.0 * s
            H[k, j] = H[j, k]
        s = 0.0
        for r in range(start, stop):
            i = order[r]
            s += Bs[i, j] * vs[i]
        f[j] = -2.0 * (s + wpref[j])
    return n + start


@jit
def clipped_preferred(ws, m, n):
    """The preferred positions (scaled) clipped to the bounds: the allocation when no QP converged."""
    (_, _, _, _, hi, lo, ps, _, _, _, _), _, _, _, _, _, _ = _views(ws, m, n)
    return np.minimum(np.maximum(ps, lo), hi)


@jit
def finish(ws, us, B, v, lower):
    """``(u, attained, shortfall, saturated)`` of the scaled solution `us`: positions back in the
    effectors' units, clipped to their bounds (a NaN kept), ``B u``, ``v - B u``, and which lie within
    1e-9 of their span of a bound."""
    m, n = B.shape
    (up, mid, span, scale, _, _, _, _, _, _, _), _, _, _, _, _, _ = _views(ws, m, n)
    u = np.empty(n)
    sat = np.empty(n, dtype=np.bool_)
    for j in range(n):
        u[j] = minimum(maximum(mid[j] + us[j] * scale[j], lower[j]), up[j])
        sat[j] = (u[j] <= lower[j] + 1e-9 * span[j]) | (u[j] >= up[j] - 1e-9 * span[j])
    att = np.empty(m)
    short = np.empty(m)
    for i in range(m):
        s = 0.0
        for j in range(n):
            s += B[i, j] * u[j]
        att[i] = s
        short[i] = v[i] - s
    return u, att, short, sat
