"""JSBSim stepped from compiled code: the closed loop between two samples without the interpreter.

A Simulation's loop in Python costs about 4.6 us per JSBSim step with the
baseline law in it (its reads, its call, its writes, the watch on the
conditions, the bookkeeping), against a 7-10 us JSBSim step on the Qball-X4:
the closed loop could not reach 0.8 of raw JSBSim that way (issue 24,
docs/performance.md). Here the JSBSim steps between two samples, the watch on
the conditions' envelopes and the law steps among them run in one compiled
call: numba calls JSBSim's own C++ entry points, which the ``jsbsim`` wheel
exports (``FGFDMExec::Run``, ``SGPropertyNode::getDoubleValue`` and
``setDoubleValue``), on the objects the Python bindings wrap. The results are
the same bit for bit: the same JSBSim calls in the same order, the same law
kernel, the same unit conversions (a scale of 1 and an offset of 0 left out
as the interpreted loop leaves them out).

What a law offers for it is :meth:`afcs.laws.base.Law.native_step`: its
step compiled, a kernel ``kernel(meas, out, t, *state)``, and the arrays of
its state. :func:`compose` writes the segment of a run's kernels, in the
order the laws step, as a module of its own (numba caches a function only
if it names the functions it calls itself, so the segment of each set of
kernels is a source file, under :func:`segments_dir`). Every segment
``segment(ip, fp, meas, out, row, k0, k1, flags, *states)`` does the same:

* at JSBSim step `k0`, if `flags` has :data:`LAW`, each law's step that is
  due (:func:`law_due`; :func:`read_measures`, :func:`law_views`, the law's
  kernel at :func:`instant`, :func:`write_commands`), then the sample into
  `row` if `flags` has :data:`SAMPLE` (:func:`sample`), returning
  :data:`NOT_QUIET` at once, no step done, when a condition might fire on
  it;
* then JSBSim's steps up to `k1` (:func:`step_watched`) and the laws' steps
  strictly between (the caller takes `k1`: its events come first);
* it returns 0 when `k1` is reached, else the number of steps done when a
  watched signal left its envelope.

The composed module's ``run`` does the same over many samples in one call
(rows into a buffer), coming back only for a sample a condition might fire
on, a full buffer or a watched signal out of its envelope; a Simulation
uses it up to its next event when every condition has a sample envelope.

A run with a law that offers none, or that measures through sensors, runs
the interpreted loop.

The C++ objects are found inside the Python bindings' objects at offsets
checked when a run starts (:func:`exec_pointer`, :func:`node_pointer`): the
object sizes, the executive's two equal pointers and its dictionary, the
nodes' shared dispatch table and each node's value read both ways. Anything
unexpected, a jsbsim other than 1.3, or numba's compilation disabled
(``NUMBA_DISABLE_JIT=1``) leaves the interpreted loop in use, and
:func:`unavailable` says why. ``AFCS_NATIVE_LOOP=0`` turns it off for a
process, ``Simulation.native_loop = False`` for a simulation.

A C++ exception inside a compiled segment cannot be turned into a Python
one: it ends the process. JSBSim throws in a run mainly when a property a
model names does not exist, found when it is first evaluated; the first
instant of every run is stepped by the interpreted loop, so a misspelt
property that is evaluated at every step is reported as before
(:class:`afcs.ModelLoadError`). One evaluated only on a branch that a later
instant takes is not: for a model being written, set ``AFCS_NATIVE_LOOP=0``.
"""

from __future__ import annotations

import ctypes
import functools
import math
import os
import sys

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

#: The jsbsim releases whose binding objects' layout was checked against these offsets.
LAYOUT_RELEASES = ("1.3.",)

# the C++ entry points (Itanium ABI mangled names), exported by the jsbsim extension module
_SYMBOLS = {"run": "_ZN6JSBSim9FGFDMExec3RunEv",
            "get": "_ZNK14SGPropertyNode14getDoubleValueEv",
            "set": "_ZN14SGPropertyNode14setDoubleValueEd"}

