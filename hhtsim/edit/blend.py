"""Run a blend scenario: read, align, retarget, decompose (cached), edit, rebuild, measure.

:func:`run_blend` is the whole recipe of a :class:`~hhtsim.io.scenario.Scenario`:

1. **Check** (:func:`prepare_blend`, before any heavy work): input files exist, BVH files
   parse, time ranges fit the clips, frame rates agree when alignment is off, every skeleton
   maps onto the output skeleton, the joint groups and IMF numbers of the operations make
   sense, the decomposition options belong to the method.
2. **Align**: each dance is cut to its part, beat-tracked if asked (the base on its part, the
   others on their whole take, all on like accents: :func:`like_accent_options`), time-mapped
   onto the base dance's clock (resample, uniform stretch or piecewise-linear beat warp, in one
   interpolation), looped if short, retargeted onto the base skeleton
   (:func:`hhtsim.edit.retarget.retarget`) and placed on the floor where the base dance starts
   (:func:`hhtsim.edit.align.place_root`).
3. **Signals**: every dance in the same signal layout with *one* rotation reference, the base
   dance's mean rotations (``to_signals(reference=...)``), so a joint of one dance means the
   same as in another and IMFs and trends can be exchanged. The root's heading and position are
   signals too (metres, heading unwrapped), so a trend swap carries the other dance's travel
   and facing. Channels that do not move in any dance are not decomposed.
4. **Decompose** all dances in one NA-MEMD (``mode = "joint"``: IMF k is the same band in every
   dance; :func:`hhtsim.hht.decompose_together`) or one by one, through the content-addressed
   :class:`hhtsim.hht.cache.DecompositionCache`.
5. **Operations** in order on a copy of the base dance's decomposition
   (:mod:`hhtsim.edit.ops`; keyframed and per-joint-group gains and weights as arrays over
   frames and channels, windows faded in and out: :func:`_apply`), then **reconstruct** -> ``from_signals`` -> a Motion on the base
   skeleton with that file's channel layout and units.
6. **Fidelity** (:mod:`hhtsim.edit.fidelity`): how much of each operation's target band comes
   from the intended source, posture distances for trend operations, the deviation of joints
   no operation touched, and the BVH round trip.
7. **Beat alignment** (:func:`beat_alignment_report`, with beat warping): how the accents of the
   joints the operations change fall on the base dance's beats (and any music), in the blend
   and in each aligned dance: Bailando's BAS and the circular phase lock against seeded nulls.
"""

from __future__ import annotations

import datetime
import fnmatch
import hashlib
import os
import platform
import time
import warnings
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path
from types import MappingProxyType

import numpy as np

from .._progress import note, progress
from .._validate import same_rate
from .._version import __version__, source_digest
from ..errors import HHTSimError, ParameterError, ScenarioError
from ..hht.decomposition import Decomposition
from ..io.scenario import DEFAULT_FADE_S, ImfSpec, Scenario, WeightSpec, load_scenario
from ..motion.groups import joint_groups, select_joints
from ..motion.motion import Motion
from ..motion.represent import Signals, from_signals, to_signals
from . import ops as _ops
from .align import (
    beat_time_map,
    dropped_anchors_warning,
    ground_transform,
    loop,
    place_root,
    stretch_time_map,
)
from .retarget import (
    RestPose,
    bone_agreement,
    floor_height_m,
    joint_map,
    leg_length_m,
    lowest_point_m,
    missing_core_roles,
    rest_pose,
    retarget,
    skeleton_roles,
)

__all__ = [
    "BlendResult",
    "PreparedBlend",
    "PreparedDance",
    "beat_alignment_report",
    "decompose_prepared",
    "decomposition_cache_key",
    "like_accent_options",
    "prepare_blend",
    "run_blend",
    "write_blend",
]

_EPS_S = 1e-9
#: A signal channel whose values vary less than this (rad, m or deg) is still.
_STILL = 1e-9
#: A decomposed channel whose range is below this in every dance, by unit suffix, is carried in
#: the trend, not sifted: about a tenth of optical motion-capture noise (0.06 deg, 0.1 mm), so
#: no gain makes it visible. Large rigs are full of such channels (iClone's toes, twist and
#: "ShareBone" helpers), and NA-MEMD's cost grows with the square of the channel count.
_RESOLUTION = {"_rad": 1e-3, "_deg": float(np.degrees(1e-3)), "_m": 1e-4}


# -------------------------------------------------------------------------- dataclasses

@dataclass(frozen=True, eq=False)
class PreparedDance:
    """One dance after checking and aligning.

    Attributes
    ----------
    name : str
    path : Path
    file_sha256 : str
        Of the BVH file's bytes.
    raw : Motion
        As read (with any rest frame).
    rest : RestPose
    performance : Motion
        The whole dance as read, any rest frame dropped (the clip a humanoid is fitted to).
    clip : Motion
        The part of the dance used, on its own skeleton and fps.
    beats : Beats or None
    aligned : Motion
        On the output skeleton, at the output fps, the common frames, placed on the floor.
    info : Mapping
        What was done (clip span, time map, retarget map and agreement, placement).
    """

    name: str
    path: Path
    file_sha256: str
    raw: Motion
    rest: RestPose
    performance: Motion
    clip: Motion
    beats: object
    aligned: Motion
    info: Mapping


@dataclass(frozen=True, eq=False)
class PreparedBlend:
    """Everything :func:`run_blend` has before decomposing.

    Attributes
    ----------
    scenario : Scenario
    base : str
    fps : float
    dances : Mapping[str, PreparedDance]
    signals : Mapping[str, Signals]
        Every dance in one layout and reference (the base's).
    mask : np.ndarray [shape=(C,), dtype=bool]
        Signal channels that are decomposed (they move in some dance or differ between them).
    op_channels : tuple of np.ndarray
        Per operation, its channel mask over the decomposed channels.
    timings_s : Mapping
    sifted : np.ndarray [shape=(C_decomposed,), dtype=bool] or None
        Decomposed channels that are sifted into IMFs; the others move less than the capture
        resolution in every dance (:data:`_RESOLUTION`) and are all trend. None: all sifted.
    """

    scenario: Scenario
    base: str
    fps: float
    dances: Mapping[str, PreparedDance]
    signals: Mapping[str, Signals]
    mask: np.ndarray
    op_channels: tuple
    timings_s: Mapping
    sifted: np.ndarray | None = None

    @property
    def channel_names(self) -> tuple[str, ...]:
        names = self.signals[self.base].channel_names
        return tuple(n for n, m in zip(names, self.mask) if m)

    @property
    def n_frames(self) -> int:
        return self.signals[self.base].n_frames


@dataclass(frozen=True, eq=False)
class BlendResult:
    """The outcome of :func:`run_blend`.

    Attributes
    ----------
    motion : Motion
        The blend, on the base dance's skeleton (that file's joints, channel layout and units:
        ``motion.skeleton.length_unit_m`` metres per unit), at the output fps.
    sources : Mapping[str, Motion]
        Each dance aligned onto the output skeleton and frames (ghosts, comparisons).
    performances : Mapping[str, Motion]
        Each whole dance as read, rest frame dropped, on its own skeleton and fps: the base's
        is the unedited clip the physics humanoid is fitted to (a part of it, say one spent
        kneeling, would give a wrong body).
    base : str
        The dance whose skeleton, clock and place the blend takes.
    decompositions : Mapping[str, Decomposition]
        Each dance's decomposition (decomposed channels only).
    result : Decomposition
        The edited decomposition the blend was rebuilt from.
    fidelity : Mapping
        The figures of :func:`hhtsim.edit.fidelity.measure_fidelity`.
    report : Mapping
        The content of ``blend.json``.
    timings_s : Mapping
    """

    motion: Motion
    sources: Mapping[str, Motion]
    performances: Mapping[str, Motion]
    base: str
    decompositions: Mapping[str, Decomposition]
    result: Decomposition
    fidelity: Mapping
    report: Mapping
    timings_s: Mapping = field(default_factory=dict)


# ---------------------------------------------------------------------------- helpers

def _sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _err(scenario: Scenario, table: str, message: str) -> ScenarioError:
    return ScenarioError(f"{scenario.source}: [{table}] {message}")


