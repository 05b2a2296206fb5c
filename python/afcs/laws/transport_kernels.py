"""Compiled arithmetic of the transport's baseline laws (afcs.laws.transport).

The B747RECOVER closed loop runs its autopilot at 40 Hz beside JSBSim at
120 Hz. In the interpreter the autopilot's step (the approach guidance, then
the pitch, roll and speed loops) cost about 30 us a call, a third of
JSBSim's own time per law period (issue 24). Written once here and compiled
with :func:`afcs.jit.jit`, the same arithmetic costs about 3 us a call, most
of it the passing of its arguments and results; the laws keep their Python
interface and call these functions, so that their dict and vector paths
share one formula. (The yaw damper is not here: its few operations cost less
in the interpreter than a call into compiled code.)

The laws keep their state and parameters in flat float arrays whose layout
is given by the ``*_STATE`` and ``*_PARAMS`` tuples below (the laws write
them, the kernels read them by the matching module constants). The phase of
the approach is its index in :data:`afcs.laws.transport.PHASES`.
"""

from __future__ import annotations

import math

from ..jit import jit
from ..units import G0
from .transport import PHASES

#: Layout of the state of :func:`approach_guidance` (a float array, updated in place): the phase
#: (index in PHASES), the heading held until straight-and-level flight (rad), flaps (rad) and gear
#: (0..1), then the entry time (s; NaN before) of each phase in PHASES order.
GUIDANCE_STATE = ("phase", "hold_heading", "flaps", "gear") + tuple(f"entered_{p}" for p in PHASES)

#: Layout of the parameters of :func:`approach_guidance` (ApproachGuidance writes them at reset):
#: the approach path (angles rad, lengths m, the course's cosine and sine, the tangent of the glide
#: slope and the Earth's radii at the threshold), the plan (m, rad, m/s, s; ``has_fault`` 1 when
#: the plan has a fault time, ``configure_at_localiser`` 1 for ``configure_at="localiser"``),
#: then the guidance gains of AutopilotSettings.
GUIDANCE_PARAMS = ("threshold_lat", "threshold_lon", "course", "cos_course", "sin_course", "r_m", "r_n",
                   "loc_offset", "gs_offset", "glide_slope", "tan_glide_slope", "threshold_height",
                   "altitude", "heading", "cruise_speed", "approach_speed", "recovery_end", "has_fault",
                   "fault_time", "turn_cross_track", "intercept_angle", "approach_flaps", "final_distance",
                   "configure_at_localiser", "k_h", "k_hdot", "k_psi", "bank_limit", "k_loc", "k_locdot",
                   "k_gs", "hdot_limit")

#: Layout of the state of :func:`autopilot`: the climb-rate and speed integrators (m, m/s s), the
#: stabiliser command (rad) and the pitch attitude at reset (rad).
AUTOPILOT_STATE = ("i_hdot", "i_speed", "stabilizer", "theta0")

#: Layout of the parameters of :func:`autopilot`: its step (s), the gains of AutopilotSettings
#: (norm per rad, per rad/s, ...), the pitch command limits (rad), the stabiliser limits (rad) and
#: the trim throttle the autothrottle moves from (0..1).
AUTOPILOT_PARAMS = ("dt", "k_theta", "k_q", "k_trim", "k_hdot", "k_hi", "theta_lo", "theta_hi", "k_phi", "k_p",
                    "k_v", "k_vi", "stab_lo", "stab_hi", "throttle0")

# indices, frozen into the compiled code as constants
_NORMAL, _RECOVERY, _LEVEL, _TURN, _LOCALISER, _GLIDESLOPE, _FINAL = (
    PHASES.index(p) for p in ("normal", "recovery", "straight-and-level", "turn", "localiser", "glideslope",
                              "final"))
_S_PHASE, _S_HOLD, _S_FLAPS, _S_GEAR = (GUIDANCE_STATE.index(n) for n in ("phase", "hold_heading", "flaps", "gear"))
_S_ENTERED = GUIDANCE_STATE.index("entered_normal")
(_LAT0, _LON0, _COURSE, _COS_C, _SIN_C, _R_M, _R_N, _LOC_OFF, _GS_OFF, _GLIDE, _TAN_G, _TH_H, _ALT, _HEADING,
 _V_CRUISE, _V_APPROACH, _REC_END, _HAS_FAULT, _T_FAULT, _TURN_XT, _INTERCEPT, _FLAPS_APP, _FINAL_D, _CONF_LOC,
 _K_H, _K_HDOT, _K_PSI, _BANK, _K_LOC, _K_LOCDOT, _K_GS, _HDOT_LIM) = range(len(GUIDANCE_PARAMS))
