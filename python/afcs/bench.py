"""Speed benchmark: raw JSBSim against the same model closed-loop in a Simulation.

Run with ``afcs bench``. Both runs step the Qball-X4 at 400 Hz from a trimmed
hover; the closed-loop run adds the baseline cascaded PID at 200 Hz and the
recorder at its default rate, as a scenario would. Steps per second are of
CPU time.
"""

from __future__ import annotations

import contextlib
import math
import time
from dataclasses import asdict, dataclass

from .laws import CascadedPID, Waypoints
from .scenarios.qballx4 import hover_simulation


@dataclass(frozen=True)
class BenchResult:
    """Steps per second of the runs and their ratios.

    ``streamed_steps_per_s`` is the closed-loop run again with a FlightGear
    stream at 60 Hz to a port nobody listens on; ``stream_ratio`` is its
    speed over the closed-loop run's (1: the stream costs nothing).
    ``no_law_steps_per_s`` is the Simulation with no law (the recorder and
    the conditions alone) and ``no_law_ratio`` its speed over raw JSBSim:
    the ceiling of the loop for a law that costs nothing. ``loop`` says how
    the closed loop ran: ``"compiled"`` (JSBSim and the law in compiled
    segments between samples, :mod:`afcs.sim.native`) or why the interpreter
    ran it; ``interpreted_ratio`` is the same closed loop in the interpreter
    (``Simulation.native_loop = False``) over raw JSBSim. The streamed run
    has two laws (the stream is one) and runs in the interpreter.
    """

    raw_steps_per_s: float
    closed_loop_steps_per_s: float
    ratio: float
    steps: int
    streamed_steps_per_s: float = float("nan")
    stream_ratio: float = float("nan")
    no_law_steps_per_s: float = float("nan")
    no_law_ratio: float = float("nan")
    loop: str = ""
    interpreted_steps_per_s: float = float("nan")
    interpreted_ratio: float = float("nan")

    def to_dict(self):
        """JSON-ready dict."""
        return asdict(self)


def bench(duration=30.0, repeat=5):
    """Measure raw and closed-loop steps/s (best of `repeat` runs of `duration` s each, CPU time).

    The runs of each kind take turns, and each kind's fastest is kept: on a shared machine
    one JSBSim step's cost moves by a third from one second to the next. CPU time (the
    process's own), so that time given to other processes is not counted.

    Returns
    -------
    BenchResult
    """
    import socket

    from .stream import FlightGearStream

    steps = int(round(duration * 400.0))
    raw, closed, streamed, no_law, interpreted = 0.0, 0.0, 0.0, 0.0, 0.0
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    dead_port = probe.getsockname()[1]
    probe.close()                         # nobody listens there
    for _ in range(repeat):
        sim, geo = hover_simulation()
        sim.initialize()
        run = sim.fdm.run
        t0 = time.process_time()
        for _ in range(steps):
            run()
        raw = max(raw, steps / (time.process_time() - t0))

        sim, geo = hover_simulation()
        t0 = time.process_time()
        sim.run(duration)
        no_law = max(no_law, steps / (time.process_time() - t0))

        ref = Waypoints([0.0, duration], [(0.0, 0.0, -1.0), (1.0, 1.0, -1.0)])
        for compiled in (True, False):
            sim, geo = hover_simulation()
            sim.native_loop = compiled
            sim.add_law(CascadedPID(geo, ref))
            run = sim.start()
            t0 = time.process_time()
            run.advance(steps, final=True)
            run.finish()
            speed = steps / (time.process_time() - t0)
            if compiled:
                closed, loop = max(closed, speed), run.loop_reason or "compiled"
            else:
                interpreted = max(interpreted, speed)

        sim, geo = hover_simulation()
        sim.add_law(CascadedPID(geo, ref))
        stream = FlightGearStream("127.0.0.1", dead_port, rate_hz=60.0).attach(sim)
        t0 = time.process_time()
        sim.run(duration)
        streamed = max(streamed, steps / (time.process_time() - t0))
        stream.close()
    return BenchResult(raw, closed, closed / raw, steps, streamed, streamed / closed, no_law, no_law / raw, loop,
                       interpreted, interpreted / raw)


@dataclass(frozen=True)
class TrimBenchResult:
    """Trim speed and outcome over a grid of conditions, with JSBSim's FGTrim where it can work.

    Attributes
    ----------
    rows : list of dict
        Per condition: ``vehicle``, ``condition``, ``outcome`` (``"trim"`` or
        ``"TrimError"``) and ``median_ms``, ``max_ms`` of our trim (the
        compiled model, CasADi); ``fgtrim``: FGTrim on the same XML
        (``"trim"`` or ``"failed"``; None where it was not tried) with
        ``fgtrim_why``, why it cannot drive that model; and for the
        B747RECOVER, ``anchor``: FGTrim on JSBSim's own bundled B747 at the
        same airspeed, altitude, flaps and bank (``anchor_outcome``,
        ``anchor_ms``): another airframe of the same class, so its speed and
        success compare, not its values.
    """

    rows: list

    def summary(self):
        rows = self.rows
        ok = [r for r in rows if r["outcome"] == "trim"]
        fg = [r for r in rows if r.get("fgtrim") is not None]
        anchors = [r for r in rows if r.get("anchor")]
        return {"conditions": len(rows), "trimmed": len(ok), "trim_error": len(rows) - len(ok),
                "median_ms_max": max(r["median_ms"] for r in rows),
                "fgtrim_conditions": len(fg), "fgtrim_success": sum(r["fgtrim"] == "trim" for r in fg),
                "anchor_conditions": len(anchors),
                "anchor_success": sum(r["anchor_outcome"] == "trim" for r in anchors),
                "ours_on_anchor_conditions": sum(r["outcome"] == "trim" for r in anchors)}

    def to_dict(self):
        return {"summary": self.summary(), "rows": self.rows}


