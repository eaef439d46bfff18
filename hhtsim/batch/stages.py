"""A scenario's work as a small graph of named stages, and the wrapper every stage runs in.

A :class:`Pipeline` lists :class:`Stage` s in dependency order (``decompose -> blend -> check
-> repair -> render`` for the real one, :mod:`hhtsim.batch.pipeline`); the runner sends each
scenario as one dask task (:func:`hhtsim.batch.task.run_scenario`) that runs the stages in
order on one worker, so a scenario's intermediate values (motions, decompositions: 0.1-0.5 MB
each, which dask would size as a few bytes) never leave the process that made them. Each stage
runs in :func:`run_stage`, which

- passes a :class:`StageFailure` of an upstream stage through untouched (the scenario has
  already failed; later stages do not run),
- turns an :class:`~hhtsim.errors.HHTSimError` (bad file, bad key, diverging decomposition:
  a property of the scenario, the same on every try) into a :class:`StageFailure` carrying a
  one-line message, so it is not retried and becomes the scenario's error row,
- re-raises anything else as a :class:`StageCrash`, which dask retries (``retries=``, the
  whole scenario): a full disk or a flaky network share may work the second time,
- times the stage; the timings of all upstream stages travel with the result.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ..errors import HHTSimError, ParameterError

__all__ = [
    "BatchSettings",
    "Job",
    "Pipeline",
    "ScenarioOutcome",
    "Stage",
    "StageCrash",
    "StageDone",
    "StageFailure",
    "one_line",
    "run_locally",
    "run_stage",
]

RENDER_MODES = ("thumbnails", "video", "none")
REPAIR_MODES = ("auto", "always", "never")


def one_line(text: object, limit: int = 400) -> str:
    """``text`` as one line of at most ``limit`` characters (whitespace runs collapsed)."""
    s = " ".join(str(text).split())
    return s if len(s) <= limit else s[: limit - 3] + "..."


@dataclass(frozen=True)
class Job:
    """One scenario of a batch.

    Parameters
    ----------
    name : str
        Unique within the batch and safe as a folder name (the scenario file's stem, or more
        of its path where stems repeat).
    path : str
        The scenario file (absolute).
    sha256 : str
        Of the file's bytes: ``--resume`` re-runs a scenario whose file changed.
    out_dir : str
        Where this scenario's outputs go (``OUTDIR/scenarios/<name>``), absolute.
    params : Mapping
        Sweep parameters of this scenario (``{"operations[0].gain": 0.5}``), may be empty.
    """

    name: str
    path: str
    sha256: str
    out_dir: str
    params: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "params", MappingProxyType(dict(self.params)))

    def __reduce__(self):  # MappingProxyType does not pickle; workers get a plain dict back
        return (Job, (self.name, self.path, self.sha256, self.out_dir, dict(self.params)))


@dataclass(frozen=True)
class BatchSettings:
    """What every task of a batch is given besides its job.

    Parameters
    ----------
    data_root : str, optional
        Folder that scenario input paths are relative to (``--data``); must exist at the same
        path on every worker.
    cache_dir : str, optional
        The decomposition cache (shared by all workers; on a cluster, a folder every worker
        sees at the same path).
    render : {"thumbnails", "video", "none"}
    repair : {"auto", "always", "never"}
        ``auto`` repairs a blend only when its check fails.
    lock_sliding : bool
        The repair also locks feet that stay on the floor while sliding too fast to count as
        contacts (``hhtsim repair --lock-sliding``); off by default, since a glide may be the dance.
    """

    data_root: str | None = None
    cache_dir: str | None = None
    render: str = "thumbnails"
    repair: str = "auto"
    lock_sliding: bool = False

    def __post_init__(self):
        if self.render not in RENDER_MODES:
            raise ParameterError(f"render={self.render!r}: use one of {', '.join(RENDER_MODES)}")
        if self.repair not in REPAIR_MODES:
            raise ParameterError(f"repair={self.repair!r}: use one of {', '.join(REPAIR_MODES)}")


@dataclass(frozen=True)
class Stage:
    """One step of a scenario: ``fn(job, settings, *outputs_of_needs) -> value``.

    ``fn`` must be importable on the workers (a module-level function).
    """

    name: str
    fn: Callable[..., Any]
    needs: tuple[str, ...] = ()

    def __post_init__(self):
        object.__setattr__(self, "needs", tuple(self.needs))


@dataclass(frozen=True)
class Pipeline:
    """Stages in dependency order. The last stage returns the row fields: a Mapping with at
    least ``"verdict"`` ("pass" or "fail"), optionally ``"penalty"``, ``"metrics"``,
    ``"outputs"`` (name -> path relative to the batch's output folder) and any other
    JSON-able entries. Every stage must be an ancestor of the last one, so the last output
    carries all timings."""

    stages: tuple[Stage, ...]

    def __post_init__(self):
        stages = tuple(self.stages)
        object.__setattr__(self, "stages", stages)
        if not stages:
            raise ParameterError("a Pipeline needs at least one stage")
        seen: dict[str, Stage] = {}
        for s in stages:
            if s.name in seen:
                raise ParameterError(f"stage name {s.name!r} appears twice in the pipeline")
            for n in s.needs:
                if n not in seen:
                    raise ParameterError(f"stage {s.name!r} needs {n!r}, which is not an earlier stage")
            seen[s.name] = s
        reach, todo = set(), [stages[-1].name]
        while todo:
            n = todo.pop()
            if n not in reach:
                reach.add(n)
                todo.extend(seen[n].needs)
        unused = [s.name for s in stages if s.name not in reach]
        if unused:
            raise ParameterError(f"stages {unused} do not lead to the last stage {stages[-1].name!r}")

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(s.name for s in self.stages)


@dataclass(frozen=True)
class StageDone:
    """A stage's value, with the seconds each stage up to here took and where it ran."""

    value: Any
    timings_s: Mapping[str, float]
    worker: str | None = None


@dataclass(frozen=True)
class StageFailure:
    """A scenario that failed for a reason of its own (not retried); ``timings_s``: the
    stages that ran before it."""

    stage: str
    kind: str
    message: str
    timings_s: Mapping[str, float] = field(default_factory=dict)

    def __str__(self) -> str:
        return f"{self.stage}: {self.message}"


@dataclass(frozen=True)
class ScenarioOutcome:
    """What the one task of a scenario returns (:func:`hhtsim.batch.task.run_scenario`).

    Attributes
    ----------
    result : StageDone or StageFailure
        The last stage's value, or the first failure.
    worker : str or None
        Address of the worker that ran every stage.
    started_at : str
        UTC ISO 8601.
    wall_s : float
        Seconds from start to the outputs being in place.
    incidents : tuple of dict
        ``{"kind", "message"}``: earlier attempts whose worker died, and the like.
    """

    result: Any
    worker: str | None
    started_at: str
    wall_s: float
    incidents: tuple = ()


class StageCrash(RuntimeError):
    """An unexpected error in a stage (dask retries the task). Pickles by its args."""

    def __init__(self, stage: str, kind: str, message: str):
        super().__init__(stage, kind, message)
        self.stage, self.kind, self.message = stage, kind, message

    def __str__(self) -> str:
        return f"{self.stage}: {self.kind}: {self.message}"


def _worker_address() -> str | None:
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):  # not inside a dask worker
        return None