# the bindings' object layouts (Cython): after the 16-byte object head, FGFDMExec holds the base
# class's pointer, its own (the same object) and its property-node cache (a dict); FGPropertyNode
# holds its dispatch table, then its SGSharedPtr (one pointer)
_EXEC_SIZE, _EXEC_BASE, _EXEC_THIS, _EXEC_CACHE = 40, 16, 24, 32
_NODE_SIZE, _NODE_VTAB, _NODE_THIS = 32, 16, 24

# layout of a segment's integer array: the entry points, the executive, the counts of the laws, of the
# nodes watched and recorded, of the sample's tests and of the logs recorded, where each kind starts in
# this array and in the real one; then a row of LAW_ROW for each law (_L_*), the nodes, the columns the
# sample's tests read and the places of the recorded logs among the laws' outputs
(RUN, GET, SET, EXEC, N_LAW, N_WATCH, N_REC, N_TEST, N_LOG, P_LAWS, P_WATCH, P_REC, P_TEST, P_LOG,
 F_WATCH, F_REC, F_TEST, HEAD) = range(18)
# a law's row: its period in JSBSim steps, the counts of the nodes it measures and commands, where its
# measurements lie in `meas` and its outputs in `out`, and where its nodes and their conversions start
(_L_DIV, _L_N_MEAS, _L_N_CMD, _L_MEAS, _L_OUT, _L_OUT_END, _L_P_MEAS, _L_P_CMD, _L_F_MEAS, _L_F_CMD,
 LAW_ROW) = range(11)

#: AFCS_NATIVE_LOOP's values: what turns compiled segments on, what turns them off.
SWITCH_ON, SWITCH_OFF = ("1", "true", "yes", "on"), ("0", "false", "no", "off")


def _word(address):
    return ctypes.c_void_p.from_address(address).value or 0


def unavailable():
    """Why compiled segments cannot run in this process (a sentence), or None when they can.

    Raises
    ------
    afcs.ParameterError
        If ``AFCS_NATIVE_LOOP`` is set to something else than one of :data:`SWITCH_ON` or
        :data:`SWITCH_OFF` (a typo would otherwise change the loop without a word).
    """
    switch = os.environ.get("AFCS_NATIVE_LOOP", "1").strip().lower()
    if switch in SWITCH_OFF:
        return "AFCS_NATIVE_LOOP is off"
    if switch not in SWITCH_ON:
        from ..errors import ParameterError

        raise ParameterError(f"AFCS_NATIVE_LOOP={os.environ['AFCS_NATIVE_LOOP']!r}: expected one of "
                             f"{', '.join(SWITCH_ON)} (on) or {', '.join(SWITCH_OFF)} (off)")
    return _probe()[0]


@functools.lru_cache(maxsize=None)
def _probe():
    """``(why not, None)``, or ``(None, the entry points' addresses)``: once a process."""
    import jsbsim

    if numba.config.DISABLE_JIT:
        return "numba's compilation is disabled (NUMBA_DISABLE_JIT)", None
    if not jsbsim.__version__.startswith(LAYOUT_RELEASES):
        return (f"jsbsim {jsbsim.__version__}: the binding's layout is checked for {', '.join(LAYOUT_RELEASES)}x "
                "only"), None
    if jsbsim.FGFDMExec.__basicsize__ != _EXEC_SIZE or jsbsim.FGPropertyNode.__basicsize__ != _NODE_SIZE:
        return "jsbsim's binding objects are not of the layout checked", None
    try:
        lib = ctypes.CDLL(jsbsim._jsbsim.__file__)
        return None, tuple(ctypes.cast(getattr(lib, _SYMBOLS[k]), ctypes.c_void_p).value
                           for k in ("run", "get", "set"))
    except (OSError, AttributeError) as exc:
        return f"jsbsim's extension does not export its entry points ({exc})", None


