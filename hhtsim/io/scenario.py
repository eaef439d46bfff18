"""Blend scenarios: TOML recipes -> frozen dataclasses, checked before any heavy work.

A scenario names its dances, how they are aligned and decomposed, the operations on the
decompositions, the output, and a ``[check]`` table for the physics gate::

    description = "Fig. 2: Perfume upper body on salsa steps"

    [inputs.salsa]                    # one table per dance; the name is used below
    file = "cmu/60_01_scaled.bvh"     # under the data root (--data, HHTSIM_DATA) or next to this file
    span = [0.1, 0.9]                 # relative part of the clip (or start_s / end_s / duration_s)
    max_duration_s = 10.0
    beats = { joints = "feet", tempo_range_bpm = [120, 240] }

    [inputs.perfume]
    file = "perfume/aachan.bvh"

    [align]
    length = "crop"                   # crop | loop | stretch
    beats = true                      # piecewise-linear warp onto the base dance's beat grid

    [decomposition]
    method = "na-memd"
    seed = 0

    [[operations]]
    op = "replace"
    from = "perfume"
    joints = "upper"
    imfs = "all"

    [output]
    skeleton = "salsa"                # the base dance: its skeleton, timing and root placement
    fps = 40

An operation's ``gain``, ``weight`` and ``trend`` may vary over the output's time (keyframes
``[[time_s, value], ...]``) and ``weight`` and ``trend`` between joint groups
(``trend = { arms = 1.0, spine = 0.0 }``): :class:`WeightSpec`. Every operation but ``merge``
may take a window (``span`` or ``start_s`` / ``end_s``) faded in and out over ``fade_s``.

Every table rejects unknown keys, naming the file, the table, the key and the valid keys.
Times are in seconds or fractions of a clip and IMFs are chosen by index (1 = fastest,
-1 = slowest), by range, by count from either end or by frequency band, so a scenario does not
depend on one file's frame numbers. Checks that need the data (files present, IMF indices
within what the clip can hold, joint maps, frame rates) run in :mod:`hhtsim.edit.blend` before
decomposing.
"""

from __future__ import annotations

import copy
import difflib
import math
import os
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from .._limits import (
    MAX_BPM,
    MAX_DIRS,
    MAX_DURATION_S,
    MAX_FPS,
    MAX_GAIN,
    MAX_IMFS,
    MAX_ITERATIONS,
    MAX_NOISE_CHANNELS,
    MAX_SCALE,
    MAX_STRETCH,
    MAX_TRIALS,
)
from ..errors import ScenarioError
from .atomic import atomic_write_text

__all__ = [
    "OPERATIONS",
    "AlignSpec",
    "DecompositionSpec",
    "ImfSpec",
    "InputSpec",
    "Operation",
    "OutputSpec",
    "Scenario",
    "WeightSpec",
    "load_scenario",
    "resolve_data_root",
    "scenario_from_dict",
    "scenario_toml",
    "write_scenario",
]

DATA_ENV = "HHTSIM_DATA"
TOP_KEYS = ("description", "inputs", "align", "decomposition", "operations", "output", "check")
INPUT_KEYS = (
    "file", "rest_frame", "rest_pose", "start_s", "end_s", "duration_s", "span",
    "max_duration_s", "length_unit_m", "beats", "joint_map", "auto_map", "scale",
)
BEAT_KEYS = (
    "source", "audio", "bpm", "joints", "tempo_range_bpm", "start_bpm", "kind",
    "beats_per_bar", "tightness", "smooth_s",
)
ALIGN_KEYS = ("enabled", "length", "beats", "crossfade_s", "root", "max_stretch")
DECOMPOSITION_KEYS = (
    "method", "representation", "mode", "joints", "include_positions", "n_dirs",
    "noise_ratio", "seed", "max_imfs", "options",
)
OUTPUT_KEYS = ("skeleton", "fps", "floor", "lock_plants", "keep_root_trend", "separate_arms")
FLOOR_MODES = ("base", "median", "keep")
REST_FRAME = ("auto", "drop", "keep")
REST_POSE = ("auto", "zero", "first")
BEAT_SOURCES = ("motion", "audio", "fixed")
LENGTH_MODES = ("crop", "loop", "stretch")
ROOT_MODES = ("start", "mean", "keep")
METHODS = ("na-memd", "memd", "emd", "eemd", "ceemdan")
REPRESENTATIONS = ("rotvec", "euler")
MODES = ("joint", "separate")

_COMMON_OP = ("op", "label", "joints", "channels", "imfs")
#: A time window with raised-cosine fades: every operation but merge may take one (required by
#: paste and cut).
_WINDOW = ("start_s", "end_s", "span", "fade_s")
#: op -> (allowed keys beyond the common ones, required keys)
OPERATIONS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "gain": (("gain",) + _WINDOW, ("gain",)),
    "drop": (_WINDOW, ()),
    "add": (("from", "from_imfs", "gain") + _WINDOW, ("from",)),
    "subtract": (("from", "from_imfs", "gain") + _WINDOW, ("from",)),
    "replace": (("from", "from_imfs", "gain", "weight", "trend") + _WINDOW, ("from",)),
    "trend": (("from", "weight") + _WINDOW, ("from",)),
    "paste": (("from", "from_imfs", "weight", "trend", "source_start_s") + _WINDOW, ("from",)),
    "cut": (_WINDOW, ()),
    "merge": (("groups",), ("groups",)),
}
_NO_IMFS = ("trend", "merge")  # ops that take no ``imfs`` key
_NEEDS_WINDOW = ("paste", "cut")
#: Default ``fade_s`` of a window (seconds): each edge is a raised-cosine ramp this long.
DEFAULT_FADE_S = 0.25


# ------------------------------------------------------------------------------- helpers