def _clip_span(scenario: Scenario, spec, motion: Motion) -> tuple[float, float]:
    """(start_s, end_s) of the part of a dance to use, checked against its length."""
    dur = motion.duration_s
    t = f"inputs.{spec.name}"
    if spec.span is not None:
        start, end = spec.span[0] * dur, spec.span[1] * dur
    else:
        start = spec.start_s or 0.0
        if spec.end_s is not None:
            end = spec.end_s
        elif spec.duration_s is not None:
            end = start + spec.duration_s
        else:
            end = dur
    if start >= dur - 1.0 / motion.fps:
        raise _err(scenario, t, f"start {start:g} s is at or beyond the end of the {dur:.3f} s clip ({spec.file})")
    if end > dur + _EPS_S:
        raise _err(scenario, t, f"end {end:g} s is beyond the end of the {dur:.3f} s clip ({spec.file}); "
                   "use span = [a, b] to take a part of any length")
    if spec.max_duration_s is not None:
        end = min(end, start + spec.max_duration_s)
    if (end - start) * motion.fps < 8:
        raise _err(scenario, t, f"the part {start:g}-{end:g} s holds fewer than 8 frames")
    return float(start), float(end)


def _cut(motion: Motion, start_s: float, end_s: float) -> Motion:
    t = motion.times_s
    keep = (t >= start_s - _EPS_S) & (t < end_s - _EPS_S)
    return motion.with_values(motion.values[keep], clip_s=(start_s, end_s))


def _drop_rest(motion: Motion, mode: str) -> Motion:
    from ..motion.ops import drop_rest_frame

    if mode == "keep" or motion.n_frames < 2:
        return motion.with_values(motion.values, rest_frame_dropped=False)
    return drop_rest_frame(motion, force=(mode == "drop"))


def _pelvis(sk) -> str:
    roles = skeleton_roles(sk)
    return roles.get("pelvis") or sk.joint_names[sk.moving_roots[-1]]


def _channel_joint(name: str) -> str:
    return name.split("/", 1)[0]


def _op_mask(scenario: Scenario, op, names: tuple[str, ...], skeleton) -> np.ndarray:
    """The decomposed channels an operation touches (its ``joints`` and ``channels`` keys)."""
    t = f"operations[{op.index}]"
    mask = np.ones(len(names), dtype=bool)
    if op.get("joints") is not None:
        try:
            chosen = set(select_joints(skeleton, op.get("joints")))
        except ParameterError as exc:
            raise _err(scenario, t, f"joints: {exc}") from None
        mask &= np.array([_channel_joint(n) in chosen for n in names])
    if op.get("channels") is not None:
        pats = op.get("channels")
        pats = [pats] if isinstance(pats, str) else list(pats)
        mask &= np.array([any(fnmatch.fnmatchcase(n, p) or fnmatch.fnmatchcase(n.split("/", 1)[-1], p)
                              for p in pats) for n in names])
    if not mask.any():
        raise _err(scenario, t, "selects no decomposed channel (its joints do not move in any dance, "
                   "or the channel patterns match none); decomposed channels: "
                   + ", ".join(names[:8]) + (" ..." if len(names) > 8 else ""))
    return mask


#: Operation keys that may be keyframed or given per joint group (:class:`WeightSpec`).
_WEIGHT_KEYS = ("gain", "weight", "trend")


def _check_keyframe_times(scenario: Scenario, duration_s: float) -> None:
    """Keyframes of ``gain``, ``weight`` and ``trend`` lie within the output (seconds of it)."""
    for op in scenario.operations:
        for key in _WEIGHT_KEYS:
            spec = op.get(key)
            if isinstance(spec, WeightSpec) and spec.max_time_s() > duration_s + _EPS_S:
                raise _err(scenario, f"operations[{op.index}]",
                           f"{key}: a keyframe at {spec.max_time_s():g} s is beyond the {duration_s:.2f} s output "
                           "(keyframe times are seconds of the output; for a fade that follows any clip's "
                           "length use span = [a, b] with fade_s)")


def _group_masks(scenario: Scenario, op, key: str, spec: WeightSpec, names: tuple[str, ...], skeleton,
                 op_mask: np.ndarray) -> list[np.ndarray]:
    """Per part of a per-group ``spec``, the (C_m,) mask of the operation's channels its group
    holds (all of them for a part without a group).

    A name that is neither a joint group nor a joint of the output skeleton, or a group none of
    whose joints is among the operation's ``joints``, is an error naming the key and the group.
    A group this rig has no joint in, or whose joints do not move in any dance, holds no channel
    and weighs nothing: the scenario stays valid on any rig."""
    t = f"operations[{op.index}]"
    chosen = np.flatnonzero(op_mask)
    op_joints = set(select_joints(skeleton, op.get("joints")))
    groups = joint_groups(skeleton)
    out = []
    for group, _ in spec.parts:
        if group is None:
            out.append(np.ones(chosen.size, dtype=bool))
            continue
        try:
            joints = set(groups[group]) if group in groups else set(select_joints(skeleton, group))
        except ParameterError as exc:
            raise _err(scenario, t, f"{key}.{group}: {exc}") from None
        if joints and not joints & op_joints:
            where = op.get("joints") or "all"
            raise _err(scenario, t, f"{key}.{group}: none of its joints is among the operation's "
                       f"joints = {where!r}")
        out.append(np.array([_channel_joint(names[c]) in joints for c in chosen], dtype=bool))
    return out


def _weights_of(scenario: Scenario, op, key: str, default: float, names: tuple[str, ...], skeleton,
                op_mask: np.ndarray, n_frames: int, fps: float):
    """An operation's ``gain`` / ``weight`` / ``trend`` as the ops take it.

    Returns
    -------
    float or np.ndarray [shape=(T,) or (T, C_m)]
        A plain number (a boolean ``trend`` as 0 or 1) as a float; keyframes as (T,) over the
        output's frames (:func:`hhtsim.edit.ops.keyframe_weights`); a per-group table as
        (T, C_m) over the operation's channels, a joint in two groups taking the last one's
        value and a joint no group names 0 (the base dance kept).
    """
    v = op.get(key, default)
    if not isinstance(v, WeightSpec):
        return float(v)

    def curve(c):
        return c.value if c.is_constant else _ops.keyframe_weights(c.times_s, c.values, n_frames, fps)

    if not v.per_group:
        return curve(v.parts[0][1])
    out = np.zeros((n_frames, int(op_mask.sum())))
    for (_, c), m in zip(v.parts, _group_masks(scenario, op, key, v, names, skeleton, op_mask)):
        out[:, m] = np.asarray(curve(c))[..., None] if not c.is_constant else c.value
    return out


def _as_written(v):
    """An operation's value for blend.json: numbers as they are, keyframes and tables as in TOML."""
    return v.to_toml() if isinstance(v, WeightSpec) else v


def _op_window(op, dec: Decomposition) -> tuple[tuple[float, float], float, np.ndarray] | None:
    """``(window_s, fade_s, (T,) weights)`` of an operation with a window (``span`` or
    ``start_s`` / ``end_s``; raised-cosine fades of ``fade_s``: :func:`hhtsim.edit.ops.window_weights`),
    else None."""
    if not any(op.get(k) is not None for k in ("span", "start_s", "end_s")):
        return None
    start, end = _window(op, dec)
    fade = op.get("fade_s", DEFAULT_FADE_S)
    return (start, end), fade, _ops.window_weights(dec.n_samples, dec.fps, start, end, fade)


def _check_method_options(scenario: Scenario) -> dict:
    from ..hht import EMDConfig, MEMDConfig, NAMEMDConfig

    d = scenario.decomposition
    opts = d.method_options()
    cls = {"na-memd": NAMEMDConfig, "memd": MEMDConfig}.get(d.method, EMDConfig)
    valid = [k for k in cls.field_names() if k != "method"]
    unknown = sorted(set(opts) - set(valid))
    if unknown:
        raise _err(scenario, "decomposition", f"{', '.join(unknown)} do(es) not apply to method = "
                   f"{d.method!r}; its options: {', '.join(valid)}")
    try:
        cls.from_dict({**opts, **({"method": d.method} if cls is EMDConfig else {})})
    except ParameterError as exc:
        raise _err(scenario, "decomposition", str(exc)) from None
    return opts


def _max_imfs_bound(n_frames: int, opts: Mapping) -> int:
    """An IMF count no decomposition of ``n_frames`` samples reaches: NA-MEMD gives about
    log2(T) + 2 IMFs here (8-12 for 400 frames); twice log2(T) leaves room, so a request the
    data may satisfy is never refused before decomposing (the exact check follows it)."""
    bound = int(2 * np.log2(max(n_frames, 2)))
    if opts.get("max_imfs") is not None:
        bound = min(bound, int(opts["max_imfs"]))
    return bound


