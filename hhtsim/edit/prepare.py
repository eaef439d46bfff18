"""Steps 1-3 of a blend: check, align and build the signals (:func:`prepare_blend`).

:class:`PreparedDance` (one dance checked and aligned) and :class:`PreparedBlend` (everything
:func:`hhtsim.edit.blend.run_blend` has before decomposing); :func:`prepare_blend` reads the
dances, checks the scenario against them (:mod:`hhtsim.edit.checks`), tracks beats
(:mod:`hhtsim.edit.blend_beats`), maps time, loops, retargets and places every dance, and puts
them all in one signal layout and rotation reference, marking the channels to decompose and
those to sift (:func:`_sifted`).
"""

from __future__ import annotations

import os
import time
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from .._progress import progress
from .._validate import same_rate
from ..errors import ParameterError
from ..io.scenario import Scenario, WeightSpec, load_scenario
from ..motion.groups import select_joints
from ..motion.motion import Motion
from ..motion.represent import Signals, to_signals
from .align import (
    beat_time_map,
    dropped_anchors_warning,
    loop,
    place_root,
    stretch_time_map,
)
from .blend_beats import _accent_of, _beats_cached, _on_output_clock, like_accent_options
from .checks import (
    _EPS_S,
    _WEIGHT_KEYS,
    _check_imf_numbers,
    _check_keyframe_times,
    _check_method_options,
    _err,
    _group_masks,
    _max_imfs_bound,
    _op_mask,
)
from .clips import _clip_span, _cut, _drop_rest, _euler_to_reference, _pelvis, _sample, _sha256_file
from .retarget import (
    RestPose,
    bone_agreement,
    floor_height_m,
    joint_map,
    missing_core_roles,
    rest_pose,
    retarget,
)

__all__ = ["PreparedBlend", "PreparedDance", "prepare_blend"]


#: A signal channel whose values vary less than this (rad, m or deg) is still.
_STILL = 1e-9
#: A decomposed channel whose range is below this in every dance, by unit suffix, is carried in
#: the trend, not sifted: about a tenth of optical motion-capture noise (0.06 deg, 0.1 mm), so
#: no gain makes it visible. Large rigs are full of such channels (iClone's toes, twist and
#: "ShareBone" helpers), and NA-MEMD's cost grows with the square of the channel count.
_RESOLUTION = {"_rad": 1e-3, "_deg": float(np.degrees(1e-3)), "_m": 1e-4}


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
