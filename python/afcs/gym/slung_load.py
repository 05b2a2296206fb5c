"""``afcs/CH47-SlungLoad-v0``: hover with the container through a sling failure (book ch. 6).

The CH-47 and its underslung container as the cable-failure scenario flies
them (:mod:`afcs.scenarios.ch47`, docs/scenarios/ch47-cable-failure.md): a
coupled trim with the load hanging, the two bodies stepped together by
:class:`afcs.sim.coupled.CoupledSimulation`, the PID pilot of the chapter
(:class:`afcs.laws.helicopter.PIDPilot`) as the baseline. The episode's
coupled run goes in pieces (``CoupledSimulation.run(..., last=False)``), one
per env step, so that it is the run a scenario makes in one go.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..assess.criteria import ADS33_FAILURE_TRANSIENTS
from ..errors import ParameterError
from ..scenarios.ch47 import AFTER
from ..units import KT
from ..validation import check_real
from .core import AfcsEnv, Channel, FailureMode

DEG = math.pi / 180.0

#: ADS-33E-PRF 3.1.14.4 Level-1 limits that normalise the reward terms (the scenario's
#: verdict, afcs.assess.criteria.ADS33_FAILURE_TRANSIENTS): attitude change 3 deg, load-factor
#: change 0.05 g.
LEVEL1 = {"attitude": ADS33_FAILURE_TRANSIENTS[0][0], "accel": ADS33_FAILURE_TRANSIENTS[0][1]}
#: A normalised term counts at most its Level-3 limit over its Level-1 one (24 / 3 deg, 0.4 / 0.05 g:
#: 8 both; beyond Level 3 a transient is no worse for the standard): 64 a second squared.
TERM_CAP = {"attitude": ADS33_FAILURE_TRANSIENTS[2][0] / LEVEL1["attitude"],
            "accel": ADS33_FAILURE_TRANSIENTS[2][1] / LEVEL1["accel"]}
#: The scenario's time after the failure (5 s): the latest failure leaves it.
AFTER_FAILURE_S = AFTER
#: Integration rate of both bodies, Hz: the scenario's default (a multiple of the pilot's 100 Hz).
RATE_HZ = 400.0
#: Largest speed of the start, kt: ADS-33E-PRF's hover and low-speed range (below 45 kt), where
#: its 3 s without recovery action (the scenario's window) applies.
LOW_SPEED_KT = 45.0

def _sticks():
    """Stick travel, m: the CH47's controls in the vehicle registry (book ch. 6 Appendix B)."""
    from ..vehicles import get_vehicle

    return {c.prop[len("fcs/ch47/"):-len("-cm")]: (c.lower, c.upper) for c in get_vehicle("CH47").controls}


STICKS = _sticks()

_HOOKS = ("hook1", "hook2")
_SLINGS = ("front-left", "front-right", "rear-left", "rear-right")
_HELI = ("phi", "theta", "psi", "p", "q", "r", "vn", "ve", "vd", "x", "y", "h",
         "accelerations/Nx", "accelerations/Ny", "accelerations/Nz")


