"""Reference trajectories for tracking laws.

A :class:`Waypoints` trajectory moves between points along quintic
(minimum-jerk) segments: position, velocity and acceleration are continuous
and velocity and acceleration are zero at each waypoint, so a law can feed
the acceleration forward.
"""

from __future__ import annotations

import math
from typing import NamedTuple


class ReferencePoint(NamedTuple):
    """Reference at one instant: position, velocity, acceleration (3-tuples, SI)."""

    pos: tuple
    vel: tuple
    acc: tuple


_minimum_jerk = None


def _load_kernel():
    """Import the compiled evaluation on first use (numba is not needed to list scenarios)."""
    global _minimum_jerk
    if _minimum_jerk is None:
        from .kernels import minimum_jerk

        _minimum_jerk = minimum_jerk
    return _minimum_jerk


class Waypoints:
    """Piecewise minimum-jerk trajectory through timed waypoints.

    Parameters
    ----------
    times : sequence of float
        Strictly increasing times, s. Before the first the reference holds the
        first point; after the last it holds the last.
    points : sequence of 3-sequences
        Positions at those times, m (any frame; the law defines it).

    Examples
    --------
    >>> w = Waypoints([0.0, 2.0], [(0, 0, 0), (1, 0, 0)])
    >>> w(1.0).pos[0], w(1.0).vel[0] > 0, w(2.0).vel[0]
    (0.5, True, 0.0)
    """

    def __init__(self, times, points):
        self.times = [float(t) for t in times]
        self.points = [tuple(float(c) for c in p) for p in points]
        if len(self.times) != len(self.points) or len(self.times) < 1:
            raise ValueError("times and points must have the same, non-zero length")
        if any(len(p) != 3 for p in self.points):
            raise ValueError("each waypoint must have 3 coordinates")
        if any(b <= a for a, b in zip(self.times, self.times[1:])):
            raise ValueError("waypoint times must increase strictly")
        import numpy as np

        _load_kernel()
        # the arrays the compiled evaluation reads (a law may evaluate them in its own kernel)
        self.time_array = np.array(self.times)
        self.point_array = np.array(self.points).reshape(len(self.points), 3)

    @property
    def t_end(self):
        """Time of the last waypoint, s."""
        return self.times[-1]

    def __call__(self, t):
        """Return the :class:`ReferencePoint` at time `t` (s)."""
        v = (_minimum_jerk or _load_kernel())(self.time_array, self.point_array, float(t))
        return ReferencePoint(v[0:3], v[3:6], v[6:9])


class Circle:
    """A horizontal circle at constant height, entered from rest with a smooth spin-up.

    The angle round the centre runs as ``theta(t)``, whose rate rises from 0 to
    ``2 pi / period`` over `ramp` s along a quintic blend (continuous
    acceleration), then stays constant.

    Parameters
    ----------
    start : (float, float, float)
        Point where the circle begins, north-east-down, m; held before `t_start`.
    radius : float
        m, > 0.
    period : float
        Time for one turn at full rate, s, > 0.
    t_start : float
        When the vehicle leaves `start`, s.
    ramp : float
        Spin-up time, s (>= 0).
    start_angle : float
        Bearing of `start` seen from the centre, rad from north: 0 puts the
        centre `radius` m south of `start`, and the turn is clockwise seen
        from above (north, then east, in NED).

    Examples
    --------
    >>> c = Circle((0.0, 0.0, -1.0), radius=1.0, period=10.0, ramp=0.0)
    >>> [round(v, 6) for v in c(0.0).pos], [round(v, 6) for v in c(5.0).pos]
    ([0.0, 0.0, -1.0], [-2.0, 0.0, -1.0])
    """

    def __init__(self, start, radius, period, t_start=0.0, ramp=2.0, start_angle=0.0):
        if radius <= 0 or period <= 0 or ramp < 0:
            raise ValueError("radius and period must be > 0, ramp >= 0")
        self.start = tuple(float(v) for v in start)
        self.radius, self.omega = float(radius), 2.0 * math.pi / float(period)
        self.t_start, self.ramp, self.a0 = float(t_start), float(ramp), float(start_angle)
        n, e, _ = self.start
        self.centre = (n - radius * math.cos(start_angle), e - radius * math.sin(start_angle))

    def _angle(self, tau):
        """Angle turned, its rate and acceleration, ``tau`` s after the start."""
        w, T = self.omega, self.ramp
        if tau <= 0:
            return 0.0, 0.0, 0.0
        if T == 0 or tau >= T:
            a0 = 0.5 * w * T if T else 0.0          # a quintic ramp's average is half
            return a0 + w * (tau - T if T else tau), w, 0.0
        s = tau / T
        blend = 10 * s ** 3 - 15 * s ** 4 + 6 * s ** 5           # rate share
        integral = T * (2.5 * s ** 4 - 3 * s ** 5 + s ** 6)      # its integral over time
        dblend = (30 * s ** 2 - 60 * s ** 3 + 30 * s ** 4) / T
        return w * integral, w * blend, w * dblend

    def __call__(self, t):
        """The :class:`ReferencePoint` at time `t` (s)."""
        th, dth, ddth = self._angle(t - self.t_start)
        a = self.a0 + th
        c, s = math.cos(a), math.sin(a)
        r = self.radius
        pos = (self.centre[0] + r * c, self.centre[1] + r * s, self.start[2])
        vel = (-r * s * dth, r * c * dth, 0.0)
        acc = (-r * (c * dth * dth + s * ddth), r * (-s * dth * dth + c * ddth), 0.0)
        return ReferencePoint(pos, vel, acc)