class _Where:
    """Formats error locations: ``scenarios/x.toml: [inputs.salsa] start_s: ...``."""

    def __init__(self, source: str):
        self.source = source

    def error(self, table: str, message: str) -> ScenarioError:
        where = f" [{table}]" if table else ""
        return ScenarioError(f"{self.source}:{where} {message}")

    def keys(self, table: str, d: Mapping, valid) -> None:
        if not isinstance(d, Mapping):
            raise self.error(table, f"must be a table, got {_kind(d)}")
        for key in d:
            if key not in valid:
                close = difflib.get_close_matches(str(key), list(valid), n=1)
                hint = f" (did you mean {close[0]!r}?)" if close else ""
                raise self.error(
                    table, f"unknown key {key!r}{hint}; valid keys: {', '.join(valid)}"
                )


def _kind(v) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string",
            list: "an array", dict: "a table"}.get(type(v), type(v).__name__)


def _number(w: _Where, table: str, key: str, v, *, lo=None, hi=None, lo_open=False,
            integer=False) -> float | int:
    ok = isinstance(v, int) if integer else isinstance(v, (int, float))
    if isinstance(v, bool) or not ok:
        raise w.error(table, f"{key} = {v!r} must be {'an integer' if integer else 'a number'}")
    if not integer and not math.isfinite(v):
        raise w.error(table, f"{key} = {v!r} must be finite")
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise w.error(table, f"{key} = {v!r} must be {'>' if lo_open else '>='} {lo}")
    if hi is not None and v > hi:
        raise w.error(table, f"{key} = {v!r} must be <= {hi}")
    return int(v) if integer else float(v)


def _choice(w: _Where, table: str, key: str, v, choices) -> str:
    if v not in choices:
        raise w.error(table, f"{key} = {v!r} must be one of {', '.join(map(repr, choices))}")
    return v


def _bool(w: _Where, table: str, key: str, v) -> bool:
    if not isinstance(v, bool):
        raise w.error(table, f"{key} = {v!r} must be true or false")
    return v


def _string(w: _Where, table: str, key: str, v) -> str:
    if not isinstance(v, str) or not v.strip():
        raise w.error(table, f"{key} = {v!r} must be a non-empty string")
    return v


def _joints(w: _Where, table: str, key: str, v):
    """A group name, comma-separated names, or a list of names/groups."""
    if isinstance(v, str) and v.strip():
        return v
    if isinstance(v, list) and v and all(isinstance(s, str) and s.strip() for s in v):
        return tuple(v)
    raise w.error(table, f"{key} = {v!r} must be a group name (\"upper\"), joint names or a list of them")


def _span(w: _Where, table: str, key: str, v) -> tuple[float, float]:
    if not (isinstance(v, list) and len(v) == 2):
        raise w.error(table, f"{key} = {v!r} must be [first, last] fractions of the clip, e.g. [0.2, 0.8]")
    a, b = (_number(w, table, key, x, lo=0.0, hi=1.0) for x in v)
    if not a < b:
        raise w.error(table, f"{key} = {v!r}: the first fraction must be below the second")
    return a, b


def _freeze(v):
    if isinstance(v, dict):
        return MappingProxyType({k: _freeze(x) for k, x in v.items()})
    if isinstance(v, list):
        return tuple(_freeze(x) for x in v)
    return v


def _thaw(v):
    if isinstance(v, Mapping):
        return {k: _thaw(x) for k, x in v.items()}
    if isinstance(v, tuple):
        return [_thaw(x) for x in v]
    return v


# --------------------------------------------------------------------------------- IMFs

@dataclass(frozen=True)
class ImfSpec:
    """Which IMFs an operation touches, independent of how many a dance gives.

    ``kind`` is one of:

    ``"all"``
        every IMF.
    ``"index"``
        ``indices``: 1-based, 1 = the fastest IMF; negative from the slow end (-1 = the
        slowest IMF, the one just above the trend).
    ``"range"``
        ``first`` .. ``last`` inclusive, 1-based, negative from the slow end.
    ``"fastest"`` / ``"slowest"``
        ``count`` IMFs from that end.
    ``"band"``
        IMFs whose mean frequency (energy-weighted zero-crossing rate over the touched
        channels) lies in ``[min_hz, max_hz)``; either bound may be None.

    TOML: ``imfs = "all"``, ``imfs = 2``, ``imfs = [1, 2, -1]``, ``imfs = {first = 1, last = -3}``,
    ``imfs = {fastest = 2}``, ``imfs = {min_hz = 1.0, max_hz = 4.0}``.
    """

    kind: str = "all"
    indices: tuple[int, ...] = ()
    first: int | None = None
    last: int | None = None
    count: int | None = None
    min_hz: float | None = None
    max_hz: float | None = None

    def max_abs_index(self) -> int:
        """The largest |index| the spec names (0 when it names none): for the pre-check."""
        vals = list(self.indices) + [v for v in (self.first, self.last, self.count) if v is not None]
        return max((abs(v) for v in vals), default=0)

    def to_toml(self):
        if self.kind == "all":
            return "all"
        if self.kind == "index":
            return list(self.indices) if len(self.indices) != 1 else self.indices[0]
        if self.kind == "range":
            return {"first": self.first, "last": self.last}
        if self.kind in ("fastest", "slowest"):
            return {self.kind: self.count}
        return {k: v for k, v in (("min_hz", self.min_hz), ("max_hz", self.max_hz)) if v is not None}

    def describe(self) -> str:
        v = self.to_toml()
        return v if isinstance(v, str) else str(v).replace("'", "")

    @classmethod
    def parse(cls, value, w: _Where | None = None, table: str = "", key: str = "imfs") -> ImfSpec:
        w = w or _Where("<scenario>")

        def index(x):
            i = _number(w, table, key, x, lo=-MAX_IMFS, hi=MAX_IMFS, integer=True)
            if i == 0:
                raise w.error(table, f"{key}: IMF numbers start at 1 (fastest); -1 is the slowest, 0 is none")
            return i

        if value == "all":
            return cls("all")
        if isinstance(value, int) and not isinstance(value, bool):
            return cls("index", indices=(index(value),))
        if isinstance(value, list):
            if not value:
                raise w.error(table, f"{key} = [] selects no IMF; omit the key or use \"all\"")
            return cls("index", indices=tuple(index(x) for x in value))
        if isinstance(value, Mapping):
            keys = set(value)
            if keys == {"first", "last"}:
                return cls("range", first=index(value["first"]), last=index(value["last"]))
            if keys in ({"fastest"}, {"slowest"}):
                (kind,) = keys
                n = _number(w, table, f"{key}.{kind}", value[kind], lo=1, hi=MAX_IMFS, integer=True)
                return cls(kind, count=n)
            if keys and keys <= {"min_hz", "max_hz"}:
                lo = value.get("min_hz")
                hi = value.get("max_hz")
                lo = None if lo is None else _number(w, table, f"{key}.min_hz", lo, lo=0.0)
                hi = None if hi is None else _number(w, table, f"{key}.max_hz", hi, lo=0.0, lo_open=True)
                if lo is not None and hi is not None and not lo < hi:
                    raise w.error(table, f"{key}: min_hz = {lo} must be below max_hz = {hi}")
                return cls("band", min_hz=lo, max_hz=hi)
        raise w.error(
            table,
            f"{key} = {value!r}: use \"all\", an IMF number (1 = fastest, -1 = slowest), a list of "
            "them, {first = 1, last = 3}, {fastest = 2}, {slowest = 2} or {min_hz = 1.0, max_hz = 4.0}",
        )


