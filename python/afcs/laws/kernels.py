"""Compiled arithmetic of the baseline laws that step hundreds of times a second.

A law in the interpreter costs about as much as JSBSim's own step on a small
vehicle (issue 24: the Qball-X4's cascaded PID, 8-12 us a call against
12 us for the model). Written once here and compiled with :func:`afcs.jit.jit`,
the same arithmetic costs a fraction of a microsecond; the laws keep their
Python interface and call these functions, so there is one formula for both
their dict and their vector paths.

The same law as a JSBSim ``<system>`` channel was measured first and is no
cheaper: 16 us per execution for its 64 functions (docs/performance.md).
"""

from __future__ import annotations

import math

from ..jit import jit

# Layout of the parameter vector of cascaded_pid (CascadedPID._params writes it).
#: dt, then (kp, ki, kd, integral bound) for the north-east, down, attitude and yaw PIDs,
#: max tilt, heading to hold, effectiveness, mass, gravity, Ixx, Iyy, Izz, arm, K, K_psi / K, PWM max.
CPID_PARAMS = ("dt", "h_kp", "h_ki", "h_kd", "h_imax", "v_kp", "v_ki", "v_kd", "v_imax",
               "a_kp", "a_ki", "a_kd", "a_imax", "y_kp", "y_ki", "y_kd", "y_imax",
               "max_tilt", "psi_ref", "effectiveness", "mass", "gravity", "ixx", "iyy", "izz",
               "arm", "motor_gain", "torque_ratio", "pwm_max")
# the places the kernel reads (constants to the compiler): named from the layout, not typed as numbers
(_DT, _H, _V, _A, _Y, _TILT, _PSI_REF, _EFF, _MASS, _GRAVITY, _IXX, _IYY, _IZZ, _ARM, _K, _K_PSI,
 _PWM_MAX) = (CPID_PARAMS.index(n) for n in ("dt", "h_kp", "v_kp", "a_kp", "y_kp", "max_tilt", "psi_ref",
                                             "effectiveness", "mass", "gravity", "ixx", "iyy", "izz", "arm",
                                             "motor_gain", "torque_ratio", "pwm_max"))


