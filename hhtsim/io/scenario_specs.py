"""The frozen dataclasses a blend scenario is read into, and the data root.

:class:`Scenario` and its tables: :class:`InputSpec`, :class:`AlignSpec`,
:class:`DecompositionSpec`, :class:`OutputSpec`, :class:`Operation`; IMF choices
(:class:`ImfSpec`) and weights over time and joint groups (:class:`Curve`, :class:`WeightSpec`);
:func:`resolve_data_root`.
"""

from __future__ import annotations

import copy
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from .._limits import MAX_IMFS
from ..errors import ScenarioError
from .scenario_schema import DATA_ENV, _number, _thaw, _Where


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
        """The largest ``|index|`` the spec names (0 when it names none): for the pre-check."""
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