def entry_points():
    """The addresses of ``FGFDMExec::Run``, ``SGPropertyNode::getDoubleValue`` and ``setDoubleValue``."""
    reason = unavailable()
    if reason:
        raise RuntimeError(f"compiled segments unavailable: {reason}")
    return _probe()[1]


def exec_pointer(fdm):
    """The address of the C++ executive a ``jsbsim.FGFDMExec`` wraps, its layout checked.

    Raises
    ------
    RuntimeError
        If the object is not laid out as checked.
    """
    base, this = id(fdm) + _EXEC_BASE, id(fdm) + _EXEC_THIS
    if type(fdm).__basicsize__ != _EXEC_SIZE:
        raise RuntimeError(f"{type(fdm).__name__} is not a jsbsim.FGFDMExec of the layout checked")
    ptr, cache = _word(this), _word(id(fdm) + _EXEC_CACHE)
    if not ptr or _word(base) != ptr or not cache or _word(cache + 8) != id(dict):
        raise RuntimeError("jsbsim.FGFDMExec's layout is not the one checked")
    return ptr


def node_pointer(node, reference=None):
    """The address of the C++ property node a ``jsbsim.FGPropertyNode`` wraps, its layout checked.

    Parameters
    ----------
    node : jsbsim.FGPropertyNode
    reference : jsbsim.FGPropertyNode, optional
        Another node: both must share the binding's dispatch table.

    Raises
    ------
    RuntimeError
        If the object is not laid out as checked, or its value read through the address is
        not the binding's.
    """
    if type(node).__basicsize__ != _NODE_SIZE:
        raise RuntimeError(f"{type(node).__name__} is not a jsbsim.FGPropertyNode of the layout checked")
    vtab, ptr = _word(id(node) + _NODE_VTAB), _word(id(node) + _NODE_THIS)
    if not vtab or not ptr or (reference is not None and _word(id(reference) + _NODE_VTAB) != vtab):
        raise RuntimeError("jsbsim.FGPropertyNode's layout is not the one checked")
    got, want = node_value(ptr), node.get_double_value()
    if not (got == want or (math.isnan(got) and math.isnan(want))):
        raise RuntimeError(f"property node {node.get_fully_qualified_name()}: {got!r} read natively, "
                           f"{want!r} through the binding")
    return ptr


def _as_pointer(builder, value):
    return builder.inttoptr(value, ir.IntType(8).as_pointer())


@intrinsic
def _call_run(typingctx, fn, this):
    """``bool FGFDMExec::Run()`` at address `fn` on the executive at `this`."""
    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.IntType(8), [ir.IntType(8).as_pointer()])
        res = builder.call(builder.inttoptr(args[0], fnty.as_pointer()), [_as_pointer(builder, args[1])])
        return builder.icmp_unsigned("!=", res, ir.Constant(ir.IntType(8), 0))
    return types.boolean(types.int64, types.int64), codegen


@intrinsic
def _call_get(typingctx, fn, this):
    """``double SGPropertyNode::getDoubleValue() const`` at address `fn` on the node at `this`."""
    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.DoubleType(), [ir.IntType(8).as_pointer()])
        return builder.call(builder.inttoptr(args[0], fnty.as_pointer()), [_as_pointer(builder, args[1])])
    return types.float64(types.int64, types.int64), codegen


@intrinsic
def _call_set(typingctx, fn, this, value):
    """``bool SGPropertyNode::setDoubleValue(double)`` at address `fn` on the node at `this`."""
    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.IntType(8), [ir.IntType(8).as_pointer(), ir.DoubleType()])
        res = builder.call(builder.inttoptr(args[0], fnty.as_pointer()), [_as_pointer(builder, args[1]), args[2]])
        return builder.icmp_unsigned("!=", res, ir.Constant(ir.IntType(8), 0))
    return types.boolean(types.int64, types.int64, types.float64), codegen


def native_jit(fn):
    """Compile a segment: cached on disk, holding the GIL (JSBSim's executives share static state, and
    the interpreted loop never ran two at once either)."""
    return numba.njit(cache=True)(fn)


