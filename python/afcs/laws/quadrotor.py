"""Quadrotor geometry and the baseline cascaded PID law (book ch. 5).

The law is the classic cascade: position -> acceleration command -> thrust
and attitude command -> angular acceleration -> body moments -> rotor
thrusts by inverting eq. (8) -> PWM by eq. (9), T_i = K u_i.

Frames are the aerospace ones (north-east-down, body x forward, y right,
z down): roll moment L (T3 - T4), pitch moment L (T2 - T1), yaw moment
c (T3 + T4 - T1 - T2) with c = K_psi / K, for the "+" layout of ch. 5
Fig. 1(b) (rotor 1 back, 2 front, 3 left, 4 right; 1 and 2 clockwise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .base import Law
from .pid import PID, PIDGains


@dataclass(frozen=True)
class QuadrotorGeometry:
    """Parameters a quadrotor law needs, SI.

    Parameters
    ----------
    mass : float
        kg.
    gravity : float
        Local apparent gravity, m/s^2.
    ixx, iyy, izz : float
        Principal moments of inertia, kg m^2.
    arm : float
        Distance from the centre of mass to each rotor, m.
    motor_gain : float
        K of eq. (7): steady thrust per unit PWM, N.
    torque_ratio : float
        Reaction torque per unit thrust, m (K_psi / K).
    pwm_max : float
        Largest PWM a rotor accepts.
    """

    mass: float
    gravity: float
    ixx: float
    iyy: float
    izz: float
    arm: float
    motor_gain: float
    torque_ratio: float
    pwm_max: float

    @property
    def hover_pwm(self):
        """PWM per rotor at which the four thrusts balance the weight: m g / (4 K)."""
        return self.mass * self.gravity / (4.0 * self.motor_gain)

    def mix(self, thrust, roll, pitch, yaw):
        """Rotor PWMs for a total thrust (N) and body moments (N m), unclipped.

        Examples
        --------
        >>> g = QuadrotorGeometry(1.4, 9.8, .03, .03, .04, .2, 120., 1 / 30, .0667)
        >>> [round(u, 6) for u in g.mix(4 * 120 * 0.02, 0.0, 0.0, 0.0)]
        [0.02, 0.02, 0.02, 0.02]
        """
        c = thrust / 4.0
        dl = roll / (2.0 * self.arm)
        dm = pitch / (2.0 * self.arm)
        dn = yaw / (4.0 * self.torque_ratio)
        k = self.motor_gain
        return ((c - dm - dn) / k, (c + dm - dn) / k, (c + dl + dn) / k, (c - dl + dn) / k)


@dataclass
class CascadedPIDSettings:
    """Gains and limits of :class:`CascadedPID` (defaults in one place).

    Gains are in accelerations per error: the law multiplies by mass and
    inertia. Position loop: w_n = 2 rad/s, zeta = 0.9 with integral; attitude
    loop: w_n = 6 rad/s, zeta = 0.8 with integral (poles with the 15 rad/s
    motor lag: -4.6 +/- 8.1j, -5.2, -0.67).
    """

    rate_hz: float = 200.0
    horizontal: PIDGains = field(default_factory=lambda: PIDGains(kp=4.0, ki=1.0, kd=3.6, i_limit=2.0))
    vertical: PIDGains = field(default_factory=lambda: PIDGains(kp=4.0, ki=2.0, kd=3.6, i_limit=4.0))
    attitude: PIDGains = field(default_factory=lambda: PIDGains(kp=36.0, ki=20.0, kd=9.6, i_limit=10.0))
    yaw: PIDGains = field(default_factory=lambda: PIDGains(kp=16.0, ki=4.0, kd=6.0, i_limit=4.0))
    max_tilt: float = math.radians(30.0)


class CascadedPID(Law):
    """Baseline cascaded PID for a "+" quadrotor: position -> attitude -> PWM.

    Parameters
    ----------
    geometry : QuadrotorGeometry
    reference : callable
        ``reference(t)`` returns an object with ``pos``, ``vel``, ``acc``
        (north-east-down, m, m/s, m/s^2), e.g. a
        :class:`afcs.laws.references.Waypoints`.
    settings : CascadedPIDSettings, optional
    heading : float, optional
        Heading to hold, rad; default the heading at reset.
    """

    measures = ("x", "y", "z", "vn", "ve", "vd", "phi", "theta", "psi", "p", "q", "r")
    commands = ("pwm1", "pwm2", "pwm3", "pwm4")
    logs = ("x_ref", "y_ref", "z_ref", "phi_cmd", "theta_cmd")

    def __init__(self, geometry, reference, settings=None, heading=None):
        self.geometry = geometry
        self.reference = reference
        self.settings = settings or CascadedPIDSettings()
        self.rate_hz = self.settings.rate_hz
        self.heading = heading
        self._psi_ref = heading
        self.reset(0.0, None)

    #: Thrust effectiveness the mixing assumes (1 healthy): PWMs are the
    #: healthy ones divided by it. A gain-scheduled law changes it.
    effectiveness = 1.0

    def use_gains(self, settings):
        """Switch to the gains of `settings` (CascadedPIDSettings), keeping the integrators."""
        for pid, gains in ((self._pn, settings.horizontal), (self._pe, settings.horizontal),
                           (self._pd, settings.vertical), (self._roll, settings.attitude),
                           (self._pitch, settings.attitude), (self._yaw, settings.yaw)):
            pid.set_gains(gains)
        self._tilt = settings.max_tilt

    def reset(self, t0, measurements):
        s, dt = self.settings, 1.0 / self.settings.rate_hz
        self._pn, self._pe = PID(s.horizontal, dt), PID(s.horizontal, dt)
        self._pd = PID(s.vertical, dt)
        self._roll, self._pitch = PID(s.attitude, dt), PID(s.attitude, dt)
        self._yaw = PID(s.yaw, dt)
        self._tilt = s.max_tilt
        if measurements is not None and self.heading is None:
            self._psi_ref = measurements["psi"]
        elif self._psi_ref is None:
            self._psi_ref = 0.0

    def step(self, t, m):
        g = self.geometry
        (xr, yr, zr), (vxr, vyr, vzr), (axr, ayr, azr) = self.reference(t)
        a_n = axr + self._pn(xr - m["x"], vxr - m["vn"])
        a_e = ayr + self._pe(yr - m["y"], vyr - m["ve"])
        a_d = azr + self._pd(zr - m["z"], vzr - m["vd"])
        grav = g.gravity
        lift = grav - a_d  # specific thrust needed, m/s^2
        if lift < 0.1 * grav:
            lift = 0.1 * grav
        psi, phi, theta = m["psi"], m["phi"], m["theta"]
        c, s = math.cos(psi), math.sin(psi)
        tilt = self._tilt
        theta_c = math.atan2(-(c * a_n + s * a_e), lift)
        theta_c = tilt if theta_c > tilt else (-tilt if theta_c < -tilt else theta_c)
        phi_c = math.atan2((c * a_e - s * a_n) * math.cos(theta_c), lift)
        phi_c = tilt if phi_c > tilt else (-tilt if phi_c < -tilt else phi_c)
        tilt_cos = math.cos(phi) * math.cos(theta)
        thrust = g.mass * lift / (tilt_cos if tilt_cos > 0.5 else 0.5)
        d_psi = self._psi_ref - psi
        e_psi = math.atan2(math.sin(d_psi), math.cos(d_psi))
        u = g.mix(thrust, g.ixx * self._roll(phi_c - phi, -m["p"]),
                  g.iyy * self._pitch(theta_c - theta, -m["q"]), g.izz * self._yaw(e_psi, -m["r"]))
        top, eff = g.pwm_max, self.effectiveness
        u1, u2, u3, u4 = [top if v > top else (0.0 if v < 0.0 else v) for v in (x / eff for x in u)]
        return {"pwm1": u1, "pwm2": u2, "pwm3": u3, "pwm4": u4, "x_ref": xr, "y_ref": yr,
                "z_ref": zr, "phi_cmd": phi_c, "theta_cmd": theta_c}
