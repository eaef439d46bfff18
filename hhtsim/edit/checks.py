"""Checks of a blend scenario against its dances, before any heavy work.

What :func:`hhtsim.edit.prepare.prepare_blend` refuses, naming the scenario table
(:func:`_err`): operations' joint and channel selections (:func:`_op_mask`), the joint groups of
per-group weights (:func:`_group_masks`), keyframe times, decomposition options of the method,
and IMF numbers a clip of that length can give.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Mapping

import numpy as np

from ..errors import ParameterError, ScenarioError
from ..io.scenario import ImfSpec, Scenario, WeightSpec
from ..motion.groups import joint_groups, select_joints


_EPS_S = 1e-9


def _err(scenario: Scenario, table: str, message: str) -> ScenarioError:
    return ScenarioError(f"{scenario.source}: [{table}] {message}")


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