@native_jit
def _get(fn, this):
    return _call_get(fn, this)


def node_value(ptr):
    """The value of the property node at address `ptr`, read through ``getDoubleValue``."""
    return _get(entry_points()[1], ptr)


#: `flags` of a segment: the law's step at `k0` (if due), the sample at `k0` (after it).
LAW, SAMPLE = 1, 2
#: What a segment returns when the sample at `k0` is outside its tests' intervals (no step done).
NOT_QUIET = -1
#: How a composed module's ``run`` (several samples a call) ended: `k1` reached (its instant not taken),
#: a sample outside its tests' intervals or the rows filled (the instant's laws and sample taken, no step
#: after it), a watched signal out of its envelope (after the steps it returns, from the instant it returns).
REACHED, NOISY, FULL, TRIPPED = 0, 1, 2, 3


@native_jit
def _row(ip, j):
    return ip[P_LAWS] + j * LAW_ROW


@native_jit
def law_due(ip, j, k):
    """Whether law `j` steps at JSBSim step `k` (a multiple of its period)."""
    return k % ip[_row(ip, j) + _L_DIV] == 0


@native_jit
def instant(fp, k):
    """The time of step `k`, s: ``t0 + k * dt`` as the interpreted loop computes it."""
    return fp[0] + k * fp[1]


@native_jit
def _si(v, s, o):
    """``raw * scale + offset``, SI, a scale of 1 and an offset of 0 left out as the interpreted loop's
    generated expressions leave them out (-0.0 stays -0.0)."""
    if s != 1.0:
        v = v * s
    if o != 0.0:
        v = v + o
    return v


@native_jit
def law_views(ip, meas, out, j):
    """Law `j`'s measurements and outputs (commands then logs): views of `meas` and `out`."""
    r = _row(ip, j)
    a = ip[r + _L_MEAS]
    return meas[a:a + ip[r + _L_N_MEAS]], out[ip[r + _L_OUT]:ip[r + _L_OUT_END]]


@native_jit
def read_measures(ip, fp, meas, j):
    """Read law `j`'s measurements into its part of `meas`, SI (:func:`_si`)."""
    r = _row(ip, j)
    n, get, a, p, f = ip[r + _L_N_MEAS], ip[GET], ip[r + _L_MEAS], ip[r + _L_P_MEAS], ip[r + _L_F_MEAS]
    for i in range(n):
        meas[a + i] = _si(_call_get(get, ip[p + i]), fp[f + i], fp[f + n + i])


@native_jit
def write_commands(ip, fp, out, j):
    """Write law `j`'s commands (the first of its outputs) to their nodes: ``(value - offset) / scale``."""
    r = _row(ip, j)
    c, put, a, p, f = ip[r + _L_N_CMD], ip[SET], ip[r + _L_OUT], ip[r + _L_P_CMD], ip[r + _L_F_CMD]
    for i in range(c):
        v = out[a + i]
        s, o = fp[f + i], fp[f + c + i]
        if o != 0.0:
            v = v - o
        if s != 1.0:
            v = v / s
        _call_set(put, ip[p + i], v)


@native_jit
def step_watched(ip, fp):
    """One JSBSim step, then whether a watched signal left its open envelope (a NaN is outside)."""
    _call_run(ip[RUN], ip[EXEC])
    w, get, p, f = ip[N_WATCH], ip[GET], ip[P_WATCH], ip[F_WATCH]
    for i in range(w):
        v = _si(_call_get(get, ip[p + i]), fp[f + i], fp[f + w + i])
        if not (fp[f + 2 * w + i] < v and v < fp[f + 3 * w + i]):
            return True
    return False


