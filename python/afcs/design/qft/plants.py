"""Plant sets, their frequency responses and templates (book ch. 2, sections 2.4, 4.5-4.7).

A :class:`PlantSet` is the set phi = {P_i} of LTI models that covers the
plant's uncertainty: built from parameter ranges (grid, edges or random
draws) through a model builder, or given as a list of LTI models (our
linearisations at several flight states). A template is the set of
Nichols-chart points of all plants at one frequency.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import control
import numpy as np

from ...errors import ParameterError


def as_tf(model):
    """A control.TransferFunction from a TransferFunction, a StateSpace or a ``(num, den)`` pair."""
    if isinstance(model, (tuple, list)) and len(model) == 2:
        return control.tf(*model)
    if isinstance(model, control.StateSpace):
        return control.ss2tf(model)
    return model


def _siso_tf(model, name):
    """A SISO control.TransferFunction from a TF, StateSpace or (num, den) pair."""
    model = as_tf(model)
    if not isinstance(model, control.TransferFunction):
        raise ParameterError(f"plant {name}: not an LTI model ({type(model).__name__})")
    if model.ninputs != 1 or model.noutputs != 1:
        raise ParameterError(f"plant {name}: {model.noutputs}x{model.ninputs}; a QFT loop needs SISO plants "
                             "(decompose a MIMO plant with afcs.design.qft.miso_equivalents)")
    return model


def frequency_response(model, w):
    """Complex frequency response of a SISO LTI model at `w` (rad/s), shape ``w.shape``."""
    w = np.asarray(w, dtype=float)
    num, den = (np.asarray(c, dtype=float) for c in (model.num[0][0], model.den[0][0]))
    s = 1j * w
    return np.polyval(num, s) / np.polyval(den, s)


@dataclass(frozen=True)
class Template:
    """The plant set at one frequency, on the Nichols chart.

    Attributes
    ----------
    w : float
        Frequency, rad/s.
    response : numpy.ndarray
        P_i(jw) for every plant (complex).
    nominal : int
        Index of the nominal plant.
    """

    w: float
    response: np.ndarray
    nominal: int

    @property
    def magnitude_db(self):
        """20 log10 |P_i(jw)|, dB."""
        return 20.0 * np.log10(np.abs(self.response))

    @property
    def phase_deg(self):
        """Phase of P_i(jw), deg, unwrapped continuously from the nominal's."""
        ph = np.degrees(np.angle(self.response / self.response[self.nominal]))
        return ph + np.degrees(np.angle(self.response[self.nominal]))

    @property
    def spread_db(self):
        """delta_p: the template's magnitude spread, dB."""
        m = self.magnitude_db
        return float(m.max() - m.min())

    def outline(self):
        """Vertices of the convex hull of the template points, as (phase_deg, magnitude_db) arrays.

        A template of a parameter grid need not be convex; the hull is the
        region a designer draws through the outermost points (Fig. 4b).
        """
        pts = np.column_stack([self.phase_deg, self.magnitude_db])
        if len(pts) < 3:
            return pts[:, 0], pts[:, 1]
        from scipy.spatial import ConvexHull, QhullError

        try:
            hull = ConvexHull(pts)
        except QhullError:  # collinear points: the template is a line
            order = np.lexsort((pts[:, 1], pts[:, 0]))
            return pts[order, 0], pts[order, 1]
        v = np.append(hull.vertices, hull.vertices[0])
        return pts[v, 0], pts[v, 1]


