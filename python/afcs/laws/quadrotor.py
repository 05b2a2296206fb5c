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

from ..lazy import module_on_first_use
from ..validation import check_numbers, check_real
from .base import Law, vector_step_of
from .pid import PIDGains
from .references import Waypoints

# the compiled steps (afcs.laws.kernels): numba's, loaded with the first law, not to list the scenarios
_kernels = module_on_first_use(".kernels", __package__)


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
    drag : float
        Translational drag coefficient k_x = k_y = k_z of eq. (1), N s/m.
    rot_drag : float
        Rotational drag k_p = k_q = k_r of eq. (1), N m s/rad.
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
    drag: float = 0.0
    rot_drag: float = 0.0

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

    def tilted_thrust(self, lift, phi, theta):
        """Total thrust (N) whose vertical share gives the specific `lift` (m/s^2) at this attitude.

        Divided by cos(phi) cos(theta), bounded at 0.5 so a steep tilt does not ask for
        unbounded thrust.
        """
        c = math.cos(phi) * math.cos(theta)
        return self.mass * lift / (c if c > 0.5 else 0.5)

    def clip_pwm(self, u, effectiveness=1.0):
        """PWMs divided by the assumed rotor `effectiveness` and clipped to [0, pwm_max].

        Examples
        --------
        >>> g = QuadrotorGeometry(1.4, 9.8, .03, .03, .04, .2, 120., 1 / 30, .0667)
        >>> g.clip_pwm((-0.01, 0.02, 0.05, 0.09), effectiveness=0.5)
        (0.0, 0.04, 0.0667, 0.0667)
        """
        top = self.pwm_max
        return tuple(top if v > top else (0.0 if v < 0.0 else v) for v in (x / effectiveness for x in u))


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

    def __post_init__(self):
        check_numbers(self)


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
        self._effectiveness = 1.0
        self.reset(0.0, None)

    @property
    def effectiveness(self):
        """Thrust effectiveness the mixing assumes (1 healthy): PWMs are the healthy
        ones divided by it. A gain-scheduled law changes it."""
        return self._effectiveness

    @effectiveness.setter
    def effectiveness(self, value):
        # the PWMs are divided by it: 0, a negative or a NaN would reach JSBSim as commands
        self._effectiveness = check_real("effectiveness", value, "", 0.0, 1.0, open_low=True)
        self._par[_kernels().CPID_PARAMS.index("effectiveness")] = self._effectiveness

    @property
    def reference(self):
        """The reference trajectory, ``reference(t) -> (pos, vel, acc)``."""
        return self._reference

    @reference.setter
    def reference(self, ref):
        self._reference = ref
        # a Waypoints reference is evaluated inside the compiled step
        self._waypoints = (ref.time_array, ref.point_array) if isinstance(ref, Waypoints) else None

    def _params(self, settings):
        """The compiled step's parameter vector (layout: afcs.laws.kernels.CPID_PARAMS)."""
        import numpy as np

        g = self.geometry
        vals = [1.0 / settings.rate_hz]
        for gains in (settings.horizontal, settings.vertical, settings.attitude, settings.yaw):
            vals += [gains.kp, gains.ki, gains.kd, gains.integral_bound]
        vals += [settings.max_tilt, self._psi_ref, self._effectiveness, g.mass, g.gravity, g.ixx, g.iyy, g.izz,
                 g.arm, g.motor_gain, g.torque_ratio, g.pwm_max]
        return np.array(vals, dtype=float)

    def use_gains(self, settings):
        """Switch to the gains of `settings` (CascadedPIDSettings), keeping the integrators.

        As :meth:`afcs.laws.PID.set_gains`: each integral is clamped to its new bound (its
        share of the output rescales with the new ki). The step stays that of the law's rate.
        """
        par = self._params(settings)
        par[0] = self._par[0]
        self._par[:] = par
        for k, base in enumerate((4, 4, 8, 12, 12, 16)):
            m = par[base]
            self._integral[k] = min(m, max(-m, self._integral[k]))

    def reset(self, t0, measurements):
        import numpy as np

        if measurements is not None and self.heading is None:
            self._psi_ref = measurements["psi"]
        elif self._psi_ref is None:
            self._psi_ref = 0.0
        self._integral = np.zeros(6)
        self._par = self._params(self.settings)

    def step(self, t, m):
        out = CascadedPID.step_vector(self, t, [m[n] for n in CascadedPID.measures])
        return dict(zip(CascadedPID.commands + CascadedPID.logs, out))

    @vector_step_of(step)
    def step_vector(self, t, v):
        """:meth:`step` on a sequence: the measurements in :attr:`measures` order in, the commands
        then the logs (:attr:`commands` + :attr:`logs` order) out. What a Simulation calls."""
        k = _kernels()
        w = self._waypoints
        if w is not None:
            return k.cascaded_pid_waypoints(self._integral, self._par, w[0], w[1], t, *v)
        (xr, yr, zr), (vxr, vyr, vzr), (axr, ayr, azr) = self._reference(t)
        u1, u2, u3, u4, phi_c, theta_c = k.cascaded_pid(self._integral, self._par, xr, yr, zr, vxr, vyr, vzr,
                                                        axr, ayr, azr, *v)
        return u1, u2, u3, u4, xr, yr, zr, phi_c, theta_c

    def native_step(self, steps=1):
        """:meth:`step_vector` compiled, while the reference is a :class:`Waypoints` (evaluated inside
        it): ``(afcs.laws.kernels.cascaded_pid_native, its state arrays)``; None for any other
        reference, whose call is Python's."""
        w = self._waypoints
        if w is None:
            return None
        return _kernels().cascaded_pid_native, (self._integral, self._par, w[0], w[1])


