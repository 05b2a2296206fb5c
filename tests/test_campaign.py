"""Campaigns on a Dask LocalCluster: results stream to Parquet, a re-run resumes at once."""

import pandas as pd

from afcs.campaign import get_campaign, run_campaign
from afcs.campaign.runner import run_key

RUNS = [{"speed_kt": 30.0, "load_kg": 2000.0, "suspension": 2, "reaction_s": 1.0, "control": "pid"},
        {"speed_kt": 30.0, "load_kg": 2000.0, "suspension": 4, "reaction_s": 1.0, "control": "pid"}]


def test_small_campaign_runs_records_failures_and_resumes(tmp_path):
    first = run_campaign("ch47-envelope", tmp_path, workers=2, runs=RUNS, progress=False)
    # the good run fails its ADS-33 criteria (every ch47-envelope run does: docs/campaigns.md), the other raised
    assert (first.ran, first.skipped, first.errored, first.failed_criteria) == (2, 0, 1, 1)
    t = first.table.set_index("key")
    good, bad = (run_key("ch47-cable-failure", r) for r in RUNS)
    assert t.loc[good, "reason"] == "completed" and t.loc[good, "metric.peak_pitch_rate_deg_s"] > 0
    assert t.loc[bad, "reason"] == "error" and "suspension" in t.loc[bad, "error"]
    assert (tmp_path / "runs" / f"{good}.parquet").is_file()
    stored = pd.read_parquet(tmp_path / "results.parquet")
    assert len(stored) == 2
    again = run_campaign("ch47-envelope", tmp_path, workers=2, runs=RUNS, progress=False)
    assert (again.ran, again.skipped, again.workers) == (0, 2, 0)      # nothing recomputed: no cluster
    assert again.table.set_index("key").loc[good, "metric.peak_pitch_rate_deg_s"] == \
        t.loc[good, "metric.peak_pitch_rate_deg_s"]


def test_envelope_grid_is_the_chapters():
    c = get_campaign("ch47-envelope")
    runs = c.runs()
    assert len(runs) == 10 * 3 * 2 * 3 * 2
    assert {r["speed_kt"] for r in runs} == {float(v) for v in range(10, 101, 10)}
    assert len(c.runs(quick=True)) == 8


