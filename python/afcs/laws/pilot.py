"""A crossover-model pilot flying the RECOVER profile (book ch. 7's piloted campaign, in simulation).

The human operator in a compensatory loop adapts so that, around the
crossover frequency, pilot and controlled element together look like an
integrator with a delay (McRuer's crossover model)::

    Yp(jw) Yc(jw) ~ wc exp(-j w tau_e) / (j w)

Each loop here is McRuer's quasi-linear pilot, the precision model's
high-frequency part with a slow re-trim::

    Yp(s) = Kp (T_L s + 1) / (T_I s + 1) * (1 + 1 / (T_R s)) * exp(-tau_e s) / (T_N s + 1)

:func:`equalise` picks Kp, the lead T_L or the lag T_I from the controlled
element's frequency response at the crossover frequency (the adjustment
rules: lead where the element lags more than an integrator, at most 2 s,
our setting of what a pilot generates; lag where it lags less; then the
gain that puts the crossover at wc). :func:`adapt`
lowers the crossover where the loop would keep less than 6 dB of gain
margin and 40 deg of phase margin (crossover regression, e.g. below a
lightly damped mode), in every configuration the pilot expects. The re-trim T_R
(a steady wheel, pedal or lever for a steady error, as a pilot re-trims) is
a decade below crossover. The remnant (the pilot's output that is not
correlated with the error) is white noise through the neuromuscular lag.

Numbers: an effective delay of 0.3 s and a neuromuscular lag of 0.1 s, in
the range McRuer and Krendel give for compensatory tracking of integrator-
like elements (AGARD-AG-188, 1974; the effective delay grows with the lead
the pilot has to generate). The crossover frequencies are our choice for a
transport's outer-loop tasks: below the inner loops' bandwidth (the
fault-tolerant laws' bank loop at 0.7 rad/s and flight-path loop), where a
pilot flying a flight director with a heavy aircraft closes them; they are
settings, not data.

:class:`CrossoverPilot` flies the profile of
:class:`afcs.laws.transport.ApproachGuidance` (the flight director's
targets) in one of two ways:

- ``mode="direct"``: the pilot alone, on the wheel, column (with the
  stabiliser trim switch), pedals and the four thrust levers moved together;
  the flight director gives bank and pitch attitude (climb-rate PI, as the
  baseline autopilot's). The pedals are the pilot's rudder trim: moved
  slowly until the wheel is centred (the engine-out technique), the yaw
  damper doing the rest. A compensatory sideslip loop on the pedals is no
  crossover-model task here: the pedal-to-sideslip response of the
  B747RECOVER is band-pass (phase lead below 0.3 rad/s, the Dutch roll at
  0.8 rad/s) and the loop has no stable equalisation in this pilot's form.
- ``mode="ftc"``: the pilot through a fault-tolerant law's pilot inputs
  (``pilot_*`` signals, :data:`afcs.laws.ndi.PILOT_SIGNALS`): stick for bank
  and flight-path rate (the law's rate command, attitude hold), pedals
  centred (the law holds the sideslip), lever for total thrust; hands off
  in the windows it is given (the law's identification manoeuvre).

The equalisation is set once, on the aircraft the pilot expects (for the
direct mode the intact aircraft's linear model at the start; for the
fault-tolerant mode the law's command response): after a failure the pilot
does not re-adapt, so what changes under the pilot is what the failure did
to the controlled element.
"""

from __future__ import annotations

import cmath
import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from ..errors import ParameterError
from ..validation import check_numbers
from .base import Law
from .ndi import PILOT_SIGNALS
from .transport import stabiliser_limits
from .transport import ApproachGuidance, AutopilotSettings, _clip


