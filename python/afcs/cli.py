"""The ``afcs`` command: list, run, fly, campaign, bench, demo, design, check, trim, linearize.

Bad input (unknown names, parameters, values) exits with status 2 and a
one-line message on stderr; ``run --strict`` exits 1 when a criterion fails;
an unexpected exception exits 70 (:data:`INTERNAL_ERROR`) with one line and
its traceback in a file.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from pathlib import Path

from .errors import AfcsError


#: Exit status of an unexpected exception (EX_SOFTWARE of sysexits.h): 2 is bad input, 1 a failed criterion.
INTERNAL_ERROR = 70


class _Usage(Exception):
    """Bad command-line input: one line, exit 2."""


def _number(lo=None, hi=None, unit="", integer=False, lo_open=False):
    """An argparse type: a finite number (whole with `integer`) within [lo, hi], `unit` in the message.

    The one gate every numeric option passes: NaN, infinities and values
    out of range are bad input (exit 2, one line), never a traceback or a
    silently different value.
    """
    def parse(text):
        try:
            val = int(text) if integer else float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not {'a whole number' if integer else 'a number'}") \
                from None
        u = f" {unit}" if unit else ""
        if not math.isfinite(val):
            raise argparse.ArgumentTypeError(f"{text!r} is not finite")
        if lo is not None and (val < lo or (lo_open and val == lo)):
            raise argparse.ArgumentTypeError(f"{val:g}{u} is {'not above' if lo_open else 'below'} {lo:g}{u}")
        if hi is not None and val > hi:
            raise argparse.ArgumentTypeError(f"{val:g}{u} is above {hi:g}{u}")
        return val

    parse.__name__ = "whole number" if integer else "number"
    return parse


def _numbers(lo=None, hi=None, unit=""):
    """An argparse type: comma-separated numbers, each as :func:`_number` checks it."""
    one = _number(lo, hi, unit)

    def parse(text):
        parts = [t for t in text.split(",") if t.strip()]
        if not parts:
            raise argparse.ArgumentTypeError(f"{text!r}: no numbers")
        return [one(t.strip()) for t in parts]

    parse.__name__ = "list of numbers"
    return parse


def _output_dir(arg, default):
    """The results folder of ``--out`` (or `default`), made and checked writable before any run.

    A folder that cannot be written is found before the run, not after it
    with the results lost: bad input, exit 2.
    """
    if arg is not None and not str(arg).strip():
        raise _Usage("--out: empty folder name")
    out = Path(arg) if arg is not None else Path(default)
    if out.exists() and not out.is_dir():
        raise _Usage(f"--out {out}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
        probe = out / f".afcs-write-check-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise _Usage(f"--out {out}: cannot write there ({exc.strerror or exc})") from None
    return out


#: Files that mark a folder as holding a run's results.
_RUN_FILES = ("metrics.json", "timeseries.csv")


def _held_runs(folder):
    """The result files of earlier runs in `folder` or its sub-folders one level down (make demo's):
    only in a folder with a metrics.json (a run's), so that no other file is ever taken for one."""
    runs = [m.parent for m in [folder / "metrics.json", *sorted(folder.glob("*/metrics.json"))] if m.is_file()]
    return [p for run in runs for p in sorted(run.iterdir())
            if p.is_file() and (p.name in _RUN_FILES or p.name.startswith("timeseries-")
                                or p.suffix in (".png", ".html") or p.name == "comparison.json")]


def _run_dir(arg, parent, force=False):
    """Where a run writes: ``--out DIR`` if given (refused if it holds an earlier run, unless
    `force`), else a new stamped folder under `parent` (``out/NAME/20261220-143001``) with
    ``parent/latest`` pointing at it. No run overwrites another silently."""
    if arg is not None:
        out = Path(arg) if str(arg).strip() else None
        held = _held_runs(out) if out is not None and out.is_dir() else []
        if held and not force:
            raise _Usage(f"--out {out}: holds an earlier run ({', '.join(str(h) for h in held[:3])}); "
                         f"give another folder, or --force to replace it")
        out = _output_dir(arg, None)
        for old in held:               # --force: the earlier results go, so none is mixed with the new
            old.unlink()
        return out
    import time

    parent = Path(parent)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    name, k = stamp, 1
    while (parent / name).exists():
        k += 1
        name = f"{stamp}-{k}"
    out = _output_dir(str(parent / name), None)
    latest = parent / "latest"
    tmp = parent / f".latest-{os.getpid()}"
    try:
        if tmp.is_symlink() or tmp.exists():
            tmp.unlink()
        tmp.symlink_to(name, target_is_directory=True)
        os.replace(tmp, latest)
    except OSError:                     # no symlinks here: name the newest in a file
        (parent / "LATEST").write_text(name + "\n")
    return out


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise _Usage(message)


def _listing():
    from .scenarios import SCENARIOS
    from .sim import VEHICLES, failure_channels

    vehicles = [{"name": v.name, "description": v.description, "signals": sorted(v.all_signals)}
                for v in VEHICLES.values()]
    channels = [{"vehicle": v.name, "channel": c.prop, "nominal": c.nominal, "min": c.min,
                 "max": c.max, "unit": c.unit}
                for v in VEHICLES.values() for c in failure_channels(v).values()]
    return {"vehicles": vehicles, "scenarios": [s.to_dict() for s in SCENARIOS.values()],
            "failure_channels": channels}


def _campaign_listing():
    from .campaign import CAMPAIGNS

    return [{"name": c.name, "scenario": c.scenario, "description": c.description, "runs": len(c.runs()),
             "quick_runs": len(c.runs(quick=True)), "grid": c.grid} for c in CAMPAIGNS.values()]


def _short(text, width):
    return text if len(text) <= width else text[:width - 3].rstrip() + "..."


def cmd_list(args):
    data = _listing()
    data["campaigns"] = _campaign_listing()
    if args.json:
        print(json.dumps(data, indent=2, default=str))
        return 0
    channels = {}
    for c in data["failure_channels"]:
        channels[c["vehicle"]] = channels.get(c["vehicle"], 0) + 1
    print("Vehicles                                                   failure channels")
    for v in data["vehicles"]:
        print(f"  {v['name']:<12} {_short(v['description'], 56):<56} {channels.get(v['name'], 0):>3}")
    print("\nScenarios (afcs show NAME: parameters with units and ranges, criteria, figures)")
    for s in data["scenarios"]:
        print(f"  {s['name']:<27} {s['vehicle'] or '-':<12} {_short(s['description'], 70)}")
    print("\nCampaigns (afcs campaign NAME)")
    for c in data["campaigns"]:
        print(f"  {c['name']:<19} {c['runs']:>4} runs ({c['quick_runs']:>2} with --quick)  "
              f"{_short(c['description'], 56)}")
    print("\nafcs show NAME for one in full, afcs list --json for everything")
    return 0


#: Where each scenario is documented (longest matching prefix of its name).
_SCENARIO_DOCS = {"qballx4-square": "docs/vehicles/QballX4.md", "qballx4-": "docs/scenarios/qballx4-ftc.md",
                  "recover-": "docs/scenarios/recover.md", "ch47-": "docs/scenarios/ch47-cable-failure.md",
                  "uav-qft": "docs/scenarios/uav-qft.md", "gust-4dof": "docs/sysid.md",
                  "gust-ortfir": "docs/scenarios/gust-ortfir.md", "ins-": "docs/nav.md"}


def cmd_show(args):
    """One scenario, vehicle or campaign in full."""
    from .scenarios import SCENARIOS
    from .vehicles import VEHICLES

    campaigns = {c["name"]: c for c in _campaign_listing()}
    name = args.name
    if name in SCENARIOS:
        return _show_scenario(SCENARIOS[name], campaigns)
    if name in VEHICLES:
        return _show_vehicle(VEHICLES[name], SCENARIOS)
    if name in campaigns:
        c = campaigns[name]
        print(f"{c['name']}: campaign of {c['scenario']}, {c['runs']} runs ({c['quick_runs']} with --quick)\n"
              f"  {c['description']}\n  grid:")
        for k, vals in c["grid"].items():
            print(f"    {k}: {', '.join(str(v) for v in vals)}")
        print(f"  afcs show {c['scenario']} for its parameters and criteria; docs/campaigns.md")
        return 0
    from .errors import UnknownNameError

    raise UnknownNameError("scenario, vehicle or campaign", name, sorted([*SCENARIOS, *VEHICLES, *campaigns]))


def _show_scenario(scenario, campaigns):
    doc = max((k for k in _SCENARIO_DOCS if scenario.name.startswith(k)), key=len, default=None)
    print(f"{scenario.name}: {scenario.description}")
    print(f"  vehicle: {scenario.vehicle or 'none (a pure Python experiment)'}"
          + (f"; documented in {_SCENARIO_DOCS[doc]}" if doc else ""))
    print("\n  parameters (-p NAME=VALUE):")
    for p in scenario.parameters:
        rng = f"[{p.min:g}, {p.max:g}]" if p.min is not None else ""
        print(f"    {p.name:<16} {p.default!s:<10} {p.unit or '-':<6} {rng:<16} {p.description}")
    used = [c["name"] for c in campaigns.values() if c["scenario"] == scenario.name]
    if used:
        print(f"\n  campaigns: {', '.join(used)}")
    params = scenario.resolve()
    print("\n  criteria (with the defaults; a missing or NaN metric fails):")
    for c in scenario.criteria(params):
        print(f"    {c}" + (f"  ({c.description})" if c.description else ""))
    if not scenario.criteria(params):
        print("    none")
    print("\n  figures (NAME.png in the run's folder):")
    for name in scenario.figure_names(params):
        print(f"    {name + '.png':<28} {scenario.figure_titles[name]}")
    latest = Path("out") / scenario.name / "latest"
    meta = latest / "metrics.json"
    if not meta.is_file():
        print(f"\n  metrics and run time: listed here once it has run (afcs run {scenario.name}),"
              f" from {latest}/")
        return 0
    try:
        info = json.loads(meta.read_text())
    except (OSError, ValueError):
        print(f"\n  {meta}: does not read")
        return 0
    from .assess.criteria import unit_of, with_unit

    took = info.get("wall_time_s")
    print(f"\n  the latest run, {latest}/ (its parameters: "
          f"{', '.join(f'{k}={v}' for k, v in info.get('parameters', {}).items())})")
    print(f"  stopped: {info.get('reason')}"
          + (f"; the run took {took:.1f} s (start-up and figures aside)" if took else ""))
    print("  verdicts:")
    for v in info.get("verdicts", []):
        unit = v.get("unit", "")
        print(f"    {'PASS' if v['passed'] else 'FAIL'}  {v['name']}: {v['metric']} = "
              f"{with_unit(v['value'], unit)} (needs {v['op']} {with_unit(v['threshold'], unit)})")
    print("  metrics:")
    for k, x in info.get("metrics", {}).items():
        print(f"    {k:<44} {with_unit(x, unit_of(k))}")
    figs = sorted(p.name for p in latest.glob("*.png"))
    print(f"  figures: {', '.join(figs) or 'none'}; the page: {latest}/report.html")
    return 0


def _show_vehicle(vehicle, scenarios):
    from .sim import failure_channels

    print(f"{vehicle.name}: {vehicle.description}")
    flown = [s for s in scenarios if scenarios[s].vehicle == vehicle.name]
    print(f"  scenarios: {', '.join(flown) or 'none'}")
    print("\n  signals (SI):")
    for n, s in vehicle.all_signals.items():
        print(f"    {n:<24} {s.unit or '-':<8} {s.description}")
    chans = failure_channels(vehicle)
    print("\n  failure channels:" + ("" if chans else " none"))
    for c in chans.values():
        print(f"    {c.prop:<40} nominal {c.nominal:g}, range [{c.min:g}, {c.max:g}] {c.unit}")
    return 0


def _parse_params(scenario, items):
    known = {p.name: p for p in scenario.parameters}
    values = {}
    for item in items or ():
        name, sep, text = item.partition("=")
        if not sep:
            raise _Usage(f"-p expects NAME=VALUE, got {item!r}")
        if name not in known:
            raise _Usage(f"scenario {scenario.name} has no parameter {name!r}; known: {', '.join(known)}")
        values[name] = known[name].parse(text)
    return values


class _Progress:
    """A progress bar on stderr that appears only for runs longer than ~2 s, named for what it runs.

    When stderr is not a terminal (a log, CI), a line at each quarter instead of bar redraws.
    """

    def __init__(self, enabled=True, label="run"):
        self.bar = None
        self.enabled = enabled
        self.label = label
        self.tty = sys.stderr.isatty()
        self._quarter = -1
        self._last = (None, math.inf)       # (total, t) of the previous call
        self._part = 0
        self._what = ""                     # what the current simulation flies (Simulation.describe)

    def begin(self, what):
        """A scenario's next simulation starts; `what` says what it flies (vehicle, laws, failures)."""
        self._what = what
        self._last = (None, math.inf)
        if self.bar is not None:
            self.bar.close()
            self.bar = None

    def __call__(self, t, total):
        if not self.enabled:
            return
        if not self.tty:
            if total != self._last[0] or t < self._last[1]:      # a scenario's next simulation
                self._quarter, self._part = -1, self._part + 1
            self._last = (total, t)
            q = int(4 * t / total) if total > 0 else 4
            if q > self._quarter:
                self._quarter = q
                what = f": {self._what}" if self._what else ""
                print(f"afcs: {self.label} (simulation {self._part}{what}): {min(100, 25 * q)} % "
                      f"({t:.1f} of {total:.1f} sim-s)", file=sys.stderr)
            return
        if self.bar is None:
            from tqdm import tqdm

            desc = f"{self.label} ({self._what})" if self._what else self.label
            self.bar = tqdm(total=round(total, 3), unit="sim-s", delay=2.0, leave=False, desc=desc,
                            file=sys.stderr, bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} sim-s")
        self.bar.update(round(t, 3) - self.bar.n)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def cmd_run(args):
    from .scenarios import get_scenario

    scenario = get_scenario(args.scenario)
    values = _parse_params(scenario, args.param)
    if args.realtime and not args.fg:
        raise _Usage("--realtime paces a FlightGear stream: give --fg HOST:PORT too")
    out = _run_dir(args.out, Path("out") / scenario.name, args.force)
    progress = _Progress(enabled=not args.no_progress, label=scenario.name)
    import contextlib

    stream = contextlib.nullcontext([])
    if args.fg:
        from .stream import parse_address, streaming

        host, port = parse_address(args.fg)
        stream = streaming(host, port, args.fg_version, args.fg_rate, args.realtime)
    import time

    started = time.perf_counter()
    try:
        with stream as streams:
            result = scenario.run(progress=progress, **values)
    except BaseException as exc:
        _write_partial(scenario, values, exc, out)
        raise
    finally:
        progress.close()
    took = time.perf_counter() - started
    if args.fg:
        print(f"streamed {sum(s.sent for s in streams)} FGNetFDM v{args.fg_version} packets to {args.fg} "
              f"({sum(s.errors for s in streams)} not delivered, {sum(s.unpackable for s in streams)} "
              f"not sent: a value beyond its field)", file=sys.stderr)
    _write_result(scenario, result, out, took, figures=not args.no_figures)
    if args.json:
        print(json.dumps(_jsonable(result.to_dict()), indent=2))
    else:
        _print_verdicts(result, out)
    return 1 if args.strict and not result.passed else 0


def cmd_fly(args):
    """A scenario flown from FlightGear: streamed out in real time, the pilot's controls in."""
    from .scenarios import get_scenario
    from .sim.simulation import Simulation
    from .stream import PilotInput, parse_address, streaming

    scenario = get_scenario(args.scenario)
    if not scenario.vehicle:
        raise _Usage(f"{scenario.name} runs no JSBSim vehicle (it is a pure Python experiment): "
                     f"nothing to fly; use afcs run {scenario.name}")
    values = _parse_params(scenario, args.param)
    if values.get("pilot", "none") != "none":
        raise _Usage(f"-p pilot={values['pilot']}: the pilot model would fly instead of you; "
                     f"afcs run {scenario.name} -p pilot={values['pilot']} flies it")
    out = _run_dir(args.out, Path("out") / f"fly-{scenario.name}", args.force)
    host, port = parse_address(args.fg)
    # with a fault-tolerant law the pilot commands the law (rate command, attitude hold), not the surfaces
    ftc = scenario.vehicle == "B747RECOVER" and values.get("control", "baseline") != "baseline"
    pilot = PilotInput(scenario.vehicle, args.ctrls, fg_host=host, listen=args.listen,
                       mapping="B747RECOVER-ftc" if ftc else None)

    def take_controls(sim):
        if sim.vehicle.name == scenario.vehicle:
            pilot.attach(sim)

    # a coupled run (the CH-47 with its load): the pilot flies the helicopter
    take_controls.coupled = lambda pair: pair.add_law(pilot)
    Simulation.observers.append(take_controls)
    import signal

    def ctrl_c(signum, frame):
        # once flying, the pilot's next step ends the session (a KeyboardInterrupt raised inside
        # CasADi's evaluation of the slings was swallowed there); before it, or a second time, at once
        if not pilot.started or pilot.interrupted:
            raise KeyboardInterrupt
        pilot.interrupted = True

    previous = signal.signal(signal.SIGINT, ctrl_c)
    try:
        with streaming(host, port, args.fg_version, args.fg_rate, realtime=True):
            result = scenario.run(**values)
    except BaseException as exc:      # Ctrl-C ends a piloted session: keep what it flew
        _write_partial(scenario, values, exc, out)
        raise
    finally:
        signal.signal(signal.SIGINT, previous)
        Simulation.observers.remove(take_controls)
        pilot.close()
        print(f"controls: {pilot.accepted} packets used ({pilot.rate_hz:g} Hz), {pilot.rejected} malformed "
              f"or of another version, {pilot.foreign} from other hosts, {pilot.clipped} clipped to the "
              f"controls' range", file=sys.stderr)
    _write_result(scenario, result, out)
    _print_verdicts(result, out)
    return 0


def _write_result(scenario, result, out, wall_time=None, figures=True):
    """timeseries.csv, metrics.json (with the run's wall time, s, when given), the figures (unless
    `figures` is false: about a second a scenario, mostly matplotlib's import and drawing) and
    report.html (which then says none were drawn)."""
    out.mkdir(parents=True, exist_ok=True)
    result.timeseries.to_csv(out / "timeseries.csv", index=False)
    for name, sim in result.cases.items():
        sim.timeseries.to_csv(out / f"timeseries-{name}.csv", index=False)
    summary = result.to_dict()
    if wall_time is not None:
        summary["wall_time_s"] = round(wall_time, 3)
    (out / "metrics.json").write_text(json.dumps(_jsonable(summary), indent=2) + "\n")
    from .assess.report import write_report

    written = []
    if figures:
        import matplotlib.pyplot as plt

        for name, fig in scenario.figures(result).items():
            fig.savefig(out / f"{name}.png", dpi=110)
            plt.close(fig)
            written.append(f"{name}.png")
    write_report(out, result, scenario, written)


def _write_partial(scenario, values, exc, out):
    """What a run that raised had recorded (the exception's partial_result), so that nothing is lost:
    timeseries.csv and a metrics.json that says why it stopped."""
    partial = getattr(exc, "partial_result", None)
    if partial is None:
        return
    try:
        partial.timeseries.to_csv(out / "timeseries.csv", index=False)
        info = {"scenario": scenario.name, "parameters": values, "reason": partial.reason, "passed": False,
                "partial": True, "t_end": partial.t_end}
        (out / "metrics.json").write_text(json.dumps(_jsonable(info), indent=2, default=str) + "\n")
    except OSError:
        return
    print(f"afcs: the run stopped at t = {partial.t_end:.2f} s; what it recorded is in {out}/", file=sys.stderr)


def _jsonable(obj):
    if isinstance(obj, dict):
        return {k: _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def _fmt(val):
    """A metric for the text report: numbers to 4 digits, lists and dicts of numbers likewise."""
    if isinstance(val, dict):
        return ", ".join(f"{k}: {_fmt(v)}" for k, v in val.items())
    if isinstance(val, (list, tuple)):
        return "[" + ", ".join(_fmt(v) for v in val) + "]"
    if isinstance(val, (int, float)):
        return f"{val:.4g}"
    return str(val)


def _print_verdicts(result, out):
    print(f"{result.scenario}: {result.reason}")
    items = list(result.metrics.items())
    i = 0
    while i < len(items):
        # 15 or more metrics in a row under one dotted prefix (a state vector's, as ins-flight's error
        # states at a check): one line; smaller groups (the RECOVER envelope's 12) stay a metric a line
        prefix = items[i][0].rsplit(".", 1)[0] if "." in items[i][0] else None
        j = i
        while prefix and j < len(items) and items[j][0].rsplit(".", 1)[0] == prefix and "." in items[j][0]:
            j += 1
        if prefix and j - i >= 15:
            print(f"  {prefix:<26} " + ", ".join(f"{k.rsplit('.', 1)[1]} {_fmt(v)}" for k, v in items[i:j]))
            i = j
            continue
        key, val = items[i]
        print(f"  {key:<26} {_fmt(val)}")
        i += 1
    for v in result.verdicts:
        print(f"  {v}")
    print(f"  -> {'PASS' if result.passed else 'FAIL'}; results in {out}/ (the page: {out}/report.html)")


def cmd_campaign(args):
    from .campaign import get_campaign, run_campaign

    camp = get_campaign(args.name)
    out = _output_dir(args.out, Path("out") / "campaign" / camp.name)
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RuntimeWarning)
        res = run_campaign(camp, out, workers=args.workers, scheduler=args.scheduler, quick=args.quick,
                           progress=not args.no_progress, retry_failed=args.retry_failed,
                           reuse_stale=args.reuse_stale)
    for w in caught:
        print(f"afcs: warning: {w.message}", file=sys.stderr)
    figures = {}
    if camp.name == "ch47-envelope" and not res.table.empty:
        import matplotlib.pyplot as plt

        from .plots.helicopter import envelope_plot

        for points in (2, 3):
            fig = envelope_plot(res.table, points)
            if fig is not None:
                name = f"envelope-{points}-point.png"
                fig.savefig(out / name, dpi=110)
                plt.close(fig)
                figures[points] = str(out / name)
    if camp.name in ("recover-ftc", "recover-piloted") and not res.table.empty:
        figures.update(_recover_comparison(res.table, out))
    if camp.name == "recover-montecarlo" and not res.table.empty:
        figures.update(_montecarlo_report(res.table, out, quiet=args.json))
    if camp.name == "ins-montecarlo" and not res.table.empty:
        figures.update(_consistency_report(res.table, out, quiet=args.json))
    if camp.name == "recover-navigation" and not res.table.empty:
        figures.update(_navigation_report(res.table, out, quiet=args.json))
    summary = dict(res.to_dict(), out=str(out), figures=figures)
    if args.json:
        print(json.dumps(_jsonable(summary), indent=2))
    else:
        again = f", {res.stale} of them stored by another version of the code" if res.stale else ""
        print(f"{camp.name}: {summary['runs']} runs ({res.ran} now{again}, {res.skipped} stored; {res.errored} "
              f"errored, {res.failed_criteria} failed their criteria) in {res.wall_s:.1f} s on {res.workers} "
              f"workers; results in {out}/results.parquet")
        if res.lost:
            print(f"{camp.name}: {res.lost} runs lost their worker and are not stored: run the campaign again",
                  file=sys.stderr)
    return 1 if res.lost else 0


def _montecarlo_report(table, out, quiet=False):
    """success.md and success.json (rates per failure and law with 95 % intervals) and the two figures."""
    import matplotlib.pyplot as plt

    from .assess.montecarlo import success_markdown, success_rates
    from .campaign.runner import MONTECARLO_RANGES
    from .plots.montecarlo import success_plot, threshold_plot

    rates = success_rates(table)
    text = success_markdown(rates)
    (out / "success.md").write_text(text + "\n")
    rates.to_json(out / "success.json", orient="records", indent=1)
    figures = {"success": str(out / "success.md")}
    for name, fig in (("success-vs-conditions", success_plot(table, [*MONTECARLO_RANGES, "turbulence"])),
                      ("threshold-dispersion", threshold_plot(table))):
        fig.savefig(out / f"{name}.png", dpi=100)
        plt.close(fig)
        figures[name] = str(out / f"{name}.png")
    if not quiet:
        print(text)
    return figures


def _consistency_report(table, out, quiet=False):
    """consistency.md and consistency.json: per coupling, the mean NEES and NIS against chi-square intervals,
    and the states whose mean error over sigma says the runs share an error (bias.json: every state)."""
    import pandas as pd

    from .assess.navigation import bias_markdown, bias_table, consistency_markdown, consistency_table

    parts, biases, texts = [], [], []
    coupling = table.get("param.coupling", pd.Series("loose", index=table.index)).fillna("loose")
    estimator = table.get("param.estimator", pd.Series("ekf", index=table.index)).fillna("ekf")
    for (cp, est), d in table.groupby([coupling, estimator], sort=False):
        # the NEES is over the 15 navigation states in all; a tight update's NIS has 2 per satellite
        # tracked, which the runs do not log, so only the loose filters' NIS is judged
        c = consistency_table(d, dof=15, measurement_dof=None if cp == "tight" else 6)
        parts.append(c.assign(coupling=cp, estimator=est))
        texts.append(f"{cp}ly coupled {est.upper()}:\n\n" + consistency_markdown(c))
        # which states carry an error common to the runs (their mean error over sigma)
        b = bias_table(d)
        biases.append(b.assign(coupling=cp, estimator=est))
        texts.append(f"{cp}ly coupled {est.upper()}, errors common to the runs:\n\n" + bias_markdown(b))
    text = "\n\n".join(texts)
    (out / "consistency.md").write_text(text + "\n")
    pd.concat(parts, ignore_index=True).to_json(out / "consistency.json", orient="records", indent=1)
    pd.concat(biases, ignore_index=True).to_json(out / "bias.json", orient="records", indent=1)
    if not quiet:
        print(text)
    return {"consistency": str(out / "consistency.md")}


def _navigation_report(table, out, quiet=False):
    """dispersion.md and dispersion.json (truth against the INS grades, paired by draw) and the figure."""
    import matplotlib.pyplot as plt

    from .assess.navigation import dispersion_markdown, dispersion_table, navigation_labels
    from .plots.montecarlo import threshold_plot

    disp = dispersion_table(table)
    text = dispersion_markdown(disp)
    (out / "dispersion.md").write_text(text + "\n")
    disp.to_json(out / "dispersion.json", orient="records", indent=1)
    fig = threshold_plot(table.assign(navigation=navigation_labels(table)), by="navigation")
    fig.savefig(out / "threshold-dispersion.png", dpi=100)
    plt.close(fig)
    if not quiet:
        print(text)
    return {"dispersion": str(out / "dispersion.md"), "threshold-dispersion": str(out / "threshold-dispersion.png")}


def _recover_comparison(table, out):
    """The RECOVER comparison: table.md and table.json, and a figure per failure overlaying the laws."""
    import matplotlib.pyplot as plt
    import pandas as pd

    from .assess.recover import comparison_markdown, comparison_table, law_labels
    from .plots.transport import failure_overlay_plot
    from .scenarios import get_scenario

    comp = comparison_table(table)
    table = table.copy()
    table["law"] = law_labels(table)
    (out / "table.md").write_text(comparison_markdown(comp) + "\n")
    comp.to_json(out / "table.json", orient="records", indent=1)
    figures = {"table": str(out / "table.md")}
    for scen, d in table.groupby("scenario", sort=False):
        runs = {}
        for law, dl in d.groupby("law", sort=False):
            first = dl.sort_values("param.seed").iloc[0] if "param.seed" in dl else dl.iloc[0]
            f = out / "timeseries" / f"{first['key']}.parquet"
            if f.is_file():
                runs[law] = pd.read_parquet(f)
        if runs:
            sc = get_scenario(scen)
            fault = None if getattr(sc, "failure", None) is None else \
                next(p.default for p in sc.parameters if p.name == "fault_time")
            fig = failure_overlay_plot(scen.replace("recover-", ""), runs, fault)
            name = f"{scen}.png"
            fig.savefig(out / name, dpi=100)
            plt.close(fig)
            figures[scen] = str(out / name)
    print(comparison_markdown(comp))
    return figures


def cmd_bench(args):
    from .bench import (FGTRIM_CANNOT, bench, bench_b747, bench_campaign, bench_ftc, bench_gym, bench_nav,
                        bench_nmpc, bench_scenarios, bench_trim, cli_start)

    if args.gym:
        seconds = args.duration
        try:
            res = bench_gym(duration=seconds, repeat=args.repeat or 3)
        except ModuleNotFoundError as e:
            if e.name != "gymnasium":
                raise
            print(f"afcs bench --gym: {e.msg}", file=sys.stderr)
            return 2
        if args.json:
            print(json.dumps(_jsonable({**res.to_dict(), "simulated_s": seconds}), indent=2))
            return 0
        print(f"Gymnasium environments, {seconds:g} simulated s a run of seeded random actions (episodes that end "
              f"are reset, seeded, off the clock); CPU time, fastest of {res.repeat} runs taking turns")
        print(f"{'package':<17} {'env':<24} {'mode':<8} {'JSBSim Hz':>9} {'agent Hz':>8} {'env steps/s':>11} "
              f"{'JSBSim steps/s':>14} {'raw steps/s':>11} {'ratio to raw':>12} {'overhead us':>11} "
              f"{'1st reset ms':>12} {'new env ms':>10} {'reset ms':>8}")
        for r in res.rows:
            env = r["env"] if r["package"] == "afcs" else \
                r["env"].removeprefix("JSBSim-").removesuffix("-Shaping.STANDARD-NoFG-v0")
            new_env = f"{r['first_reset_ms']:.1f}" if math.isfinite(r["first_reset_ms"]) else "-"
            print(f"{r['package']:<17} {env[:24]:<24} {r['mode']:<8} {r['jsbsim_hz']:9.0f} {r['agent_hz']:8.0f} "
                  f"{r['env_steps_per_s']:11.0f} {r['jsbsim_steps_per_s']:14.0f} {r['raw_steps_per_s']:11.0f} "
                  f"{r['ratio_to_raw']:12.2f} {r['env_overhead_us']:11.0f} {r['first_reset_cold_ms']:12.1f} "
                  f"{new_env:>10} {r['reset_ms']:8.2f}")
        theirs = ", ".join(r["env"] for r in res.rows if r["package"] != "afcs")
        print("mode: direct = the action is the commands; residual = residual_to='baseline', added to the baseline "
              "laws' commands" + (f"; task = gymnasium-jsbsim's own actions ({theirs})" if theirs else ""))
        print("JSBSim Hz, agent Hz: as measured on the env (its FGFDMExec's time step; JSBSim steps an env step)")
        print("env steps/s: env.step calls a CPU second; JSBSim steps/s: that times the JSBSim steps of an env step")
        print("raw steps/s: the env's own FGFDMExec (the CH47's: both, its and its container's) stepped alone "
              "(fdm.run) from a reset, as many steps; ratio to "
              "raw: JSBSim steps/s over raw (1: the env costs nothing); overhead us: CPU an env step adds to its "
              "JSBSim steps")
        print("1st reset ms: the first reset of the first env of its kind in this process (imports, numba's cache, "
              "the trim); new env ms: a new env's first reset (fastest after the first run); reset ms: a later "
              "seeded reset, what an RL loop pays an episode (median)")
        for why in res.skipped:
            print(f"skipped: {why}")
        return 0

    if args.pyins:
        from .nav.compare import compare_with_pyins

        try:
            seconds = args.duration if args.duration != 30.0 else 600.0
            res = compare_with_pyins(seconds=seconds, skip=min(60.0, 0.1 * seconds))
        except ImportError as e:
            print(f"afcs bench --pyins: {e}", file=sys.stderr)
            return 2
        if args.json:
            print(json.dumps(_jsonable(res.to_dict()), indent=2))
            return 0
        print(f"{res.seconds:g} s at {res.imu_hz:g} Hz ({res.steps} IMU steps, {res.fixes} fixes, {res.grade} IMU, "
              f"{res.receiver}, {res.motion}, outages {res.outages}); pyins {res.pyins_version} "
              f"(numba warm-up {res.pyins_jit_s:.1f} s, in neither timing); errors from {min(60.0, 0.1 * res.seconds):g} s on")
        print(f"{'filter':<8} {'steps/s':>9} {'wall s':>7} {'CPU s':>7} {'pos RMS m':>10} {'pos max m':>10} "
              f"{'vel RMS m/s':>12} {'att RMS deg':>12} {'outage max m':>13}")
        for f in (res.ours, res.pyins):
            print(f"{f.name:<8} {f.steps_per_s:9.0f} {f.wall_s:7.2f} {f.cpu_s:7.2f} {f.pos_rms:10.3f} {f.pos_max:10.3f} "
                  f"{f.vel_rms:12.4f} {math.degrees(f.att_rms):12.4f} {f.outage_pos_max:13.3f}")
        print(f"speed ratio (ours / pyins, steps/s) {res.speed_ratio:.1f}; CPU ratio (pyins / ours) {res.cpu_ratio:.1f}")
        return 0
    if args.nav:
        res = bench_nav(duration=args.duration if args.duration != 30.0 else 60.0)
        if args.json:
            print(json.dumps(_jsonable(res.to_dict()), indent=2))
            return 0
        print(f"{'IMU Hz':>7} {'steps':>7} {'strapdown steps/s':>18} {'chain steps/s':>14} {'chain us/step':>14} "
              f"{'x real time':>11}")
        for r in res.rows:
            print(f"{r['imu_hz']:7.0f} {r['steps']:7d} {r['mechanisation_steps_per_s']:18.0f} "
                  f"{r['chain_steps_per_s']:14.0f} {r['chain_us_per_step']:14.0f} {r['real_time_factor']:11.1f}")
        print("In a closed-loop flight (B747RECOVER on its autopilot, JSBSim at 120 Hz; the two flights in turns, "
              "2 s at a time, CPU time; the trim and the model's load left out):")
        print(f"{'IMU Hz':>7} {'sim s':>6} {'CPU s without':>14} {'CPU s with':>11} {'added share':>12} "
              f"{'(p10-p90)':>10} {'us a step: plain':>17} {'log':>6} {'fix':>6} {'flown on it':>12} {'(p10-p90)':>10}")
        for r in res.in_loop:
            spread = f"{100.0 * r['share_p10']:.0f}-{100.0 * r['share_p90']:.0f}%"
            flown = f"{100.0 * r['flown_share_p10']:.0f}-{100.0 * r['flown_share_p90']:.0f}%"
            print(f"{r['imu_hz']:7.0f} {r['simulated_s']:6.0f} {r['cpu_without_s']:14.2f} {r['cpu_with_s']:11.2f} "
                  f"{100.0 * r['share']:11.0f}% {spread:>10} {r['plain_step_us']:17.1f} {r['log_step_us']:6.1f} "
                  f"{r['fix_step_us']:6.1f} {100.0 * r['flown_share']:11.0f}% {flown:>10}")
        print("added share: the Navigator beside the autopilot, against the flight without it; flown on it: the "
              "autopilot flying on its solution, against flying on the truth; us a step: the Navigator's steps in "
              "the interpreted loop")
        loops = sorted({r[k] for r in res.in_loop for k in ("loop", "flown_loop")})
        print(f"the flights' loop: {', '.join(loops)}")
        f = res.flown_ftc
        print(f"A fault-tolerant law flying on it ({f['scenario']} -p control={f['control']} -p nav=ins, "
              f"{f['simulated_s']:.0f} s simulated, {f['steps']} law steps): the chain "
              f"{f['navigation_cpu_s']:.2f} s of {f['cpu_s']:.2f} s CPU, {100.0 * f['share']:.1f}% of the rest of "
              f"the run (timed inside it: the wrapper's steps less the law's)")
        return 0

    if args.ftc:
        res = bench_ftc(duration=args.duration if args.duration != 30.0 else 200.0)
        if args.json:
            print(json.dumps(_jsonable(res.to_dict()), indent=2))
            return 0
        print(f"{'law':<9} {'scenario':<24} {'sim s':>6} {'wall s':>7} {'x real time':>11} "
              f"{'step median us':>14} {'p95 us':>7} {'max us':>7}")
        for r in res.rows:
            print(f"{r['law']:<9} {r['scenario']:<24} {r['simulated_s']:6.0f} {r['wall_s']:7.1f} "
                  f"{r['real_time_factor']:11.1f} {r['step_median_us']:14.0f} {r['step_p95_us']:7.0f} "
                  f"{r['step_max_us']:7.0f}")
        return 0
    if args.trim:
        tr = bench_trim(repeat=args.repeat or 20)
        if args.json:
            print(json.dumps(_jsonable(tr.to_dict()), indent=2))
            return 0
        print(f"{'vehicle':<11} {'condition':<50} {'ours':<9} {'median ms':>9} {'max ms':>7}  {'FGTrim, ours':<12} "
              f"{'FGTrim, bundled B747':<22}")
        for r in tr.rows:
            cond = ", ".join(f"{k}={v:.3g}" if isinstance(v, float) else f"{k}={v}" for k, v in r["condition"].items())
            anchor = f"{r['anchor_outcome']} {r['anchor_ms']:.1f} ms" if r.get("anchor") else "-"
            print(f"{r['vehicle']:<11} {cond[:50]:<50} {r['outcome']:<9} {r['median_ms']:9.1f} {r['max_ms']:7.1f}  "
                  f"{r['fgtrim'] or 'not tried':<12} {anchor:<22}")
        print("ours: our trim of the compiled model (CasADi), median and max of --repeat trims.")
        print("FGTrim, ours: JSBSim's own trim on the same XML. It cannot drive our models:")
        for name, why in FGTRIM_CANNOT.items():
            print(f"  {name}: {why}")
        print("FGTrim, bundled B747: JSBSim's trim on the B747 it ships, at the same airspeed, altitude, flaps and "
              "bank (its own weight): another airframe, so its speed and success compare, not its values.")
        print(tr.summary())
        return 0
    if args.campaign:
        from .campaign import get_campaign

        get_campaign(args.campaign)           # an unknown name is refused before anything runs
        res = bench_campaign(args.campaign, workers=(1, args.workers))
        if args.json:
            print(json.dumps(_jsonable(res), indent=2))
            return 0
        print(f"campaign {res['campaign']}, quick grid ({res['runs']} runs), each from an empty folder")
        for r in res["rows"]:
            print(f"  {r['workers']:3d} worker(s)  {r['wall_s']:8.1f} s wall  speed-up {r['speedup']:.2f}x")
        return 0
    if args.b747:
        res = bench_b747(repeat=args.repeat or 3)
        if args.json:
            print(json.dumps(_jsonable(res), indent=2))
            return 0
        print(f"B747RECOVER, {res['scenario']} ({res['steps']} JSBSim steps at 120 Hz, laws at 40 Hz; CPU time, "
              f"fastest of {res['repeat']} pairs):")
        print(f"  closed loop {res['closed_loop_us_per_step']:.1f} us a step, raw JSBSim {res['raw_us_per_step']:.1f} "
              f"us a step: ratio {res['ratio']:.2f} (loop: {res['loop']})")
        print(f"  the same in the interpreter {res['interpreted_us_per_step']:.1f} us a step: ratio "
              f"{res['interpreted_ratio']:.2f}")
        return 0
    if args.nmpc:
        res = bench_nmpc(duration=args.duration if args.duration != 30.0 else 10.0, estimate=not args.no_estimate)
        if args.json:
            print(json.dumps(_jsonable(res), indent=2))
            return 0
        what = "MHE update + NMPC solve (Problem 2)" if res["estimate"] else "NMPC solve (Problem 1)"
        print(f"Qball-X4 NMPC at {res['rate_hz']:g} Hz, horizon {res['horizon']}: {res['steps']} steps of {what}")
        print(f"  median {res['median_ms']:.1f} ms, p95 {res['p95_ms']:.1f} ms, max {res['max_ms']:.1f} ms; "
              f"solver succeeded {100 * res['solved_share']:.0f} %")
        return 0
    data = {}
    if args.scenarios is not None:
        from .scenarios import get_scenario

        names = None if args.scenarios == "all" else [n.strip() for n in args.scenarios.split(",") if n.strip()]
        for n in names or ():
            get_scenario(n)                   # refused before anything runs
        sc = bench_scenarios(names, figures=not args.no_figures)
        if not args.json:
            print(f"{'scenario':<28} {'cases':>5} {'sim s':>7} {'wall s':>7} {'x real time':>11} {'figures s':>9}  verdict")
            for r in sc.rows:
                rtf = "n/a" if r["real_time_factor"] is None else f"{r['real_time_factor']:.1f}"
                fig = "-" if r["figures_s"] is None else f"{r['figures_s']:.2f}"
                print(f"{r['scenario']:<28} {r['cases']:>5} {r['simulated_s']:7.1f} {r['wall_s']:7.1f} {rtf:>11} "
                      f"{fig:>9}  {'PASS' if r['passed'] else 'FAIL'}")
            print("x real time: simulated seconds over all the scenario's runs per wall second of the runs "
                  "(n/a: no JSBSim vehicle); figures s: drawing and writing its figures, apart")
            return 0
        data["scenarios"] = sc.rows
    res = bench(duration=args.duration)
    nmpc = bench_nmpc(duration=min(args.duration, 10.0))
    start = cli_start(("list",), repeat=3)
    if args.json:
        data = {**res.to_dict(), "nmpc_median_ms": nmpc["median_ms"], "nmpc_p95_ms": nmpc["p95_ms"],
                "nmpc_max_ms": nmpc["max_ms"], "nmpc_rate_hz": nmpc["rate_hz"], "cli_start_s": start, **data}
        print(json.dumps(_jsonable(data), indent=2))
    else:
        print(f"raw JSBSim            {res.raw_steps_per_s:10.0f} steps/s")
        print(f"closed loop (Simulation + baseline PID at 200 Hz)  {res.closed_loop_steps_per_s:10.0f} steps/s")
        print(f"ratio                 {res.ratio:10.2f}  (loop: {res.loop})")
        print(f"in the interpreter    {res.interpreted_steps_per_s:10.0f} steps/s, ratio {res.interpreted_ratio:.2f}")
        print(f"Simulation with no law (recorder, conditions)  {res.no_law_steps_per_s:10.0f} steps/s, ratio "
              f"{res.no_law_ratio:.2f}: the loop's ceiling")
        print(f"closed loop streaming to FlightGear at 60 Hz (nobody listening)  {res.streamed_steps_per_s:10.0f} "
              f"steps/s, {res.stream_ratio:.2f} of the closed loop")
        print(f"Qball-X4 NMPC step (MHE + solve) at {nmpc['rate_hz']:g} Hz: median {nmpc['median_ms']:.1f} ms, "
              f"p95 {nmpc['p95_ms']:.1f} ms, max {nmpc['max_ms']:.1f} ms ({nmpc['steps']} steps)")
        print(f"afcs list starts in  {start:10.2f} s (median of 3 fresh processes)")
    return 0


def _assignments(items, what, finite=True):
    """NAME=VALUE items as a dict; a name twice is bad input, and so (with `finite`) is NaN or inf."""
    out = {}
    for item in items or ():
        name, sep, value = item.partition("=")
        if not sep:
            raise _Usage(f"{what} {item!r}: expected NAME=VALUE")
        name = name.strip()
        if name in out:
            raise _Usage(f"{what} {name}: given twice")
        try:
            out[name] = float(value)
        except ValueError:
            raise _Usage(f"{what} {item!r}: {value!r} is not a number") from None
        if finite and not math.isfinite(out[name]):
            raise _Usage(f"{what} {item!r}: {value!r} is not finite")
    return out


def _condition(args, model):
    """A trim Condition from the command-line options (SI)."""
    from .model.trim import Condition, true_airspeed
    from .vehicles import get_vehicle

    v = get_vehicle(model.vehicle)
    speeds = [o for o in ("kcas", "tas", "mach") if getattr(args, o) is not None]
    if len(speeds) > 1:
        raise _Usage("give one of --kcas, --tas and --mach")
    if args.hover and speeds:
        raise _Usage(f"--hover takes no speed: leave out --{speeds[0]}")
    hover = args.hover or (not speeds and v.rotorcraft)
    if not hover and not speeds:
        raise _Usage(f"{model.vehicle} needs a speed: --kcas, --tas or --mach (or --hover)")
    alt = args.alt if args.alt is not None else (1.0 if hover else 500.0)
    tas = None
    if not hover:
        tas = (args.tas if args.tas is not None else
               true_airspeed(alt, kcas=args.kcas) if args.kcas is not None else true_airspeed(alt, mach=args.mach))
    params = _assignments(args.fail, "--fail", finite=False)    # the channel's range check names its range
    sets = _assignments(args.set, "--set")
    for name in params:
        var = model.variables.get(name)
        if var is None or var.role != "failure":
            chans = [n for n, v in model.variables.items() if v.role == "failure"]
            named = [n for n in chans if n.startswith("failures/")]
            more = len(chans) - len(named)
            known = ", ".join(named) + (f" and {more} actuator malfunctions (.../malfunction/...)" if more else "")
            raise _Usage(f"--fail {name}: not a failure channel of {model.vehicle} (other properties: --set); "
                         f"known: {known or 'none'}")
    fixed = {}
    for name, val in sets.items():
        if name in params:
            raise _Usage(f"--set {name}: already given with --fail")
        if name in model.inputs or name in model.states:
            fixed[name] = val
        elif name in model.params:
            params[name] = val
        else:
            raise _Usage(f"--set {name}: not an input, state or parameter of {model.vehicle}")
    rad = math.radians
    return Condition(airspeed=tas, altitude=alt, gamma=rad(args.gamma), hover=hover,
                     bank=None if args.bank is None else rad(args.bank),
                     sideslip=None if args.sideslip is None else rad(args.sideslip),
                     heading=rad(args.heading),
                     lat=None if args.lat is None else rad(args.lat),
                     lon=None if args.lon is None else rad(args.lon), params=params, fixed=fixed,
                     free_sideslip=args.free_sideslip)


def _load_model(args, inputs=None):
    from .model import load

    return load(args.vehicle, inputs=inputs, bare=getattr(args, "bare", False))


def _trim_or_fail(args, model):
    from .model import TrimError, trim

    try:
        return trim(model, _condition(args, model)), None
    except TrimError as exc:
        return None, exc


def cmd_envelope(args):
    """The envelope of each case (a weight, or the parameters as given), printed, and written with --out."""
    from .model import load
    from .model.envelope import EnvelopeSettings, flight_envelope, lateral_margins, with_controls
    from .model.trim import check_failures

    model = load(args.vehicle)
    with_controls(model, EnvelopeSettings())            # refuses a model without a wing, throttle, wheel, pedals
    params = _assignments(args.fail, "--fail", finite=False)
    for name in params:
        var = model.variables.get(name)
        if var is None or var.role != "failure":
            raise _Usage(f"--fail {name}: not a failure channel of {model.vehicle} (other parameters: --set)")
    for name, val in _assignments(args.set, "--set").items():
        if name in params:
            raise _Usage(f"--set {name}: already given with --fail")
        if name not in model.params:
            raise _Usage(f"--set {name}: not a parameter of {model.vehicle}")
        params[name] = val
    if args.flaps is not None:
        params["fcs/flap-cmd-deg"] = math.radians(args.flaps)
    check_failures(model, params)
    out = _output_dir(args.out, None) if args.out else None
    marks = {}
    if model.vehicle == "B747RECOVER":
        from .scenarios.recover import loading, rating_throttle

        marks = {"MCT": rating_throttle("mct", model), "TOGA": 1.0}
    levers = args.levers or ([round(marks["MCT"], 3), 0.9, 0.95, 1.0] if marks else [0.7, 0.8, 0.9, 1.0])
    if args.weight_t:
        if model.vehicle != "B747RECOVER":
            raise _Usage(f"--weight-t: {model.vehicle} has no loading model; set its mass with --set")
        cases = {f"{w:g} t before": {**loading(w * 1000.0, model=model), **params} for w in args.weight_t}
    else:
        cases = {"as given": params}
    if not args.json:
        print(f"{model.vehicle}: {len(cases)} case(s) at {args.alt:g} m, {args.kcas:g} KIAS ...", file=sys.stderr)
    env = flight_envelope(model, cases, args.alt, args.kcas, levers,
                          progress=None if args.json else lambda text: print(f"  {text}", file=sys.stderr))
    approach = {}
    if args.approach_deg is not None:
        speeds = args.approach_kcas or [args.kcas]
        for label, p in cases.items():
            pts = [(f"level {args.kcas:g} kt", lateral_margins(model, p, args.alt, args.kcas, 0.0))]
            for k in speeds:
                pts.append((f"{args.approach_deg:g} deg {k:g} kt",
                            lateral_margins(model, p, args.alt, k, -math.radians(args.approach_deg))))
            approach[label] = pts
    data = env.to_dict()
    data["summary"] = {c: env.summary(c) for c in env.cases}
    data["marks"] = marks
    if approach:
        data["approach"] = {c: [{"label": lab, **pt.to_dict()} for lab, pt in pts] for c, pts in approach.items()}
    if out is not None:
        from .plots.envelope import envelope_plot

        (out / "envelope.json").write_text(json.dumps(_jsonable(data), indent=2) + "\n")
        fig = envelope_plot(env, marks, approach or None,
                            title=f"{model.vehicle}: flight envelope, " + (", ".join(
                                f"{k[len('failures/'):]}" + ("" if v == 1 else f" {v:g}")
                                for k, v in params.items() if k.startswith("failures/")) or "intact"))
        fig.savefig(out / "envelope.png", dpi=110)
    if args.json:
        print(json.dumps(_jsonable(data), indent=2))
        return 0
    for c in env.cases:
        sm = env.summary(c)
        m = sm["mass_kg"]
        print(f"{c}: mass " + (f"{m / 1000:.1f} t" if m >= 1000 else f"{m:.1f} kg"))
        for lv, pt in zip(env.levers, env.cases[c]["climb"]):
            bound = [t for t in pt.limits if "search bound" in t]
            what = (f"climb {math.degrees(pt.gamma):+.2f} deg" + (f" ({'; '.join(bound)})" if bound else "")
                    if pt.feasible else f"no straight flight ({pt.reason})")
            print(f"  throttle <= {lv:.3f}: {what}")
        for key, name in (("min_control_speed", "minimum control speed"), ("min_level_speed", "minimum level speed")):
            pt = env.cases[c][key]
            print(f"  {name}: " + (f"{pt.kcas:.1f} KIAS ({'; '.join(pt.limits) or 'interior'})" if pt.feasible
                                   else f"none ({pt.reason})"))
        for key, name in (("bank_right", "right"), ("bank_left", "left")):
            pt = env.cases[c][key]
            print(f"  largest level turn {name}: " + (f"{math.degrees(pt.bank):+.1f} deg" if pt.feasible
                                                       else f"none ({pt.reason})"))
        for lab, pt in approach.get(c, []):
            if pt.feasible:
                thr = next(v for n, v in pt.inputs.items() if "throttle" in n)
                print(f"  {lab}: throttle {thr:.3f}, margins " +
                      ", ".join(f"{n.split('/')[-1]} {100 * m:.0f} %" for n, m in pt.margins.items()))
            else:
                print(f"  {lab}: none ({pt.reason})")
    if out is not None:
        print(f"-> {out}/envelope.json, {out}/envelope.png")
    return 0


def cmd_check(args):
    from .model import check

    res = check(args.vehicle, n=args.n, seed=args.seed)
    if args.json:
        print(json.dumps(_jsonable({k: (float(v) if isinstance(v, float) else v)
                                    for k, v in res.to_dict().items()}), indent=2, default=float))
    else:
        print(f"{res.vehicle}: {res.n} random states; forces and moments max relative difference "
              f"{res.max_relative_error:.2e}, max absolute {res.max_absolute_error:.2e} N|N m; "
              f"accelerations {res.max_acceleration_error:.2e} -> {'PASS' if res.passed else 'FAIL'}")
    return 0 if res.passed else 1


def cmd_trim(args):
    model = _load_model(args)
    res, err = _trim_or_fail(args, model)
    if err is not None:
        if args.json:
            print(json.dumps(_jsonable({"success": False, "reason": err.reason,
                                        "residuals": err.residuals}), indent=2))
        else:
            print(f"afcs: no trim: {err.reason}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(_jsonable(res.to_dict()), indent=2))
    else:
        print(f"{model.vehicle} trimmed by {res.solver} in {res.time_s * 1000:.1f} ms "
              f"(largest residual {max(abs(r) for r in res.residuals.values()):.1e})")
        for name, val in [*res.inputs.items(), *res.state.items()]:
            print(f"  {name:<40} {_si_text(name, val, model.variables[name].unit)}")
    return 0


def _si_text(name, value, unit):
    """An SI value with its unit, and beside it what an engineer reads: degrees for radians, the
    property's own unit where its name gives one (``fcs/ch47/collective-cm``: cm)."""
    text = f"{value: .6g} {unit}".rstrip()
    if unit in ("rad", "rad/s"):
        text += f"  ({math.degrees(value):.4g} {unit.replace('rad', 'deg')})"
    elif unit == "m" and name.endswith("-cm"):
        text += f"  ({100 * value:.4g} cm)"
    elif unit == "m" and name.endswith("-ft"):
        text += f"  ({value / 0.3048:.5g} ft)"
    return text


def _names(text, option="--states"):
    """Comma-separated names (None when the option is not given); an empty list, an empty name
    (``u,,w``) or a name given twice is bad input, not the default."""
    if text is None:
        return None
    names = [t.strip() for t in text.split(",")]
    if not any(names):
        raise _Usage(f"{option}: no names in {text!r}")
    if not all(names):
        raise _Usage(f"{option}: an empty name in {text!r}")
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise _Usage(f"{option}: {', '.join(twice)} given twice")
    return names


def cmd_linearize(args):
    import numpy as np

    from .model import linearize, modes

    inputs = _names(args.inputs, "--inputs")
    outputs, states = _names(args.outputs, "--outputs"), _names(args.states)
    model = _load_model(args)
    res, err = _trim_or_fail(args, model)
    if err is not None:
        print(f"afcs: no trim: {err.reason}", file=sys.stderr)
        return 1
    try:
        sys_ = linearize(res, inputs=inputs, outputs=outputs, states=states)
    except KeyError as exc:
        raise _Usage(str(exc)) from None
    ms = modes(sys_)
    if args.json:
        out = {"vehicle": model.vehicle, "states": list(sys_.state_labels), "inputs": list(sys_.input_labels),
               "outputs": list(sys_.output_labels), "A": np.asarray(sys_.A).tolist(),
               "B": np.asarray(sys_.B).tolist(), "C": np.asarray(sys_.C).tolist(),
               "D": np.asarray(sys_.D).tolist(), "modes": [m.to_dict() for m in ms],
               "trim": res.to_dict()}
        print(json.dumps(_jsonable(out), indent=2))
        return 0
    print(f"{model.vehicle}{' (bare airframe)' if model.bare else ''}: {len(sys_.state_labels)} states, "
          f"{len(sys_.input_labels)} inputs, {len(sys_.output_labels)} outputs")
    # the text report is the modes table (--modes asks for it explicitly)
    print(f"  {'eigenvalue':>24}  {'freq rad/s':>10}  {'damping':>8}  {'tau s':>9}  dominant states")
    for m in ms:
        ev = f"{m.eigenvalue.real:.4g}{m.eigenvalue.imag:+.4g}j"
        damp = "" if m.damping is None else f"{m.damping:.3f}"
        tau = "" if m.time_constant_s is None else f"{m.time_constant_s:.3g}"
        print(f"  {ev:>24}  {m.frequency_rad_s:10.4g}  {damp:>8}  {tau:>9}  {', '.join(m.dominant_states)}")
    return 0


def cmd_compare(args):
    """Runs side by side: parameters that differ, metrics, verdicts, and overlaid time histories."""
    from .assess.compare import compare_runs
    from .plots.compare import overlay_plot

    labels = [x.strip() for x in args.labels.split(",")] if args.labels else None
    comp = compare_runs(args.runs, labels)
    if args.signals:
        signals = [x.strip() for x in args.signals.split(",")]
        missing = [s for s in signals if s not in comp.common_signals]
        if missing or not all(signals):
            raise _Usage(f"--signals: {', '.join(missing) or 'an empty name'} not recorded by every run; "
                         f"common: {', '.join(comp.common_signals[:30])}")
    else:
        signals = comp.common_signals[:DEFAULT_COMPARE_SIGNALS]
    units = _signal_units(comp.runs[0].summary.get("scenario", ""))
    out = _run_dir(args.out, Path("out") / "compare", args.force)
    if signals:
        import matplotlib.pyplot as plt

        fig = overlay_plot(comp, signals, units)
        fig.savefig(out / "compare.png", dpi=110)
        plt.close(fig)
    (out / "comparison.json").write_text(json.dumps(_jsonable(comp.to_dict()), indent=2, default=str) + "\n")
    if args.json:
        print(json.dumps(_jsonable(comp.to_dict()), indent=2, default=str))
        return 0
    width = max([12] + [len(r.label) for r in comp.runs])
    head = "".join(f"{r.label:>{width + 2}}" for r in comp.runs)
    def table(title, df, fmt):
        if not len(df):
            return
        name_w = max(len(n) for n in df.index) + 2
        print(f"\n{title}\n{'':<{name_w}}{head}")
        for name, row in df.iterrows():
            print(f"{name:<{name_w}}" + "".join(f"{fmt(v):>{width + 2}}" for v in row))
    print("runs: " + ", ".join(f"{r.label} ({r.folder})" for r in comp.runs))
    table("parameters that differ", comp.parameters, lambda v: f"{v}")
    table("metrics (units in the names)", comp.metrics, lambda v: "-" if v != v else f"{v:.4g}")
    table("verdicts", comp.verdicts, lambda v: v or "-")
    print("\nstopped: " + "; ".join(f"{k}: {v}" for k, v in comp.reasons.items()))
    print(f"overlaid time histories of {', '.join(signals) or 'no common signal'}: {out}/compare.png")
    return 0


#: Signals overlaid by afcs compare unless --signals names them.
DEFAULT_COMPARE_SIGNALS = 8


def _signal_units(scenario_name):
    """Signal -> SI unit for the vehicle the scenario flies ({} if unknown)."""
    from .scenarios import SCENARIOS
    from .vehicles import get_vehicle

    if scenario_name not in SCENARIOS or not SCENARIOS[scenario_name].vehicle:
        return {}
    return {n: s.unit for n, s in get_vehicle(SCENARIOS[scenario_name].vehicle).all_signals.items()}


def cmd_demo(args):
    """The main job: the square fault-free and with the 18 % thrust loss, compared."""
    from .scenarios import get_scenario

    scenario = get_scenario("qballx4-square")
    base = _run_dir(args.out, "out/demo", args.force)
    rows = []
    for loss in (0.0, 0.18):
        progress = _Progress(label=f"qballx4-square, {100 * loss:.0f} % thrust loss")
        try:
            result = scenario.run(progress=progress, loss=loss)
        finally:
            progress.close()
        out = base / f"loss-{loss:.2f}"
        _write_result(scenario, result, out)
        rows.append((loss, result, out))
    from .assess.compare import compare_runs
    from .plots.compare import overlay_plot

    import matplotlib.pyplot as plt

    comp = compare_runs([out for _, _, out in rows], [f"{100 * loss:.0f} % thrust loss" for loss, _, _ in rows])
    fault_t = rows[1][1].parameters["fault_time"]
    fig = overlay_plot(comp, ["x", "y", "z", "phi", "theta", "rotor1.pwm"], _signal_units(scenario.name),
                       title=f"Qball-X4 square: fault-free against 18 % of total thrust lost at t = {fault_t:g} s",
                       events=[(fault_t, "18 % thrust lost (18 % run)")])
    fig.savefig(base / "compare.png", dpi=110)
    plt.close(fig)
    print("Qball-X4, 1 m square (book ch. 5 section 4.1), baseline cascaded PID; "
          f"the fault: {100 * rows[1][0]:.0f} % of total thrust lost at t = {fault_t:g} s\n")
    print(f"{'thrust loss':>12} {'RMS error':>10} {'horiz.':>8} {'vert.':>8} {'max err':>8} "
          f"{'min h':>7}  verdict  results")
    for loss, r, out in rows:
        m = r.metrics
        print(f"{100 * loss:>11.0f}% {100 * m['rms_error_m']:>8.1f}cm {100 * m['rms_error_horizontal_m']:>6.1f}cm "
              f"{100 * m['rms_error_vertical_m']:>6.1f}cm {100 * m['max_error_m']:>6.1f}cm {m['min_height_m']:>6.2f}m"
              f"  {'PASS' if r.passed else 'FAIL':<7}  {out}/")
    print(f"\nboth runs overlaid: {base}/compare.png; each run's page: report.html in its folder")
    return 0 if all(r.passed for _, r, _ in rows) else 1


def cmd_design(args):
    """QFT design of the lateral autopilot (book ch. 2): search, or re-check the shipped one."""
    import time

    from .design import lateral

    out = _output_dir(args.out, None) if args.out is not None else None
    t0 = time.time()
    if args.search:
        design = lateral.design_lateral()
    else:
        design = lateral.default_design()
    elapsed = time.time() - t0
    summary = design.summary()
    if args.write is not False:
        if not args.search:
            raise _Usage("--write needs --search (it writes what the search found)")
        print(f"wrote {lateral.save_design(design, args.write or lateral.SHIPPED)}")
    if out is not None:
        from .plots.qft import closed_loop_bode_plot, nichols_plot

        for loop in (design.beta, design.phi):
            figs = {f"nichols-{loop.name}.png": nichols_plot(loop.bounds, loop.controller, mu=design.settings.mu),
                    f"bode-{loop.name}.png": closed_loop_bode_plot(loop)}
            for name, fig in figs.items():
                fig.savefig(out / name, dpi=120)
        (out / "design.json").write_text(json.dumps(_jsonable(summary), indent=1, default=float))
    if args.json:
        print(json.dumps(_jsonable(summary), indent=2, default=float))
    else:
        print(f"lateral QFT design ({'searched' if args.search else 'shipped'}, {elapsed:.1f} s): "
              f"{'PASS' if design.passed else 'FAIL'}")
        for loop in (design.beta, design.phi):
            print(f"  loop {loop.name}: {loop.shaped.check}".replace("\n", "\n    "))
            print(f"    prefilter margin {loop.prefilter.margin_db:+.3f} dB")
        w = summary["verification"]["worst"]
        print(f"  linear 2x2 steps, worst over the {len(design.plants)} flight states: envelope "
              f"beta {w['beta_violation']:+.4f}, phi {w['phi_violation']:+.4f} (<= 0 inside, resolution 0.001); coupling "
              f"phi/beta_c {w['phi_per_beta_cmd']:.4f}, beta/phi_c {w['beta_per_phi_cmd']:.4f} rad/rad")
    return 0 if design.passed else 1


def cmd_tune(args):
    """Gain tuning by practical stability (book ch. 3) on the X15Glider."""
    import math

    from .campaign.glider_tuning import tune_glider

    out = _output_dir(args.out, None) if args.out is not None else None

    def progress(level, done, queued):
        if not args.json:
            print(f"  level {level}: {done} blocks done, {queued} to bisect", flush=True)

    box = None
    if args.box is not None:
        from .design.tuning import Box

        v = args.box
        if len(v) != 6:
            raise _Usage(f"--box: six numbers k1 lo,hi, k2s lo,hi, k3s lo,hi (SI), got {len(v)}")
        box = Box((v[0], v[2], v[4]), (v[1], v[3], v[5]))
    res = tune_glider(quick=args.quick, workers=args.workers, scheduler=args.scheduler, out=out, progress=progress,
                      domain=box, eta=args.eta, tolerance=args.tolerance)
    summary = res.to_dict()
    if out is not None:
        (out / "tuning.json").write_text(json.dumps(_jsonable(summary), indent=1, default=float))
        import matplotlib.pyplot as plt

        for name, fig in res.figures().items():
            fig.savefig(out / name, dpi=120)
            plt.close(fig)
    if args.json:
        print(json.dumps(_jsonable(summary), indent=2, default=float))
        return 0
    d = math.degrees
    print(f"glider-alpha: eta {summary['eta']:.2e} of the domain, {summary['blocks']} blocks, "
          f"{summary['simulations']} simulations, {summary['linearisations']} linearisations; approximated "
          f"{100 * summary['approximated']:.1f} % of the domain")
    for name, f in summary["tubes"].items():
        print(f"  {name} tube: inner {100 * f['inner']:.1f} %, outer {100 * f['outer']:.1f} % "
              f"(rejected {100 * f['rejected']:.1f} %, boundary {100 * f['boundary']:.1f} %)")
    nom = summary["nominal"]
    def meets(m):
        return ", ".join(f"{k} {'yes' if v else 'no'}" for k, v in m.items())

    print(f"  nominal gains {nom['gains']}: RMS alpha error {d(nom['rms_alpha']):.3f} deg, meets "
          f"{meets(nom['meets'])}; in JSBSim {d(nom['jsbsim_rms_alpha']):.3f} deg, {meets(nom['jsbsim_meets'])}")
    for name, sel in summary["selected"].items():
        print(f"  selected in the {name} tube's inner enclosure {[float(f'{g:.4g}') for g in sel['gains']]}: "
              f"RMS {d(sel['rms_alpha']):.3f} deg, meets {meets(sel['meets'])}; in JSBSim "
              f"{d(sel['jsbsim_rms_alpha']):.3f} deg, {meets(sel['jsbsim_meets'])}")
    for name, v in summary["validation"].items():
        print(f"  validation, {name}: {v['inner_meet']}/{v['inner_draws']} inner draws meet it, "
              f"{v['rejected_violate']}/{v['rejected_draws']} rejected draws violate it")
    t = summary["timings"]
    print(f"  {t['total_s']:.0f} s wall (approximation {t['approximation_s']:.0f} s) on {t['workers']} workers")
    return 0


def build_parser():
    p = _Parser(prog="afcs", description="AFCS Lab: flight control laws on JSBSim models")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    p.commands = sub.choices          # command name -> its parser (afcs run NAME --help)
    s = sub.add_parser("list", help="vehicles, scenarios and failure channels")
    s.add_argument("--json", action="store_true", help="one JSON object on stdout")
    s.set_defaults(func=cmd_list)
    s = sub.add_parser("show", help="one scenario, vehicle or campaign in full")
    s.add_argument("name")
    s.set_defaults(func=cmd_show)
    s = sub.add_parser("run", help="run a scenario")
    s.add_argument("scenario")
    s.add_argument("-p", "--param", action="append", metavar="NAME=VALUE", help="scenario parameter")
    s.add_argument("--out", metavar="DIR",
                   help="results folder (default: a new out/SCENARIO/STAMP, with out/SCENARIO/latest pointing at it)")
    s.add_argument("--force", action="store_true", help="replace the results in an --out folder that holds some")
    s.add_argument("--json", action="store_true", help="print metrics and verdicts as JSON")
    s.add_argument("--strict", action="store_true", help="exit 1 when a criterion fails")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.add_argument("--no-figures", action="store_true",
                   help="write the time histories, metrics and report but draw no figures (about 1 s saved)")
    s.add_argument("--fg", metavar="HOST:PORT", help="stream every run to FlightGear (FGNetFDM over UDP)")
    s.add_argument("--fg-rate", type=_number(0.0, 1000.0, "Hz", lo_open=True), default=60.0, metavar="HZ",
                   help="packets per simulated second (60)")
    s.add_argument("--fg-version", type=int, default=24, choices=(24, 25), help="FGNetFDM version (24)")
    s.add_argument("--realtime", action="store_true", help="pace the runs to the wall clock (with --fg)")
    s.set_defaults(func=cmd_run)
    s = sub.add_parser("fly", help="fly a scenario from FlightGear (pilot in the loop)")
    s.add_argument("scenario")
    s.add_argument("-p", "--param", action="append", metavar="NAME=VALUE", help="scenario parameter")
    s.add_argument("--fg", metavar="HOST:PORT", required=True, help="FlightGear's native-fdm input")
    s.add_argument("--ctrls", type=_number(0, 65535, integer=True), required=True, metavar="PORT",
                   help="port FlightGear sends its native-ctrls to (0: any free port)")
    s.add_argument("--listen", default="127.0.0.1", metavar="ADDR", help="address to listen on (127.0.0.1)")
    s.add_argument("--fg-rate", type=_number(0.0, 1000.0, "Hz", lo_open=True), default=60.0, metavar="HZ")
    s.add_argument("--fg-version", type=int, default=24, choices=(24, 25))
    s.add_argument("--out", metavar="DIR", help="results folder (default: a new out/fly-SCENARIO/STAMP)")
    s.add_argument("--force", action="store_true", help="replace the results in an --out folder that holds some")
    s.set_defaults(func=cmd_fly)
    s = sub.add_parser("compare", help="runs side by side: metrics, verdicts, overlaid time histories")
    s.add_argument("runs", nargs="+", metavar="DIR", help="run folders written by afcs run (two or more)")
    s.add_argument("--labels", metavar="A,B,...", help="names of the runs in tables and legends")
    s.add_argument("--signals", metavar="S1,S2,...",
                   help=f"signals to overlay (default: the first {DEFAULT_COMPARE_SIGNALS} every run recorded)")
    s.add_argument("--out", metavar="DIR", help="where compare.png and comparison.json go (default out/compare/STAMP)")
    s.add_argument("--force", action="store_true", help="replace what an --out folder holds")
    s.add_argument("--json", action="store_true", help="print the comparison as JSON")
    s.set_defaults(func=cmd_compare)
    s = sub.add_parser("bench", help="steps/s of raw JSBSim and of a closed-loop Simulation")
    s.add_argument("--json", action="store_true")
    s.add_argument("--duration", type=_number(0.0, 1e5, "s", lo_open=True), default=30.0,
                   help="simulated seconds per run")
    s.add_argument("--trim", action="store_true", help="trim speed and success over a grid, beside FGTrim")
    s.add_argument("--nav", action="store_true",
                   help="the navigation chain (afcs.nav): strapdown and loosely coupled EKF steps per second")
    s.add_argument("--pyins", action="store_true",
                   help="our loosely coupled EKF beside pyins's on the same IMU and GNSS data (pyins installed "
                        "from its source: docs/nav.md)")
    s.add_argument("--ftc", action="store_true",
                   help="RECOVER fault-tolerant laws: law step time and runs against real time (200 s runs)")
    s.add_argument("--repeat", type=_number(1, 10000, integer=True), default=None,
                   help="with --trim: trims per condition, median reported (default 20); with --b747: pairs of "
                        "runs, the fastest of each side kept (default 3); with --gym: runs of each env taking "
                        "turns, the fastest kept (default 3)")
    s.add_argument("--gym", action="store_true",
                   help="env steps/s of the Gymnasium environments (afcs.gym, direct and residual) against raw "
                        "JSBSim, beside gymnasium-jsbsim's at the same JSBSim rate if installed (--duration: "
                        "simulated s a run, default 30)")
    s.add_argument("--b747", action="store_true",
                   help="the B747RECOVER's closed loop (recover-nominal) against raw JSBSim from the same trim")
    s.add_argument("--nmpc", action="store_true",
                   help="the Qball-X4 NMPC's step time in the loop (median, p95, max; 10 s of qballx4-mpc-fault)")
    s.add_argument("--no-estimate", action="store_true", help="with --nmpc: Problem 1, the solve without the MHE")
    s.add_argument("--scenarios", nargs="?", const="all", metavar="A,B,...",
                   help="each scenario's real-time factor at its defaults (all, or those named), with the cost "
                        "of its figures apart")
    s.add_argument("--no-figures", action="store_true", help="with --scenarios: do not time the figures")
    s.add_argument("--campaign", metavar="NAME",
                   help="a campaign's quick grid on 1 worker and on --workers: the speed-up")
    s.add_argument("--workers", type=_number(1, 1024, integer=True), default=2,
                   help="with --campaign: the worker count to set beside one (2)")
    s.set_defaults(func=cmd_bench)
    s = sub.add_parser("campaign", help="a scenario sweep on Dask, streamed to Parquet, resumable")
    s.add_argument("name")
    s.add_argument("--out", metavar="DIR", help="results folder (default out/campaign/NAME)")
    s.add_argument("--workers", type=_number(1, 1024, integer=True),
                   help="LocalCluster worker processes (default: the CPUs)")
    s.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask scheduler instead")
    s.add_argument("--quick", action="store_true", help="the campaign's small grid")
    s.add_argument("--retry-failed", action="store_true",
                   help="run again the stored runs that raised an error (not those that failed a criterion)")
    s.add_argument("--reuse-stale", action="store_true",
                   help="keep the stored runs another version of the code made (by default they run again)")
    s.add_argument("--json", action="store_true")
    s.add_argument("--no-progress", action="store_true")
    s.set_defaults(func=cmd_campaign)
    s = sub.add_parser("demo", help="the main job: qballx4-square with and without the fault")
    s.add_argument("--out", metavar="DIR", help="results folder (default: a new out/demo/STAMP, out/demo/latest)")
    s.add_argument("--force", action="store_true", help="replace the results in an --out folder that holds some")
    s.set_defaults(func=cmd_demo)

    s = sub.add_parser("design", help="QFT lateral autopilot of the small UAV (book ch. 2)")
    s.add_argument("what", choices=["lateral"])
    s.add_argument("--search", action="store_true", help="run the QFT search (about 70 s) instead of re-checking "
                                                         "the shipped coefficients")
    s.add_argument("--write", metavar="PATH", nargs="?", const=None, default=False,
                   help="with --search: write the coefficients (default: the shipped file)")
    s.add_argument("--out", metavar="DIR", help="write design.json and the Nichols and Bode figures there")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_design)

    s = sub.add_parser("tune", help="gain tuning by practical stability on the re-entry glider (book ch. 3)")
    s.add_argument("what", choices=["glider-alpha"])
    s.add_argument("--quick", action="store_true", help="two bisection levels (eta 8^-2) instead of three")
    s.add_argument("--workers", type=_number(1, 256, integer=True), help="Dask worker processes (default: the CPUs)")
    s.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler instead of a local cluster")
    s.add_argument("--out", metavar="DIR", help="keep the partition there (a run resumes from it), tuning.json "
                                                "and the figures")
    s.add_argument("--eta", type=_number(0.0, 1.0, lo_open=True), help="resolution: the smallest block's volume, "
                   "a fraction of the gain box (default 8^-3, --quick 8^-2)")
    s.add_argument("--box", type=_numbers(-1e9, 1e9), metavar="LO,HI,LO,HI,LO,HI",
                   help="the gain box, k1 (1/s), k2s (m s/kg), k3s (kg/(s m)); default the chapter's, about the "
                   "nominal gains")
    s.add_argument("--tolerance", type=_number(0.0, 100.0, lo_open=True), default=1.0,
                   help="approximation error allowed, in the error weights (default 1)")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_tune)

    s = sub.add_parser("check", help="JSBSim against the compiled CasADi model at random states")
    s.add_argument("vehicle")
    s.add_argument("--n", type=_number(1, 100000, integer=True), default=20, help="number of random states")
    s.add_argument("--seed", type=_number(0, 2**32 - 1, integer=True), default=0)
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=cmd_check)

    s = sub.add_parser("envelope", help="flight envelope of an intact or failed aircraft on the compiled model")
    s.add_argument("vehicle")
    s.add_argument("--fail", action="append", metavar="CHANNEL=VALUE", help="failure channel (SI)")
    s.add_argument("--set", action="append", metavar="PARAMETER=VALUE", help="model parameter (SI)")
    s.add_argument("--weight-t", type=_numbers(100.0, 1000.0, "t"), metavar="W,W,...",
                   help="all-up weights before the failure, t, one case each (B747RECOVER)")
    s.add_argument("--alt", type=_number(0.0, 15000.0, "m"), default=1981.2, help="height, m (1981.2: 6,500 ft)")
    s.add_argument("--kcas", type=_number(0.0, 1000.0, "kt", lo_open=True), default=260.0,
                   help="speed of the climbs and turns, kt")
    s.add_argument("--levers", type=_numbers(0.0, 1.0), help="throttle limits of the climb curves, increasing, "
                   "the last also of the speeds and turns (default: MCT to TOGA)")
    s.add_argument("--flaps", type=_number(0.0, 40.0, "deg"), help="flap setting, deg")
    s.add_argument("--approach-deg", type=_number(0.0, 10.0, "deg"), metavar="DEG",
                   help="also a straight descent at this angle: throttle and lateral margins against level "
                   "flight at --kcas")
    s.add_argument("--approach-kcas", type=_numbers(0.0, 1000.0, "kt"), metavar="KT,KT",
                   help="speeds of that descent, kt (default: --kcas)")
    s.add_argument("--out", metavar="DIR", help="write envelope.json and envelope.png there")
    s.add_argument("--json", action="store_true", help="one JSON object on stdout")
    s.set_defaults(func=cmd_envelope)

    for name, func, helptext in (("trim", cmd_trim, "trim a vehicle on the compiled model"),
                                 ("linearize", cmd_linearize, "exact linear model and modes at a trim")):
        s = sub.add_parser(name, help=helptext)
        s.add_argument("vehicle")
        s.add_argument("--alt", type=_number(-500.0, 100000.0, "m"),
                       help="height above the ellipsoid, m (1 m hover, 500 m flight)")
        s.add_argument("--kcas", type=_number(0.0, 2000.0, "kt", lo_open=True), help="calibrated airspeed, kt")
        s.add_argument("--tas", type=_number(0.0, 3000.0, "m/s", lo_open=True), help="true airspeed, m/s")
        s.add_argument("--mach", type=_number(0.0, 10.0, lo_open=True), help="Mach number")
        s.add_argument("--gamma", type=_number(-90.0, 90.0, "deg"), default=0.0, help="flight-path angle, deg")
        s.add_argument("--bank", type=_number(-89.0, 89.0, "deg"), help="bank angle of a coordinated turn, deg")
        s.add_argument("--sideslip", type=_number(-90.0, 90.0, "deg"), help="sideslip of a steady sideslip, deg")
        s.add_argument("--heading", type=_number(-360.0, 360.0, "deg"), default=0.0, help="true heading, deg")
        s.add_argument("--lat", type=_number(-90.0, 90.0, "deg"), help="geodetic latitude, deg")
        s.add_argument("--lon", type=_number(-180.0, 360.0, "deg"), help="longitude, deg")
        s.add_argument("--hover", action="store_true", help="hover (rotorcraft)")
        s.add_argument("--free-sideslip", action="store_true",
                       help="straight flight with sideslip and bank free (hold one more input with --set)")
        s.add_argument("--fail", action="append", metavar="CHANNEL=VALUE", help="failure channel (SI)")
        s.add_argument("--set", action="append", metavar="PROPERTY=VALUE",
                       help="parameter (mass, wind...) or input held fixed (SI)")
        s.add_argument("--bare", action="store_true", help="leave out the flight-control systems")
        s.add_argument("--json", action="store_true")
        if name == "linearize":
            s.add_argument("--inputs", help="comma-separated inputs (default: the vehicle's controls)")
            s.add_argument("--outputs", help="comma-separated outputs (default: the states)")
            s.add_argument("--states", help="comma-separated states to keep (default: all)")
            s.add_argument("--modes", action="store_true", help="print the modes (the default text output)")
        s.set_defaults(func=func)
    return p


