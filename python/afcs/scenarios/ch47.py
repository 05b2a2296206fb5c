"""The CH-47 front-cable failure of book ch. 6, section 4.

Trim with the container hanging, fly 25 s under the PID pilot (with
``control=afcs`` the longitudinal AFCS is switched on at the start, so its
DASH runs out of step with the stick through its transition mode while the
pilot flies, and takes the pitch axis at 25 s, the other axes staying with
the pilot), lose the front hook at 26 s, keep the controls fixed for the
reaction time, recover, and stop 5 s after the failure. Verdicts: ADS-33E-PRF
paragraph 3.1.14.4 "Transients following failures" (Table 1 of the chapter) on
the peak attitude and load-factor changes of the first 3 s, every integration
step from the failure on, and the slings' strength. Beside them: the load
factor averaged over 0.5 s (ours, not the standard's), the Level by attitude
alone, what the slings' force alone does to the helicopter, and the load's
body rates over the 5 s after the failure (book Fig. 11).
"""

from __future__ import annotations

import math

import numpy as np

from ..assess import Criterion, evaluate
from ..assess.criteria import ADS33_FAILURE_TRANSIENTS, ADS33_NO_RECOVERY_S, ads33_failure_level
from ..errors import ParameterError
from ..laws.helicopter import PIDPilot
from ..sim.events import Event
from ..vehicles.slings import BREAKING_TENSION, DESIGN_LOAD
from ..units import G0, KT
from .base import NAV_ONLY, Parameter, Scenario, ScenarioResult, navigation_parameters

#: ADS-33E-PRF paragraph 3.1.14.4 "Transients following failures" (the chapter's Table 1, its
#: Table III): attitude change (deg) and acceleration change (g) of Levels 1, 2 and 3 within the
#: 3 s without recovery action (afcs.assess.criteria).
ADS33_LIMITS = ADS33_FAILURE_TRANSIENTS
#: Time after the failure over which the transients are judged, s (ADS-33E-PRF 3.1.14.4: no
#: recovery action for 3.0 s in hover and low speed; the chapter's window).
ADS33_WINDOW = ADS33_NO_RECOVERY_S
#: Width of a centred moving average of the load factors, s: ours, a diagnostic beside the
#: standard's peak (ADS-33E-PRF 3.1.14.4 gives no filter); it shows how much of the peak is the
#: impulse of a sling snatching taut. Not in any verdict.
ACCEL_AVERAGE_S = 0.5
#: Window after the failure over which the load's body rates are measured (book Fig. 11 draws the
#: load's motion over the 5 s the chapter flies after the failure), s.
LOAD_RATE_WINDOW = 5.0
#: End-of-life sling strength: 4.2 times the design load (section 4).
EOL_TENSION = 4.2 * DESIGN_LOAD

#: Band for the DASH's settling time: a share of its move, and at least this much, m (ours).
DASH_BAND = (0.05, 2e-4)

FAIL_TIME = 26.0
AFCS_ON = 25.0
AFTER = 5.0


def ads33_level(attitude_change_deg, accel_change_g):
    """Handling-qualities Level (1-3) of a failure transient, 4 beyond Level 3 (ADS-33E-PRF 3.1.14.4).

    Examples
    --------
    >>> ads33_level(2.0, 0.03), ads33_level(8.0, 0.1), ads33_level(30.0, 0.1)
    (1, 2, 4)
    """
    return ads33_failure_level(attitude_change_deg, accel_change_g, ADS33_LIMITS)


def moving_average(t, x, width):
    """Centred moving average of `x` over `width` seconds, for samples at uneven times.

    The mean over ``[t - width/2, t + width/2]`` of `x` joined linearly
    between its samples: the difference of its exact running integral at the
    two ends, divided by the width; near the ends of the record the interval
    is cut to the record.

    Parameters
    ----------
    t : array_like
        Sample times, s, increasing.
    x : array_like
        Samples.
    width : float
        s.

    Returns
    -------
    numpy.ndarray

    Examples
    --------
    >>> t = np.array([0.0, 0.1, 0.15, 0.2, 0.4, 0.5])
    >>> bool(np.allclose(moving_average(t, 2.0 * t + 1.0, 0.2)[2:4], 2.0 * t[2:4] + 1.0))
    True
    """
    t, x = np.asarray(t, dtype=float), np.asarray(x, dtype=float)
    h = np.diff(t)
    c = np.concatenate([[0.0], np.cumsum(0.5 * (x[1:] + x[:-1]) * h)])
    slope = np.diff(x) / np.where(h > 0, h, 1.0)

    def integral(tau):
        # the running integral of the piecewise-linear x at the times tau
        i = np.clip(np.searchsorted(t, tau, side="right") - 1, 0, len(t) - 2)
        d = tau - t[i]
        return c[i] + x[i] * d + 0.5 * slope[i] * d * d

    lo, hi = np.maximum(t - 0.5 * width, t[0]), np.minimum(t + 0.5 * width, t[-1])
    return (integral(hi) - integral(lo)) / np.maximum(hi - lo, 1e-12)


