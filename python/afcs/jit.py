"""Compilation of the arithmetic that runs at every step of a closed loop (numba).

A navigation chain beside a JSBSim run steps hundreds of times a second on
3-vectors, quaternions and a 15 x 15 covariance. In the interpreter each
small numpy operation costs about a microsecond whatever its size, which
put the chain at more than the closed loop it serves (issue 21). :func:`jit`
compiles such functions to machine code once per machine (``cache=True``:
the code is kept beside the source, or in numba's user cache when that is
not writable) and leaves them callable from Python and from each other.

Set ``NUMBA_DISABLE_JIT=1`` to run the same functions in the interpreter
(for a debugger or a coverage run); they compute the same results, slowly.
"""

from __future__ import annotations

import numba

__all__ = ["jit", "maximum", "minimum"]


def jit(fn):
    """Compile `fn` in numba's nopython mode, cached on disk; the compiled function keeps its docstring."""
    return numba.njit(cache=True, nogil=True)(fn)


@jit
def maximum(a, b):
    """``numpy.maximum`` of two floats, compiled (a NaN propagates: a failed effector's NaN is kept)."""
    return a if (a > b or a != a) else b


@jit
def minimum(a, b):
    """``numpy.minimum`` of two floats, compiled (a NaN propagates)."""
    return a if (a < b or a != a) else b
