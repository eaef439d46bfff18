"""The order a batch's scenarios are sent in: the longest first.

Two workers that each take the next scenario finish together only if the last scenarios are
short: a long one sent last keeps one worker busy while the other has nothing left (the
sweep's last scenarios are its largest gains, whose repairs take up to four times the mean).
:func:`longest_first` sorts the jobs by their expected seconds, longest first:

- measured: the seconds the same scenario file (its sha256) took in an earlier batch with the
  same render and repair settings, from the record :func:`record_costs` keeps beside the
  decomposition cache (``--cache DIR``: ``DIR/.hhtsim-batch-costs.json``, a hint only: a
  missing, unreadable or foreign file is ignored);
- else estimated: the seconds of motion the scenario uses (each input's clip length, with its
  ``span`` and ``max_duration_s``), times the number of inputs, scaled by the median
  measured / estimated ratio of the jobs that have both (above MAX_ESTIMATES unmeasured jobs,
  estimating would hold the first scenario back by seconds: they count as the median measured).

Ties keep the given order. The order changes only when a scenario runs, never its row.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path

from ..errors import HHTSimError
from ..io.jsonio import read_json, write_json
from .stages import BatchSettings, Job

__all__ = ["COSTS_NAME", "MAX_ESTIMATES", "cost_key", "estimated_s", "longest_first", "read_costs", "record_costs"]

COSTS_NAME = ".hhtsim-batch-costs.json"
_FORMAT = "hhtsim.batch-costs"
_VERSION = 1
#: Scenarios remembered (the most recent); older ones are dropped.
MAX_ENTRIES = 20_000
_FRAMES = re.compile(rb"^\s*Frames\s*:\s*(\d+)", re.MULTILINE | re.IGNORECASE)  # as hhtsim.io.bvh reads them
_FRAME_TIME = re.compile(rb"^\s*Frame\s+Time\s*:\s*([0-9.eE+-]+)", re.MULTILINE | re.IGNORECASE)


def cost_key(job: Job, settings: BatchSettings) -> str:
    """What a scenario's seconds depend on: its file's content and the stages' settings."""
    return f"{job.sha256}:{settings.render}:{settings.repair}:{int(settings.lock_sliding)}"


def _costs_path(settings: BatchSettings) -> Path | None:
    return Path(settings.cache_dir) / COSTS_NAME if settings.cache_dir else None


def read_costs(settings: BatchSettings) -> dict[str, float]:
    """cost key -> seconds measured earlier; empty without a cache or a readable record."""
    path = _costs_path(settings)
    if path is None:
        return {}
    try:
        doc = read_json(path)
    except (OSError, ValueError):
        return {}
    if not isinstance(doc, Mapping) or doc.get("format") != _FORMAT or doc.get("version") != _VERSION:
        return {}
    seconds = doc.get("seconds")
    if not isinstance(seconds, Mapping):
        return {}
    return {str(k): float(v) for k, v in seconds.items() if isinstance(v, (int, float)) and v >= 0}


def record_costs(settings: BatchSettings, jobs: Sequence[Job], rows: Iterable[Mapping]) -> None:
    """Remember the wall seconds of the rows with a verdict (errors say nothing of a
    scenario's cost) for the next batch's order; does nothing without a cache."""
    path = _costs_path(settings)
    if path is None:
        return
    by_name = {j.name: j for j in jobs}
    new = {}
    for row in rows:
        job = by_name.get(row.get("scenario"))
        wall = row.get("wall_s")
        if job is not None and row.get("status") in ("pass", "fail") and isinstance(wall, (int, float)):
            new[cost_key(job, settings)] = round(float(wall), 3)
    if not new:
        return
    seconds = {k: v for k, v in read_costs(settings).items() if k not in new}
    seconds.update(new)  # the newest last: the oldest go first when over MAX_ENTRIES
    seconds = dict(list(seconds.items())[-MAX_ENTRIES:])
    try:
        write_json(path, {"format": _FORMAT, "version": _VERSION, "seconds": seconds}, indent=None)
    except (OSError, HHTSimError):
        pass  # a hint: a read-only or vanished cache folder is not a batch's failure