def _refuse_empty_values(parser, args):
    """``--opt=--`` reaches argparse's namespace as ``[]``, past the option's type (a CPython quirk):
    bad input like any other value that is not one."""
    options = {}
    stack = [parser]
    while stack:
        for action in stack.pop()._actions:
            if isinstance(action, argparse._SubParsersAction):
                stack.extend(action.choices.values())
            elif action.option_strings:
                options.setdefault(action.dest, action.option_strings[-1])
    for dest, value in vars(args).items():
        if isinstance(value, list) and (value == [] or any(v == [] for v in value)):
            raise _Usage(f"{options.get(dest, dest)}: '--' is not a value")


def _scenario_help(parser, argv):
    """``afcs run NAME --help`` (or fly): the command's options, then the scenario in full (afcs show)."""
    if len(argv) < 3 or argv[0] not in ("run", "fly") or not {"-h", "--help"} & set(argv):
        return None
    from .scenarios import SCENARIOS

    names = [a for a in argv[1:] if a in SCENARIOS]
    if not names:
        return None
    parser.commands[argv[0]].print_help()
    print()
    return _show_scenario(SCENARIOS[names[0]], {c["name"]: c for c in _campaign_listing()})


def main(argv=None):
    """Entry point of the ``afcs`` command; returns the exit status."""
    try:
        parser = build_parser()
        argv = sys.argv[1:] if argv is None else list(argv)
        shown = _scenario_help(parser, argv)
        if shown is not None:
            return shown
        args = parser.parse_args(argv)
        _refuse_empty_values(parser, args)
        return args.func(args)
    except _Usage as exc:
        print(f"afcs: {exc}", file=sys.stderr)
        return 2
    except AfcsError as exc:
        print(f"afcs: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("afcs: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # a defect of ours: one line, and the whole traceback in a file
        import tempfile
        import traceback

        fd, path = tempfile.mkstemp(prefix="afcs-traceback-", suffix=".txt")
        with os.fdopen(fd, "w") as f:
            f.write(f"afcs {' '.join(sys.argv[1:] if argv is None else argv)}\n")
            traceback.print_exc(file=f)
        first = str(exc).splitlines()[0] if str(exc) else ""
        print(f"afcs: internal error, {type(exc).__name__}: {first} (traceback in {path})", file=sys.stderr)
        return INTERNAL_ERROR


if __name__ == "__main__":
    sys.exit(main())