_A_IH, _A_IV, _A_STAB, _A_THETA0 = range(len(AUTOPILOT_STATE))
(_DT, _K_THETA, _K_Q, _K_TRIM, _AK_HDOT, _K_HI, _TH_LO, _TH_HI, _K_PHI, _K_P, _K_V, _K_VI, _STAB_LO, _STAB_HI,
 _THR0) = range(len(AUTOPILOT_PARAMS))


@jit
def _clip(x, lo, hi):
    """`x` within [lo, hi]; a NaN passes through (as afcs.laws.transport's clip)."""
    return lo if x < lo else (hi if x > hi else x)


@jit
def _wrap(a):
    """Angle in (-pi, pi], rad."""
    return math.atan2(math.sin(a), math.cos(a))


@jit
def ils_deviations(lat, lon, h, lat0, lon0, cos_c, sin_c, r_m, r_n, loc_offset, gs_offset, glide_slope,
                   threshold_height):
    """Along-track and cross-track distances and ILS deviations in the threshold's tangent plane.

    Parameters
    ----------
    lat, lon, h : float
        Geodetic latitude and longitude (rad) and height (m) of the aircraft.
    lat0, lon0 : float
        Latitude and longitude of the threshold, rad.
    cos_c, sin_c : float
        Cosine and sine of the final approach course.
    r_m, r_n : float
        Meridian and prime-vertical radii of curvature at the threshold, m.
    loc_offset, gs_offset : float
        Distances of the localiser antenna and the glideslope origin past the threshold, m.
    glide_slope : float
        Glide path angle, rad.
    threshold_height : float
        Height of the threshold, m.

    Returns
    -------
    tuple of 4 float
        Along (m, positive before the threshold), cross (m, positive right of the course),
        localiser deviation (rad, positive right as seen inbound), glideslope deviation (rad,
        positive above the path).
    """
    dx = (lat - lat0) * r_m
    dy = (lon - lon0) * r_n * math.cos(0.5 * (lat + lat0))
    along = -(dx * cos_c + dy * sin_c)
    cross = -dx * sin_c + dy * cos_c
    loc = math.atan2(cross, along + loc_offset)
    gs = math.atan2(h - threshold_height, along + gs_offset) - glide_slope
    return along, cross, loc, gs


@jit
def _enter(st, phase, t):
    """Make `phase` the current one, noting the time it was first entered (s)."""
    st[_S_PHASE] = phase
    if math.isnan(st[_S_ENTERED + phase]):
        st[_S_ENTERED + phase] = t


