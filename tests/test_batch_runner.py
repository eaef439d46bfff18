"""The batch runner on a real LocalCluster of 2 worker processes, with stand-in stages
(tests/batch_standins.py) that fail, crash, or kill their worker on purpose."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import batch_standins as sb
import dask
import pytest

from hhtsim.batch.cluster import client_info, open_client
from hhtsim.batch.results import RESULTS_NAME, read_rows
from hhtsim.batch.runner import run_batch
from hhtsim.batch.schema import row_problems
from hhtsim.batch.stages import BatchSettings
from hhtsim.errors import HHTSimError
from hhtsim.io.jsonio import read_json

SETTINGS = BatchSettings(render="none")


@pytest.fixture(scope="module")
def client():
    with open_client(workers=2, memory_per_worker=2 * 10**9) as (c, info):
        assert info.n_workers == 2 and info.kind == "local"
        # the bound each worker's nanny enforces, as the scheduler reports it
        assert client_info(c).memory_per_worker == 2 * 10**9
        threads = c.run(lambda: [__import__("os").environ.get(k) for k in ("NUMBA_NUM_THREADS", "LP_NUM_THREADS")])
        assert list(threads.values()) == [["1", "1"], ["1", "1"]]
        yield c


def _run(client, out, names, **kw):
    return run_batch(sb.jobs(out, names), SETTINGS, out, pipeline=sb.PIPELINE, client=client,
                     progress=False, **kw)


def test_failing_scenarios_become_error_rows_and_the_others_finish(client, tmp_path):
    names = ["aa", "bad1", "bbb", "crash1", "flaky1", "cccc", "dd"]
    outcome = _run(client, tmp_path, names, retries=1)
    rows = {r["scenario"]: r for r in outcome.rows}
    assert list(rows) == names  # job order, every one present
    assert {n: r["status"] for n, r in rows.items()} == {
        "aa": "pass", "bad1": "error", "bbb": "fail", "crash1": "error", "flaky1": "pass",
        "cccc": "pass", "dd": "pass"}
    bad = rows["bad1"]["error"]
    assert bad["stage"] == "load" and bad["kind"] == "ScenarioError"
    assert "\n" not in bad["message"] and "unknown key 'gian'" in bad["message"]
    assert rows["crash1"]["error"] == {"stage": "work", "kind": "RuntimeError", "message": "disk on fire"}
    runs = sb.executions(tmp_path)
    assert runs.count("crash1") == 2  # an unexpected error is retried (retries=1), then reported
    assert runs.count("flaky1") == 2 and "bad1" not in runs  # a scenario's own error: not retried
    assert outcome.exit_status == 2 and outcome.counts == {"pass": 4, "fail": 1, "error": 2}
    assert len({r["worker"] for r in outcome.rows if r["worker"]}) == 2  # both workers worked
    lines = read_rows(tmp_path / RESULTS_NAME)
    assert sorted(r["scenario"] for r in lines) == sorted(names)
    assert read_json(tmp_path / "scenarios" / "bad1" / "result.json")["status"] == "error"
    assert rows["aa"]["outputs"]["result"] == "scenarios/aa/result.json"
    assert set(rows["aa"]["timings_s"]) == {"load", "work", "summarise"}
    summary = (tmp_path / "summary.csv").read_text().splitlines()
    header = summary[0].split(",")
    assert header[:9] == ["scenario", "status", "verdict", "penalty [1]", "blend_verdict", "blend_penalty [1]",
                          "repaired", "failures", "param:index"]
    assert header[-6:] == ["incidents", "error", "stage_time [s]", "wall_time [s]", "worker", "path"]
    assert "skate_ratio [fraction]" in header and "cache_misses [count]" in header
    assert len(summary) == 1 + len(names)
    for r in outcome.rows:  # every row, pass or error, has the documented keys and types
        assert row_problems(r) == [], (r["scenario"], row_problems(r))
        if r["scenario"] != "crash1":  # a crash's row is made on the client: no run facts
            assert r["wall_s"] >= sum(r["timings_s"].values()) - 1e-6 and r["started_at"]
    assert rows["bad1"]["failures"] is None and rows["bad1"]["metrics"] is None
    # one task per scenario: work and its files stay on one worker, in a folder renamed when done
    assert (tmp_path / "scenarios" / "aa" / "work.txt").read_text() == "aa\n"
    assert rows["aa"]["outputs"]["work"] == "scenarios/aa/work.txt"
    assert not (tmp_path / "scenarios" / ".partial").exists()


def test_exit_status_fail_without_errors(client, tmp_path):
    outcome = _run(client, tmp_path, ["aa", "bbb"])
    assert outcome.exit_status == 1
    assert _run(client, tmp_path / "2", ["aa", "cc"]).exit_status == 0


def test_worker_killed_mid_task_is_retried_and_the_batch_completes(client, tmp_path):
    names = ["kill1", "aa", "bb", "cc"]
    said = []
    outcome = _run(client, tmp_path, names, retries=0, log=said.append)  # a dead worker is no retry
    assert [r["status"] for r in outcome.rows] == ["fail", "pass", "pass", "pass"]  # by name length
    killed_pid = int((tmp_path / "inputs" / "kill1.killed").read_text())
    row = outcome.rows[0]
    assert row["pid"] != killed_pid  # finished by another (or the restarted) worker process
    assert sb.executions(tmp_path).count("kill1") == 2
    # the death is an incident of the row, said on the client, with the stage it happened in
    (death,) = row["incidents"]
    assert death["kind"] == "worker-died" and death["stage"] == "work" and f"(pid {killed_pid})" in death["message"]
    assert said == [f"kill1: worker-died: {death['message']}"]
    assert all(not r["incidents"] for r in outcome.rows[1:])
    assert not (tmp_path / "scenarios" / ".partial").exists()


def test_a_task_that_keeps_killing_workers_becomes_an_error_row(tmp_path):
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        outcome = run_batch(sb.jobs(tmp_path, ["killall1", "aa"]), SETTINGS, tmp_path, pipeline=sb.PIPELINE,
                            workers=2, memory_per_worker=10**9, progress=False)
    kill, ok = outcome.rows
    assert kill["status"] == "error" and kill["error"]["kind"] == "KilledWorker"
    assert kill["error"]["stage"] == "work" and "memory per worker: 1.0 GB" in kill["error"]["message"]
    assert "died 1 times in a row" in kill["error"]["message"] and kill["incidents"][0]["kind"] == "worker-died"
    assert ok["status"] == "pass" and outcome.exit_status == 2


def test_interrupt_keeps_finished_rows_and_resume_runs_only_the_rest(client, tmp_path):
    names = [f"s{i}" for i in range(6)]
    seen = []

    def stop_after_two(row):
        seen.append(row["scenario"])
        if len(seen) == 2:
            raise KeyboardInterrupt

    first = _run(client, tmp_path, names, on_row=stop_after_two)
    # the rows of tasks that had finished when it stopped are kept too (their folders are there)
    assert first.interrupted and len(first.rows) == len(seen) >= 2 and first.n_missing == 6 - len(seen)
    assert [r["scenario"] for r in read_rows(tmp_path / RESULTS_NAME)] == seen
    assert (tmp_path / "summary.csv").read_text().count("\n") == 1 + len(seen)
    assert "interrupted: " + f"{len(seen)} of 6 finished" in (tmp_path / "report.html").read_text()
    with pytest.raises(HHTSimError, match="--resume"):
        _run(client, tmp_path, names)
    done_before = set(sb.executions(tmp_path))
    second = _run(client, tmp_path, names, resume=True)
    assert not second.interrupted and second.n_skipped == len(seen)
    assert [r["scenario"] for r in second.rows] == names
    ran_again = sb.executions(tmp_path)
    assert all(ran_again.count(n) == 1 for n in seen)  # finished ones were not run again
    assert set(ran_again) == set(names) and done_before >= set(seen)


def test_resume_reruns_errors_and_changed_files(client, tmp_path):
    _run(client, tmp_path, ["bad1", "aa", "bb"])
    jobs = sb.jobs(tmp_path, ["bad1", "aa", "bb"])
    jobs[2] = type(jobs[2])(jobs[2].name, jobs[2].path, "changed", jobs[2].out_dir)
    outcome = run_batch(jobs, SETTINGS, tmp_path, pipeline=sb.PIPELINE, client=client, progress=False,
                        resume=True)
    assert outcome.n_skipped == 1 and outcome.n_run == 2  # bad1 again (errors re-run), bb (changed)
    assert [r["sha256"] for r in outcome.rows] == ["sha-bad1", "sha-aa", "changed"]
    assert len(read_rows(tmp_path / RESULTS_NAME)) == 5  # nothing rewritten, only appended


def _tree(root: Path) -> dict:
    return {str(p.relative_to(root)): (p.stat().st_size, p.stat().st_mtime_ns) for p in root.rglob("*")}


def test_ctrl_c_in_a_terminal_keeps_partial_results(client, tmp_path):
    """SIGINT to the whole process group, as a terminal's Ctrl-C does: the workers ignore it,
    the client keeps every finished row, writes the summary and exits 130; resume finishes."""
    env = dict(os.environ, STANDIN_SLEEP="0.6", HHTSIM_PROGRESS="0")
    proc = subprocess.Popen([sys.executable, str(Path(sb.__file__)), str(tmp_path), "8"], env=env,
                            start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    results = tmp_path / RESULTS_NAME
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if results.exists() and results.read_text().count("\n") >= 2:
            break
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    kept = read_rows(results)
    assert 2 <= len(kept) < 8 and f"rows={len(kept)} interrupted=True" in out
    assert (tmp_path / "summary.csv").read_text().count("\n") == 1 + len(kept)
    # once the client has exited nothing more is written, and no scenario folder lacks its row
    before = _tree(tmp_path)
    time.sleep(1.5)  # over two stand-in stages' sleep: a task still running would have written
    assert _tree(tmp_path) == before
    assert sorted(p.name for p in (tmp_path / "scenarios").iterdir()) == sorted(r["scenario"] for r in kept)
    names = [f"s{i:02d}" for i in range(8)]
    outcome = _run(client, tmp_path, names, resume=True)
    assert outcome.n_skipped == len(kept) and [r["scenario"] for r in outcome.rows] == names
    assert {r["scenario"] for r in read_rows(results)} == set(names)


@pytest.fixture
def running_cluster(tmp_path):
    """A `dask scheduler` and a `dask worker` as separate processes on loopback, as a user
    would start them (README), torn down afterwards."""
    sched_file = tmp_path / "scheduler.json"
    # the stand-in stages must import there, as a user's code would be installed on a cluster
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(Path(sb.__file__).parent),
                                                       os.environ.get("PYTHONPATH", "")]))
    procs = [subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--scheduler-file", str(sched_file), "--dashboard-address", "127.0.0.1:0"],
                              env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 30
        address = None
        while address is None and time.monotonic() < deadline:
            try:
                address = read_json(sched_file)["address"]
            except (OSError, ValueError):  # not there yet, or being written
                time.sleep(0.05)
        procs.append(subprocess.Popen([sys.executable, "-m", "dask", "worker", address, "--nworkers", "2",
                                       "--nthreads", "1", "--memory-limit", "1GB", "--no-dashboard"],
                                      env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()


def test_batch_on_a_running_cluster(running_cluster, tmp_path):
    outcome = run_batch(sb.jobs(tmp_path, ["aa", "bad1", "bbb"]), SETTINGS, tmp_path, pipeline=sb.PIPELINE,
                        scheduler=running_cluster, connect_timeout_s=30, progress=False)
    assert outcome.cluster.kind == "remote" and outcome.cluster.address == running_cluster
    assert outcome.cluster.memory_per_worker == 10**9
    assert [r["status"] for r in outcome.rows] == ["pass", "error", "fail"], [r["error"] for r in outcome.rows]
    from distributed import Client

    with Client(running_cluster) as c:  # external workers got the local cluster's one-thread numba
        threads = c.run(lambda: (__import__("os").environ.get("NUMBA_NUM_THREADS"),
                                 __import__("numba").config.NUMBA_NUM_THREADS))
    assert list(threads.values()) == [("1", 1), ("1", 1)]


def test_workers_confirm_what_the_batch_needs_before_any_scenario(client, tmp_path):
    jobs = sb.jobs(tmp_path, ["aa", "bb"])
    Path(jobs[1].path).unlink()
    with pytest.raises(HHTSimError, match=r"worker tcp://\S+ cannot read 1 of the 2 scenario files \(e\.g\. "
                                          r".*bb\.toml\); put them in a folder every worker sees"):
        run_batch(jobs, SETTINGS, tmp_path, pipeline=sb.PIPELINE, client=client, progress=False)
    assert not sb.executions(tmp_path)  # nothing ran
    with pytest.raises(HHTSimError, match=r"does not see --data /no/such/root; mount the data root"):
        run_batch(sb.jobs(tmp_path / "b", ["aa"]), BatchSettings(data_root="/no/such/root", render="none"),
                  tmp_path / "b", pipeline=sb.PIPELINE, client=client, progress=False)


def test_a_worker_with_another_cache_or_outdir_is_named(tmp_path):
    """What a worker on another machine would see (its own folders of the same names)."""
    from hhtsim.batch.cluster import _worker_check, cache_token

    (tmp_path / "cache").mkdir()
    token = cache_token(tmp_path / "cache")
    assert cache_token(tmp_path / "cache") == token  # the marker is made once
    marker = tmp_path / ".hhtsim-run-x"
    marker.write_text("run x")
    ok = _worker_check(None, [], str(tmp_path / "cache"), token, str(tmp_path), str(marker), "run x")
    assert ok["problems"] == []
    other = _worker_check(None, [], str(tmp_path / "cache"), "another", str(tmp_path), str(marker), "run y")
    assert other["problems"][0].startswith(f"sees another --cache {tmp_path / 'cache'} than this client")
    assert other["problems"][1].startswith(f"does not see OUTDIR {tmp_path} of this client")


def test_results_folder_of_another_batch_needs_resume(tmp_path):
    (tmp_path / RESULTS_NAME).write_text('{"scenario": "x"}\n')
    with pytest.raises(HHTSimError, match=r"holds the results of an earlier batch.*--resume"):
        run_batch(sb.jobs(tmp_path, ["aa"]), SETTINGS, tmp_path, pipeline=sb.PIPELINE, progress=False)


def test_tasks_left_running_on_a_remote_cluster_after_ctrl_c_keep_nothing(running_cluster, tmp_path):
    """The remote workers outlive the client: a task still running stops at its next stage,
    removes its partial folder and renames nothing, so a resume cannot race it."""
    names = [f"s{i}" for i in range(6)]

    def stop_at_once(row):
        deadline = time.monotonic() + 10
        while len(sb.executions(tmp_path)) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)  # until another scenario is in its work stage
        raise KeyboardInterrupt

    first = run_batch(sb.jobs(tmp_path, names), SETTINGS, tmp_path, pipeline=sb.PIPELINE, scheduler=running_cluster,
                      connect_timeout_s=30, progress=False, on_row=stop_at_once)
    assert first.interrupted and 1 <= len(first.rows) < len(names)
    deadline = time.monotonic() + 10
    partial = tmp_path / "scenarios" / ".partial"
    while time.monotonic() < deadline and partial.exists() and any(partial.iterdir()):
        time.sleep(0.1)
    time.sleep(0.5)
    assert not partial.exists() or not any(partial.iterdir())
    folders = sorted(p.name for p in (tmp_path / "scenarios").iterdir() if p.name != ".partial")
    assert folders == sorted(r["scenario"] for r in read_rows(tmp_path / RESULTS_NAME))  # each with its row
    assert len(sb.executions(tmp_path)) >= 2  # another scenario was running when the client left
