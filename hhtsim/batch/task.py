"""The one dask task of a scenario: every stage in order, outputs in a folder renamed at the end.

:func:`run_scenario` runs a :class:`~hhtsim.batch.stages.Pipeline` on one worker (the heavy
values stay in that process) and writes into ``OUTDIR/scenarios/.partial/<name>.<run>.<attempt>/``.
When the scenario finishes (with a verdict or with an error of its own) that folder is renamed
to ``OUTDIR/scenarios/<name>``, so an output folder is always complete, never half written.

The batch is live while the client's marker ``OUTDIR/.hhtsim-run-<run>`` exists. The task
looks for it before every stage and before the rename: once the client has gone (Ctrl-C, a
crash) a task still running on a remote worker deletes its partial folder at the next stage
boundary and renames nothing, so a ``--resume`` never races it. A local cluster's workers are
stopped with the client, and the client then removes this run's partial folders itself.

Each attempt notes its worker and current stage in ``.attempt.json``: the folder an attempt
leaves behind when its worker dies says where and in which stage (an incident of the row,
or the stage of a ``KilledWorker`` error).
"""

from __future__ import annotations

import dataclasses
import glob
import os
import shutil
import time
import uuid
from collections.abc import Mapping
from pathlib import Path

from ..io.jsonio import read_json, write_json
from .stages import (BatchSettings, Job, Pipeline, ScenarioOutcome, StageDone, StageFailure, _worker_address,
                     run_stage)

__all__ = ["PARTIAL_DIR", "clear_partials", "dead_attempts", "live_marker", "run_scenario", "stopped"]

PARTIAL_DIR = ".partial"
_ATTEMPT = ".attempt.json"


def live_marker(out_dir: str | os.PathLike, run_id: str) -> Path:
    """The file whose presence says the client of run ``run_id`` is still there."""
    return Path(out_dir) / f".hhtsim-run-{run_id}"


def _partial_root(job: Job) -> Path:
    return Path(job.out_dir).parent / PARTIAL_DIR


def _now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def dead_attempts(job: Job, run_id: str, keep: Path | None = None) -> list[dict]:
    """Incidents for the partial folders earlier attempts of ``job`` left (their worker died),
    oldest first; the folders are removed. ``keep``: the caller's own folder."""
    found = []
    for d in sorted(_partial_root(job).glob(f"{glob.escape(job.name)}.{run_id}.*")):
        if d == keep or not d.is_dir():
            continue
        try:
            note = read_json(d / _ATTEMPT)
        except (OSError, ValueError):
            note = {}
        found.append((note.get("started_at") or "", note))
        shutil.rmtree(d, ignore_errors=True)
    return [{"kind": "worker-died", "stage": n.get("stage"), "worker": n.get("worker"),
             "message": f"worker {n.get('worker')} (pid {n.get('pid')}) died during stage {n.get('stage')}; "
                        "the scenario was started again"} for _, n in sorted(found, key=lambda x: x[0])]


def clear_partials(scenarios_dir: str | os.PathLike, run_id: str | None) -> None:
    """Remove run ``run_id``'s partial folders (only once no worker can be writing them), and
    the folder of partial folders if it is empty (all that ``run_id=None`` does)."""
    root = Path(scenarios_dir) / PARTIAL_DIR
    for d in root.glob(f"*.{run_id}.*") if run_id else ():
        shutil.rmtree(d, ignore_errors=True)
    try:
        root.rmdir()
    except OSError:
        pass  # not empty (another run's) or not there


class _Stopped(Exception):
    pass


_STOPPED = "Stopped"


def stopped(outcome: ScenarioOutcome) -> bool:
    """The task gave up because the client had gone (it kept no output)."""
    return isinstance(outcome.result, StageFailure) and outcome.result.kind == _STOPPED


def _moved_outputs(value, tmp: Path, final: Path):
    """The last stage's value with output paths in ``tmp`` pointing into ``final``."""
    if not isinstance(value, Mapping) or not isinstance(value.get("outputs"), Mapping):
        return value
    prefix = str(tmp)

    def move(p):
        return str(final) + p[len(prefix):] if isinstance(p, str) and p.startswith(prefix) else p

    return {**value, "outputs": {k: move(v) for k, v in value["outputs"].items()}}


def _install(tmp: Path, final: Path) -> None:
    """``tmp`` becomes ``final`` (an earlier folder of the scenario is replaced)."""
    old = None
    if final.exists():
        old = tmp.parent / f"{final.name}.old.{uuid.uuid4().hex[:8]}"
        os.rename(final, old)
    os.rename(tmp, final)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def run_scenario(pipeline: Pipeline, job: Job, settings: BatchSettings, run_id: str,
                 live: str | os.PathLike) -> ScenarioOutcome:
    """Run every stage of ``job`` here, in order (see the module docstring); ``live`` is the
    client's marker file (:func:`live_marker`).

    Returns
    -------
    ScenarioOutcome
        A :class:`~hhtsim.batch.stages.StageFailure` of kind ``"Stopped"`` when the client
        went away (no output is kept).

    Raises
    ------
    StageCrash
        An unexpected error in a stage (dask retries the task); the partial folder is removed.
    """
    t0 = time.perf_counter()
    started = _now()
    worker = _worker_address()
    live = Path(live)
    final = Path(job.out_dir)
    tmp = _partial_root(job) / f"{job.name}.{run_id}.{uuid.uuid4().hex[:8]}"
    tmp.mkdir(parents=True)
    here = dataclasses.replace(job, out_dir=str(tmp))
    note = {"worker": worker, "pid": os.getpid(), "started_at": started, "stage": None}
    done: dict = {}
    result = None
    try:
        for st in pipeline.stages:
            if not live.exists():
                raise _Stopped
            write_json(tmp / _ATTEMPT, {**note, "stage": st.name})
            result = done[st.name] = run_stage(st, here, settings, *(done[n] for n in st.needs))
            if isinstance(result, StageFailure):
                break
        if not live.exists():
            raise _Stopped
        incidents = tuple(dead_attempts(job, run_id, keep=tmp))
        (tmp / _ATTEMPT).unlink()
        _install(tmp, final)
    except _Stopped:
        shutil.rmtree(tmp, ignore_errors=True)
        result = StageFailure(getattr(result, "stage", None) or "start", _STOPPED, "the batch's client went away")
        return ScenarioOutcome(result, worker, started, time.perf_counter() - t0)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    if isinstance(result, StageDone):
        result = StageDone(_moved_outputs(result.value, tmp, final), result.timings_s, result.worker)
    return ScenarioOutcome(result, worker, started, time.perf_counter() - t0, incidents)
