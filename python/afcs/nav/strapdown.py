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
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..earth import OMEGA_E, normal_gravity, radii_of_curvature
from ..errors import ParameterError
from .frames import cross, earth_rate_l, transport_rate_l
from .rotations import dcm_from_quat, euler_from_dcm, quat_from_rotvec, quat_multiply

__all__ = ["COLUMNS", "NavState", "SCALAR", "Strapdown", "compensate", "mechanise"]


def compensate(dtheta, dv, prev=None, ops=None):
    """The rotation vector and the velocity increment of one interval, from the IMU's raw sums.

    The two-sample coning correction turns the angle increment into the
    rotation vector of the interval; the rotation and sculling corrections
    turn the velocity increment, summed in moving body axes, into the
    interval's start axes.

    Parameters
    ----------
    dtheta, dv : array_like
        The interval's angle (rad) and velocity (m/s) increments: 3-vectors,
        or 3 x k arrays of k solutions with ``ops=COLUMNS``.
    prev : tuple of array_like, optional
        The previous interval's ``(dtheta, dv)``; without it only the
        rotation correction applies.
    ops : optional
        :data:`SCALAR` (default) or :data:`COLUMNS`.

    Returns
    -------
    tuple of numpy.ndarray
        ``(alpha, dv_start)``.
    """
    cr = (ops or SCALAR).cross
    dth, dvb = np.asarray(dtheta, dtype=float), np.asarray(dv, dtype=float)
    alpha, dvc = dth, dvb + 0.5 * cr(dth, dvb)
    if prev is not None:
        pth, pdv = prev
        alpha = dth + cr(pth, dth) / 12.0
        dvc = dvc + (cr(pth, dvb) + cr(pdv, dth)) / 12.0
    return alpha, dvc


class _Scalar:
    """The mechanisation's operations on one solution: 3-vectors and quaternions as arrays of 3 and 4."""

    cross = staticmethod(cross)
    qmul = staticmethod(quat_multiply)
    quat_from_rotvec = staticmethod(quat_from_rotvec)
    cos = staticmethod(math.cos)

    @staticmethod
    def rotate(q, x):
        return dcm_from_quat(q) @ x

    @staticmethod
    def frame_rates(lat, h, v):
        return earth_rate_l(lat), transport_rate_l(lat, h, v)

    @staticmethod
    def normalise(q):
        return q / np.linalg.norm(q)


#: Levi-Civita symbol: ``cross(a, b)_i = EPS_ijk a_j b_k``.
_EPS = np.zeros((3, 3, 3))
for _i, _j, _k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
    _EPS[_i, _j, _k], _EPS[_i, _k, _j] = 1.0, -1.0
#: Hamilton's product's structure constants, from quat_multiply itself: ``(p q)_i = QM_ijk p_j q_k``.
_QM = np.stack([np.stack([quat_multiply(a, b) for b in np.eye(4)], axis=1) for a in np.eye(4)], axis=1)


class _Columns:
    """The same operations on k solutions at once, components first (3 x k, 4 x k: a solution per column).

    Products of vectors and of quaternions are single einsum calls over their structure constants: a
    numpy call costs about a microsecond whatever the size, so 31 sigma points cost what a few do.
    """

    @staticmethod
    def cross(a, b):
        return np.einsum("ijk,jn,kn->in", _EPS, a, b)

    @staticmethod
    def qmul(p, q):
        return np.einsum("ijk,jn,kn->in", _QM, p, q)

    @staticmethod
    def quat_from_rotvec(alpha):
        """``(cos a/2, sin(a/2)/a alpha)``; below 1e-8 rad ``sin(a/2)/a`` is 1/2 to double precision."""
        a = np.sqrt(alpha[0] * alpha[0] + alpha[1] * alpha[1] + alpha[2] * alpha[2])
        s = np.divide(np.sin(0.5 * a), a, out=np.full_like(a, 0.5), where=a > 1e-8)
        return np.concatenate([np.cos(0.5 * a)[None], s * alpha])

    cos = staticmethod(np.cos)

    @classmethod
    def rotate(cls, q, x):
        """``R(q) x``: ``x + w t + u x t`` with ``t = 2 u x x``."""
        u = q[1:]
        t = 2.0 * cls.cross(u, x)
        return x + q[0] * t + cls.cross(u, t)

    @staticmethod
    def frame_rates(lat, h, v):
        m, n = radii_of_curvature(lat)
        c, s = np.cos(lat), np.sin(lat)
        w_ie = np.array([np.zeros_like(lat), OMEGA_E * c, OMEGA_E * s])
        w_el = np.array([-v[1] / (m + h), v[0] / (n + h), v[0] * (s / c) / (n + h)])
        return w_ie, w_el

    @staticmethod
    def normalise(q):
        return q / np.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])


