"""PolyMAX: the poly-reference least-squares complex frequency-domain estimator (book ch. 4, section 4).

The FRF matrix (p outputs, m inputs) is fitted by a right matrix fraction
B(z) A(z)^-1 in the z-domain basis z^r = exp(j w T r), eqs (15)-(17). The
numerators are eliminated from the normal equations (reduced normal
equations), and the denominator's highest coefficient is fixed,
A_na = I: then physical poles come out stable and the mathematical ones
unstable, which gives the clean stabilisation diagrams of Fig. 6(a).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import signal

from ...errors import ParameterError

#: Damping classes of the stabilisation diagram (Table 3): upper bounds (fraction) and markers.
DAMPING_MARKERS = ((0.001, "+"), (0.01, "x"), (0.02, "*"), (0.04, "D"), (0.06, "v"), (np.inf, "^"))


def frf_h1(u, y, fs, nperseg):
    """H1 estimate G(f) = S_uy / S_uu of one input and one or more outputs.

    Parameters
    ----------
    u : array_like
        Input samples.
    y : array_like
        Output samples, shape (n,) or (n, p).
    fs : float
        Sampling rate, Hz.
    nperseg : int
        Welch segment length (its resolution fs / nperseg must resolve the
        lightest damped mode).

    Returns
    -------
    tuple
        ``(f, G)`` with f in Hz and G of shape (len(f), p, 1).
    """
    y = np.asarray(y, dtype=float)
    y = y[:, None] if y.ndim == 1 else y
    f, suu = signal.welch(u, fs=fs, nperseg=nperseg)
    g = np.stack([signal.csd(u, y[:, k], fs=fs, nperseg=nperseg)[1] / suu for k in range(y.shape[1])], axis=1)
    return f, g[:, :, None]


@dataclass(frozen=True)
class Pole:
    """One identified pole: continuous eigenvalue, frequency (Hz) and damping (fraction)."""

    eigenvalue: complex
    frequency_hz: float
    damping: float

    @classmethod
    def from_mode(cls, frequency_hz, damping):
        """The pole of a mode given by its natural frequency (Hz) and damping (fraction)."""
        wn = 2 * np.pi * frequency_hz
        return cls(complex(-damping * wn, wn * np.sqrt(1 - damping ** 2)), float(frequency_hz), float(damping))

    @property
    def marker(self):
        """Table 3's marker of its damping."""
        return next(m for lim, m in DAMPING_MARKERS if self.damping < lim)


def polymax_poles(f, frf, order, dt, weights=None, constraint="highest"):
    """Poles of a PolyMAX fit of order `order` to the FRFs.

    Parameters
    ----------
    f : array_like
        Frequencies, Hz.
    frf : array_like
        Shape (len(f), p, m).
    order : int
        Denominator order n_a (m x m coefficients A_0..A_na, A_na = I).
    dt : float
        Sampling time T of the z-domain basis, s (the band must lie below
        1 / (2 T)).
    weights : array_like, optional
        Per frequency and output, shape (len(f), p); 1 by default.
    constraint : {"highest", "lowest"}
        A_na = I (PolyMAX, the chapter's choice) or A_0 = I (the classical
        one of Fig. 6b). On the 4-DOF chain both find the four modes; at
        order 40 the first leaves 17 stable poles in 1-20 Hz, the second 5,
        so the chapter's contrast in the number of stable mathematical poles
        is not reproduced there.

    Returns
    -------
    list of Pole
        The stable ones (negative real part), with their complex conjugates
        left out; the unstable (mathematical) ones are dropped, as in the
        stabilisation diagram.
    """
    f = np.asarray(f, dtype=float)
    h = np.asarray(frf, dtype=complex)
    if h.ndim != 3 or h.shape[0] != len(f):
        raise ParameterError("frf must have shape (len(f), outputs, inputs)")
    if order < 1:
        raise ParameterError("the model order must be at least 1")
    if np.any(f >= 0.5 / dt):
        raise ParameterError(f"frequencies reach the Nyquist limit {0.5 / dt} Hz of dt = {dt}")
    nf, p, m = h.shape
    w = np.ones((nf, p)) if weights is None else np.asarray(weights, dtype=float)
    omega = np.exp(1j * 2 * np.pi * f[:, None] * dt * np.arange(order + 1)[None, :])  # (nf, n+1)
    if constraint not in ("highest", "lowest"):
        raise ParameterError(f"constraint {constraint!r}: highest or lowest")
    # The reduced normal equations M alpha = 0, M = sum_o (T - S^T R^-1 S), written as M = sum_o R22^T R22
    # with R22 the denominator block of the QR factor of the real-stacked [X Y]: solving the stacked
    # R22 by least squares keeps the condition of the data, not its square (at order 40 the normal
    # equations' answer changed with the LAPACK build).
    rows = []
    nb = order + 1
    for o in range(p):
        x = w[:, o, None] * omega                                      # (nf, n+1)
        y = -(w[:, o, None, None] * omega[:, :, None] * h[:, o, None, :]).reshape(nf, -1)  # (nf, (n+1) m)
        xy = np.hstack([x, y])
        r_fac = np.linalg.qr(np.vstack([xy.real, xy.imag]), mode="r")
        rows.append(r_fac[nb:, nb:])
    r22 = np.vstack(rows)
    k = order * m
    if constraint == "highest":  # A_na = I: the last m x m block of alpha is the identity
        alpha = np.vstack([np.linalg.lstsq(r22[:, :k], -r22[:, k:], rcond=None)[0], np.eye(m)])
    else:  # A_0 = I
        alpha = np.vstack([np.eye(m), np.linalg.lstsq(r22[:, m:], -r22[:, :m], rcond=None)[0]])
    blocks = [alpha[r * m:(r + 1) * m, :] for r in range(order + 1)]
    # det A(z) = 0 is unchanged by A(z) A_na^-1, which makes the polynomial monic
    inv_top = np.linalg.inv(blocks[-1])
    blocks = [b @ inv_top for b in blocks]
    # block companion matrix of the monic matrix polynomial sum_r A_r^T z^r
    comp = np.zeros((k, k))
    if order > 1:
        comp[:k - m, m:] = np.eye(k - m)
    comp[k - m:, :] = -np.hstack([b.T for b in blocks[:order]])
    z = np.linalg.eigvals(comp)
    lam = np.log(z.astype(complex)) / dt
    out = []
    for ev in lam:
        if ev.real < 0 and ev.imag > 0:
            wn = abs(ev)
            out.append(Pole(complex(ev), wn / (2 * np.pi), -ev.real / wn))
    return sorted(out, key=lambda q: q.frequency_hz)