@native_jit
def sample(ip, fp, row, out, t):
    """The recorder's row at `t` (s) into `row`: the time, the recorded signals, the laws' logs recorded
    (from their outputs after the commands); returns whether every signal the sample's tests read lies
    inside its open interval (no condition with a sample envelope can fire on it)."""
    n, get, p, f = ip[N_REC], ip[GET], ip[P_REC], ip[F_REC]
    row[0] = t
    for i in range(n):
        row[1 + i] = _si(_call_get(get, ip[p + i]), fp[f + i], fp[f + n + i])
    p = ip[P_LOG]
    for i in range(ip[N_LOG]):
        row[1 + n + i] = out[ip[p + i]]
    m, p, f = ip[N_TEST], ip[P_TEST], ip[F_TEST]
    for i in range(m):
        v = row[ip[p + i]]
        if not (fp[f + i] < v and v < fp[f + m + i]):
            return False
    return True


class Io:
    """The arrays a run's segments read: the laws' nodes and their conversions, the watch, the recorder,
    the sample's tests, and the laws' buffers.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    t0, dt : float
        The run's first instant and JSBSim's step, s.
    laws : sequence
        ``(div, meas, cmds, n_out)`` of each law, in the order they step: its period in JSBSim steps, the
        ``(node, scale, offset)`` of the signals it reads and of those it writes, and its outputs'
        count (commands, then logs).
    watch : sequence
        ``(node, scale, offset, low, high)``: the signals watched after every step.
    record : sequence
        ``(node, scale, offset)``: the recorder's columns after the time.
    logs : sequence of int
        The recorded logs' places among the laws' outputs laid end to end (`out`), recorded after the
        signals.
    tests : sequence
        ``(column, low, high)``: the open intervals of the sample's columns (the time is column 0).

    Attributes
    ----------
    ip, fp : numpy.ndarray
        The integer and real arrays (layout: the module's ``RUN`` ... ``HEAD``, then a row of the
        laws' for each).
    meas, out, row : numpy.ndarray
        The laws' measurements and their outputs laid end to end (the outputs NaN before a first
        step), the last sample.
    views : list of numpy.ndarray
        Each law's outputs, a view of `out`.

    Raises
    ------
    RuntimeError
        If compiled segments are unavailable or a binding object is not of the layout checked.
    """

    def __init__(self, fdm, t0, dt, laws, watch, record, logs, tests):
        run, get, put = entry_points()
        groups = [g for _, meas, cmds, _ in laws for g in (meas, cmds)] + [watch, record]
        nodes = [item[0] for g in groups for item in g]
        ref = nodes[0] if nodes else None
        ptrs = [node_pointer(n, ref) for n in nodes]
        real = [float(t0), float(dt)]
        at, p_at, f_at = 0, [], []
        for g in groups:
            p_at.append(at)
            at += len(g)
            f_at.append(len(real))
            for j in range(1, len(g[0]) if g else 1):
                real += [float(item[j]) for item in g]
        f_at.append(len(real))
        real += [float(lo) for _, lo, _ in tests] + [float(hi) for _, _, hi in tests]
        n_law, rows, m_at, o_at = len(laws), [], 0, 0
        start = HEAD + n_law * LAW_ROW         # the nodes, after the header and the laws' rows
        for j, (div, meas, cmds, n_out) in enumerate(laws):
            if int(div) < 1 or n_out < len(cmds):
                raise ValueError(f"law {j}: a period of {div} steps, {n_out} outputs for {len(cmds)} commands")
            rows += [int(div), len(meas), len(cmds), m_at, o_at, o_at + int(n_out),
                     start + p_at[2 * j], start + p_at[2 * j + 1], f_at[2 * j], f_at[2 * j + 1]]
            m_at, o_at = m_at + len(meas), o_at + int(n_out)
        if any(not 0 <= i < o_at for i in logs):
            raise ValueError(f"recorded logs {list(logs)}: places among the laws' {o_at} outputs")
        tail = start + len(ptrs)
        head = [run, get, put, exec_pointer(fdm), n_law, len(watch), len(record), len(tests), len(logs),
                HEAD, start + p_at[-2], start + p_at[-1], tail, tail + len(tests), f_at[-3], f_at[-2], f_at[-1]]
        assert len(head) == HEAD
        self.ip = np.array(head + rows + ptrs + [int(c) for c, _, _ in tests] + [int(i) for i in logs],
                           dtype=np.int64)
        self.fp = np.array(real, dtype=float)
        self.meas = np.zeros(m_at)
        self.out = np.full(o_at, math.nan)
        self.views = [self.out[r[_L_OUT]:r[_L_OUT_END]] for r in (rows[i:i + LAW_ROW] for i in
                                                                  range(0, len(rows), LAW_ROW))]
        self.row = np.zeros(1 + len(record) + len(logs))