def test_a_truncated_run_file_runs_again_and_errors_retry_on_request(tmp_path):
    """A kill or a full disk mid-write leaves a file that does not read: the next campaign warns and
    runs it again, and the table equals a clean run's; runs that raised run again with retry_failed."""
    import functools

    import pytest
    from dask.distributed import LocalCluster

    # short runs (the Qball-X4 square; a loss beyond its range raises in the worker), one cluster for
    # the campaigns below (each would otherwise start its own)
    runs = [{"scenario": "qballx4-square", "loss": 0.1}, {"scenario": "qballx4-square", "loss": 1.5}]
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        run = functools.partial(run_campaign, "ch47-envelope", tmp_path, runs=runs, progress=False,
                                scheduler=cluster.scheduler_address)
        first = run()
        good, bad = (run_key("qballx4-square", {"loss": r["loss"]}) for r in runs)
        assert first.table.set_index("key").loc[bad, "reason"] == "error"
        f = tmp_path / "runs" / f"{good}.parquet"
        data = f.read_bytes()
        f.write_bytes(data[: len(data) // 2])                  # truncated
        with pytest.warns(RuntimeWarning, match="does not read"):
            again = run()
        assert (again.ran, again.skipped, again.unreadable) == (1, 1, 1)
        cols = ["reason", "passed", "metric.rms_error_m"]
        clean = first.table.set_index("key").sort_index()
        assert again.table.set_index("key").sort_index()[cols].equals(clean[cols])
        assert not list((tmp_path / "runs").glob(".*.tmp"))    # no temporary left behind
        # the run that raised is stored as a result; retry_failed runs it again (and it raises again)
        kept = run()
        assert (kept.ran, kept.errored) == (0, 1)
        retried = run(retry_failed=True)
        assert (retried.ran, retried.skipped, retried.errored) == (1, 1, 1)
        assert retried.table.set_index("key").loc[bad, "reason"] == "error"


def test_the_summary_separates_runs_that_raised_from_runs_that_failed_their_criteria(tmp_path, capsys):
    from afcs.campaign.runner import code_version
    from afcs.cli import main

    camp = get_campaign("ch47-envelope")
    keys = [run_key(camp.scenario, r) for r in camp.runs(quick=True)]
    store = tmp_path / "runs"
    store.mkdir()
    # eight stored runs: one failed its criteria, one raised
    for k, (passed, error) in zip(keys, [(False, ""), (True, ""), (False, "ValueError: x")] + [(True, "")] * 5):
        pd.DataFrame([{"key": k, "scenario": camp.scenario, "reason": "error" if error else "completed",
                       "passed": passed, "error": error, "code": code_version()}]).to_parquet(store / f"{k}.parquet",
                                                                                            index=False)
    assert main(["campaign", "ch47-envelope", "--quick", "--out", str(tmp_path), "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "8 stored; 1 errored, 1 failed their criteria" in out, out


def test_an_unreachable_scheduler_is_a_named_error_in_bounded_time(tmp_path):
    import pytest

    from afcs.campaign import CampaignError

    with pytest.raises(CampaignError, match="cannot connect"):
        run_campaign("ch47-envelope", tmp_path, runs=RUNS, progress=False, scheduler="tcp://127.0.0.1:1",
                     scheduler_timeout=1.0)


#: Short runs for the fault injection: the Qball-X4 square at four thrust losses, 255 s flown each (about
#: 0.8 s in compiled segments: long enough that a worker killed 0.3 s into a run is killed inside it; the
#: 39 s of legs of 6 s took 0.13 s, and a run ended before the kill)
QUICK = [{"scenario": "qballx4-square", "loss": loss, "leg_time": 60.0} for loss in (0.0, 0.1, 0.15, 0.2)]
_COLS = ["reason", "passed", "metric.rms_error_m", "metric.min_height_m"]


def _table(res):
    return res.table.set_index("key").sort_index()[_COLS]


def test_fault_injection_a_killed_worker_or_client_costs_no_result(tmp_path):
    """Kill a worker mid-run (with Dask's own retries off, so the campaign's resubmission is what saves
    it), kill the whole client process mid-campaign, and the final table equals a clean run's."""
    import os
    import signal
    import subprocess
    import sys
    import threading
    import time

    import dask
    from dask.distributed import Client, LocalCluster

    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster:
        addr = cluster.scheduler_address
        clean = run_campaign("ch47-envelope", tmp_path / "clean", runs=QUICK, progress=False, scheduler=addr)
        assert clean.ran == 4 and clean.errored == 0

        # a worker killed while it runs
        killed = []
        with Client(addr) as watcher:
            def kill_a_busy_worker():
                deadline = time.time() + 60
                while time.time() < deadline and not killed:
                    busy = [w for w, tasks in watcher.processing().items() if tasks]
                    if busy:
                        pid = watcher.run(os.getpid, workers=[busy[0]])[busy[0]]
                        time.sleep(0.3)                         # inside its run
                        # still running it (on a loaded machine a run may end meanwhile: then wait for the
                        # next, or no run is lost and nothing is resubmitted)
                        if watcher.processing().get(busy[0]):
                            os.kill(pid, signal.SIGKILL)
                            killed.append(pid)
                    time.sleep(0.05)

            killer = threading.Thread(target=kill_a_busy_worker)
            killer.start()
            hit = run_campaign("ch47-envelope", tmp_path / "worker", runs=QUICK, progress=False, scheduler=addr)
            killer.join()
        assert killed and hit.resubmitted >= 1 and hit.lost == 0
        assert _table(hit).equals(_table(clean))

        # the client killed (the whole process group, as a machine that goes down), then run again
        out = tmp_path / "client"
        code = (f"from afcs.campaign import run_campaign; run_campaign('ch47-envelope', {str(out)!r}, "
                f"runs={QUICK!r}, progress=False, workers=1)")
        proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            deadline = time.time() + 120
            while time.time() < deadline and not list((out / "runs").glob("*.parquet")):
                time.sleep(0.05)
        finally:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
        stored = len(list((out / "runs").glob("*.parquet")))
        assert 1 <= stored < 4                                   # killed mid-campaign
        again = run_campaign("ch47-envelope", out, runs=QUICK, progress=False, scheduler=addr)
        assert (again.skipped, again.ran) == (stored, 4 - stored)
        assert _table(again).equals(_table(clean))
        assert not list((out / "runs").glob(".*.tmp"))


def test_stored_runs_of_another_code_version_run_again_unless_kept(tmp_path):
    """A stored run carries the code version that made it; one from another version (or from before runs
    carried one) is run again, or kept on request."""
    from afcs.campaign.runner import code_version

    bad = [RUNS[1]]                         # raises at once: cheap, and stored like any result
    key = run_key("ch47-cable-failure", RUNS[1])
    first = run_campaign("ch47-envelope", tmp_path, workers=1, runs=bad, progress=False)
    assert first.table["code"].tolist() == [code_version()]
    f = tmp_path / "runs" / f"{key}.parquet"

    def store(code):
        row = pd.read_parquet(f)
        if code is None:
            row = row.drop(columns="code")
        else:
            row["code"] = code
        row.to_parquet(f, index=False)

    store("0" * 16)
    kept = run_campaign("ch47-envelope", tmp_path, runs=bad, progress=False, reuse_stale=True)
    assert (kept.ran, kept.skipped, kept.stale) == (0, 1, 0) and kept.table["code"].tolist() == ["0" * 16]
    for old in ("0" * 16, None):
        store(old)
        again = run_campaign("ch47-envelope", tmp_path, workers=1, runs=bad, progress=False)
        assert (again.ran, again.skipped, again.stale) == (1, 0, 1)
        assert again.table["code"].tolist() == [code_version()]
        assert pd.read_parquet(f)["code"].tolist() == [code_version()]


def test_the_code_version_follows_contents_not_times(tmp_path):
    import os

    from afcs.campaign.runner import tree_hash

    (tmp_path / "m").mkdir()
    (tmp_path / "m" / "a.py").write_text("x = 1\n")
    (tmp_path / "b.xml").write_text("<a/>")
    parts = [(tmp_path, "*.py"), (tmp_path, "*.xml")]
    h = tree_hash(parts)
    os.utime(tmp_path / "m" / "a.py", (1.0, 1.0))
    assert tree_hash(parts) == h                                      # touched: the same
    (tmp_path / "m" / "a.py").write_text("x = 2\n")
    assert tree_hash(parts) != h                                      # edited
    (tmp_path / "m" / "a.py").write_text("x = 1\n")
    assert tree_hash(parts) == h
    (tmp_path / "m" / "a.py").write_bytes(b"x = 1\r\n")
    assert tree_hash(parts) == h                                      # a CRLF checkout of the same
    (tmp_path / "m" / ".#a.py").symlink_to(tmp_path / "nowhere")      # an editor's lock: a broken link
    (tmp_path / ".cache").mkdir()
    (tmp_path / ".cache" / "d.py").write_text("y = 1\n")
    assert tree_hash(parts) == h                                      # hidden: left out
    (tmp_path / "m" / "a.py").rename(tmp_path / "m" / "c.py")
    assert tree_hash(parts) != h                                      # moved
    assert tree_hash(parts[::-1]) != tree_hash(parts)                 # each part counts as itself