class PlantSet:
    """A set of SISO LTI plants describing the uncertainty, with a nominal plant.

    Parameters
    ----------
    models : sequence
        control.TransferFunction or StateSpace (SISO), or ``(num, den)`` pairs.
    nominal : int
        Index of the nominal plant P_o (see :meth:`lower_left_nominal`).
    names : sequence of str, optional
        A label per plant (a flight state, a parameter set).
    parameters : sequence of dict, optional
        The parameter values a plant was built from.

    Examples
    --------
    >>> ps = PlantSet([control.tf([1], [1, 1, 0]), control.tf([10], [1, 1, 0])])
    >>> round(float(ps.template(2.0).spread_db), 3)
    20.0
    """

    def __init__(self, models, nominal=0, names=None, parameters=None):
        models = list(models)
        if not models:
            raise ParameterError("a plant set needs at least one plant")
        self.models = [_siso_tf(m, i) for i, m in enumerate(models)]
        self.names = list(names) if names is not None else [f"P{i}" for i in range(len(models))]
        if len(self.names) != len(self.models):
            raise ParameterError(f"{len(self.names)} names for {len(self.models)} plants")
        self.parameters = list(parameters) if parameters is not None else [{} for _ in self.models]
        if not 0 <= nominal < len(self.models):
            raise ParameterError(f"nominal index {nominal} outside 0..{len(self.models) - 1}")
        self.nominal = int(nominal)

    def __len__(self):
        return len(self.models)

    @property
    def nominal_model(self):
        """The nominal plant P_o."""
        return self.models[self.nominal]

    def response(self, w):
        """P_i(jw) for all plants: complex array of shape (J, len(w))."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        return np.array([frequency_response(m, w) for m in self.models])

    def template(self, w):
        """The :class:`Template` at one frequency `w` (rad/s)."""
        return Template(float(w), self.response([w])[:, 0], self.nominal)

    def templates(self, w):
        """Templates at each frequency of `w` (rad/s)."""
        resp = self.response(w)
        return [Template(float(wi), resp[:, i], self.nominal) for i, wi in enumerate(np.atleast_1d(w))]

    def with_nominal(self, nominal):
        """The same set with another nominal plant."""
        return PlantSet(self.models, nominal, self.names, self.parameters)

    def lower_left_nominal(self, w):
        """Index of the plant closest to the lower-left corner of the templates at `w` (section 4.7).

        The score of a plant is the sum over frequencies of its magnitude
        and its phase (in dB and deg) relative to the template's minima,
        each normalised by the template's extent; the lowest score wins.
        """
        score = np.zeros(len(self))
        for t in self.templates(w):
            for v in (t.magnitude_db, t.phase_deg):
                span = v.max() - v.min()
                if span > 1e-9:
                    score += (v - v.min()) / span
        return int(np.argmin(score))


#: Most plants a set may hold (a grid of n points per parameter has n^k of them).
MAX_PLANTS = 10000


def plant_set(builder, ranges, kind="grid", n=3, seed=0, nominal=None):
    """Build a :class:`PlantSet` from parameter ranges.

    Parameters
    ----------
    builder : callable
        ``builder(**params) -> LTI model`` (SISO).
    ranges : dict
        Parameter name -> ``(low, high)``.
    kind : {"grid", "edges", "random"}
        ``grid``: `n` values per parameter, every combination; ``edges``:
        the boundary of that grid only (section 4.5: plants on the boundary
        of the uncertainty region); ``random``: `n` uniform draws in the box.
    n : int
        Points per parameter (grid, edges) or number of draws (random).
    seed : int
        Seed of the random draws.
    nominal : dict, optional
        Parameters of the nominal plant; added to the set if not in it.
        Default: the first combination (pick one by the templates with
        :meth:`PlantSet.lower_left_nominal` and :meth:`PlantSet.with_nominal`).

    Returns
    -------
    PlantSet

    Examples
    --------
    >>> ps = plant_set(lambda k, a: control.tf([k * a], [1, a, 0]), {"k": (1, 10), "a": (1, 10)},
    ...                kind="edges", n=3, nominal={"k": 1, "a": 1})
    >>> len(ps), ps.parameters[ps.nominal]
    (8, {'k': 1, 'a': 1})
    """
    from ...validation import check_real

    if not ranges:
        raise ParameterError("plant_set needs at least one parameter range")
    checked = {}
    for k, rng in ranges.items():
        try:
            lo, hi = rng
        except (TypeError, ValueError):
            raise ParameterError(f"range of {k}: {rng!r} is not (low, high)") from None
        lo, hi = check_real(f"low end of {k}", lo), check_real(f"high end of {k}", hi)
        if hi < lo:
            raise ParameterError(f"range of {k}: ({lo}, {hi}) is not an interval")
        checked[k] = (lo, hi)
    ranges = checked
    if isinstance(n, bool) or not float(n).is_integer() or not 1 <= n <= MAX_PLANTS:
        raise ParameterError(f"n = {n!r}: a whole number from 1 to {MAX_PLANTS}")
    n = int(n)
    names = list(ranges)
    if kind in ("grid", "edges") and n ** len(names) > MAX_PLANTS:
        raise ParameterError(f"{n} points on {len(names)} parameters: {n ** len(names)} plants, "
                             f"more than {MAX_PLANTS}")
    if kind in ("grid", "edges"):
        if n < 2:
            raise ParameterError("a grid needs n >= 2 points per parameter")
        axes = [np.linspace(*ranges[k], n) for k in names]
        combos = []
        for idx in itertools.product(range(n), repeat=len(names)):
            if kind == "edges" and not any(i in (0, n - 1) for i in idx):
                continue
            combos.append({k: float(axes[j][i]) for j, (k, i) in enumerate(zip(names, idx))})
    elif kind == "random":
        rng = np.random.default_rng(seed)
        combos = [{k: float(rng.uniform(*ranges[k])) for k in names} for _ in range(n)]
    else:
        raise ParameterError(f"plant_set kind {kind!r}: use grid, edges or random")
    nom = 0
    if nominal is not None:
        nominal = {k: float(v) for k, v in nominal.items()}
        if set(nominal) != set(names):
            raise ParameterError(f"nominal parameters {sorted(nominal)} are not {sorted(names)}")
        match = [i for i, c in enumerate(combos) if all(np.isclose(c[k], nominal[k]) for k in names)]
        if match:
            nom = match[0]
        else:
            combos.insert(0, nominal)
    params = [{k: (int(v) if float(v).is_integer() else v) for k, v in c.items()} for c in combos]
    models = [builder(**c) for c in combos]
    labels = [", ".join(f"{k}={v:g}" for k, v in c.items()) for c in combos]
    return PlantSet(models, nom, labels, params)