# ------------------------------------------------------------------- weights over time

@dataclass(frozen=True)
class Curve:
    """A value over the output's time: a constant, or keyframes.

    ``times_s`` (seconds of the output, 0 = its first frame, strictly increasing) and
    ``values`` (the same length, at least 2) are interpolated by a monotone cubic (Fritsch-
    Carlson slopes, zero at the first and last key: :func:`hhtsim.edit.ops.keyframe_weights`),
    held at the first and last value outside the keys. ``value`` is the constant (None for
    keyframes).
    """

    value: float | None = None
    times_s: tuple[float, ...] = ()
    values: tuple[float, ...] = ()

    @property
    def is_constant(self) -> bool:
        return self.value is not None

    def to_toml(self):
        return self.value if self.is_constant else [[t, v] for t, v in zip(self.times_s, self.values)]


@dataclass(frozen=True)
class WeightSpec:
    """An operation's ``weight``, ``trend`` or ``gain`` beyond a plain number: keyframes over time,
    or (``weight`` and ``trend``) one value or keyframes per joint group.

    ``parts``: ``(group, Curve)`` pairs; ``group`` None means every channel of the operation,
    else a joint group or joint name (``"arms"``, ``"spine"``, ``"head"``, ``"lForeArm"``) taken
    within the operation's ``joints``. A joint in two listed groups takes the last one's value
    (``{ upper = 0.2, arms = 1.0 }``: the arms 1, the spine and head 0.2); a joint of the
    operation that no group names keeps the base dance (weight 0).

    TOML: ``weight = [[0.0, 0.0], [2.0, 1.0], [8.0, 1.0], [9.0, 0.0]]``,
    ``trend = { arms = 1.0, spine = 0.0, head = 0.0 }``,
    ``weight = { arms = [[0.0, 0.0], [3.0, 1.0]], spine = 0.5 }``.
    """

    parts: tuple[tuple[str | None, Curve], ...]

    @property
    def per_group(self) -> bool:
        return self.parts[0][0] is not None

    @property
    def groups(self) -> tuple[str, ...]:
        return tuple(g for g, _ in self.parts if g is not None)

    def max_time_s(self) -> float:
        """The last keyframe time (0 when every part is constant): for the pre-check."""
        return max((c.times_s[-1] for _, c in self.parts if not c.is_constant), default=0.0)

    def to_toml(self):
        if not self.per_group:
            return self.parts[0][1].to_toml()
        return {g: c.to_toml() for g, c in self.parts}


def _keyframes(w: _Where, table: str, key: str, v, lo, hi) -> Curve:
    """``[[time_s, value], ...]``: at least two keys, times strictly increasing."""
    example = f"{key} = [[0.0, 0.0], [2.0, 1.0]] ([time_s, value] pairs)"
    if not (isinstance(v, list) and len(v) >= 2 and all(isinstance(k, list) and len(k) == 2 for k in v)):
        raise w.error(table, f"{key} = {v!r}: keyframes must be at least two [time_s, value] pairs, e.g. "
                             f"{example}")
    times = [_number(w, table, f"{key}[{i}] time", k[0], lo=0.0, hi=MAX_DURATION_S) for i, k in enumerate(v)]
    values = [_number(w, table, f"{key}[{i}] value", k[1], lo=lo, hi=hi) for i, k in enumerate(v)]
    for a, b in zip(times, times[1:]):
        if not b > a:
            raise w.error(table, f"{key}: keyframe times must increase; {b:g} s comes after {a:g} s")
    return Curve(times_s=tuple(times), values=tuple(values))


def _weight(w: _Where, table: str, key: str, v, *, lo, hi, groups: bool, boolean: bool = False):
    """A plain number (or boolean, for ``trend``) as it is, else a :class:`WeightSpec`."""
    if isinstance(v, bool) and boolean:
        return v
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return _number(w, table, key, v, lo=lo, hi=hi)
    if isinstance(v, list):
        return WeightSpec(((None, _keyframes(w, table, key, v, lo, hi)),))
    if isinstance(v, Mapping) and groups:
        if not v:
            raise w.error(table, f"{key} = {{}} names no joint group; give e.g. {key} = {{ arms = 1.0, spine = 0.0 }}")
        parts = []
        for g, x in v.items():
            k = f"{key}.{g}"
            if isinstance(x, bool) or not isinstance(x, (int, float, list)):
                raise w.error(table, f"{k} = {x!r} must be a number or keyframes [[time_s, value], ...]")
            c = (Curve(value=_number(w, table, k, x, lo=lo, hi=hi)) if not isinstance(x, list)
                 else _keyframes(w, table, k, x, lo, hi))
            parts.append((str(g), c))
        return WeightSpec(tuple(parts))
    what = "true, false, " if boolean else ""
    per = (", or a table per joint group ({ arms = 1.0, spine = 0.0 })" if groups
           else " (per joint group: one operation per group, with joints = ...)")
    raise w.error(table, f"{key} = {v!r} must be {what}a number or keyframes [[time_s, value], ...]{per}")


# ---------------------------------------------------------------------------- the tables

