"""CasADi back end: the JSBSim XML compiled for trim, linearisation and NMPC.

``load`` compiles a vehicle, ``check`` compares it with JSBSim, ``trim``
finds equilibria, ``linearize`` returns exact linear models.
"""
from .check import CheckResult, check
from .errors import CompileError, TrimError
from .linearize import Mode, linearize, modes
from .model import Model, load
from .trim import Condition, TrimResult, trim

__all__ = ["CheckResult", "CompileError", "Condition", "Model", "TrimError", "TrimResult", "Mode", "linearize", "modes",
           "check", "load", "trim"]