def pilot_director(**changes):
    """The flight director's gains for a pilot: the baseline autopilot's, with a slower localiser.

    Each outer loop is a factor of about three in bandwidth below the loop
    inside it, as a pilot closes them: with the bank loop crossing over at
    0.8 rad/s, the heading loop on the localiser, ``g/V k_psi (1 + V
    k_locdot)``, stays below 0.27 rad/s at the approach speed (87 m/s), and
    the localiser's own pole, ``V k_loc / (1 + V k_locdot)``, below
    0.09 rad/s. The autopilot's gains (a localiser heading loop at about
    0.6 rad/s behind its tight bank loop) drive a pilot with a 0.3 s delay
    into a +-25 deg bank oscillation on the localiser.

    Parameters
    ----------
    **changes
        Other :class:`afcs.laws.transport.AutopilotSettings` fields.

    Examples
    --------
    >>> d = pilot_director()
    >>> round(9.81 / 87.0 * d.k_psi * (1.0 + 87.0 * d.k_locdot), 2)
    0.25
    """
    return AutopilotSettings(**{"k_loc": 0.0015, "k_locdot": 0.01, **changes})


@dataclass(frozen=True)
class Equalisation:
    """One loop's pilot: ``Kp (T_L s + 1)/(T_I s + 1)``, the sign included in `gain`.

    Attributes
    ----------
    gain : float
        Kp, the channel's output (its unit: norm of travel, or lever) per SI unit of error.
    lead : float
        T_L, s (0: none).
    lag : float
        T_I, s (0: none).
    crossover : float
        The crossover frequency it is set for, rad/s.
    phase_margin : float
        Of the loop with the delay and the neuromuscular lag, at the crossover, rad.
    """

    gain: float
    lead: float
    lag: float
    crossover: float
    phase_margin: float


def equalise(yc, crossover, delay, neuromuscular, sign=1.0, max_lead=2.0, max_lag=20.0):
    """The crossover model's equalisation of one loop from its controlled element.

    Parameters
    ----------
    yc : complex
        The controlled element's frequency response at `crossover`: output
        (SI) per unit of the pilot's control.
    crossover : float
        The crossover frequency wc, rad/s.
    delay, neuromuscular : float
        The pilot's effective delay and neuromuscular lag, s.
    sign : float
        +1 if a positive control moves the output positive at low frequency,
        -1 if negative (a push on the column pitches the nose down): the
        sense of the control the pilot knows.
    max_lead, max_lag : float
        The largest lead and lag a pilot generates, s.

    Returns
    -------
    Equalisation
        Sign, lead or lag so that ``Yp Yc`` has an integrator's -90 deg at wc
        without the delay and the neuromuscular lag (as far as `max_lead` and
        `max_lag` allow), and the gain that gives ``|Yp Yc| = 1`` there.

    Examples
    --------
    An integrator needs neither lead nor lag, only the gain ``wc / K`` (and
    the half per cent the neuromuscular lag takes off at wc = 1 rad/s):

    >>> e = equalise(2.0 / 1j, 1.0, 0.3, 0.1)
    >>> round(e.gain, 3), e.lead, e.lag
    (0.502, 0.0, 0.0)

    A first-order lag behind it gets the lead that cancels it:

    >>> w = 1.0; e = equalise(2.0 / (1j * w * (1j * w / 0.7 + 1)), w, 0.3, 0.1)
    >>> round(e.lead, 3)
    1.429
    """
    if not (crossover > 0.0 and math.isfinite(crossover)):
        raise ParameterError(f"crossover frequency {crossover!r} rad/s: must be positive")
    if not (abs(yc) > 0.0 and cmath.isfinite(yc)):
        raise ParameterError(f"controlled element {yc!r} at {crossover} rad/s: no response to equalise")
    if sign not in (1.0, -1.0):
        raise ParameterError(f"control sense {sign!r}: +1 or -1")
    # the element seen with its sense: from 0 deg (a gain) down through -90 (an integrator) to
    # -270 deg (a double integrator behind a lag); beyond +90 it is that far below -180
    phase = cmath.phase(sign * yc)
    if phase > math.pi / 2.0:
        phase -= 2.0 * math.pi
    need = -math.pi / 2.0 - phase                  # > 0: lead needed; < 0: lag
    lead = lag = 0.0
    if need > 1e-6:
        lead = min(math.tan(min(need, math.radians(80.0))) / crossover, max_lead)
    elif need < -1e-6:
        lag = min(math.tan(min(-need, math.radians(80.0))) / crossover, max_lag)
    jw = 1j * crossover
    yp = (lead * jw + 1.0) / (lag * jw + 1.0)
    nm = 1.0 / (neuromuscular * jw + 1.0)
    gain = sign / abs(yp * nm * yc)
    loop = gain * yp * nm * yc * cmath.exp(-jw * delay)
    return Equalisation(gain, lead, lag, crossover, math.pi + cmath.phase(loop))


