"""The navigation chain flown on a Simulation's truth: IMU, GNSS, INS and loosely coupled EKF.

:class:`Navigator` is stepped by a :class:`afcs.sim.Simulation` like a law
(it commands nothing): it measures JSBSim's truth (position, velocity,
attitude, the body's inertial rates and the specific force at the centre of
mass), samples an IMU and a GNSS receiver from it, runs the filter and logs
its solution, its errors against the truth and its 1-sigma bounds.

The IMU increments are the means of the truth's samples at each interval's
two ends, weighted where JSBSim's integrators apply them
(:func:`sample_weights`): with a perfect IMU the INS then follows JSBSim's
own integration to the errors measured in tests/nav/test_navigator.py.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from operator import itemgetter

import numpy as np

from ..errors import AfcsError, ParameterError
from ..laws.base import Law, vector_step_of
from ..sim.simulation import law_reset_measures
from ..validation import check_numbers
from . import kernels
from .ekf import LooseEKF, LooseSettings, nav_errors, perturbed
from .gnss import GnssReceiver, get_gnss
from .imu import Imu, get_grade
from .rotations import dcm_from_euler, quat_from_dcm
from .strapdown import NavState
from .ranging import RangingReceiver, RangingSettings
from .tight import TightEKF
from .ukf import LooseUKF

__all__ = ["GYRO_OUTPUTS", "NAV_LOGS", "TRACKING_LIMIT", "NavStats", "NAV_REPLACES", "NavSettings", "Navigator", "OnNavigation"]

#: What a Navigator logs (SI): its solution, its errors against the truth (north, east, down position in
#: m; velocity and attitude error magnitudes), its 1-sigma bounds, NEES, whether a fix came since the last
#: log, and that fix's NIS (NaN without one).
NAV_LOGS = ("nav_lat", "nav_lon", "nav_h", "nav_vn", "nav_ve", "nav_vd", "nav_phi", "nav_theta", "nav_psi",
            "nav_err_n", "nav_err_e", "nav_err_d", "nav_err_v", "nav_err_att", "nav_sig_n", "nav_sig_e",
            "nav_sig_d", "nav_nees", "nav_fix", "nav_nis")


@dataclass
class NavSettings:
    """The navigation chain (SI).

    Attributes
    ----------
    imu : str or afcs.nav.imu.ImuGrade
        IMU grade (a name of :data:`afcs.nav.imu.GRADES`, or a grade).
    imu_hz : float
        IMU and INS rate, Hz (a divisor of the simulation's).
    gnss : str or None
        Receiver preset (:data:`afcs.nav.gnss.GNSS_PRESETS`); None: free inertial.
    gnss_hz : float
        Fix rate, Hz (a divisor of `imu_hz`).
    latency : float
        The fixes' latency, s.
    outages : tuple of (float, float)
        GNSS outages, s.
    seed : int
        Seed of the IMU's and receiver's errors and of the initial errors.
    initial_errors : bool
        Start the solution off the truth by draws from the filter's initial
        uncertainty (a transfer alignment's), or on it.
    lever_arm : tuple
        The IMU's position from the centre of mass, body axes, m.
    filter : LooseSettings
    coupling : {"loose", "tight"}
        Loosely coupled on the receiver's fixes (`gnss`), or tightly coupled on the pseudoranges and
        rates of the satellites tracked (:class:`afcs.nav.tight.TightEKF`; `ranging` sets the
        receiver, `gnss` only switches aiding on).
    ranging : RangingSettings
        The ranging receiver of tight coupling.
    estimator : {"ekf", "ukf"}
        The loosely coupled filter: :class:`~afcs.nav.ekf.LooseEKF` or :class:`~afcs.nav.ukf.LooseUKF`.
    carry : bool
        The UKF's sigma points carried from one fix to the next, or drawn anew at each covariance step
        (:class:`~afcs.nav.ukf.LooseUKF`'s `carry`).
    log_hz : float or None
        Rate of the logs' errors against the truth, bounds and NEES, Hz (every ``round(imu_hz / log_hz)``
        IMU steps; None: every step). They are diagnostics, not navigation: at the recorder's rate they
        cost a fraction of every step. A fix between two logs is marked at the next.
    """

    imu: object = "tactical"
    imu_hz: float = 40.0
    gnss: str | None = "m8"
    gnss_hz: float = 1.0
    latency: float = 0.0
    outages: tuple = ()
    seed: int = 0
    initial_errors: bool = True
    lever_arm: tuple = (0.0, 0.0, 0.0)
    filter: LooseSettings = field(default_factory=LooseSettings)
    coupling: str = "loose"
    ranging: RangingSettings = field(default_factory=RangingSettings)
    log_hz: float | None = 10.0
    estimator: str = "ekf"
    carry: bool = True

    def __post_init__(self):
        check_numbers(self)
        if self.coupling not in ("loose", "tight"):
            raise ParameterError(f"coupling {self.coupling!r}: 'loose' or 'tight'")
        if self.estimator not in ("ekf", "ukf"):
            raise ParameterError(f"estimator {self.estimator!r}: 'ekf' or 'ukf'")
        if self.estimator == "ukf" and self.coupling == "tight":
            raise ParameterError("the UKF is loosely coupled: estimator 'ukf' takes coupling 'loose'")
        if not isinstance(self.carry, bool):
            raise ParameterError(f"carry {self.carry!r}: True or False")
        if not self.carry and self.estimator != "ukf":
            raise ParameterError("carry=False is the UKF's (estimator 'ukf'): the EKF has no sigma points")
        if self.log_hz is not None and not self.log_hz > 0.0:
            raise ParameterError(f"log rate {self.log_hz!r} Hz: positive, or None for every step")
        if self.coupling == "tight" and self.latency != 0.0:
            raise ParameterError("tight coupling takes its measurements without latency (latency 0)")
        # the names and rates checked here, where they are given, not at the run's first step
        if isinstance(self.imu, str):
            get_grade(self.imu)
        if self.gnss is not None:
            get_gnss(self.gnss)
            if not 0.1 <= self.gnss_hz <= 20.0:
                raise ParameterError(f"GNSS rate {self.gnss_hz:g} Hz: outside 0.1-20 Hz")
        if not 1.0 <= self.imu_hz <= 10000.0:
            raise ParameterError(f"IMU rate {self.imu_hz:g} Hz: outside 1-10,000 Hz")
        if not 0.0 <= self.latency <= 2.0:
            raise ParameterError(f"GNSS latency {self.latency:g} s: outside 0-2 s")
        if len(self.lever_arm) != 3 or not all(math.isfinite(float(x)) for x in self.lever_arm):
            raise ParameterError(f"lever arm {self.lever_arm!r}: three finite numbers (m)")
        for a, b in self.outages:
            if not (math.isfinite(a) and math.isfinite(b) and a < b):
                raise ParameterError(f"GNSS outage ({a}, {b}): finite, its start before its end")
        ratio = self.imu_hz / self.gnss_hz if self.gnss else 1.0
        if self.gnss and abs(ratio - round(ratio)) > 1e-9:
            raise ParameterError(f"GNSS rate {self.gnss_hz:g} Hz is not a divisor of the IMU's {self.imu_hz:g} Hz")


#: The navigation sensors' outputs of systems/navigation-sensors.xml: the gyros' rates with their fault
#: channels applied (rad/s), and how many satellites the receiver may track (0 in an outage).
GYRO_OUTPUTS = ("sensors/imu/gyro-x-rad_sec", "sensors/imu/gyro-y-rad_sec", "sensors/imu/gyro-z-rad_sec")
TRACKING_LIMIT = "sensors/gnss/tracking-limit"

#: What a Navigator reads of the run when it is reset (:attr:`afcs.laws.Law.reset_measures`): JSBSim's
#: step and the integrators of its attitude and velocity, which say where the truth's samples lie in time.
SAMPLING = ("simulation/dt", "simulation/integrator/position/rotational", "simulation/integrator/rate/translational")

#: JSBSim's integrators (``FGPropagate::eIntegrateType``) by code, and how far (in JSBSim steps) the
#: derivative each applies over a step lies behind the step's midpoint: rectangular Euler applies the one
#: at the step's start (half a step behind), JSBSim's trapezoidal the mean of that and the one before (a
#: whole step), the Adams-Bashforth methods extrapolate to the midpoint (none). The attitude's may also be
#: Buss's first-order (at the start) or second-order method or the local linearisation (midpoint).
_VELOCITY_LAG = {1: ("rectangular Euler", 0.5), 2: ("trapezoidal", 1.0), 3: ("Adams-Bashforth 2", 0.0),
                 4: ("Adams-Bashforth 3", 0.0), 5: ("Adams-Bashforth 4", 0.0), 9: ("Adams-Bashforth 5", 0.0)}
_ATTITUDE_LAG = {**_VELOCITY_LAG, 6: ("Buss 1", 0.5), 7: ("Buss 2", 0.0), 8: ("local linearisation", 0.0)}


def sample_weights(m, imu_dt):
    """The weights of a Navigator's truth samples at an IMU interval's end: the interval's mean rate and
    force are ``w * end + (1 - w) * start`` (6: the three rates' weight, then the three forces').

    A sample's increment is what JSBSim's own integration moved over the interval. Its attitude advances
    by the rate its rotational-position integrator applies (rectangular Euler by default: the rate at
    each step's start), its inertial velocity by the force its translational-rate integrator applies
    (Adams-Bashforth 2 by default: the force extrapolated to each step's midpoint), and the specific
    force it reports after a step is the one it applied from the step's start. Against the trapezoid of
    the samples (``w = 1/2``) the attitude follows the rates `lag` steps late (its integrator's lag), the
    velocity the forces one step early less its integrator's lag. A delay `d` of what the truth follows
    behind the samples (``d = lag * dt`` for the rates, ``(lag - 1) * dt`` for the forces: negative, an
    advance, under Adams-Bashforth) over an interval `T` moves the end's weight to ``1/2 - d / T``, and
    the shifted means sum over the intervals to JSBSim's own sums. Free inertial on the B747RECOVER's
    profile with a perfect 40 Hz IMU (300 s, two turn entries) the attitude then follows JSBSim's to
    1.2e-5 rad (3e-7 at 120 Hz), where the trapezoid left half a step of the roll rate, 7e-4 rad at the
    first turn's 0.15 rad/s, and the position error is the gravity models' (tests/nav/test_navigator.py).

    JSBSim's velocity is consistent with its attitude only under an Adams-Bashforth translational
    integrator: under rectangular Euler or trapezoidal it rotates each step's force by an attitude the
    rotational integrator has moved on from, an error of its own no increment removes.

    Parameters
    ----------
    m : dict
        The reset's measurements, with :data:`SAMPLING`'s names; without any of them the samples are
        taken as exact ends of the interval (the trapezoid: an analytic truth, a hand-made measurement).
    imu_dt : float
        The IMU interval, s.

    Returns
    -------
    numpy.ndarray
        6 end weights.

    Raises
    ------
    afcs.ParameterError
        If `m` has some of :data:`SAMPLING`'s names but not all (a wrapper that lost some: the trapezoid
        would be silently wrong), or a JSBSim step that is not positive or is longer than `imu_dt`.
    afcs.AfcsError
        If JSBSim integrates with a method whose samples are not placed here (none; Buss and the local
        linearisation for the velocity, which JSBSim offers only for the attitude).
    """
    w = np.full(6, 0.5)
    given = [n for n in SAMPLING if n in m]
    if not given:
        return w
    if len(given) < len(SAMPLING):
        raise ParameterError(f"the navigator's reset has {', '.join(given)} but not "
                             f"{', '.join(n for n in SAMPLING if n not in given)}: all of them or none")
    dt = float(m[SAMPLING[0]])
    if not 0.0 < dt <= imu_dt * (1.0 + 1e-9):
        raise ParameterError(f"JSBSim's step {m[SAMPLING[0]]!r} s ({SAMPLING[0]}): positive, and no longer than "
                             f"the IMU's interval {imu_dt:g} s")
    lags = []
    for name, what, table in zip(SAMPLING[1:], ("attitude", "velocity"), (_ATTITUDE_LAG, _VELOCITY_LAG)):
        code = m[name]
        code = int(round(code)) if math.isfinite(code) else -1
        if code not in table:
            known = ", ".join(f"{k} ({v[0]})" for k, v in sorted(table.items()))
            why = "none" if code == 0 else f"{_ATTITUDE_LAG[code][0]}, for the attitude only" \
                if code in _ATTITUDE_LAG else "not a method"
            raise AfcsError(f"JSBSim integrates the {what} with method {m[name]!r} ({why}; {name}): a Navigator "
                            f"places its samples for {known}")
        lags.append(table[code][1])
    w[0:3] = 0.5 - lags[0] * dt / imu_dt
    w[3:6] = 0.5 - (lags[1] - 1.0) * dt / imu_dt
    return w


class NavStats:
    """Running summaries of a Navigator's errors against the truth, for runs whose recorder does not keep
    the law's logs (the coupled CH-47 and its load), and at every log rather than every record.

    Attributes
    ----------
    max_horizontal, max_height, max_attitude : float
        Largest horizontal (m), height (m) and attitude (rad) error.
    last_horizontal : float
        The horizontal error at the last log, m.
    """

    def __init__(self):
        #: (logs, sum of squared horizontal errors, max horizontal, max height, max attitude, last
        #: horizontal): :func:`afcs.nav.kernels.onboard_log` adds to it
        self.sums = np.zeros(6)

    n = property(lambda s: int(s.sums[0]))
    max_horizontal = property(lambda s: float(s.sums[2]))
    max_height = property(lambda s: float(s.sums[3]))
    max_attitude = property(lambda s: float(s.sums[4]))
    last_horizontal = property(lambda s: float(s.sums[5]))

    def add(self, out):
        """Add one log of :data:`NAV_LOGS` (a mapping)."""
        kernels.add_stats(self.sums, out["nav_err_n"], out["nav_err_e"], out["nav_err_d"], out["nav_err_att"])

    @property
    def rms_horizontal(self):
        """RMS horizontal error over the logs, m (NaN before one)."""
        return math.sqrt(self.sums[1] / self.sums[0]) if self.sums[0] else math.nan


def rng_clock(seed):
    """The draw of the tight filter's initial clock error (1-sigma units), seeded."""
    return np.random.default_rng([int(seed), 4]).normal(size=2)


class Navigator(Law):
    """IMU, GNSS and the loosely or tightly coupled EKF on a Simulation's truth; logs :data:`NAV_LOGS`.

    The gyros read JSBSim's rate outputs with the failure channels of
    systems/navigation-sensors.xml applied (a gyro bias step), and the
    receiver its tracking limit (an outage, or fewer satellites): the
    failures act as they do in a plain JSBSim run, and from scripts, events
    and :meth:`afcs.sim.Simulation.set_failure` alike. A loosely coupled
    receiver computes no fix with fewer than four satellites.

    On a LooseEKF the chain is compiled (:mod:`afcs.nav.kernels`): a step
    queues the truth's rate and force, and the queued intervals run in one
    call when a step owes a log or a fix, or when the solution is read
    (:attr:`ekf`, :attr:`imu`, :attr:`rates`, :attr:`specific_force`,
    :meth:`flush`): the same arithmetic on the same samples as one interval
    a step.

    A step that only queues its interval needs only the rates and forces,
    the first six of :attr:`measures`: :attr:`brief` says whether the next
    step is one, and a Simulation then reads only those
    (:attr:`afcs.laws.Law.brief_measures`).

    Parameters
    ----------
    settings : NavSettings, optional
    duration : float, optional
        The run's length, s: outages must lie inside it.
    """

    # the rates and forces first: a step that only queues its interval reads those six (brief_measures)
    measures = (*GYRO_OUTPUTS, "fx_cg", "fy_cg", "fz_cg", "lat", "lon", "h_ell", "vn", "ve", "vd", "phi", "theta",
                "psi", TRACKING_LIMIT)
    commands = ()
    logs = NAV_LOGS
    brief_measures = 6
    reset_measures = SAMPLING

    def __init__(self, settings=None, duration=None):
        self.s = settings or NavSettings()
        self.rate_hz = self.s.imu_hz
        if duration is not None:
            for a, b in self.s.outages:
                if not 0.0 <= a < b <= duration:
                    raise ParameterError(f"GNSS outage ({a:g}, {b:g}) s: outside the run (0-{duration:g} s)")
        self._ekf = self._imu = self._stats = self._owners = None
        self._queue, self._fast, self._native = [], False, False

    @property
    def ekf(self):
        """The filter (LooseEKF, LooseUKF or TightEKF; None before the reset), its INS and covariance brought
        up to the last step."""
        self.flush()
        if self._fast:
            self._ekf.ins.has_prev = bool(self._ints[kernels.PK_FLAGS])
            self._ekf.nis = float(self._scal[8])
        return self._ekf

    @property
    def imu(self):
        """The IMU (:class:`afcs.nav.imu.Imu`), its error processes brought up to the last step."""
        self.flush()
        return self._imu

    @property
    def stats(self):
        """:class:`NavStats` of the logs so far."""
        return self._stats

    @staticmethod
    def truth(m, t=0.0):
        """The truth as a NavState (ENU velocity, attitude ``q_b^l``)."""
        q = quat_from_dcm(dcm_from_euler(m["phi"], m["theta"], m["psi"]))
        return NavState(m["lat"], m["lon"], m["h_ell"], np.array([m["ve"], m["vn"], -m["vd"]]), q, t)

    def reset(self, t0, m):
        s = self.s
        self.t0 = t0
        truth = self.truth(m, 0.0)
        start = perturbed(truth, s.filter, np.random.default_rng([int(s.seed), 3])) if s.initial_errors else \
            truth.copy()
        self._imu = Imu(s.imu, s.imu_hz, seed=s.seed, lever_arm=s.lever_arm)
        self.gnss = self.ranging = None
        if s.gnss and s.coupling == "tight":
            self.ranging = RangingReceiver(s.ranging, s.gnss_hz, seed=s.seed)
            clock = self.ranging.clock + rng_clock(s.seed) * [s.ranging.clock_bias, s.ranging.clock_drift]
            self._ekf = TightEKF(start, s.imu, s.filter, s.ranging, clock=clock)
        else:
            if s.gnss:
                self.gnss = GnssReceiver(s.gnss, s.gnss_hz, latency=s.latency, outages=s.outages, seed=s.seed)
            self._ekf = LooseUKF(start, s.imu, s.filter, carry=s.carry) if s.estimator == "ukf" else \
                LooseEKF(start, s.imu, s.filter)
        self._k = 0
        self.brief = False
        # the truth's rate and force at the interval's end (row 0) and start (row 1), and the end's weight
        # in their mean (row 2: where JSBSim's integration puts the samples)
        self._wf = np.zeros((3, 6))
        self._wf[0] = [m[k] for k in _WF]
        self._wf[2] = sample_weights(m, 1.0 / s.imu_hz)
        self._inc, self._sensors = np.zeros(6), np.zeros(6)
        self._sensors[:] = self._wf[0]
        self._stats = NavStats()
        self._every = int(round(s.imu_hz / s.gnss_hz)) if s.gnss else 0
        self._log_every = 1 if s.log_hz is None else max(1, int(round(s.imu_hz / s.log_hz)))
        self._outv, self._out, self._out_of, self._fixed, self._nis = None, None, None, 0.0, math.nan
        self._log, self._truth_m = np.zeros(18), np.zeros(9)
        self._latent = self.gnss is not None and self.gnss.latency > 0.0
        # the compiled path for a LooseEKF (the IMU, the prediction, the fixes and the logs); the other
        # filters step through their own methods
        self._fast = type(self._ekf) is LooseEKF
        self._queue, self._due = [], 1
        self._own_reader = None
        # a compiled segment's: the run's start and the draws found used up (navigator_step), the outages
        # that take the satellites away, the places of the measurements (all in order)
        self._native = False
        self._npar = np.array([float(t0), 0.0])
        self._outages = np.array(s.outages, dtype=float).reshape(-1, 2) if s.outages and self.gnss is not None \
            else np.zeros((0, 2))
        self._at = np.arange(len(self.measures), dtype=np.int64)
        if self._fast:
            self._pack()

    def _pack(self):
        """Lay the arrays the compiled interval works on (the IMU's, the INS's, the filter's and this
        navigator's) into one float64 and one int64 array, the objects' attributes made views of them:
        :func:`afcs.nav.kernels.onboard_interval` then takes three arrays instead of 25 (each argument of a
        compiled call costs about 0.1 us to pass)."""
        ekf, imu, ins, s = self._ekf, self._imu, self._ekf.ins, self.s
        ekf._grow_history(1.0 / s.imu_hz)
        hold = ins.hold_height is not None
        owners = {"mats": imu, "biases": imu, "states": imu, "ps": (imu, "params"), "lever": (imu, "lever_state"),
                  "wf": (self, "_wf"), "x": ins.state, "prev": (ins, "_prev"), "gb": (ekf, "gyro_bias"),
                  "ab": (ekf, "accel_bias"), "acc": (ekf, "_acc"), "hist": (ekf, "_hist"), "P": ekf,
                  "taus": (ekf, "_taus"), "qc": (ekf, "_qc"), "inc": (self, "_inc"), "out": (self, "_sensors"),
                  "tm": (self, "_truth_m"), "sums": self._stats, "gz": (self, "_gz")}
        # a receiver without latency has its fixes taken inside the compiled interval, its draws in the
        # packed state (the rows it would have drawn itself, block by block)
        inline = self.gnss is not None and not self._latent
        a = self.gnss.accuracy if self.gnss is not None else None
        self._gz = np.zeros((self.gnss.BLOCK if inline else 0, 6))
        self._scal = np.array([float(ins.hold_height) if hold else 0.0, ekf.covariance_dt, 1.0 / s.imu_hz,
                               self._fixed, self._nis, *((a.horizontal, a.vertical, a.velocity) if a else (0.0,) * 3),
                               ekf.nis])
        self._logv = np.zeros(len(NAV_LOGS))
        owners.update(scal=(self, "_scal"), log=(self, "_logv"))
        arrays = {}
        for name in kernels.PACKED_PARTS:
            obj, attr = owners[name] if isinstance(owners[name], tuple) else (owners[name], name)
            arrays[name] = (obj, attr, getattr(obj, attr))
        buf = np.empty(sum(a.size for _, _, a in arrays.values()))
        ints = np.zeros(kernels.PK_OFFSETS + len(arrays), dtype=np.int64)
        o = 0
        for i, name in enumerate(kernels.PACKED_PARTS):
            obj, attr, a = arrays[name]
            buf[o:o + a.size] = a.ravel()
            ints[kernels.PK_OFFSETS + i] = o
            o += a.size
        self._owners = [(obj, attr) for obj, attr, _ in arrays.values()]
        ints[kernels.PK_K], ints[kernels.PK_FIX], ints[kernels.PK_LOG] = self._k, self._every, self._log_every
        ints[kernels.PK_NDRAW] = imu.gyro_draws
        ints[kernels.PK_FLAGS:kernels.PK_FLAGS + 3] = (int(ins.has_prev), int(ins.coning), int(hold))
        ints[kernels.PK_RING] = ekf._ring[0]
        ints[kernels.PK_ROWS] = len(ekf._hist)
        # a delayed fix may wait from step to step: then every step goes by the interpreter's path
        ints[kernels.PK_SELF_LOG] = int(not self._latent)
        ints[kernels.PK_GZ] = ints[kernels.PK_GROWS] = len(self._gz)      # drawn at the first fix
        self._buf, self._ints = buf, ints
        self._views()
        self._z = np.zeros((0, imu.gyro_draws + imu.accel_draws))

    def _views(self):
        """Make the packed arrays' owners' attributes views of :attr:`_buf` and :attr:`_ints` again."""
        buf, ints = self._buf, self._ints
        for i, (obj, attr) in enumerate(self._owners):
            a, o = getattr(obj, attr), ints[kernels.PK_OFFSETS + i]
            setattr(obj, attr, buf[o:o + a.size].reshape(a.shape))
        self._ekf._ring = ints[kernels.PK_RING:kernels.PK_RING + 1]

    def __getstate__(self):
        state = dict(self.__dict__)
        state.pop("_own_reader", None)          # generated: made again on first use
        return state

    def __setstate__(self, state):
        # a pickled or deep-copied navigator: its arrays came back as copies, not views of its packed state
        self.__dict__.update(state)
        if self.__dict__.get("_owners") is not None:
            self._views()

    @property
    def rates(self):
        """The compensated rate gyros, body axes, rad/s (the truth's before the first interval)."""
        self.flush()
        return self._sensors[0:3]

    @property
    def specific_force(self):
        """The compensated accelerometers, body axes, m/s^2 (the truth's before the first interval)."""
        self.flush()
        return self._sensors[3:6]

    def _interval(self, v):
        """The interpreted step's interval (the filters without a compiled one): the IMU's increments from
        the truth's and the filter's prediction; the bits of what the step owes (1 a log, 2 a fix)."""
        dt = 1.0 / self.rate_hz
        wf = self._wf
        if self._k > 0:
            wf[1] = wf[0]
            wf[0] = v[0:6]
            m = kernels.interval_mean(wf, self._k == 1)
            dth, dv = self._imu.sample(m[0:3], m[3:6])
            self._inc[0:3], self._inc[3:6] = dth, dv
            self._ekf.predict(dth, dv, dt)
            self._compensate(dt)
        self._k += 1
        k = self._k
        return int((k - 1) % self._log_every == 0) | (2 if self._every and k > 1 and (k - 1) % self._every == 0
                                                       else 0)

    def _compensate(self, dt):
        ekf = self._ekf
        kernels.compensated(ekf.state.x, self._inc, ekf.gyro_bias, ekf.accel_bias, dt, self._sensors)

    def step(self, t, m):
        out = self.step_vector(t, [m[k] for k in self.measures])
        if self._out is None or self._out_of is not out:
            self._out, self._out_of = dict(zip(NAV_LOGS, out)), out
        return self._out

    def native_step(self, steps=1):
        """The step compiled (:func:`afcs.nav.kernels.navigator_native`), for a LooseEKF's chain without a
        delayed receiver and after the run's first step; else None. The intervals queued are run first,
        and the blocks of draws topped up for `steps` steps: the same draws in the same order as the
        interpreter's blocks, drawn sooner."""
        state = self._enter_native(steps)
        return None if state is None else (kernels.navigator_native, (*state, self._at))

    def _enter_native(self, steps):
        """The packed state's arrays for a compiled segment of up to `steps` steps, or None where there
        is none (:meth:`native_step`)."""
        if not self._fast or self._latent or self._k < 1:
            return None
        rows = int(self._ints[kernels.PK_GROWS])
        fixes = steps // self._every + 1 if rows and self._every else 0
        if fixes > rows:
            return None                 # more fixes than a block in one segment: the interpreter's
        if not self._native:
            self.flush()
        ints = self._ints
        left = self._z.shape[0] - ints[kernels.PK_Z]
        if left < steps:
            # the rows left, then whole blocks, as the interpreter would draw them when they ran out
            blocks = [self._z[ints[kernels.PK_Z]:]]
            blocks += [self._imu.block() for _ in range(-(-(steps - left) // self._imu.BLOCK))]
            self._z = np.concatenate(blocks)
            ints[kernels.PK_Z] = 0
        if fixes:
            at = int(ints[kernels.PK_GZ])
            if rows - at < fixes:
                # the rows left moved first, then the receiver's next draws after them, in place
                gz = self._gz
                kept = rows - at
                gz[:kept] = gz[at:].copy()
                self.gnss.rng.standard_normal(out=gz[kept:])
                ints[kernels.PK_GZ] = 0
        # (the first interpreted step after segments reads all its measurements: it may owe something)
        self._native, self.brief = True, False
        return self._buf, ints, self._z, self._npar, self._outages

    def _sync(self):
        """After compiled segments: the step count, the next step owing something, the logs, from the
        packed state the segments left (:meth:`native_step`)."""
        self._native = False
        if self._npar[1]:
            raise AfcsError(f"the navigator's draws ran out {int(self._npar[1])} times inside compiled segments")
        ints = self._ints
        self._k = int(ints[kernels.PK_K])
        self._due = int(kernels.next_due(ints))
        self.brief = self._k + 1 < self._due
        self._outv = tuple(self._logv.tolist())

    @vector_step_of(step)
    def step_vector(self, t, v):
        if self._native:
            self._sync()
        if not self._fast:
            return self._owed(t - self.t0, v, self._interval(v))
        # the compiled chain: the truth's rate and force queued, the intervals run when the step owes
        # something (a log, a fix) or the solution is read (flush): the same arithmetic on the same
        # samples, in one call for several intervals
        q = self._queue
        q += v[0:6]
        k = self._k = self._k + 1
        if k < self._due:
            # whether the next step only queues too: then it reads only the rates and forces
            self.brief = k + 1 < self._due
            return self._outv
        tt = t - self.t0
        q += v[6:15]
        q.append(tt)
        q.append(self._satellites(tt, v[15]))
        code = self._run_queue()
        self.brief = self._k + 1 < self._due
        if code & 4:
            self._outv = tuple(self._logv.tolist())
            return self._outv
        return self._owed(tt, v, code)

    def _run_queue(self, queue=None, i=0, code=0):
        """Run the queued intervals (compiled), or the rest of `queue` from its `i`-th step after a call
        that returned `code` (-1, -2: a block of draws ran out); the last one's code
        (:func:`afcs.nav.kernels.onboard_interval`). Sets the next step that owes something."""
        if queue is None:
            queue = np.array(self._queue)
            self._queue = []
        while True:
            if code == -1:
                self._z = self._imu.block()
                self._ints[kernels.PK_Z] = 0
            elif code == -2:
                # the receiver's next block, in place: the sequence its own measure draws
                self.gnss.rng.standard_normal(out=self._gz)
                self._ints[kernels.PK_GZ] = 0
            i, code, due = kernels.onboard_batch(self._buf, self._ints, self._z, queue, i)
            if code >= 0:
                self._set_due(due)
                return code

    def solution_measures(self, lat, lon, h_ell, h, north, east):
        """What a law flying on the solution reads instead of the truth, at the last step
        (:func:`afcs.nav.kernels.solution_measures`, :data:`NAV_REPLACES` order), with the queued
        intervals run in the same compiled call."""
        if self._native:
            self._sync()
        if self._fast and self._queue:
            queue = np.array(self._queue)
            self._queue = []
            i, code, due, out = kernels.onboard_read(self._buf, self._ints, self._z, queue, lat, lon, h_ell, h, north,
                                                     east)
            if code >= 0:
                self._set_due(due)
                return out
            self._run_queue(queue, i, code)
        x, sensors = self.solution()
        return kernels.solution_measures(x, sensors, lat, lon, h_ell, h, north, east)

    def step_and_read(self, t, v, h, north, east):
        """:meth:`step_vector` at `t` on `v`, then :meth:`solution_measures` with the truth's `h`, `north`,
        `east` (its latitude, longitude and ellipsoidal height are `v`'s): ``(logs, measures)``. In one
        compiled call when nothing is queued and no delayed fix can be waiting (a law reading the
        solution at every step: :meth:`step_reader`)."""
        if getattr(self, "_own_reader", None) is None:
            n = len(self.measures)
            self._own_reader = self.step_reader({**{m: i for i, m in enumerate(self.measures)}, "h": n, "x": n + 1,
                                                 "y": n + 2}) or False
        r = self._own_reader and self._own_reader(t, (*v[:len(self.measures)], h, north, east))
        if r:
            return r
        return self.step_vector(t, v), self.solution_measures(v[6], v[7], v[8], h, north, east)

    def step_reader(self, at):
        """A function ``read(t, v)`` that steps this navigator at `t` and reads what the solution replaces
        (:meth:`step_and_read`) in one compiled call, from a caller's sequence `v`: `at` maps each of
        :attr:`measures` and the truth's ``h``, ``x`` and ``y`` (height above ground, north and east of
        the start; those three absent: not needed, 0) to its place in `v`. It returns ``(logs, measures)``, or None
        where the step cannot be one call (intervals queued, the first step, a block of draws run out),
        having done nothing: then step and read the usual way. None for a navigator that never can (a
        delayed receiver, a filter not compiled). Made after each :meth:`reset`, for that run.

        The reads are generated as indexing of `v`, so a law flying on the solution pays no copy of its
        measurements for the navigator (:class:`OnNavigation`)."""
        if not self._fast or self._latent:
            return None
        lost = [n for n in self.measures if at.get(n) is None]
        if lost:
            raise ParameterError(f"the navigator's step and read needs {', '.join(lost)} in the caller's "
                                 "measurements")

        def term(name):
            return f"v[{at[name]}]" if at.get(name) is not None else "0.0"

        mine = [term(n) for n in self.measures]
        # the satellites a fix may use: the limit read, or none in an outage where there are outages
        sats = f"satellites(tt, {mine[15]})" if self.s.outages and self.gnss is not None else mine[15]
        src = "\n".join((
            "def read(t, v):",
            "    if nav._native or nav._queue or nav._k < 1:",
            "        return None",
            "    tt = t - nav.t0",
            f"    code, due, out = kernel(nav._buf, nav._ints, nav._z, {', '.join(mine[6:15])}, tt, {sats}, "
            f"{', '.join(mine[0:6])}, {term('h')}, {term('x')}, {term('y')})",
            "    if code < 0:",
            "        return None",
            "    k = nav._k = nav._k + 1",
            "    nav._due = due",
            "    nav.brief = k + 1 < due",
            "    if code & 4:",
            "        nav._outv = tuple(nav._logv.tolist())",
            "    elif code & 3:",
            f"        nav._owed(tt, [{', '.join(mine)}], code)",
            "    return nav._outv, out"))
        ns = {"nav": self, "kernel": kernels.onboard_step_read, "satellites": self._satellites}
        exec(src, ns)  # noqa: S102 (our own source)
        return ns["read"]

    def _satellites(self, tt, limit):
        """The satellites a fix at the run's time `tt` may use, of the `limit` the step measured: none in an
        outage."""
        return 0.0 if self.s.outages and self.gnss is not None and self.gnss.in_outage(tt) else limit

    def _set_due(self, due):
        """The next step that owes something: `due`, or the next step whatever it is when a delayed fix may
        be waiting (every step looks)."""
        self._due = self._k + 1 if self._latent else due

    def state_errors(self, m):
        """The filter's 15 error states against the truth `m` and their covariance, at the last step.

        Parameters
        ----------
        m : dict
            The truth's position, velocity and attitude under :attr:`measures`' names (``lat``, ``lon``
            rad, ``h_ell`` m, ``vn``, ``ve``, ``vd`` m/s, ``phi``, ``theta``, ``psi`` rad), as a step
            has them.

        Returns
        -------
        errors : numpy.ndarray
            15, in :data:`afcs.nav.errors.STATES` order: latitude and longitude (rad), height (m), east,
            north and up velocity (m/s), the attitude's misalignment about east, north and up (rad) —
            each the solution less the truth — then the gyro drifts (rad/s) and accelerometer biases
            (m/s^2), true less estimated (what NEES and the logs take).
        P : numpy.ndarray
            15 x 15, the filter's covariance of them (a copy; the tight filter's clock states left out).

        The errors and covariance the logged NEES is of: over a Monte Carlo the mean of each error over
        its sigma shows an error common to the runs, and in which state
        (:func:`afcs.assess.navigation.bias_table`), where the NEES only shows an excess.
        """
        ekf, imu = self.ekf, self.imu
        e = nav_errors(ekf.ins.state, self.truth(m), ekf.gyro_bias, ekf.accel_bias, imu.gyro_bias, imu.accel_bias)
        return e, np.array(ekf.P[:15, :15])

    def solution(self):
        """``(x, sensors)``: the solution array (:class:`afcs.nav.strapdown.NavState`'s ``x``) and the
        compensated gyros and accelerometers (6, body axes, rad/s then m/s^2) at the last step; views,
        valid until the next step."""
        self.flush()
        return self._ekf.state.x, self._sensors

    def flush(self):
        """Run the intervals queued since the last step that owed something: the INS, its covariance, the IMU
        and the compensated sensors up to the last step. What reads them calls it (:attr:`ekf`,
        :attr:`imu`, :attr:`rates`, :attr:`specific_force`, :class:`OnNavigation`); after compiled
        segments, it takes up their state."""
        if self._native:
            self._sync()
        if self._queue:
            self._run_queue()

    def _owed(self, tt, v, code):
        """What a step owes besides its interval: a fix (`code` bit 2), a delayed fix delivered, a log
        (bit 1); the logs (a tuple of :data:`NAV_LOGS`)."""
        s, ekf, gnss = self.s, self._ekf, self.gnss
        fixed = False
        due = bool(code & 2) and not code & 8          # 8: taken inside the compiled interval
        log = bool(code & 1) or self._outv is None
        pending = gnss is not None and gnss._pending
        if not (due or log or pending):
            return self._outv
        # the truth (geodetic, ENU velocity) where a fix is taken or delivered
        lat, lon, h, v_enu = v[6], v[7], v[8], (v[10], v[9], -v[11])
        limit = int(round(v[15]))
        if gnss is not None and due:
            # a receiver solves for position and clock: no fix from fewer than four satellites
            gnss.measure(tt, lat, lon, h, v_enu, available=limit >= 4)
        if self.ranging is not None and due and not any(a <= tt < b for a, b in s.outages):
            obs = self.ranging.measure(tt, lat, lon, h, np.array(v_enu), limit=limit)
            if obs:
                ekf.update(obs)
                fixed = True
        if gnss is not None and gnss._pending:
            for fix in gnss.due(tt):
                if self._fast:
                    nis = kernels.onboard_fix(self._buf, self._ints, fix.t, fix.lat, fix.lon, fix.h, *fix.v.tolist(),
                                              *gnss.noise_variances(lat, h))
                    if math.isnan(nis):
                        ekf._at(fix.t)        # raises: the fix is older than the history kept
                else:
                    ekf.update(fix, gnss.measurement_noise(lat, h))
                fixed = True
        if fixed and not self._fast:
            if self._k > 1:
                # the sensors as compensated by the updated biases and attitude
                self._compensate(1.0 / self.rate_hz)
            self._fixed, self._nis = 1.0, ekf.nis
        if not log:
            return self._outv
        if self._fast:
            if not code & 1:
                # the first step, or a log the kernel did not take the truth of
                self._truth_m[:] = v[6:15]
            kernels.onboard_log_packed(self._buf, self._ints)
            self._outv = tuple(self._logv.tolist())
            return self._outv
        fixed, self._fixed = self._fixed, 0.0
        nis, self._nis = self._nis, math.nan
        tm = self._truth_m
        tm[:] = v[6:15]
        P = ekf.P if len(ekf.P) == 15 else np.ascontiguousarray(ekf.P[:15, :15])
        kernels.onboard_log(ekf.state.x, tm, ekf.gyro_bias, ekf.accel_bias, self._imu.gyro_bias,
                            self._imu.accel_bias, P, self._log, self._stats.sums)
        self._outv = (*self._log.tolist(), fixed, nis)
        return self._outv


#: The truth's rate and specific force a Navigator samples.
_WF = (*GYRO_OUTPUTS, "fx_cg", "fy_cg", "fz_cg")


#: What a law flying on the navigation solution reads from it instead of the truth: position (geodetic,
#: and north/east of the start moved by the INS's position error), velocity, attitude, body rates and
#: specific force (the compensated gyros and accelerometers), and the height above ground moved by the
#: INS's height error.
NAV_REPLACES = ("lat", "lon", "x", "y", "z", "h", "vn", "ve", "vd", "hdot", "vground", "phi", "theta", "psi",
                "p", "q", "r", "fx_cg", "fy_cg", "fz_cg")


class OnNavigation(Law):
    """A law that flies on a :class:`Navigator`'s solution instead of the truth.

    The navigator runs at its IMU rate; the law at its own (a whole divisor
    of it), reading :data:`NAV_REPLACES` from the solution and the rest
    (air data, surface positions) as it did. Commands and logs are the
    law's, with the navigator's logs beside them.

    Parameters
    ----------
    law : Law
    navigator : Navigator
    """

    def __init__(self, law, navigator):
        self.law, self.nav = law, navigator
        self._native = False
        ratio = navigator.rate_hz / law.rate_hz
        if abs(ratio - round(ratio)) > 1e-9 or ratio < 1:
            raise ParameterError(f"law {type(law).__name__} at {law.rate_hz:g} Hz: not a whole divisor of the "
                                 f"navigator's {navigator.rate_hz:g} Hz")
        self.every = int(round(ratio))
        self.rate_hz = navigator.rate_hz
        # the law's measurements that the solution replaces are not read (but north and east, which the
        # solution moves by its error from the truth's)
        own = [n for n in law.measures if n not in NAV_REPLACES or n in ("x", "y")]
        # the navigator's rates and forces first: a step on which neither the law runs nor the navigator
        # owes anything reads only those (brief_measures: when the law runs slower than the navigator)
        nb = navigator.brief_measures
        self.measures = tuple(dict.fromkeys((*navigator.measures[:nb], *own, *navigator.measures[nb:], "h")))
        self.brief_measures = nb if self.every > 1 else 0
        self.reset_measures = tuple(dict.fromkeys((*law_reset_measures(law), *navigator.reset_measures)))
        self.brief = False
        self.commands = law.commands
        self.logs = tuple(law.logs) + tuple(navigator.logs)
        self._outputs = tuple(law.commands) + tuple(law.logs)
        self._generate()

    def _generate(self):
        """The functions picking the navigator's measurements, the truth the substitution needs (a position
        not measured: 0, unused) and the law's measurements, each from the solution's values (s) or the
        measured ones (v): generated once (and again after a pickle, which cannot carry them)."""
        self._at = at = {n: i for i, n in enumerate(self.measures)}
        self._nav_values = itemgetter(*[at[n] for n in self.nav.measures])
        truth = [f"v[{at[n]}]" if n in at else "0.0" for n in ("lat", "lon", "h_ell", "h", "x", "y")]
        self._truth_values = eval("lambda v: (" + ", ".join(truth) + ")")  # noqa: S307 (our own source)
        replaced = {n: j for j, n in enumerate(NAV_REPLACES)}
        terms = [f"s[{replaced[n]}]" if n in replaced else f"v[{at[n]}]" for n in self.law.measures]
        self._law_values = eval("lambda v, s: [" + ", ".join(terms) + "]")  # noqa: S307 (our own source)
        # a dict law's commands and logs, in order, picked at once (where one is missing: _outputs_of)
        outs = self._outputs
        self._pick_outputs = itemgetter(*outs) if len(outs) > 1 else (lambda r: (r[outs[0]],)) if outs else \
            (lambda r: ())

    def _outputs_of(self, res):
        """A dict law's result as the tuple of its commands and logs, a log it left out NaN."""
        missing = [c for c in self.law.commands if c not in res]
        if missing:
            raise AfcsError(f"law {type(self.law).__name__} did not return command {missing[0]!r}")
        return tuple(res.get(k, math.nan) for k in self._outputs)

    def __getstate__(self):
        state = dict(self.__dict__)
        for name in ("_nav_values", "_truth_values", "_law_values", "_read", "_pick_outputs", "_wrap"):
            state.pop(name, None)
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._generate()
        if "_k" in state:           # reset before: its reader and its compiled step's Wrap for the run
            self._read = self._reader()
            self._wrap = self._native_wrap()

    def _reader(self):
        """The navigator's step and read in one call on this wrapper's measurements, for a law at the
        navigator's rate (:meth:`Navigator.step_reader`); None otherwise."""
        if self.every != 1:
            return None
        return self.nav.step_reader({n: self._at.get(n) for n in (*self.nav.measures, "h", "x", "y")})

    @property
    def events(self):
        return self.law.events

    def native_step(self, steps=1):
        """The navigator's step and the law's compiled in one (an :class:`afcs.sim.native.Wrap` of
        :func:`afcs.nav.kernels.on_navigation_pre` and ``on_navigation_post`` around the law's kernel),
        where both have one (:meth:`Navigator.native_step`, the law's ``native_step`` standing for the
        step this wrapper calls: :func:`afcs.sim.simulation.native_refusal`); else None."""
        if self._wrap is None:
            return None
        nav = self.nav._enter_native(steps)
        inner = nav and self.law.native_step(steps // self.every + 1)
        if not inner:
            return None
        if not self._native:        # (from the interpreter's state; after a segment, the segment's is ahead)
            wi, lout = self._wi, self._lout
            wi[1], wi[2] = self._k, self._last is not None
            if self._last is not None:
                lout[:] = self._last
            self._native, self.brief = True, False
        wrap = self._wrap
        if wrap.inner is not inner[0]:
            wrap = self._wrap = type(wrap)(wrap.pre, wrap.post, wrap.arity, inner[0])
        return wrap, (self._lmeas, self._lout, *nav, self._native_at, self._src, self._wi, *inner[1])

    def _sync(self):
        """After compiled segments: the step count and the law's last outputs they left (and the
        navigator's: :meth:`Navigator.flush`)."""
        self._native = False
        self.nav.flush()
        self._k = int(self._wi[1])
        self._last = tuple(self._lout.tolist()) if self._wi[2] else None
        if self.brief_measures:
            self.brief = self._k % self.every != 0 and self.nav.brief

    def _substitute(self, m):
        """The law's measurements (a dict) from the solution and the measurements `m`."""
        v = [m[n] for n in self.measures]
        return dict(zip(self.law.measures, self._law_values(v, self.nav.solution_measures(*self._truth_values(v)))))

    def reset(self, t0, m):
        from ..sim.simulation import _vector_step

        # the law's step on sequences while its step is the one that step stands for (decided here, where
        # a Simulation decides it: a step patched after the wrapper was made is obeyed)
        self._law_vector = _vector_step(self.law)
        self.nav.reset(t0, m)
        self._read = self._reader()
        self._k = 0
        self._last = None
        self.brief = False
        # a compiled segment's (native_step): the law's measurements and outputs; the places of the
        # navigator's measurements, then of the truth's h, x and y (-1: not measured), in this wrapper's;
        # where each of the law's comes from (-1 - j: the solution's j-th of NAV_REPLACES); the period,
        # the step count, whether the law has stepped, its outputs' count
        self._native = False
        replaced = {n: j for j, n in enumerate(NAV_REPLACES)}
        self._lmeas, self._lout = np.zeros(len(self.law.measures)), np.zeros(len(self._outputs))
        self._native_at = np.array([self._at.get(n, -1) for n in (*self.nav.measures, "h", "x", "y")], dtype=np.int64)
        self._src = np.array([-1 - replaced[n] if n in replaced else self._at[n] for n in self.law.measures],
                             dtype=np.int64)
        self._wi = np.array([self.every, 0, 0, len(self._outputs)], dtype=np.int64)
        self._wrap = self._native_wrap()
        self.law.reset(t0, {**{n: m[n] for n in law_reset_measures(self.law) if n in m},
                            **self._substitute(m)})

    def _native_wrap(self):
        """The Wrap of the navigator's step around the law's kernel (its inner one set at the first
        :meth:`native_step`), or None where the law's native_step does not stand for its step (decided
        at the reset, where the Simulation decides its own laws') or the navigator's chain has none."""
        from ..sim.native import Wrap
        from ..sim.simulation import native_refusal

        if not self._law_vector or not self.nav._fast or native_refusal(self.law):
            return None
        return Wrap(kernels.on_navigation_pre, kernels.on_navigation_post, 10, None)

    def step(self, t, m):
        return dict(zip(self.commands + self.logs, self.step_vector(t, [m[n] for n in self.measures])))

    @vector_step_of(step, per_instance=True)
    def step_vector(self, t, v):
        """:meth:`step` on a sequence: the measurements in :attr:`measures` order in, the law's commands and
        logs then the navigator's logs out."""
        if self._native:
            self._sync()
        if self.every == 1:
            r = self._read and self._read(t, v)
            if r:
                nav, s = r
            else:           # the step and the read apart (the first step, a block of draws run out)
                nav = self.nav.step_vector(t, self._nav_values(v))
                s = self.nav.solution_measures(*self._truth_values(v))
        else:
            # a brief step's sequence is the navigator's first measurements already
            nav = self.nav.step_vector(t, v if len(v) == self.brief_measures else self._nav_values(v))
            s = None
        if self._k % self.every == 0 or self._last is None:
            values = self._law_values(v, s if s is not None else self.nav.solution_measures(*self._truth_values(v)))
            if self._law_vector:
                self._last = tuple(self.law.step_vector(t, values))
            else:
                res = self.law.step(t, dict(zip(self.law.measures, values)))
                try:
                    # a plain dict at once (a mapping with defaults would fill in what it left out)
                    self._last = self._pick_outputs(res) if type(res) is dict else self._outputs_of(res)
                except KeyError:                     # a log left out (NaN), or a command (refused)
                    self._last = self._outputs_of(res)
        self._k += 1
        if self.brief_measures:
            self.brief = self._k % self.every != 0 and self.nav.brief
        return self._last + nav