# a composed segment's module: the laws' kernels taken by name, each law's step (law_views,
# read_measures, the kernel, write_commands) at its period, the sample, and JSBSim's steps to k1
_SEGMENT_SOURCE = '''"""The closed loop's compiled segment for the laws' kernels {names}: generated by afcs.sim.native
(compose), kept for numba's cache of it. Not to be edited: a changed source gives another file."""

from afcs.sim.native import (FULL, LAW, NOISY, NOT_QUIET, REACHED, SAMPLE, TRIPPED, instant, law_due, law_views,
                             native_jit, read_measures, sample, step_watched, write_commands)
{imports}


@native_jit
def laws(ip, fp, meas, out, k{states}):
    t = instant(fp, k)
{steps}


@native_jit
def segment(ip, fp, meas, out, row, k0, k1, flags{states}):
    k = k0
    if flags & LAW:
        laws(ip, fp, meas, out, k{states})
    if flags & SAMPLE and not sample(ip, fp, row, out, instant(fp, k)):
        return NOT_QUIET
    while k < k1:
        k += 1
        if step_watched(ip, fp):
            return k - k0
        if k < k1:
            laws(ip, fp, meas, out, k{states})
    return 0


@native_jit
def run(ip, fp, meas, out, rows, k0, k1, div, flags{states}):
    k = k0
    n = 0
    if flags & LAW:
        laws(ip, fp, meas, out, k{states})
    while True:
        if k % div == 0:
            if not sample(ip, fp, rows[n], out, instant(fp, k)):
                return NOISY, k, n + 1, 0
            n += 1
            if n == rows.shape[0]:
                return FULL, k, n, 0
        start = k
        k_next = (k // div + 1) * div
        if k_next > k1:
            k_next = k1
        while k < k_next:
            k += 1
            if step_watched(ip, fp):
                return TRIPPED, start, n, k - start
            if k < k_next:
                laws(ip, fp, meas, out, k{states})
        if k == k1:
            return REACHED, k, n, 0
        laws(ip, fp, meas, out, k{states})
'''


class Wrap:
    """A law's kernel that wraps another law's (:meth:`afcs.laws.base.Law.native_step`): a law flying
    another on values of its own making (:class:`afcs.nav.onboard.OnNavigation`).

    Its state is ``(inner_meas, inner_out, *rest)`` (`arity` arrays in all), then the inner kernel's.
    A segment calls ``pre(meas, out, t, *state)``; when it returns True, the inner kernel on
    ``(inner_meas, inner_out, t, *inner_state)`` and then ``post(meas, out, t, *state)``.

    Parameters
    ----------
    pre, post : numba dispatcher
        Module-level numba functions.
    arity : int
        The count of the wrapper's own state arrays (2 at least).
    inner : numba dispatcher or Wrap
        The inner law's kernel.
    """

    __slots__ = ("pre", "post", "arity", "inner", "_hash")

    def __init__(self, pre, post, arity, inner):
        if int(arity) < 2:
            raise ValueError(f"a wrapping kernel's state holds the inner law's measurements and outputs: "
                             f"arity {arity} < 2")
        self.pre, self.post, self.arity, self.inner = pre, post, int(arity), inner
        self._hash = hash(self._key())          # asked at every call (compose's cache)

    def _key(self):
        return (self.pre, self.post, self.arity, self.inner)

    def __eq__(self, other):
        return isinstance(other, Wrap) and self._key() == other._key()

    def __hash__(self):
        return self._hash

    def __repr__(self):
        inner = repr(self.inner) if isinstance(self.inner, Wrap) else _name(self.inner)
        return f"Wrap({_name(self.pre)}, {_name(self.post)}, {self.arity}, {inner})"


