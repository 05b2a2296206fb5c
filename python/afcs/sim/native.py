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

What a law offers for it is :meth:`afcs.laws.base.Law.native_step`: a
compiled segment and the arrays of its state. Every segment
``segment(ip, fp, meas, out, row, k0, k1, flags, *state)`` does the same
(:func:`no_law_segment` is the one without a law; numba caches a function
only if it names the law's kernel itself, so each law writes its own, from
the helpers here):

* at JSBSim step `k0`, the law's step if `flags` has :data:`LAW` and it is
  due (:func:`law_due`; :func:`read_measures`, :func:`instant`, the law's
  kernel, :func:`write_commands`), then the sample into `row` if `flags` has
  :data:`SAMPLE` (:func:`sample`), returning :data:`NOT_QUIET` at once, no
  step done, when a condition might fire on it;
* then JSBSim's steps up to `k1` (:func:`step_watched`) and the law's steps
  strictly between (the caller takes `k1`: its events come first);
* it returns 0 when `k1` is reached, else the number of steps done when a
  watched signal left its envelope.

A run whose law offers none, whose law measures through sensors, or that
has several laws runs the interpreted loop.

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

# layout of a segment's integer array: the entry points, the executive, the law's period in JSBSim
# steps, the counts of the nodes measured, commanded, watched and recorded, of the sample's tests
# and of the law's logs, where each kind starts in this array and in the real one; then the nodes
# and the columns the sample's tests read
(RUN, GET, SET, EXEC, DIV, N_MEAS, N_CMD, N_WATCH, N_REC, N_TEST, N_LOG,
 P_MEAS, P_CMD, P_WATCH, P_REC, P_TEST, F_MEAS, F_CMD, F_WATCH, F_REC, F_TEST, HEAD) = range(22)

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


@native_jit
def law_due(ip, k):
    """Whether the law steps at JSBSim step `k` (a multiple of its period)."""
    return k % ip[DIV] == 0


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
def read_measures(ip, fp, meas):
    """Read the law's measurements into `meas`, SI (:func:`_si`)."""
    n, get, p, f = ip[N_MEAS], ip[GET], ip[P_MEAS], ip[F_MEAS]
    for i in range(n):
        meas[i] = _si(_call_get(get, ip[p + i]), fp[f + i], fp[f + n + i])


@native_jit
def write_commands(ip, fp, out):
    """Write the law's first ``N_CMD`` outputs to their nodes: ``(value - offset) / scale``."""
    c, put, p, f = ip[N_CMD], ip[SET], ip[P_CMD], ip[F_CMD]
    for i in range(c):
        v = out[i]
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
    """The recorder's row at `t` (s) into `row`: the time, the recorded signals, the law's logs (its
    outputs after the commands); returns whether every signal the sample's tests read lies inside its
    open interval (no condition with a sample envelope can fire on it)."""
    n, get, p, f = ip[N_REC], ip[GET], ip[P_REC], ip[F_REC]
    row[0] = t
    for i in range(n):
        row[1 + i] = _si(_call_get(get, ip[p + i]), fp[f + i], fp[f + n + i])
    c = ip[N_CMD]
    for i in range(ip[N_LOG]):
        row[1 + n + i] = out[c + i]
    m, p, f = ip[N_TEST], ip[P_TEST], ip[F_TEST]
    for i in range(m):
        v = row[ip[p + i]]
        if not (fp[f + i] < v and v < fp[f + m + i]):
            return False
    return True


@native_jit
def no_law_segment(ip, fp, meas, out, row, k0, k1, flags):
    """JSBSim from step `k0` to `k1` with no law (`meas` and `out` unused), as every segment (module
    docstring)."""
    if flags & SAMPLE and not sample(ip, fp, row, out, instant(fp, k0)):
        return NOT_QUIET
    k = k0
    while k < k1:
        k += 1
        if step_watched(ip, fp):
            return k - k0
    return 0


class Io:
    """The arrays a run's segments read: the nodes and their conversions, the watch, the recorder, the
    sample's tests, and the law's buffers.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
    t0, dt : float
        The run's first instant and JSBSim's step, s.
    div : int
        The law's period in JSBSim steps (1 without a law).
    meas, cmds : sequence
        ``(node, scale, offset)`` of the signals the law reads and writes.
    watch : sequence
        ``(node, scale, offset, low, high)``: the signals watched after every step.
    record : sequence
        ``(node, scale, offset)``: the recorder's columns after the time.
    n_out : int
        The law's outputs, commands then logs.
    n_log : int
        Its logs, recorded after the signals.
    tests : sequence
        ``(column, low, high)``: the open intervals of the sample's columns (the time is column 0).

    Attributes
    ----------
    ip, fp : numpy.ndarray
        The integer and real arrays (layout: the module's ``RUN`` ... ``HEAD``).
    meas, out, row : numpy.ndarray
        The law's measurements, its outputs (NaN before its first step), the last sample.

    Raises
    ------
    RuntimeError
        If compiled segments are unavailable or a binding object is not of the layout checked.
    """

    def __init__(self, fdm, t0, dt, div, meas, cmds, watch, record, n_out, n_log, tests):
        run, get, put = entry_points()
        kinds = (meas, cmds, watch, record)
        nodes = [item[0] for kind in kinds for item in kind]
        ref = nodes[0] if nodes else None
        ptrs = [node_pointer(n, ref) for n in nodes]
        head = [run, get, put, exec_pointer(fdm), int(div)] + [len(k) for k in kinds] + [len(tests), int(n_log)]
        real = [float(t0), float(dt)]
        p_at, f_at = [], []
        at = HEAD
        for kind in kinds:
            p_at.append(at)
            at += len(kind)
            f_at.append(len(real))
            for j in range(1, len(kind[0]) if kind else 1):
                real += [float(item[j]) for item in kind]
        p_at.append(at)
        f_at.append(len(real))
        real += [float(lo) for _, lo, _ in tests] + [float(hi) for _, _, hi in tests]
        self.ip = np.array(head + p_at + f_at + ptrs + [int(c) for c, _, _ in tests], dtype=np.int64)
        assert len(head + p_at + f_at) == HEAD
        self.fp = np.array(real, dtype=float)
        self.meas = np.zeros(len(meas))
        self.out = np.full(n_out, math.nan)
        self.row = np.zeros(1 + len(record) + int(n_log))


__all__ = ["Io", "LAYOUT_RELEASES", "entry_points", "exec_pointer", "instant", "law_due", "native_jit",
           "node_pointer", "node_value", "no_law_segment", "read_measures", "sample", "step_watched", "unavailable",
           "write_commands", "LAW", "NOT_QUIET", "SAMPLE"]