#: Why FGTrim cannot trim our models: its throttle axis drives JSBSim <engine>s, which they do not have.
FGTRIM_CANNOT = {
    "Aerosonde": "its thrust is a function of fcs/throttle-cmd-norm, not a JSBSim engine: FGTrim's throttle "
                 "axis moves nothing",
    "QballX4": "a hover on four rotors modelled as forces: FGTrim has no axis for it",
    "B747RECOVER": "its thrust is a systems-file engine model, not JSBSim engines, and its stabiliser does not "
                   "read FGTrim's pitch-trim property",
}


@contextlib.contextmanager
def _quiet_stdout():
    """Silence the C++ side's prints (FGTrim's iteration report), which would break --json's output."""
    import os
    import sys

    import ctypes
    import io

    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        # under a capture (pytest's) JSBSim's stream reaches Python's sys.stdout instead of the descriptor
        with contextlib.redirect_stdout(io.StringIO()):
            yield
    finally:
        libc.fflush(None)           # what C++ wrote is in C's buffer still: out to /dev/null with it
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def _fgtrim(model, cond, root=None, flaps_norm=None):
    """JSBSim's own trim (FGTrim) of `model` at `cond` (SI airspeed and altitude, flight path, bank); (outcome, ms).

    `root` is a JSBSim root (default ours; ``jsbsim.get_default_root_dir()`` for the aircraft JSBSim
    ships); `flaps_norm` sets ``fcs/flap-cmd-norm`` and the engines running (a bundled aircraft).
    The full trim, or the level turn at a bank.
    """
    from .sim import simulation  # noqa: F401  (sets JSBSIM_DEBUG before an FGFDMExec is made)
    import jsbsim

    from .root import jsbsim_root
    from .units import FT

    with _quiet_stdout():
        fdm = jsbsim.FGFDMExec(str(root or jsbsim_root()))
        fdm.set_debug_level(0)
        fdm.load_model(model)
        fdm["ic/h-sl-ft"] = cond["altitude"] / FT
        fdm["ic/vt-fps"] = cond["airspeed"] / FT
        fdm["ic/gamma-rad"] = cond.get("gamma", 0.0)
        fdm["ic/phi-rad"] = cond.get("bank", 0.0)
        if flaps_norm is not None:
            fdm["fcs/flap-cmd-norm"] = flaps_norm
        fdm.run_ic()
        if flaps_norm is not None:
            fdm["propulsion/set-running"] = -1
        t0 = time.perf_counter()
        try:
            fdm["simulation/do_simple_trim"] = 5 if cond.get("bank") else 1
            outcome = "trim"
        except Exception:     # jsbsim.TrimFailureError and friends
            outcome = "failed"
        ms = (time.perf_counter() - t0) * 1000.0
    return outcome, ms


def bench_trim(repeat=20):
    """Median time of `repeat` trims over a grid, with JSBSim's FGTrim beside it.

    Returns
    -------
    TrimBenchResult
    """
    import math
    import statistics

    import jsbsim

    from .model import TrimError, load, trim
    from .model.trim import true_airspeed

    grid = []
    for v in (14.0, 18.0, 25.0, 32.0):
        for h in (100.0, 1500.0, 3000.0):
            for extra in ({}, {"gamma": math.radians(3.0)}, {"bank": math.radians(30.0)}):
                grid.append(("Aerosonde", dict(airspeed=v, altitude=h, **extra)))
    for h in (1.0, 10.0):
        for fail in ({}, {"failures/rotor[4]/effectiveness": 0.75}, {"failures/rotors/effectiveness": 0.8},
                     {"failures/rotor[1]/effectiveness": 0.5}):
            grid.append(("QballX4", dict(hover=True, altitude=h, params=fail)))
    for kcas, alt_ft, flap in ((150.0, 2000.0, 30.0), (250.0, 10000.0, 0.0), (300.0, 25000.0, 0.0)):
        h = alt_ft * 0.3048
        for extra in ({}, {"bank": math.radians(25.0)}):
            grid.append(("B747RECOVER", dict(airspeed=true_airspeed(h, kcas=kcas), altitude=h,
                                             params={"fcs/flap-cmd-deg": math.radians(flap)}, **extra)))
    models = {name: load(name) for name in ("Aerosonde", "QballX4", "B747RECOVER")}
    rows = []
    for name, cond in grid:
        times, outcome, reason = [], "trim", ""
        for _ in range(repeat):
            t0 = time.perf_counter()
            try:
                trim(models[name], **cond)
            except TrimError as exc:
                outcome, reason = "TrimError", exc.reason
            times.append((time.perf_counter() - t0) * 1000.0)
        row = {"vehicle": name, "condition": {k: v for k, v in cond.items()}, "outcome": outcome,
               "median_ms": statistics.median(times), "max_ms": max(times), "reason": reason}
        if name == "Aerosonde" and "bank" not in cond:
            # tried, to show it: it fails for the reason FGTRIM_CANNOT gives
            row["fgtrim"], row["fgtrim_ms"] = _fgtrim("Aerosonde", cond)
        else:
            row["fgtrim"] = None
        row["fgtrim_why"] = FGTRIM_CANNOT[name]
        if name == "B747RECOVER":
            row["anchor"] = "B747"          # JSBSim's bundled B747, its flaps 0..1 over 30 deg
            row["anchor_outcome"], row["anchor_ms"] = _fgtrim(
                "B747", cond, jsbsim.get_default_root_dir(), math.degrees(cond["params"]["fcs/flap-cmd-deg"]) / 30.0)
        rows.append(row)
    return TrimBenchResult(rows)