def _name(kernel):
    fn = kernel.py_func
    return f"{fn.__module__}.{fn.__qualname__}"


def _module_of(kernel):
    """The module giving `kernel` by its name (a numba function at a module's top level)."""
    import importlib

    fn = getattr(kernel, "py_func", None)
    mod, name = getattr(fn, "__module__", None), getattr(fn, "__qualname__", "")
    if fn is None or not mod or "." in name or "<" in name or \
            getattr(importlib.import_module(mod), name, None) is not kernel:
        raise TypeError(f"a law's native kernel must be a numba function at a module's top level, got {kernel!r}")
    return importlib.import_module(mod)


def _sources(module):
    """The sources a kernel of `module` compiles: its own and those of the project's modules whose
    functions or modules it names (numba's cache of a caller does not follow its callees' files)."""
    import inspect
    import types as pytypes

    found = {module.__name__: module}
    for value in vars(module).values():
        owner = value if isinstance(value, pytypes.ModuleType) else inspect.getmodule(getattr(value, "py_func", value))
        if owner is not None and owner.__name__.startswith("afcs.") and hasattr(owner, "__file__"):
            found.setdefault(owner.__name__, owner)
    return [inspect.getsource(found[n]) for n in sorted(found)]


def _takes(kernel, arity):
    """Refuse a kernel whose function does not take ``(meas, out, t)`` and `arity` state arrays."""
    import inspect

    n = len(inspect.signature(kernel.py_func).parameters) - 3
    if n != arity:
        raise TypeError(f"kernel {_name(kernel)} takes {n} state arrays, not {arity}")


def _emit(kernel, arity, meas, out, states, at, imports, sources):
    """The lines calling `kernel` (a law's, or a :class:`Wrap`) on `meas`, `out` and the state names from
    `at` on: ``(lines, the names' next place)``."""
    if isinstance(kernel, Wrap):
        for fn in (kernel.pre, kernel.post):
            mod = _module_of(fn)
            _takes(fn, kernel.arity)
            imports.append(f"from {mod.__name__} import {fn.py_func.__qualname__} as _k{len(imports)}")
            sources.update(_sources(mod))
        pre, post = (imports[-2].rsplit(" ", 1)[1], imports[-1].rsplit(" ", 1)[1])
        own = states[at:at + kernel.arity]
        args = ", ".join([meas, out, "t", *own])
        inner, end = _emit(kernel.inner, arity - kernel.arity, own[0], own[1], states, at + kernel.arity, imports,
                           sources)
        return [f"if {pre}({args}):", *("    " + line for line in inner), f"    {post}({args})"], end
    mod = _module_of(kernel)
    _takes(kernel, arity)
    imports.append(f"from {mod.__name__} import {kernel.py_func.__qualname__} as _k{len(imports)}")
    sources.update(_sources(mod))
    name = imports[-1].rsplit(" ", 1)[1]
    return [f"{name}({', '.join([meas, out, 't', *states[at:at + arity]])})"], at + arity


def segments_dir():
    """Where composed segments' modules are written: ``$AFCS_CACHE`` or ``~/.cache/afcs``, then
    ``native/`` (numba keeps their compiled code in ``__pycache__`` beside them)."""
    from ..cache import cache_root

    return cache_root() / "native"


def segments_unwritable():
    """Why composed segments cannot be written under :func:`segments_dir` (a sentence), or None: the
    folder made if it is missing; one that cannot be made or written leaves runs to the interpreter
    (``AFCS_CACHE`` naming a file, a read-only home)."""
    folder = segments_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return f"the compiled segments' folder {folder} cannot be made ({exc.strerror or exc})"
    if not os.access(folder, os.W_OK | os.X_OK):
        return f"the compiled segments' folder {folder} is not writable"
    return None


