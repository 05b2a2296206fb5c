"""Compiled arithmetic of a sensor suite's measurement (:meth:`afcs.sim.sensors.SensorSuite.measure`).

A fault-tolerant law measures some twenty signals at 40 Hz through its
sensors; in the interpreter their delay lines, drifts, noise, quantisation
and wrapping were a dozen array operations and two draws a step, about a
tenth of the law's step (issue 24). Here they are one pass over the
channels, in the order of evaluation of the NumPy expressions it replaced,
on the same draws (the suite draws its standard normals in blocks: the
sequence its step-by-step draws made), so the measurements are the same bit
for bit, but for the angles wrapped to (-pi, pi]: the C library's sine,
cosine and arctangent may differ from NumPy's own in the last bit.
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import jit


@jit
def measure(buf, k, delay, bias, drift, phi_m, q_m, noise, drawn, markov, noisy, z, q_idx, q_res, pi_idx, two_pi_idx,
            out):
    """One measurement of every channel into `out`, the delay lines' newest row ``buf[k]`` already written.

    Parameters
    ----------
    buf : numpy.ndarray
        The delay lines, one row a step (a ring of its length).
    k : int
        The newest row.
    delay : numpy.ndarray
        Each channel's delay, steps.
    bias, drift : numpy.ndarray
        Each channel's bias and Gauss-Markov drift (the drift advanced in place).
    phi_m, q_m, noise : numpy.ndarray
        The drift's decay and driving standard deviation a step, and the white noise's.
    drawn : numpy.ndarray
        The channels the random streams are drawn for.
    markov, noisy : bool
        Whether any channel drifts, and has noise.
    z : numpy.ndarray
        This step's standard normals: the drifts' (one per drawn channel, when `markov`), then the
        noise's.
    q_idx, q_res : numpy.ndarray
        The quantised channels and their steps.
    pi_idx, two_pi_idx : numpy.ndarray
        The channels wrapped to (-pi, pi] and to [0, 2 pi).
    out : numpy.ndarray
        The measurements, in bound order.
    """
    depth, n = buf.shape
    for j in range(n):
        out[j] = buf[(k - delay[j]) % depth, j] + bias[j]
    c = 0
    if markov:
        for i in range(drawn.size):
            j = drawn[i]
            drift[j] = phi_m[j] * drift[j] + q_m[j] * z[c]
            c += 1
        for j in range(n):
            out[j] = out[j] + drift[j]
    if noisy:
        for i in range(drawn.size):
            j = drawn[i]
            out[j] = out[j] + noise[j] * z[c]
            c += 1
    for i in range(q_idx.size):
        j = q_idx[i]
        out[j] = np.rint(out[j] / q_res[i]) * q_res[i]
    for i in range(pi_idx.size):
        j = pi_idx[i]
        out[j] = math.atan2(math.sin(out[j]), math.cos(out[j]))
    for i in range(two_pi_idx.size):
        j = two_pi_idx[i]
        out[j] = out[j] % (2.0 * math.pi)