@dataclass(frozen=True)
class InputSpec:
    """One dance of a scenario (``[inputs.<name>]``).

    Attributes
    ----------
    name : str
    file : str
        As written: absolute, or relative to the data root or to the scenario's folder.
    rest_frame : {"auto", "drop", "keep"}
        Frame 0 as a calibration pose: dropped when detected ("auto"), always, or never.
    rest_pose : {"auto", "zero", "first"}
        The rest posture for retargeting: the file's first frame when it is a rest frame
        ("auto", else the zero pose), the zero pose, or the first frame.
    start_s, end_s, duration_s : float or None
        Part of the clip (after dropping the rest frame), seconds from its start.
    span : (float, float) or None
        Part of the clip as fractions of its length (instead of start_s/end_s).
    max_duration_s : float or None
        At most this long (applied after ``span`` / ``start_s``).
    length_unit_m : float or None
        Metres per file unit; detected when omitted.
    beats : Mapping
        Keywords for the beat tracker (``source`` = "motion", "audio" or "fixed"; ``audio``;
        ``bpm``; ``joints`` (a group such as "feet"); ``tempo_range_bpm``; ...).
    joint_map : Mapping
        Source joint -> output-skeleton joint, added to (or, with ``auto_map = false``,
        replacing) the map found from the joint groups.
    auto_map : bool
    scale : float or None
        Root translation factor when retargeting; None: the leg-length ratio.
    """

    name: str
    file: str
    rest_frame: str = "auto"
    rest_pose: str = "auto"
    start_s: float | None = None
    end_s: float | None = None
    duration_s: float | None = None
    span: tuple[float, float] | None = None
    max_duration_s: float | None = None
    length_unit_m: float | None = None
    beats: Mapping = field(default_factory=lambda: MappingProxyType({}))
    joint_map: Mapping = field(default_factory=lambda: MappingProxyType({}))
    auto_map: bool = True
    scale: float | None = None


@dataclass(frozen=True)
class AlignSpec:
    """``[align]``: how the dances are brought to one clock and one place.

    Attributes
    ----------
    enabled : bool
        False: no resampling, warping or root placement; every input must have the output fps
        (lengths are cropped to the shortest).
    length : {"crop", "loop", "stretch"}
        Common length: crop to the shortest, loop shorter dances to the base's length with a
        cross-fade, or stretch every dance uniformly to the base's length.
    beats : bool
        Warp each dance piecewise-linearly so its beats fall on the base dance's beats.
    crossfade_s : float
        Cross-fade of a loop seam, seconds.
    root : {"start", "mean", "keep"}
        Turn and shift each dance about the vertical so its root starts (or is on average)
        where and facing where the base dance's root does; "keep" leaves it.
    max_stretch : float
        Largest local speed change the beat warp may make (a larger one is a tempo octave
        error: an error names the tempi).
    """

    enabled: bool = True
    length: str = "crop"
    beats: bool = False
    crossfade_s: float = 0.5
    root: str = "start"
    max_stretch: float = 1.6


@dataclass(frozen=True)
class DecompositionSpec:
    """``[decomposition]``: the representation and the (joint) decomposition.

    ``options`` holds further keywords of the method (validated against the method's config
    before decomposing); ``n_dirs``, ``noise_ratio``, ``seed`` and ``max_imfs`` are the
    common ones, kept as keys of their own.
    """

    method: str = "na-memd"
    representation: str = "rotvec"
    mode: str = "joint"
    joints: Any = "all"
    include_positions: bool = True
    n_dirs: int | None = None
    noise_ratio: float | None = None
    seed: int = 0
    max_imfs: int | None = None
    options: Mapping = field(default_factory=lambda: MappingProxyType({}))

    def method_options(self) -> dict:
        """Keywords for the decomposition method (only those given)."""
        out = {"seed": self.seed}
        for k in ("n_dirs", "noise_ratio", "max_imfs"):
            v = getattr(self, k)
            if v is not None:
                out[k] = v
        out.update(_thaw(self.options))
        return out


@dataclass(frozen=True)
class OutputSpec:
    """``[output]``: the base dance (whose skeleton, timing and place the blend takes), fps, and
    ``floor``, for a blend whose operations touch the root or the legs (a trend of one dance
    under the IMFs of another need not keep its feet on the floor): "base" lifts or lowers it
    frame by frame so its lowest point is on the base dance's floor wherever the dances it is
    made of stand (jumps in between keep their own flight); "median" by one constant, so its
    median lowest point is the base's; "keep" leaves it.

    ``lock_plants``: "auto" (default) pins the base dance's foot plants on a blend whose
    operations change the legs or the root (after ``floor``; :mod:`hhtsim.edit.plants`), true
    on any blend, false never. ``keep_root_trend``: true gives the blend the base dance's root
    trend (its travel, facing and pelvis height) whatever the operations took, so a trend swap
    changes the posture but not where the dancer goes. ``separate_arms``: true moves hands,
    forearms and upper arms out of the body where the blend has a contact its dances do not
    (:func:`hhtsim.physics.contacts_pass.separate_limbs`; run by the ``blend`` command and the
    batch, which give :func:`hhtsim.edit.blend.run_blend` the physics pass)."""

    skeleton: str
    fps: float | None = None
    floor: str = "base"
    lock_plants: str | bool = "auto"
    keep_root_trend: bool = False
    separate_arms: bool = False


@dataclass(frozen=True)
class Operation:
    """One ``[[operations]]`` entry.

    Attributes
    ----------
    index : int
        0-based position in the list (errors and reports say ``operations[index]``).
    op : str
        A key of :data:`OPERATIONS`.
    params : Mapping
        The entry's other keys as written (``imfs`` and ``from_imfs`` as :class:`ImfSpec`;
        ``gain``, ``weight`` and ``trend`` as a float (``trend`` also a bool) when written as a
        plain value, else as a :class:`WeightSpec`: keyframes or a table per joint group).
    """

    index: int
    op: str
    params: Mapping

    @property
    def label(self) -> str:
        return str(self.params.get("label") or f"operations[{self.index}] {self.op}")

    def get(self, key: str, default=None):
        return self.params.get(key, default)

    @property
    def source(self) -> str | None:
        return self.params.get("from")


