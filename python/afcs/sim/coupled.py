"""Two JSBSim bodies stepped in lock-step and joined by slings (book ch. 6: CH-47 and container).

Each step the sling forces (:func:`afcs.model.slings.sling_function`) are
computed from both bodies' states and written as local-frame external forces:
at the helicopter's hooks and at the load's sling points, equal and opposite.
A sling that is released (its hook) or that breaks (tension above
:data:`~afcs.model.slings.BREAKING_TENSION`, if asked) stays slack from then on.

Each body's termination conditions (:mod:`afcs.sim.conditions`, those of its
:class:`~afcs.sim.Simulation`) are checked on every recorded sample, and those
with an envelope at every step, as in a single run: the helicopter's ground
impact and attitude limit, the load's ground impact. The load has no attitude
limit by default: hanging from one hook after a failure it pitches past 80 deg
and is still carried.

Sketch::

    heli = Simulation("CH47", dt=1/400); heli.set_trim(trim)
    load = Simulation("Container", dt=1/400); load.set("inertia/container-kg", 2000)
    pair = CoupledSimulation(heli, load, suspension(2))
    pair.hang_load()                       # the load in static equilibrium below
    result = pair.run(10.0)                # -> CoupledResult
    piece = pair.run(0.02, last=False)     # or in pieces: the instant reached is the next call's
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
import pandas as pd

from .. import earth
from ..errors import AfcsError
from ..units import FT, LBF
from .simulation import law_reset_measures
from ..model.slings import BREAKING_TENSION, flat_sling_function, sling_function
from .conditions import AttitudeLimit



def _state(fdm, ref, lead=0.0):
    """(position NED from `ref`, Euler, body velocity, body rates) of a JSBSim body, SI.

    With `lead` (s) the state is extrapolated that far ahead with its rates
    and accelerations: the forces of a step are those of its middle, which
    keeps the stiff slings from pumping energy into the bodies. The attitude
    is carried ahead as a rotation of the body by its rates, not as Euler
    angles moved by their rates: those grow as 1/cos(theta), without bound
    for a container hanging nose-down at -90 deg after a front-hook failure.
    """
    lat, lon, h = fdm["position/lat-geod-rad"], fdm["position/long-gc-rad"], fdm["position/h-sl-ft"] * FT
    lat0, lon0, h0 = ref
    r_m, r_n = earth.radii_of_curvature(lat0)
    pos = [(lat - lat0) * (r_m + h0), (lon - lon0) * (r_n + h0) * math.cos(lat0), -(h - h0)]
    eul = [fdm["attitude/phi-rad"], fdm["attitude/theta-rad"], fdm["attitude/psi-rad"]]
    vel = [fdm[f"velocities/{a}-fps"] * FT for a in "uvw"]
    rates = [fdm[f"velocities/{a}-rad_sec"] for a in "pqr"]
    if lead:
        vned = [fdm[f"velocities/v-{a}-fps"] * FT for a in ("north", "east", "down")]
        pos = [x + v * lead for x, v in zip(pos, vned)]
        vel = [v + fdm[f"accelerations/{a}dot-ft_sec2"] * FT * lead for v, a in zip(vel, "uvw")]
        ahead = [w + fdm[f"accelerations/{a}dot-rad_sec2"] * lead for w, a in zip(rates, "pqr")]
        # turned through the mean rate over the lead (body axes): R(t + lead) = R(t) exp([w lead]x)
        turn = [0.5 * (w0 + w1) * lead for w0, w1 in zip(rates, ahead)]
        eul = _euler(_body_to_ned(eul) @ _rotation(turn))
        rates = ahead
    return pos, eul, vel, rates


def _body_to_ned(e):
    """Body-to-NED rotation matrix of Euler angles ``(phi, theta, psi)``, rad (numpy)."""
    cph, sph, cth, sth, cps, sps = (math.cos(e[0]), math.sin(e[0]), math.cos(e[1]), math.sin(e[1]),
                                    math.cos(e[2]), math.sin(e[2]))
    return np.array([[cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps],
                     [cth * sps, sph * sth * sps + cph * cps, cph * sth * sps - sph * cps],
                     [-sth, sph * cth, cph * cth]])


def _rotation(v):
    """Rotation matrix of the rotation vector `v` (axis times angle, rad): Rodrigues' formula."""
    a = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    k = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    if a < 1e-9:
        return np.eye(3) + k + 0.5 * k @ k
    return np.eye(3) + (math.sin(a) / a) * k + ((1.0 - math.cos(a)) / (a * a)) * k @ k


