"""Scenarios: named experiments with typed parameters, metrics and criteria.

A scenario sets up a :class:`afcs.sim.Simulation` (vehicle, initial state,
laws, failure events), runs it and returns a :class:`ScenarioResult`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from ..errors import ParameterError


@dataclass(frozen=True)
class Parameter:
    """A typed scenario parameter.

    Parameters
    ----------
    name : str
    default : float, int, bool or str
        Its type is the parameter's type.
    description : str
    unit : str
    min, max : float, optional
        Inclusive bounds for numbers.
    """

    name: str
    default: object
    description: str = ""
    unit: str = ""
    min: float = None
    max: float = None

    @property
    def type(self):
        """The Python type values must have."""
        return type(self.default)

    def parse(self, text):
        """Convert command-line text to a checked value (ParameterError if bad)."""
        t = self.type
        try:
            if t is bool:
                low = text.strip().lower()
                if low not in ("1", "0", "true", "false", "yes", "no"):
                    raise ValueError(text)
                value = low in ("1", "true", "yes")
            else:
                value = t(text)
        except ValueError:
            raise ParameterError(f"parameter {self.name}: {text!r} is not a {t.__name__}") from None
        return self.check(value)

    def check(self, value):
        """Return `value` if valid for this parameter, else raise ParameterError."""
        t = self.type
        if t is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, t) or (t is int and isinstance(value, bool)):
            raise ParameterError(f"parameter {self.name}: {value!r} is not a {t.__name__}")
        if t in (int, float):
            if not math.isfinite(value):
                raise ParameterError(f"parameter {self.name}: {value!r} is not finite")
            if self.min is not None and value < self.min or self.max is not None and value > self.max:
                raise ParameterError(
                    f"parameter {self.name}: {value!r} is outside [{self.min}, {self.max}] {self.unit}".rstrip())
        return value

    def to_dict(self):
        """JSON-ready description."""
        return {"name": self.name, "type": self.type.__name__, "default": self.default,
                "unit": self.unit, "min": self.min, "max": self.max, "description": self.description}


@dataclass
class ScenarioResult:
    """What a scenario run produced.

    Attributes
    ----------
    scenario : str
    parameters : dict
        The values used, defaults filled in.
    sim : afcs.sim.SimResult
        Time histories and the stop reason.
    metrics : dict
        Named numbers (SI).
    verdicts : list of afcs.assess.Verdict
    cases : dict
        For an experiment that compares runs (a figure's several cases):
        case name -> its SimResult; `sim` is the headline case.
    """

    scenario: str
    parameters: dict
    sim: object
    metrics: dict
    verdicts: list = field(default_factory=list)
    cases: dict = field(default_factory=dict)

    @property
    def timeseries(self):
        """The recorded time histories (pandas DataFrame)."""
        return self.sim.timeseries

    @property
    def reason(self):
        """``"completed"`` or why the run stopped."""
        return self.sim.reason

    @property
    def passed(self):
        """True when every criterion passed."""
        return all(v.passed for v in self.verdicts)

    def to_dict(self):
        """JSON-ready summary: parameters, metrics, verdicts and stop reason."""
        out = {"scenario": self.scenario, "parameters": self.parameters, "reason": self.reason,
               "passed": self.passed, "metrics": self.metrics,
               "verdicts": [v.to_dict() for v in self.verdicts]}
        if self.cases:
            out["cases"] = {name: sim.reason for name, sim in self.cases.items()}
        return out


class Scenario:
    """Base class: subclasses set the class attributes and implement :meth:`simulate`.

    Attributes
    ----------
    name : str
        Registry name, e.g. ``"qballx4-square"``.
    vehicle : str
    description : str
    parameters : tuple of Parameter
    figure_titles : dict
        Figure name -> what it shows (its title when the figure has none).
        :meth:`figures` returns exactly :meth:`figure_names`, so that a
        listing (``afcs show``) can say what a run will write before it runs.
    """

    name = ""
    vehicle = ""
    description = ""
    parameters = ()
    figure_titles = {}

    def resolve(self, **values):
        """Defaults updated with `values`, each checked; ParameterError on unknown names."""
        known = {p.name: p for p in self.parameters}
        for key in values:
            if key not in known:
                raise ParameterError(
                    f"scenario {self.name} has no parameter {key!r}; known: {', '.join(known)}")
        return {n: (p.check(values[n]) if n in values else p.default) for n, p in known.items()}

    def run(self, progress=None, **values):
        """Run with parameter `values` (defaults elsewhere); returns a ScenarioResult."""
        params = self.resolve(**values)
        return self.simulate(params, progress=progress)

    def refuse_unused(self, params, names, what):
        """ParameterError if any of `names` is off its default: options that only apply under `what`
        (e.g. ``"the navigation solution (-p nav=ins)"``) and would otherwise be silently ignored."""
        given = [p.name for p in self.parameters if p.name in names and params[p.name] != p.default]
        if given:
            raise ParameterError(f"{', '.join(given)}: options of {what}")

    def simulate(self, params, progress=None):
        """Build, run and assess the experiment for resolved `params`."""
        raise TypeError(f"scenario {type(self).__name__} must define simulate()")

    def criteria(self, params):
        """The criteria a run with resolved `params` is judged by (list of Criterion).

        They depend on the parameters only, never on the run, so that they can be
        listed before it; :meth:`simulate` evaluates them on its metrics.
        """
        return []

    def figure_names(self, params):
        """Names of the figures a run with resolved `params` draws (all declared ones by default)."""
        return list(self.figure_titles)

    def figures(self, result):
        """Figures of a result: a dict name -> matplotlib Figure, the names of :meth:`figure_names`.

        A figure that has no title of its own above its axes (a suptitle) gets
        ``"scenario: "`` and its declared one (``figure_titles``).
        """
        figs = self.draw(result)
        expected = self.figure_names(result.parameters)
        if sorted(figs) != sorted(expected):
            raise TypeError(f"scenario {self.name} drew figures {sorted(figs)}, declared {sorted(expected)}")
        for name, fig in figs.items():
            if not figure_title(fig):
                fig.suptitle(f"{self.name}: {self.figure_titles[name]}", fontsize=10, wrap=True)
                if not fig.get_constrained_layout():
                    fig.tight_layout()      # room for it above the axes
        return figs

    def draw(self, result):
        """Draw the figures of `result` (subclasses; none by default)."""
        return {}

    def to_dict(self):
        """JSON-ready description for listings."""
        params = self.resolve()
        return {"name": self.name, "vehicle": self.vehicle, "description": self.description,
                "parameters": [p.to_dict() for p in self.parameters],
                "criteria": [c.to_dict() for c in self.criteria(params)],
                "figures": {n: self.figure_titles[n] for n in self.figure_names(params)}}


def navigation_parameters(who):
    """The parameters of scenarios whose laws can fly on the GNSS-aided INS (`who`: what flies on it):
    ``nav`` (truth or ins) and the INS's options, :data:`NAV_ONLY`."""
    return (Parameter("nav", "truth", f"what {who} flies on: truth, or ins (the GNSS-aided INS of afcs.nav: "
                      "position, velocity, attitude and rates from the navigation solution)"),
            Parameter("nav_imu", "tactical", "the INS's IMU grade: navigation, tactical or consumer"),
            Parameter("nav_gnss", "m8", "the INS's GNSS receiver: m8 or sps"),
            Parameter("nav_seed", 0, "seed of the IMU's and receiver's errors", "", 0, 2**31 - 1))


#: The options of the navigation solution, refused on the truth (:meth:`Scenario.refuse_unused`).
NAV_ONLY = ("nav_imu", "nav_gnss", "nav_seed")


def figure_title(fig):
    """The text above a figure's axes (its suptitle), ``""`` when it has none."""
    sup = getattr(fig, "_suptitle", None)
    return sup.get_text() if sup is not None else ""
