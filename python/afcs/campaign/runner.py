"""The campaign runner (see :mod:`afcs.campaign`)."""

from __future__ import annotations

import functools
import hashlib
import itertools
import json
import os
import time
import traceback
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import AfcsError, UnknownNameError

if TYPE_CHECKING:           # pandas is imported where a table is built
    import pandas


@dataclass(frozen=True)
class Campaign:
    """A scenario and the parameter sets to run it with.

    Parameters
    ----------
    name : str
    scenario : str
        Scenario name (``afcs list``).
    grid : dict
        Parameter -> sequence of values; the runs are their product.
    quick : dict
        A small grid of the same parameters for ``--quick``.
    description : str
    extra : tuple of dict
        Runs besides the grid's (not in ``--quick``).
    timeseries : tuple of str
        Columns of each run's time history to keep, in
        ``DIR/timeseries/<key>.parquet`` (for figures over runs).
    sample : callable, optional
        ``sample(quick) -> list of dict``: runs drawn instead of a grid (a
        Monte Carlo campaign); the draws must be seeded, so that the same
        campaign always has the same runs and a re-run resumes.
    """

    name: str
    scenario: str
    grid: dict
    quick: dict = field(default_factory=dict)
    description: str = ""
    extra: tuple = ()
    timeseries: tuple = ()
    sample: object = None

    def runs(self, quick=False):
        """The parameter dicts of the runs, in a fixed order.

        A grid may hold the key ``scenario``: the runs then span scenarios
        (one campaign over several failures). `extra` runs (dicts) are added
        after the grid's, except for ``--quick``.
        """
        if self.sample is not None:
            return [dict(p) for p in self.sample(quick)]
        grid = self.quick if quick and self.quick else self.grid
        keys = list(grid)
        out = [dict(zip(keys, values)) for values in itertools.product(*(grid[k] for k in keys))]
        if not quick:
            out += [dict(p) for p in self.extra]
        return out


