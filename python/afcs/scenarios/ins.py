"""The navigation chain of book ch. 1 flown on JSBSim (``ins-flight``).

The B747RECOVER flies the first minutes of the RECOVER profile (straight and
level at 3,000 ft, then the right turn to the localiser) with the baseline
autopilot on the truth, while :class:`afcs.nav.onboard.Navigator` runs the
IMU, the GNSS receiver and the loosely coupled EKF on JSBSim's truth, with
a GNSS outage over the turn. The verdicts judge the navigation solution
against its own covariance and against the raw fixes.
"""

from __future__ import annotations

import math

import numpy as np

from ..assess import Criterion, evaluate
from ..errors import ParameterError
from ..laws.base import Law
from .base import Parameter, Scenario, ScenarioResult

__all__ = ["ErrorProbe", "InsFlightScenario", "NEES_CHECKS", "fly_profile", "profile_simulation"]

#: Times at which ins-flight reports its NEES, from its outage windows: aided before the outage, at the
#: outage's end, and 60 s after it (NaN where a run has no outage or ends before).
NEES_CHECKS = {
    "aided": lambda outages: outages[0][0] - 10.0 if outages else 90.0,
    "outage_end": lambda outages: outages[0][1] - 0.5 if outages else math.nan,
    "after": lambda outages: outages[0][1] + 60.0 if outages else math.nan,
}


def profile_simulation(nav, duration, weight_t=300.0, events=(), flown=False):
    """The Simulation of :func:`fly_profile`, trimmed, its laws and events added, not yet run; with
    `flown`, the autopilot flies on the navigation solution (:class:`afcs.nav.onboard.OnNavigation`)
    instead of beside it."""
    return _profile(nav, duration, weight_t, events, flown)[0]


def _profile(nav, duration, weight_t=300.0, events=(), flown=False):
    """:func:`profile_simulation` and its Navigator (None without `nav`)."""
    from ..laws.transport import Autopilot, YawDamper
    from ..model import load
    from ..nav.onboard import Navigator, OnNavigation
    from ..sim import Simulation
    from .recover import profile_plan, start_commands, start_trim

    tr = start_trim(load("B747RECOVER"), weight_t, 210.0)
    sim = Simulation("B747RECOVER", dt=1 / 120)
    sim.set_trim(tr)
    sim.add_law(YawDamper())
    autopilot = Autopilot(profile_plan(210.0, 170.0, 60.0), start_commands(tr))
    navigator = Navigator(nav, duration) if nav is not None else None
    if navigator is not None and flown:
        sim.add_law(OnNavigation(autopilot, navigator))
    else:
        sim.add_law(autopilot)
    if navigator is not None and not flown:
        sim.add_law(navigator)
    for e in events:
        sim.add_event(e)
    return sim, navigator


class ErrorProbe(Law):
    """A Navigator's NEES and error states over their sigmas at given times
    (:meth:`afcs.nav.onboard.Navigator.state_errors`), for a Monte Carlo's checks
    (:func:`afcs.assess.navigation.consistency_table`, :func:`afcs.assess.navigation.bias_table`).

    Added after the navigator at its rate, it steps at the navigator's instants, on the truth the
    navigator measured there. It takes a time at the navigator's step nearest it, within half an IMU
    interval; a time before the run or after its end is not taken.

    Parameters
    ----------
    navigator : afcs.nav.onboard.Navigator
    times : dict
        Name -> time from the run's start, s (a NaN one is never taken).

    Attributes
    ----------
    nees : dict
        Name -> the NEES over the 15 states, for the times taken.
    ratios : dict
        Name -> the 15 errors over their sigmas (:data:`afcs.nav.errors.STATES` order), for the times
        taken.
    """

    measures = ("lat", "lon", "h_ell", "vn", "ve", "vd", "phi", "theta", "psi")

    def __init__(self, navigator, times):
        self.nav, self.times = navigator, dict(times)
        self.rate_hz = navigator.rate_hz
        self.nees, self.ratios = {}, {}

    def reset(self, t0, m):
        self.t0, self.nees, self.ratios = t0, {}, {}
        self._todo = sorted((t, name) for name, t in self.times.items() if math.isfinite(t) and t >= 0.0)
        self._half = 0.5 / self.rate_hz

    def step(self, t, m):
        tt = t - self.t0
        # every time this step is the nearest step to (a time between two steps goes to the nearer)
        while self._todo and tt >= self._todo[0][0] - self._half:
            tc, name = self._todo.pop(0)
            if tt - tc > self._half:        # passed without a step near it (a time before the first step)
                continue
            from ..nav import kernels

            e, P = self.nav.state_errors(m)
            self.nees[name] = float(kernels.nees(e, P))
            self.ratios[name] = e / np.sqrt(np.diag(P))
        return {}


