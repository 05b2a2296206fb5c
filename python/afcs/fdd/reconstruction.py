"""Flight-path reconstruction: the first step of the two-step aerodynamic model identification.

An extended Kalman filter on the kinematic equations of a rigid aircraft,
with the inertial measurement unit (specific force and body rates at the
centre of mass) as its inputs, and air data (true airspeed, angle of attack,
sideslip), attitude and ground velocity as its measurements. It estimates
the body velocity over the ground, the attitude, the accelerometer and gyro
biases and the wind, so that the second step (:mod:`afcs.fdd.aero_id`) gets
consistent states and bias-free accelerations.

State (15): ``u, v, w`` (m/s, body axes, over the ground), ``phi, theta,
psi`` (rad), accelerometer biases ``bx, by, bz`` (m/s^2), gyro biases ``bp,
bq, br`` (rad/s), wind ``wn, we, wd`` (m/s, north-east-down, the air's
velocity over the ground). Kinematics, with ``f`` and ``omega`` the
bias-corrected IMU::

    d/dt (u, v, w) = f + C_bn (0, 0, g) - omega x (u, v, w)
    d/dt (phi, theta, psi) = E(phi, theta) omega

Measurements (9): ``vt, alpha, beta`` of the air-relative velocity
``(u, v, w) - C_bn (wn, we, wd)``, ``phi, theta, psi``, and ``vn, ve, vd``
(``C_nb (u, v, w)``). Biases and wind are random walks. The Earth's rotation
and curvature are left out (over a few minutes of an approach they act like
a bias the filter absorbs); gravity is the normal gravity at the latitude.

The kinematics and their Jacobians are written out and compiled
(:mod:`afcs.fdd.kernels`), for speed at the law's rate (a test checks the
Jacobians against finite differences).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..earth import normal_gravity
from ..errors import ParameterError
from ..lazy import module_on_first_use
from ..validation import check_numbers

#: State names, in order.
STATES = ("u", "v", "w", "phi", "theta", "psi", "bx", "by", "bz", "bp", "bq", "br", "wn", "we", "wd")
#: Measurement names, in order.
MEASUREMENTS = ("vt", "alpha", "beta", "phi", "theta", "psi", "vn", "ve", "vd")
#: IMU input names (signals), in order.
INPUTS = ("fx_cg", "fy_cg", "fz_cg", "p", "q", "r")


#: The compiled arithmetic (afcs.fdd.kernels), imported at the first step: numba is
#: not needed to list the scenarios.
_kernels = module_on_first_use(".kernels", __package__)


def _derivative(x, imu, g, jacobian=True):
    """State derivative and (optionally) its Jacobian (the kinematics of the module docstring).

    Parameters
    ----------
    x : numpy.ndarray
        State (15), :data:`STATES` order, SI.
    imu : sequence of float
        Specific force (m/s^2) and body rates (rad/s), :data:`INPUTS` order.
    g : float
        Gravity, m/s^2.
    jacobian : bool

    Returns
    -------
    tuple
        The derivative (15) and d(derivative)/d(state) (15 x 15), or None for it.
    """
    xdot = np.empty(15)
    a = np.zeros((15, 15))
    _kernels().kinematics(np.asarray(x, dtype=float), np.asarray(imu, dtype=float), float(g), xdot, a,
                          bool(jacobian))
    return xdot, (a if jacobian else None)


def _measurement(x):
    """Predicted measurements (9, :data:`MEASUREMENTS` order, SI) of state `x` and their Jacobian (9 x 15)."""
    h, H = np.empty(9), np.zeros((9, 15))
    _kernels().measurement(np.asarray(x, dtype=float), h, H)
    return h, H


@dataclass(frozen=True)
class ReconstructionSettings:
    """Noise model of :class:`FlightPathReconstruction` (SI, standard deviations).

    The measurement noises should be those of the sensors the filter reads
    (:mod:`afcs.sim.sensors`); the process noises are the IMU's noise
    integrated over a step, and the random walks of the biases and the wind.

    Attributes
    ----------
    accel_noise, gyro_noise : float
        IMU white noise per sample, m/s^2 and rad/s.
    accel_bias_walk, gyro_bias_walk : float
        Bias random walks, m/s^2/sqrt(s) and rad/s/sqrt(s).
    wind_walk : float
        Wind random walk, m/s/sqrt(s) (fast enough to follow a windshear).
    vt_noise, angle_noise, attitude_noise, velocity_noise : float
        Measurement noises: true airspeed (m/s), alpha and beta (rad),
        attitude (rad), ground velocity (m/s).
    p0 : tuple of float
        Initial standard deviations: velocity, attitude, accelerometer bias,
        gyro bias, wind.
    wind_gate, wind_reset : float
        When the normalised innovation squared exceeds `wind_gate` (``math.inf``: never) the
        wind's standard deviation is widened by `wind_reset` (m/s) before
        the update: a windshear front is taken as wind. The gate, 100, is far
        beyond the chi-square's own tail (9 degrees of freedom: 27.9 at
        99.9 %, which a 20 Hz filter crosses every 50 s) because the filter
        does not model the sensors' different delays: rolling into a turn
        gives up to 46 on the B747RECOVER's default sensors, an 8 m/s
        crosswind step over 1100.
    """

    accel_noise: float = 0.02
    gyro_noise: float = 2e-4
    accel_bias_walk: float = 1e-3
    gyro_bias_walk: float = 1e-5
    wind_walk: float = 0.5
    vt_noise: float = 0.3
    angle_noise: float = 2e-3
    attitude_noise: float = 5e-4
    velocity_noise: float = 0.1
    p0: tuple = (1.0, 0.01, 0.05, 0.002, 3.0)
    #: Fields where an infinity is a setting: no wind gate.
    UNBOUNDED: ClassVar[tuple] = ("wind_gate",)

    wind_gate: float = 100.0
    wind_reset: float = 5.0

    def __post_init__(self):
        check_numbers(self)
        vals = [self.accel_noise, self.gyro_noise, self.accel_bias_walk, self.gyro_bias_walk, self.wind_walk,
                self.vt_noise, self.angle_noise, self.attitude_noise, self.velocity_noise, *self.p0]
        if len(self.p0) != 5 or not all(math.isfinite(v) and v > 0 for v in vals):
            raise ParameterError("reconstruction noises must be positive and finite (p0: five values)")


@dataclass
class Reconstruction:
    """What the filter gives at a step (SI).

    Attributes
    ----------
    x : numpy.ndarray
        State estimate, :data:`STATES` order.
    specific_force : numpy.ndarray
        Bias-corrected specific force at the CG, body axes, m/s^2.
    rates : numpy.ndarray
        Bias-corrected body rates, rad/s.
    vt, alpha, beta : float
        Air-relative velocity of the estimate: m/s, rad, rad.
    innovation : numpy.ndarray
        Measurement minus prediction, :data:`MEASUREMENTS` order.
    nis : float
        Normalised innovation squared, ``y' S^-1 y``: chi-square with 9
        degrees of freedom while the filter's model holds; large when it does
        not (a gust front, a windshear, a sensor fault).
    """

    x: np.ndarray
    specific_force: np.ndarray
    rates: np.ndarray
    vt: float
    alpha: float
    beta: float
    innovation: np.ndarray = field(default_factory=lambda: np.zeros(9))
    nis: float = 0.0

    @property
    def wind(self):
        """Wind estimate, north-east-down, m/s."""
        return self.x[12:15]


class FlightPathReconstruction:
    """Extended Kalman filter of the flight path (see the module docstring).

    Parameters
    ----------
    dt : float
        Step, s (the law's period).
    settings : ReconstructionSettings, optional

    Examples
    --------
    Level flight at 100 m/s with a 5 m/s wind from the west, measured
    perfectly: the filter holds the state and finds no bias.

    >>> fpr = FlightPathReconstruction(0.025)
    >>> m = dict(fx_cg=0.0, fy_cg=0.0, fz_cg=-9.81, p=0.0, q=0.0, r=0.0, vt=95.0, alpha=0.0,
    ...          beta=0.0, phi=0.0, theta=0.0, psi=math.pi / 2, vn=0.0, ve=100.0, vd=0.0, lat=0.9)
    >>> fpr.reset(m)
    >>> for _ in range(200):
    ...     est = fpr.update(m)
    >>> round(est.vt, 3), round(float(est.wind[1]), 3)
    (95.0, 5.0)
    """

    measures = INPUTS + MEASUREMENTS + ("lat",)

    def __init__(self, dt, settings=None):
        if not (dt > 0 and math.isfinite(dt)):
            raise ParameterError(f"reconstruction step must be positive, got {dt!r}")
        self.dt = float(dt)
        self.s = settings or ReconstructionSettings()
        s, d = self.s, self.dt
        q = np.concatenate([np.full(3, (s.accel_noise * d) ** 2), np.full(3, (s.gyro_noise * d) ** 2),
                            np.full(3, s.accel_bias_walk ** 2 * d), np.full(3, s.gyro_bias_walk ** 2 * d),
                            np.full(3, s.wind_walk ** 2 * d)])
        self.Q = np.diag(q)
        self.R = np.diag(np.array([s.vt_noise, s.angle_noise, s.angle_noise, s.attitude_noise, s.attitude_noise,
                                   s.attitude_noise, s.velocity_noise, s.velocity_noise, s.velocity_noise]) ** 2)
        self.x = np.zeros(15)
        self.P = np.eye(15)
        # work arrays of update(), filled by the compiled kinematics (the Jacobians' zeros stay)
        self._imu, self._k1, self._k2, self._c = np.zeros(6), np.zeros(15), np.zeros(15), np.zeros(9)
        self._meas = np.zeros(len(MEASUREMENTS))
        self._A, self._h, self._H = np.zeros((15, 15)), np.zeros(9), np.zeros((9, 15))

    def reset(self, m):
        """Initialise from one set of measurements `m` (signal name -> SI)."""
        phi, theta, psi = m["phi"], m["theta"], m["psi"]
        ct, st, cf, sf, cp, sp = (math.cos(theta), math.sin(theta), math.cos(phi), math.sin(phi),
                                  math.cos(psi), math.sin(psi))
        cnb = np.array([[ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
                        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
                        [-st, sf * ct, cf * ct]])
        vg_b = cnb.T @ np.array([m["vn"], m["ve"], m["vd"]])
        a, b, vt = m["alpha"], m["beta"], m["vt"]
        va_b = vt * np.array([math.cos(a) * math.cos(b), math.sin(b), math.sin(a) * math.cos(b)])
        wind = cnb @ (vg_b - va_b)
        self.x = np.concatenate([vg_b, [phi, theta, psi], np.zeros(6), wind])
        p0 = self.s.p0
        self.P = np.diag(np.repeat(np.array(p0) ** 2, 3))
        self.g = normal_gravity(m["lat"])

    def update(self, m):
        """One step: predict with the IMU in `m`, correct with its air data, attitude and velocity.

        Returns
        -------
        Reconstruction
        """
        imu, meas, s = self._imu, self._meas, self.s
        imu[:] = [m[n] for n in INPUTS]
        meas[:] = [m[n] for n in MEASUREMENTS]
        # the prediction, the covariance, the gain (with the wind gate) and the correction in one call
        kern = _kernels()
        x, P, y, nis, ok = kern.reconstruction_step(self.x, self.P, imu, meas, self.g, self.dt, self.Q, self.R,
                                                    s.wind_gate, s.wind_reset, self._k1, self._k2, self._A, self._h,
                                                    self._H)
        if not ok:
            raise ParameterError("flight-path reconstruction: innovation covariance not positive")
        self.x, self.P = x, P
        f = imu[:3] - x[6:9]
        om = imu[3:] - x[9:12]
        vt, alpha, beta = kern.air_data(x, self._c)
        return Reconstruction(x.copy(), f, om, vt, alpha, beta, y, float(nis))

    def current(self, m, last):
        """Between updates: the IMU in `m` corrected with the latest biases, the rest of `last`.

        Parameters
        ----------
        m : dict
            Measurements.
        last : Reconstruction
            The latest :meth:`update`'s result.
        """
        x = self.x
        f = np.array([m["fx_cg"] - x[6], m["fy_cg"] - x[7], m["fz_cg"] - x[8]])
        om = np.array([m["p"] - x[9], m["q"] - x[10], m["r"] - x[11]])
        return Reconstruction(last.x, f, om, last.vt, last.alpha, last.beta, last.innovation, last.nis)


__all__ = ["FlightPathReconstruction", "INPUTS", "MEASUREMENTS", "Reconstruction", "ReconstructionSettings",
           "STATES"]
