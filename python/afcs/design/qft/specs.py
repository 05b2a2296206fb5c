"""QFT specifications: what the closed loops must satisfy (book ch. 2, sections 4.4, 4.8-4.11).

Each specification maps a nominal loop value L_o(jw) and the template
P_i(jw) to its *excess* in dB: how far the worst plant is above the
allowed value (positive: violated). Bounds (:mod:`.bounds`) are the zero
level of the excess on the Nichols chart; :func:`.bounds.check_loop`
evaluates it at an actual loop.

With L_i = L_o P_i / P_o and G = L_o / P_o:

=====================  ==========================  ===================
specification           closed-loop function         book
=====================  ==========================  ===================
RobustStability(mu)     |L_i / (1 + L_i)| <= mu      eq. (21), U-contour
OutputDisturbance(a)    |1 / (1 + L_i)| <= a(w)      eq. (9), (23)
InputDisturbance(a)     |P_i / (1 + L_i)| <= a(w)    eq. (8), (28)
ControlEffort(a)        |G / (1 + L_i)| <= a(w)
Tracking(T_RU, T_RL)    max_i Lm T_i - min_i Lm T_i  eq. (19), (37)
                        <= Lm T_RU - Lm T_RL
=====================  ==========================  ===================
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import control
import numpy as np

from ...errors import ParameterError
from ...validation import check_real
from .plants import as_tf, frequency_response


def db(x):
    """20 log10 |x|."""
    return 20.0 * np.log10(np.abs(x))


#: Largest M-contour magnitude mu (a peak of 120 dB): beyond it the spec constrains nothing.
MU_MAX = 1e6


def _band(band):
    """A spec's frequency band (low, high), rad/s: 0 <= low < high, high may be infinite."""
    try:
        lo, hi = band
    except (TypeError, ValueError):
        raise ParameterError(f"band = {band!r}: give (low, high) in rad/s") from None
    lo = check_real("band's low end", lo, "rad/s", 0.0)
    if isinstance(hi, (bool, str)) or not (isinstance(hi, (int, float)) and (hi == math.inf or math.isfinite(hi))):
        raise ParameterError(f"band's high end = {hi!r} rad/s: a number, or inf")
    if not hi > lo:
        raise ParameterError(f"band = {band!r} rad/s: the high end must be above the low end")


def _bound(bound):
    """A spec's bound given as a number: finite and positive (models and callables are checked at use)."""
    if isinstance(bound, (control.TransferFunction, control.StateSpace)) or callable(bound):
        return
    check_real("bound", bound, "", 0.0, open_low=True)


def stability_margins(mu):
    """Gain and phase margins implied by |L / (1 + L)| <= mu (section 5.3.3).

    Parameters
    ----------
    mu : float
        Peak allowed closed-loop magnitude M_L (> 1 for a useful margin).

    Returns
    -------
    dict
        ``gain`` (K_m = 1 + 1/mu), ``gain_db``, ``phase_deg``
        (180 - acos(0.5/mu^2 - 1)).

    Examples
    --------
    >>> m = stability_margins(1.1)
    >>> round(m["gain"], 4), round(m["gain_db"], 4), round(m["phase_deg"], 2)
    (1.9091, 5.6165, 54.07)
    """
    mu = check_real("mu (the M-contour's magnitude)", mu, "", 0.5, MU_MAX, open_low=True)
    gain = 1.0 + 1.0 / mu
    c = 0.5 / mu ** 2 - 1.0
    phase = 180.0 - math.degrees(math.acos(max(-1.0, min(1.0, c))))
    return {"gain": gain, "gain_db": 20.0 * math.log10(gain), "phase_deg": phase}