def _euler(m):
    """Euler angles ``[phi, theta, psi]`` (rad) of a body-to-NED rotation matrix.

    Any triple the matrix is rebuilt from is as good (near theta = +-90 deg
    roll and yaw are not apart): theta from atan2, well conditioned there.

    Examples
    --------
    >>> e = [0.3, -1.5707, 2.0]
    >>> bool(np.allclose(_body_to_ned(_euler(_body_to_ned(e))), _body_to_ned(e), atol=1e-12))
    True
    """
    return [math.atan2(m[2, 1], m[2, 2]), math.atan2(-m[2, 0], math.hypot(m[0, 0], m[1, 0])),
            math.atan2(m[1, 0], m[0, 0])]


@dataclass
class CoupledResult:
    """Time histories of a coupled run.

    Attributes
    ----------
    timeseries : pandas.DataFrame
        ``t``, the helicopter's and the load's positions (NED from the
        helicopter's start, m), attitudes (rad), the slings' total force on
        the helicopter (``sling_fn, sling_fe, sling_fd``, NED, N), its body
        rates, load factors at the CG (``heli_nx, heli_ny, heli_nz``, g) and
        airspeed, the load's body rates (``load_p, load_q, load_r``, rad/s),
        every sling's tension (``tension.<name>``, N), whether it is active
        (``active.<name>``) and the distance between its ends
        (``length.<name>``, m; taut beyond its unstretched length).
    reason : str
        ``"completed"`` or why the run stopped.
    broken : dict
        Sling -> time it broke or was released, s.
    """

    timeseries: pd.DataFrame
    reason: str
    broken: dict = field(default_factory=dict)

    @property
    def t_end(self):
        """Time of the last sample, s (NaN when nothing was recorded)."""
        return float(self.timeseries["t"].iloc[-1]) if len(self.timeseries) else math.nan