def run_key(scenario, params):
    """Stable name of one run: a hash of the scenario and its parameters."""
    text = json.dumps({"scenario": scenario, "params": params}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


#: Distributions whose versions a run's results depend on, beside the package's code and models.
CODE_DEPENDENCIES = ("jsbsim", "numpy", "scipy", "casadi", "daqp", "numba", "control")


def tree_hash(parts):
    """A 16-hex hash of the files matching each ``(folder, pattern)`` of `parts` (recursively): which part,
    their paths in their folder and their contents (line ends as ``\\n``), not their times. Hidden files
    and folders (an editor's lock or backup) and what is not a regular file are left out; the order is the
    paths' own, whatever the file system's."""
    h = hashlib.sha1()
    for i, (base, pattern) in enumerate(parts):
        base = Path(base)
        files = {f.relative_to(base).as_posix(): f for f in base.rglob(pattern)}
        for rel in sorted(files):
            f = files[rel]
            if any(p.startswith(".") for p in rel.split("/")) or not f.is_file():
                continue
            h.update(f"{i}:{rel}\0".encode())
            h.update(f.read_bytes().replace(b"\r\n", b"\n"))
            h.update(b"\0")
    return h.hexdigest()[:16]


@functools.lru_cache(maxsize=None)
def code_version():
    """What a run's results depend on besides its parameters, as a 16-hex hash: the package's Python
    source and data (``*.py``, ``*.json``), the JSBSim root's models and scripts (the XML of
    ``aircraft``, ``engine``, ``systems`` and ``scripts``) and the versions of
    :data:`CODE_DEPENDENCIES`. Stored with each run (its ``code``): a campaign runs again the stored
    runs another version made (:func:`run_campaign`). Computed once a process (a few tens of ms)."""
    from importlib import metadata

    from ..root import jsbsim_root

    root, pkg = Path(jsbsim_root()), Path(__file__).resolve().parent.parent
    parts = [(pkg, "*.py"), (pkg, "*.json"), *((root / d, "*.xml") for d in ("aircraft", "engine", "systems",
                                                                              "scripts"))]
    versions = []
    for dist in CODE_DEPENDENCIES:
        try:
            versions.append(f"{dist}={metadata.version(dist)}")
        except metadata.PackageNotFoundError:
            versions.append(f"{dist}=-")
    return hashlib.sha1(f"{tree_hash(parts)} {' '.join(versions)}".encode()).hexdigest()[:16]


def _split(camp, params):
    """Scenario and parameters of one run (a grid may name the scenario)."""
    params = dict(params)
    return params.pop("scenario", camp.scenario), params


def _run_one(scenario, params, columns=()):
    """One run on a worker: a flat dict of parameters, metrics and outcome (errors kept).

    With `columns`, also the time history's columns (a DataFrame, or None).
    """
    from ..scenarios import get_scenario

    t0 = time.perf_counter()
    row = {f"param.{k}": v for k, v in params.items()}
    row.update(scenario=scenario, key=run_key(scenario, params), code="")
    ts = None
    try:
        row["code"] = code_version()
        res = get_scenario(scenario).run(**params)
        row.update({f"metric.{k}": float(v) for k, v in res.metrics.items()})
        row.update(reason=res.reason, passed=bool(res.passed), error="")
        if columns:
            df = res.timeseries
            ts = df[[c for c in columns if c in df.columns]].copy()
    except Exception as exc:  # a failed run is a result too
        row.update(reason="error", passed=False,
                   error=f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}")
    row["wall_s"] = time.perf_counter() - t0
    return (row, ts) if columns else row


@dataclass
class CampaignResult:
    """What :func:`run_campaign` did.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per run: ``param.*``, ``metric.*``, ``scenario``, ``key``,
        ``code`` (:func:`code_version`), ``reason``, ``passed``, ``error``,
        ``wall_s``.
    ran, skipped : int
        Runs done now, and found stored.
    errored, failed_criteria : int
        Of all the table's runs: those that raised (``error`` set), and
        those that ran but failed a criterion.
    wall_s : float
        Wall time of this call, s.
    workers : int
    unreadable : int
        Stored run files that did not read and were run again.
    stale : int
        Of the runs done now, those stored before by another version of the code
        (:func:`code_version`).
    lost : int
        Runs whose worker died (killed, out of memory) more than
        ``resubmit`` times: not stored, so the next call runs them.
    resubmitted : int
        Runs submitted again because their worker died.
    """

    table: pandas.DataFrame
    ran: int
    skipped: int
    errored: int
    failed_criteria: int
    wall_s: float
    workers: int
    unreadable: int = 0
    lost: int = 0
    resubmitted: int = 0
    stale: int = 0

    def to_dict(self):
        return {"runs": len(self.table), "ran": self.ran, "skipped": self.skipped, "errored": self.errored,
                "failed_criteria": self.failed_criteria, "unreadable": self.unreadable, "stale": self.stale,
                "lost": self.lost, "resubmitted": self.resubmitted, "wall_s": self.wall_s, "workers": self.workers}


def _write_parquet(df, path):
    """Write `df` to `path` whole or not at all: a temporary name, then an atomic rename."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        df.to_parquet(tmp, index=False)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def _raised(table):
    """Rows of a run table whose run raised (its ``error`` set), as a boolean Series."""
    import pandas as pd

    if "error" not in table:
        return pd.Series(False, index=table.index)
    return table["error"].fillna("").astype(str).str.len().gt(0)


def _stored(store, retry_failed, code=None):
    """Keys of the stored runs to keep: each file read whole; one that does not read is dropped.

    Returns ``(keys, unreadable, stale)``; with `retry_failed` the runs that raised
    are dropped too (run again). With `code`, a run stored by another version of the code (or before
    runs carried one) is stale: its key is in `stale`, not in `keys`, and its file stays until the run
    again replaces it.
    """
    import pandas as pd

    keys, unreadable, stale = set(), 0, set()
    for f in sorted(store.glob("*.parquet")):
        try:
            row = pd.read_parquet(f)
        except Exception as exc:  # a truncated or foreign file: run it again
            warnings.warn(f"campaign: stored run {f.name} does not read ({type(exc).__name__}); running it again",
                          RuntimeWarning, stacklevel=3)
            f.unlink()
            unreadable += 1
            continue
        if retry_failed and _raised(row).any():
            f.unlink()
            continue
        if code is not None and ("code" not in row or not (row["code"] == code).all()):
            stale.add(f.stem)
            continue
        keys.add(f.stem)
    return keys, unreadable, stale


class CampaignError(AfcsError):
    """A campaign that cannot run: its scheduler unreachable, its folder unusable."""


def open_client(workers=None, scheduler=None, scheduler_timeout=10.0):
    """A Dask client ``(client, cluster)``: on a running scheduler (cluster None), or on a LocalCluster of
    `workers` processes (default: the CPU count) that the caller closes after the client.

    Raises
    ------
    CampaignError
        If the scheduler cannot be reached within `scheduler_timeout` s.
    """
    from dask.distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=scheduler_timeout), None
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise CampaignError(f"Dask scheduler {scheduler!r}: cannot connect ({first})") from None
    n = workers or os.cpu_count() or 1
    # the dashboard on a free port: two campaigns at once must not fight over 8787
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0")
    return Client(cluster), cluster


def run_campaign(campaign, out, workers=None, scheduler=None, quick=False, progress=True, runs=None,
                 retry_failed=False, scheduler_timeout=10.0, resubmit=2, reuse_stale=False):
    """Run a campaign's missing runs on Dask and gather all results.

    Parameters
    ----------
    campaign : Campaign or str
    out : path-like
        Results folder (``runs/`` one Parquet file per run, ``results.parquet``).
    workers : int, optional
        Worker processes of the LocalCluster (default: the CPU count).
    scheduler : str, optional
        Address of a running Dask scheduler to use instead.
    scheduler_timeout : float
        How long to try to reach it, s (CampaignError after).
    quick : bool
        Run the campaign's small grid.
    progress : bool
        Show a progress bar.
    runs : list of dict, optional
        Explicit parameter sets (instead of the campaign's grid).
    retry_failed : bool
        Run again the stored runs that raised (not those that failed a
        criterion: those are results).
    resubmit : int
        How many times a run whose worker died is submitted again (after
        Dask's own rescheduling gave up). A run lost beyond that is not
        stored, with a RuntimeWarning: the next call runs it.
    reuse_stale : bool
        Keep the stored runs another version of the code made (:func:`code_version`); by default they
        run again. A run whose worker runs another version than this process is stored with its
        version, with a RuntimeWarning.

    Returns
    -------
    CampaignResult
    """
    import pandas as pd
    from dask.distributed import as_completed

    camp = get_campaign(campaign) if isinstance(campaign, str) else campaign
    out = Path(out)
    store = out / "runs"
    store.mkdir(parents=True, exist_ok=True)
    todo_all = runs if runs is not None else camp.runs(quick)
    keys = {run_key(*_split(camp, p)): p for p in todo_all}
    if camp.timeseries:
        (out / "timeseries").mkdir(parents=True, exist_ok=True)
    code = code_version()
    done, unreadable, stale = _stored(store, retry_failed, None if reuse_stale else code)
    todo = [(k, p) for k, p in keys.items() if k not in done]
    stale &= set(keys)
    n_stale = len(stale)            # less those not run again (lost), below
    t0 = time.perf_counter()
    ran = lost = resubmitted = foreign = 0
    n_workers = 0
    if todo:
        client, cluster = open_client(workers, scheduler, scheduler_timeout)
        try:
            n_workers = len(client.scheduler_info()["workers"])
            def submit(k, attempt=0):
                fut = client.submit(_run_one, *_split(camp, keys[k]), tuple(camp.timeseries),
                                    key=f"{camp.name}-{k}-{attempt}", pure=False)
                owner[fut.key] = (k, attempt)
                return fut

            owner = {}
            futures = [submit(k) for k, _ in todo]
            bar = None
            if progress:
                from tqdm import tqdm

                bar = tqdm(total=len(futures), desc=camp.name, unit="run")
            queue = as_completed(futures)
            for fut in queue:
                ts = None
                k, attempt = owner.pop(fut.key)
                try:
                    row = fut.result()
                    if camp.timeseries:
                        row, ts = row
                except Exception as exc:  # noqa: BLE001 - _run_one keeps a run's own errors: its worker died
                    # not a result of the run: submit it again, or leave it for the next call
                    if attempt < resubmit:
                        resubmitted += 1
                        queue.add(submit(k, attempt + 1))
                    else:
                        lost += 1
                        warnings.warn(f"campaign: run {k} lost its worker {attempt + 1} times "
                                      f"({type(exc).__name__}); not stored, the next campaign runs it",
                                      RuntimeWarning, stacklevel=2)
                    continue
                if ts is not None:
                    _write_parquet(ts, out / "timeseries" / f"{row['key']}.parquet")
                # the run's record last: it is what marks the run done
                _write_parquet(pd.DataFrame([row]), store / f"{row['key']}.parquet")
                stale.discard(row["key"])
                foreign += row.get("code") != code
                ran += 1
                if bar is not None:
                    bar.update(1)
            if bar is not None:
                bar.close()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    n_stale -= len(stale)
    if foreign:
        then = "kept by a campaign with reuse_stale" if reuse_stale else \
            "the next campaign runs them again (with the same workers, again: keep them with reuse_stale)"
        warnings.warn(f"campaign: {foreign} runs came from workers running another version of the code than "
                      f"this process ({code}): stored with theirs; {then}", RuntimeWarning, stacklevel=2)
    # a stale run not run again (its worker lost) is no result of this code: left out of the table
    files = [store / f"{k}.parquet" for k in keys if k not in stale and (store / f"{k}.parquet").is_file()]
    table = pd.concat([pd.read_parquet(f) for f in files], ignore_index=True) if files else pd.DataFrame()
    errored = failed_criteria = 0
    if not table.empty:
        _write_parquet(table, out / "results.parquet")
        err = _raised(table)
        errored = int(err.sum())
        failed_criteria = int((~err & ~table["passed"].astype(bool)).sum())
    elif (out / "results.parquet").exists():
        # no run of this campaign is stored (none yet, or only stale ones): no gathered table either
        (out / "results.parquet").unlink()
    return CampaignResult(table, ran, len(keys) - len(todo), errored, failed_criteria, time.perf_counter() - t0,
                          n_workers, unreadable, lost, resubmitted, n_stale)


#: Columns of a RECOVER run kept for the comparison figures.
_RECOVER_COLUMNS = ("t", "phase", "h", "height_cmd", "vcas", "speed_cmd", "phi", "beta", "nz", "along_m", "cross_m",
                    "loc_dev", "gs_dev", "hdot")
_RECOVER = ("recover-nominal", "recover-rudder-runaway", "recover-stabiliser-runaway", "recover-elevator-jam",
            "recover-aileron-stuck", "recover-flight1862", "recover-vertical-tail-loss")

#: The Monte Carlo clearance's failures (the five the fault-tolerant laws must hold, and the lost fin).
_MONTECARLO_FAILURES = ("recover-rudder-runaway", "recover-stabiliser-runaway", "recover-elevator-jam",
                        "recover-aileron-stuck", "recover-flight1862", "recover-vertical-tail-loss")
#: Ranges of the drawn conditions (uniform but the turbulence): the failure time after the start (s),
#: the weight before it (t, the issue's 250-340), the payload's fore share (the CG), the approach's steady
#: wind (m/s, from any direction) and its turbulence.
MONTECARLO_RANGES = {"fault_time": (15.0, 35.0), "weight_t": (250.0, 340.0), "cg_fore": (0.3, 0.7),
                     "wind_mps": (0.0, 10.0), "wind_from_deg": (0.0, 360.0)}
MONTECARLO_TURBULENCE = {"none": 0.4, "light": 0.4, "moderate": 0.2}
MONTECARLO_DRAWS, MONTECARLO_SEED = 20, 1862


def montecarlo_conditions(i, seed=MONTECARLO_SEED):
    """The conditions of draw `i`: its own generator, ``numpy.random.default_rng([seed, i])``.

    The same draw flies every law and failure (common random numbers: the laws are compared on the
    same conditions), and the sensor and turbulence seeds are the draw's number.

    Examples
    --------
    >>> montecarlo_conditions(3) == montecarlo_conditions(3)
    True
    """
    import numpy as np

    rng = np.random.default_rng([seed, i])
    out = {k: round(float(rng.uniform(*r)), 3) for k, r in MONTECARLO_RANGES.items()}
    levels = list(MONTECARLO_TURBULENCE)
    out["turbulence"] = levels[int(rng.choice(len(levels), p=list(MONTECARLO_TURBULENCE.values())))]
    out["turbulence_seed"] = i
    return out


def _montecarlo_runs(quick, draws=None):
    """Every failure and law at each draw's conditions; --quick: two failures, two laws, one draw."""
    failures = _MONTECARLO_FAILURES[-2:] if quick else _MONTECARLO_FAILURES
    laws = ("baseline", "andi") if quick else ("baseline", "andi", "indi")
    n = 1 if quick else (draws or MONTECARLO_DRAWS)
    runs = []
    for i in range(n):
        cond = montecarlo_conditions(i)
        for f in failures:
            for law in laws:
                # the sensors' seed only for the laws that fly on sensors (the baseline refuses it)
                runs.append({"scenario": f, "control": law, **cond, **({"seed": i} if law != "baseline" else {})})
    return runs


#: The navigations of the threshold-dispersion campaign: the truth, and the INS on two grades.
NAVIGATIONS = ("truth", "tactical", "consumer")


def _navigation_runs(quick, draws=None):
    """recover-nominal at each Monte Carlo draw's conditions (no failure time: nothing fails), once per
    navigation, the draw's number seeding the INS; --quick: one draw, truth and tactical."""
    n = 1 if quick else (draws or MONTECARLO_DRAWS)
    navs = NAVIGATIONS[:2] if quick else NAVIGATIONS
    runs = []
    for i in range(n):
        cond = {k: v for k, v in montecarlo_conditions(i).items() if k != "fault_time"}
        for nav in navs:
            extra = {"nav": "truth"} if nav == "truth" else {"nav": "ins", "nav_imu": nav, "nav_seed": i}
            runs.append({**cond, **extra})
    return runs


CAMPAIGNS = {c.name: c for c in (
    Campaign(
        name="recover-ftc",
        scenario="recover-nominal",
        description="RECOVER failures against the laws (book ch. 7): baseline, adaptive NDI and incremental NDI, "
                    "the fault-tolerant laws at sensor seeds 0-2; the comparison table and a figure per failure",
        grid={"scenario": list(_RECOVER), "control": ["andi", "indi"], "seed": [0, 1, 2]},
        quick={"scenario": list(_RECOVER), "control": ["baseline", "andi", "indi"]},
        extra=tuple({"scenario": s, "control": "baseline"} for s in _RECOVER),
        timeseries=_RECOVER_COLUMNS,
    ),
    Campaign(
        name="recover-montecarlo",
        scenario="recover-flight1862",
        description="Monte Carlo clearance of the RECOVER laws (book ch. 7): six failures x baseline, ANDI, INDI "
                    f"at {MONTECARLO_DRAWS} seeded draws (failure time 15-35 s, weight 250-340 t, payload fore "
                    "share 0.3-0.7, approach wind 0-10 m/s from any direction, turbulence none/light/moderate "
                    "0.4/0.4/0.2, sensor seed); success rates with 95 % Wilson intervals",
        grid={"draw": list(range(MONTECARLO_DRAWS)), "scenario": list(_MONTECARLO_FAILURES),
              "control": ["baseline", "andi", "indi"]},
        sample=_montecarlo_runs,
        timeseries=("t", "along_m", "cross_m", "h"),
    ),
    Campaign(
        name="recover-piloted",
        scenario="recover-flight1862",
        description="RECOVER flown by the crossover-model pilot (book ch. 7's piloted campaign): alone on the "
                    "controls against through adaptive and incremental NDI (rate command, attitude hold), every "
                    "failure; the comparison table and a figure per failure",
        grid={"scenario": list(_RECOVER), "control": ["baseline", "andi", "indi"], "pilot": ["model"]},
        quick={"scenario": ["recover-rudder-runaway"], "control": ["baseline", "andi"], "pilot": ["model"]},
        timeseries=_RECOVER_COLUMNS,
    ),
    Campaign(
        name="recover-navigation",
        scenario="recover-nominal",
        description="threshold dispersion flown on the truth against the GNSS-aided INS (book ch. 1 in the loop): "
                    f"the RECOVER profile at {MONTECARLO_DRAWS} seeded Monte Carlo draws (weight, CG, wind, "
                    "turbulence) on the truth and on tactical and consumer INS, paired by draw",
        grid={"draw": list(range(MONTECARLO_DRAWS)), "navigation": list(NAVIGATIONS)},
        sample=_navigation_runs,
        timeseries=("t", "along_m", "cross_m", "h"),
    ),
    Campaign(
        name="ins-montecarlo",
        scenario="ins-flight",
        description="consistency of the navigation filters on JSBSim's truth (book ch. 1): ins-flight at seeds "
                    "0-19 with the loosely coupled EKF and UKF and the tightly coupled EKF, mean NEES at three "
                    "times and the NIS of every fix against their chi-square intervals",
        grid={"coupling": ["loose"], "estimator": ["ekf", "ukf"], "seed": list(range(20))},
        quick={"coupling": ["loose"], "seed": [0, 1]},
        extra=tuple({"coupling": "tight", "seed": i} for i in range(20)),
    ),
    Campaign(
        name="ch47-envelope",
        scenario="ch47-cable-failure",
        description="safety envelopes of book ch. 6 Figs 12-13: 10-100 kt x 2/6/10 t x two/three points "
                    "x reaction 0/1/2 s x PID/AFCS, front hook failure",
        grid={"speed_kt": [float(v) for v in range(10, 101, 10)], "load_kg": [2000.0, 6000.0, 10000.0],
              "suspension": [2, 3], "reaction_s": [0.0, 1.0, 2.0], "control": ["pid", "afcs"]},
        quick={"speed_kt": [30.0, 70.0], "load_kg": [2000.0, 10000.0], "suspension": [2],
               "reaction_s": [1.0], "control": ["pid", "afcs"]},
    ),
)}


def get_campaign(name):
    """The campaign called `name` (UnknownNameError if none)."""
    try:
        return CAMPAIGNS[name]
    except KeyError:
        raise UnknownNameError("campaign", name, sorted(CAMPAIGNS)) from None


__all__ = ["CAMPAIGNS", "Campaign", "CampaignError", "CampaignResult", "MONTECARLO_RANGES", "get_campaign",
           "montecarlo_conditions", "run_campaign", "run_key"]
