"""The documented form of a batch row (``results.jsonl``, ``scenarios/<name>/result.json``).

Every row carries ``"schema": "hhtsim.batch-row"`` and ``"version"``; every row has every key
of :data:`ROW_KEYS` (``null`` where a value is unknown, e.g. the metrics of a scenario that
errored), so tools never test for a key. :data:`ROW_FIELDS` gives each key's JSON types and
meaning; :func:`row_problems` checks a row against it (the tests use it on every row the
runner writes). Rows may carry further keys a custom pipeline's last stage returns.

Version history: 1 (unnamed) had no schema/version keys and error rows lacked
``failures``, ``repaired``, ``blend_verdict``, ``blend_penalty``, ``cache`` and ``fidelity``;
2 adds those, ``incidents``, ``wall_s`` and ``started_at``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

__all__ = ["ROW_FIELDS", "ROW_KEYS", "ROW_SCHEMA", "ROW_VERSION", "metric_unit", "row_problems"]

ROW_SCHEMA = "hhtsim.batch-row"
ROW_VERSION = 2

_NUM, _STR, _BOOL, _NULL, _OBJ, _LIST = "number", "string", "boolean", "null", "object", "array"

#: key -> (allowed JSON types, meaning). Order: the order keys are written in.
ROW_FIELDS: Mapping[str, tuple[tuple[str, ...], str]] = {
    "schema": ((_STR,), f'always "{ROW_SCHEMA}"'),
    "version": ((_NUM,), f"row layout version ({ROW_VERSION})"),
    "scenario": ((_STR,), "the job name (unique in the batch; the folder name under scenarios/)"),
    "path": ((_STR,), "the scenario file, absolute"),
    "sha256": ((_STR,), "of the scenario file's bytes (--resume reruns a changed file)"),
    "params": ((_OBJ,), "sweep parameters of this scenario (may be empty)"),
    "status": ((_STR,), '"pass" | "fail" (the verdict) | "error" (it did not finish)'),
    "verdict": ((_STR, _NULL), "the delivered motion's verdict; null for an error"),
    "penalty": ((_NUM, _NULL), "the delivered motion's penalty (dimensionless); null for an error"),
    "metrics": ((_OBJ, _NULL), "quality summary of the delivered motion, name -> number or null"),
    "failures": ((_LIST, _NULL), "exceeded limits: {metric, value, limit, gate[, source]}"),
    "repaired": ((_BOOL, _NULL), "the delivered motion is the repaired blend"),
    "blend_verdict": ((_STR, _NULL), "the blend's own verdict, before any repair"),
    "blend_penalty": ((_NUM, _NULL), "the blend's own penalty, before any repair"),
    "cache": ((_OBJ, _NULL), "decomposition cache counters: hits, misses, recomputed_corrupt, keys"),
    "fidelity": ((_OBJ, _NULL), "the blend's fidelity figures (hhtsim.edit.fidelity)"),
    "error": ((_OBJ, _NULL), "null, or {stage, kind, message} (one line)"),
    "incidents": ((_LIST,), "{kind, message}: corrupt cache entries, workers that died, ..."),
    "outputs": ((_OBJ,), "output name -> path relative to OUTDIR"),
    "timings_s": ((_OBJ,), "stage -> seconds spent in it"),
    "wall_s": ((_NUM, _NULL), "seconds from the scenario's start on its worker to its end"),
    "worker": ((_STR, _NULL), "address of the worker that ran the scenario"),
    "started_at": ((_STR, _NULL), "UTC ISO 8601, when the scenario started on its worker"),
    "finished_at": ((_STR,), "UTC ISO 8601, when the row was made"),
}
ROW_KEYS = tuple(ROW_FIELDS)


def _json_type(v) -> str:
    if v is None:
        return _NULL
    if isinstance(v, bool):
        return _BOOL
    if isinstance(v, (int, float)):
        return _NUM
    if isinstance(v, str):
        return _STR
    if isinstance(v, Mapping):
        return _OBJ
    if isinstance(v, (list, tuple)):
        return _LIST
    return type(v).__name__


def row_problems(row: Mapping) -> list[str]:
    """What keeps ``row`` from being a valid row of :data:`ROW_VERSION` (empty: valid)."""
    out = [f"missing key {k!r}" for k in ROW_KEYS if k not in row]
    for k, (types, _) in ROW_FIELDS.items():
        if k in row and _json_type(row[k]) not in types:
            out.append(f"{k}: {_json_type(row[k])} where {' or '.join(types)} is expected")
    if out:
        return out
    if row["schema"] != ROW_SCHEMA or row["version"] != ROW_VERSION:
        out.append(f"schema/version {row['schema']!r} {row['version']!r}, not {ROW_SCHEMA!r} {ROW_VERSION}")
    status = row["status"]
    if status not in ("pass", "fail", "error"):
        out.append(f"status {status!r}")
    if (status == "error") != (row["error"] is not None):
        out.append("error must be set exactly when status is 'error'")
    if status != "error" and row["verdict"] != status:
        out.append(f"verdict {row['verdict']!r} differs from status {status!r}")
    if row["error"] is not None and not {"stage", "kind", "message"} <= set(row["error"]):
        out.append("error needs stage, kind and message")
    for f in row["failures"] or []:
        if not (isinstance(f, Mapping) and isinstance(f.get("metric"), str)
                and all(_json_type(f.get(x)) == _NUM for x in ("value", "limit"))):
            out.append(f"failure {f!r}: needs metric (string), value and limit (numbers)")
    for i in row["incidents"]:
        if not (isinstance(i, Mapping) and isinstance(i.get("kind"), str) and isinstance(i.get("message"), str)):
            out.append(f"incident {i!r}: needs kind and message (strings)")
    for name in ("metrics", "timings_s"):
        for k, v in (row[name] or {}).items():
            if v is not None and (_json_type(v) != _NUM or not math.isfinite(v)):
                out.append(f"{name}.{k}: {v!r} is not a finite number or null")
    return out


#: Name endings -> unit, longest first (the quality summary names its units this way).
_SUFFIX_UNITS = (("_mm_per_contact_frame", "mm/frame"), ("_bw_m_p95", "body weight*m"), ("_bw_p95", "body weight"),
                 ("_mm", "mm"), ("_m_s", "m/s"), ("_m", "m"), ("_s", "s"), ("_deg", "deg"), ("_ratio", "fraction"),
                 ("_frames", "count"), ("_events", "count"), ("_count", "count"))


def metric_unit(name: str) -> str:
    """The unit of a quality-summary metric, from its name (``pfc``: EDGE's score)."""
    if "pfc" in name:
        return "1e-4 m^2/frame^2"  # EDGE: 1e4 x mean(vL vR a/max a), v in m per frame at 30 fps
    if name.startswith("n_"):
        return "count"
    if "_severity" in name:
        return "ratio*s"  # the depth ratio integrated over time (hhtsim.physics.selfpen)
    if "_ratio_" in name:
        return "ratio"  # a depth over a limb's radius
    for suffix, unit in _SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    return "1"