def thrust_and_attitude(accel, psi, gravity, max_tilt):
    """Specific thrust and roll/pitch that give a demanded acceleration.

    Parameters
    ----------
    accel : (float, float, float)
        Acceleration demanded from the thrust, north-east-down, m/s^2
        (gravity is added here).
    psi : float
        Heading, rad.
    gravity : float
        m/s^2.
    max_tilt : float
        Bound on roll and pitch, rad.

    Returns
    -------
    tuple
        ``(specific thrust along -body z for level flight, m/s^2; phi; theta)``:
        the thrust must still be divided by cos(phi) cos(theta). These are the
        book's virtual inputs u_x, u_y of eqs (43) and (57) solved for the angles.

    Examples
    --------
    >>> lift, phi, theta = thrust_and_attitude((0.0, 0.0, 0.0), 0.0, 9.8, 0.5)
    >>> lift, phi, theta
    (9.8, 0.0, -0.0)
    """
    a_n, a_e, a_d = accel
    lift = gravity - a_d
    if lift < 0.1 * gravity:
        lift = 0.1 * gravity
    c, s = math.cos(psi), math.sin(psi)
    theta = math.atan2(-(c * a_n + s * a_e), lift)
    theta = max_tilt if theta > max_tilt else (-max_tilt if theta < -max_tilt else theta)
    phi = math.atan2((c * a_e - s * a_n) * math.cos(theta), lift)
    phi = max_tilt if phi > max_tilt else (-max_tilt if phi < -max_tilt else phi)
    return lift, phi, theta


class CommandFilter:
    """Second-order filter giving a command, its rate and its acceleration.

    ``y'' = w^2 (x - y) - 2 zeta w y'``: the derivatives a tracking law needs of
    an attitude it computed rather than planned (command-filtered design).

    Parameters
    ----------
    omega : float
        Natural frequency, rad/s.
    zeta : float
        Damping ratio.
    """

    #: Largest omega * dt the semi-implicit step below stays stable at (zeta = 1:
    #: about 0.83; we keep a margin).
    MAX_OMEGA_DT = 0.8

    def __init__(self, omega=40.0, zeta=1.0):
        self.omega, self.zeta = float(omega), float(zeta)
        self.reset(0.0)

    def reset(self, value):
        self.y, self.dy, self.ddy = float(value), 0.0, 0.0

    def __call__(self, x, dt):
        """Advance by `dt` s toward `x`; returns ``(y, y', y'')``."""
        w, z = self.omega, self.zeta
        if w * dt > self.MAX_OMEGA_DT:
            raise ValueError(f"command filter at {w:g} rad/s needs a step below "
                             f"{self.MAX_OMEGA_DT / w:.4f} s, got {dt:g} s")
        self.ddy = w * w * (x - self.y) - 2.0 * z * w * self.dy
        # semi-implicit Euler (the rate first)
        self.dy += dt * self.ddy
        self.y += dt * self.dy
        return self.y, self.dy, self.ddy


def euler_rates(phi, theta, p, q, r):
    """Euler angle rates (phi', theta', psi') from body rates (inverse of eq. 3), rad/s."""
    sp, cp = math.sin(phi), math.cos(phi)
    ct = math.cos(theta)
    ct = ct if abs(ct) > 1e-3 else 1e-3
    tt = math.sin(theta) / ct
    return p + (q * sp + r * cp) * tt, q * cp - r * sp, (q * sp + r * cp) / ct


