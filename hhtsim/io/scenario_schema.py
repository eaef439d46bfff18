"""What a blend scenario may hold: its tables' keys and choices, and the checked reading of values.

The valid keys of every table (:data:`TOP_KEYS`, :data:`INPUT_KEYS`, ...; the operations' in
:data:`OPERATIONS`), the choices of every mode, :data:`DEFAULT_FADE_S`, and the readers of one
value (number, choice, bool, string, joints, span) that name the file, the table and the key
when a value is wrong (:class:`_Where`); raw tables frozen and thawed.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from types import MappingProxyType

from ..errors import ScenarioError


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