def loop_margins(eq, element, delay, neuromuscular, retrim=math.inf, freqs=None):
    """Gain and phase margins of one pilot loop over a frequency grid.

    Parameters
    ----------
    eq : Equalisation
    element : callable
        Controlled element's complex response at a frequency (rad/s).
    delay, neuromuscular : float
        s.
    retrim : float
        The re-trim's time constant T_R, s (inf: none).
    freqs : array_like, optional
        rad/s; 0.02-20 rad/s, 400 points, by default.

    Returns
    -------
    tuple of float
        ``(gain_margin, phase_margin)``: the smallest ``1 / |L|`` where the
        loop's phase crosses -180 deg with ``|L| < 1`` (inf if it never
        does; a crossing at a gain above one, below crossover, is the
        conditional stability a pilot's low-frequency integration gives, not
        a margin) and the smallest phase margin (rad) where ``|L|`` crosses 1.
    """
    w = np.geomspace(0.02, 20.0, 400) if freqs is None else np.asarray(freqs, dtype=float)
    jw = 1j * w
    yc = np.array([complex(element(x)) for x in w])
    yp = eq.gain * (eq.lead * jw + 1.0) / (eq.lag * jw + 1.0)
    if math.isfinite(retrim):
        yp = yp * (1.0 + 1.0 / (retrim * jw))
    loop = yp * yc * np.exp(-jw * delay) / (neuromuscular * jw + 1.0)
    mag, ph = np.abs(loop), np.unwrap(np.angle(loop))
    gm, pm = math.inf, math.inf
    for k in range(len(w) - 1):
        # -180 deg crossings (any multiple: -180, -540 ...)
        a, b = (ph[k] + math.pi) / (2 * math.pi), (ph[k + 1] + math.pi) / (2 * math.pi)
        if math.floor(a) != math.floor(b) and max(mag[k], mag[k + 1]) < 1.0:
            gm = min(gm, 1.0 / max(mag[k], mag[k + 1]))
        if (mag[k] - 1.0) * (mag[k + 1] - 1.0) <= 0.0:
            p = ph[k] + (ph[k + 1] - ph[k]) * (1.0 - mag[k]) / (mag[k + 1] - mag[k]) if mag[k + 1] != mag[k] else ph[k]
            # the phase above -180 deg, wrapped to -180 .. 180 (negative: unstable crossing)
            pm = min(pm, (p + 2.0 * math.pi) % (2.0 * math.pi) - math.pi)
    return gm, pm


