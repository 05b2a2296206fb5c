"""Loop shaping (book ch. 2, 4.13): compensator elements and an automatic shaper.

Elements are in the normalised form the chapter writes its controllers in,
e.g. ``8.855 (s/2.045 + 1)(s/8.68 + 1) / ((s/113.5 + 1)(s/907.9 + 1))`` (eq. 45):
unity DC gain per element, so the product's gain is the controller's
low-frequency gain (or its integral gain with an integrator).

:func:`shape_loop` does what a designer does by hand on the Nichols chart:
it searches the poles, zeros and gain of a chosen structure so that the loop
meets every spec at the design frequencies with every closed loop stable,
and among such loops takes the one with the least high-frequency gain (the
QFT optimum of section 4.13, which minimises sensor-noise amplification).
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np
from scipy import optimize

from ...errors import ParameterError
from ...validation import check_real
from .bounds import check_loop, closed_loop_poles
from .plants import PlantSet, frequency_response
from .specs import Tracking


#: Magnitudes of the corner frequencies an element may have, rad/s: beyond them the normalised
#: coefficients (1/wn^2...) leave what a product of a few elements keeps finite and meaningful.
FREQUENCY_RANGE = (1e-6, 1e9)
#: Largest |damping ratio| of a complex pair, and largest |gain| of a compensator.
DAMPING_LIMIT = 100.0
GAIN_LIMIT = 1e12
#: Most integrators a compensator may have.
MAX_INTEGRATORS = 4


def _corner(name, w):
    """A corner frequency (rad/s), either sign, its magnitude in FREQUENCY_RANGE."""
    x = check_real(name, w, "rad/s", -FREQUENCY_RANGE[1], FREQUENCY_RANGE[1], nonzero=True)
    if abs(x) < FREQUENCY_RANGE[0]:
        raise ParameterError(f"{name} = {w!r} rad/s: its magnitude must be at least {FREQUENCY_RANGE[0]:g} rad/s")
    return x


def _pair(wn, zeta):
    wn = check_real("natural frequency", wn, "rad/s", *FREQUENCY_RANGE)
    return wn, check_real("damping ratio", zeta, "", -DAMPING_LIMIT, DAMPING_LIMIT)


def real_zero(z):
    """(s/z + 1), z in rad/s (z < 0: a right-half-plane zero)."""
    return control.tf([1.0 / _corner("zero", z), 1.0], [1.0])


def real_pole(p):
    """1 / (s/p + 1), p in rad/s."""
    return control.tf([1.0], [1.0 / _corner("pole", p), 1.0])


def complex_zero(wn, zeta):
    """(s^2/wn^2 + 2 zeta s/wn + 1), wn in rad/s."""
    wn, zeta = _pair(wn, zeta)
    return control.tf([1.0 / wn ** 2, 2 * zeta / wn, 1.0], [1.0])


def complex_pole(wn, zeta):
    """1 / (s^2/wn^2 + 2 zeta s/wn + 1), wn in rad/s."""
    wn, zeta = _pair(wn, zeta)
    return control.tf([1.0], [1.0 / wn ** 2, 2 * zeta / wn, 1.0])


def lead_lag(zero, pole):
    """(s/zero + 1) / (s/pole + 1): a lead when pole > zero, a lag when pole < zero."""
    return real_zero(zero) * real_pole(pole)


def integrator():
    """1/s."""
    return control.tf([1.0], [1.0, 0.0])


def controller(gain, zeros=(), poles=(), integrators=0, complex_zeros=(), complex_poles=()):
    """G(s) = gain prod(s/z+1) prod(complex zeros) / (s^n prod(s/p+1) prod(complex poles)).

    Parameters
    ----------
    gain : float
        Low-frequency gain (times s^n with `integrators` n), |gain| <= GAIN_LIMIT.
    zeros, poles : sequence of float
        Real zeros and poles, rad/s, magnitudes in FREQUENCY_RANGE.
    integrators : int
        0 to MAX_INTEGRATORS.
    complex_zeros, complex_poles : sequence of (wn, zeta)
        wn in FREQUENCY_RANGE (rad/s), |zeta| <= DAMPING_LIMIT.

    Examples
    --------
    >>> g = controller(8.855, zeros=(2.045, 8.68), poles=(113.5, 907.9))
    >>> round(float(abs(g(0))), 3)
    8.855
    """
    gain = check_real("gain", gain, "", -GAIN_LIMIT, GAIN_LIMIT)
    if isinstance(integrators, bool) or not isinstance(integrators, (int, float)) \
            or not float(integrators).is_integer() or not 0 <= integrators <= MAX_INTEGRATORS:
        raise ParameterError(f"integrators = {integrators!r}: a whole number from 0 to {MAX_INTEGRATORS}")
    g = control.tf([gain], [1.0])
    for z in zeros:
        g = g * real_zero(z)
    for p in poles:
        g = g * real_pole(p)
    for wn, zeta in complex_zeros:
        g = g * complex_zero(wn, zeta)
    for wn, zeta in complex_poles:
        g = g * complex_pole(wn, zeta)
    for _ in range(int(integrators)):
        g = g * integrator()
    return g


def high_frequency_gain(g, w):
    """|G(jw)| at `w` (rad/s): what the loop does to sensor noise there."""
    return float(abs(frequency_response(g, np.array([w]))[0]))


@dataclass(frozen=True)
class LoopStructure:
    """The compensator structure :func:`shape_loop` searches.

    Attributes
    ----------
    zeros, poles : int
        Numbers of real zeros and poles.
    integrators : int
    sign : float
        +1 or -1: the controller's sign (-1 for a plant of negative gain).
    gain_range : tuple
        Low-frequency (or integral) gain searched, log-uniform.
    freq_range : tuple
        Frequencies of the zeros and poles, rad/s (keep the poles below the
        sampling rate of the law that will run them).
    """

    zeros: int = 2
    poles: int = 2
    integrators: int = 0
    sign: float = 1.0
    gain_range: tuple = (1e-2, 1e3)
    freq_range: tuple = (0.05, 200.0)

    def build(self, x):
        """The controller of parameter vector x = [log10 gain, log10 zeros..., log10 poles...]."""
        k = self.sign * 10 ** x[0]
        zs = 10 ** np.asarray(x[1:1 + self.zeros])
        ps = 10 ** np.asarray(x[1 + self.zeros:1 + self.zeros + self.poles])
        return controller(k, zeros=zs, poles=ps, integrators=self.integrators)

    def search_bounds(self):
        g = tuple(np.log10(self.gain_range))
        f = tuple(np.log10(self.freq_range))
        return [g] + [f] * (self.zeros + self.poles)


@dataclass
class ShapedLoop:
    """Result of :func:`shape_loop`.

    Attributes
    ----------
    controller : control.TransferFunction
    check : LoopCheck
        The loop checked on the dense frequency grid.
    high_frequency_gain : float
        |G(j w_hf)|.
    w_hf : float
    evaluations : int
    """

    controller: object
    check: object
    high_frequency_gain: float
    w_hf: float
    evaluations: int

    @property
    def passed(self):
        return self.check.passed


def shape_loop(plants, specs, w, structure=None, w_check=None, w_hf=None, seed=0, maxiter=300,
               margin_db=0.05, stability_margin=0.0, popsize=15):
    """Search a controller of `structure` meeting `specs` on all `plants` with the least high-frequency gain.

    Parameters
    ----------
    plants : PlantSet
    specs : sequence of Spec
    w : array_like
        Design frequencies (rad/s) at which the specs drive the search.
    structure : LoopStructure, optional
    w_check : array_like, optional
        Dense grid for the final check (default 200 points over w's decades
        and one decade above).
    w_hf : float, optional
        Frequency where the high-frequency gain is minimised (default
        10 x max(w)).
    seed : int
        Seed of the differential evolution (the result is reproducible).
    maxiter : int
        Generations of the differential evolution, 1-100000: with the local
        polish after it (at most 4000 Nelder-Mead steps) this bounds the
        search (the result is the best loop found, checked).
    margin_db : float
        The search asks every spec to hold with this much to spare (for
        tracking at most 0.2 delta_R), so that the final check passes.
    stability_margin : float
        Closed-loop poles must lie left of ``-stability_margin`` (1/s).
    popsize : int
        Population of the differential evolution, per parameter.

    Returns
    -------
    ShapedLoop
        Check ``.passed``: if no controller of the structure meets the specs
        the best compromise is returned with its violations listed.
    """
    if not isinstance(plants, PlantSet):
        raise ParameterError("shape_loop needs a PlantSet")
    for name, value, top in (("maxiter", maxiter, 100000), ("popsize", popsize, 1000)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 1 <= value <= top:
            raise ParameterError(f"shape_loop {name}={value!r}: a whole number in [1, {top}]")
    structure = structure or LoopStructure()
    w = np.atleast_1d(np.asarray(w, dtype=float))
    w_hf = float(w_hf or 10.0 * w.max())
    if w_check is None:
        w_check = np.logspace(np.log10(w.min()), np.log10(w.max()) + 1.0, 200)
    w_check = np.atleast_1d(np.asarray(w_check, dtype=float))
    # the search sees the specs on the union of both grids: peaks between
    # design frequencies (the U-contour) are caught during the search
    wg = np.union1d(w, w_check)
    resp = plants.response(wg)                      # (J, n)
    p_o = resp[plants.nominal]
    ratio = (resp / p_o).T                          # (n, J)
    masks = [(s, np.asarray(s.applies(wg), dtype=bool)) for s in specs]
    # the margin asked of tracking shrinks with delta_R, which tends to 0 dB
    # at low frequency (an absolute margin would be infeasible there)
    margins = [np.minimum(margin_db, 0.2 * np.abs(s.delta_r(wg[m]))) if isinstance(s, Tracking) else margin_db
               for s, m in masks]
    plant_polys = [(np.asarray(m.num[0][0], float), np.asarray(m.den[0][0], float)) for m in plants.models]
    jw = 1j * wg
    count = [0]

    lows, highs = np.array(structure.search_bounds()).T

    def parts(x):
        x = np.clip(x, lows, highs)  # the polishing simplex is unbounded
        k = structure.sign * 10 ** x[0]
        zs = 10 ** np.asarray(x[1:1 + structure.zeros])
        ps = 10 ** np.asarray(x[1 + structure.zeros:1 + structure.zeros + structure.poles])
        return k, zs, ps

    def cost(x):
        count[0] += 1
        k, zs, ps = parts(x)
        gw = k * np.prod(1 + jw[:, None] / zs, axis=1) / np.prod(1 + jw[:, None] / ps, axis=1) \
            / jw ** structure.integrators
        lo = gw * p_o
        viol = 0.0
        for (s, m), mg in zip(masks, margins):
            if m.any():
                ex = s.excess(lo[m], ratio[m], p_o[m], wg[m])
                viol += float(np.sum(np.maximum(0.0, ex + mg)))
        num = k * np.poly(-zs) / np.prod(zs) if len(zs) else np.array([k])
        den = np.poly(-ps) / np.prod(ps) if len(ps) else np.array([1.0])
        den = np.concatenate([den, np.zeros(structure.integrators)])
        worst = _max_root_real([_padd(np.convolve(den, dp), np.convolve(num, npl)) for npl, dp in plant_polys])
        unstable = max(0.0, worst + stability_margin)
        ghf = abs(k) * np.prod(np.abs(1 + 1j * w_hf / zs)) / np.prod(np.abs(1 + 1j * w_hf / ps)) \
            / w_hf ** structure.integrators
        # an unstable loop costs more than any stable one; a violating loop
        # more than any compliant one; among compliant loops the least
        # high-frequency gain wins
        if unstable > 0:
            return 1e6 + 1e4 * unstable + viol
        return (100.0 * viol + 1000.0 if viol > 0 else 0.0) + np.log10(ghf)

    res = optimize.differential_evolution(cost, structure.search_bounds(), seed=seed, maxiter=maxiter,
                                          tol=1e-8, polish=False, popsize=popsize, init="sobol")
    x = res.x
    loc = optimize.minimize(cost, x, method="Nelder-Mead", options={"xatol": 1e-6, "fatol": 1e-9,
                                                                    "maxiter": 4000})
    if loc.fun <= res.fun:
        x = np.clip(loc.x, lows, highs)
    g = structure.build(x)
    chk = check_loop(plants, specs, g, w_check)
    return ShapedLoop(g, chk, high_frequency_gain(g, w_hf), w_hf, count[0])


def _padd(a, b):
    if len(a) < len(b):
        a, b = b, a
    out = a.copy()
    out[len(a) - len(b):] += b
    return out


def _max_root_real(polys):
    """Largest real part of the roots of several polynomials, by batched companion eigenvalues."""
    worst = -np.inf
    groups = {}
    for c in polys:
        nz = np.flatnonzero(np.abs(c) > 0)
        c = c[nz[0]:] if len(nz) else c
        if len(c) > 1:
            groups.setdefault(len(c), []).append(c / c[0])
    for n, cs in groups.items():
        cs = np.array(cs)
        comp = np.zeros((len(cs), n - 1, n - 1))
        comp[:, 0, :] = -cs[:, 1:]
        if n > 2:
            comp[:, np.arange(1, n - 1), np.arange(n - 2)] = 1.0
        worst = max(worst, float(np.max(np.linalg.eigvals(comp).real)))
    return worst


__all__ = ["real_zero", "real_pole", "complex_zero", "complex_pole", "lead_lag", "integrator", "controller",
           "high_frequency_gain", "LoopStructure", "ShapedLoop", "shape_loop", "closed_loop_poles"]