def _clip_seconds(path: Path) -> float | None:
    """Frames x Frame Time of a BVH file, from its MOTION header (the file is not parsed)."""
    try:
        with open(path, "rb") as fh:
            head = b""
            while True:
                chunk = fh.read(1 << 16)
                head += chunk
                frames, dt = _FRAMES.search(head), _FRAME_TIME.search(head)
                if frames and dt:
                    return int(frames.group(1)) * float(dt.group(1))
                if not chunk or len(head) > 1 << 24:
                    return None
    except (OSError, ValueError):
        return None


def estimated_s(job: Job, settings: BatchSettings, clips: dict | None = None) -> float:
    """Seconds of motion the scenario works on (summed over its inputs); 0 when it cannot be
    read (it becomes an error row soon enough). ``clips``: path -> clip seconds already read
    (filled in; the scenarios of a sweep share their dances)."""
    from ..io.scenario import load_scenario

    try:
        scenario = load_scenario(job.path)
        paths = scenario.resolve_inputs(settings.data_root)
    except (HHTSimError, OSError, ValueError):
        return 0.0
    clips = {} if clips is None else clips
    total = 0.0
    for name, spec in scenario.inputs.items():
        if name not in paths:
            continue
        if paths[name] not in clips:
            clips[paths[name]] = _clip_seconds(paths[name])
        seconds = clips[paths[name]]
        if seconds is not None:
            total += _used_s(spec, seconds)
    return total * max(1, len(scenario.inputs))


def _used_s(spec, seconds: float) -> float:
    """The part of a ``seconds`` long clip an input spec uses."""
    if spec.span is not None:
        seconds *= max(0.0, float(spec.span[1]) - float(spec.span[0]))
    else:
        end = seconds if spec.end_s is None else min(seconds, float(spec.end_s))
        seconds = max(0.0, end - float(spec.start_s or 0.0))
        if spec.duration_s is not None:
            seconds = min(seconds, float(spec.duration_s))
    if spec.max_duration_s is not None:
        seconds = min(seconds, float(spec.max_duration_s))
    return seconds


#: At most this many unmeasured scenarios are estimated (each read takes a few ms on the
#: client before any scenario starts); beyond, they count as the median measured one.
MAX_ESTIMATES = 2_000
#: Jobs with both a measured and an estimated cost used to scale the estimates.
_SCALE_SAMPLE = 50


def longest_first(jobs: Sequence[Job], settings: BatchSettings,
                  measured: Mapping[str, float] | None = None) -> list[Job]:
    """``jobs`` by expected seconds, longest first (see the module docstring); ``measured``:
    :func:`read_costs` (read here when None)."""
    measured = read_costs(settings) if measured is None else measured
    known = [measured.get(cost_key(j, settings)) for j in jobs]
    unknown = sum(k is None for k in known)
    if unknown > MAX_ESTIMATES:  # reading them all would delay the first scenario (4 ms each)
        seen = sorted(k for k in known if k is not None)
        middle = seen[len(seen) // 2] if seen else 0.0
        known = [middle if k is None else k for k in known]
    elif unknown:
        clips: dict = {}
        sample = [(j, k) for j, k in zip(jobs, known) if k is not None][:_SCALE_SAMPLE]
        ratios = sorted(k / e for k, e in ((k, estimated_s(j, settings, clips)) for j, k in sample) if e > 0)
        scale = ratios[len(ratios) // 2] if ratios else 1.0
        known = [k if k is not None else scale * estimated_s(j, settings, clips) for j, k in zip(jobs, known)]
    order = sorted(range(len(jobs)), key=lambda i: -known[i])
    return [jobs[i] for i in order]