def adapt(element, crossover, delay, neuromuscular, sign=1.0, retrim=math.inf, gain_margin=2.0,
          phase_margin=math.radians(40.0), steps=12, lowest=0.25):
    """The pilot's crossover for an element: the highest up to `crossover` that leaves margins.

    A pilot regresses the crossover frequency when the loop would otherwise
    come close to instability (a lightly damped mode near crossover, such as
    the Dutch roll under the wheel): the candidates run from `crossover`
    down to ``lowest * crossover`` geometrically, and the first whose loop
    (:func:`loop_margins`) keeps `gain_margin` and `phase_margin` on every
    element given is taken; if none does, the lowest.

    Parameters
    ----------
    element : callable or sequence of callable
        Complex response at a frequency, rad/s; several: the same loop in the
        configurations the pilot flies (equalised on the first, margins kept
        on all).
    crossover : float
        The crossover the pilot aims at, rad/s.
    retrim : float
        T_R as a multiple of ``1 / wc`` (inf: none).

    Returns
    -------
    Equalisation

    Examples
    --------
    An integrator keeps the crossover asked for:

    >>> adapt(lambda w: 2.0 / (1j * w), 1.0, 0.3, 0.1).crossover
    1.0
    """
    elements = list(element) if isinstance(element, (list, tuple)) else [element]
    eq = None
    for wc in np.geomspace(crossover, lowest * crossover, steps):
        wc = float(wc)
        eq = equalise(complex(elements[0](wc)), wc, delay, neuromuscular, sign)
        if all(gm >= gain_margin and pm >= phase_margin for gm, pm in
               (loop_margins(eq, e, delay, neuromuscular, retrim / wc) for e in elements)):
            return eq
    return eq


@dataclass
class HumanSettings:
    """The pilot's own dynamics (SI).

    Attributes
    ----------
    delay : float
        Effective time delay tau_e, s (0.3: McRuer and Krendel, AGARD-AG-188).
    neuromuscular : float
        Neuromuscular lag T_N, s (0.1).
    retrim : float
        The re-trim's time constant T_R as a multiple of ``1 / wc`` (10: a
        decade below crossover).
    remnant : float
        RMS of the remnant at each control, as a share of its full travel
        (0: none).
    seed : int
        Seed of the remnant.
    """

    delay: float = 0.3
    neuromuscular: float = 0.1
    retrim: float = 10.0
    remnant: float = 0.0
    seed: int = 0

    def __post_init__(self):
        check_numbers(self)
        if not 0.0 <= self.delay <= 2.0:
            raise ParameterError(f"pilot delay {self.delay} s: outside 0-2 s")
        if not 0.0 < self.neuromuscular <= 1.0:
            raise ParameterError(f"neuromuscular lag {self.neuromuscular} s: outside (0, 1] s")
        if self.retrim <= 1.0:
            raise ParameterError(f"retrim {self.retrim}: must be more than 1 (below crossover)")
        if not 0.0 <= self.remnant <= 0.5:
            raise ParameterError(f"remnant {self.remnant}: outside 0-0.5 of full travel")


class CrossoverLoop:
    """One compensatory loop of the pilot, stepped at a fixed rate.

    Parameters
    ----------
    eq : Equalisation
    human : HumanSettings
    dt : float
        Step, s.
    retrim : bool
        With the slow re-trim integral (a steady control for a steady error).
    limits : tuple of float
        The control's travel.
    rng : numpy.random.Generator, optional
        The remnant's noise (None: no remnant).
    """

    def __init__(self, eq, human, dt, retrim=True, limits=(-1.0, 1.0), rng=None):
        self.eq, self.h, self.dt = eq, human, dt
        self.t_retrim = human.retrim / eq.crossover if retrim else math.inf
        self.limits = limits
        self.rng = rng
        n = max(int(round(human.delay / dt)), 0)
        self._line = deque([0.0] * n, maxlen=n) if n else None
        self.reset(0.0)

    def reset(self, trim):
        """Start from the control at `trim` with no error."""
        self.trim = trim
        self.lagged = 0.0
        self.out = trim
        if self._line is not None:
            self._line.extend([0.0] * self._line.maxlen)

    def step(self, error, error_rate):
        """The control for an error (SI) and its rate (SI/s) the pilot perceives now."""
        eq, dt = self.eq, self.dt
        x = eq.gain * (error + eq.lead * error_rate)
        if eq.lag > 0.0:
            self.lagged += (x - self.lagged) * dt / eq.lag
            x = self.lagged
        lo, hi = self.limits
        if math.isfinite(self.t_retrim):
            # re-trim where the control is not against its stop (no wind-up)
            moved = self.trim + x * dt / self.t_retrim
            if lo < self.out < hi or (self.out >= hi and moved < self.trim) or (self.out <= lo and moved > self.trim):
                self.trim = _clip(moved, lo, hi)
        if self._line is not None:
            self._line.append(x)
            x = self._line[0]
        a = min(dt / self.h.neuromuscular, 1.0)
        if self.rng is not None and self.h.remnant > 0.0:
            # white remnant, of the given RMS after the neuromuscular lag (the lag's discrete filter passes
            # a / (2 - a) of a white sequence's variance)
            x += self.rng.normal() * self.h.remnant * (hi - lo) / 2.0 * math.sqrt((2.0 - a) / a)
        target = _clip(self.trim + x, lo, hi)
        self.out += (target - self.out) * a
        return self.out