@dataclass(frozen=True, eq=False)
class Scenario:
    """A validated blend scenario.

    Attributes
    ----------
    path : Path or None
        The TOML file (None when built from a dict).
    base_dir : Path
        Folder that relative input paths are tried against (after the data root).
    description : str
    inputs : Mapping[str, InputSpec]
        In file order.
    align : AlignSpec
    decomposition : DecompositionSpec
    operations : tuple of Operation
    output : OutputSpec
    check : Mapping
        The raw ``[check]`` table, read by the physics gate (``Thresholds.from_dict``); this
        layer cannot know its keys, so ``hhtsim blend`` (with or without ``--check``) and
        ``hhtsim batch`` validate it as soon as they load the scenario.
    """

    path: Path | None
    base_dir: Path
    description: str
    inputs: Mapping[str, InputSpec]
    align: AlignSpec
    decomposition: DecompositionSpec
    operations: tuple[Operation, ...]
    output: OutputSpec
    check: Mapping
    raw: Mapping
    #: What messages call a scenario built from a dict (``scenario_from_dict(source=...)``).
    label: str = "<scenario>"

    @property
    def name(self) -> str:
        return self.path.stem if self.path is not None else "scenario"

    @property
    def base(self) -> str:
        """Name of the dance whose skeleton the output uses."""
        return self.output.skeleton

    @property
    def source(self) -> str:
        return str(self.path) if self.path is not None else self.label

    def to_dict(self, *, rebase_to: str | os.PathLike | None = None) -> dict:
        """The TOML-shaped dict as written (a deep copy, safe to edit).

        ``rebase_to``: rewrite input and audio paths that exist relative to this scenario's
        folder so they are relative to another folder (for writing an edited copy there).
        Names found under the data root are kept as written.
        """
        d = copy.deepcopy(_thaw(self.raw))
        if rebase_to is not None:
            new = Path(rebase_to).resolve()
            for spec in d.get("inputs", {}).values():
                if not isinstance(spec, dict):
                    continue
                spec["file"] = self._rebase(spec.get("file"), new)
                beats = spec.get("beats")
                if isinstance(beats, dict) and "audio" in beats:
                    beats["audio"] = self._rebase(beats["audio"], new)
        return d

    def _rebase(self, p, new: Path):
        if not isinstance(p, str) or os.path.isabs(p):
            return p
        here = self.base_dir / p
        return os.path.relpath(here.resolve(), new) if here.exists() else p

    def resolve_file(self, file: str, data_root: str | os.PathLike | None = None,
                     *, what: str = "file") -> Path:
        """The path of an input file: absolute as is, else under the data root (``data_root``
        or $HHTSIM_DATA), else relative to the scenario's folder. Errors list where it looked."""
        p = Path(os.path.expanduser(file))
        tried = []
        if p.is_absolute():
            tried.append(p)
        else:
            root = resolve_data_root(data_root)
            if root is not None:
                tried.append(root / p)
            tried.append(self.base_dir / p)
        for cand in tried:
            if cand.is_file():
                return cand
        folders = [t for t in tried if t.is_dir()]
        if folders:  # file = "." or a dance's folder: not "not found", it names a folder
            raise ScenarioError(f"{self.source}: {what} {file!r} is a folder ({folders[0]}); "
                                "give the path of a BVH file in it")
        looked = ", ".join(str(t) for t in tried)
        hint = "" if resolve_data_root(data_root) is not None or p.is_absolute() else (
            f"; give the data folder with --data or {DATA_ENV}")
        raise ScenarioError(f"{self.source}: {what} {file!r} not found (looked at {looked}){hint}")

    def resolve_inputs(self, data_root=None) -> dict[str, Path]:
        """Every input's path (and audio file), checked to exist; name -> Path."""
        out = {}
        for name, spec in self.inputs.items():
            out[name] = self.resolve_file(spec.file, data_root, what=f"[inputs.{name}] file")
            audio = spec.beats.get("audio")
            if audio is not None:
                self.resolve_file(audio, data_root, what=f"[inputs.{name}.beats] audio")
        return out


def resolve_data_root(data_root=None) -> Path | None:
    """``data_root`` if given, else $HHTSIM_DATA, else None."""
    if data_root is not None:
        return Path(data_root)
    env = os.environ.get(DATA_ENV)
    return Path(env) if env else None


# ------------------------------------------------------------------------------ parsing

def load_scenario(path: str | os.PathLike) -> Scenario:
    """Read and validate a scenario TOML file.

    Raises
    ------
    ScenarioError
        For a missing or unreadable file, TOML syntax errors (with line and column), unknown
        keys (listing the valid ones) and values of the wrong type or range.
    """
    p = Path(path)
    if p.is_dir():
        raise ScenarioError(f"{p}: is a folder; give a scenario .toml file")
    try:
        text = p.read_bytes().decode("utf-8")
    except FileNotFoundError:
        raise ScenarioError(f"{p}: no such scenario file") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"{p}: not a text (UTF-8 TOML) file") from None
    except OSError as exc:
        raise ScenarioError(f"{p}: cannot read ({exc.strerror})") from None
    try:
        d = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{p}: invalid TOML: {exc}") from None
    return _build(d, path=p, base_dir=p.resolve().parent, source=str(p))


def scenario_from_dict(d: Mapping, *, base_dir: str | os.PathLike = ".",
                       source: str = "<scenario>") -> Scenario:
    """Validate a TOML-shaped dict (e.g. an edited ``Scenario.to_dict()``)."""
    return _build(copy.deepcopy(_thaw(d)), path=None, base_dir=Path(base_dir).resolve(), source=source)


