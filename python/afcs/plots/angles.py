"""Angles as engineers read them in figures: degrees, without the jumps of a wrap."""

from __future__ import annotations

import numpy as np

#: Timeseries columns that are Euler angles (rad), drawn with :func:`continuous_deg`.
EULER = ("phi", "theta", "psi")


def continuous_deg(angle_rad):
    """An Euler angle (rad) in degrees without the jumps of its +-180 deg wrap, starting in (-180, 180]:
    a heading through north, or a roll about +-180 deg, drawn as the motion it is.

    Examples
    --------
    >>> [round(float(x), 1) for x in continuous_deg([6.2, 6.28, 0.01])]
    [-4.8, -0.2, 0.6]
    """
    y = np.degrees(np.unwrap(np.asarray(angle_rad, dtype=float)))
    if len(y):
        y -= 360.0 * np.ceil((y[0] - 180.0) / 360.0)
    return y


def is_euler(column):
    """Whether a timeseries column is an Euler angle (``psi``, ``load_phi``...)."""
    return column.rsplit("_", 1)[-1] in EULER


__all__ = ["EULER", "continuous_deg", "is_euler"]