@dataclass(frozen=True)
class FTCBenchResult:
    """Cost of the RECOVER fault-tolerant laws and speed of their runs.

    Attributes
    ----------
    rows : list of dict
        Per law: ``law``, ``scenario``, ``simulated_s``, ``wall_s``,
        ``real_time_factor`` (simulated over wall seconds), and the law's own
        step: ``step_median_us``, ``step_p95_us``, ``step_max_us``, ``steps``.
    """

    rows: list

    def to_dict(self):
        return {"rows": self.rows}


@contextlib.contextmanager
def _timing(owner, name, record, clock=time.perf_counter, mark=None):
    """Within the block, ``owner.name`` (a method) timed at each call: ``record(self, seconds)`` after it
    returns; `mark` (:func:`afcs.laws.base.vector_step_of`'s decorator) keeps a vector step the step a
    Simulation calls. The method is put back on leaving, however the block ends."""
    inner = getattr(owner, name)

    def timed(self, *args):
        t0 = clock()
        out = inner(self, *args)
        record(self, clock() - t0)
        return out

    setattr(owner, name, mark(timed) if mark is not None else timed)
    try:
        yield
    finally:
        setattr(owner, name, inner)


def bench_ftc(scenario="recover-rudder-runaway", duration=200.0, laws=("baseline", "andi", "indi")):
    """Run a RECOVER scenario with each law, timing every law step and the whole run.

    The fault-tolerant law's step (flight-path reconstruction, identification,
    inversion and allocation) is timed inside the run, one
    ``time.perf_counter`` pair a step.

    Returns
    -------
    FTCBenchResult
    """
    import statistics

    from .laws import ndi, transport
    from .scenarios import get_scenario

    rows = []
    for law in laws:
        times = []
        cls = transport.Autopilot if law == "baseline" else ndi._FlightPathFTC
        with _timing(cls, "step", lambda self, dt: times.append(dt)):
            t0 = time.perf_counter()
            res = get_scenario(scenario).run(control=law, duration=duration)
            wall = time.perf_counter() - t0
        us = sorted(x * 1e6 for x in times)
        rows.append({"law": law, "scenario": scenario, "simulated_s": res.sim.t_end, "wall_s": wall,
                     "real_time_factor": res.sim.t_end / wall, "steps": len(us),
                     "step_median_us": statistics.median(us), "step_p95_us": us[int(0.95 * (len(us) - 1))],
                     "step_max_us": us[-1]})
    return FTCBenchResult(rows)


@dataclass(frozen=True)
class NavBenchResult:
    """Speed of the navigation chain (afcs.nav): steps per second at each IMU rate.

    Attributes
    ----------
    rows : list of dict
        Per IMU rate: ``imu_hz``, ``steps``, ``mechanisation_steps_per_s``
        (the strapdown alone), ``chain_steps_per_s`` (IMU model, INS and EKF
        with its covariance at 10 Hz and 1 Hz fixes), ``chain_us_per_step``,
        and ``real_time_factor`` (simulated over wall seconds of the chain).
    in_loop : list of dict
        The chain in a closed-loop run (the B747RECOVER's profile on its autopilot, JSBSim at 120 Hz,
        the Navigator logging at 10 Hz), per IMU rate: ``imu_hz``, ``simulated_s``, CPU seconds of the
        flight (its steps and its result, after the trim and the model's loading) without and with the
        Navigator (``cpu_without_s``, ``cpu_with_s``), ``share``, the Navigator's added CPU time over the
        flight's without it (the median over ``chunks`` paired chunks, ``share_p10`` and ``share_p90``
        their spread: :func:`_paired_flights`), ``loop`` how the flight with it ran (``"compiled"``: in
        compiled segments, :mod:`afcs.sim.native`, as the one without; else why not); from one
        more run in the interpreter, the Navigator's ``steps``, their wall time ``navigator_wall_s`` and the median wall
        microseconds of its steps by kind: ``plain_step_us`` (a step that queues its interval),
        ``log_step_us`` (one that runs the queued intervals and the 10 Hz diagnostics) and ``fix_step_us``
        (one that also takes a GNSS fix and its update); ``flown_share`` (``flown_share_p10``,
        ``flown_share_p90``): the same flight's added CPU time when the autopilot flies on the solution
        (:class:`afcs.nav.onboard.OnNavigation`, reading it at every one of its 40 Hz steps) against
        flying on the truth.
    flown_ftc : dict or None
        A fault-tolerant law flying on the solution (:func:`_flown_ftc`): ``scenario``, ``control``,
        ``simulated_s``, ``steps``, the run's CPU seconds ``cpu_s`` (its trims included), the wrapper's
        steps' ``wrapper_cpu_s`` and the law's own ``law_cpu_s`` in them, the chain's ``navigation_cpu_s``
        (the one less the other) and ``share``, that over the rest of the run.
    """

    rows: list
    in_loop: list = ()
    flown_ftc: dict = None

    def to_dict(self):
        return {"rows": self.rows, "in_loop": list(self.in_loop), "flown_ftc": self.flown_ftc}


def _navigator_steps(imu_hz, seconds):
    """Median wall microseconds of the Navigator's steps in the closed loop, by what they do: the plain IMU
    interval, one that also logs its diagnostics, and one that also takes a fix (and logs)."""
    import statistics

    from .laws.base import vector_step_of
    from .nav.onboard import Navigator, NavSettings
    from .scenarios.ins import fly_profile

    from .sim.simulation import Simulation

    times = []
    # timed on the step the Simulation calls (the vector step), marked as standing for the same step; the
    # step's count (1: the reset's instant) and the navigator's fix and log periods say its kind; in the
    # interpreted loop (a compiled segment calls no Python step)
    with _timing(Navigator, "step_vector", lambda nav, dt: times.append((nav._k, nav._every, nav._log_every, dt)),
                 mark=vector_step_of(Navigator.step)):
        Simulation.native_loop = False
        try:
            fly_profile(NavSettings(imu_hz=imu_hz), seconds)
        finally:
            Simulation.native_loop = True
    kinds = {"plain": [], "log": [], "fix": []}
    for k, every, log_every, dt in times[1:]:
        kind = "fix" if every and (k - 1) % every == 0 else "log" if (k - 1) % log_every == 0 else "plain"
        kinds[kind].append(dt * 1e6)
    return {f"{kind}_step_us": statistics.median(v) if v else math.nan for kind, v in kinds.items()} | \
        {"steps": len(times), "navigator_wall_s": sum(t[3] for t in times)}