@dataclass
class PilotSettings:
    """Crossover frequencies (rad/s) of :class:`CrossoverPilot`'s loops and its rate.

    Attributes
    ----------
    rate_hz : float
    bank, pitch, flight_path, speed : float
        Crossover frequency of each loop, rad/s: bank (wheel or stick), pitch
        attitude (column, direct mode), flight-path angle (stick, through a
        fault-tolerant law), calibrated airspeed (levers).
    k_rudder_trim : float
        Pedal rate (norm/s) per wheel (norm) the pilot holds, direct mode: he
        trims the rudder until the wheel is centred (20 s time constant).
    k_trim : float
        Stabiliser trim rate (rad/s) per column (norm) the pilot holds: he
        trims the column force out (direct mode).
    human : HumanSettings
    """

    rate_hz: float = 40.0
    bank: float = 0.8
    pitch: float = 1.0
    flight_path: float = 0.4
    speed: float = 0.3
    k_rudder_trim: float = 0.05
    k_trim: float = 0.01
    human: HumanSettings = field(default_factory=HumanSettings)

    def __post_init__(self):
        check_numbers(self)
        for name in ("bank", "pitch", "flight_path", "speed"):
            if not getattr(self, name) > 0.0:
                raise ParameterError(f"crossover frequency {name} = {getattr(self, name)}: must be positive")


#: Loops of each mode: name -> (crossover setting, control the loop moves, its sense: +1 if a positive
#: control moves the loop's output positive). Wheel right banks right; a push (positive column) pitches
#: the nose down.
LOOPS = {"direct": {"bank": ("bank", "aileron_cmd", 1.0), "pitch": ("pitch", "elevator_cmd", -1.0),
                    "speed": ("speed", "throttle", 1.0)},
         "ftc": {"bank": ("bank", "pilot_roll", 1.0), "flight_path": ("flight_path", "pilot_pitch", 1.0),
                 "speed": ("speed", "pilot_thrust", 1.0)}}