def _limit(bound, w):
    """A bound given as a number, an LTI model (its magnitude) or a callable of w."""
    w = np.asarray(w, dtype=float)
    if isinstance(bound, (control.TransferFunction, control.StateSpace)):
        return np.abs(frequency_response(as_tf(bound), w))
    if callable(bound):
        return np.broadcast_to(np.asarray(bound(w), dtype=float), w.shape)
    value = float(bound)
    if not value > 0:
        raise ParameterError(f"a bound must be positive, got {value}")
    return np.full(w.shape, value)


class Spec:
    """Base class: a named closed-loop requirement; see the module table."""

    name = "spec"

    def excess(self, lo, ratio, p_o, w):
        """Excess in dB over the plants (max over plants; > 0 violated).

        Parameters
        ----------
        lo : numpy.ndarray
            Nominal loop values L_o(jw), any shape S.
        ratio : numpy.ndarray
            P_i(jw) / P_o(jw), shape S + (J,) or (J,) (broadcast).
        p_o : complex or numpy.ndarray
            P_o(jw), scalar or shape S.
        w : float or numpy.ndarray
            Frequency, rad/s, scalar or shape S.

        Returns
        -------
        numpy.ndarray of shape S
        """
        raise TypeError(f"{type(self).__name__} must define excess()")

    def applies(self, w):
        """Whether the spec is imposed at `w` (frequency band); elementwise for an array."""
        lo, hi = getattr(self, "band", (0.0, math.inf))
        w = np.asarray(w)
        out = (lo <= w) & (w <= hi)
        return bool(out) if out.ndim == 0 else out


def _per_plant(lo, ratio):
    li = lo[..., None] * ratio  # (..., J)
    return li, 1.0 + li


@dataclass(frozen=True)
class RobustStability(Spec):
    """|L_i / (1 + L_i)| <= mu at every frequency: the M_L contour (U-contour), eq. (21)."""

    mu: float
    band: tuple = (0.0, math.inf)
    name: str = "stability"

    def __post_init__(self):
        stability_margins(self.mu)
        _band(self.band)

    def excess(self, lo, ratio, p_o, w):
        li, one = _per_plant(lo, ratio)
        return (db(li) - db(one)).max(axis=-1) - db(self.mu)


@dataclass(frozen=True)
class OutputDisturbance(Spec):
    """|1 / (1 + L_i)| <= bound(w): a disturbance at the plant output, eq. (9)."""

    bound: object
    band: tuple = (0.0, math.inf)
    name: str = "output-disturbance"

    def __post_init__(self):
        _bound(self.bound)
        _band(self.band)

    def excess(self, lo, ratio, p_o, w):
        _, one = _per_plant(lo, ratio)
        return (-db(one)).max(axis=-1) - db(_limit(self.bound, w))


@dataclass(frozen=True)
class InputDisturbance(Spec):
    """|P_i / (1 + L_i)| <= bound(w): a disturbance at the plant input, eq. (8), (28)."""

    bound: object
    band: tuple = (0.0, math.inf)
    name: str = "input-disturbance"

    def __post_init__(self):
        _bound(self.bound)
        _band(self.band)

    def excess(self, lo, ratio, p_o, w):
        _, one = _per_plant(lo, ratio)
        return (db(ratio * np.asarray(p_o)[..., None]) - db(one)).max(axis=-1) - db(_limit(self.bound, w))


@dataclass(frozen=True)
class ControlEffort(Spec):
    """|G / (1 + L_i)| <= bound(w), with G = L_o / P_o: the control effort of a reference or noise."""

    bound: object
    band: tuple = (0.0, math.inf)
    name: str = "effort"

    def __post_init__(self):
        _bound(self.bound)
        _band(self.band)

    def excess(self, lo, ratio, p_o, w):
        _, one = _per_plant(lo, ratio)
        return (db(lo / p_o)[..., None] - db(one)).max(axis=-1) - db(_limit(self.bound, w))