def _build(d: dict, *, path: Path | None, base_dir: Path, source: str) -> Scenario:
    w = _Where(source)
    w.keys("", d, TOP_KEYS)
    description = d.get("description", "")
    if not isinstance(description, str):
        raise w.error("", f"description = {description!r} must be a string")
    raw_inputs = d.get("inputs")
    if not isinstance(raw_inputs, Mapping) or not raw_inputs:
        raise w.error("", "needs an [inputs.<name>] table per dance, e.g. [inputs.salsa] file = \"cmu/60_01_scaled.bvh\"")
    inputs = {name: _input(w, str(name), spec) for name, spec in raw_inputs.items()}
    align = _align(w, d.get("align", {}))
    decomposition = _decomposition(w, d.get("decomposition", {}))
    output = _output(w, d.get("output", {}), inputs)
    raw_ops = d.get("operations", [])
    if not isinstance(raw_ops, list):
        raise w.error("", "operations must be an array of tables: [[operations]]")
    operations = tuple(_operation(w, i, op, inputs) for i, op in enumerate(raw_ops))
    check = d.get("check", {})
    if not isinstance(check, Mapping):
        raise w.error("", f"check must be a table, got {_kind(check)}")
    return Scenario(
        path=path, base_dir=base_dir, description=description, inputs=MappingProxyType(inputs),
        align=align, decomposition=decomposition, operations=operations, output=output,
        check=_freeze(dict(check)), raw=_freeze(d), label=source,
    )


def _input(w: _Where, name: str, spec) -> InputSpec:
    t = f"inputs.{name}"
    if isinstance(spec, str):
        raise w.error(t, f"must be a table; write [inputs.{name}] file = {spec!r}")
    w.keys(t, spec, INPUT_KEYS)
    if "file" not in spec:
        raise w.error(t, "needs file = \"<path of the BVH file>\"")
    kw: dict[str, Any] = {"name": name, "file": _string(w, t, "file", spec["file"])}
    if "rest_frame" in spec:
        kw["rest_frame"] = _choice(w, t, "rest_frame", spec["rest_frame"], REST_FRAME)
    if "rest_pose" in spec:
        kw["rest_pose"] = _choice(w, t, "rest_pose", spec["rest_pose"], REST_POSE)
    for k in ("start_s",):
        if k in spec:
            kw[k] = _number(w, t, k, spec[k], lo=0.0, hi=MAX_DURATION_S)
    for k in ("end_s", "duration_s", "max_duration_s"):
        if k in spec:
            kw[k] = _number(w, t, k, spec[k], lo=0.0, lo_open=True, hi=MAX_DURATION_S)
    if "length_unit_m" in spec:
        kw["length_unit_m"] = _number(w, t, "length_unit_m", spec["length_unit_m"], lo=0.0, lo_open=True)
    if "scale" in spec:
        kw["scale"] = _number(w, t, "scale", spec["scale"], lo=0.0, lo_open=True, hi=MAX_SCALE)
    if "span" in spec:
        kw["span"] = _span(w, t, "span", spec["span"])
        if "start_s" in spec or "end_s" in spec or "duration_s" in spec:
            raise w.error(t, "give either span = [a, b] or start_s / end_s / duration_s, not both")
    if "end_s" in kw and "duration_s" in kw:
        raise w.error(t, "give end_s or duration_s, not both")
    if "end_s" in kw and kw["end_s"] <= kw.get("start_s", 0.0):
        raise w.error(t, f"end_s = {kw['end_s']} must be after start_s = {kw.get('start_s', 0.0)}")
    if "beats" in spec:
        kw["beats"] = _beats(w, f"{t}.beats", spec["beats"])
    if "joint_map" in spec:
        jm = spec["joint_map"]
        if not isinstance(jm, Mapping):
            raise w.error(t, f"joint_map must be a table of source joint = output joint, got {_kind(jm)}")
        for src, dst in jm.items():
            _string(w, f"{t}.joint_map", repr(src), dst)
        kw["joint_map"] = MappingProxyType(dict(jm))
    if "auto_map" in spec:
        kw["auto_map"] = _bool(w, t, "auto_map", spec["auto_map"])
    if not kw.get("auto_map", True) and not kw.get("joint_map"):
        raise w.error(t, "auto_map = false needs a joint_map table (source joint = output joint)")
    return InputSpec(**kw)


def _beats(w: _Where, t: str, b) -> Mapping:
    w.keys(t, b, BEAT_KEYS)
    out: dict[str, Any] = {}
    for k, v in b.items():
        if k == "source":
            out[k] = _choice(w, t, k, v, BEAT_SOURCES)
        elif k == "audio":
            out[k] = _string(w, t, k, v)
        elif k == "joints":
            out[k] = _joints(w, t, k, v)
        elif k == "kind":
            out[k] = _string(w, t, k, v)
        elif k == "beats_per_bar":
            out[k] = _number(w, t, k, v, lo=1, hi=32, integer=True)
        elif k == "tempo_range_bpm":
            if not (isinstance(v, list) and len(v) == 2):
                raise w.error(t, f"tempo_range_bpm = {v!r} must be [low, high] in BPM, e.g. [120, 240]")
            lo, hi = (_number(w, t, k, x, lo=0.0, lo_open=True, hi=MAX_BPM) for x in v)
            if not lo < hi:
                raise w.error(t, f"tempo_range_bpm = {v!r}: low must be below high")
            out[k] = (lo, hi)
        elif k == "smooth_s":
            out[k] = _number(w, t, k, v, lo=0.0, hi=MAX_DURATION_S)
        elif k in ("bpm", "start_bpm"):
            out[k] = _number(w, t, k, v, lo=0.0, lo_open=True, hi=MAX_BPM)
        else:  # tightness
            out[k] = _number(w, t, k, v, lo=0.0, lo_open=True)
    source = out.get("source", "audio" if "audio" in out else "motion")
    if source == "audio" and "audio" not in out:
        raise w.error(t, "source = \"audio\" needs audio = \"<music file>\"")
    if source == "fixed" and "bpm" not in out:
        raise w.error(t, "source = \"fixed\" needs bpm = <tempo>")
    if source != "motion":
        motion_only = sorted(set(out) & {"joints", "kind", "smooth_s"})
        if motion_only:
            raise w.error(t, f"{', '.join(motion_only)} apply to beats from the motion, not source = {source!r}")
    if source != "audio" and "audio" in out:
        raise w.error(t, f"audio is used with source = \"audio\", not {source!r}")
    out["source"] = source
    return MappingProxyType(out)