def _flown_ftc(seconds, scenario="recover-aileron-stuck", control="indi"):
    """The chain's CPU share of a run of a fault-tolerant law flying on it (``-p nav=ins``), timed inside
    the run: :class:`afcs.nav.onboard.OnNavigation`'s steps less the law's own, over the rest of the run.

    Paired whole runs cannot give it: two runs of the same 15 s command differ by more than the chain
    costs. It is neither a floor nor a ceiling: left out are what the chain's data in the caches costs
    the law and JSBSim, and the sensors' reading of the navigator's truth inputs; counted in are the
    law's dict of measurements and the picking of its outputs, which a run on the truth does too (in the
    Simulation), and the timing's own overhead.
    """
    from .laws import ndi
    from .laws.base import vector_step_of
    from .nav.onboard import OnNavigation
    from .scenarios import get_scenario

    spent = {"wrapper": 0.0, "law": 0.0, "steps": 0}

    def add(key):
        def record(_, dt):
            spent[key] += dt
            spent["steps"] += key == "wrapper"
        return record

    clock, mark = time.process_time, vector_step_of(OnNavigation.step, per_instance=True)
    with _timing(OnNavigation, "step_vector", add("wrapper"), clock, mark), \
            _timing(ndi._FlightPathFTC, "step", add("law"), clock):
        t0 = clock()
        res = get_scenario(scenario).run(control=control, nav="ins", duration=seconds)
        cpu = clock() - t0
    nav = spent["wrapper"] - spent["law"]
    return {"scenario": scenario, "control": control, "simulated_s": res.sim.t_end, "steps": spent["steps"],
            "cpu_s": cpu, "wrapper_cpu_s": spent["wrapper"], "law_cpu_s": spent["law"], "navigation_cpu_s": nav,
            "share": nav / (cpu - nav)}


def _paired_flights(build, nav, seconds, record_hz, chunk_s=2.0):
    """The same flight without and with a Navigator, two Simulations in one process advanced in turns a
    chunk of `chunk_s` simulated seconds at a time (which goes first alternating), CPU time per chunk.

    A shared machine's speed moves by a third within a minute, slowly against a chunk's few
    milliseconds: the ratio of two neighbouring chunks of the same flight is free of it where the runs'
    totals are not. The Navigator's share is the median of the chunks' ratios less one; the runs' totals
    (their chunks and their results) are reported beside it. The trim and the model's loading before a
    flight are left out: they would dilute the share.
    """
    import statistics

    sims = [build(None), build(nav)]
    runs = [sim.start(record_hz=record_hz) for sim in sims]
    n, left = int(round(chunk_s / sims[0].dt)), int(round(seconds / sims[0].dt))
    total, ratios = [0.0, 0.0], []
    c = 0
    while left > 0:
        spent = [0.0, 0.0]
        for i in ((0, 1) if c % 2 == 0 else (1, 0)):
            t = time.process_time()
            runs[i].advance(min(n, left))
            spent[i] = time.process_time() - t
        left -= n
        c += 1
        total = [a + b for a, b in zip(total, spent)]
        if spent[0] > 0.0:
            ratios.append(spent[1] / spent[0])
    for i, run in enumerate(runs):
        t = time.process_time()
        run.finish()
        total[i] += time.process_time() - t
    loop = runs[1].loop_reason or "compiled"
    if not ratios:              # no chunk took measurable time
        return {"cpu_without_s": total[0], "cpu_with_s": total[1], "share": math.nan, "share_p10": math.nan,
                "share_p90": math.nan, "chunks": 0, "loop": loop}
    r = sorted(ratios)
    return {"cpu_without_s": total[0], "cpu_with_s": total[1], "share": statistics.median(r) - 1.0,
            "share_p10": r[int(0.1 * (len(r) - 1))] - 1.0, "share_p90": r[int(math.ceil(0.9 * (len(r) - 1)))] - 1.0,
            "chunks": len(r), "loop": loop}