@dataclass(frozen=True)
class Tracking(Spec):
    """Robust tracking: the spread of Lm T_i over the plants within delta_R = Lm T_RU - Lm T_RL (eq. 37).

    Parameters
    ----------
    upper, lower : LTI model
        T_RU and T_RL, the models of the upper and lower step responses
        (section 4.4.1); see :func:`tracking_models`.
    band : tuple
        Frequencies (rad/s) where tracking is imposed (section 4.6: up to
        omega_hR, beyond which the U-contour governs).
    """

    upper: object
    lower: object
    band: tuple = (0.0, math.inf)
    name: str = "tracking"

    def delta_r(self, w):
        """delta_R(w) = Lm T_RU - Lm T_RL, dB."""
        w = np.asarray(w, dtype=float)
        return db(frequency_response(as_tf(self.upper), w)) - db(frequency_response(as_tf(self.lower), w))

    def excess(self, lo, ratio, p_o, w):
        li, one = _per_plant(lo, ratio)
        t = db(li) - db(one)
        return t.max(axis=-1) - t.min(axis=-1) - self.delta_r(w)


def damping_for_overshoot(overshoot):
    """Damping ratio of a second-order system with peak overshoot `overshoot` (fraction, 0.02 = 2 %).

    Examples
    --------
    >>> round(damping_for_overshoot(0.02), 4)
    0.7797
    """
    overshoot = check_real("overshoot", overshoot, "", 0.0, 1.0, open_low=True, open_high=True)
    lg = math.log(overshoot)
    return -lg / math.sqrt(math.pi ** 2 + lg ** 2)


def tracking_models(overshoot, settling_time, zero=None, lower_pole=None, lower_extra=(), settle_factor=4.0):
    """T_RU and T_RL from time-domain figures of merit (section 4.4.1).

    T_RU is the second-order model of eq. (10) with the damping of the
    overshoot and ``zeta omega_n = settle_factor / settling_time``,
    augmented (eq. 15) by a zero at ``-zero`` (unity DC gain) to widen
    delta_R above crossover. T_RL is the over-damped ``a/(s + a)`` (eq. 43)
    with ``a = lower_pole`` (default settle_factor / settling_time), times
    the far poles ``lower_extra`` (eq. 16, unity DC gain each).

    Parameters
    ----------
    overshoot : float
        Allowed peak overshoot, fraction.
    settling_time : float
        Allowed settling time, s (1 ms to 1e6 s).
    zero : float, optional
        Zero of T_RU, rad/s (positive: at s = -zero).
    lower_pole : float, optional
        First-order pole of T_RL, rad/s.
    lower_extra : sequence of float
        Further real poles of T_RL, rad/s.
    settle_factor : float
        4 for the 2 % settling time of 4 / (zeta omega_n).

    Returns
    -------
    tuple of control.TransferFunction
        ``(T_RU, T_RL)``.
    """
    # from 1 ms: a shorter one puts wn^2 beyond what a float holds
    settling_time = check_real("settling time", settling_time, "s", 1e-3, 1e6)
    settle_factor = check_real("settle factor", settle_factor, "", 0.0, 100.0, open_low=True)
    if zero is not None:
        zero = check_real("zero of T_RU", zero, "rad/s", 1e-6, 1e9)
    if lower_pole is not None:
        lower_pole = check_real("pole of T_RL", lower_pole, "rad/s", 1e-6, 1e9)
    lower_extra = [check_real("further pole of T_RL", p, "rad/s", 1e-6, 1e9) for p in lower_extra]
    zeta = damping_for_overshoot(overshoot)
    sigma = settle_factor / settling_time
    wn = sigma / zeta
    upper = control.tf([wn ** 2], [1.0, 2 * zeta * wn, wn ** 2])
    if zero is not None:
        upper = upper * control.tf([1.0 / zero, 1.0], [1.0])
    a = sigma if lower_pole is None else lower_pole
    lower = control.tf([a], [1.0, a])
    for p in lower_extra:
        lower = lower * control.tf([p], [1.0, p])
    return upper, lower
