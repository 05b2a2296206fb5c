"""A bank of identical second-order low-pass filters with their derivative.

Each channel runs ``y'' = w^2 (u - y) - 2 zeta w y'``, discretised exactly
for a zero-order-hold input. It gives the filtered signal ``y`` and its
derivative ``y'``, which is the filtered derivative of ``u``: the angular
accelerations of the identification and of incremental NDI come out of the
same filter as every signal they are compared with, so none lags another.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import expm

from ..errors import ParameterError


class SecondOrderBank:
    """`n` channels of ``w^2 / (s^2 + 2 zeta w s + w^2)`` and their derivatives.

    Parameters
    ----------
    n : int
        Number of channels.
    omega : float
        Natural frequency, rad/s.
    zeta : float
        Damping ratio.
    dt : float
        Step, s.

    Examples
    --------
    >>> bank = SecondOrderBank(1, omega=20.0, zeta=0.7, dt=0.01)
    >>> bank.reset([0.0])
    >>> for k in range(300):
    ...     y, ydot = bank.step([0.5 * k * 0.01])        # a ramp of 0.5 per s
    >>> round(float(ydot[0]), 2), round(float(y[0]), 2)   # the slope, and the ramp delayed by 2 zeta / omega
    (0.5, 1.46)
    """

    def __init__(self, n, omega, zeta, dt):
        if not (omega > 0 and zeta > 0 and dt > 0) or not all(map(math.isfinite, (omega, zeta, dt))):
            raise ParameterError("filter omega, zeta and dt must be positive and finite")
        a = np.array([[0.0, 1.0], [-omega * omega, -2.0 * zeta * omega]])
        b = np.array([0.0, omega * omega])
        m = expm(np.block([[a, b[:, None]], [np.zeros((1, 3))]]) * dt)
        self.ad, self.bd = m[:2, :2], m[:2, 2]
        self._bd_col = self.bd[:, None]
        self.n = int(n)
        self.x = np.zeros((2, self.n))

    def reset(self, u):
        """Start in steady state on input `u` (derivative zero)."""
        self.x = np.vstack([np.asarray(u, dtype=float), np.zeros(self.n)])

    def step(self, u):
        """Advance one step with input `u`; returns ``(y, ydot)`` (arrays of `n`)."""
        self.x = self.ad @ self.x + self._bd_col * np.asarray(u, dtype=float)   # the outer product bd u'
        return self.x[0], self.x[1]


__all__ = ["SecondOrderBank"]
