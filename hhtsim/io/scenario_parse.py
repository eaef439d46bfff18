"""Reading a blend scenario: TOML text or a dict -> a checked :class:`Scenario`.

:func:`load_scenario` (a file) and :func:`scenario_from_dict` (an edited ``to_dict()``) check
every table (:func:`_build` and a reader per table), naming the file, the table and the key
of anything wrong.
"""

from __future__ import annotations

import copy
import os
import tomllib
from collections.abc import Mapping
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
from .scenario_schema import (
    ALIGN_KEYS,
    BEAT_KEYS,
    BEAT_SOURCES,
    DECOMPOSITION_KEYS,
    FLOOR_MODES,
    INPUT_KEYS,
    LENGTH_MODES,
    METHODS,
    MODES,
    OPERATIONS,
    OUTPUT_KEYS,
    REPRESENTATIONS,
    REST_FRAME,
    REST_POSE,
    ROOT_MODES,
    TOP_KEYS,
    _COMMON_OP,
    _NEEDS_WINDOW,
    _NO_IMFS,
    _Where,
    _bool,
    _choice,
    _freeze,
    _joints,
    _kind,
    _number,
    _span,
    _string,
    _thaw,
)
from .scenario_specs import (
    AlignSpec,
    Curve,
    DecompositionSpec,
    ImfSpec,
    InputSpec,
    Operation,
    OutputSpec,
    Scenario,
    WeightSpec,
)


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