class _CoupledRun:
    """An episode's coupled run driven as AfcsEnv drives a :class:`afcs.sim.simulation.Run`.

    Each :meth:`advance` is a piece of the pair's run (``last=False``): the
    instant reached is left to the next piece, where the agent's new action
    is taken. Every integration step is recorded (``dense_from=0``): a sling
    snatching taut loads the helicopter for a few hundredths of a second.
    """

    def __init__(self, pair, events):
        self.pair, self._events = pair, sorted(events, key=lambda e: e[0])
        self.reason = None
        self.piece = None
        self._frames = []

    @property
    def t(self):
        """The instant the pair rests at, s."""
        return self.pair.t

    def advance(self, steps):
        """Run `steps` integration steps; the stop reason (``"body: reason"``) or None."""
        if self.reason is not None:
            return self.reason
        pair = self.pair
        # an event goes to the piece that takes its instant: those not taken yet
        todo = [e for e in self._events if e[0] > pair.t - 0.5 * pair.dt]
        res = pair.run(steps * pair.dt, record_hz=1.0 / pair.dt, events=todo, dense_from=0.0, last=False)
        self.piece = res.timeseries
        self._frames.append(res.timeseries)
        if res.reason != "completed":
            self.reason = res.reason
        return self.reason

    def check(self):
        """Either body's conditions at the instant reached; the stop reason or None."""
        if self.reason is None:
            self.reason = self.pair.check()
        return self.reason

    def result(self):
        """The episode's :class:`afcs.sim.coupled.CoupledResult` so far: every integration step up to
        the one before the instant the pair rests at (that one is the next piece's), or to where a
        condition stopped it."""
        from ..sim.coupled import CoupledResult

        frames = [f for f in self._frames if len(f)]
        df = pd.concat(frames, ignore_index=True) if frames else self.pair._frame([], ())
        return CoupledResult(df, self.reason or "running", dict(self.pair.broken))