class CrossoverPilot(Law):
    """A pilot model flying the RECOVER profile, alone or through a fault-tolerant law.

    Parameters
    ----------
    plan : afcs.laws.transport.ApproachPlan
    mode : str
        ``"direct"`` (the pilot alone on the controls) or ``"ftc"`` (through
        a fault-tolerant law's pilot inputs).
    elements : dict
        Controlled element of each loop of `mode` (:data:`LOOPS`): a callable
        of the frequency (rad/s) returning the complex response, SI output
        per unit of the control, or several (the configurations the pilot
        flies, the first the one equalised on; :func:`adapt`).
    trim : dict
        The controls at the start: ``stabilizer`` (rad), ``throttle`` (0..1),
        ``flaps`` (rad), ``gear``; and ``thrust`` (the lever, 0..1, ftc mode).
    settings : PilotSettings, optional
    guidance : afcs.laws.transport.AutopilotSettings, optional
        The flight director's gains (:func:`pilot_director` by default).
    hands_off : sequence of (float, float), optional
        Windows (s) in which the pilot leaves the stick centred and the lever
        where it is (ftc mode): the law's identification manoeuvre, which the
        pilot is briefed not to fly against. After each window the loops
        start again from the controls as they are.

    Attributes
    ----------
    equalisation : dict
        Loop name -> :class:`Equalisation` the pilot adopted.
    """

    def __init__(self, plan, mode, elements, trim, settings=None, guidance=None, hands_off=()):
        if mode not in LOOPS:
            raise ParameterError(f"pilot mode {mode!r}: direct or ftc")
        missing = set(LOOPS[mode]) - set(elements)
        if missing:
            raise ParameterError(f"pilot mode {mode}: no controlled element for {', '.join(sorted(missing))}")
        self.plan, self.mode, self.trim = plan, mode, dict(trim)
        self.hands_off = tuple((float(a), float(b)) for a, b in hands_off)
        if any(not a < b for a, b in self.hands_off):
            raise ParameterError(f"hands-off windows {self.hands_off}: each (start, end) with start < end")
        self.s = settings or PilotSettings()
        self.gs = guidance or pilot_director()
        self.rate_hz = self.s.rate_hz
        h = self.s.human
        self.equalisation = {}
        for name, (wc_name, _, sense) in LOOPS[mode].items():
            retrim = h.retrim if self._retrims(name) else math.inf
            self.equalisation[name] = adapt(elements[name], getattr(self.s, wc_name), h.delay, h.neuromuscular,
                                            sense, retrim)
        if mode == "direct":
            self.measures = ("lat", "lon", "h", "hdot", "vcas", "vground", "vn", "ve", "theta", "phi", "psi",
                             "p", "q", "r")
            self.commands = ("elevator_cmd", "aileron_cmd", "rudder_cmd", "stabilizer_cmd", "flap_cmd", "gear_cmd",
                             "throttle1", "throttle2", "throttle3", "throttle4")
            self.logs = ("phase", "theta_cmd", "phi_cmd", "heading_cmd", "height_cmd", "speed_cmd",
                         "along_m", "cross_m", "loc_dev", "gs_dev")
        else:
            self.measures = ("lat", "lon", "h", "hdot", "vcas", "vground", "vn", "ve", "vd", "theta", "phi",
                             "psi", "p", "q", "r")
            self.commands = PILOT_SIGNALS
            self.logs = ("pilot_phi_target", "pilot_gamma_target", "pilot_speed_target")
        self.guidance = ApproachGuidance(plan, self.gs, self.trim["flaps"], self.trim["gear"])

    def _retrims(self, name):
        """Whether the loop re-trims: all but the column, whose steady part the stabiliser trim takes.
        A rate-command channel re-trims too: the law's stick deadband would otherwise leave the error
        that fits inside it (a flight-path error of deadband / Kp, 10-20 m on the glideslope)."""
        return name != "pitch"

    @property
    def events(self):
        """Phase -> entry time, s (the flight director's)."""
        return self.guidance.events

    def reset(self, t0, m):
        dt = 1.0 / self.rate_hz
        h = self.s.human
        rng = np.random.default_rng([h.seed, 747]) if h.remnant > 0.0 else None
        lever = (0.0, 1.0)
        self.loops = {}
        for name, (_, control, _) in LOOPS[self.mode].items():
            limits = lever if control in ("throttle", "pilot_thrust") else (-1.0, 1.0)
            self.loops[name] = CrossoverLoop(self.equalisation[name], h, dt, retrim=self._retrims(name),
                                             limits=limits, rng=rng)
        start = self.trim["thrust"] if self.mode == "ftc" else self.trim["throttle"]
        self.loops["speed"].reset(start)
        self.guidance.reset(t0, m)
        self.i_hdot = 0.0
        self.theta0 = m["theta"]
        self.stab = self.trim.get("stabilizer", 0.0)
        self.pedal = 0.0
        self._prev = {"vcas": m["vcas"], "gamma": self._gamma(m)}
        self._off = False

    @staticmethod
    def _gamma(m):
        return math.atan2(m["hdot"], max(m["vground"], 1.0))

    def _rate(self, key, value, dt):
        """A perceived rate by differencing (the pilot sees the needle move)."""
        r = (value - self._prev[key]) / dt
        self._prev[key] = value
        return r

    def step(self, t, m):
        dt = 1.0 / self.rate_hz
        g = self.guidance.update(t, m, dt)
        L = self.loops
        phi, theta = m["phi"], m["theta"]
        if self.mode == "ftc" and any(a <= t < b for a, b in self.hands_off):
            self._off = True
            self._prev.update(vcas=m["vcas"], gamma=self._gamma(m))
            return {"pilot_engaged": 1.0, "pilot_roll": 0.0, "pilot_pitch": 0.0, "pilot_yaw": 0.0,
                    "pilot_thrust": L["speed"].out, "pilot_phi_target": g["phi_cmd"],
                    "pilot_gamma_target": math.nan, "pilot_speed_target": g["speed_cmd"]}
        if self._off:
            # back on the controls: the stick from centre, the lever from where it was left
            self._off = False
            L["bank"].reset(0.0)
            L["flight_path"].reset(0.0)
            L["speed"].reset(L["speed"].out)
        phi_dot = m["p"] + (m["q"] * math.sin(phi) + m["r"] * math.cos(phi)) * math.tan(theta)
        e_v = g["speed_cmd"] - m["vcas"]
        v_dot = self._rate("vcas", m["vcas"], dt)
        lever = L["speed"].step(e_v, -v_dot)
        roll = L["bank"].step(g["phi_cmd"] - phi, -phi_dot)
        if self.mode == "ftc":
            gamma = self._gamma(m)
            gamma_dot = self._rate("gamma", gamma, dt)
            gamma_c = math.asin(_clip(g["hdot_cmd"] / max(m["vground"], 30.0), -0.25, 0.25))
            pitch = L["flight_path"].step(gamma_c - gamma, -gamma_dot)
            return {"pilot_engaged": 1.0, "pilot_roll": roll, "pilot_pitch": pitch, "pilot_yaw": 0.0,
                    "pilot_thrust": lever, "pilot_phi_target": g["phi_cmd"], "pilot_gamma_target": gamma_c,
                    "pilot_speed_target": g["speed_cmd"]}
        # direct: the flight director's pitch bar from the climb-rate error (the autopilot's PI)
        s = self.gs
        e_hdot = g["hdot_cmd"] - m["hdot"]
        self.i_hdot = _clip(self.i_hdot + e_hdot * dt, -300.0, 300.0)
        theta_cmd = _clip(self.theta0 + s.k_hdot * e_hdot + s.k_hi * self.i_hdot, *s.theta_limits)
        theta_dot = m["q"] * math.cos(phi) - m["r"] * math.sin(phi)
        column = L["pitch"].step(theta_cmd - theta, -theta_dot)
        # the pilot trims the column force out with the stabiliser trim switch
        self.stab = _clip(self.stab + self.s.k_trim * column * dt, *stabiliser_limits())
        # rudder trim until the wheel is centred: a positive pedal (nose left) sideslips the aircraft
        # from the right, and the dihedral effect rolls it left, which the wheel holds to the right
        self.pedal = _clip(self.pedal - self.s.k_rudder_trim * roll * dt, -1.0, 1.0)
        out = {"elevator_cmd": column, "aileron_cmd": roll, "rudder_cmd": self.pedal, "stabilizer_cmd": self.stab,
               "flap_cmd": g["flaps"], "gear_cmd": g["gear"], "theta_cmd": theta_cmd}
        for n in (1, 2, 3, 4):
            out[f"throttle{n}"] = lever
        for k in ("phase", "phi_cmd", "heading_cmd", "height_cmd", "speed_cmd", "along_m", "cross_m",
                  "loc_dev", "gs_dev"):
            out[k] = g[k]
        return out


__all__ = ["CrossoverLoop", "CrossoverPilot", "Equalisation", "HumanSettings", "LOOPS", "PilotSettings", "adapt",
           "equalise", "loop_margins", "pilot_director"]
