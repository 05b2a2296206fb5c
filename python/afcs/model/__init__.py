"""CasADi back end: the JSBSim XML compiled for trim, linearisation and NMPC.

``load`` compiles a vehicle, ``check`` compares it with JSBSim, ``trim``
finds equilibria, ``linearize`` returns exact linear models, ``ceiling``
the thrust-limited ceiling of a fixed-wing model at a Mach number.
"""
from .check import CheckResult, check
from .errors import CompileError, TrimError
from .model import Model, load
from .performance import Ceiling, ceiling
from .trim import Condition, TrimResult, trim


_LAZY = ("Mode", "linearize", "modes")


def __getattr__(name):
    # linearize needs python-control (and through it scipy.signal): a second of import that a run,
    # a trim or the command line's answer to bad input do not need
    if name in _LAZY:
        import importlib

        mod = importlib.import_module(f"{__name__}.linear")
        # the module is called linear: a submodule called linearize would bind its name here on an import of
        # it, and the function would be lost behind the module
        globals().update({n: getattr(mod, n) for n in _LAZY})
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
