"""Package attributes imported on first use, so that a command that needs none of them starts at once.

A package lists what it exports and from which of its modules; ``from afcs.sim import Simulation``
works as before and imports the module then. ``afcs list`` and ``afcs show`` touch no module
that pulls in pandas, SciPy, python-control, CasADi or matplotlib (docs/performance.md).
"""

from __future__ import annotations

import importlib


def lazy_exports(package, exports):
    """Module-level ``__getattr__`` and ``__dir__`` for `package` (its ``__name__``).

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    exports : dict
        Attribute name -> module it comes from, relative to the package
        (``".simulation"``) or absolute (``"afcs.vehicles"``).

    Returns
    -------
    tuple
        ``(__getattr__, __dir__)``, to assign at the package's top level.

    Examples
    --------
    >>> import afcs.sim as sim
    >>> sim.Simulation.__module__
    'afcs.sim.simulation'
    """
    def __getattr__(name):
        where = exports.get(name)
        if where is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        value = getattr(importlib.import_module(where, package), name)
        # later look-ups are plain attribute reads
        setattr(importlib.import_module(package), name, value)
        return value

    def __dir__():
        return sorted(set(exports) | set(vars(importlib.import_module(package))))

    return __getattr__, __dir__


def module_on_first_use(name, package):
    """A function returning module `name` (relative to `package`), imported at its first call.

    For the compiled kernels a law steps with: importing them loads numba, which listing the scenarios
    does not need (``afcs list`` starts at once).

    Examples
    --------
    >>> kernels = module_on_first_use(".kernels", "afcs.laws")
    >>> kernels().__name__
    'afcs.laws.kernels'
    """
    cache = []

    def get():
        if not cache:
            cache.append(importlib.import_module(name, package))
        return cache[0]

    return get
