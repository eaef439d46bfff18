"""A batch's results: one row per scenario in ``results.jsonl``, and ``summary.csv``.

``results.jsonl`` is the record: a row is appended (one ``write`` of one line, then fsync) the
moment its scenario finishes, so an interrupted or crashed batch loses nothing that finished,
and ``--resume`` reads it to skip those scenarios. Later rows of the same scenario supersede
earlier ones. ``summary.csv`` and ``report.html`` are views rebuilt from it.

A row is strict JSON with every key of :data:`hhtsim.batch.schema.ROW_KEYS` (``null`` where
unknown), ``"schema": "hhtsim.batch-row"`` and ``"version"``; :mod:`hhtsim.batch.schema` and
``docs/batch_rows.md`` document each key::

    {"schema": "hhtsim.batch-row", "version": 2, "scenario": "gain=0.5", "path": "/abs/gain=0.5.toml",
     "sha256": "...", "params": {"operations[0].gain": 0.5},
     "status": "pass" | "fail" | "error", "verdict": "fail" | null, "penalty": 0.42 | null,
     "metrics": {"skate_ratio": 0.01, ...} | null,
     "failures": [{"metric": "skate_ratio", "value": 0.3, "limit": 0.1, "gate": "absolute"}] | null,
     "repaired": true | null, "blend_verdict": "fail" | null, "blend_penalty": 0.9 | null,
     "cache": {"hits": 1, "misses": 0, "recomputed_corrupt": 0, "keys": [...]} | null,
     "fidelity": {...} | null,
     "error": null | {"stage": "blend", "kind": "ScenarioError", "message": "..."},
     "incidents": [{"kind": "cache", "message": "..."}],
     "outputs": {"thumbnail": "scenarios/gain=0.5/thumbnail.png", ...},  # relative to OUTDIR
     "timings_s": {"blend": 3.1, ...}, "wall_s": 9.8, "worker": "tcp://127.0.0.1:40123",
     "started_at": "2026-12-01T09:59:50Z", "finished_at": "2026-12-01T10:00:00Z"}
"""

from __future__ import annotations

import csv
import io
import os
import time
import warnings
from collections.abc import Iterable, Mapping
from pathlib import Path

from ..errors import HHTSimError
from ..io.atomic import atomic_write_text
from ..io.jsonio import dumps, loads_strict, to_jsonable
from .schema import ROW_KEYS, ROW_SCHEMA, ROW_VERSION, metric_unit
from .stages import Job, ScenarioOutcome, StageDone, StageFailure, one_line

__all__ = [
    "RESULTS_NAME",
    "STATUSES",
    "SUMMARY_NAME",
    "append_row",
    "counts",
    "describe_error",
    "describe_failure",
    "error_row",
    "exit_status",
    "finished_keys",
    "latest_rows",
    "make_row",
    "read_rows",
    "stage_seconds",
    "write_summary_csv",
]

RESULTS_NAME = "results.jsonl"
SUMMARY_NAME = "summary.csv"
STATUSES = ("pass", "fail", "error")
#: Row keys the runner sets, whatever the last stage returns.
_SET_HERE = ("schema", "version", "scenario", "path", "sha256", "params", "status", "error", "timings_s",
             "worker", "started_at", "wall_s", "finished_at")


def _now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def _base(job: Job) -> dict:
    row = dict.fromkeys(ROW_KEYS)
    row.update(schema=ROW_SCHEMA, version=ROW_VERSION, scenario=job.name, path=job.path, sha256=job.sha256,
               params=dict(job.params), incidents=[], outputs={}, timings_s={})
    return row


def _run_facts(outcome) -> dict:
    """Where and when a :class:`ScenarioOutcome` ran (nothing for a bare stage outcome)."""
    if not isinstance(outcome, ScenarioOutcome):
        return {}
    return {"worker": outcome.worker, "started_at": outcome.started_at, "wall_s": outcome.wall_s,
            "incidents": [dict(i) for i in outcome.incidents]}


