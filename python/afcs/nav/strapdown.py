"""Strapdown mechanisation in the l-frame (book ch. 1 section 3.3, eqs 52-59 and 62-63).

The navigation state is the geodetic position ``r^l = (lat, lon, h)``, the
velocity ``v^l`` (east, north, up) and the attitude ``q_b^l``. Each IMU
sample brings the angle and velocity increments of its interval (what the
sensors output, section 4.1), and one step

- corrects them for coning (the attitude increment of a rotating rate
  vector) and for rotation and sculling of the velocity increment, with
  the two-sample algorithms (the previous sample's increments);
- integrates eq (57): the specific force rotated into the l-frame, less the
  Coriolis and transport terms, plus normal gravity;
- integrates the position with eq (55)'s ``D^-1 v`` at the mid-step velocity;
- updates the attitude with the body's increment and the l-frame's own
  rotation over the step, ``omega_il^l dt`` (eq 59's two terms), as
  quaternions (eq 63).

The vertical channel of a free inertial system is unstable (a height error
raises the computed gravity's error with the free-air gradient, time
constant ``sqrt(R / 2g)``, about 9.5 min); `hold_height` holds it at an
external height (a barometer, a known ground height), as navigation
systems do.

The arithmetic of a step is compiled (:mod:`afcs.nav.kernels`): a solution
is one array (:attr:`NavState.x`) that the step updates in place.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from . import kernels
from .rotations import dcm_from_quat, euler_from_dcm

__all__ = ["NavState", "Strapdown", "compensate", "mechanise", "mechanise_columns"]


def _vec(x, name):
    a = np.asarray(x, dtype=float)
    if a.shape != (3,):
        raise ParameterError(f"{name} of shape {a.shape}: must be 3 values")
    return a


def compensate(dtheta, dv, prev=None):
    """The rotation vector and the velocity increment of one interval, from the IMU's raw sums.

    The two-sample coning correction turns the angle increment into the
    rotation vector of the interval; the rotation and sculling corrections
    turn the velocity increment, summed in moving body axes, into the
    interval's start axes.

    Parameters
    ----------
    dtheta, dv : array_like
        The interval's angle (rad) and velocity (m/s) increments, body axes.
    prev : tuple of array_like, optional
        The previous interval's ``(dtheta, dv)``; without it only the
        rotation correction applies.

    Returns
    -------
    tuple of numpy.ndarray
        ``(alpha, dv_start)``.
    """
    p = np.zeros(6) if prev is None else np.concatenate([_vec(prev[0], "dtheta"), _vec(prev[1], "dv")])
    return kernels.compensate(_vec(dtheta, "dtheta"), _vec(dv, "dv"), p, prev is not None)


def _check_dt(dt):
    if not dt > 0.0:
        raise ParameterError(f"IMU interval {dt!r} s: must be positive")


def mechanise(lat, lon, h, v, q, alpha, dvc, dt, hold_height=None, hold_vu=0.0):
    """One step of eqs 55-59 and 63 on compensated increments (:func:`compensate`): the solution at the
    end of the interval. :meth:`Strapdown.step` runs it in place; :func:`mechanise_columns` on many.

    Parameters
    ----------
    lat, lon, h : float
        Position, rad, rad, m.
    v : array_like
        ENU velocity, m/s.
    q : array_like
        Attitude ``q_b^l``.
    alpha, dvc : array_like
        Rotation vector (rad) and velocity increment in the interval's start axes (m/s).
    dt : float
        The interval, s.
    hold_height : float, optional
        The height held, m, and with it the vertical velocity at `hold_vu` (m/s).

    Returns
    -------
    tuple
        ``(lat, lon, h, v, q)``.
    """
    _check_dt(dt)
    x = NavState(lat, lon, h, v, q).x
    kernels.mechanise(x, _vec(alpha, "alpha"), _vec(dvc, "dvc"), float(dt), hold_height is not None,
                      0.0 if hold_height is None else float(hold_height), float(hold_vu))
    return float(x[0]), float(x[1]), float(x[2]), x[3:6].copy(), x[6:10].copy()


def mechanise_columns(xs, alphas, dvcs, dt, hold_height=None, hold_vu=None):
    """:func:`mechanise` on k solutions at once, in place (the UKF's sigma points).

    Parameters
    ----------
    xs : numpy.ndarray
        k x 11 solutions, rows of :attr:`NavState.x` (C-contiguous float64, updated in place).
    alphas, dvcs : numpy.ndarray
        k x 3 compensated increments.
    dt : float
    hold_height, hold_vu : numpy.ndarray, optional
        Each row's held height (m) and vertical velocity (m/s).
    """
    _check_dt(dt)
    k = xs.shape[0]
    hold = hold_height is not None
    hh = np.zeros(k) if not hold else np.ascontiguousarray(np.broadcast_to(hold_height, (k,)), dtype=float)
    hv = np.zeros(k) if hold_vu is None else np.ascontiguousarray(np.broadcast_to(hold_vu, (k,)), dtype=float)
    kernels.mechanise_columns(xs, np.ascontiguousarray(alphas, dtype=float), np.ascontiguousarray(dvcs, dtype=float),
                              float(dt), hold, hh, hv)


class NavState:
    """A navigation solution (SI): geodetic position, ENU velocity, attitude ``q_b^l``, its time.

    Stored as one array :attr:`x` ``(lat, lon, h, ve, vn, vu, qw, qx, qy, qz, t)``, which the compiled
    mechanisation updates in place; `v` and `q` are views of it.
    """

    __slots__ = ("x",)

    def __init__(self, lat, lon, h, v, q, t=0.0):
        x = np.empty(11)
        x[0], x[1], x[2] = lat, lon, h
        x[3:6] = v
        x[6:10] = q
        x[10] = t
        self.x = x

    lat = property(lambda s: float(s.x[0]), lambda s, val: s.x.__setitem__(0, val))
    lon = property(lambda s: float(s.x[1]), lambda s, val: s.x.__setitem__(1, val))
    h = property(lambda s: float(s.x[2]), lambda s, val: s.x.__setitem__(2, val))
    t = property(lambda s: float(s.x[10]), lambda s, val: s.x.__setitem__(10, val))
    v = property(lambda s: s.x[3:6], lambda s, val: s.x.__setitem__(slice(3, 6), val))
    q = property(lambda s: s.x[6:10], lambda s, val: s.x.__setitem__(slice(6, 10), val))

    @property
    def dcm(self):
        """``R_b^l``."""
        return dcm_from_quat(self.q)

    @property
    def euler(self):
        """Roll, pitch, yaw (rad)."""
        return euler_from_dcm(self.dcm)

    def copy(self):
        out = NavState.__new__(NavState)
        out.x = self.x.copy()
        return out

    def __repr__(self):
        return (f"NavState(lat={self.lat!r}, lon={self.lon!r}, h={self.h!r}, v={self.v.tolist()!r}, "
                f"q={self.q.tolist()!r}, t={self.t!r})")


class Strapdown:
    """The l-frame mechanisation, stepped on IMU increments.

    Parameters
    ----------
    state : NavState
        The initial solution (from an alignment, or given).
    coning : bool
        Two-sample coning and sculling corrections.
    hold_height : float, optional
        Hold the height there (m) and the vertical velocity at zero: the
        vertical channel aided by an external height.

    Attributes
    ----------
    prev : numpy.ndarray or None
        The last interval's raw ``(dtheta, dv)`` (6), the next step's coning and sculling terms; None
        before a step.

    Examples
    --------
    At rest, fed the Earth's rate and the specific force that holds it up,
    the solution stays where it is:

    >>> import math
    >>> from afcs.nav.rotations import dcm_from_euler, quat_from_dcm
    >>> from afcs.nav.frames import earth_rate_l, gravity_l
    >>> lat = math.radians(52.0); r = dcm_from_euler(0.0, 0.0, 0.4)
    >>> s = Strapdown(NavState(lat, 0.1, 10.0, np.zeros(3), quat_from_dcm(r)))
    >>> w_b, f_b = r.T @ earth_rate_l(lat), r.T @ -gravity_l(lat, 10.0)
    >>> for _ in range(600):
    ...     _ = s.step(w_b * 0.01, f_b * 0.01, 0.01)
    >>> bool(np.abs(s.state.v).max() < 1e-9)
    True
    """

    def __init__(self, state, coning=True, hold_height=None):
        self.state, self.coning, self.hold_height = state, bool(coning), hold_height
        self._prev = np.zeros(6)
        self.has_prev = False

    @property
    def prev(self):
        return self._prev.copy() if self.has_prev else None

    @prev.setter
    def prev(self, value):
        self.has_prev = value is not None
        # in place: a Navigator's compiled step holds the array
        self._prev[:] = 0.0 if value is None else np.array(value, dtype=float).reshape(6)

    def step(self, dtheta, dv, dt):
        """Advance by one IMU interval.

        Parameters
        ----------
        dtheta : array_like
            Angle increment of the body relative to the i-frame over the
            interval, body axes, rad.
        dv : array_like
            Velocity increment of the specific force over the interval, body
            axes, m/s.
        dt : float
            The interval, s.

        Returns
        -------
        NavState
            The solution at the end of the interval (the same object, updated).
        """
        _check_dt(dt)
        hold = self.hold_height is not None
        kernels.strapdown_step(self.state.x, self._prev, self.has_prev, _vec(dtheta, "dtheta"), _vec(dv, "dv"),
                               float(dt), self.coning, hold, float(self.hold_height) if hold else 0.0)
        self.has_prev = True
        return self.state
