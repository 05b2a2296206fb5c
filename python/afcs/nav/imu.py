"""IMU error models (book ch. 1 section 4, eqs 87-88, 112, 118-119) and grade presets.

Each triad reads, per eq (112) for the accelerometers and eq (118) for the
gyros, ``l = (I + S + N) x + b + e``: the true value `x` through scale-factor
errors `S` (diagonal) and non-orthogonality `N` (off-diagonal), plus a bias
and the noise terms of eq (119): white noise, a first-order Gauss-Markov
drift (eqs 87-88), a random walk, and the quantisation of the output. The
output is the increment over each sample interval (angle, velocity), as a
strapdown IMU gives it; quantisation keeps its residual so no increment is
lost, only delayed.

The constant errors (turn-on bias, scale factor, non-orthogonality) are
drawn once per IMU from their standard deviations; the random processes
run from the same seed. Every number of a preset carries its source;
where a datasheet gives a tolerance (``+-x``) rather than a standard
deviation, it is taken as a 3-sigma bound (a manufacturer's limit), which
the preset says.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import ClassVar

import numpy as np

from ..errors import ParameterError, UnknownNameError
from ..validation import check_numbers

__all__ = ["GRADES", "Imu", "ImuGrade", "SensorErrors", "get_grade"]

DEG, HOUR, G0 = math.pi / 180.0, 3600.0, 9.80665
MICRO_G, MILLI_G, FT = 1e-6 * G0, 1e-3 * G0, 0.3048


@dataclass(frozen=True)
class SensorErrors:
    """Error model of one triad (SI: rad/s for gyros, m/s^2 for accelerometers).

    Attributes
    ----------
    bias : float
        Standard deviation of the turn-on bias of each axis.
    scale : float
        Standard deviation of each axis' scale-factor error (fraction).
    cross : float
        Standard deviation of each off-diagonal non-orthogonality term (rad).
    noise : float
        White-noise density (angle or velocity random walk), unit/sqrt(Hz).
    gm_sigma, gm_tau : float
        Gauss-Markov drift: steady standard deviation and correlation time (s); 0: none.
    random_walk : float
        Bias random walk density, unit/s/sqrt(Hz); 0: none.
    lsb : float
        Quantum of the rate output (unit); 0: none.
    """

    bias: float = 0.0
    scale: float = 0.0
    cross: float = 0.0
    noise: float = 0.0
    gm_sigma: float = 0.0
    gm_tau: float = 0.0
    random_walk: float = 0.0
    lsb: float = 0.0

    def __post_init__(self):
        check_numbers(self)
        for k in ("bias", "scale", "cross", "noise", "gm_sigma", "gm_tau", "random_walk", "lsb"):
            if getattr(self, k) < 0.0:
                raise ParameterError(f"IMU error {k} = {getattr(self, k)}: must not be negative")
        if self.gm_sigma > 0.0 and not self.gm_tau > 0.0:
            raise ParameterError("a Gauss-Markov drift needs its correlation time gm_tau > 0")


@dataclass(frozen=True)
class ImuGrade:
    """A named IMU: gyro and accelerometer errors, and where the numbers come from."""

    name: str
    gyro: SensorErrors
    accel: SensorErrors
    source: str

    def scaled(self, factor):
        """The same IMU with every error multiplied by `factor` (0: a perfect IMU)."""
        def sc(e):
            return replace(e, **{k: getattr(e, k) * factor for k in ("bias", "scale", "cross", "noise", "gm_sigma",
                                                                      "random_walk", "lsb")})
        return replace(self, gyro=sc(self.gyro), accel=sc(self.accel))


#: Grade presets. Biases and noise are 1-sigma as the sheets give them, unless said otherwise.
GRADES = {
    # Honeywell HG9900 IMU brochure N61-1638-000-000 (ring-laser gyros): gyro bias 0.0035 deg/h,
    # angle random walk 0.002 deg/sqrt(h), scale factor 5 ppm; accelerometer bias 25 micro-g, scale
    # factor 100 ppm. The sheet lists no velocity random walk and no axis misalignment: none here.
    "navigation": ImuGrade(
        "navigation",
        SensorErrors(bias=0.0035 * DEG / HOUR, scale=5e-6, noise=0.002 * DEG / math.sqrt(HOUR)),
        SensorErrors(bias=25.0 * MICRO_G, scale=100e-6),
        "Honeywell HG9900 brochure N61-1638-000-000"),
    # Honeywell HG1700 brochure N61-1619-000-001 (higher-end versions): gyro bias 1 deg/h, angle random
    # walk 0.125 deg/sqrt(h); accelerometer bias 1 mg, velocity random walk 0.065 ft/s/sqrt(h). The
    # sheet gives no scale factors or misalignment: none here.
    "tactical": ImuGrade(
        "tactical",
        SensorErrors(bias=1.0 * DEG / HOUR, noise=0.125 * DEG / math.sqrt(HOUR)),
        SensorErrors(bias=1.0 * MILLI_G, noise=0.065 * FT / math.sqrt(HOUR)),
        "Honeywell HG1700 brochure N61-1619-000-001"),
    # InvenSense MPU-9250 product specification PS-MPU-9250A-01 rev. 1.0, tables 1-2, uncalibrated:
    # gyro zero-rate offset +-5 deg/s, sensitivity tolerance +-3 %, cross-axis +-2 %, noise
    # 0.01 deg/s/sqrt(Hz), 16.4 LSB per deg/s at +-2000 deg/s; accelerometer zero-g offset +-60 mg
    # (x, y; +-80 mg z, here the x-y figure), sensitivity +-3 %, cross-axis +-2 %, noise
    # 300 micro-g/sqrt(Hz), 2048 LSB per g at +-16 g. Tolerances (+-) taken as 3 sigma.
    "consumer": ImuGrade(
        "consumer",
        SensorErrors(bias=5.0 * DEG / 3.0, scale=0.03 / 3.0, cross=0.02 / 3.0, noise=0.01 * DEG,
                     lsb=DEG / 16.4),
        SensorErrors(bias=60.0 * MILLI_G / 3.0, scale=0.03 / 3.0, cross=0.02 / 3.0, noise=300.0 * MICRO_G,
                     lsb=G0 / 2048.0),
        "InvenSense MPU-9250 product specification PS-MPU-9250A-01 rev. 1.0"),
}


def get_grade(name):
    """The preset called `name` (:data:`GRADES`)."""
    try:
        return GRADES[name]
    except KeyError:
        raise UnknownNameError("IMU grade", name, sorted(GRADES)) from None


class _Triad:
    """One triad's errors drawn and run at a fixed interval (:func:`afcs.nav.kernels.triad_increment`)."""

    def __init__(self, e, dt, rng):
        self.e, self.dt = e, dt
        self.bias = rng.normal(0.0, e.bias, 3) if e.bias > 0 else np.zeros(3)
        m = np.diag(rng.normal(0.0, e.scale, 3)) if e.scale > 0 else np.zeros((3, 3))
        if e.cross > 0:
            off = rng.normal(0.0, e.cross, (3, 3))
            np.fill_diagonal(off, 0.0)
            m = m + off
        self.matrix = np.eye(3) + m
        # (gm, walk, quantisation residual), the random processes' state
        self.state = np.zeros(9)
        if e.gm_sigma > 0:
            self.state[0:3] = rng.normal(0.0, e.gm_sigma, 3)
        phi = math.exp(-dt / e.gm_tau) if e.gm_sigma > 0 else 0.0
        # the standard deviations of the drift's, the walk's and the white noise's increments over dt (white
        # noise of density N: its increment has standard deviation N sqrt(dt)); 0: no such term
        self.p = np.array([dt, phi, e.gm_sigma * math.sqrt(1.0 - phi * phi) if e.gm_sigma > 0 else 0.0,
                           e.random_walk * math.sqrt(dt), e.noise * math.sqrt(dt), e.lsb])
        #: standard normal draws per interval: three for each term present
        self.draws = 3 * int(e.gm_sigma > 0) + 3 * int(e.random_walk > 0) + 3 * int(e.noise > 0)