def error_row(job: Job, stage: str | None, kind: str, message: str, *, timings_s=None,
              worker=None, incidents=()) -> dict:
    """The row of a scenario that did not finish (one-line message; every other key null)."""
    row = _base(job)
    row.update(status="error", error={"stage": stage, "kind": kind, "message": one_line(message)},
               timings_s=dict(timings_s or {}), worker=worker, incidents=[dict(i) for i in incidents],
               finished_at=_now())
    return to_jsonable(row)


def make_row(job: Job, outcome) -> dict:
    """The row of a scenario from its outcome.

    Parameters
    ----------
    outcome : ScenarioOutcome, StageDone or StageFailure
        A StageDone's value is the last stage's Mapping: ``verdict`` ("pass"/"fail") and
        optional ``penalty``, ``metrics``, ``outputs``, ``incidents`` and any other key of
        :data:`~hhtsim.batch.schema.ROW_KEYS` or extra JSON-able field.
    """
    facts = _run_facts(outcome)
    result = outcome.result if isinstance(outcome, ScenarioOutcome) else outcome
    if isinstance(result, StageFailure):
        row = error_row(job, result.stage, result.kind, result.message, timings_s=result.timings_s)
        row.update(facts)
        return to_jsonable(row)
    if not isinstance(result, StageDone):
        raise TypeError(f"outcome must be StageDone or StageFailure, not {type(result).__name__}")
    fields = result.value
    last = next(reversed(result.timings_s), None)
    if not isinstance(fields, Mapping) or fields.get("verdict") not in ("pass", "fail"):
        got = fields.get("verdict") if isinstance(fields, Mapping) else type(fields).__name__
        row = error_row(job, last, "PipelineError", f"the last stage gave no verdict 'pass'/'fail' (got {got!r})",
                        timings_s=result.timings_s, worker=result.worker)
        row.update(facts)
        return to_jsonable(row)
    row = _base(job)
    row.update({k: v for k, v in fields.items() if k not in _SET_HERE})
    row.update(status=fields["verdict"], metrics=dict(fields.get("metrics") or {}), error=None,
               outputs=dict(fields.get("outputs") or {}), timings_s=dict(result.timings_s),
               worker=result.worker, finished_at=_now())
    row.update(facts)
    # the stages' own (a corrupt cache entry), then the task's (an earlier attempt's death)
    row["incidents"] = [dict(i) for i in fields.get("incidents") or ()] + list(facts.get("incidents", ()))
    return to_jsonable(row)


def append_row(path: str | os.PathLike, row: Mapping) -> None:
    """Append one row as one line and fsync, so a finished scenario survives any crash."""
    line = (dumps(row, indent=None) + "\n").encode("utf-8")
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
    try:
        os.write(fd, line)
        os.fsync(fd)
    finally:
        os.close(fd)


def read_rows(path: str | os.PathLike, *, repair_tail: bool = False) -> list[dict]:
    """Every row of a ``results.jsonl`` (missing file: none).

    A last line without its newline (the process died while writing it) is dropped with a
    warning; with ``repair_tail`` it is also cut from the file, so appends start clean. A bad
    line elsewhere is an error naming its line number.
    """
    p = Path(path)
    if not p.exists():
        return []
    data = p.read_bytes()
    complete, _, tail = data.rpartition(b"\n")
    if tail:
        warnings.warn(f"{p}: dropping an incomplete last line ({len(tail)} bytes)", stacklevel=2)
        if repair_tail:
            atomic_write_text(p, (complete + b"\n").decode("utf-8") if complete else "")
    rows = []
    for i, line in enumerate(complete.decode("utf-8").splitlines(), 1):
        if not line.strip():
            continue
        try:
            row = loads_strict(line)
        except ValueError as exc:
            raise HHTSimError(f"{p}:{i}: not a results row ({exc}); move the file away to start afresh") from None
        if not isinstance(row, dict) or "scenario" not in row:
            raise HHTSimError(f"{p}:{i}: not a results row (no 'scenario' field)")
        rows.append(row)
    return rows