#: Operations on one solution, and on k solutions as columns (:func:`mechanise`).
SCALAR, COLUMNS = _Scalar, _Columns


def mechanise(lat, lon, h, v, q, alpha, dvc, dt, hold_height=None, hold_vu=0.0, ops=SCALAR):
    """One step of eqs 55-59 and 63 on compensated increments (:func:`compensate`): the solution at the
    end of the interval. :meth:`Strapdown.step` uses it on one solution, the UKF's sigma points on 31.

    Parameters
    ----------
    lat, lon, h : float or numpy.ndarray
        Position, rad, rad, m ((k,) arrays with ``ops=COLUMNS``).
    v : numpy.ndarray
        ENU velocity, m/s (3, or 3 x k).
    q : numpy.ndarray
        Attitude ``q_b^l`` (4, or 4 x k).
    alpha, dvc : numpy.ndarray
        Rotation vector (rad) and velocity increment in the interval's start axes (m/s).
    dt : float
        The interval, s.
    hold_height : float or numpy.ndarray, optional
        The height held, m, and with it the vertical velocity at `hold_vu` (m/s; zero for an external
        height, a sigma point's own error for the UKF).
    ops
        :data:`SCALAR` or :data:`COLUMNS`.

    Returns
    -------
    tuple
        ``(lat, lon, h, v, q)``.
    """
    if not dt > 0.0:
        raise ParameterError(f"IMU interval {dt!r} s: must be positive")
    cr = ops.cross
    w_ie, w_el = ops.frame_rates(lat, h, v)
    zeta = (w_ie + w_el) * dt
    rf = ops.rotate(q, dvc)
    # the specific force's increment in the l-frame, the frame's half-step rotation taken out
    df = rf - 0.5 * cr(zeta, rf)
    v1 = v + df - cr(2.0 * w_ie + w_el, v) * dt
    v1[2] = v1[2] - normal_gravity(lat, h) * dt
    if hold_height is not None:
        v1[2] = hold_vu
    vm = 0.5 * (v + v1)
    m, _ = radii_of_curvature(lat)
    lat_m = lat + 0.5 * vm[1] / (m + h) * dt
    h_m = h + 0.5 * vm[2] * dt
    m, n = radii_of_curvature(lat_m)
    lat1 = lat + vm[1] / (m + h_m) * dt
    lon1 = lon + vm[0] / ((n + h_m) * ops.cos(lat_m)) * dt
    if hold_height is None:
        h1 = h + vm[2] * dt
    else:
        h1 = np.broadcast_to(hold_height, np.shape(h)).astype(float) if ops is COLUMNS else hold_height
    # the l-frame's rotation at mid-step, then the body's increment
    w_ie, w_el = ops.frame_rates(lat_m, h_m, vm)
    q1 = ops.qmul(ops.qmul(ops.quat_from_rotvec(-(w_ie + w_el) * dt), q), ops.quat_from_rotvec(alpha))
    return lat1, lon1, h1, v1, ops.normalise(q1)


@dataclass
class NavState:
    """A navigation solution (SI): geodetic position, ENU velocity, attitude ``q_b^l``, its time."""

    lat: float
    lon: float
    h: float
    v: np.ndarray
    q: np.ndarray
    t: float = 0.0

    @property
    def dcm(self):
        """``R_b^l``."""
        return dcm_from_quat(self.q)

    @property
    def euler(self):
        """Roll, pitch, yaw (rad)."""
        return euler_from_dcm(self.dcm)

    def copy(self):
        return NavState(self.lat, self.lon, self.h, self.v.copy(), self.q.copy(), self.t)


@dataclass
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

    state: NavState
    coning: bool = True
    hold_height: float | None = None
    _prev: tuple = field(default=None, repr=False)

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
        dth, dvb = np.asarray(dtheta, dtype=float), np.asarray(dv, dtype=float)
        alpha, dvc = compensate(dth, dvb, self._prev if self.coning else None)
        s = self.state
        s.lat, s.lon, s.h, s.v, s.q = mechanise(s.lat, s.lon, s.h, s.v, s.q, alpha, dvc, dt, self.hold_height)
        self._prev = (dth, dvb)
        s.t += dt
        return s