def slung_trim(slings, speed, altitude, load_kg):
    """The coupled trim of the CH-47 with the container hanging from `slings`
    (:func:`afcs.model.slings.suspension`): a hover below 0.5 m/s, else level flight at `speed`
    (m/s), at `altitude` (m), the container's mass `load_kg` (kg)."""
    from ..model import load, trim
    from ..model.slings import SlungLoad
    from ..model.trim import Condition

    cond = Condition(hover=True, altitude=altitude) if speed < 0.5 else Condition(airspeed=speed, altitude=altitude)
    return trim(load("CH47"), cond, coupling=SlungLoad(slings, load("Container", inputs=()),
                                                      {"inertia/container-kg": load_kg}))


def slung_pair(tr, slings, rate_hz):
    """The two bodies of :func:`slung_trim`'s trim `tr` as one :class:`afcs.sim.coupled.CoupledSimulation`
    at `rate_hz` (Hz), started at the trim."""
    from ..sim.coupled import CoupledSimulation
    from ..sim.simulation import Simulation

    dt = 1.0 / rate_hz
    pair = CoupledSimulation(Simulation("CH47", dt=dt), Simulation("Container", dt=dt), slings)
    pair.start_at(tr)
    return pair


def trim_pilot(tr, speed):
    """The chapter's PID pilot holding the trim `tr`: its sticks, attitude, heading and height, at
    `speed` (m/s)."""
    u = tr.inputs
    return PIDPilot({"collective": u["fcs/ch47/collective-cm"], "longitudinal": u["fcs/ch47/longitudinal-cm"],
                     "lateral": u["fcs/ch47/lateral-cm"], "pedal": u["fcs/ch47/pedal-cm"],
                     "theta": tr.state["theta"], "speed": speed, "heading": tr.state["psi"], "height": tr.state["h"]})