def bench_nav(rates=(100.0, 200.0, 400.0), duration=60.0, loop_rates=(40.0, 120.0)):
    """Time the strapdown alone and the whole loosely coupled chain on an exact steady flight, and the
    chain's share of a closed-loop run.

    Parameters
    ----------
    rates : sequence of float
        IMU rates, Hz.
    loop_rates : sequence of float
        IMU rates of the closed-loop measurement, Hz (divisors of JSBSim's 120 Hz).
    duration : float
        Simulated seconds at each rate; the closed-loop flights fly at most 120 s of it, the fault-tolerant
        run on the INS (:func:`_flown_ftc`) 60-900 s of it.
    """
    import math

    from .nav.ekf import LooseEKF
    from .nav.gnss import GnssReceiver
    from .nav.imu import Imu
    from .nav.strapdown import Strapdown
    from .nav.truth import steady_parallel

    rows = []
    truth = steady_parallel(math.radians(52.3), math.radians(4.8), 900.0, 100.0)
    t0s, w_b, f_b = truth(0.0)
    # the compiled code loaded from numba's cache (compiled on a machine's first run): once a process
    warm_imu, warm = Imu("tactical", rates[0], seed=0), LooseEKF(t0s.copy(), "tactical")
    for _ in range(int(rates[0])):
        warm.predict(*warm_imu.sample(w_b, f_b), 1.0 / rates[0])
    Strapdown(t0s.copy()).step(w_b / rates[0], f_b / rates[0], 1.0 / rates[0])
    for hz in rates:
        n, dt = int(round(duration * hz)), 1.0 / hz
        imu = Imu("tactical", hz, seed=0)
        samples = [imu.sample(w_b, f_b) for _ in range(n)]
        ins = Strapdown(t0s.copy())
        t = time.perf_counter()
        for a, b in samples:
            ins.step(a, b, dt)
        mech = time.perf_counter() - t
        imu = Imu("tactical", hz, seed=0)
        gnss = GnssReceiver("m8", 1.0, seed=0)
        ekf = LooseEKF(t0s.copy(), "tactical")
        every = int(round(hz))
        t = time.perf_counter()
        for k in range(n):
            ekf.predict(*imu.sample(w_b, f_b), dt)
            if (k + 1) % every == 0:
                tr, _, _ = truth((k + 1) * dt)
                gnss.measure(tr.t, tr.lat, tr.lon, tr.h, tr.v)
                for fix in gnss.due(tr.t):
                    ekf.update(fix, gnss.measurement_noise(tr.lat, tr.h))
        chain = time.perf_counter() - t
        rows.append({"imu_hz": hz, "steps": n, "mechanisation_steps_per_s": n / mech,
                     "chain_steps_per_s": n / chain, "chain_us_per_step": chain / n * 1e6,
                     "real_time_factor": duration / chain})
    from .nav.onboard import NavSettings
    from .scenarios.ins import RECORD_HZ, fly_profile, profile_simulation

    in_loop = []
    seconds = min(duration, 120.0)
    # imports, the model's compilation and the chain's compiled code loaded from numba's cache: once a
    # process, not a run's cost
    fly_profile(NavSettings(imu_hz=loop_rates[0]), 1.0)
    profile_simulation(NavSettings(imu_hz=loop_rates[0]), 1.0, flown=True).run(1.0, record_hz=RECORD_HZ)
    for hz in loop_rates:
        row = {"imu_hz": hz, "simulated_s": seconds, **_paired_flights(
            lambda nav: profile_simulation(nav, seconds), NavSettings(imu_hz=hz), seconds, RECORD_HZ)}
        row.update(_navigator_steps(hz, seconds))
        flown = _paired_flights(lambda nav: profile_simulation(nav, seconds, flown=True), NavSettings(imu_hz=hz),
                                seconds, RECORD_HZ)
        row.update({f"flown_{k}": v for k, v in flown.items() if k.startswith("share") or k == "loop"})
        in_loop.append(row)
    # the RECOVER scenarios fly 60 s at least
    return NavBenchResult(rows, in_loop, _flown_ftc(max(60.0, min(duration, 900.0))))


@dataclass(frozen=True)
class ScenarioBenchResult:
    """Real-time factor of scenarios, and what drawing their figures costs.

    Attributes
    ----------
    rows : list of dict
        Per scenario: ``scenario``, ``cases`` (runs it flies), ``simulated_s``
        (simulated seconds over all its runs), ``wall_s`` (the runs, without
        the figures), ``real_time_factor`` (simulated seconds per wall
        second; None for a scenario that flies no JSBSim vehicle),
        ``figures_s`` (drawing and writing its figures) and ``passed``.
    """

    rows: list

    def to_dict(self):
        return {"rows": self.rows}


def _simulated_seconds(result):
    """Simulated seconds of every run a scenario result holds (its cases, or the headline run)."""
    runs = list(result.cases.values()) or [result.sim]
    total = 0.0
    for sim in runs:
        t = sim.timeseries["t"] if "t" in sim.timeseries else None
        if t is not None and len(t):
            total += float(t.iloc[-1] - t.iloc[0])
    return total


def bench_scenarios(names=None, figures=True):
    """Run scenarios at their defaults, timing the runs and (apart) their figures.

    Parameters
    ----------
    names : sequence of str, optional
        Scenario names (default: every scenario).
    figures : bool
        Also time drawing and writing each scenario's figures (to a
        temporary folder).

    Returns
    -------
    ScenarioBenchResult
    """
    import tempfile
    from pathlib import Path

    from .scenarios import SCENARIOS, get_scenario

    rows = []
    for name in (list(SCENARIOS) if names is None else names):
        sc = get_scenario(name)
        t0 = time.perf_counter()
        res = sc.run()
        wall = time.perf_counter() - t0
        sim_s = _simulated_seconds(res) if sc.vehicle else 0.0
        row = {"scenario": name, "cases": max(1, len(res.cases)), "simulated_s": sim_s, "wall_s": wall,
               "real_time_factor": sim_s / wall if sc.vehicle and sim_s > 0 else None,
               "figures_s": None, "passed": res.passed}
        if figures:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt

            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                for fig_name, fig in sc.figures(res).items():
                    fig.savefig(Path(tmp) / f"{fig_name}.png", dpi=110)
                    plt.close(fig)
                row["figures_s"] = time.perf_counter() - t0
        rows.append(row)
    return ScenarioBenchResult(rows)