@dataclass
class StabilisationDiagram:
    """Poles of every model order, each marked stable in frequency and damping against the previous order.

    Attributes
    ----------
    orders : list of int
    poles : dict
        Order -> list of Pole.
    stable : dict
        Order -> list of (frequency_stable, damping_stable) per pole.
    f_tol, damping_tol : float
        Relative tolerances of the stability criteria.
    fitted_hz : tuple of float, optional
        Lowest and highest frequency of the FRF that was fitted, Hz.
    """

    orders: list
    poles: dict
    stable: dict = field(default_factory=dict)
    f_tol: float = 0.01
    damping_tol: float = 0.05
    fitted_hz: tuple = None

    def select(self, band=None, min_orders=5, edge=0.02):
        """Physical poles: those stable in frequency and damping over at least `min_orders` consecutive orders.

        Each cluster (poles within `f_tol` in frequency) gives the pole of
        its highest stable order.

        Parameters
        ----------
        band : tuple, optional
            (f_min, f_max) in Hz.
        min_orders : int
        edge : float
            Share of the fitted band's width, at each of its ends, where no
            pole is taken: a pole there stands for the dynamics beyond the
            band that the fit had to account for (on the 4-DOF chain, a
            0.02 %-damped pole at 19.94 Hz, stable over every order, for a
            band fitted up to 20 Hz).

        Returns
        -------
        list of Pole
        """
        lo, hi = (band or (-np.inf, np.inf))
        if self.fitted_hz is not None:
            margin = edge * (self.fitted_hz[1] - self.fitted_hz[0])
            lo, hi = max(lo, self.fitted_hz[0] + margin), min(hi, self.fitted_hz[1] - margin)
        runs = {}  # frequency key -> (count, last pole)
        picked = []
        for n in self.orders:
            new = {}
            for pole, (fs_, ds_) in zip(self.poles[n], self.stable.get(n, [])):
                if not lo <= pole.frequency_hz <= hi:
                    continue
                key = next((kf for kf in runs if abs(kf - pole.frequency_hz) <= self.f_tol * kf), None)
                count = runs[key][0] + 1 if (key is not None and fs_ and ds_) else 1
                new[pole.frequency_hz] = (count, pole)
            runs = new
            for count, pole in runs.values():
                if count >= min_orders:
                    picked = [q for q in picked if abs(q.frequency_hz - pole.frequency_hz) > self.f_tol *
                              pole.frequency_hz] + [pole]
        return sorted(picked, key=lambda q: q.frequency_hz)


def stabilisation_diagram(f, frf, orders, dt, f_tol=0.01, damping_tol=0.05, weights=None, constraint="highest"):
    """PolyMAX fits of every order in `orders`, with the stability marks of each pole.

    A pole is stable in frequency (damping) when the previous order has a
    pole within `f_tol` of its frequency (`damping_tol` of its damping).
    """
    orders = list(orders)
    poles, stable = {}, {}
    prev = []
    for n in orders:
        ps = polymax_poles(f, frf, n, dt, weights, constraint)
        marks = []
        for q in ps:
            near = [r for r in prev if abs(r.frequency_hz - q.frequency_hz) <= f_tol * q.frequency_hz]
            fs_ = bool(near)
            ds_ = fs_ and any(abs(r.damping - q.damping) <= damping_tol * q.damping for r in near)
            marks.append((fs_, ds_))
        poles[n], stable[n] = ps, marks
        prev = ps
    f = np.asarray(f, dtype=float)
    return StabilisationDiagram(orders, poles, stable, f_tol, damping_tol, (float(f.min()), float(f.max())))