@functools.lru_cache(maxsize=None)
def compose(kernels):
    """The compiled segment of a run whose laws step with `kernels`, in that order.

    Parameters
    ----------
    kernels : tuple of (kernel, int)
        Each law's kernel (:meth:`afcs.laws.base.Law.native_step`): a module-level numba function
        ``kernel(meas, out, t, *state)``, or a :class:`Wrap` of one; and the number of its state
        arrays (a Wrap's and its inner kernel's together).

    Returns
    -------
    module
        Its ``segment(ip, fp, meas, out, row, k0, k1, flags, *states)`` (module docstring; the laws'
        states laid end to end), and ``run(ip, fp, meas, out, rows, k0, k1, div, flags, *states)``,
        the same over several samples: from instant `k0` (the laws' steps there if `flags` has
        :data:`LAW`) each instant's laws then, at a multiple of `div`, its sample into the next row of
        `rows`, up to `k1` (not taken). It returns ``(code, k, rows written, steps)``: :data:`REACHED`
        at `k1`; :data:`NOISY` after a sample outside its tests' intervals, :data:`FULL` after the
        last row, each at the instant `k` of that sample with no step after it; :data:`TRIPPED` when
        a watched signal left its envelope `steps` JSBSim steps after the instant `k`.

    Its source is written once under :func:`segments_dir`, named for the kernels and for the
    sources it compiles (this module's, the kernels' modules' and those of the project's modules
    they name), so that numba compiles it once a machine and an edited source gives a new one.
    (numba's cache of a function tracks its own file only: one that calls another file's function
    would keep calling its old code.)

    Raises
    ------
    TypeError
        If a kernel is not a numba function its module gives by its name.
    """
    import hashlib
    import importlib.util
    import inspect
    import tempfile

    imports, steps, states, sources = [], [], [], set()
    for j, (kernel, arity) in enumerate(kernels):
        own = [f"s{j}_{i}" for i in range(int(arity))]
        lines, _ = _emit(kernel, int(arity), "m", "o", own, 0, imports, sources)
        steps.append("\n".join([f"    if law_due(ip, {j}, k):", f"        read_measures(ip, fp, meas, {j})",
                                f"        m, o = law_views(ip, meas, out, {j})",
                                *(f"        {line}" for line in lines), f"        write_commands(ip, fp, out, {j})"]))
        states += own
    names = ", ".join(repr(k) if isinstance(k, Wrap) else _name(k) for k, _ in kernels) or "(none)"
    src = _SEGMENT_SOURCE.format(names=names, imports="\n".join(imports), states="".join(f", {s}" for s in states),
                                 steps="\n".join(steps) or "    return")
    digest = hashlib.sha256(src.encode())
    for text in sorted(sources | {inspect.getsource(inspect.getmodule(compose))}):
        digest.update(text.encode())
    folder = segments_dir()
    stem = f"segment_{digest.hexdigest()[:20]}"
    path = folder / f"{stem}.py"
    if not path.exists() or path.read_text() != src:
        folder.mkdir(parents=True, exist_ok=True)
        # written under a temporary name and renamed: processes composing at once never import half a file
        with tempfile.NamedTemporaryFile("w", dir=folder, suffix=".tmp", delete=False) as f:
            f.write(src)
        os.replace(f.name, path)
    spec = importlib.util.spec_from_file_location(f"afcs_native_{stem}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


__all__ = ["FULL", "Io", "LAYOUT_RELEASES", "NOISY", "REACHED", "TRIPPED", "Wrap", "compose", "entry_points",
           "exec_pointer", "instant", "law_due",
           "law_views", "native_jit", "node_pointer", "node_value", "read_measures", "sample", "segments_dir",
           "segments_unwritable", "step_watched", "unavailable", "write_commands", "LAW", "NOT_QUIET", "SAMPLE"]