def bench_nmpc(duration=10.0, fault_time=5.0, estimate=True):
    """Time every step of the Qball-X4 NMPC (qballx4-mpc-fault's book case), in the loop.

    A step is the law's whole work for a sample: with ``estimate`` the MHE's
    update and then the NMPC solve (Problem 2), without it the solve alone
    (Problem 1).

    Returns
    -------
    dict
        ``rate_hz``, ``horizon``, ``steps``, ``median_ms``, ``p95_ms``,
        ``max_ms``, ``solved_share`` (IPOPT successes) and ``estimate``.
    """
    import statistics

    from .laws.mpc import LocalFrame, MovingHorizonEstimator, NonlinearMPC
    from .model import load
    from .scenarios.qballx4 import LAB_LAT, LAB_LON, qballx4_geometry
    from .scenarios.qballx4_mpc import BOOK_ALPHA
    from .sim import Event, Simulation

    model = load("QballX4", bare=True)
    sim = Simulation("QballX4", dt=1.0 / 400.0)
    sim.set_initial(lat=LAB_LAT, lon=LAB_LON)
    geo = qballx4_geometry(sim, 4.0)
    frame = LocalFrame(LAB_LAT, LAB_LON)
    law = NonlinearMPC(model, geo, (2.0, 3.0, 4.0, sim.get("psi")), frame)
    if estimate:
        law.estimator = MovingHorizonEstimator(model, law.dt, frame)
    times = []
    step = law.step

    def timed(t, m):
        t0 = time.perf_counter()
        out = step(t, m)
        times.append(time.perf_counter() - t0)
        return out

    law.step = timed
    sim.add_law(law)
    sim.add_event(Event(fault_time, {f"failures/rotor[{i}]/effectiveness": a for i, a in enumerate(BOOK_ALPHA, 1)}))
    res = sim.run(duration)
    ms = sorted(1000.0 * x for x in times)
    return {"rate_hz": law.rate_hz, "horizon": law.settings.horizon, "steps": len(ms), "estimate": estimate,
            "median_ms": statistics.median(ms), "p95_ms": ms[int(0.95 * (len(ms) - 1))], "max_ms": ms[-1],
            "solved_share": float(res.timeseries["mpc_ok"].mean())}


def cli_start(command=("list",), repeat=5):
    """Wall time of a fresh ``afcs COMMAND`` process, median of `repeat`, s (its output discarded)."""
    import statistics
    import subprocess
    import sys

    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "afcs.cli", *command], stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def bench_campaign(name="ch47-envelope", workers=(1, 2)):
    """Wall time of a campaign's quick grid on 1 worker and on more: the speed-up workers give.

    Each run starts from an empty results folder, so every run is computed.

    Returns
    -------
    dict
        ``campaign``, ``runs`` and per worker count ``wall_s`` and
        ``speedup`` (over the first count).
    """
    import tempfile

    from .campaign import get_campaign, run_campaign

    campaign = get_campaign(name)
    rows = []
    for n in workers:
        with tempfile.TemporaryDirectory() as tmp:
            t0 = time.perf_counter()
            run_campaign(campaign, tmp, workers=n, quick=True, progress=False)
            rows.append({"workers": n, "wall_s": time.perf_counter() - t0})
    for r in rows:
        r["speedup"] = rows[0]["wall_s"] / r["wall_s"]
    return {"campaign": name, "runs": len(campaign.runs(quick=True)), "rows": rows}


def bench_b747(scenario="recover-nominal", repeat=3):
    """The B747RECOVER's closed loop against raw JSBSim: a RECOVER scenario's runs, then as many raw steps.

    The scenario's own runs are timed (its laws at 40 Hz, JSBSim at 120 Hz, its recorder), CPU time,
    with the loop compiled where it can be (:mod:`afcs.sim.native`) and again in the interpreter
    (``Simulation.native_loop = False``); raw JSBSim then steps a fresh model from the same trim the
    same number of times. The three are repeated `repeat` times, taking turns, and each one's fastest
    kept: on a shared machine one JSBSim step's cost moves by a third from one second to the next, and
    a ratio of two single runs with it.

    Returns
    -------
    dict
        ``scenario``, ``steps``, ``closed_loop_us_per_step``, ``raw_us_per_step`` (the fastest of
        each), ``ratio`` (raw over closed-loop time: 1 when the loop costs nothing), ``loop``
        (``"compiled"``, or why the interpreter ran the first run), ``interpreted_us_per_step`` and
        ``interpreted_ratio`` (the same runs in the interpreter), and ``repeat``.
    """
    from .scenarios import get_scenario
    from .sim.simulation import Run, Simulation

    run, start = Simulation.run, Run.__init__
    best, raw_best, n, loop = {True: math.inf, False: math.inf}, math.inf, 0, None
    for _ in range(repeat):
        for compiled in (True, False):
            spent = {"cpu": 0.0, "steps": 0, "sim": None, "loop": []}

            def timed(self, duration, *args, **kwargs):
                t0 = time.process_time()
                res = run(self, duration, *args, **kwargs)
                spent["cpu"] += time.process_time() - t0
                spent["steps"] += int(round((res.t_end - float(res.timeseries["t"].iloc[0])) / self.dt))
                spent["sim"] = self
                return res

            def started(self, *args, **kwargs):
                start(self, *args, **kwargs)
                spent["loop"].append(self.loop_reason)

            Simulation.run, Run.__init__, Simulation.native_loop = timed, started, compiled
            try:
                get_scenario(scenario).run()
            finally:
                Simulation.run, Run.__init__, Simulation.native_loop = run, start, True
            if compiled and loop is None:
                loop = spent["loop"][0] or "compiled"
            n = spent["steps"]
            best[compiled] = min(best[compiled], spent["cpu"] / n)
        first = spent["sim"]
        raw = Simulation(first.vehicle, dt=first.dt)
        raw.set_trim(first._trim)
        raw.initialize()
        step = raw.fdm.run
        t0 = time.process_time()
        for _ in range(n):
            step()
        raw_best = min(raw_best, (time.process_time() - t0) / n)
    return {"scenario": scenario, "steps": n, "closed_loop_us_per_step": 1e6 * best[True],
            "raw_us_per_step": 1e6 * raw_best, "ratio": raw_best / best[True], "loop": loop,
            "interpreted_us_per_step": 1e6 * best[False], "interpreted_ratio": raw_best / best[False],
            "repeat": repeat}