class QuadrotorTrackingLaw(Law):
    """Base of full-state tracking laws on the nonlinear model (4), eq. (34).

    A subclass gives :meth:`position_law` (the accelerations to demand from
    the thrust) and :meth:`attitude_law` (the angular accelerations); this
    class supplies what both sliding-mode (eq. 43) and backstepping (eq. 57)
    share: the virtual inputs u_x, u_y solved for the roll and pitch to
    command (:func:`thrust_and_attitude`), those commands' rates through a
    :class:`CommandFilter`, the drag and Coriolis terms of eq. (43) (not the rotor
    gyroscopic J_T term: our model has no rotor inertia), the
    thrust divided by cos(phi) cos(theta), and the mixing to PWMs.

    Parameters
    ----------
    geometry : QuadrotorGeometry
    reference : callable
        ``reference(t)`` -> ``(pos, vel, acc)``, north-east-down.
    rate_hz : float
    max_tilt : float
        rad.
    heading : float, optional
        Heading to hold, rad (default: the heading at reset).
    filter_omega : float
        Bandwidth of the attitude-command filter, rad/s.
    motor_bandwidth : float, optional
        When given (rad/s, the w of eq. 7), each PWM is led by the inverse
        of the motor lag, ``u + u'/w``, so that the thrusts follow the law
        without the lag: model (34) has no motor dynamics, and gains as high
        as section 4.4's (5, 30) need none.
    """

    measures = ("x", "y", "z", "vn", "ve", "vd", "phi", "theta", "psi", "p", "q", "r")
    commands = ("pwm1", "pwm2", "pwm3", "pwm4")
    logs = ("x_ref", "y_ref", "z_ref", "phi_cmd", "theta_cmd", "psi_cmd")

    def __init__(self, geometry, reference, rate_hz=200.0, max_tilt=math.radians(30.0), heading=None,
                 filter_omega=40.0, motor_bandwidth=None):
        self.geometry, self.reference = geometry, reference
        self.rate_hz, self.dt = float(rate_hz), 1.0 / float(rate_hz)
        if filter_omega * self.dt > CommandFilter.MAX_OMEGA_DT:
            raise ValueError(f"a {filter_omega:g} rad/s command filter needs a law rate of at least "
                             f"{filter_omega / CommandFilter.MAX_OMEGA_DT:g} Hz, not {rate_hz:g}")
        self.max_tilt, self.heading = max_tilt, heading
        self._filters = [CommandFilter(filter_omega) for _ in range(3)]
        self._psi_ref = heading if heading is not None else 0.0
        self.motor_bandwidth = motor_bandwidth
        self._u_prev = None

    def reset(self, t0, m):
        if m is None:
            return
        if self.heading is None:
            self._psi_ref = m["psi"]
        for f, v in zip(self._filters, (m["phi"], m["theta"], self._psi_ref)):
            f.reset(v)
        self._u_prev = None
        self.reset_law(m)

    def reset_law(self, m):
        """Clear the subclass's integrators (called at reset)."""

    def position_law(self, ref, pos, vel, dt):
        """Accelerations (north, east, down) to demand from the thrust, m/s^2."""
        raise TypeError(f"{type(self).__name__} must define position_law()")

    def attitude_law(self, cmd, angles, rates, dt):
        """Euler angular accelerations (phi, theta, psi) to demand, rad/s^2.

        `cmd` is three ``(angle, rate, acceleration)`` of the filtered commands.
        """
        raise TypeError(f"{type(self).__name__} must define attitude_law()")

    def step(self, t, m):
        g, dt = self.geometry, self.dt
        ref = self.reference(t)
        pos, vel = (m["x"], m["y"], m["z"]), (m["vn"], m["ve"], m["vd"])
        a = self.position_law(ref, pos, vel, dt)
        k = g.drag / g.mass                 # eq. (43): + k_x x7 / m
        a = (a[0] + k * vel[0], a[1] + k * vel[1], a[2] + k * vel[2])
        psi_c = self._psi_ref
        lift, phi_c, theta_c = thrust_and_attitude(a, psi_c, g.gravity, self.max_tilt)
        cmd = [f(v, dt) for f, v in zip(self._filters, (phi_c, theta_c, psi_c))]
        phi, theta = m["phi"], m["theta"]
        p, q, r = m["p"], m["q"], m["r"]
        rates = euler_rates(phi, theta, p, q, r)
        d = m["psi"] - psi_c
        psi = psi_c + math.atan2(math.sin(d), math.cos(d))      # heading within pi of the command
        alpha = self.attitude_law(cmd, (phi, theta, psi), rates, dt)
        # eq. (43)'s moments: J alpha less the Coriolis terms, plus the rotational drag
        kr = g.rot_drag
        roll = g.ixx * alpha[0] - (g.iyy - g.izz) * q * r + kr * p
        pitch = g.iyy * alpha[1] - (g.izz - g.ixx) * p * r + kr * q
        yaw = g.izz * alpha[2] - (g.ixx - g.iyy) * p * q + kr * r
        u = g.mix(g.tilted_thrust(lift, phi, theta), roll, pitch, yaw)
        if self.motor_bandwidth:
            prev = self._u_prev if self._u_prev is not None else u
            self._u_prev = u
            lead = 1.0 / (self.motor_bandwidth * dt)
            u = [v + lead * (v - w) for v, w in zip(u, prev)]
        u1, u2, u3, u4 = g.clip_pwm(u)
        return {"pwm1": u1, "pwm2": u2, "pwm3": u3, "pwm4": u4, "x_ref": ref[0][0], "y_ref": ref[0][1],
                "z_ref": ref[0][2], "phi_cmd": phi_c, "theta_cmd": theta_c, "psi_cmd": psi_c}