class CableFailureScenario(Scenario):
    """Front-hook failure of the CH-47 with an underslung container (ch. 6 section 4)."""

    name = "ch47-cable-failure"
    vehicle = "CH47"
    description = ("CH-47 with a container: trim, PID pilot, front hook failure at 26 s, "
                   "stick-fixed reaction, 5 s; ADS-33 transients and sling strength")
    parameters = (
        Parameter("speed_kt", 50.0, "forward speed", "kt", 0.0, 120.0),
        Parameter("load_kg", 2000.0, "container mass (book: 2000, 6000, 10000)", "kg", 2000.0, 10000.0),
        Parameter("suspension", 2, "2: front and rear V pairs; 3: with the redundant HUSLE", "", 2, 3),
        Parameter("rigging", "level", "level or nose-down"),
        Parameter("reaction_s", 1.0, "pilot reaction time after the failure (stick fixed)", "s", 0.0, 5.0),
        Parameter("control", "pid", "pid, or afcs: the longitudinal AFCS on from the start, "
                  "flying the pitch axis from 25 s, the other axes PID"),
        Parameter("altitude_m", 300.0, "height of the trim", "m", 50.0, 3000.0),
        Parameter("rate_hz", 400.0, "integration rate of both bodies, a multiple of the pilot's 100 Hz "
                  "(for step studies: the snatch loads converge, the load's roll and yaw do not)", "Hz",
                  100.0, 3200.0),
        *navigation_parameters("the PID pilot"),
    )

    def simulate(self, params, progress=None):
        from ..model.slings import suspension

        if params["control"] not in ("pid", "afcs"):
            raise ParameterError(f"control {params['control']!r}: pid or afcs")
        if params["rigging"] not in ("level", "nose-down"):
            raise ParameterError(f"rigging {params['rigging']!r}: level or nose-down")
        navigator = self._navigator(params)
        slings = suspension(params["suspension"], params["rigging"])
        speed = params["speed_kt"] * KT
        tr = slung_trim(slings, speed, params["altitude_m"], params["load_kg"])
        if abs(params["rate_hz"] / 100.0 - round(params["rate_hz"] / 100.0)) > 1e-9:
            raise ParameterError(f"rate_hz {params['rate_hz']:g}: a multiple of the pilot's 100 Hz (400, 800, 1600...)")
        pair = slung_pair(tr, slings, params["rate_hz"])
        u = tr.inputs
        pilot = trim_pilot(tr, speed)
        if navigator is None:
            pair.add_law(pilot)
        else:
            # imported here: the navigation chain (and numba) is not a listing's cost
            from ..nav.onboard import OnNavigation

            pair.add_law(OnNavigation(pilot, navigator))

        def failure(p):
            p.release("hook1")
            pilot.hold_fixed(FAIL_TIME, FAIL_TIME + params["reaction_s"])

        def switch_on(p):
            p.heli.fdm["fcs/ch47/afcs-engage"] = 1.0

        def hand_over(p):
            # the AFCS takes the pitch axis: hold references from the state now, the stick held
            f = p.heli.fdm
            f["fcs/ch47/afcs/speed-ref-fps"] = f["velocities/vt-fps"]
            f["fcs/ch47/afcs/theta-ref-rad"] = f["attitude/theta-rad"]
            f["fcs/ch47/afcs/hold-engage"] = 1.0
            pilot.hand_over_longitudinal(AFCS_ON)

        events = [(FAIL_TIME, failure)]
        if params["control"] == "afcs":
            events[:0] = [(0.0, switch_on), (AFCS_ON, hand_over)]
        # every step from the failure on: a snatch lasts a few hundredths of a second
        res = pair.run(FAIL_TIME + AFTER, record_hz=50.0, events=events,
                       signals=("longitudinal", "afcs.ilca", "afcs.dash"), dense_from=FAIL_TIME)
        metrics = self.assess(res.timeseries, slings, res.broken, pair.heli.mass_properties()["mass"])
        if params["control"] == "afcs":
            metrics.update(dash_settling(res.timeseries))
        metrics["collective_trim_cm"] = u["fcs/ch47/collective-cm"] * 100.0
        if navigator is not None and navigator.ekf is not None:
            st = navigator.stats
            metrics.update({"nav.max_horizontal_error": st.max_horizontal, "nav.rms_horizontal_error": st.rms_horizontal,
                            "nav.max_height_error": st.max_height, "nav.max_attitude_error": st.max_attitude})
        marks = [Event(FAIL_TIME, {}, label="front hook fails")]
        if params["control"] == "afcs":
            marks.insert(0, Event(AFCS_ON, {}, label="AFCS takes the pitch axis"))
        sim = _as_sim(res, self.vehicle, pair.dt, marks)
        return ScenarioResult(self.name, params, sim, metrics, evaluate(self.criteria(params), metrics))

    def _navigator(self, params):
        """The Navigator the pilot flies on with ``nav=ins`` (None on the truth); its options checked."""
        from ..nav.gnss import get_gnss
        from ..nav.imu import get_grade
        from ..nav.onboard import Navigator, NavSettings

        if params["nav"] not in ("truth", "ins"):
            raise ParameterError(f"nav {params['nav']!r}: truth or ins")
        if params["nav"] == "truth":
            self.refuse_unused(params, NAV_ONLY, "the navigation solution (-p nav=ins)")
            return None
        get_grade(params["nav_imu"])
        get_gnss(params["nav_gnss"])
        # at the pilot's 100 Hz (four steps of the coupled run at its default 400 Hz)
        return Navigator(NavSettings(imu=params["nav_imu"], imu_hz=100.0, gnss=params["nav_gnss"],
                                     seed=params["nav_seed"]), FAIL_TIME + AFTER)

    @staticmethod
    def assess(df, slings, broken, heli_mass_kg=math.nan):
        """Metrics of the failure transient from the coupled time history (NaN, and not recovered,
        when the run stopped before the failure).

        Parameters
        ----------
        df : pandas.DataFrame
            The coupled run's time history (:class:`afcs.sim.coupled.CoupledResult`), every
            integration step recorded from the failure on.
        slings : sequence of afcs.model.slings.Sling
        broken : dict
            Sling -> time it went (released or broken), s.
        heli_mass_kg : float
            The helicopter's mass, kg, for the load factor the slings' force alone gives it.

        Returns
        -------
        dict
            The ADS-33E-PRF 3.1.14.4 transient over the 3 s after the failure
            (``max_attitude_change_deg``, ``max_accel_change_g`` the peak change of
            n_x, n_y, n_z at the CG, ``ads33_level`` from both), beside it our
            diagnostics (``max_accel_change_avg_g`` after a 0.5 s moving average,
            ``ads33_attitude_level`` by the attitudes alone, ``max_sling_load_factor_g``
            the change of the slings' force over the helicopter's weight,
            ``load_slack_s`` the time with every sling slack); the slings
            (``max_sling_tension_n``, ``eol_exceeded``, ``slings_broken_by_load``,
            ``load_carried``); the load's body rates over the 5 s after the
            failure (``load_{peak,min,rms}_{roll,pitch,yaw}_rate_deg_s``: the
            largest magnitude, the most negative, the root mean square) and its
            lowest pitch (``load_min_pitch_deg``, nose down negative); and
            ``recovered``.
        """
        rate_keys = [f"load_{k}_{a}_rate_deg_s" for a in ("roll", "pitch", "yaw") for k in ("peak", "min", "rms")]
        rate_keys.append("load_min_pitch_deg")
        if not len(df) or df["t"].iloc[-1] < FAIL_TIME:
            nan = math.nan
            out = {"peak_pitch_rate_deg_s": nan, "max_sling_tension_n": nan, "ads33_level": nan,
                   "ads33_attitude_level": nan, "max_attitude_change_deg": nan, "max_accel_change_g": nan,
                   "max_accel_change_avg_g": nan, "max_sling_load_factor_g": nan, "load_slack_s": nan,
                   "eol_exceeded": nan, "slings_broken_by_load": nan, "load_carried": nan}
            return {**out, **dict.fromkeys(rate_keys, nan), "recovered": 0.0}
        before = df[df["t"] < FAIL_TIME - 1e-9]
        ref = before.iloc[-1] if len(before) else df.iloc[0]       # the trimmed flight, the instant before
        after = df[df["t"] >= FAIL_TIME - 1e-9]
        window = after[after["t"] <= FAIL_TIME + ADS33_WINDOW + 1e-9]

        def change(a):
            d = window[f"heli_{a}"] - ref[f"heli_{a}"]
            return np.degrees(np.abs(np.arctan2(np.sin(d), np.cos(d))).max())   # heading wraps
        att = max(change(a) for a in ("phi", "theta", "psi"))
        axes = ("heli_nx", "heli_ny", "heli_nz")
        # ADS-33E-PRF 3.1.14.4: the peak change, every integration step of the window
        acc = max(float((window[a] - ref[a]).abs().max()) for a in axes)
        # ours, a diagnostic: the same after a centred moving average over ACCEL_AVERAGE_S
        t_all = df["t"].to_numpy()
        in_window = ((t_all >= FAIL_TIME - 1e-9) & (t_all <= FAIL_TIME + ADS33_WINDOW + 1e-9))
        avg = 0.0
        for a in axes:
            smooth = moving_average(t_all, df[a].to_numpy(), ACCEL_AVERAGE_S)
            avg = max(avg, float(np.abs(smooth[in_window] - ref[a]).max()))
        # what the slings alone do to the helicopter: the change of their force over its weight
        force = window[["sling_fn", "sling_fe", "sling_fd"]].to_numpy() - ref[["sling_fn", "sling_fe", "sling_fd"]]\
            .to_numpy(dtype=float)
        sling_g = float(np.linalg.norm(force, axis=1).max() / (heli_mass_kg * G0))
        tcols = [f"tension.{s.name}" for s in slings]
        slack = (window[tcols] <= 0.0).all(axis=1).to_numpy()
        dt = np.diff(window["t"].to_numpy(), append=window["t"].iloc[-1])
        tensions = after[tcols]
        overload = [n for n, t in broken.items() if t > FAIL_TIME + 1e-6 or n not in
                    ("front-left", "front-right")]
        carried = float(after[[f"active.{s.name}" for s in slings]].iloc[-1].sum() > 0)
        level = ads33_level(att, acc)
        rates = after[after["t"] <= FAIL_TIME + LOAD_RATE_WINDOW + 1e-9]
        # the container's long axis above the horizontal is its pitch (JSBSim keeps theta in +-90 deg)
        load_rates = {"load_min_pitch_deg": float(np.degrees(rates["load_theta"].min()))}
        for axis, col in (("roll", "load_p"), ("pitch", "load_q"), ("yaw", "load_r")):
            w = np.degrees(rates[col].to_numpy())
            load_rates.update({f"load_peak_{axis}_rate_deg_s": float(np.abs(w).max()),
                               f"load_min_{axis}_rate_deg_s": float(w.min()),
                               f"load_rms_{axis}_rate_deg_s": float(np.sqrt(np.mean(w ** 2)))})
        return {
            "peak_pitch_rate_deg_s": float(np.degrees(after["heli_q"].abs().max())),
            "max_sling_tension_n": float(tensions.max().max()),
            "ads33_level": float(level),
            "ads33_attitude_level": float(ads33_level(att, math.nan)),
            "max_attitude_change_deg": float(att),
            "max_accel_change_g": acc,
            "max_accel_change_avg_g": avg,
            "max_sling_load_factor_g": sling_g,
            "load_slack_s": float(dt[slack].sum()),
            "eol_exceeded": float(tensions.max().max() > EOL_TENSION),
            "slings_broken_by_load": float(len(overload)),
            "load_carried": carried,
            **load_rates,
            "recovered": float(level <= 3 and carried and not overload),
        }

    def criteria(self, params):
        return [
            Criterion("ADS-33 Level 3 or better", "ads33_level", "<=", 3,
                      "failure transients within the Level 3 limits of ADS-33E-PRF 3.1.14.4 for the 3 s "
                      "without recovery action, 24 deg attitude and 0.4 g peak acceleration change "
                      "(ch. 6 Table 1)"),
            Criterion("slings hold", "max_sling_tension_n", "<=", BREAKING_TENSION,
                      "no sling above its beginning-of-life strength, 7 x 7.6e4 N (ch. 6 section 4)"),
            Criterion("recovered", "recovered", "==", 1.0,
                      "ADS-33E-PRF 3.1.14.4 Level 3 or better, the load still carried, no sling broken by overload"),
        ]

    figure_titles = {
        "helicopter": "The CH-47 through the front-hook failure: pitch rate, attitude, airspeed, sling tensions",
        "load": "The container's attitude: elevations of its long and lateral axes, heading of the lateral one",
        "afcs": "The longitudinal AFCS: DASH, pitch ILCA and stick",
    }

    def figure_names(self, params):
        return ["helicopter", "load"] + (["afcs"] if params["control"] == "afcs" else [])

    def draw(self, result):
        from ..plots.helicopter import afcs_plot, failure_plot, load_plot

        figs = {"helicopter": failure_plot(result), "load": load_plot(result)}
        if result.parameters["control"] == "afcs":
            figs["afcs"] = afcs_plot(result)
        return figs


