"""Run many scenarios on dask.distributed: one task per scenario.

:func:`run_batch` first has every worker confirm what the batch needs
(:func:`hhtsim.batch.cluster.check_workers`), then submits one task per scenario
(:func:`hhtsim.batch.task.run_scenario`): all stages of a :class:`Pipeline` (the real one:
:func:`hhtsim.batch.pipeline.default_pipeline`) run in order on one worker, so the motions and
decompositions stay where they were computed and only the row comes back. The client appends
the row to ``results.jsonl`` at once and writes ``scenarios/<name>/result.json``;
``summary.csv`` and ``report.html`` are rebuilt from all rows at the end, also after Ctrl-C
(the report then says how many scenarios finished).

Scenarios are submitted longest first (:mod:`hhtsim.batch.costs`: the seconds an earlier batch
measured, else the seconds of motion each works on), so the batch does not end on one worker
running a long scenario while the others wait, and in a window (twice the worker threads), so
the memory held in the cluster does not grow with the size of the batch.

Fault tolerance:

- a scenario failing for a reason of its own (bad file, bad key, diverging decomposition, any
  :class:`~hhtsim.errors.HHTSimError`) becomes an error row with its one-line message; the
  other scenarios go on;
- any other exception in a stage is retried ``retries`` times, then becomes an error row;
- a worker that dies mid-task (killed, out of memory) is replaced by its nanny and the task
  rerun elsewhere (an incident of the row, printed by the client); only a task that kills
  several workers in a row becomes an error row;
- Ctrl-C stops the batch; every finished row is kept, no task writes into OUTDIR after the
  client has gone (:mod:`hhtsim.batch.task`), and ``resume=True`` runs only the scenarios
  without a pass/fail row for the same file content (errors are run again).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
import uuid
from collections.abc import Callable, Sequence
from contextlib import contextmanager, suppress
from dataclasses import dataclass
from pathlib import Path

from .._progress import progress as _progress
from ..errors import HHTSimError, ParameterError
from ..io.jsonio import write_json
from .cluster import ClusterInfo, WorkerSetup, check_workers, client_info, open_client
from .results import (
    RESULTS_NAME,
    SUMMARY_NAME,
    append_row,
    counts,
    error_row,
    exit_status,
    finished_keys,
    latest_rows,
    make_row,
    read_rows,
    write_summary_csv,
)
from .costs import longest_first, record_costs
from .stages import BatchSettings, Job, Pipeline, StageCrash
from .task import clear_partials, dead_attempts, live_marker, run_scenario, stopped

__all__ = ["REPORT_NAME", "BatchOutcome", "check_results_folder", "run_batch"]

REPORT_NAME = "report.html"
_POLL_S = 0.05  # how often the client looks for finished scenarios (and for Ctrl-C)
_GRACE_S = 0.5  # after Ctrl-C, for the results of tasks that were renaming their folder


@dataclass(frozen=True)
class BatchOutcome:
    """What a batch produced.

    Attributes
    ----------
    rows : tuple of dict
        The latest row of every job of this batch that has one, in job order (rows kept from
        an earlier run with ``resume`` included).
    n_run : int
        Scenarios run (finished) this time.
    n_skipped : int
        Scenarios skipped because an earlier run finished them (``resume``).
    interrupted : bool
        Ctrl-C stopped the batch before every scenario finished.
    cluster : ClusterInfo or None
    seconds : float
        Wall time of this run.
    out_dir : str
    n_total : int
        Jobs in the batch.
    """

    rows: tuple
    n_run: int
    n_skipped: int
    interrupted: bool
    cluster: ClusterInfo | None
    seconds: float
    out_dir: str
    n_total: int

    @property
    def counts(self) -> dict[str, int]:
        return counts(self.rows)

    @property
    def exit_status(self) -> int:
        """0 all pass, 1 some over thresholds, 2 some errored (see :func:`exit_status`)."""
        return exit_status(self.rows)

    @property
    def n_missing(self) -> int:
        """Jobs with no row (an interrupted batch)."""
        return self.n_total - len(self.rows)


def check_results_folder(out_dir: str | os.PathLike, *, resume: bool, flag: str = "-o") -> Path:
    """Refuse to mix two batches: an earlier ``results.jsonl`` needs ``resume``."""
    results = Path(out_dir) / RESULTS_NAME
    if results.exists() and results.stat().st_size and not resume:
        raise HHTSimError(f"{flag} {out_dir}: holds the results of an earlier batch ({RESULTS_NAME}); "
                          f"add --resume to finish it, or choose another {flag}")
    return results


def _relative_outputs(row: dict, out_dir: Path) -> dict:
    """Output paths of a row relative to the batch folder (links in the report)."""
    outs = {}
    for k, v in (row.get("outputs") or {}).items():
        if v is None:
            continue
        p = Path(v)
        outs[k] = os.path.relpath(p if p.is_absolute() else out_dir / p, out_dir)
    row["outputs"] = outs
    return row


def _crash_row(job: Job, exc: BaseException, run_id: str, memory: int | None) -> dict:
    from distributed import KilledWorker

    if isinstance(exc, StageCrash):
        return error_row(job, exc.stage, exc.kind, exc.message, incidents=dead_attempts(job, run_id))
    if isinstance(exc, KilledWorker):
        deaths = dead_attempts(job, run_id)
        mem = f"{memory / 1e9:.1f} GB" if memory else "no bound"
        times = f"{len(deaths)} times" if deaths else "several times"
        return error_row(job, deaths[-1]["stage"] if deaths else None, "KilledWorker",
                         f"the worker running it died {times} in a row (out of memory? memory per worker: {mem})",
                         incidents=deaths)
    return error_row(job, None, type(exc).__name__, str(exc) or type(exc).__name__)


def _say(message: str) -> None:
    print(f"hhtsim batch: {message}", file=sys.stderr, flush=True)


def run_batch(
    jobs: Sequence[Job],
    settings: BatchSettings,
    out_dir: str | os.PathLike,
    *,
    pipeline: Pipeline | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    memory_per_worker: int | None = None,
    retries: int = 2,
    resume: bool = False,
    connect_timeout_s: float = 10.0,
    client=None,
    progress: bool = True,
    write_report: bool = True,
    on_row: Callable[[dict], None] | None = None,
    log: Callable[[str], None] | None = None,
) -> BatchOutcome:
    """Run ``jobs`` through ``pipeline`` on a dask cluster; rows go to ``out_dir``.

    Parameters
    ----------
    jobs : sequence of Job
        From :func:`hhtsim.batch.jobs.make_jobs`; names are unique.
    settings : BatchSettings
        Passed to every task (data root, cache, render and repair modes).
    out_dir : path
        Gets ``results.jsonl``, ``summary.csv``, ``report.html`` and ``scenarios/<name>/``.
    pipeline : Pipeline, optional
        Default: :func:`hhtsim.batch.pipeline.default_pipeline`.
    workers, scheduler, memory_per_worker, connect_timeout_s
        Where to run (see :func:`hhtsim.batch.cluster.open_client`).
    client : distributed.Client, optional
        Run on this client's cluster instead (left open); the others are then ignored.
    retries : int
        Extra tries of a stage that raised an unexpected exception.
    resume : bool
        Keep the rows of an earlier run in ``out_dir`` and skip the scenarios they finished.
    on_row : callable, optional
        Called on the client with each new row once it is written.
    log : callable, optional
        Gets one line per incident (a corrupt cache entry, a worker that died) as its row
        arrives; default: printed on stderr.

    Returns
    -------
    BatchOutcome
        ``interrupted`` is True after Ctrl-C (rows kept, summary and report written).
    """
    if pipeline is None:
        from .pipeline import default_pipeline

        pipeline = default_pipeline()
    if retries < 0:
        raise ParameterError(f"retries={retries} must be >= 0")
    names = [j.name for j in jobs]
    if len(set(names)) != len(names):
        raise ParameterError("job names must be unique")
    log = log or _say
    out = Path(out_dir)
    results = check_results_folder(out, resume=resume)
    before = read_rows(results, repair_tail=True) if resume else []
    done = finished_keys(before)
    todo = [j for j in jobs if (j.name, j.sha256) not in done]
    t0 = time.perf_counter()
    run_id = uuid.uuid4().hex[:8]
    live = live_marker(out, run_id)
    new_rows: list[dict] = []
    interrupted = False
    info = None
    bar = None  # made once the cluster is up: a failed connection prints one line, no bar

    def record(row: dict) -> None:
        row = _relative_outputs(row, out)
        row_dir = out / "scenarios" / row["scenario"]
        row_dir.mkdir(parents=True, exist_ok=True)
        row["outputs"]["result"] = os.path.relpath(row_dir / "result.json", out)
        write_json(row_dir / "result.json", row)
        append_row(results, row)
        new_rows.append(row)
        for inc in row.get("incidents") or ():
            log(f"{row['scenario']}: {inc.get('kind')}: {inc.get('message')}")
        bar.update(1)
        c = counts(new_rows)
        bar.set_postfix_str(f"{c['pass']} pass, {c['fail']} fail, {c['error']} error")
        if on_row is not None:
            on_row(row)

    def run(client, info):
        nonlocal bar
        out.mkdir(parents=True, exist_ok=True)  # made once a cluster is there to fill it
        if settings.cache_dir:
            Path(settings.cache_dir).mkdir(parents=True, exist_ok=True)
        write_json(live, {"run": run_id, "pid": os.getpid()})
        client.register_plugin(WorkerSetup())  # also on workers that join or restart later
        check_workers(client, settings, todo, out, live, where=info.address if info.kind == "remote" else None)
        order = longest_first(todo, settings)  # no long scenario left for the end (batch/costs.py)
        bar = _progress("batch", total=len(todo), unit="scenarios", show=progress)
        try:
            return _run_on(client, info, pipeline, order, settings, retries, run_id, live, record, stop)
        finally:
            live.unlink(missing_ok=True)  # remote tasks still running stop at their next stage

    try:
        with _deferred_interrupt() as stop:
            if todo and client is not None:
                info = client_info(client, "given")
                interrupted = run(client, info)
            elif todo:
                with open_client(workers=workers, scheduler=scheduler, memory_per_worker=memory_per_worker,
                                 connect_timeout_s=connect_timeout_s) as (c, info):
                    interrupted = run(c, info)
            else:
                out.mkdir(parents=True, exist_ok=True)
            for folder in {Path(j.out_dir).parent for j in todo}:
                # a local cluster's workers are gone: nothing writes this run's partial folders
                clear_partials(folder, run_id if info is not None and info.kind == "local" else None)
    except KeyboardInterrupt:
        interrupted = True
    finally:
        live.unlink(missing_ok=True)
        if bar is not None:
            bar.close()
    # the file is the record: a row written just before Ctrl-C counts even if not yet tallied
    all_rows = read_rows(results) if results.exists() else []
    rows = tuple(latest_rows(all_rows, names))
    ran = {r["scenario"] for r in all_rows[len(before):]} & {j.name for j in todo}
    record_costs(settings, todo, all_rows[len(before):])  # the next batch's order
    if out.is_dir():  # not after a Ctrl-C that came before the cluster was up
        write_summary_csv(out / SUMMARY_NAME, rows)
        if write_report:
            from .report import write_report as _write_report

            _write_report(out / REPORT_NAME, rows, out_dir=out, cluster=info, n_total=len(jobs),
                          interrupted=interrupted)
    return BatchOutcome(rows=rows, n_run=len(ran), n_skipped=len(jobs) - len(todo),
                        interrupted=interrupted, cluster=info, seconds=time.perf_counter() - t0,
                        out_dir=str(out), n_total=len(jobs))


@contextmanager
def _deferred_interrupt():
    """Ctrl-C sets a flag that the batch loop checks, instead of raising KeyboardInterrupt
    wherever the main thread happens to be: raised inside a finaliser (dask's
    ``Future.__del__``) it would be printed and lost. A second Ctrl-C raises at once."""
    stop = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield stop  # signals reach the main thread only: the default behaviour stays
        return

    def on_sigint(signum, frame):
        if stop.is_set():
            raise KeyboardInterrupt
        stop.set()

    previous = signal.signal(signal.SIGINT, on_sigint)
    try:
        yield stop
    finally:
        signal.signal(signal.SIGINT, previous)


def _run_on(client, info: ClusterInfo, pipeline: Pipeline, todo: list[Job], settings: BatchSettings,
            retries: int, run_id: str, live: Path, record: Callable[[dict], None], stop: threading.Event) -> bool:
    """Submit ``todo`` in a window, one task per scenario, and record each row as it
    finishes; True if interrupted."""
    from distributed import as_completed, wait

    job_of: dict = {}
    window = max(2, 2 * info.threads)
    pending = list(reversed(todo))

    def submit(job: Job, index: int):
        fut = client.submit(run_scenario, pipeline, job, settings, run_id, str(live),
                            key=f"hhtsim-scenario-{run_id}-{index}", retries=retries, pure=False)
        job_of[fut] = job
        return fut

    index = 0
    first = []
    while pending and len(first) < window:
        first.append(submit(pending.pop(), index))
        index += 1
    ac = as_completed(first)
    try:
        while not ac.is_empty():
            if stop.is_set():
                raise KeyboardInterrupt
            batch = ac.next_batch(block=False)
            if not batch:
                time.sleep(_POLL_S)
            for fut in batch:
                job = job_of.pop(fut)
                if fut.status == "finished":
                    row = make_row(job, fut.result())
                else:
                    row = _crash_row(job, fut.exception(), run_id, info.memory_per_worker)
                fut.release()
                record(row)
                if pending:
                    ac.add(submit(pending.pop(), index))
                    index += 1
    except KeyboardInterrupt:
        live.unlink(missing_ok=True)  # tasks check it before each stage and before their rename
        # a task past its last check has its folder in place and its result on the way: keep it
        with suppress(TimeoutError):
            wait(list(job_of), timeout=_GRACE_S)
        client.cancel([f for f in job_of if f.status != "finished"])
        for fut, job in job_of.items():
            outcome = fut.result() if fut.status == "finished" else None
            if outcome is not None and not stopped(outcome):
                with suppress(KeyboardInterrupt):  # from on_row, or a second Ctrl-C: the row is written
                    record(make_row(job, outcome))
        return True
    return False