def run_stage(stage: Stage, job: Job, settings: BatchSettings, *inputs):
    """Run one stage on the outputs of its needs (see the module docstring).

    Returns
    -------
    StageDone or StageFailure
    """
    timings: dict[str, float] = {}
    for x in inputs:
        if isinstance(x, StageFailure):
            return x
        timings.update(x.timings_s)
    t0 = time.perf_counter()
    try:
        os.makedirs(job.out_dir, exist_ok=True)  # on the worker: that is where outputs go
        value = stage.fn(job, settings, *(x.value for x in inputs))
    except HHTSimError as exc:
        return StageFailure(stage.name, type(exc).__name__, one_line(exc), timings)
    except Exception as exc:
        raise StageCrash(stage.name, type(exc).__name__, one_line(exc)) from exc
    timings[stage.name] = time.perf_counter() - t0
    return StageDone(value, timings, _worker_address())


def run_locally(pipeline: Pipeline, job: Job, settings: BatchSettings):
    """All stages of one job in this process, in order (no dask): for debugging a scenario.

    Returns the last stage's :class:`StageDone` or the first :class:`StageFailure`.
    """
    done: dict[str, Any] = {}
    for s in pipeline.stages:
        done[s.name] = run_stage(s, job, settings, *(done[n] for n in s.needs))
    return done[pipeline.stages[-1].name]