def dash_settling(df, start=0.0, until=AFCS_ON, band=DASH_BAND):
    """Where the DASH settles after the AFCS is switched on, and how long it takes.

    Parameters
    ----------
    df : pandas.DataFrame
        Time history with ``t`` (s) and ``afcs.dash`` (m).
    start, until : float
        Switch-on time and the end of the settling window, s.
    band : tuple of float
        Half-width of the band around the final position: the share of the
        move from the start, and its floor in m.

    Returns
    -------
    dict
        ``dash_settled_cm`` (the position at `until`) and ``dash_settling_s``
        (from `start` to the last exit from the band; NaN if it never entered).
    """
    w = df[(df["t"] >= start) & (df["t"] <= until)]
    final = float(w["afcs.dash"].iloc[-1])
    width = max(band[0] * abs(final - float(w["afcs.dash"].iloc[0])), band[1])
    out = (w["afcs.dash"] - final).abs() > width
    if out.all():
        settle = math.nan
    else:
        settle = float(w["t"][out].iloc[-1] - start) if out.any() else 0.0
    return {"dash_settled_cm": final * 100.0, "dash_settling_s": settle}


def _as_sim(res, vehicle, dt, events=()):
    """The coupled run as a SimResult of the helicopter; `events` (what happened when, for the figures)
    only up to where it stopped."""
    from ..sim.simulation import SimResult

    t_end = float(res.timeseries["t"].iloc[-1])
    return SimResult(res.timeseries, res.reason, t_end, [e for e in events if e.t <= t_end], vehicle, dt)


__all__ = ["ADS33_LIMITS", "AFTER", "CableFailureScenario", "ads33_level", "dash_settling", "moving_average",
           "slung_pair", "slung_trim", "trim_pilot"]
