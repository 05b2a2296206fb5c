"""Errors of the CasADi back end."""

from ..errors import AfcsError


class CompileError(AfcsError):
    """The compiler met XML it does not understand; the message says where."""

    def __init__(self, message, node=None):
        self.node = node
        super().__init__(f"{node.where()}: {message}" if node is not None else message)


class TrimError(AfcsError):
    """No trim exists, or none was found, for the requested condition.

    Attributes
    ----------
    reason : str
        Which equations could not be met and why.
    residuals : dict
        Equation name -> residual at the best point found (SI).
    result : TrimResult or None
        The best point found, for inspection.
    """

    def __init__(self, reason, residuals=None, result=None):
        self.reason, self.residuals, self.result = reason, dict(residuals or {}), result
        super().__init__(reason)