def _align(w: _Where, a) -> AlignSpec:
    t = "align"
    w.keys(t, a, ALIGN_KEYS)
    kw: dict[str, Any] = {}
    for k in ("enabled", "beats"):
        if k in a:
            kw[k] = _bool(w, t, k, a[k])
    if "length" in a:
        kw["length"] = _choice(w, t, "length", a["length"], LENGTH_MODES)
    if "root" in a:
        kw["root"] = _choice(w, t, "root", a["root"], ROOT_MODES)
    if "crossfade_s" in a:
        kw["crossfade_s"] = _number(w, t, "crossfade_s", a["crossfade_s"], lo=0.0, hi=MAX_DURATION_S)
    if "max_stretch" in a:
        kw["max_stretch"] = _number(w, t, "max_stretch", a["max_stretch"], lo=1.0, lo_open=True,
                                    hi=MAX_STRETCH)
    if not kw.get("enabled", True):
        on = [k for k in ("beats",) if kw.get(k)] + [k for k in ("length", "root") if k in kw]
        if on:
            raise w.error(t, f"enabled = false turns alignment off; remove {', '.join(on)}")
    return AlignSpec(**kw)


#: Size-like method options bounded here, before any output folder is made (the method's
#: config checks the same bounds again, for Python callers).
_SIZE_OPTIONS = {"trials": MAX_TRIALS, "noise_channels": MAX_NOISE_CHANNELS,
                 "max_iterations": MAX_ITERATIONS, "n_sifts": MAX_ITERATIONS}


def _decomposition(w: _Where, d) -> DecompositionSpec:
    t = "decomposition"
    w.keys(t, d, DECOMPOSITION_KEYS)
    kw: dict[str, Any] = {}
    if "method" in d:
        kw["method"] = _choice(w, t, "method", d["method"], METHODS)
    if "representation" in d:
        kw["representation"] = _choice(w, t, "representation", d["representation"], REPRESENTATIONS)
    if "mode" in d:
        kw["mode"] = _choice(w, t, "mode", d["mode"], MODES)
    if "joints" in d:
        kw["joints"] = _joints(w, t, "joints", d["joints"])
    if "include_positions" in d:
        kw["include_positions"] = _bool(w, t, "include_positions", d["include_positions"])
    if "n_dirs" in d:
        kw["n_dirs"] = _number(w, t, "n_dirs", d["n_dirs"], lo=1, hi=MAX_DIRS, integer=True)
    if "max_imfs" in d:
        kw["max_imfs"] = _number(w, t, "max_imfs", d["max_imfs"], lo=1, hi=MAX_IMFS, integer=True)
    if "seed" in d:
        kw["seed"] = _number(w, t, "seed", d["seed"], lo=0, integer=True)
    if "noise_ratio" in d:
        kw["noise_ratio"] = _number(w, t, "noise_ratio", d["noise_ratio"], lo=0.0)
    if "options" in d:
        opts = d["options"]
        if not isinstance(opts, Mapping):
            raise w.error(t, f"options must be a table of method keywords, got {_kind(opts)}")
        dup = sorted(set(opts) & set(DECOMPOSITION_KEYS))
        if dup:
            raise w.error(f"{t}.options", f"{', '.join(dup)} belong(s) in [decomposition] itself")
        for k, hi in _SIZE_OPTIONS.items():  # the rest is checked by the method's config
            if k in opts:
                _number(w, f"{t}.options", k, opts[k], lo=1, hi=hi, integer=True)
        kw["options"] = _freeze(dict(opts))
    return DecompositionSpec(**kw)


def _output(w: _Where, o, inputs: Mapping[str, InputSpec]) -> OutputSpec:
    t = "output"
    w.keys(t, o, OUTPUT_KEYS)
    names = list(inputs)
    if "skeleton" in o:
        base = _string(w, t, "skeleton", o["skeleton"])
        if base not in inputs:
            raise w.error(t, f"skeleton = {base!r} names no input; inputs: {', '.join(names)}")
    elif len(names) == 1:
        base = names[0]
    else:
        raise w.error(t, f"needs skeleton = \"<input name>\": the dance whose skeleton the blend uses ({', '.join(names)})")
    fps = None
    if "fps" in o:
        fps = _number(w, t, "fps", o["fps"], lo=0.0, lo_open=True, hi=MAX_FPS)
    floor = _choice(w, t, "floor", o["floor"], FLOOR_MODES) if "floor" in o else "base"
    lock = o.get("lock_plants", "auto")
    # "auto" or a boolean; not "true"/1, which TOML keeps apart from true
    if not (lock == "auto" and isinstance(lock, str)) and not isinstance(lock, bool):
        raise w.error(t, f"lock_plants = {lock!r} must be \"auto\", true or false")
    keep_root = _bool(w, t, "keep_root_trend", o["keep_root_trend"]) if "keep_root_trend" in o else False
    arms = _bool(w, t, "separate_arms", o["separate_arms"]) if "separate_arms" in o else False
    return OutputSpec(skeleton=base, fps=fps, floor=floor, lock_plants=lock, keep_root_trend=keep_root,
                      separate_arms=arms)


