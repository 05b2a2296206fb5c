"""Named experiments: ``afcs list`` shows them, ``afcs run NAME`` runs one.

The registry imports a scenario's module when the scenario is first asked
for: ``afcs run qballx4-square`` does not pay for the QFT design tools or
python-control that other scenarios need.
"""

import importlib
from collections.abc import Mapping

from ..errors import UnknownNameError
from .base import Parameter, Scenario, ScenarioResult  # noqa: F401

#: module -> (what it exports: a Scenario class or a sequence of instances, the names of those scenarios),
#: in the order ``afcs list`` shows them; a name that the module does not define is an error on first use.
_MODULES = {
    "qballx4": ("SquareScenario", ("qballx4-square",)),
    "qballx4_ftc": ("QBALL_FTC_SCENARIOS", ("qballx4-gspid-thrust-loss", "qballx4-mrac-thrust-loss",
                                            "qballx4-smc-square", "qballx4-bsc-circle")),
    "qballx4_mpc": ("MPCFaultScenario", ("qballx4-mpc-fault",)),
    "qballx4_ftpr": ("FTPRScenario", ("qballx4-ftpr",)),
    "ch47": ("CableFailureScenario", ("ch47-cable-failure",)),
    "recover": ("RECOVER_SCENARIOS", ("recover-nominal", "recover-rudder-runaway", "recover-stabiliser-runaway",
                                      "recover-elevator-jam", "recover-aileron-stuck", "recover-flight1862",
                                      "recover-vertical-tail-loss")),
    "uav_qft": ("UAV_QFT_SCENARIOS", ("uav-qft-lateral", "uav-qft-initial")),
    "gust_4dof": ("Gust4DOFScenario", ("gust-4dof",)),
    "gust_ortfir": ("GustORTFIRScenario", ("gust-ortfir",)),
    "ins": ("InsFlightScenario", ("ins-flight",)),
    "ins_coupling": ("InsCouplingScenario", ("ins-coupling",)),
    "ins_static": ("InsStaticScenario", ("ins-static",)),
}


class _Registry(Mapping):
    """Scenario name -> instance, each module imported on first use."""

    def __init__(self, modules):
        self._modules = modules
        self._where = {name: mod for mod, (_, names) in modules.items() for name in names}
        self._loaded = {}

    def _load(self, mod):
        attr, names = self._modules[mod]
        obj = getattr(importlib.import_module(f"{__name__}.{mod}"), attr)
        found = {s.name: s for s in ((obj(),) if isinstance(obj, type) else obj)}
        if set(found) != set(names):
            raise LookupError(f"afcs.scenarios.{mod}.{attr} defines {', '.join(sorted(found))}, "
                              f"the registry says {', '.join(sorted(names))}")
        self._loaded.update(found)

    def __getitem__(self, name):
        if name not in self._loaded:
            self._load(self._where[name])          # KeyError for an unknown name, as a dict
        return self._loaded[name]

    def __iter__(self):
        return iter(self._where)

    def __len__(self):
        return len(self._where)

    def __contains__(self, name):
        return name in self._where


SCENARIOS = _Registry(_MODULES)


def get_scenario(name):
    """Return the scenario called `name` (UnknownNameError if none)."""
    try:
        return SCENARIOS[name]
    except KeyError:
        raise UnknownNameError("scenario", name, sorted(SCENARIOS)) from None