@dataclass
class Imu:
    """A strapdown IMU: the errors of a grade on the true rates and specific forces.

    Parameters
    ----------
    grade : ImuGrade or str
        A preset name (:data:`GRADES`) or an :class:`ImuGrade`.
    rate_hz : float
        Output rate, Hz.
    seed : int
        Seed of the drawn constant errors and of the noise.
    lever_arm : array_like
        The IMU's position from the centre of mass, body axes, m: it senses
        ``f + omega' x r + omega x (omega x r)``.

    Attributes
    ----------
    gyro_bias, accel_bias : numpy.ndarray
        The drawn turn-on biases (rad/s, m/s^2).
    """

    #: Intervals of noise drawn at once.
    BLOCK: ClassVar[int] = 1024

    grade: ImuGrade | str
    rate_hz: float = 100.0
    seed: int = 0
    lever_arm: tuple = (0.0, 0.0, 0.0)
    _g: _Triad = field(init=False, repr=False)
    _a: _Triad = field(init=False, repr=False)

    def __post_init__(self):
        if isinstance(self.grade, str):
            self.grade = get_grade(self.grade)
        if not 1.0 <= self.rate_hz <= 10000.0:
            raise ParameterError(f"IMU rate {self.rate_hz} Hz: outside 1-10,000 Hz")
        self._rng = np.random.default_rng([int(self.seed), 1])
        self.dt = 1.0 / self.rate_hz
        self._g = _Triad(self.grade.gyro, self.dt, self._rng)
        self._a = _Triad(self.grade.accel, self.dt, self._rng)
        self.lever = np.asarray(self.lever_arm, dtype=float)
        if self.lever.shape != (3,) or not np.isfinite(self.lever).all():
            raise ParameterError(f"lever arm {self.lever_arm!r}: three finite numbers (m)")
        # both triads' arrays stacked (gyros row 0), as the compiled chain takes them
        g, a = self._g, self._a
        self.mats, self.biases = np.stack([g.matrix, a.matrix]), np.stack([g.bias, a.bias])
        self.states, self.params = np.stack([g.state, a.state]), np.stack([g.p, a.p])
        # the lever arm and the last rate it saw: (r, omega_prev, has_lever, has_prev)
        self.lever_state = np.zeros(8)
        self.lever_state[0:3] = self.lever
        self.lever_state[6] = float(self.lever.any())
        self._z, self._k = np.zeros((0, g.draws + a.draws)), 0

    def draws(self):
        """This interval's standard normals, gyros' then accelerometers': drawn in blocks of intervals, the
        same sequence as one interval at a time."""
        if self._k >= len(self._z):
            self._z = self.block()
            self._k = 0
        z = self._z[self._k]
        self._k += 1
        return z

    def block(self):
        """The next :attr:`BLOCK` intervals' standard normals (one row an interval): what :meth:`draws` hands
        out row by row, for a caller that walks the rows itself (:class:`afcs.nav.onboard.Navigator`)."""
        return self._rng.standard_normal((self.BLOCK, self._g.draws + self._a.draws))

    @property
    def gyro_bias(self):
        return self.biases[0]

    @property
    def accel_bias(self):
        return self.biases[1]

    @property
    def gyro_draws(self):
        """Standard normal draws of the gyros per interval (the first of :meth:`draws`)."""
        return self._g.draws

    @property
    def accel_draws(self):
        """Standard normal draws of the accelerometers per interval (the last of :meth:`draws`)."""
        return self._a.draws

    def sample(self, omega_ib, f_cg):
        """The increments of one interval for the true body rate and specific force at the CG.

        Parameters
        ----------
        omega_ib : array_like
            Body rate relative to the i-frame, body axes, rad/s.
        f_cg : array_like
            Specific force at the centre of mass, body axes, m/s^2.

        Returns
        -------
        tuple of numpy.ndarray
            ``(dtheta, dv)``: angle (rad) and velocity (m/s) increments.
        """
        from . import kernels     # compiled on first use: importing the grades costs nothing

        w = np.asarray(omega_ib, dtype=float)
        f = np.asarray(f_cg, dtype=float)
        if w.shape != (3,) or f.shape != (3,):
            raise ParameterError(f"IMU sample of shapes {w.shape} and {f.shape}: rate and force of 3 values")
        if self.lever_state[6]:
            ls = self.lever_state
            f = kernels.lever_force(f, w, ls[3:6], bool(ls[7]), ls[0:3], self.dt)
            ls[3:6], ls[7] = w, 1.0
        out = np.empty(6)
        kernels.imu_increments(self.mats, self.biases, self.states, self.params, self._g.draws, self.draws(), w, f,
                               out)
        return out[0:3], out[3:6]