def fly_profile(nav, duration, weight_t=300.0, progress=None, events=()):
    """Fly the RECOVER profile's start with the baseline autopilot and a Navigator; the SimResult.

    Parameters
    ----------
    nav : afcs.nav.onboard.NavSettings or None
        The navigation chain; None flies without one (the closed loop it is measured against).
    duration : float
        s.
    weight_t : float
        All-up weight, t.
    events : sequence of afcs.sim.Event
        Scheduled failures, e.g. of the navigation sensors (``failures/gnss/outage``).
    """
    return profile_simulation(nav, duration, weight_t, events).run(duration, record_hz=RECORD_HZ, progress=progress)


#: The recording rate of :func:`fly_profile` and of ins-flight, Hz.
RECORD_HZ = 10.0


class InsFlightScenario(Scenario):
    """GNSS-aided INS on the B747RECOVER's truth, with an outage over the turn."""

    name = "ins-flight"
    vehicle = "B747RECOVER"
    description = ("ch. 1, GNSS-aided INS on JSBSim's truth: the B747RECOVER into its first turn, loosely coupled "
                   "EKF, a GNSS outage over the turn")
    parameters = (
        Parameter("imu", "tactical", "IMU grade: navigation, tactical or consumer"),
        Parameter("imu_hz", 40.0, "IMU and INS rate (a divisor of JSBSim's 120 Hz)", "Hz", 10.0, 120.0),
        Parameter("gnss", "m8", "GNSS receiver: m8 or sps"),
        Parameter("gnss_hz", 1.0, "fix rate (a divisor of the IMU's)", "Hz", 0.1, 20.0),
        Parameter("latency", 0.0, "fix latency", "s", 0.0, 2.0),
        Parameter("outage_start", 100.0, "start of the GNSS outage", "s", 0.0, 3000.0),
        Parameter("outage_s", 60.0, "length of the outage (0: none)", "s", 0.0, 3000.0),
        Parameter("duration", 300.0, "length of the run", "s", 60.0, 3000.0),
        Parameter("seed", 0, "seed of the IMU, receiver and initial errors", "", 0, 2**31 - 1),
        Parameter("coupling", "loose", "integration: loose (the receiver's fixes) or tight (pseudoranges)"),
        Parameter("estimator", "ekf", "the loosely coupled filter: ekf, or ukf (afcs.nav.ukf)"),
    )

    def simulate(self, params, progress=None):
        from ..nav.gnss import get_gnss
        from ..nav.imu import get_grade
        from ..nav.onboard import NavSettings
        from ..sim import Event

        get_grade(params["imu"])
        acc = get_gnss(params["gnss"])
        if 120.0 / params["imu_hz"] != round(120.0 / params["imu_hz"]):
            raise ParameterError(f"imu_hz {params['imu_hz']:g} Hz is not a divisor of the simulation's 120 Hz")
        a, b = params["outage_start"], params["outage_start"] + params["outage_s"]
        outages = ((a, b),) if params["outage_s"] > 0.0 else ()
        if b > params["duration"] and outages:
            raise ParameterError(f"GNSS outage ({a:g}, {b:g}) s: outside the run (0-{params['duration']:g} s)")
        # the outage is the failure channel's, as a script or a user's event would set it
        events = [Event(a, {"failures/gnss/outage": 1}, "GNSS outage"), Event(b, {"failures/gnss/outage": 0})] \
            if outages else []
        nav = NavSettings(imu=params["imu"], imu_hz=params["imu_hz"], gnss=params["gnss"], gnss_hz=params["gnss_hz"],
                          latency=params["latency"], seed=params["seed"], coupling=params["coupling"],
                          estimator=params["estimator"])
        sim, navigator = _profile(nav, params["duration"], events=events)
        probe = sim.add_law(ErrorProbe(navigator, {name: tc(outages) for name, tc in NEES_CHECKS.items()}))
        res = sim.run(params["duration"], record_hz=RECORD_HZ, progress=progress)
        metrics = self._metrics(res.timeseries, outages, acc, params["gnss_hz"])
        # the NEES and the error states over their sigmas at the checks, the navigator's at its step
        # nearest each (for the Monte Carlo's consistency and per-state checks)
        from ..nav.errors import STATES

        for name in NEES_CHECKS:
            metrics[f"nees_at.{name}"] = probe.nees.get(name, math.nan)
        for name in NEES_CHECKS:
            z = probe.ratios.get(name)
            for state, value in zip(STATES, z if z is not None else [math.nan] * len(STATES)):
                metrics[f"z_at.{name}.{state}"] = float(value)
        return ScenarioResult(self.name, params, res, metrics, evaluate(self.criteria(params), metrics))

    @staticmethod
    def _metrics(df, outages, acc, gnss_hz):
        horiz = np.hypot(df["nav_err_n"], df["nav_err_e"])
        sig = np.hypot(df["nav_sig_n"], df["nav_sig_e"])
        inside = (df["nav_err_n"].abs() <= 3 * df["nav_sig_n"]) & (df["nav_err_e"].abs() <= 3 * df["nav_sig_e"])
        settle = 30.0 + 10.0 / gnss_hz                 # after the first fixes have converged the filter
        aided = df["t"] > settle
        for a, b in outages:
            aided &= ~((df["t"] >= a) & (df["t"] < b + settle))
        m = {"aided_horizontal_rms": float(np.sqrt(np.mean(horiz[aided] ** 2))) if aided.any() else math.nan,
             "fix_horizontal_rms": math.sqrt(2.0) * acc.horizontal,
             "inside_3sigma": float(inside[df["t"] > settle].mean()),
             "max_attitude_error": float(df["nav_err_att"].max()),
             "max_velocity_error": float(df["nav_err_v"].max()),
             "mean_nees": float(df["nav_nees"][df["t"] > settle].mean())}
        # for a Monte Carlo over seeds (campaign ins-montecarlo): the fixes' NIS (the NEES at fixed times is
        # the ErrorProbe's)
        nis = df["nav_nis"].dropna() if "nav_nis" in df else df.iloc[0:0]
        m["nis_sum"], m["nis_count"] = float(nis.sum()), float(len(nis))
        if outages:
            a, b = outages[0]
            end = (df["t"] > b - 1.0) & (df["t"] < b)
            m["outage_end_error"] = float(horiz[end].max()) if end.any() else math.nan
            m["outage_end_sigma"] = float(sig[end].mean()) if end.any() else math.nan
            m["outage_end_in_3sigma"] = float(m["outage_end_error"] <= 3 * m["outage_end_sigma"])
            # flown, not the covariance (which grows without fixes by construction): the error itself
            m["outage_error_growth"] = m["outage_end_error"] / m["aided_horizontal_rms"]
        return m

    def criteria(self, params):
        from ..nav.gnss import get_gnss

        fix_rms = math.sqrt(2.0) * get_gnss((params or {}).get("gnss", "m8")).horizontal
        out = [Criterion("aided: better than the fixes", "aided_horizontal_rms", "<=", fix_rms,
                         "aided horizontal RMS error below the raw fixes' (sqrt 2 of the receiver's 1 sigma)", unit="m"),
               Criterion("consistent", "inside_3sigma", ">=", 0.95,
                         "north and east errors inside the filter's 3 sigma at least 95 % of the time")]
        if params is None or params.get("outage_s", 60.0) > 0.0:
            out += [Criterion("outage: bounded as predicted", "outage_end_in_3sigma", "==", 1.0,
                              "the horizontal error at the outage's end inside the filter's 3 sigma"),
                    Criterion("outage: the error grows", "outage_error_growth", ">", 2.0,
                              "the horizontal error at the outage's end over the aided RMS: without fixes the "
                              "inertial solution drifts (a flown check that the aiding did the work)")]
        return out

    figure_titles = {"errors": "Navigation errors against the truth, with the filter's 3-sigma bounds and the outage"}

    def draw(self, result):
        from ..plots.nav import nav_errors_plot

        p = result.parameters
        outage = (p["outage_start"], p["outage_start"] + p["outage_s"]) if p["outage_s"] > 0 else None
        return {"errors": nav_errors_plot(result.sim.timeseries, outage)}