class CoupledSimulation:
    """A helicopter and its slung load, stepped together.

    Parameters
    ----------
    heli, load : afcs.sim.Simulation
        The two bodies, with their initial conditions set; the same time step.
    slings : sequence of afcs.model.slings.Sling
    break_slings : bool
        Break a sling whose tension exceeds :data:`BREAKING_TENSION`.
    """

    def __init__(self, heli, load, slings, break_slings=True):
        if abs(heli.dt - load.dt) > 1e-12:
            raise AfcsError(f"the two bodies must share a time step ({heli.dt} s and {load.dt} s)")
        self.heli, self.load, self.slings = heli, load, tuple(slings)
        self.dt = heli.dt
        self.fn = sling_function(self.slings)
        self._flat = flat_sling_function(self.fn)        # the same Function, called at every step
        self.active = np.ones(len(self.slings))
        self.break_slings = break_slings
        self.broken = {}
        self.lead = 0.5 * self.dt
        self.t = 0.0
        # pieces of one run (run(..., last=False)): the instant the pair rests at is step `_phase` of
        # the run that began at `_origin` (s), so that the laws, samples and times of a run in pieces
        # are those of the run in one go
        self._origin, self._phase = 0.0, 0
        self._laws = []
        self._started = False
        # Adams-Bashforth 3 for every state of both bodies: JSBSim's default
        # Euler for the rotation lets the stiff sling modes grow
        for fdm in (heli.fdm, load.fdm):
            for part in ("rate/rotational", "rate/translational", "position/rotational", "position/translational"):
                fdm[f"simulation/integrator/{part}"] = 4
        self._ref = None
        hooks = sorted({s.hook for s in self.slings})
        points = sorted({s.point for s in self.slings})
        self._hook_nodes = {h: [heli.node(f"external_reactions/{h}/{c}") for c in ("magnitude", "x", "y", "z")]
                            for h in hooks}
        self._point_nodes = {p: [load.node(f"external_reactions/{p}/{c}") for c in ("magnitude", "x", "y", "z")]
                             for p in points}
        # a load hanging from one hook pitches past any attitude limit and is still carried
        for cond in [c for c in load._conditions if isinstance(c, AttitudeLimit)]:
            load.remove_condition(cond)

    # -- set-up ---------------------------------------------------------------
    def _reference(self):
        if self._ref is None:
            self.heli.initialize()
            f = self.heli.fdm
            self._ref = (f["position/lat-geod-rad"], f["position/long-gc-rad"], f["position/h-sl-ft"] * FT)
        return self._ref

    def hang_load(self):
        """Place the load in static equilibrium below the hovering helicopter.

        Solves the load's position and its roll and pitch (heading as the
        helicopter's) so that the sling forces balance its weight and hold
        it without a rolling or pitching moment, and writes them as its
        initial conditions (at rest).
        """
        ref = self._reference()
        ph, eh, vh, wh = _state(self.heli.fdm, ref)
        mass = self.load.mass_properties()["mass"]
        # the gravity JSBSim applies there (normal gravity to about 1e-5 m/s^2)
        weight = mass * earth.normal_gravity(ref[0], ref[2] - ph[2])
        z = ca.SX.sym("z", 5)          # north, east, down, phi, theta of the load
        pl = z[0:3]
        el = ca.vertcat(z[3], z[4], eh[2])
        t, fh, _ = self.fn(ph, eh, [0, 0, 0], [0, 0, 0], pl, el, [0, 0, 0], [0, 0, 0], self.active)
        f_load = -ca.sum2(fh) + ca.vertcat(0, 0, weight)
        from ..model.slings import LOAD_POINTS, _dcm
        rl = _dcm(el)
        m = ca.SX.zeros(3, 1)
        for k, s in enumerate(self.slings):
            arm = ca.mtimes(rl, ca.DM(LOAD_POINTS[s.point]))
            m = m + ca.cross(arm, -fh[:, k])
        g = ca.vertcat(f_load, m[0], m[1])
        hang = sum(s.length for s in self.slings) / len(self.slings)
        z0 = [ph[0], ph[1], ph[2] + 1.3 + 0.9 * hang + 1.3, 0.0, 0.0]
        gfun = ca.Function("g", [z], [g])
        solver = ca.rootfinder("hang", "newton", gfun, {"abstol": 1e-9, "max_iter": 100, "error_on_fail": False})
        sol = np.array(solver(z0), dtype=float).reshape(-1)
        res = np.abs(np.array(gfun(sol), dtype=float)).max()
        if not np.isfinite(res) or res > 1e-6 * weight:
            raise AfcsError(f"no static hang of the load below the helicopter (residual {res:.3g} N)")
        self._place_load(sol[0:3], (sol[3], sol[4], eh[2]), (0.0, 0.0, 0.0))
        return sol

    def start_at(self, trim):
        """Start both bodies at a trim with the load (:class:`afcs.model.slings.SlungLoad`)."""
        if not trim.coupled:
            raise AfcsError("the trim has no slung load: trim with coupling=SlungLoad(...)")
        self.heli.set_trim(trim)
        for name, value in trim.coupled["load_params"].items():
            self.load.set(name, value)
        self._place_load(trim.coupled["load_offset_ned"], trim.coupled["load_euler"],
                         trim.coupled["load_body_velocity"])

    def _place_load(self, offset, euler, body_velocity):
        """Load CG at `offset` (NED from the helicopter's CG, m) with `euler` and `body_velocity`."""
        ref = self._reference()
        lat0, lon0, h0 = ref
        r_m, r_n = earth.radii_of_curvature(lat0)
        lat = lat0 + offset[0] / (r_m + h0)
        lon = lon0 + offset[1] / ((r_n + h0) * math.cos(lat0))
        terrain = self.heli.fdm["position/terrain-elevation-asl-ft"] * FT
        self.load.set_initial(lat=lat, lon=lon, h=h0 - offset[2] - terrain, terrain=terrain,
                              phi=euler[0], theta=euler[1], psi=euler[2],
                              u=body_velocity[0], v=body_velocity[1], w=body_velocity[2])
        # JSBSim's initial-condition conversions leave a fraction of a millimetre,
        # which a stiff sling feels: correct the IC until the load is where it must be
        self.load.initialize()
        f = self.load.fdm
        for _ in range(3):
            pos = _state(f, ref)[0]
            f["ic/lat-geod-rad"] = f["ic/lat-geod-rad"] - (pos[0] - offset[0]) / (r_m + h0)
            f["ic/long-gc-rad"] = f["ic/long-gc-rad"] - (pos[1] - offset[1]) / ((r_n + h0) * math.cos(lat0))
            f["ic/h-agl-ft"] = f["ic/h-agl-ft"] + (pos[2] - offset[2]) / FT
            f.set_trim_status(True)
            f.run_ic()
            f.set_trim_status(False)

    # -- running --------------------------------------------------------------
    def _apply(self):
        ref = self._reference()
        hs = _state(self.heli.fdm, ref, self.lead)
        ls = _state(self.load.fdm, ref, self.lead)
        n = len(self.slings)
        out = self._flat(np.array([*hs[0], *hs[1], *hs[2], *hs[3], *ls[0], *ls[1], *ls[2], *ls[3], *self.active]))
        out = out.full().ravel()
        t = out[:n]
        f = out[n:4 * n].reshape(n, 3).T
        self.last_force = f.sum(axis=1)
        self.last_length = out[4 * n:]
        if self.break_slings:
            for k, s in enumerate(self.slings):
                if self.active[k] and t[k] > BREAKING_TENSION:
                    self.active[k] = 0.0
                    self.broken[s.name] = self.t
        per_hook = {h: np.zeros(3) for h in self._hook_nodes}
        per_point = {p: np.zeros(3) for p in self._point_nodes}
        for k, s in enumerate(self.slings):
            per_hook[s.hook] += f[:, k]
            per_point[s.point] -= f[:, k]
        for table, nodes in ((per_hook, self._hook_nodes), (per_point, self._point_nodes)):
            for name, vec in table.items():
                mag = float(np.linalg.norm(vec))
                d = vec / mag if mag > 0 else np.array([0.0, 0.0, 1.0])
                n = nodes[name]
                n[0].set_double_value(mag / LBF)
                for j in range(3):
                    n[j + 1].set_double_value(float(d[j]))
        return t

    def add_law(self, law, body="heli"):
        """A law run at its rate in the lock-step loop, on ``"heli"`` (the default) or ``"load"``."""
        sim = {"heli": self.heli, "load": self.load}[body]
        div = sim._law_divisor(law)
        meas = [sim._bind(n) for n in law.measures]
        cmds = [sim._bind(n) for n in law.commands]
        once = [sim._bind(n) for n in law_reset_measures(law)]
        self._laws.append((law, div, meas, cmds, once))
        return law

    def release(self, hook):
        """Open a hook: every sling on it goes slack (e.g. ``"hook1"``, the front hook)."""
        found = False
        for k, s in enumerate(self.slings):
            if s.hook == hook:
                self.active[k] = 0.0
                self.broken.setdefault(s.name, self.t)
                found = True
        if not found:
            raise AfcsError(f"no sling hangs on {hook!r}")

    def cut(self, sling):
        """A sling fails (e.g. ``"front-left"``): it goes slack from now on, the others on its hook hold."""
        for k, s in enumerate(self.slings):
            if s.name == sling:
                self.active[k] = 0.0
                self.broken.setdefault(s.name, self.t)
                return
        raise AfcsError(f"no sling {sling!r}; slings: {', '.join(s.name for s in self.slings)}")

    def run(self, duration, record_hz=50.0, events=(), signals=(), dense_from=None, last=True):
        """Step both bodies for `duration` s; `events` are ``(t, callable(pair))``.

        The run takes the instants from the one the pair rests at to the one
        `duration` later, both ends included (events, law steps, a sample at
        each recorded instant). With ``last=False`` it leaves the last one to
        the next call: the pair rests there, its events, law steps and sample
        still to come, and a caller may read the state and change a law's
        inputs (a learning environment sets its action so). Pieces run so,
        then a call with ``last=True`` (``duration=0`` takes the last instant
        alone), give the run in one go bit for bit: the laws and samples keep
        their phase, the times their origin.

        Parameters
        ----------
        duration : float
            s.
        record_hz : float
            Rate of the recorded samples, Hz.
        events : sequence of (float, callable)
            ``(t, f(pair))``, `t` in s.
        signals : sequence of str
            Helicopter signals (its vehicle's, in SI) recorded as further
            columns, e.g. ``("longitudinal", "afcs.dash")``.
        dense_from : float, optional
            From this time on (s) every integration step is recorded: a sling
            snatching taut loads the helicopter for a few hundredths of a
            second, shorter than the interval of a 50 Hz record, and its peak
            tension and load factor fall between the samples.
        last : bool
            Take the instant reached (True, the default: the run ends there;
            a further call starts its own run at that instant, taking it
            again), or leave it to the next call (False: a piece of a run).
            An event is taken by the call that takes its instant: pass it to
            that call.

        Returns
        -------
        CoupledResult
            The samples of this call; :attr:`t` is the instant the pair rests
            at (where a condition stopped it, if one did).
        """
        self.heli.initialize()
        self.load.initialize()
        ref = self._reference()
        every = max(1, int(round(1.0 / (record_hz * self.dt))))
        n = int(round(duration / self.dt))
        pending = sorted(events, key=lambda e: e[0])
        bound = [self.heli._bind(name) for name in signals]
        rows, reason = [], "completed"
        if self._phase == 0:
            self._origin = self.t
        t0, k0 = self._origin, self._phase
        if not self._started:
            from .simulation import Simulation

            for observe in list(Simulation.observers):
                coupled = getattr(observe, "coupled", None)
                if coupled is not None:
                    coupled(self)
            self._started = True
            for law, _, meas, _, once in self._laws:
                law.reset(self.t, {b.name: b.read() for b in (*once, *meas)})
        checks = self._checks()
        watch = [w for _, ws, _ in checks for w in ws]
        f = self.heli.fdm
        try:
            for k in range(k0, k0 + n + 1):
                t = self.t = t0 + k * self.dt
                if k == k0 + n and not last:
                    break
                while pending and pending[0][0] <= t + 0.5 * self.dt:
                    pending.pop(0)[1](self)
                for law, div, meas, cmds, _ in self._laws:
                    if k % div == 0:
                        out = law.step(t, {b.name: b.read() for b in meas})
                        for b in cmds:
                            b.write(out[b.name])
                tension = self._apply()
                sample = k % every == 0 or (dense_from is not None and t >= dense_from - 0.5 * self.dt)
                # conditions on every sample, and between samples when a watched signal leaves its envelope
                stop = self._check(checks, t) if sample or (
                    watch and not all(lo < g() * sc + o < hi for g, sc, o, lo, hi in watch)) else None
                if sample or stop:        # the instant a condition fired ends the record
                    hp, he, _, _ = _state(self.heli.fdm, ref)
                    lp, le, _, lw = _state(self.load.fdm, ref)
                    extra = [f[f"velocities/{a}-rad_sec"] for a in "pqr"] + \
                        [f["accelerations/Nx"], f["accelerations/Ny"], f["accelerations/Nz"],
                         f["velocities/vt-fps"] * FT]
                    rows.append([t, *hp, *he, *lp, *le, *self.last_force, *extra, *lw, *tension, *self.active,
                                 *self.last_length, *(b.read() for b in bound)])
                if stop:
                    reason = stop
                    break
                if k == k0 + n:
                    break
                self.heli.fdm.run()
                self.load.fdm.run()
        except BaseException as exc:
            # nothing computed is lost: the samples so far travel with the exception
            with contextlib.suppress(AttributeError, TypeError):
                exc.partial_result = CoupledResult(self._frame(rows, signals),
                                                   f"error: {type(exc).__name__}: {exc}", dict(self.broken))
            raise
        # a piece's end is where the next call starts; a finished run's, or a stopped one's, starts anew
        self._phase = k0 + n if reason == "completed" and not last else 0
        return CoupledResult(self._frame(rows, signals), reason, dict(self.broken))

    def check(self):
        """The first condition of either body that fires at the instant the pair rests at, as
        ``"body: reason"``, or None.

        For a caller running pieces (``run(..., last=False)``) that must know
        at once whether the instant reached ends the run: the sample there
        is the next call's.
        """
        return self._check(self._checks(), self.t)

    def states(self):
        """Both bodies' states at the instant the pair rests at, ``(helicopter, load)``.

        Returns
        -------
        tuple
            For each body: position (NED from the helicopter's start, m),
            Euler angles (rad), body velocity (m/s), body rates (rad/s).
        """
        ref = self._reference()
        return _state(self.heli.fdm, ref), _state(self.load.fdm, ref)

    def _frame(self, rows, signals):
        """The recorded rows as the time-history table of :class:`CoupledResult`."""
        cols = ["t", "heli_n", "heli_e", "heli_d", "heli_phi", "heli_theta", "heli_psi",
                "load_n", "load_e", "load_d", "load_phi", "load_theta", "load_psi",
                "sling_fn", "sling_fe", "sling_fd", "heli_p", "heli_q", "heli_r", "heli_nx", "heli_ny",
                "heli_nz", "heli_vt", "load_p", "load_q", "load_r"]
        cols += [f"tension.{s.name}" for s in self.slings] + [f"active.{s.name}" for s in self.slings]
        cols += [f"length.{s.name}" for s in self.slings]
        cols += list(signals)
        return pd.DataFrame(rows, columns=cols)

    def _checks(self):
        """Per body: (label, watched (getter, scale, offset, low, high) as Simulation watches them,
        [(condition, bound signals)])."""
        out = []
        for label, sim in (("helicopter", self.heli), ("load", self.load)):
            conds = [(c, [sim._bind(n) for n in c.signals]) for c in sim._conditions]
            out.append((label, [(b.get, b.scale, b.offset, lo, hi) for b, lo, hi in sim._watch(sim._conditions)[0]],
                        conds))
        return out

    @staticmethod
    def _check(checks, t):
        """The first condition of either body that fires at `t`, as ``"body: reason"``, or None."""
        for label, _, conds in checks:
            for cond, binds in conds:
                msg = cond.check(t, {b.name: b.read() for b in binds})
                if msg:
                    return f"{label}: {msg}"
        return None


__all__ = ["CoupledResult", "CoupledSimulation"]