class CH47SlungLoadEnv(AfcsEnv):
    """The CH-47 with its container (2 t by default) in a trimmed hover (or low-speed flight): keep it
    there through a sling failure.

    The start is the scenario's coupled trim (the container hanging on two
    V pairs, 300 m, hover by default), trimmed once per environment. Both
    bodies at 400 Hz, the pilot at 100 Hz, the agent at 50 Hz, 15 s
    episodes, the failure at 2-10 s (the latest leaves the scenario's 5 s
    after it).

    Parameters
    ----------
    residual_to : {None, "baseline"}
        None: the action is the four stick positions. ``"baseline"``: it is
        added to what the PID pilot commands (the scenario's baseline; its
        AFCS, systems/CH47-afcs.xml, stays off as in its default
        ``control=pid``).
    failures, no_failure_probability, render_mode
        As :class:`afcs.gym.core.AfcsEnv`.
    speed_kt : float
        Forward speed of the trim, kt, 0 (hover) to 45 (ADS-33E-PRF's low speed).
    load_kg : float
        Container mass, kg (the scenario's range: 2000-10000; book 2000, 6000, 10000).
    suspension : {2, 3}
        Two V pairs, or with the redundant HUSLE pair on the centre hook.
    altitude_m : float
        Height of the trim, m (the scenario's range, 50-3000).
    reaction_s : float
        After the failure the pilot holds the sticks fixed this long, s
        (the scenario's reaction time, 0-5 s; 1 s its default). In residual
        mode the agent's action still adds on top.
    episode_s : float, optional
        Episode length, s (default 15).
    failure_time : (float, float), optional
        Interval the failure instant is drawn from, s (default 2-10).

    Notes
    -----
    Observations (SI): the helicopter's roll, pitch, heading from the trim's (rad), body
    rates (rad/s), NED velocity (m/s), position north and east of the start
    and height above ground (m), load factors at the CG (g); the load's
    swing, the angle of the line from the helicopter's CG to the
    container's from the vertical, forward and to the right of the heading
    (rad) and its rates (rad/s), and the container's pitch and roll (rad).
    Actions: longitudinal, lateral, collective stick and pedals, m (the
    pilot's signals, afcs.vehicles.registry CH47); in residual mode offsets
    of up to a quarter of each stick's half travel on the pilot's.

    Failures: ``hook-release``, the front or the rear hook opens and both
    slings on it go slack (the scenario's failure is the front hook's);
    ``sling-break``, one of the four slings parts. Slings pulled past their
    strength also break (the scenario's ``break_slings``). ``info["broken"]``
    gives every sling gone, with the time, s.

    Reward per step: minus the step (s) times the sum of the squared
    ADS-33E-PRF 3.1.14.4 transients (the scenario's verdict), each over its
    Level-1 limit and capped at its Level-3 one over Level 1 (8): the
    largest change of roll, pitch or heading (over 3 deg) and of n_x, n_y
    or n_z at the CG (over 0.05 g), the peak over every integration step of
    the env step, from the trim until the failure and from the instant
    before it after. The episode ends on either body's conditions (the
    helicopter's ground impact, attitude beyond 80 deg, NaN; the load's
    ground impact; ``info["reason"]``); ending early costs the capped
    maximum, 128, for each second left.
    """

    observations = (
        # the helicopter's AttitudeLimit (afcs.sim.conditions, 80 deg) ends the episode beyond
        Channel("phi", -80 * DEG, 80 * DEG, "rad", "roll"),
        Channel("theta", -80 * DEG, 80 * DEG, "rad", "pitch"),
        # a change of heading: about a north trim, JSBSim's 0..2 pi heading jumps
        Channel("psi", -math.pi, math.pi, "rad", "heading from the trim's, wrapped to +-pi"),
        # about three times the largest of the scenario's campaign, 35.8 deg/s = 0.62 rad/s
        # (docs/scenarios/ch47-cable-failure.md), rounded up
        Channel("p", -2.0, 2.0, "rad/s", "roll rate"),
        Channel("q", -2.0, 2.0, "rad/s", "pitch rate"),
        Channel("r", -2.0, 2.0, "rad/s", "yaw rate"),
        # the CH-47 envelope's top speed, 60 m/s (afcs.vehicles.registry)
        Channel("vn", -60.0, 60.0, "m/s", "north velocity"),
        Channel("ve", -60.0, 60.0, "m/s", "east velocity"),
        Channel("vd", -60.0, 60.0, "m/s", "down velocity"),
        # 60 m/s (the envelope's top speed) for a 15 s episode, 900 m, rounded up
        Channel("x", -1000.0, 1000.0, "m", "north of the start"),
        Channel("y", -1000.0, 1000.0, "m", "east of the start"),
        # the envelope's top altitude, 3000 m (afcs.vehicles.registry); the ground at 0
        Channel("h", 0.0, 3000.0, "m", "height of the CG above the ground"),
        # about the trim's 0 and 1 g, the campaign's largest peak change, 3.76 g, rounded up
        Channel("nx", -4.0, 4.0, "g", "longitudinal load factor at the CG"),
        Channel("ny", -4.0, 4.0, "g", "lateral load factor at the CG"),
        Channel("nz", -3.0, 5.0, "g", "normal load factor at the CG (1 in the hover)"),
        # atan2's range: a load flying free may go above the hooks
        Channel("swing_fwd", -math.pi, math.pi, "rad",
                "the load's swing forward of the heading: the line from the helicopter's CG to the "
                "container's from the vertical"),
        Channel("swing_right", -math.pi, math.pi, "rad", "the load's swing to the right of the heading"),
        # above the container's peak pitch rate of the book case, 185 deg/s = 3.2 rad/s (docs/scenarios)
        Channel("swing_fwd_rate", -5.0, 5.0, "rad/s", "rate of swing_fwd"),
        Channel("swing_right_rate", -5.0, 5.0, "rad/s", "rate of swing_right"),
        # JSBSim's ranges (after a front-hook failure the container hangs near -90 deg)
        Channel("load_theta", -math.pi / 2, math.pi / 2, "rad", "the container's pitch"),
        Channel("load_phi", -math.pi, math.pi, "rad", "the container's roll"),
    )
    actions = tuple(Channel(n, *STICKS[n], "m", d) for n, d in (
        ("longitudinal", "longitudinal stick, aft (nose up) positive"),
        ("lateral", "lateral stick, right positive"),
        ("collective", "collective stick, up positive"),
        ("pedal", "pedals, right positive")))
    #: Residual mode: a quarter of each stick's half travel, m (with the pilot's gains, PilotGains,
    #: 0.0325 m of longitudinal stick is its command for about 9 deg of pitch error).
    residual_bounds = tuple(0.25 * 0.5 * (STICKS[c.name][1] - STICKS[c.name][0]) for c in actions)
    failures = (
        FailureMode("hook-release", tuple((h,) for h in _HOOKS), (1.0, 1.0),
                    "the front (hook1) or rear (hook2) hook opens: both slings on it go slack", values=(1.0,)),
        FailureMode("sling-break", tuple((s,) for s in _SLINGS), (1.0, 1.0),
                    "one of the four slings parts", values=(1.0,)),
    )
    failure_time = (2.0, 15.0 - AFTER_FAILURE_S)
    control_hz = 50.0
    episode_s = 15.0
    worst_rate = sum(c ** 2 for c in TERM_CAP.values())

    def __init__(self, residual_to=None, failures=None, no_failure_probability=0.0, render_mode=None,
                 speed_kt=0.0, load_kg=2000.0, suspension=2, altitude_m=300.0, reaction_s=1.0,
                 episode_s=None, failure_time=None):
        checks = (("speed_kt", speed_kt, 0.0, LOW_SPEED_KT), ("load_kg", load_kg, 2000.0, 10000.0),
                  ("altitude_m", altitude_m, 50.0, 3000.0), ("reaction_s", reaction_s, 0.0, 5.0))
        unit = {"speed_kt": "kt", "load_kg": "kg", "altitude_m": "m", "reaction_s": "s"}
        for name, v, lo, hi in checks:
            check_real(name, v, unit[name], lo, hi)
        if suspension not in (2, 3) or isinstance(suspension, bool):
            raise ParameterError(f"suspension {suspension!r}: 2 or 3 points")
        if episode_s is not None:
            self.episode_s = check_real("episode_s", episode_s, "s", 0.0, math.inf, open_low=True)
        if failure_time is not None:
            if isinstance(failure_time, str) or not hasattr(failure_time, "__len__") or len(failure_time) != 2:
                raise ParameterError(f"failure_time {failure_time!r}: a pair of times, s")
            lo, hi = (check_real("failure_time", x, "s") for x in failure_time)
            if not 0.0 <= lo <= hi < self.episode_s:
                raise ParameterError(f"failure_time {failure_time!r} must lie in [0, {self.episode_s:g}) s")
            self.failure_time = (lo, hi)
        elif episode_s is not None:       # from 2 s (at most half the episode) to 5 s before its end
            lo = min(2.0, 0.5 * self.episode_s)
            self.failure_time = (lo, max(lo, self.episode_s - AFTER_FAILURE_S))
        super().__init__(residual_to, failures, no_failure_probability, render_mode)
        self.speed_kt, self.load_kg, self.suspension = float(speed_kt), float(load_kg), int(suspension)
        self.altitude_m, self.reaction_s = float(altitude_m), float(reaction_s)
        self._trim = None

    def _check_declared(self, modes):
        """The pair's failures are no JSBSim channels: a mode opens one hook or parts one sling (any of
        :data:`_HOOKS`, :data:`_SLINGS`), alone, all the way (size and values 1)."""
        for mode in modes:
            for alt in mode.channels:
                if len(alt) != 1 or alt[0] not in _HOOKS + _SLINGS:
                    raise ParameterError(f"failure mode {mode.name!r}: channels {alt!r}: one of "
                                         f"{', '.join(_HOOKS + _SLINGS)}, alone")
            if tuple(mode.size) != (1.0, 1.0) or tuple(mode.values) not in ((), (1.0,)):
                raise ParameterError(f"failure mode {mode.name!r}: a hook opens or a sling parts all the way "
                                     f"(size (1, 1)), not {mode.size!r}")

    # -- the episode's pair ---------------------------------------------------
    def _build(self):
        from ..model.slings import suspension
        from ..scenarios.ch47 import slung_pair, slung_trim, trim_pilot

        slings = suspension(self.suspension)
        speed = self.speed_kt * KT
        if self._trim is None:           # the trim is the environment's, not an episode's
            self._trim = slung_trim(slings, speed, self.altitude_m, self.load_kg)
        tr = self._trim
        pair = slung_pair(tr, slings, RATE_HZ)
        self._pilot = trim_pilot(tr, speed)
        self._events, self._fired = [], False
        self._psi0 = tr.state["psi"]
        return pair, [self._pilot]

    def _initial_action(self, pair):
        return [pair.heli.get(c.name) for c in self.actions]

    def _add_law(self, pair, law):
        pair.add_law(law, "heli")

    def _schedule(self, pair, failure):
        (what,) = failure["channels"]
        t = failure["time"]
        pilot = self._pilot if self.residual_to is not None else None

        def strike(p):
            self._fired = True
            if what in _HOOKS:
                p.release(what)
            else:
                p.cut(what)
            if pilot is not None:        # the scenario's stick-fixed reaction
                pilot.hold_fixed(p.t, p.t + self.reaction_s)
        self._events.append((t, strike))

    def _start(self, pair):
        run = _CoupledRun(pair, self._events)
        return run, pair.heli._divisor(self.control_hz, "control rate"), self._reader(pair)

    def _reader(self, pair):
        """The observations' SI values at the instant the pair rests at, in :attr:`observations`' order."""
        heli = pair.heli.reader(list(_HELI))
        load = pair.load.reader(["vn", "ve", "vd", "theta", "phi"])

        psi0 = self._psi0

        def read():
            hv, lv = heli(), load()
            (ph, _, _, _), (pl, _, _, _) = pair.states()
            psi = hv[2]
            hv[2] = math.atan2(math.sin(psi - psi0), math.cos(psi - psi0))
            c, s = math.cos(psi), math.sin(psi)
            dn, de, dd = (pl[i] - ph[i] for i in range(3))
            vn, ve, vd = (lv[i] - hv[6 + i] for i in range(3))
            fwd, right = dn * c + de * s, -dn * s + de * c
            fwd_v, right_v = vn * c + ve * s, -vn * s + ve * c
            swing = [math.atan2(fwd, dd), math.atan2(right, dd),
                     (fwd_v * dd - fwd * vd) / (fwd * fwd + dd * dd),
                     (right_v * dd - right * vd) / (right * right + dd * dd)]
            return hv + swing + lv[3:5]
        return read

    # -- Gymnasium API --------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        obs, info = super().reset(seed=seed, options=options)
        self._ref = self._prev = info["values"]          # the trim: the reference until the failure
        self._struck = False
        return obs, info

    def _info(self, values, reason, terms):
        info = super()._info(values, reason, terms)
        info["broken"] = dict(self._sim.broken)
        return info

    def _reward(self, values, action):
        if self._fired and not self._struck:
            # the failure struck in this step: from now on the changes count from the instant before
            self._struck, self._ref = True, self._prev
        self._prev = values
        ref = self._ref
        piece = self._run.piece.iloc[1:]        # the instants after the one the action was taken at
        # the record's heading is JSBSim's; the observation's is from the trim's (the wrap takes both)
        att = max(_peak_angle(np.append(piece[f"heli_{a}"].to_numpy() - (self._psi0 if a == "psi" else 0.0),
                                        values[a]) - ref[a]) for a in ("phi", "theta", "psi"))
        acc = max(float(np.abs(np.append(piece[f"heli_{a}"].to_numpy(), values[a]) - ref[a]).max())
                  for a in ("nx", "ny", "nz"))
        out = {}
        for key, x in (("attitude", att / DEG), ("accel", acc)):
            out[key] = -min(TERM_CAP[key], x / LEVEL1[key]) ** 2 / self.control_hz
        return out


def _peak_angle(d):
    """Largest magnitude of angle differences `d` (rad), wrapped to +-pi."""
    return float(np.abs(np.arctan2(np.sin(d), np.cos(d))).max())

__all__ = ["CH47SlungLoadEnv", "LEVEL1", "TERM_CAP"]
