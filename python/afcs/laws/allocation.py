"""Control allocation: effector positions that produce a demanded set of moments and forces.

Given the effectiveness ``B`` (virtual controls per unit of each effector),
a demand ``v``, box bounds from the position and rate limits, and preferred
positions, find ``u`` with ``B u = v``; when no ``u`` in the bounds gives
``v``, give the attainable part by priority: the axes of the first group
first (roll and yaw, which keep the aircraft upright and pointed), then the
next group within what is left, and report the shortfall.

Two methods, one interface (:class:`Allocator`):

* ``"qp"``: bounded least squares by DAQP (a dual active-set solver for
  small dense QPs; Arnstrom, Bemporad and Axehill, IEEE TAC 67(8), 2022).
  One weighted least-squares QP (as Harkegard's WLS allocation, the groups
  weighed 1, 1e-2, 1e-4..., a small weight on the distance to the
  preferred positions spending the freedom left) when it meets the whole
  demand; otherwise a QP per group, each holding what the groups before it
  attained: exact priorities, exact bounds.
* ``"rpi"``: the weighted pseudo-inverse with redistribution: an effector
  the pseudo-inverse drives past a bound is fixed at it and the rest of the
  demand is redistributed over the others, until none is violated. The
  groups are cascaded: the first alone, then each next one added only as
  far as (its demand halved, quartered or dropped) it leaves the groups
  before it as they were. Cheap, but not optimal.

Effectors are scaled by their range internally, so surfaces (rad) and
engine thrust (N) sit in one problem.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg.lapack import dposv as _dposv

from ..errors import ParameterError
from ..lazy import module_on_first_use

METHODS = ("qp", "rpi")
# numba's and DAQP's modules: loaded by the first "qp" allocation, not to list the scenarios
_kernels = module_on_first_use(".allocation_kernels", __package__)
_daqp_module = module_on_first_use("daqp", None)
#: Ratio of the weights of successive priority groups in the single weighted QP.
PRIORITY_RATIO = 1e2


@dataclass
class Allocation:
    """Result of one allocation.

    Attributes
    ----------
    u : numpy.ndarray
        Effector positions.
    attained : numpy.ndarray
        ``B u``.
    shortfall : numpy.ndarray
        Demand minus attained, per virtual control.
    saturated : numpy.ndarray of bool
        Effectors at a bound.
    """

    u: np.ndarray
    attained: np.ndarray
    shortfall: np.ndarray
    saturated: np.ndarray = field(default_factory=lambda: np.zeros(0, bool))


class Allocator:
    """Allocate a demand over effectors with bounds and priorities.

    Parameters
    ----------
    method : {"qp", "rpi"}
    priorities : sequence of sequence of int
        Groups of virtual-control indices, highest priority first; every
        index once. E.g. ``[(0, 2), (1,), (3,)]``: roll and yaw, then pitch,
        then axial force.
    axis_weights : sequence of float, optional
        Weight of each virtual control within its group (its units).
    effort_weight : float
        Weight of the distance to the preferred positions (scaled units)
        relative to the first group's demand error; it keeps the problem
        strictly convex and is kept well below the last group's weight.

    Examples
    --------
    Two effectors in +-1, one axis: the pseudo-inverse asks 1.12 of the
    stronger one; it stops at 1 and the weaker one takes the rest.

    >>> a = Allocator("rpi", [(0,)])
    >>> r = a.solve(np.array([[1.0, 2.0]]), np.array([2.8]), -np.ones(2), np.ones(2))
    >>> r.u.round(6).tolist(), r.shortfall.round(6).tolist()
    ([0.8, 1.0], [0.0])
    """

    def __init__(self, method="qp", priorities=((0,),), axis_weights=None, effort_weight=1e-8):
        if method not in METHODS:
            raise ParameterError(f"allocation method {method!r}: known {', '.join(METHODS)}")
        self.method = method
        self.priorities = [tuple(int(i) for i in g) for g in priorities]
        flat = [i for g in self.priorities for i in g]
        if sorted(flat) != list(range(len(flat))):
            raise ParameterError(f"priorities {priorities!r} must name each virtual control 0..m-1 once")
        self.m = len(flat)
        self.w = np.ones(self.m) if axis_weights is None else np.asarray(axis_weights, dtype=float)
        if self.w.shape != (self.m,) or np.any(self.w <= 0):
            raise ParameterError("axis_weights: one positive weight per virtual control")
        self.effort = float(effort_weight)
        self._weighted = bool(np.any(self.w != 1.0))
        self._gamma = np.zeros(self.m)
        for k, group in enumerate(self.priorities):
            # the first group weighs 1: DAQP meets the optimum to its tolerances at this scaling
            self._gamma[list(group)] = PRIORITY_RATIO ** (-k)
        self._n = None
        # the groups for the compiled cascade: one array of the rows in priority order, and each group's span
        self._order = np.array(flat, dtype=np.int64)
        ends = np.cumsum([len(g) for g in self.priorities]).tolist()
        self._spans = list(zip([0, *ends[:-1]], ends))
        if self.method == "qp":
            _daqp_module()                      # fail early if missing

    def solve(self, B, v, lower, upper, preferred=None, effort=None):
        """Allocate demand `v` (m) over effectors with effectiveness `B` (m x n) in [lower, upper].

        Parameters
        ----------
        B : numpy.ndarray
        v : numpy.ndarray
        lower, upper : numpy.ndarray
            Bounds of each effector this step (position and rate limits).
            All arrays are float64 NumPy arrays (not converted, for speed).
        preferred : numpy.ndarray, optional
            Positions to stay near with the freedom left (default: the
            middle of the bounds).
        effort : numpy.ndarray, optional
            Weight of each effector's distance to `preferred` (scaled
            units; default 1).

        Returns
        -------
        Allocation
        """
        n = B.shape[1]
        if B.shape[0] != self.m or v.shape != (self.m,) or lower.shape != (n,) or upper.shape != (n,):
            raise ParameterError(f"allocation sizes: B {B.shape}, v {v.shape}, bounds {lower.shape}/{upper.shape}")
        for name, a in (("preferred", preferred), ("effort", effort)):
            if a is not None and np.shape(a) != (n,):
                raise ParameterError(f"allocation sizes: {name} {np.shape(a)}, not one per effector ({n})")
        if self.method == "qp":
            return self._qp(B, v, lower, upper, preferred, effort)
        upper = np.maximum(upper, lower)
        mid = 0.5 * (lower + upper)
        pref = mid if preferred is None else np.minimum(np.maximum(preferred, lower), upper)
        # scale every effector by its range, so that all are O(1)
        span = upper - lower
        scale = np.where(span > 1e-9, span, 1.0)
        Bs = B * scale
        if self._weighted:
            Bs = Bs * self.w[:, None]
        vs = (v - B @ mid) * self.w             # the scaled problem is about the middle of the bounds
        hi = 0.5 * span / scale
        lo, ps = -hi, (pref - mid) / scale
        we = self._ones(n) if effort is None else effort
        us = self._rpi(Bs, vs, lo, hi, ps, we)
        u = np.minimum(np.maximum(mid + us * scale, lower), upper)
        att = B @ u
        sat = (u <= lower + 1e-9 * span) | (u >= upper - 1e-9 * span)
        return Allocation(u, att, v - att, sat)

    @staticmethod
    def _ones(n):
        return np.ones(n)

    # -- least squares by priority ------------------------------------------
    def _qp(self, B, v, lower, upper, preferred, effort):
        """The "qp" method: the scaled problem, its QPs and the result built by compiled calls on one
        workspace (:mod:`afcs.laws.allocation_kernels`), DAQP between them."""
        m, n = B.shape
        if n != self._n:
            self._workspace(n)
        ak = _kernels()
        ws, H, f, A, bu, bl = self._ws, self._H, self._f, self._A, self._bu, self._bl
        ak.prepare(ws, B, v, lower, upper, lower if preferred is None else preferred, preferred is not None,
                   lower if effort is None else effort, effort is not None, self.w, self._gamma, self.effort)
        # one weighted least-squares QP: enough whenever the whole demand is attainable
        x = self._daqp(H, f, A[:0], self._hi, self._lo, self._senses[n])
        if x is None or not ak.attains(ws, x, m, n):
            # otherwise exact priorities: each group's least squares with the groups before it held
            # (to a small slack) at what they attained
            u = ak.clipped_preferred(ws, m, n) if x is None else x
            for start, stop in self._spans:
                c = ak.group_problem(ws, m, n, self._order, start, stop, u)
                x = self._daqp(H, f, A[:start], bu[:c], bl[:c], self._senses[c])
                if x is None:
                    break
                u = x
            x = u
        return Allocation(*ak.finish(ws, x, B, v, lower))

    def _workspace(self, n):
        """The compiled QPs' workspace for `n` effectors, and the views of it DAQP is handed."""
        parts, size = _kernels().layout(self.m, n)
        ws = np.zeros(size)

        def view(name, shape=None):
            o, k = parts[name]
            return ws[o:o + k] if shape is None else ws[o:o + k].reshape(shape)

        self._n, self._ws = n, ws
        self._H, self._f, self._A = view("H", (n, n)), view("f"), view("A", (self.m, n))
        self._hi, self._lo, self._bu, self._bl = view("hi"), view("lo"), view("bu"), view("bl")
        self._senses = {n + k: np.zeros(n + k, dtype=np.int32) for k in range(self.m + 1)}

    def __getstate__(self):
        # a copy makes its workspace anew: copied, its views would no longer be views of it
        state = dict(self.__dict__)
        for name in ("_ws", "_H", "_f", "_A", "_hi", "_lo", "_bu", "_bl", "_senses"):
            state.pop(name, None)
        state["_n"] = None
        return state

    @staticmethod
    def _daqp(H, f, A, bu, bl, sense):
        """DAQP on ``bl <= (x, A x) <= bu``; None if it does not converge."""
        daqp = _daqp_module()
        x, _, flag, _ = daqp.solve(H, f, A, bu, bl, sense)
        if flag < 1:
            # a nearly singular Hessian (fewer virtual controls than effectors): DAQP's proximal
            # regularisation
            x, _, flag, _ = daqp.solve(H, f, A, bu, bl, sense, eps_prox=1e-8)
            if flag < 1:
                return None
        return np.asarray(x)

    # -- redistributed pseudo-inverse --------------------------------------
    def _rpi(self, B, v, lo, hi, pref, we):
        # cascaded: the first group alone, then each next group added as far as it leaves
        # what the groups before it attained untouched (its demand halved until it does)
        rows = list(self.priorities[0])
        u = self._redistribute(B[rows], v[rows], lo, hi, pref, we)
        for group in self.priorities[1:]:
            kept = B[rows] @ u
            tol = 1e-9 * (1.0 + np.abs(kept).max())
            for share in (1.0, 0.5, 0.25, 0.0):
                rows2 = rows + list(group)
                target = np.concatenate([kept, share * v[list(group)] + (1 - share) * (B[list(group)] @ u)])
                u2 = self._redistribute(B[rows2], target, lo, hi, pref, we)
                if np.abs(B[rows] @ u2 - kept).max() <= tol:
                    u, rows = u2, rows2
                    break
        return u

    @staticmethod
    def _redistribute(B, v, lo, hi, pref, we):
        n = B.shape[1]
        u = pref.copy()
        free = np.ones(n, bool)
        winv = 1.0 / we
        for _ in range(n + 1):
            if not free.any():
                break
            Bf = B[:, free]
            r = v - B @ u
            Wf = winv[free]
            M = (Bf * Wf) @ Bf.T
            _, y, info = _dposv(M + 1e-12 * np.trace(M) * np.eye(len(r)), r)
            if info != 0 or not np.isfinite(y).all():
                # singular, or so nearly that the solve overflows: the least-squares solution
                y = np.linalg.lstsq(M, r, rcond=None)[0]
            du = Wf * (Bf.T @ y)
            cand = u.copy()
            cand[free] += du
            viol = free & ((cand < lo - 1e-12) | (cand > hi + 1e-12))
            if not viol.any():
                return cand
            # the effectors past a bound stop at it; the rest take the remainder
            cand = np.clip(cand, lo, hi)
            u[viol] = cand[viol]
            free &= ~viol
        return np.clip(u, lo, hi)


__all__ = ["Allocation", "Allocator", "METHODS"]