@jit
def approach_guidance(st, par, t, lat, lon, h, vground, vn, ve, psi):
    """One step of :class:`afcs.laws.transport.ApproachGuidance`: the phase logic, then the targets.

    Parameters
    ----------
    st : numpy.ndarray
        State, :data:`GUIDANCE_STATE` layout, updated in place.
    par : numpy.ndarray
        Parameters, :data:`GUIDANCE_PARAMS` layout.
    t : float
        Time, s.
    lat, lon, h, vground, vn, ve, psi : float
        Latitude, longitude (rad), height (m), ground speed, north and east velocity (m/s),
        heading (rad).

    Returns
    -------
    tuple of 12 float
        Phase (index), heading command (rad), bank command (rad), climb-rate command (m/s),
        height command (m), calibrated airspeed command (m/s), flaps (rad), gear (0..1),
        along (m), cross (m), localiser and glideslope deviations (rad).
    """
    along, cross, loc, gs = ils_deviations(lat, lon, h, par[_LAT0], par[_LON0], par[_COS_C], par[_SIN_C],
                                           par[_R_M], par[_R_N], par[_LOC_OFF], par[_GS_OFF], par[_GLIDE],
                                           par[_TH_H])
    # the cross-track rate from the ground velocity (inertial), not by differencing positions
    course = par[_COURSE]
    cross_rate = -vn * par[_SIN_C] + ve * par[_COS_C]
    ia = par[_INTERCEPT]
    loc_cmd = par[_K_LOC] * cross + par[_K_LOCDOT] * cross_rate
    # -- phase logic: each test sees the phase the previous one left (several may pass in one step)
    ph = int(st[_S_PHASE])
    if ph == _NORMAL and par[_HAS_FAULT] != 0.0 and t >= par[_T_FAULT]:
        ph = _RECOVERY
        _enter(st, ph, t)
    if (ph == _NORMAL or ph == _RECOVERY) and t >= par[_REC_END]:
        ph = _LEVEL
        _enter(st, ph, t)
    if ph == _LEVEL and cross <= par[_TURN_XT]:
        ph = _TURN
        _enter(st, ph, t)
    # the localiser law asks for less than the intercept angle: capture
    if ph == _TURN and abs(loc_cmd) < ia and cross < 3000.0:
        ph = _LOCALISER
        _enter(st, ph, t)
    if ph == _LOCALISER and gs >= 0.0:
        ph = _GLIDESLOPE
        _enter(st, ph, t)
    if ph == _GLIDESLOPE and along <= par[_FINAL_D]:
        ph = _FINAL
        _enter(st, ph, t)
    # -- targets
    if ph == _NORMAL or ph == _RECOVERY:
        heading = st[_S_HOLD]
    elif ph == _LEVEL:
        heading = par[_HEADING]
    elif ph == _TURN:
        heading = course - ia
    else:
        # the localiser law asks for a ground track; the drift (crosswind) measured by the
        # inertial reference turns it into a heading
        drift = _wrap(math.atan2(ve, vn) - psi) if vground > 10.0 else 0.0
        heading = course - drift - _clip(loc_cmd, -ia, ia)
    # gear, approach flaps and the approach speed together (never slow with the flaps in)
    configure = ph >= (_LOCALISER if par[_CONF_LOC] != 0.0 else _GLIDESLOPE)
    speed = par[_V_APPROACH] if configure else par[_V_CRUISE]
    if configure:
        st[_S_FLAPS] = par[_FLAPS_APP]
        st[_S_GEAR] = 1.0
    if ph == _GLIDESLOPE or ph == _FINAL:
        tan_g = par[_TAN_G]
        height = par[_TH_H] + (along + par[_GS_OFF]) * tan_g
        hdot_cmd = -vground * tan_g + par[_K_GS] * (height - h)
    else:
        height = par[_ALT]
        hdot_cmd = _clip(par[_K_H] / par[_K_HDOT] * (height - h), -par[_HDOT_LIM], par[_HDOT_LIM])
    phi_cmd = _clip(par[_K_PSI] * _wrap(heading - psi), -par[_BANK], par[_BANK])
    return (float(ph), heading, phi_cmd, hdot_cmd, height, speed, st[_S_FLAPS], st[_S_GEAR], along, cross,
            loc, gs)


@jit
def autopilot(gst, gpar, st, par, t, lat, lon, h, hdot, vcas, vground, vn, ve, theta, phi, psi, p, q, r):
    """One step of :class:`afcs.laws.transport.Autopilot`: guidance, pitch, roll and autothrottle.

    Parameters
    ----------
    gst, gpar : numpy.ndarray
        The guidance's state (updated in place) and parameters (:func:`approach_guidance`).
    st : numpy.ndarray
        State, :data:`AUTOPILOT_STATE` layout, updated in place.
    par : numpy.ndarray
        Parameters, :data:`AUTOPILOT_PARAMS` layout.
    t : float
        Time, s.
    lat, lon, h, hdot, vcas, vground, vn, ve, theta, phi, psi, p, q, r : float
        Measurements (Autopilot.measures order): latitude, longitude (rad), height (m), climb
        rate, calibrated airspeed, ground speed, north and east velocity (m/s), Euler angles
        (rad), body rates (rad/s). The yaw rate is not used.

    Returns
    -------
    tuple of 16 float
        Elevator and wheel (norm, -1..1), stabiliser (rad), flaps (rad), gear, throttle (0..1),
        then the phase (index), pitch, bank, heading commands (rad), height (m) and speed (m/s)
        commands, along, cross (m), localiser and glideslope deviations (rad).
    """
    phase, heading, phi_cmd, hdot_cmd, height, speed, flaps, gear, along, cross, loc, gs = approach_guidance(
        gst, gpar, t, lat, lon, h, vground, vn, ve, psi)
    dt = par[_DT]
    # -- vertical: climb rate to pitch attitude, pitch to elevator, auto-trim
    e_hdot = hdot_cmd - hdot
    st[_A_IH] = _clip(st[_A_IH] + e_hdot * dt, -300.0, 300.0)
    theta_cmd = _clip(st[_A_THETA0] + par[_AK_HDOT] * e_hdot + par[_K_HI] * st[_A_IH], par[_TH_LO], par[_TH_HI])
    # the pitch rate of a level turn at this bank
    v = 30.0 if 30.0 > vcas else vcas
    q_cmd = G0 / v * math.sin(abs(phi)) * math.tan(abs(phi))
    elev = _clip(-(par[_K_THETA] * (theta_cmd - theta) + par[_K_Q] * (q_cmd - q)), -1.0, 1.0)
    st[_A_STAB] = _clip(st[_A_STAB] + par[_K_TRIM] * elev * dt, par[_STAB_LO], par[_STAB_HI])
    # -- lateral: bank to wheel
    wheel = _clip(par[_K_PHI] * (phi_cmd - phi) - par[_K_P] * p, -1.0, 1.0)
    # -- autothrottle: the integrator stops while the lever is at a stop the error pushes it into
    e_v = speed - vcas
    thr = par[_THR0] + par[_K_V] * e_v + par[_K_VI] * st[_A_IV]
    if 0.0 < thr < 1.0 or (thr >= 1.0 and e_v < 0) or (thr <= 0.0 and e_v > 0):
        st[_A_IV] += e_v * dt
    thr = _clip(thr, 0.0, 1.0)
    return (elev, wheel, st[_A_STAB], flaps, gear, thr, phase, theta_cmd, phi_cmd, heading, height, speed, along,
            cross, loc, gs)