#: gymnasium-jsbsim's environment beside ours: its heading and altitude hold on its transport (the A320), the
#: task and airframe closest to the B747 env's cruise hold; no FlightGear output.
GYM_JSBSIM_ID = "JSBSim-HeadingControlTask-A320-Shaping.STANDARD-NoFG-v0"
#: Its agent rate, Hz, set to the B747 env's (its default is 5 Hz).
GYM_JSBSIM_AGENT_HZ = 10
#: Its JSBSim rate for the comparison, Hz: the B747 env's (its default is 60 Hz).
GYM_JSBSIM_SIM_HZ = 120
GYM_JSBSIM_MISSING = "gymnasium-jsbsim not installed (pip install gymnasium-jsbsim)"


@dataclass(frozen=True)
class GymBenchResult:
    """Env steps per second of the Gymnasium environments, against raw JSBSim on the same model.

    Attributes
    ----------
    rows : list of dict
        Per environment and action mode: ``package`` (``"afcs"`` or ``"gymnasium-jsbsim"``), ``env``
        (its id), ``mode`` (``"direct"``, ``"residual"``: ``residual_to="baseline"``, or ``"task"``: the
        other package's own actions), ``jsbsim_hz`` and ``agent_hz`` (as measured on the environment:
        JSBSim's time step and the JSBSim steps of an env step), ``jsbsim_steps_per_env_step``, ``fdms``
        (JSBSim FGFDMExecs a JSBSim step steps: 2 for the CH47 and its container, whose raw run steps both),
        ``env_steps`` (of a timed run), ``episodes_ended`` (in the fastest run: episodes that ended
        inside it and were reset, their resets untimed there), ``env_steps_per_s``,
        ``jsbsim_steps_per_s`` (env steps/s times JSBSim steps an env step), ``raw_steps_per_s``
        (the environment's own JSBSim FGFDMExec stepped alone the same number of times from a reset),
        ``ratio_to_raw`` (JSBSim steps/s in the env over raw: 1 when the env costs nothing),
        ``env_overhead_us`` (CPU microseconds an env step adds to its JSBSim steps), ``make_ms``
        (gymnasium.make), ``first_reset_cold_ms`` (the first reset of the first instance in this process:
        imports, numba's cache, the trim), ``first_reset_ms`` (a new instance's first reset, fastest of
        the repeats after the first: the trim, the model's load) and ``reset_ms`` (a later seeded reset of
        the same instance, what an RL loop pays an episode: fastest of the repeats' medians). CPU time.
    repeat : int
    skipped : list of str
        Environments not measured, and why (gymnasium-jsbsim not installed).
    gymnasium_jsbsim : str or None
        gymnasium-jsbsim's version, None when it is not installed.
    """

    rows: list
    repeat: int
    skipped: list
    gymnasium_jsbsim: str | None

    def to_dict(self):
        return {"rows": self.rows, "repeat": self.repeat, "skipped": list(self.skipped),
                "gymnasium_jsbsim": self.gymnasium_jsbsim}


def _ms(t0):
    return 1000.0 * (time.process_time() - t0)


def _made_and_reset(env_id, seed, **kwargs):
    """``(env, make ms, first reset ms)``: gymnasium.make of `env_id` with `kwargs`, then its first seeded
    reset, each timed (CPU)."""
    import gymnasium as gym

    t0 = time.process_time()
    env = gym.make(env_id, **kwargs)
    make = _ms(t0)
    t0 = time.process_time()
    env.reset(seed=seed)
    return env, make, _ms(t0)


def _gym_case_afcs(env_id, residual, seed):
    """``(make, first reset, env, JSBSim dt, JSBSim steps per env step, raw stepper)`` of one of ours."""
    env, make, first = _made_and_reset(env_id, seed, residual_to=residual)
    u = env.unwrapped
    return make, first, env, u._sim.dt, u._steps, lambda: _raw_stepper(u._sim)


def _raw_stepper(sim):
    """``(step, fdms)``: one JSBSim step of a Simulation's FGFDMExec, or of both of a coupled pair's (the CH47
    and its container: its slings' forces, the pair's own, left out), and how many FGFDMExecs that is."""
    if hasattr(sim, "fdm"):
        return sim.fdm.run, 1
    runs = [sim.heli.fdm.run, sim.load.fdm.run]

    def step():
        for run in runs:
            run()
    return step, len(runs)


@contextlib.contextmanager
def _gym_jsbsim_rate(hz):
    """gymnasium-jsbsim's JSBSim rate set to `hz` for the environments made and first reset inside.

    Its rate is a module constant (``gymnasium_jsbsim.constants.JSBSIM_DT_HZ``, 60 Hz) that its
    environment reads when it is made (the JSBSim steps of an agent step) and on its first reset (the
    FGFDMExec's time step); it is put back after.
    """
    from gymnasium_jsbsim import constants

    saved = constants.JSBSIM_DT_HZ
    constants.JSBSIM_DT_HZ = hz
    try:
        yield
    finally:
        constants.JSBSIM_DT_HZ = saved


def _gym_case_gym_jsbsim(env_id, seed):
    """The same for gymnasium-jsbsim's environment at :data:`GYM_JSBSIM_SIM_HZ`."""
    import gymnasium_jsbsim  # noqa: F401  (registers its environments)

    with _quiet_stdout(), _gym_jsbsim_rate(GYM_JSBSIM_SIM_HZ):
        env, make, first = _made_and_reset(env_id, seed, agent_interaction_freq=GYM_JSBSIM_AGENT_HZ)
    u = env.unwrapped
    fdm = u.sim.jsbsim
    return make, first, env, fdm.get_delta_t(), u.sim_steps_per_agent_step, lambda: (fdm.run, 1)


