"""A batch's results: one row per scenario in ``results.jsonl``, and ``summary.csv``.

``results.jsonl`` is the record: a row is appended (one ``write`` of one line, then fsync) the
moment its scenario finishes, so an interrupted or crashed batch loses nothing that finished,
and ``--resume`` reads it to skip those scenarios. Later rows of the same scenario supersede
earlier ones. ``summary.csv`` and ``report.html`` are views rebuilt from it.

A row (strict JSON)::

    {"scenario": "gain=0.5", "path": "/abs/gain=0.5.toml", "sha256": "...",
     "params": {"operations[0].gain": 0.5},
     "status": "pass" | "fail" | "error",   # pass/fail: the verdict; error: it did not run
     "verdict": "pass" | "fail" | null, "penalty": 0.42 | null,
     "metrics": {"skate_ratio": 0.01, ...},  # the quality summary of the delivered motion
     "error": null | {"stage": "blend", "kind": "ScenarioError", "message": "..."},
     "outputs": {"thumbnail": "scenarios/gain=0.5/thumbnail.png", ...},  # relative to OUTDIR
     "timings_s": {"blend": 3.1, ...}, "worker": "tcp://127.0.0.1:40123",
     "finished_at": "2026-12-01T10:00:00Z", ...}   # plus any other field the pipeline gives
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
from .stages import Job, StageDone, StageFailure, one_line

__all__ = [
    "RESULTS_NAME",
    "STATUSES",
    "SUMMARY_NAME",
    "append_row",
    "counts",
    "error_row",
    "exit_status",
    "finished_keys",
    "latest_rows",
    "make_row",
    "read_rows",
    "write_summary_csv",
]

RESULTS_NAME = "results.jsonl"
SUMMARY_NAME = "summary.csv"
STATUSES = ("pass", "fail", "error")
_FIXED = ("scenario", "path", "sha256", "params", "status", "verdict", "penalty", "metrics",
          "error", "outputs", "timings_s", "worker", "finished_at")


def _now() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def _base(job: Job) -> dict:
    return {"scenario": job.name, "path": job.path, "sha256": job.sha256, "params": dict(job.params)}


def error_row(job: Job, stage: str | None, kind: str, message: str, *, timings_s=None,
              worker=None) -> dict:
    """The row of a scenario that did not finish (one-line message)."""
    row = _base(job)
    row.update(status="error", verdict=None, penalty=None, metrics={},
               error={"stage": stage, "kind": kind, "message": one_line(message)},
               outputs={}, timings_s=dict(timings_s or {}), worker=worker, finished_at=_now())
    return row


def make_row(job: Job, outcome) -> dict:
    """The row of a scenario from its last stage's outcome.

    Parameters
    ----------
    outcome : StageDone or StageFailure
        A StageDone's value is the last stage's Mapping: ``verdict`` ("pass"/"fail") and
        optional ``penalty``, ``metrics``, ``outputs`` and extra JSON-able fields.
    """
    if isinstance(outcome, StageFailure):
        return error_row(job, outcome.stage, outcome.kind, outcome.message)
    if not isinstance(outcome, StageDone):
        raise TypeError(f"outcome must be StageDone or StageFailure, not {type(outcome).__name__}")
    fields = outcome.value
    last = next(reversed(outcome.timings_s), None)
    if not isinstance(fields, Mapping) or fields.get("verdict") not in ("pass", "fail"):
        got = fields.get("verdict") if isinstance(fields, Mapping) else type(fields).__name__
        return error_row(job, last, "PipelineError",
                         f"the last stage gave no verdict 'pass'/'fail' (got {got!r})",
                         timings_s=outcome.timings_s, worker=outcome.worker)
    row = _base(job)
    row.update(status=fields["verdict"], verdict=fields["verdict"], penalty=fields.get("penalty"),
               metrics=dict(fields.get("metrics") or {}), error=None,
               outputs=dict(fields.get("outputs") or {}), timings_s=dict(outcome.timings_s),
               worker=outcome.worker, finished_at=_now())
    for k, v in fields.items():
        if k not in row and k not in _FIXED:
            row[k] = v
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
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (dict, list)):
        return dumps(value, indent=None)
    return str(value)


def write_summary_csv(path: str | os.PathLike, rows: Iterable[Mapping]) -> Path:
    """One line per scenario: name, status, verdict, penalty, each sweep parameter, each
    metric, the error message, total seconds, file. Written atomically."""
    rows = list(rows)
    params = list(dict.fromkeys(k for r in rows for k in (r.get("params") or {})))
    metrics = list(dict.fromkeys(k for r in rows for k in (r.get("metrics") or {})))
    header = (["scenario", "status", "verdict", "penalty"] + [f"param:{k}" for k in params]
              + metrics + ["error", "time_s", "path"])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        err = r.get("error") or {}
        total = sum((r.get("timings_s") or {}).values())
        w.writerow([r["scenario"], r.get("status"), _cell(r.get("verdict")), _cell(r.get("penalty"))]
                   + [_cell((r.get("params") or {}).get(k)) for k in params]
                   + [_cell((r.get("metrics") or {}).get(k)) for k in metrics]
                   + [f"{err.get('stage')}: {err.get('message')}" if err else "",
                      f"{total:.3f}", r.get("path", "")])
    return atomic_write_text(path, buf.getvalue())