def _check_imf_numbers(scenario: Scenario, bound: int, n_frames: int, fps: float) -> None:
    for op in scenario.operations:
        specs = [op.get(k) for k in ("imfs", "from_imfs") if isinstance(op.get(k), ImfSpec)]
        groups = op.get("groups") or ()
        top = max([s.max_abs_index() for s in specs] + [max(g) for g in groups] + [0])
        if top > bound:
            raise _err(scenario, f"operations[{op.index}]",
                       f"IMF {top} is out of range: a {n_frames / fps:.2f} s clip at {fps:g} fps "
                       f"gives at most {bound} IMFs (numbers 1..{bound}, or -1..-{bound} from the slowest)")
        for s in specs:
            if s.kind == "band" and s.min_hz is not None and s.min_hz >= fps / 2:
                raise _err(scenario, f"operations[{op.index}]",
                           f"min_hz = {s.min_hz} is at or above the Nyquist frequency {fps / 2:g} Hz")


#: Beat options a dance without its own takes from the base dance, so both dances' grids mark
#: like accents: the base's feet paired with the other dance's whole body put a salsa's steps
#: against Perfume's arm hits (Fig. 2: 11 of 26 warp anchors dropped).
_ACCENT_KEYS = ("joints", "kind")


def _accent_of(opts: Mapping) -> str:
    """What a dance's beats mark: "audio" (its music), "fixed" (a stated tempo) or
    "motion:<joints>/<kind>"."""
    source = opts.get("source", "motion")
    if source != "motion":
        return source
    joints = opts.get("joints")
    joints = "all" if joints is None else (joints if isinstance(joints, str) else ",".join(map(str, joints)))
    return f"motion:{joints}/{opts.get('kind', 'rise')}"


def like_accent_options(beats: Mapping[str, Mapping], base: str) -> tuple[dict[str, dict], dict[str, str]]:
    """Beat-tracker options per dance, with like accents on both sides of every warp.

    A dance whose beats come from its motion and that names no ``joints`` (or ``kind``) of its
    own tracks the same joint group (and envelope kind) as the base dance, when the base's
    beats come from its motion too; beats from music pair with music.

    Parameters
    ----------
    beats : Mapping[str, Mapping]
        Each dance's ``[inputs.<name>.beats]`` table, as written.
    base : str
        The base dance's name.

    Returns
    -------
    options : dict[str, dict]
        Per dance, the options the tracker runs with (new dicts: the inputs are not changed).
    unlike : dict[str, str]
        Per dance whose accents still differ from the base's, why (a warning to show).
    """
    ref = dict(beats[base])
    ref_src = ref.get("source", "motion")
    options, unlike = {base: ref}, {}
    for n, b in beats.items():
        if n == base:
            continue
        o = dict(b)
        src = o.get("source", "motion")
        if src == "motion" and ref_src == "motion":
            for k in _ACCENT_KEYS:
                if k not in o and k in ref:
                    o[k] = ref[k]
        if "fixed" not in (src, ref_src) and _accent_of(o) != _accent_of(ref):
            unlike[n] = (f"the beats of {n} ({_accent_of(o)}) and of {base} ({_accent_of(ref)}) mark unlike "
                         f"accents, so the warp pairs unlike events; give both the same joints (and kind), "
                         "or both their music")
        options[n] = o
    return options, unlike


def _beats_cached(scenario: Scenario, name: str, opts: Mapping, performance: Motion, span: tuple[float, float],
                  on_part: bool, data_root, cache):
    """:func:`_beats_for`, through the cache's records when there is a cache (beat tracking
    loads librosa, which costs more than a cached decomposition)."""
    if cache is None:
        return _beats_for(scenario, name, opts, performance, span, on_part, data_root)
    from ..beats import Beats
    from ..hht.cache import array_sha256

    key_opts = dict(opts)
    if "audio" in key_opts:
        key_opts["audio_sha256"] = _sha256_file(scenario.resolve_file(key_opts["audio"], data_root))
    key = {"what": "hhtsim beats", "hhtsim": __version__, "code": source_digest("beats", "motion"),
           "values": array_sha256(performance.values),
           "fps": performance.fps, "joints": list(performance.skeleton.joint_names), "options": key_opts,
           "span_s": list(span), "on_part": bool(on_part)}

    def compute():
        b = _beats_for(scenario, name, opts, performance, span, on_part, data_root)
        return {"tempo_bpm": b.tempo_bpm, "beat_times_s": b.beat_times_s, "strong": b.strong,
                "beats_per_bar": b.beats_per_bar, "source": b.source, "duration_s": b.duration_s,
                "settings": dict(b.settings), "note": b.note}

    r = cache.get_or_compute_record(key, compute)
    # strict JSON stores a missing tempo (NaN: no tempo in a still or very short part) as null
    tempo = float("nan") if r["tempo_bpm"] is None else r["tempo_bpm"]
    return Beats(tempo, np.array(r["beat_times_s"], dtype=np.float64).reshape(-1),
                 np.array(r["strong"], dtype=bool).reshape(-1), r["beats_per_bar"], r["source"], r["duration_s"],
                 r["settings"], r["note"])


def _beats_for(scenario: Scenario, name: str, opts: Mapping, performance: Motion, span: tuple[float, float],
               on_part: bool, data_root):
    """Beats of a dance's part ``span`` (seconds of the performance, after its rest frame).

    ``on_part``: motion beats tracked on the part alone (the base dance: the grid the blend is
    warped onto must be the part's own - CMU salsa 60_01 reads 153.8 BPM over the take, 150.0 on
    its 10 s Fig. 2 part). Otherwise tracked over the whole performance and cut to the part: a
    warped dance's tempo from its whole take is more certain (Perfume aachan: 127.7 BPM over the
    take, 111.1 on its 14 s part, against about 130 for the song). Music is always tracked whole.
    """
    from ..beats import beats_from_audio, beats_from_motion, fixed_beats

    opts = dict(opts)
    source = opts.pop("source", "motion")
    t = f"inputs.{name}.beats"
    start, end = span
    try:
        if source == "fixed":
            return fixed_beats(opts["bpm"], end - start, beats_per_bar=opts.get("beats_per_bar", 4))
        if source == "audio":
            path = scenario.resolve_file(opts.pop("audio"), data_root, what=f"[{t}] audio")
            b = beats_from_audio(path, **opts)
        else:
            if "joints" in opts:
                opts["joints"] = list(select_joints(performance.skeleton, opts["joints"]))
            if on_part:
                b = beats_from_motion(_cut(performance, start, end), **opts)
                return replace(b, settings={**b.settings, "tracked_on": "part"})
            b = beats_from_motion(performance, **opts)
            b = replace(b, settings={**b.settings, "tracked_on": "take"})
    except ParameterError as exc:
        raise _err(scenario, t, str(exc)) from None
    keep = (b.beat_times_s >= start - _EPS_S) & (b.beat_times_s < end - _EPS_S)
    return replace(b, beat_times_s=np.maximum(b.beat_times_s[keep] - start, 0.0), strong=b.strong[keep],
                   duration_s=end - start)


def _on_output_clock(beats_s: np.ndarray, source_times_s: np.ndarray, fps: float) -> list[float]:
    """A dance's beats on the output clock: where its (increasing) time map takes them to.

    Parameters
    ----------
    beats_s : np.ndarray [shape=(B,)]
        Beat times in the dance's part, seconds.
    source_times_s : np.ndarray [shape=(T,)]
        The time map on the output frames: the part's seconds shown at output frame ``k``.
    fps : float
        Output frame rate, Hz.

    Returns
    -------
    list of float
        Output seconds (0 = output frame 0) of the beats the output frames reach.
    """
    tau = np.arange(source_times_s.size) / fps
    inside = (beats_s >= source_times_s[0] - _EPS_S) & (beats_s <= source_times_s[-1] + _EPS_S)
    return np.interp(beats_s[inside], source_times_s, tau).tolist()


