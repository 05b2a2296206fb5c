"""Compiled dense linear algebra for the small symmetric systems of the filters (:func:`afcs.jit.jit`).

The navigation filters (:mod:`afcs.nav.kernels`) and the flight-path
reconstruction (:mod:`afcs.fdd.kernels`) solve 6 x 6 to 15 x 15 positive
definite systems at every update. By loops these cost less than a LAPACK
call, whose fixed cost dominates at that size. Imported by those compiled
modules only (numba is not loaded to list the scenarios).
"""

from __future__ import annotations

import math

import numpy as np

from .jit import jit


@jit
def solve_lower(L, b):
    """``L y = b`` for a lower-triangular `L`, `b` overwritten by `y` (a vector, or a column view)."""
    for i in range(len(b)):
        a = b[i]
        for k in range(i):
            a -= L[i, k] * b[k]
        b[i] = a / L[i, i]


@jit
def solve_upper_t(L, b):
    """``L^T y = b`` for a lower-triangular `L`, `b` overwritten by `y`."""
    for i in range(len(b) - 1, -1, -1):
        a = b[i]
        for k in range(i + 1, len(b)):
            a -= L[k, i] * b[k]
        b[i] = a / L[i, i]


@jit
def cholesky(A):
    """The lower Cholesky factor of a symmetric `A`; an empty array where `A` is not positive definite."""
    n = A.shape[0]
    L = np.zeros((n, n))
    for j in range(n):
        d = A[j, j]
        for k in range(j):
            d -= L[j, k] * L[j, k]
        if not d > 0.0:
            return np.zeros((0, 0))
        L[j, j] = math.sqrt(d)
        for i in range(j + 1, n):
            a = A[i, j]
            for k in range(j):
                a -= L[i, k] * L[j, k]
            L[i, j] = a / L[j, j]
    return L


__all__ = ["cholesky", "solve_lower", "solve_upper_t"]