@jit
def autopilot_native(meas, out, t, gst, gpar, st, par):
    """:func:`autopilot` as a law's kernel of a compiled segment (:mod:`afcs.sim.native`): the 14
    measurements of :class:`afcs.laws.transport.Autopilot` in `meas`; into `out` its commands (the
    throttle to each of the ``len(out) - 15`` levers) and its 10 logs, as its ``step_vector`` gives them."""
    (elev, wheel, stab, flaps, gear, thr, phase, theta_cmd, phi_cmd, heading, height, speed, along, cross, loc,
     gs) = autopilot(gst, gpar, st, par, t, meas[0], meas[1], meas[2], meas[3], meas[4], meas[5], meas[6], meas[7],
                     meas[8], meas[9], meas[10], meas[11], meas[12], meas[13])
    out[0], out[1], out[2], out[3], out[4] = elev, wheel, stab, flaps, gear
    n = len(out) - 10
    for i in range(5, n):
        out[i] = thr
    out[n], out[n + 1], out[n + 2], out[n + 3], out[n + 4] = phase, theta_cmd, phi_cmd, heading, height
    out[n + 5], out[n + 6], out[n + 7], out[n + 8], out[n + 9] = speed, along, cross, loc, gs


@jit
def yaw_damper_native(meas, out, t, st, par):
    """The step of :class:`afcs.laws.transport.YawDamper` as a law's kernel of a compiled segment: the yaw
    rate (rad/s) in `meas`, the rudder command (rad) into `out`; `st` the washout's low-pass (rad/s),
    `par` the gain, the washout's time constant (s), the authority (rad) and the rate (Hz)."""
    r, lp = meas[0], st[0]
    lp = lp + (r - lp) * (1.0 / par[3]) / par[1]
    st[0] = lp
    out[0] = _clip(par[0] * (r - lp), -par[2], par[2])


__all__ = ["AUTOPILOT_PARAMS", "AUTOPILOT_STATE", "GUIDANCE_PARAMS", "GUIDANCE_STATE", "approach_guidance",
           "autopilot", "autopilot_native", "ils_deviations", "yaw_damper_native"]


def _load():
    """Load (or compile) the kernels for the types the laws pass, at import rather than on a first call.

    A law imports this module when it is made, so that a run's first step does not pay for numba's
    code generator starting up (about half a second, once a process). The float arrays the laws
    hold are contiguous (``float64[::1]``).
    """
    if not hasattr(autopilot, "compile"):           # NUMBA_DISABLE_JIT: plain Python functions
        return
    f, a = "float64", "float64[::1]"
    ils_deviations.compile(f"({', '.join([f] * 13)},)")
    approach_guidance.compile(f"({a}, {a}, {', '.join([f] * 8)},)")
    autopilot.compile(f"({a}, {a}, {a}, {a}, {', '.join([f] * 15)},)")


_load()