def _sample(clip: Motion, times_s: np.ndarray, fps: float) -> Motion:
    """The clip at ``times_s``: its own frames when they fall on them (exact), else slerped."""
    from ..motion.ops import sample_at

    k = times_s * clip.fps
    if np.isclose(clip.fps, fps, rtol=1e-9) and np.allclose(k, np.round(k), atol=1e-6):
        return clip.with_values(clip.values[np.round(k).astype(np.int64)])
    return sample_at(clip, times_s, fps)


def _euler_to_reference(values: np.ndarray, base: np.ndarray, names) -> np.ndarray:
    """Shift Euler columns by whole turns so each dance's mean is nearest the base's."""
    out = np.array(values, copy=True)
    for c, n in enumerate(names):
        if n.endswith("rotation_deg"):
            out[:, c] -= 360.0 * np.round((out[:, c].mean() - base[:, c].mean()) / 360.0)
    return out


# ------------------------------------------------------------------------------ prepare

def prepare_blend(scenario: Scenario | str | os.PathLike, *, data_root=None, cache_dir=None,
                  progress_on: bool = True) -> PreparedBlend:
    """Steps 1-3 of :func:`run_blend`: check everything, align, and build the signals.

    ``cache_dir``: beat grids are kept in the decomposition cache's records.

    Raises
    ------
    ScenarioError, BVHError
        Naming the scenario file and table (or the BVH file and line) for anything that would
        make the blend fail, before any decomposition.
    """
    sc = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    t_start = time.perf_counter()
    timings: dict[str, float] = {}
    paths = sc.resolve_inputs(data_root)
    from ..io.bvh import read_bvh

    base = sc.base
    names = list(sc.inputs)
    raw: dict[str, Motion] = {}
    for n in names:  # quick: no progress line, so an error found here is the only line
        raw[n] = read_bvh(paths[n], length_unit_m=sc.inputs[n].length_unit_m)
    from ..motion.ops import detect_rest_frame

    rests, performances, clips, spans = {}, {}, {}, {}
    for n in names:
        spec = sc.inputs[n]
        auto = "auto" in (spec.rest_pose, spec.rest_frame) and raw[n].n_frames >= 4
        is_rest = bool(detect_rest_frame(raw[n])) if auto else False  # once per file: it is not free
        rests[n] = rest_pose(raw[n], {"auto": "first" if is_rest else "zero"}.get(spec.rest_pose, spec.rest_pose))
        mode = {"auto": "drop" if is_rest else "keep"}.get(spec.rest_frame, spec.rest_frame)
        m = _drop_rest(raw[n], mode)
        spans[n] = _clip_span(sc, sc.inputs[n], m)
        performances[n] = m
        clips[n] = _cut(m, *spans[n])
    fps = float(sc.output.fps or clips[base].fps)
    al = sc.align
    if not al.enabled:
        off = {n: c.fps for n, c in clips.items() if not same_rate(c.fps, fps)}
        if off:
            listed = ", ".join(f"{n} {f:g} fps" for n, f in off.items())
            raise _err(sc, "align", f"enabled = false but the output is at {fps:g} fps and {listed}; "
                       "enable alignment (it resamples) or use files of one frame rate")
    if al.beats and al.length == "stretch":
        raise _err(sc, "align", "beats = true already warps time; use length = \"crop\" or \"loop\" with it")
    # joint maps onto the output skeleton
    target = clips[base].skeleton
    maps: dict[str, dict] = {}
    for n in names:
        sk = clips[n].skeleton
        if n == base or sk == target:
            continue
        spec = sc.inputs[n]
        try:
            jm = joint_map(sk, target, spec.joint_map, auto=spec.auto_map)
        except ParameterError as exc:
            raise _err(sc, f"inputs.{n}", f"joint_map: {exc}") from None
        if spec.auto_map:
            missing = missing_core_roles(sk, target, jm)
            if missing:
                raise _err(sc, f"inputs.{n}",
                           f"cannot map the skeleton of {spec.file} ({sk.n_joints} joints) onto {base}'s "
                           f"({target.n_joints} joints): no joint found for {', '.join(missing)}; give "
                           f"joint_map = {{ <{n} joint> = \"<{base} joint>\", ... }} in [inputs.{n}]")
        maps[n] = jm
    try:
        dec_joints = select_joints(target, None if sc.decomposition.joints == "all" else sc.decomposition.joints)
    except ParameterError as exc:
        raise _err(sc, "decomposition", f"joints: {exc}") from None
    for op in sc.operations:  # joint groups of the operations exist on the output skeleton
        if op.get("joints") is not None:
            try:
                select_joints(target, op.get("joints"))
            except ParameterError as exc:
                raise _err(sc, f"operations[{op.index}]", f"joints: {exc}") from None
    opts = _check_method_options(sc)
    est_frames = int(min(c.duration_s for c in clips.values()) * fps) if al.length == "crop" else \
        int(clips[base].duration_s * fps)
    _check_imf_numbers(sc, _max_imfs_bound(max(est_frames, 2), opts), est_frames, fps)
    for op in sc.operations:
        for key in ("start_s", "end_s"):
            v = op.get(key)
            if v is not None and v > clips[base].duration_s + _EPS_S:
                raise _err(sc, f"operations[{op.index}]",
                           f"{key} = {v:g} s is beyond the {clips[base].duration_s:.2f} s base clip; use span = [a, b]")
    timings["check_s"] = time.perf_counter() - t_start

    # beats and time maps
    t0 = time.perf_counter()
    beats = {}
    if al.beats:
        from ..hht.cache import DecompositionCache

        cache = DecompositionCache(cache_dir) if cache_dir is not None else None
        beat_opts, unlike = like_accent_options({n: sc.inputs[n].beats for n in names}, base)
        for n, why in unlike.items():
            warnings.warn(why, UserWarning, stacklevel=2)
        with progress("blend: beats", total=len(names), unit="dance", show=progress_on) as bar:
            for n in names:
                beats[n] = _beats_cached(sc, n, beat_opts[n], performances[n], spans[n], n == base, data_root, cache)
                bar.set_postfix_str(f"{n} {beats[n].tempo_bpm:.1f} BPM")
                bar.update(1)
    timings["beats_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    last = {n: (c.n_frames - 1) / c.fps for n, c in clips.items()}
    n_out = int(np.floor(last[base] * fps + 1e-9)) + 1
    tau = np.arange(n_out) / fps
    maps_t, infos = {}, {n: {} for n in names}
    for n in names:
        if n == base or not al.enabled:
            maps_t[n] = tau.copy()
            infos[n]["time_map"] = {"kind": "identity"}
        elif al.beats and min(beats[n].n_beats, beats[base].n_beats) < 2:
            # a weak beat or a part too short to hold two: no grid to warp along, so the dance
            # keeps its own speed (said in blend.json and as a warning)
            why = (f"beat alignment of {n} onto {base} skipped: {beats[n].n_beats} and "
                   f"{beats[base].n_beats} beat(s) found in their parts (at least 2 each needed); "
                   f"{n} keeps its own speed")
            warnings.warn(why, UserWarning, stacklevel=2)
            maps_t[n] = tau.copy()
            infos[n]["time_map"] = {"kind": "identity", "fallback": why}
        elif al.beats:
            try:
                maps_t[n], w = beat_time_map(tau, beats[n].beat_times_s, beats[base].beat_times_s,
                                             max_stretch=al.max_stretch)
            except ParameterError as exc:
                raise _err(sc, "align", f"{n} onto {base} ({beats[n].tempo_bpm:.1f} vs "
                           f"{beats[base].tempo_bpm:.1f} BPM): {exc}") from None
            infos[n]["time_map"] = {"kind": "beats", **w}
            why = dropped_anchors_warning(w, f"the beat warp of {n} onto {base}")
            if why:
                warnings.warn(why, UserWarning, stacklevel=2)
                infos[n]["time_map"]["warning"] = why
        elif al.length == "stretch":
            maps_t[n] = stretch_time_map(n_out, fps, last[n], last[base])
            infos[n]["time_map"] = {"kind": "stretch", "factor": last[n] / last[base]}
        else:
            maps_t[n] = tau.copy()
            infos[n]["time_map"] = {"kind": "identity"}
    # common frames: every dance needs t >= 0; the end is the shortest dance's (crop) or the
    # base's with shorter dances looped
    first = max(int(np.argmax(t >= -_EPS_S)) if np.any(t >= -_EPS_S) else n_out for t in maps_t.values())
    if al.length == "loop" and al.enabled:
        end = n_out
    else:
        end = min(int(np.sum(t <= last[n] + _EPS_S)) for n, t in maps_t.items())
    if end - first < 8:
        raise _err(sc, "align", f"the dances overlap in fewer than 8 frames at {fps:g} fps after alignment")
    _check_keyframe_times(sc, (end - first) / fps)
    for n in beats:  # where output frame 0 is taken from, and each dance's beats on the output clock
        infos[n]["time_map"]["output_start_s"] = float(maps_t[n][first])
        infos[n]["output_beat_times_s"] = _on_output_clock(beats[n].beat_times_s, maps_t[n][first:end], fps)

    sampled = {}
    for n in names:
        t = maps_t[n][first:end]
        clip = clips[n]
        if t.max() > last[n] + _EPS_S:  # loop mode: repeat the clip far enough first
            need = int(np.ceil(t.max() * clip.fps)) + 2
            clip = loop(clip, need, joint=_pelvis(clip.skeleton), crossfade_s=al.crossfade_s)
            infos[n]["looped_s"] = clip.duration_s
        sampled[n] = _sample(clip, t, fps)
    timings["time_s"] = time.perf_counter() - t0

    # retarget and place
    t0 = time.perf_counter()
    aligned = {base: sampled[base]}
    floor_base = floor_height_m(clips[base]) if maps else None  # the base rig's feet on the floor
    with progress("blend: retarget and place", total=len(names) - 1, unit="dance", show=progress_on and len(names) > 1) as bar:
        for n in names:
            if n == base:
                continue
            m = sampled[n]
            if n in maps:
                spec = sc.inputs[n]
                m = retarget(m, target, maps[n], source_rest=rests[n], target_rest=rests[base], scale=spec.scale,
                             floor_m=floor_base)
                agree = bone_agreement(sampled[n], m, maps[n])
                infos[n]["retarget"] = {**m.meta["retarget"], "bone_agreement": agree}
                bar.set_postfix_str(f"{n}: median cos {agree['median_cos']:.4f}")
            if al.enabled and al.root != "keep":
                try:
                    m, infos[n]["placement"] = place_root(m, aligned[base], _pelvis(target), al.root)
                except ParameterError as exc:
                    raise _err(sc, "align", f"root = {al.root!r} places {n} on the skeleton of {base} "
                               f"({paths[base].name}): {exc}; set root = \"keep\"") from None
            aligned[n] = m
            bar.update(1)
    timings["retarget_s"] = time.perf_counter() - t0

    # signals in one layout and one reference
    t0 = time.perf_counter()
    d = sc.decomposition
    kw = {"joints": list(dec_joints), "include_positions": d.include_positions, "include_constant": True}
    sig = {base: to_signals(aligned[base], d.representation, **kw)}
    for n in names:
        if n != base:
            ref = sig[base] if d.representation == "rotvec" else None
            s = to_signals(aligned[n], d.representation, reference=ref, **kw)
            if d.representation == "euler":
                s = s.with_values(_euler_to_reference(s.values, sig[base].values, s.channel_names))
            sig[n] = s
    stack = np.stack([s.values for s in sig.values()])  # (D, T, C)
    # moves in some dance, or differs between dances (beyond rounding of the retargeting)
    mask = np.any(np.ptp(stack, axis=1) > _STILL, axis=0) | np.any(np.ptp(stack, axis=0) > _STILL, axis=0)
    if not mask.any():
        raise _err(sc, "decomposition", "no channel moves in any dance; nothing to decompose")
    dec_names = tuple(n for n, m in zip(sig[base].channel_names, mask) if m)
    sifted = _sifted(stack[:, :, mask], dec_names)
    op_masks = tuple(_op_mask(sc, op, dec_names, target) if op.op != "merge" else None for op in sc.operations)
    for op, m in zip(sc.operations, op_masks):  # the joint groups of per-group weights, before decomposing
        for key in _WEIGHT_KEYS:
            if isinstance(op.get(key), WeightSpec):
                _group_masks(sc, op, key, op.get(key), dec_names, target, m)
    timings["signals_s"] = time.perf_counter() - t0
    dances = {}
    for n in names:
        infos[n].update({
            "clip_s": list(spans[n]), "rest_frame_dropped": bool(clips[n].meta.get("rest_frame_dropped", False)),
            "rest_pose": rests[n].label,
        })
        if n in beats:
            b = beats[n]
            infos[n]["beats"] = {"source": b.source, "tempo_bpm": b.tempo_bpm, "n_beats": b.n_beats,
                                 "median_tempo_bpm": b.median_tempo_bpm, "accents": _accent_of(beat_opts[n]),
                                 "settings": dict(b.settings),
                                 "output_beat_times_s": infos[n].pop("output_beat_times_s")}
            if n in unlike:
                infos[n]["beats"]["warning"] = unlike[n]
        dances[n] = PreparedDance(n, paths[n], _sha256_file(paths[n]), raw[n], rests[n], performances[n], clips[n],
                                  beats.get(n), aligned[n], MappingProxyType(infos[n]))
    return PreparedBlend(sc, base, fps, MappingProxyType(dances), MappingProxyType(sig), mask, op_masks,
                         MappingProxyType(timings), sifted)


def _sifted(stack: np.ndarray, names) -> np.ndarray:
    """(C,) channels of ``stack`` (D, T, C) that move more than the capture resolution in some
    dance (:data:`_RESOLUTION`; channels of other units always)."""
    ranges = np.ptp(stack, axis=1).max(axis=0)
    res = np.array([next((v for k, v in _RESOLUTION.items() if n.endswith(k)), 0.0) for n in names])
    out = ranges > res
    return out if out.any() else np.ones_like(out)  # nothing moves visibly: sift it all anyway


# ---------------------------------------------------------------------------- decompose

@dataclass(frozen=True)
class _Channels:
    """The decomposed part of a dance's signals (what decompose_together reads)."""

    values: np.ndarray
    fps: float
    channel_names: tuple[str, ...]


def _sifted_of(prep: PreparedBlend) -> np.ndarray:
    return np.ones(int(prep.mask.sum()), dtype=bool) if prep.sifted is None else np.asarray(prep.sifted)


def _inputs(prep: PreparedBlend) -> dict[str, _Channels]:
    """The sifted channels of every dance (what the decomposition reads)."""
    keep = _sifted_of(prep)
    names = tuple(n for n, k in zip(prep.channel_names, keep) if k)
    return {n: _Channels(np.ascontiguousarray(s.values[:, prep.mask][:, keep]), prep.fps, names)
            for n, s in prep.signals.items()}


def _with_still_channels(prep: PreparedBlend, name: str, dec: Decomposition) -> Decomposition:
    """``dec`` (sifted channels) over every decomposed channel: the still ones are all trend."""
    keep = _sifted_of(prep)
    if keep.all():
        return dec
    values = prep.signals[name].values[:, prep.mask]
    imfs = np.zeros((dec.n_imfs, values.shape[0], values.shape[1]))
    imfs[:, :, keep] = dec.imfs
    trend = np.array(values, copy=True)
    trend[:, keep] = dec.trend
    config = {**dict(dec.config), "trend_only_channels": [n for n, k in zip(prep.channel_names, keep) if not k]}
    return replace(dec, imfs=imfs, trend=trend, channel_names=prep.channel_names, config=config)


def decomposition_cache_key(method: str, options: Mapping, inputs: Mapping[str, _Channels]) -> dict:
    """The content key of one decomposition call: input sha256s + the full resolved config."""
    from ..hht.cache import array_sha256

    return {
        "what": "hhtsim decompose_together",
        "hhtsim": __version__,
        "code": source_digest("hht"),
        "method": method,
        "options": dict(options),
        "inputs": [{"label": n, "sha256": array_sha256(c.values), "fps": c.fps,
                    "channels": list(c.channel_names)} for n, c in inputs.items()],
    }


def _decompose(inputs: Mapping[str, _Channels], method: str, options: Mapping,
               progress_on: bool) -> tuple[Decomposition, ...]:
    from ..hht.joint import decompose_together

    return decompose_together(list(inputs.values()), method=method, labels=list(inputs),
                              progress=progress_on, **options)


def decompose_prepared(prep: PreparedBlend, *, cache_dir=None, progress_on: bool = True
                       ) -> tuple[dict[str, Decomposition], dict]:
    """Step 4: the decompositions of every dance (joint or separate), through the cache.

    Returns
    -------
    decompositions : dict name -> Decomposition
    info : dict
        ``cache`` (null without a cache dir, else folder, hits, misses, keys) and ``calls``.
    """
    from ..hht.cache import DecompositionCache, cache_key_digest

    d = prep.scenario.decomposition
    opts = d.method_options()
    inputs = _inputs(prep)
    groups = [list(inputs)] if d.mode == "joint" else [[n] for n in inputs]
    cache = DecompositionCache(cache_dir) if cache_dir is not None else None
    out: dict[str, Decomposition] = {}
    keys = []
    for group in groups:
        part = {n: inputs[n] for n in group}
        key = decomposition_cache_key(d.method, opts, part)
        keys.append(cache_key_digest(key))
        if progress_on:  # "cached" reads the entry: not for a silent caller (the batch), which reads it below
            hit = cache is not None and key in cache
            label = f"blend: decompose {', '.join(group)} ({d.method}, {sum(c.values.shape[1] for c in part.values())} channels)"
            note(label + (": cached" if hit else ""))

        def compute(part=part):
            return _decompose(part, d.method, opts, progress_on)

        try:
            decs = cache.get_or_compute(key, compute) if cache is not None else compute()
        except ParameterError as exc:
            raise _err(prep.scenario, "decomposition", str(exc)) from None
        out.update({n: _with_still_channels(prep, n, dec) for n, dec in zip(group, decs)})
    info = {"calls": len(groups), "keys": keys,
            "cache": None if cache is None else {"dir": str(cache.root), **cache.stats.as_dict(),
                                                 "incidents": list(cache.incidents)}}
    return out, info


# --------------------------------------------------------------------------- operations

def _apply(prep: PreparedBlend, decs: Mapping[str, Decomposition]) -> tuple[Decomposition, list[dict]]:
    """Step 5: the operations in order on the base dance's decomposition, and their records.

    Gains and weights are the keyframed or per-group arrays of :func:`_weights_of`; an
    operation with a window is faded in and out (:func:`_op_window`): a gain goes from 1 to
    ``gain`` and back, a drop is a cut, an add or a subtract scales what it adds, a replace, a
    paste or a trend mix scales its weight (and, for a replace or paste, its trend's weight).
    Records keep the values as written (``gain``, ``weight``, ``trend``) and, privately, the
    effective arrays (``_gain``, ``_weight``, ``_trend_weight``) the fidelity is measured with.
    """
    sc = prep.scenario
    result = decs[prep.base]
    sk = prep.dances[prep.base].aligned.skeleton
    names = prep.channel_names
    records = []
    for op, mask in zip(sc.operations, prep.op_channels):
        t = f"operations[{op.index}]"
        rec = {"index": op.index, "op": op.op, "label": op.label, "_before": result}
        try:
            if op.op == "merge":
                groups = [[i - 1 for i in g] for g in op.get("groups")]
                result = _ops.merge(result, groups)
                rec["groups"] = [list(g) for g in op.get("groups")]
                records.append(rec)
                continue
            T, fps = result.n_samples, result.fps

            def values(key, default):
                return _weights_of(sc, op, key, default, names, sk, mask, T, fps)

            window = _op_window(op, result)
            win = 1.0 if window is None else window[2][:, None]  # (T, 1): over every chosen channel
            if window is not None:
                rec["window_s"], rec["fade_s"] = list(window[0]), window[1]
            src = decs[op.source] if op.source else None
            rec.update({"from": op.source, "joints": op.get("joints"), "channels": int(mask.sum())})
            if op.op == "trend":
                w = _frames_first(values("weight", 1.0)) * win
                result = _ops.mix_trend(result, src, w, mask)
                rec["weight"] = _as_written(op.get("weight", 1.0))
                records.append({**rec, "_mask": mask, "_imfs": np.zeros(0, int), "_src_imfs": np.zeros(0, int),
                                "_weight": w, "_after": result})
                continue
            idx = _ops.resolve_imfs(op.get("imfs"), result, mask, what=f"{t} imfs", empty_band="empty")
            sidx = None
            if src is not None:
                sidx = _ops.resolve_imfs(op.get("from_imfs") or op.get("imfs"), src, mask, empty_band="empty",
                                         what=f"{t} {'from_imfs' if op.get('from_imfs') else 'imfs'} (in {op.source})")
            gain = _frames_first(values("gain", 1.0))
            weight = _frames_first(values("weight", 1.0))
            if idx.size == 0 or (sidx is not None and sidx.size == 0):
                rec["skipped"] = _empty_band(t, op, prep.base if idx.size == 0 else op.source,
                                             result if idx.size == 0 else src, mask)
                warnings.warn(rec["skipped"], UserWarning, stacklevel=2)
            elif op.op == "gain":
                gain = 1.0 + win * (gain - 1.0)  # a window fades from the dance to the gain and back
                result = _ops.scale_imfs(result, gain, idx, mask)
            elif op.op in ("drop", "cut"):
                gain = 1.0 - win  # a windowed drop is a cut (cut: the window is required)
                result = _ops.scale_imfs(result, gain, idx, mask)
            elif op.op in ("add", "subtract"):
                gain = gain * win
                f = _ops.add_imfs if op.op == "add" else _ops.subtract_imfs
                result = f(result, src, idx, mask, gain=gain, other_imfs=sidx)
            elif op.op == "replace":
                weight = weight * win
                trend = _frames_first(values("trend", 0.0))
                result = _ops.replace_imfs(result, src, idx, mask, gain=gain, other_imfs=sidx, trend=trend,
                                           weight=weight)
                rec["_trend_weight"] = trend * weight
            elif op.op == "paste":
                start, end = window[0]
                trend = _frames_first(values("trend", 0.0))
                result = _ops.paste_imfs(result, src, start, end, idx, mask, fade_s=window[1],
                                         source_start_s=op.get("source_start_s"), other_imfs=sidx,
                                         trend=trend, weight=weight)
                weight = weight * win
                rec["_trend_weight"] = trend * weight
        except ParameterError as exc:
            raise _err(sc, t, str(exc)) from None
        rec.update({"imfs": [int(i) + 1 for i in idx],
                    "gain": _as_written(op.get("gain", 1.0)) if op.op not in ("cut", "drop") else None,
                    "_gain": gain})
        if op.op in ("replace", "paste"):
            rec["weight"] = _as_written(op.get("weight", 1.0))
            rec["trend"] = _as_written(op.get("trend", False))
            rec["_weight"] = weight
        if sidx is not None:
            rec["from_imfs"] = [int(i) + 1 for i in sidx]
        records.append({**rec, "_mask": mask, "_imfs": idx, "_src_imfs": sidx, "_after": result})
    return result, records


def _frames_first(x):
    """A (T,) curve as (T, 1), so it broadcasts over the chosen channels; numbers and (T, C_m)
    arrays as they are."""
    return x[:, None] if np.ndim(x) == 1 else x


def _empty_band(table: str, op, dance: str, dec: Decomposition, mask) -> str:
    """Why an operation on a frequency band no IMF of ``dance`` falls in changes nothing."""
    spec = op.get("from_imfs") if dance == op.source and op.get("from_imfs") is not None else op.get("imfs")
    f = ", ".join(f"{k + 1}: {v:.2f}" for k, v in enumerate(_ops.imf_frequencies_hz(dec, mask)))
    return (f"{table} ({op.label}): no IMF of {dance} has its mean frequency in {spec.describe()} Hz "
            f"in the chosen channels (IMF: Hz {f}); the operation changes nothing")


def _window(op, dec: Decomposition) -> tuple[float, float]:
    dur = dec.n_samples / dec.fps
    if op.get("span") is not None:
        a, b = op.get("span")
        return a * dur, b * dur
    start = op.get("start_s", 0.0)
    return start, op.get("end_s", dur)


# ---------------------------------------------------------------------------------- run

def run_blend(scenario: Scenario | str | os.PathLike, *, data_root=None, cache_dir=None,
              progress: bool = True, prepared: PreparedBlend | None = None,
              decomposed: tuple[Mapping[str, Decomposition], dict] | None = None) -> BlendResult:
    """Run a blend scenario (module notes).

    Parameters
    ----------
    scenario : Scenario or path of a scenario TOML file
    data_root : str or PathLike, optional
        Folder of the input names (default $HHTSIM_DATA; then the scenario's folder).
    cache_dir : str or PathLike, optional
        Decomposition cache folder (:class:`hhtsim.hht.cache.DecompositionCache`); None
        decomposes without caching.
    progress : bool
        Progress lines per stage (and per IMF while sifting).
    prepared, decomposed : optional
        :func:`prepare_blend`'s and :func:`decompose_prepared`'s results for this scenario,
        when the caller already has them (the batch hands them from stage to stage): not
        computed, or read from the cache, again.

    Returns
    -------
    BlendResult
    """
    from .fidelity import bvh_round_trip_m, measure_fidelity

    t_all = time.perf_counter()
    prep = prepared or prepare_blend(scenario, data_root=data_root, cache_dir=cache_dir, progress_on=progress)
    sc = prep.scenario
    t0 = time.perf_counter()
    decs, dec_info = decomposed or decompose_prepared(prep, cache_dir=cache_dir, progress_on=progress)
    decs = dict(decs)
    t_dec = time.perf_counter() - t0
    t0 = time.perf_counter()
    result, records = _apply(prep, decs)
    if sc.output.keep_root_trend:
        result = _keep_root_trend(prep, decs, result)
    motion = _motion_of(prep, result.reconstruct())
    floor_info = None
    if sc.output.floor != "keep":
        try:
            motion, floor_info = _onto_the_floor(prep, motion, records, sc.output.floor)
        except ParameterError as exc:
            raise _err(sc, "output", f"floor = {sc.output.floor!r} on {prep.base} "
                       f"({prep.dances[prep.base].path.name}): {exc}; set floor = \"keep\"") from None
    motion, plants_info = _lock_plants(prep, motion, records)
    motion = Motion(motion.skeleton, motion.values, motion.fps, {
        "source": None, "blend": sc.name, "base": prep.base,
        "length_unit_m": motion.skeleton.length_unit_m,
    })
    t_ops = time.perf_counter() - t0
    t0 = time.perf_counter()
    sources = {n: d.aligned for n, d in prep.dances.items()}
    with _stage("blend: fidelity", progress):
        fid = measure_fidelity(motion, sources, prep.base, decs, result, records, prep.channel_names,
                               touched=[r["_mask"] for r in records if "_mask" in r],
                               motion_of=lambda x: _motion_of(prep, x))
        fid["bvh_round_trip_max_m"] = bvh_round_trip_m(motion)
    t_fid = time.perf_counter() - t0
    timings = {**dict(prep.timings_s), "decompose_s": t_dec, "operations_s": t_ops, "fidelity_s": t_fid,
               "total_s": time.perf_counter() - t_all}
    report = _report(prep, decs, dec_info, result, records, motion, fid, timings)
    report["output"]["floor"] = floor_info
    report["output"]["plants"] = plants_info
    report["beat_alignment"] = beat_alignment_report(prep, motion)
    performances = {n: d.performance for n, d in prep.dances.items()}
    return BlendResult(motion, MappingProxyType(sources), MappingProxyType(performances), prep.base, MappingProxyType(dict(decs)), result,
                       MappingProxyType(fid), MappingProxyType(report), MappingProxyType(timings))


def _accent_joints(prep: PreparedBlend) -> tuple[str, ...] | None:
    """Joints whose accents are measured: those the operations change (all: None)."""
    target = prep.dances[prep.base].aligned.skeleton
    joints: set[str] = set()
    for op in prep.scenario.operations:
        if op.op == "merge" or op.get("joints") is None:
            return None
        joints |= set(select_joints(target, op.get("joints")))
    return tuple(j for j in target.joint_names if j in joints) or None


def _grids_on_output_clock(prep: PreparedBlend) -> dict[str, dict]:
    """The reference beat grids on the output clock (``beats.output_beat_times_s`` of the dances).

    ``"base"``: the base dance's beats (the grid the others are warped onto). ``"music:<name>"``:
    the beats of a dance's music, carried along that dance's time map.
    """
    grids = {}
    for n, d in prep.dances.items():
        b = d.info.get("beats")
        if b is None:
            continue
        grid = {"source": b["source"], "of": n, "beat_times_s": np.asarray(b["output_beat_times_s"], dtype=np.float64)}
        if n == prep.base:
            grids["base"] = grid
        if b["source"].startswith("audio"):
            grids[f"music:{n}"] = grid
    return grids


def beat_alignment_report(prep: PreparedBlend, motion: Motion, *, seed: int = 0) -> dict:
    """How the blend's accents, and each aligned dance's, fall on the reference beat grids.

    Accents: :func:`hhtsim.beats.kinematic_beats_s` of the joints the operations change (the
    arms of Fig. 2), in the blend and in every dance aligned onto the output frames, so the
    blend's score reads against the base dance's own on the same grid (a dance scored against
    beats tracked from its own feet is not trivially 1: its arms have accents of their own).
    Per grid: Bailando's BAS and the circular phase lock, each with its seeded null
    (:func:`hhtsim.beats.beat_alignment`); ``bas_blend_minus_base``.

    Returns
    -------
    dict
        Strict-JSON ready; ``{"enabled": False}`` without beat alignment.
    """
    from ..beats import BAS_SIGMA_S, beat_alignment, kinematic_beats_s
    from ..beats.kinematic import KINEMATIC_SMOOTH_S

    if not (prep.scenario.align.enabled and prep.scenario.align.beats):
        return {"enabled": False}
    joints = _accent_joints(prep)
    window = (0.0, (motion.n_frames - 1) / motion.fps)
    motions = {"blend": motion, **{n: d.aligned for n, d in prep.dances.items()}}
    accents = {k: kinematic_beats_s(m, joints=joints) for k, m in motions.items()}
    against = {}
    for g, grid in _grids_on_output_clock(prep).items():
        t = grid["beat_times_s"]
        scores = {k: beat_alignment(a, t, window, seed=seed) for k, a in accents.items()}
        iv = np.diff(t)
        d_bas = (None if scores["blend"]["bas"] is None or scores[prep.base]["bas"] is None
                 else scores["blend"]["bas"] - scores[prep.base]["bas"])
        against[g] = {"grid": {"source": grid["source"], "of": grid["of"], "n_beats": int(t.size),
                               "median_tempo_bpm": float(60.0 / np.median(iv)) if iv.size else None},
                      "scores": scores, "bas_blend_minus_base": d_bas}
    warn = [d.info["time_map"]["warning"] for d in prep.dances.values() if "warning" in d.info["time_map"]]
    warn += [d.info["beats"]["warning"] for d in prep.dances.values() if "warning" in d.info.get("beats", {})]
    return {"enabled": True, "accent_joints": None if joints is None else list(joints),
            "accents": (f"local minima of the mean joint speed (horizontal relative to the root), "
                        f"Gaussian-smoothed with sigma {KINEMATIC_SMOOTH_S:.4f} s"),
            "bas_sigma_s": BAS_SIGMA_S, "window_s": list(window),
            "music_given": any(k.startswith("music:") for k in against),
            "against": against, "warnings": warn}


#: A dance stands in a frame when its lowest point is within this fraction of its leg length
#: of its floor (its median lowest point): 5 cm for an 0.8 m leg; jumps and lifts go higher.
_STANDING_FRACTION = 0.06


def _standing(motion: Motion) -> np.ndarray:
    """(T,) frames in which a dance stands on its floor (:data:`_STANDING_FRACTION`)."""
    low = lowest_point_m(motion)
    leg = leg_length_m(motion.skeleton) or 0.8
    return low - np.median(low) < _STANDING_FRACTION * leg


def _onto_the_floor(prep: PreparedBlend, motion: Motion, records, mode: str) -> tuple[Motion, dict | None]:
    """Stand a blend whose operations touch the root or the legs on the base dance's floor.

    Such a blend (a trend of one dance under the IMFs of another, legs of one dance under the
    root of another) has no reason to keep its feet on the floor: its pelvis height and its leg
    angles come from different dances. ``mode = "base"``: in every frame in which the base
    dance and every dance those operations take from stand on their floors, the blend is
    lifted or lowered so its lowest point is on the base dance's floor; between such frames
    (jumps, lifts) the lift is interpolated, so the blend's own flight stays. ``"median"``: one
    constant lift, so the median lowest point is the base's. Other blends are left as they are.
    """
    sk = motion.skeleton
    legs = set(select_joints(sk, "lower"))
    touching = [r for r in records if r.get("_mask") is not None and not r.get("skipped")
                and {prep.channel_names[c].split("/", 1)[0] for c in np.flatnonzero(r["_mask"])} & legs]
    if not touching:
        return motion, None
    base = prep.dances[prep.base].aligned
    floor = floor_height_m(base)
    low = lowest_point_m(motion)
    if mode == "median":
        lift = np.full(motion.n_frames, floor - float(np.median(low)))
        standing = None
    else:
        standing = _standing(base)
        for name in {r["from"] for r in touching if r.get("from")} - {prep.base}:
            standing &= _standing(prep.dances[name].aligned)
        if standing.any():
            frames = np.flatnonzero(standing)
            lift = np.interp(np.arange(motion.n_frames), frames, (floor - low)[frames])
        else:  # every frame in the air in some dance: keep the median on the floor at least
            lift = np.full(motion.n_frames, floor - float(np.median(low)))
    info = {"mode": mode, "lift_m": float(np.median(lift)), "lift_min_m": float(lift.min()),
            "lift_max_m": float(lift.max()),
            "standing_frames": None if standing is None else float(standing.mean())}
    return ground_transform(motion, 0.0, (0.0, 0.0), (0.0, 0.0), lift), info


def _touches_legs_or_root(prep: PreparedBlend, records) -> bool:
    """Whether an operation changes a channel of the legs or of a moving root."""
    sk = prep.dances[prep.base].aligned.skeleton
    joints = set(select_joints(sk, "lower")) | {sk.joint_names[j] for j in sk.moving_roots}
    return any(r.get("_mask") is not None and not r.get("skipped")
               and {_channel_joint(prep.channel_names[c]) for c in np.flatnonzero(r["_mask"])} & joints
               for r in records)


def _keep_root_trend(prep: PreparedBlend, decs: Mapping[str, Decomposition], result: Decomposition) -> Decomposition:
    """``[output] keep_root_trend``: the base dance's trend in the moving roots' channels (its
    travel, heading and pelvis height), whatever the operations put there."""
    sk = prep.dances[prep.base].aligned.skeleton
    roots = {sk.joint_names[j] for j in sk.moving_roots}
    mask = np.array([_channel_joint(n) in roots for n in prep.channel_names])
    return _ops.mix_trend(result, decs[prep.base], 1.0, mask) if mask.any() else result


def _lock_plants(prep: PreparedBlend, motion: Motion, records) -> tuple[Motion, dict]:
    """``[output] lock_plants``: pin the base dance's foot plants on the blend.

    The plants are the base dance's (aligned, on the output frames; :func:`foot_plants`): its
    IMFs carry the steps, its floor and clock are the blend's. They are pinned with the
    retargeting's leg IK (:func:`pin_plants`: the blend's planted foot held at its own mean
    position over the plant, moving as the base's foot does, its sole at the base's planted
    height). "auto" does so when an operation changes the legs or the root. The report has the
    plants and the horizontal speed of feet near the floor (:func:`near_floor_foot_speed`) in
    the blend before and after, and in every aligned dance.
    """
    from .plants import floor_level_m, foot_plants, near_floor_foot_speed, pin_plants, plant_report, world_points_m
    from .retarget import legs_of

    mode = prep.scenario.output.lock_plants
    base = prep.dances[prep.base].aligned
    sk = motion.skeleton
    legs = legs_of(sk)
    leg_m = leg_length_m(sk)
    info: dict = {"mode": mode, "of": prep.base}
    on = mode is True or (mode == "auto" and _touches_legs_or_root(prep, records))
    if not on or not legs or not leg_m:
        info["locked"] = False
        return motion, info
    P_ref, P_blend = world_points_m(base), world_points_m(motion)
    floor = floor_level_m(P_ref, legs)
    # floor = "keep" leaves the blend where its operations put it: its own floor
    floor_t = floor if prep.scenario.output.floor != "keep" else floor_level_m(P_blend, legs)
    plants = foot_plants(P_ref, legs, leg_m, base.fps, floor)
    out = pin_plants(base, legs, motion, legs, plants, floor_ref_m=floor, floor_m=floor_t,
                     swing_clearance=True)
    info.update({
        "locked": True,
        "plants": {"base": plant_report(P_ref, legs, plants),
                   "before": plant_report(P_blend, legs, plants),
                   "after": plant_report(world_points_m(out), legs, plants)},
        "near_floor_foot_speed": {"blend_before": near_floor_foot_speed(motion, legs),
                                  "blend": near_floor_foot_speed(out, legs),
                                  **{n: near_floor_foot_speed(d.aligned, legs) for n, d in prep.dances.items()}},
    })
    return out, info


def _motion_of(prep: PreparedBlend, decomposed: np.ndarray) -> Motion:
    """The Motion (output skeleton) of values (T, C_decomposed) of the decomposed channels;
    the other channels are the base dance's (they are still and equal in every dance)."""
    base_sig = prep.signals[prep.base]
    values = np.array(base_sig.values, copy=True)
    values[:, prep.mask] = decomposed
    return from_signals(base_sig.with_values(values))


class _stage:
    """One progress line for a stage without steps."""

    def __init__(self, desc: str, show: bool):
        self.bar = progress(desc, total=1, unit="stage", show=show)

    def __enter__(self):
        return self.bar

    def __exit__(self, *exc):
        self.bar.update(1)
        self.bar.close()
        return False


def _report(prep, decs, dec_info, result, records, motion, fid, timings) -> dict:
    sc = prep.scenario
    d = sc.decomposition
    base_dec = decs[prep.base]
    sk = motion.skeleton
    return {
        "format": "hhtsim.blend",
        "version": 1,
        "scenario": {
            "name": sc.name,
            "path": None if sc.path is None else str(sc.path),
            "description": sc.description,
            "as_written": sc.to_dict(),
            "resolved": {
                "base": prep.base, "fps": prep.fps,
                "align": asdict(sc.align),
                "decomposition": {**{f.name: getattr(d, f.name) for f in fields(d) if f.name != "options"},
                                  "method_options": d.method_options()},
            },
            "check": dict(sc.check),
        },
        "inputs": {n: {"file": sc.inputs[n].file, "path": str(p.path), "sha256": p.file_sha256,
                       "fps": p.raw.fps, "n_frames": p.raw.n_frames, "skeleton_joints": p.raw.skeleton.n_joints,
                       "length_unit_m": p.raw.skeleton.length_unit_m, **dict(p.info)}
                   for n, p in prep.dances.items()},
        "decomposition": {
            "method": d.method, "mode": d.mode, "representation": d.representation,
            "seed": base_dec.config.get("seed"),
            "config": dict(base_dec.config),
            "n_imfs": {n: dec.n_imfs for n, dec in decs.items()},
            "n_frames": prep.n_frames,
            "channels": list(prep.channel_names),
            "trend_only_channels": [n for n, k in zip(prep.channel_names, _sifted_of(prep)) if not k],
            "imf_freq_hz": {n: _ops.imf_frequencies_hz(dec).tolist() for n, dec in decs.items()},
            "input_sha256": {n: dec.provenance.get("input_sha256") for n, dec in decs.items()},
            **dec_info,
        },
        "operations": [{k: v for k, v in r.items() if not k.startswith("_")} for r in records],
        "fidelity": fid,
        "output": {
            "skeleton": prep.base, "n_frames": motion.n_frames, "fps": motion.fps,
            "duration_s": motion.duration_s, "joints": sk.n_joints, "channels": sk.n_channels,
            "length_unit_m": sk.length_unit_m, "up_axis": sk.up_axis,
            "channel_layout_of": str(prep.dances[prep.base].path),
        },
        "provenance": {
            "hhtsim": __version__, "python": platform.python_version(), "numpy": np.__version__,
            "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        },
        "timings_s": timings,
    }


def write_blend(result: BlendResult, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Write ``blend.bvh`` and ``blend.json`` into ``out_dir`` (made if missing), atomically.

    Returns ``{"bvh": path, "json": path}``.
    """
    from ..io.bvh import write_bvh
    from ..io.jsonio import write_json

    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise HHTSimError(f"{out}: cannot create the output folder ({exc.strerror})") from None
    inputs = [Path(v["path"]) for v in result.report["inputs"].values()]
    bvh = out / "blend.bvh"
    if any(bvh.exists() and p.exists() and os.path.samefile(p, bvh) for p in inputs):
        raise HHTSimError(f"{bvh} is an input of the scenario; choose another output folder")
    write_bvh(result.motion, bvh)
    js = write_json(out / "blend.json", dict(result.report))
    return {"bvh": bvh, "json": js}