def _gym_run(case, env_steps, seed, resets):
    """One timed run of a case: made, first reset, `env_steps` seeded random actions, `resets` more resets,
    then raw JSBSim on the env's own FGFDMExec from a reset. CPU time; resets are timed apart."""
    import statistics

    make, first, env, dt, per, raw_of = case()
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(env_steps)]   # drawn before the clock starts
    step, spent, ended, reset_ms = env.step, 0.0, 0, []
    t0 = time.process_time()
    for a in actions:
        _, _, terminated, truncated, _ = step(a)
        if terminated or truncated:
            spent += time.process_time() - t0
            t1 = time.process_time()
            env.reset(seed=seed + 1 + ended)
            reset_ms.append(_ms(t1))
            ended += 1
            t0 = time.process_time()
    spent += time.process_time() - t0
    for k in range(resets):
        t1 = time.process_time()
        env.reset(seed=seed + 1 + ended + k)
        reset_ms.append(_ms(t1))
    env.reset(seed=seed)
    run, fdms = raw_of()
    n = env_steps * per
    t0 = time.process_time()
    for _ in range(n):
        run()
    raw = n / (time.process_time() - t0)
    env.close()
    return {"jsbsim_hz": 1.0 / dt, "agent_hz": 1.0 / (dt * per), "jsbsim_steps_per_env_step": per, "fdms": fdms,
            "env_steps": env_steps, "episodes_ended": ended, "env_steps_per_s": env_steps / spent,
            "raw_steps_per_s": raw, "make_ms": make, "first_reset_ms": first,
            "reset_ms": statistics.median(reset_ms)}


def bench_gym(duration=30.0, repeat=3, seed=0, resets=5):
    """Env steps per second of our Gymnasium environments, and of gymnasium-jsbsim's if it is installed.

    Each of our environments (afcs.gym: direct actions and ``residual_to="baseline"``) and
    gymnasium-jsbsim's :data:`GYM_JSBSIM_ID` (its JSBSim at 120 Hz and its agent at 10 Hz, like our B747
    env) is made with ``gymnasium.make``, reset with a seed and stepped with the seeded random actions of
    its action space for `duration` simulated seconds (episodes that end are reset, seeded, off the clock);
    then reset `resets` times more; then its own JSBSim FGFDMExec, from a reset, is stepped alone as many
    times as the env stepped it: raw JSBSim on the same model. The cases take turns `repeat` times and
    each measure's fastest is kept: on a shared machine one JSBSim step's cost moves by a third from one
    second to the next. CPU time (``time.process_time``).

    Returns
    -------
    GymBenchResult
    """
    import functools
    import importlib
    from importlib import metadata

    from .gym import ENVIRONMENTS      # registers ours
    from .sim import simulation  # noqa: F401  (sets JSBSIM_DEBUG before an FGFDMExec is made)

    cases, skipped = [], []
    for env_id, entry in ENVIRONMENTS.items():
        module, _, cls_name = entry.partition(":")
        cls = getattr(importlib.import_module(module), cls_name)
        for mode, residual in (("direct", None), ("residual", "baseline")):
            cases.append(("afcs", env_id, mode, cls.control_hz,
                          functools.partial(_gym_case_afcs, env_id, residual, seed)))
    try:
        version = metadata.version("gymnasium-jsbsim")
        import gymnasium_jsbsim  # noqa: F401
    except (metadata.PackageNotFoundError, ImportError):
        version = None
        skipped.append(GYM_JSBSIM_MISSING)
    else:
        cases.append(("gymnasium-jsbsim", GYM_JSBSIM_ID, "task", float(GYM_JSBSIM_AGENT_HZ),
                      functools.partial(_gym_case_gym_jsbsim, GYM_JSBSIM_ID, seed)))
    best = {}
    for _ in range(repeat):
        for package, env_id, mode, agent_hz, case in cases:
            key = (package, env_id, mode)
            run = _gym_run(case, max(1, int(round(duration * agent_hz))), seed, resets)
            if key not in best:
                best[key] = dict(run, first_reset_cold_ms=run["first_reset_ms"], first_reset_ms=math.inf)
                continue
            b = best[key]
            if run["env_steps_per_s"] > b["env_steps_per_s"]:
                b["env_steps_per_s"], b["episodes_ended"] = run["env_steps_per_s"], run["episodes_ended"]
            b["raw_steps_per_s"] = max(b["raw_steps_per_s"], run["raw_steps_per_s"])
            for k in ("make_ms", "first_reset_ms", "reset_ms"):
                b[k] = min(b[k], run[k])
    rows = []
    for (package, env_id, mode), b in best.items():
        per = b["jsbsim_steps_per_env_step"]
        jsb = b["env_steps_per_s"] * per
        rows.append({"package": package, "env": env_id, "mode": mode, "jsbsim_hz": b["jsbsim_hz"],
                     "agent_hz": b["agent_hz"], "jsbsim_steps_per_env_step": per, "fdms": b["fdms"],
                     "env_steps": b["env_steps"],
                     "episodes_ended": b["episodes_ended"], "env_steps_per_s": b["env_steps_per_s"],
                     "jsbsim_steps_per_s": jsb, "raw_steps_per_s": b["raw_steps_per_s"],
                     "ratio_to_raw": jsb / b["raw_steps_per_s"],
                     "env_overhead_us": 1e6 * (1.0 / b["env_steps_per_s"] - per / b["raw_steps_per_s"]),
                     "make_ms": b["make_ms"], "first_reset_cold_ms": b["first_reset_cold_ms"],
                     "first_reset_ms": b["first_reset_ms"] if repeat > 1 else math.nan,
                     "reset_ms": b["reset_ms"]})
    return GymBenchResult(rows, repeat, skipped, version)