def latest_rows(rows: Iterable[Mapping], names: Iterable[str] | None = None) -> list[dict]:
    """The last row of each scenario, in first-seen order (or in the order of ``names``,
    keeping only those)."""
    last: dict[str, dict] = {}
    for r in rows:
        last.pop(r["scenario"], None)  # keep first-seen order of the latest
        last[r["scenario"]] = dict(r)
    if names is None:
        return list(last.values())
    return [last[n] for n in names if n in last]


def finished_keys(rows: Iterable[Mapping]) -> set[tuple[str, str]]:
    """(scenario, sha256) of scenarios that finished (pass or fail; errors are re-run)."""
    return {(r["scenario"], r.get("sha256")) for r in latest_rows(rows) if r.get("status") in ("pass", "fail")}


def counts(rows: Iterable[Mapping]) -> dict[str, int]:
    c = dict.fromkeys(STATUSES, 0)
    for r in rows:
        c[r.get("status", "error")] = c.get(r.get("status", "error"), 0) + 1
    return c


def exit_status(rows: Iterable[Mapping]) -> int:
    """0 all pass, 1 some over thresholds (none errored), 2 some errored."""
    c = counts(rows)
    return 2 if c["error"] else 1 if c["fail"] else 0


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (dict, list)):
        return dumps(value, indent=None)
    return str(value)


def _g(x) -> str:
    return f"{x:.4g}" if isinstance(x, float) else str(x)


def describe_failure(f: Mapping) -> str:
    """``"skate_ratio 0.31 > 0.1"`` (``" (relative gate)"`` when the limit came from the
    sources)."""
    gate = " (relative gate)" if f.get("gate") == "relative" else ""
    return f"{f.get('metric')} {_g(f.get('value'))} > {_g(f.get('limit'))}{gate}"


def describe_error(row: Mapping) -> str:
    """``"blend: ScenarioError: message"``, or "" for a row without an error."""
    err = row.get("error") or {}
    return f"{err.get('stage')}: {err.get('kind')}: {err.get('message')}" if err else ""


def stage_seconds(row: Mapping) -> float:
    """Seconds spent in the stages (their sum; ``wall_s`` adds what lies between them)."""
    return float(sum((row.get("timings_s") or {}).values()))


_CACHE_COUNTERS = ("hits", "misses", "recomputed_corrupt")


def write_summary_csv(path: str | os.PathLike, rows: Iterable[Mapping]) -> Path:
    """One line per scenario, written atomically: its verdicts, failing metrics, sweep
    parameters, metrics, cache counters, incidents, error, stage and wall time, worker and file.
    Numeric columns name their unit in brackets (``skate_ratio [fraction]``)."""
    rows = list(rows)
    params = list(dict.fromkeys(k for r in rows for k in (r.get("params") or {})))
    metrics = list(dict.fromkeys(k for r in rows for k in (r.get("metrics") or {})))
    header = (["scenario", "status", "verdict", "penalty [1]", "blend_verdict", "blend_penalty [1]", "repaired",
               "failures"] + [f"param:{k}" for k in params] + [f"{k} [{metric_unit(k)}]" for k in metrics]
              + [f"cache_{k} [count]" for k in _CACHE_COUNTERS]
              + ["incidents", "error", "stage_time [s]", "wall_time [s]", "worker", "path"])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        cache = r.get("cache") or {}
        wall = r.get("wall_s")
        w.writerow([r["scenario"], r.get("status"), _cell(r.get("verdict")), _cell(r.get("penalty")),
                    _cell(r.get("blend_verdict")), _cell(r.get("blend_penalty")), _cell(r.get("repaired")),
                    "; ".join(describe_failure(f) for f in r.get("failures") or ())]
                   + [_cell((r.get("params") or {}).get(k)) for k in params]
                   + [_cell((r.get("metrics") or {}).get(k)) for k in metrics]
                   + [_cell(cache.get(k)) for k in _CACHE_COUNTERS]
                   + ["; ".join(f"{i.get('kind')}: {i.get('message')}" for i in r.get("incidents") or ()),
                      describe_error(r), f"{stage_seconds(r):.3f}", "" if wall is None else f"{wall:.3f}",
                      _cell(r.get("worker")), r.get("path", "")])
    return atomic_write_text(path, buf.getvalue())