def _operation(w: _Where, i: int, op, inputs: Mapping[str, InputSpec]) -> Operation:
    t = f"operations[{i}]"
    if not isinstance(op, Mapping):
        raise w.error(t, f"must be a table, got {_kind(op)}")
    kind = op.get("op")
    if kind not in OPERATIONS:
        raise w.error(t, f"op = {kind!r} must be one of {', '.join(OPERATIONS)}")
    extra, required = OPERATIONS[kind]
    valid = tuple(k for k in _COMMON_OP if not (k == "imfs" and kind in _NO_IMFS)) + extra
    if kind == "merge":
        valid = ("op", "label", "groups")
    w.keys(f"{t} ({kind})", op, valid)
    for k in required:
        if k not in op:
            raise w.error(f"{t} ({kind})", f"needs {k} = ...")
    p: dict[str, Any] = {}
    for k, v in op.items():
        if k in ("op", "label"):
            p[k] = _string(w, t, k, v)
        elif k == "from":
            if v not in inputs:
                raise w.error(t, f"from = {v!r} names no input; inputs: {', '.join(inputs)}")
            p[k] = v
        elif k in ("imfs", "from_imfs"):
            p[k] = ImfSpec.parse(v, w, t, k)
        elif k == "joints" or k == "channels":
            p[k] = _joints(w, t, k, v)
        elif k in ("gain",):
            # per joint group: one gain operation per group (``joints``)
            g = _weight(w, t, k, v, lo=None, hi=None, groups=False)
            top = g if isinstance(g, float) else max(abs(x) for x in g.parts[0][1].values)
            if abs(top) > MAX_GAIN:  # beyond it the rebuilt rotations overflow (_limits.MAX_GAIN)
                raise w.error(t, f"gain = {v!r}: |gain| must be <= {MAX_GAIN:g} (larger gains "
                                 "overflow the joint rotations)")
            p[k] = g
        elif k == "weight":
            p[k] = _weight(w, t, k, v, lo=0.0, hi=1.0, groups=True)
        elif k in ("trend",):
            p[k] = _weight(w, t, k, v, lo=0.0, hi=1.0, groups=True, boolean=True)
        elif k in ("start_s", "source_start_s", "fade_s"):
            p[k] = _number(w, t, k, v, lo=0.0, hi=MAX_DURATION_S)
        elif k == "end_s":
            p[k] = _number(w, t, k, v, lo=0.0, lo_open=True, hi=MAX_DURATION_S)
        elif k == "span":
            p[k] = _span(w, t, k, v)
        elif k == "groups":
            p[k] = _merge_groups(w, t, v)
    if "span" in p and ("start_s" in p or "end_s" in p):
        raise w.error(t, "give either span = [a, b] or start_s / end_s, not both")
    windowed = any(k in p for k in ("span", "start_s", "end_s"))
    if kind in _NEEDS_WINDOW and not (windowed and ("span" in p or "start_s" in p)):
        raise w.error(t, f"{kind} needs a window: span = [a, b] (fractions) or start_s / end_s (seconds)")
    if "fade_s" in p and not windowed:
        raise w.error(t, "fade_s fades a window in and out; give span = [a, b] or start_s / end_s too")
    if "end_s" in p and p["end_s"] <= p.get("start_s", 0.0):
        raise w.error(t, f"end_s = {p['end_s']} must be after start_s = {p.get('start_s', 0.0)}")
    if "from_imfs" in p and "imfs" not in p:
        raise w.error(t, "from_imfs needs imfs (where the source's IMFs go)")
    return Operation(index=i, op=kind, params=MappingProxyType(p))


def _merge_groups(w: _Where, t: str, v) -> tuple[tuple[int, ...], ...]:
    msg = f"groups = {v!r} must be runs of consecutive IMF numbers, e.g. [[1, 2], [4, 5, 6]]"
    if not (isinstance(v, list) and v and all(isinstance(g, list) and len(g) >= 2 for g in v)):
        raise w.error(t, msg)
    out = []
    for g in v:
        idx = [_number(w, t, "groups", x, lo=1, hi=MAX_IMFS, integer=True) for x in g]
        if idx != list(range(idx[0], idx[0] + len(idx))):
            raise w.error(t, msg)
        out.append(tuple(idx))
    return tuple(out)


# ------------------------------------------------------------------------------ writing

def _toml_key(k: str) -> str:
    import re

    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _toml_str(k)


def _toml_str(s: str) -> str:
    out = s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n").replace("\t", "\\t")
    return f'"{out}"'


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if not math.isfinite(v):
            raise ScenarioError(f"cannot write {v} in a scenario (TOML numbers must be finite here)")
        return repr(v)
    if isinstance(v, str):
        return _toml_str(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{_toml_key(str(k))} = {_toml_value(x)}" for k, x in v.items()) + "}"
    if isinstance(v, os.PathLike):
        return _toml_str(os.fspath(v))
    if hasattr(v, "item"):  # numpy scalars
        return _toml_value(v.item())
    raise ScenarioError(f"cannot write {type(v).__name__} {v!r} in a scenario")


def scenario_toml(d: Mapping) -> str:
    """TOML text of a scenario dict (``Scenario.to_dict()`` shape); ``tomllib`` reads it back equal.

    Top-level scalars first, then one table per input (sub-tables such as ``beats`` and
    ``joint_map`` inline), ``[align]``, ``[decomposition]``, ``[[operations]]``, ``[output]``
    and ``[check]`` (nested tables of ``[check]`` as sub-tables).
    """
    d = _thaw(d)
    lines: list[str] = []
    for k, v in d.items():
        if not isinstance(v, (Mapping, list)) or (isinstance(v, list) and k != "operations"):
            lines.append(f"{_toml_key(k)} = {_toml_value(v)}")

    def table(name: str, t: Mapping) -> None:
        scalars = {k: v for k, v in t.items() if not (isinstance(v, Mapping) and name == "check")}
        lines.append("")
        lines.append(f"[{name}]")
        for k, v in scalars.items():
            lines.append(f"{_toml_key(str(k))} = {_toml_value(v)}")
        for k, v in t.items():
            if isinstance(v, Mapping) and name == "check":
                table(f"{name}.{_toml_key(str(k))}", v)

    for name, spec in d.get("inputs", {}).items():
        table(f"inputs.{_toml_key(str(name))}", spec)
    for key in ("align", "decomposition"):
        if key in d:
            table(key, d[key])
    for op in d.get("operations", []):
        lines.append("")
        lines.append("[[operations]]")
        for k, v in op.items():
            lines.append(f"{_toml_key(str(k))} = {_toml_value(v)}")
    for key in ("output", "check"):
        if key in d:
            table(key, d[key])
    return "\n".join(lines).lstrip("\n") + "\n"


def write_scenario(scenario: Scenario | Mapping, path: str | os.PathLike) -> Path:
    """Write a scenario (or its dict) as TOML atomically; the text is validated first."""
    d = scenario.to_dict() if isinstance(scenario, Scenario) else scenario
    text = scenario_toml(d)
    scenario_from_dict(tomllib.loads(text), base_dir=Path(path).parent, source=str(path))
    return atomic_write_text(path, text)