@jit
def minimum_jerk(times, points, t):
    """Position, velocity and acceleration on a piecewise minimum-jerk path.

    Parameters
    ----------
    times : numpy.ndarray
        Strictly increasing waypoint times, s.
    points : numpy.ndarray
        Waypoints, one row of 3 coordinates each, m.
    t : float
        Time, s.

    Returns
    -------
    tuple of 9 float
        Position (m), velocity (m/s) and acceleration (m/s^2), 3 each; the
        first or last point at rest outside the times.
    """
    n = times.shape[0]
    if t <= times[0]:
        return (points[0, 0], points[0, 1], points[0, 2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    if t >= times[n - 1]:
        return (points[n - 1, 0], points[n - 1, 1], points[n - 1, 2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    i = 0
    while times[i + 1] <= t:        # bisect_right - 1, over a handful of waypoints
        i += 1
    T = times[i + 1] - times[i]
    s = (t - times[i]) / T
    s2 = s * s
    s3 = s2 * s
    f = 10 * s3 - 15 * s3 * s + 6 * s3 * s2
    df = (30 * s2 - 60 * s3 + 30 * s2 * s2) / T
    ddf = (60 * s - 180 * s2 + 120 * s3) / (T * T)
    d0 = points[i + 1, 0] - points[i, 0]
    d1 = points[i + 1, 1] - points[i, 1]
    d2 = points[i + 1, 2] - points[i, 2]
    return (points[i, 0] + f * d0, points[i, 1] + f * d1, points[i, 2] + f * d2,
            df * d0, df * d1, df * d2, ddf * d0, ddf * d1, ddf * d2)


@jit
def _pid(integral, k, par, base, error, rate_error):
    """One PID channel of :class:`afcs.laws.PID`: clamped rectangle-rule integral, then the output."""
    i = integral[k] + error * par[_DT]
    m = par[base + 3]
    integral[k] = m if i > m else (-m if i < -m else i)
    return par[base] * error + par[base + 1] * integral[k] + par[base + 2] * rate_error


@jit
def _clip(v, lo, hi):
    return hi if v > hi else (lo if v < lo else v)


@jit
def cascaded_pid(integral, par, xr, yr, zr, vxr, vyr, vzr, axr, ayr, azr,
                 x, y, z, vn, ve, vd, phi, theta, psi, p, q, r):
    """One step of :class:`afcs.laws.CascadedPID`: position PID -> attitude PID -> PWMs.

    Parameters
    ----------
    integral : numpy.ndarray
        The six PID integrals (north, east, down, roll, pitch, yaw; error x s),
        updated in place.
    par : numpy.ndarray
        Parameters in the order of :data:`CPID_PARAMS`.
    xr, yr, zr, vxr, vyr, vzr, axr, ayr, azr : float
        Reference position (m), velocity (m/s) and acceleration (m/s^2), NED.
    x, y, z, vn, ve, vd, phi, theta, psi, p, q, r : float
        Measurements: NED position (m) and velocity (m/s), Euler angles (rad),
        body rates (rad/s).

    Returns
    -------
    tuple of 6 float
        The four PWMs, clipped, and the commanded roll and pitch (rad).
    """
    a_n = axr + _pid(integral, 0, par, _H, xr - x, vxr - vn)
    a_e = ayr + _pid(integral, 1, par, _H, yr - y, vyr - ve)
    a_d = azr + _pid(integral, 2, par, _V, zr - z, vzr - vd)
    # thrust_and_attitude
    gravity, tilt = par[_GRAVITY], par[_TILT]
    lift = gravity - a_d
    if lift < 0.1 * gravity:
        lift = 0.1 * gravity
    c, s = math.cos(psi), math.sin(psi)
    theta_c = _clip(math.atan2(-(c * a_n + s * a_e), lift), -tilt, tilt)
    phi_c = _clip(math.atan2((c * a_e - s * a_n) * math.cos(theta_c), lift), -tilt, tilt)
    # QuadrotorGeometry.tilted_thrust
    ct = math.cos(phi) * math.cos(theta)
    thrust = par[_MASS] * lift / (ct if ct > 0.5 else 0.5)
    d_psi = par[_PSI_REF] - psi
    e_psi = math.atan2(math.sin(d_psi), math.cos(d_psi))
    roll = par[_IXX] * _pid(integral, 3, par, _A, phi_c - phi, -p)
    pitch = par[_IYY] * _pid(integral, 4, par, _A, theta_c - theta, -q)
    yaw = par[_IZZ] * _pid(integral, 5, par, _Y, e_psi, -r)
    # QuadrotorGeometry.mix and clip_pwm
    col = thrust / 4.0
    dl = roll / (2.0 * par[_ARM])
    dm = pitch / (2.0 * par[_ARM])
    dn = yaw / (4.0 * par[_K_PSI])
    k, eff, top = par[_K], par[_EFF], par[_PWM_MAX]
    return (_clip((col - dm - dn) / k / eff, 0.0, top), _clip((col + dm - dn) / k / eff, 0.0, top),
            _clip((col + dl + dn) / k / eff, 0.0, top), _clip((col - dl + dn) / k / eff, 0.0, top),
            phi_c, theta_c)


@jit
def cascaded_pid_waypoints(integral, par, times, points, t, x, y, z, vn, ve, vd, phi, theta, psi, p, q, r):
    """:func:`cascaded_pid` on a :func:`minimum_jerk` reference evaluated at `t` (s).

    Returns
    -------
    tuple of 9 float
        The four PWMs, the reference position (3, m), the commanded roll and pitch (rad).
    """
    xr, yr, zr, vxr, vyr, vzr, axr, ayr, azr = minimum_jerk(times, points, t)
    u1, u2, u3, u4, phi_c, theta_c = cascaded_pid(integral, par, xr, yr, zr, vxr, vyr, vzr, axr, ayr, azr,
                                                  x, y, z, vn, ve, vd, phi, theta, psi, p, q, r)
    return u1, u2, u3, u4, xr, yr, zr, phi_c, theta_c


@jit
def cascaded_pid_native(meas, out, t, integral, par, times, points):
    """:func:`cascaded_pid_waypoints` as a law's kernel of a compiled segment (:mod:`afcs.sim.native`):
    the 12 measurements of :class:`afcs.laws.CascadedPID` in `meas`, its 9 outputs into `out`."""
    res = cascaded_pid_waypoints(integral, par, times, points, t, meas[0], meas[1], meas[2], meas[3], meas[4],
                                 meas[5], meas[6], meas[7], meas[8], meas[9], meas[10], meas[11])
    for i in range(9):
        out[i] = res[i]


__all__ = ["CPID_PARAMS", "cascaded_pid", "cascaded_pid_native", "cascaded_pid_waypoints", "minimum_jerk"]
