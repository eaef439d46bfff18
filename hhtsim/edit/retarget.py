"""Retargeting between skeletons: rest-pose-corrected transfer of world rotations.

Euler angles of two rigs cannot be added: their bones have other local axes, rotation orders
and rest poses. :func:`retarget` moves a motion onto another skeleton the way Blender's and
MotionBuilder's retargeters do: every mapped joint takes the source joint's *world* rotation
relative to the source rest pose, applied to the target's rest pose,

    W_t(f) = W_s(f) W_s_rest^-1 W_t_rest,

unmapped target joints keep their natural rotation relative to their parent (twist bones take
a share of the twist of their bone, below), and the root (the pelvis) moves along the source
pelvis's world path scaled by the leg-length ratio.

Twist bones
-----------
Rigs made for skinning carry twist bones the source has no counterpart for (iClone's
``UpperarmTwist01/02``, ``ForearmTwist01/02``, thigh, calf and neck twists). Each twist bone on a
mapped bone a -> c (:func:`twist_joints`: on the bone and running along it, or named "twist")
takes the share i / (n + 1) of the twist of c relative to a about the bone (the swing-twist
split): an upper-arm twist bone a share of the forearm's, a forearm twist bone of the hand's. The
mapped joints keep their world rotations, so the twist is split, not added.

Checks
------
:func:`bone_agreement` compares mapped bones; :func:`end_effector_agreement` what they cannot
see: the head's facing and the directions of the palms and soles, each in its rig's chest
frame. :func:`retarget` records both kinds in ``meta["retarget"]`` and warns when an end
effector differs from the source by more than :data:`END_EFFECTOR_WARN_DEG` (median).

Rest poses that mean the same posture
-------------------------------------
The formula is only right when the two rest poses are the same posture. They rarely are: the
Perfume and CMU salsa files start with a T-pose frame, the Bandai zero pose has every bone along
its parent's X axis and the iClone zero pose along Y (no T-pose frame at all). So the target's
rest is *re-aimed* before the transfer: top-down, each mapped target joint is turned so that the
bones from it to its nearest mapped descendants point where the source rest's corresponding
bones point (the minimal rotation for one bone, the best-fit (Kabsch) rotation for joints with
several, such as the pelvis and the chest). A foot without mapped toes is aimed by its toes and
End Sites when either rest is a zero pose (they run along the sole on every rig; two T-pose
frames keep the rest relation). Any other joint with no mapped descendant (a head, a hand
without mapped fingers) is not aimed: its children and End Sites need
not correspond to the source's (Perfume's head-top End Site against iClone's face bones in front
of the head turned iClone's head by 112 degrees). It keeps the target rig's natural relation to its
nearest mapped ancestor, turned by what turns the source's joint from its natural relation to
its rest (nothing when the source rest is a T-pose frame); between two T-pose frames the head
keeps its world orientation instead (both look ahead; the neck's re-aim would tilt it). A captured rest is its own natural
posture; for a zero pose read from a take, :func:`rest_pose` records the take's mean relation
of every joint to its parent (:attr:`RestPose.natural`), which unmapped joints keep as well:
iClone's zero pose turns the face bones 90 degrees away from the face and lays the feet along
the shins. Then every mapped bone of the result points exactly where
the source's does, in every frame, whatever the rigs' zero poses are; only the roll of a bone
about its own axis (which moves no mapped joint) still comes from the target's own rest. Each
rest is :func:`rest_pose`: the file's first frame when it is a detected calibration pose,
otherwise the zero pose (or either, on request).

Joint maps
----------
:func:`skeleton_roles` finds the pelvis, spine base, chest, neck, head and per side collar,
upper arm, forearm, hand, thigh, shin, foot and toe of any skeleton from the joint groups of
:mod:`hhtsim.motion.groups` (which carry the naming presets for Perfume, CMU cgspeed, CMU DAZ,
iClone CC_Base and Bandai): the hand is the top of the side's ``hands`` group, the forearm and
upper arm are its parent and grandparent, and so on. :func:`joint_map` pairs the roles of two
skeletons (or, for skeletons with the same joint names, the names), plus a user map.

Where it lives
--------------
This module holds :func:`retarget` and the floor placement of its result
(:func:`lowest_point_m`, :func:`floor_height_m`); the roles and joint maps are in
:mod:`hhtsim.edit.roles`, rest poses and their re-aiming in :mod:`hhtsim.edit.rest_poses`
(the rig geometry they share in :mod:`hhtsim.edit.rig_geometry`), twist bones in
:mod:`hhtsim.edit.twist` and the checks in :mod:`hhtsim.edit.agreement`; their public names
are importable from here too.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import forward_kinematics, global_transforms, local_rotations
from ..motion.motion import Motion
from ..motion.rotations import matrix_to_euler
from ..motion.skeleton import Skeleton
from .agreement import END_EFFECTOR_WARN_DEG, bone_agreement, end_effector_agreement  # noqa: F401
from .plants import (
    PIN_FADE_S,
    floor_level_m,
    foot_plants,
    pin_plants,
    plant_report,
    world_points_m,
)
from .rest_poses import RestPose, _aligned_target_rest, _posed_rest, natural_values, rest_pose  # noqa: F401
from .rig_geometry import _axes, _world
from .roles import (  # noqa: F401
    CORE_ROLES,
    ROLES,
    _ancestors,
    joint_map,
    leg_length_m,
    legs_of,
    missing_core_roles,
    skeleton_roles,
)
from .twist import _axis_rotation, _twist_angle, _twist_specs, twist_joints

# the names moved to roles, rest_poses, twist and agreement stay importable from here
__all__ = [
    "CORE_ROLES",
    "ROLES",
    "RestPose",
    "bone_agreement",
    "end_effector_agreement",
    "joint_map",
    "leg_length_m",
    "legs_of",
    "lowest_point_m",
    "rest_pose",
    "retarget",
    "skeleton_roles",
    "twist_joints",
]


def retarget(
    motion: Motion,
    target: Skeleton,
    mapping: Mapping[str, str] | None = None,
    *,
    source_rest: RestPose | None = None,
    target_rest: RestPose | None = None,
    scale: float | None = None,
    keep_floor: bool = True,
    floor_m: float | None = None,
    keep_plants: bool = True,
) -> Motion:
    """Move a motion onto another skeleton (module notes).

    Parameters
    ----------
    motion : Motion
        The source motion (any fps, units, axes, rotation orders).
    target : Skeleton
        The output skeleton; the result has its joints, channel layout and units.
    mapping : mapping source joint -> target joint, optional
        Default :func:`joint_map` of the two skeletons.
    source_rest : RestPose, optional
        Default :func:`rest_pose` of ``motion`` ("auto"); pass the rest of the file as read
        when ``motion`` no longer holds its calibration frame.
    target_rest : RestPose, optional
        Default: ``source_rest`` when ``target`` equals the source skeleton, else the target's
        zero pose. Unmapped target joints keep its natural rotations (:attr:`RestPose.natural`;
        pass :func:`rest_pose` of a take on the target rig so they are natural); target
        position channels other than the root's keep its values.
    scale : float, optional
        Factor on the source pelvis's world path; default the leg-length ratio target / source
        (:func:`leg_length_m`), 1 when either skeleton has no legs.
    keep_floor : bool
        Shift the result vertically so its lowest body point (median over frames of each
        frame's lowest joint or End Site) is at ``floor_m``: rigs differ in pelvis depth and
        foot height, which the leg ratio alone would turn into floating or sinking feet.
    floor_m : float, optional
        Where the target rig's lowest point is when its feet are on the floor, metres (e.g.
        :func:`floor_height_m` of a motion captured on it: markers sit above the sole by a
        rig-dependent height); default the source's, scaled.
    keep_plants : bool
        Pin the source's foot plants on the result (:mod:`hhtsim.edit.plants`): during every
        plant of the source, the target's ankle is held at its own mean position over the plant,
        moving only as the source's (scaled) ankle does, its sole at the source's planted
        height (scaled), by a two-bone leg IK after the transfer (rotations only, feet keeping
        their world orientation), faded in and out over ``PIN_FADE_S``.

    Returns
    -------
    Motion
        On ``target``, same frames and fps; ``meta["retarget"]`` records the map, the scale,
        the rest poses used, the twist bones turned (joint -> share), ``plants``
        (:func:`_keep_plants`: per foot the plant count, median drift and planted heights of the
        source scaled, the plain transfer and the result), ``end_effectors``
        (:func:`end_effector_agreement`) and ``warnings`` (also issued as ``UserWarning``).
    """
    if not isinstance(motion, Motion):
        raise ParameterError(f"retarget needs a Motion, got {type(motion).__name__}")
    if not isinstance(target, Skeleton):
        raise ParameterError(f"retarget needs a target Skeleton, got {type(target).__name__}")
    ss = motion.skeleton
    mapping = joint_map(ss, target) if mapping is None else dict(mapping)
    source_rest = rest_pose(motion) if source_rest is None else source_rest
    if target_rest is None:
        target_rest = source_rest if target == ss else RestPose.zero(target)
    if source_rest.skeleton != ss or target_rest.skeleton != target:
        raise ParameterError("source_rest / target_rest must be rest poses of the source / target skeleton")
    pairs: dict[int, int] = {}
    for s_name, t_name in mapping.items():
        s, t = ss.index(s_name), target.index(t_name)
        if target.has_rotation[t] and ss.has_rotation[s]:
            pairs[t] = s
    if not pairs:
        raise ParameterError("the joint map pairs no joints that have rotation channels in both skeletons")
    W0t = _aligned_target_rest(source_rest, target_rest, pairs)
    Ws, Ps = _world(motion)
    W0s = _world(source_rest.motion())[0][0]
    posed = _posed_rest(target_rest, set(pairs))
    L0t = local_rotations(Motion(target, posed[None], 1.0))[0]
    twists = _twist_specs(target, target_rest.values, posed, set(pairs))
    A = _axes(target)
    T = motion.n_frames
    W = np.empty((T, target.n_joints, 3, 3))
    for j in range(target.n_joints):
        p = target.parents[j]
        Wp = W[:, p] if p >= 0 else np.broadcast_to(A, (T, 3, 3))
        W[:, j] = Ws[:, pairs[j]] @ (W0s[pairs[j]].T @ W0t[j]) if j in pairs else Wp @ L0t[j]
    # twist bones take their share of the twist of the mapped joint at the end of their bone
    # (mapped joints, and so that joint, keep their world rotation: the twist is split)
    for k, a, c, axis_a, axis_k, share in twists:
        Q = np.swapaxes(W[:, a], -1, -2) @ W[:, c] @ (W0t[c].T @ W0t[a])
        W[:, k] = W[:, a] @ (W0t[a].T @ W0t[k]) @ _axis_rotation(axis_k, share * _twist_angle(Q, axis_a))
    twisted = {t[0] for t in twists}
    L = np.empty_like(W)
    for j in range(target.n_joints):
        p = target.parents[j]
        Wp = W[:, p] if p >= 0 else np.broadcast_to(A, (T, 3, 3))
        if j not in pairs and j not in twisted:  # below a twist bone: follows it
            W[:, j] = Wp @ L0t[j]
        L[:, j] = np.swapaxes(Wp, -1, -2) @ W[:, j]
    # channels not set below (position channels of joints other than the root) keep the
    # target rest's values, or the motion's own on its own skeleton
    values = np.array(motion.values, copy=True) if target == ss else np.repeat(posed[None], T, axis=0)
    for j in np.flatnonzero(target.has_rotation):
        values[:, target.rotation_columns[j]] = matrix_to_euler(L[:, j], target.rotation_orders[j])
    # the root: the target pelvis follows the source pelvis's (scaled) world path
    rs, rt = skeleton_roles(ss), skeleton_roles(target)
    if scale is None:
        ls, lt = leg_length_m(ss, rs), leg_length_m(target, rt)
        scale = lt / ls if ls and lt else 1.0
    pelvis_t = _pelvis(target, rt, pairs)
    moved = floor_shift = None
    if pelvis_t is not None and pelvis_t in pairs:
        mover = next((a for a in _ancestors(target, pelvis_t) if target.has_position[a]), None)
        if mover is not None:
            want = Ps[:, pairs[pelvis_t]] * scale
            values = _place_pelvis(target, values, motion.fps, mover, pelvis_t, want)
            if keep_floor:
                floor_s = _floor_m(motion, pairs[pelvis_t]) * scale if floor_m is None else float(floor_m)
                floor_t = _floor_m(Motion(target, values, motion.fps), pelvis_t)
                floor_shift = floor_s - floor_t
                want = want + np.array([0.0, 0.0, floor_shift])
                values = _place_pelvis(target, values, motion.fps, mover, pelvis_t, want)
            moved = target.joint_names[mover]
    info = {
        "source_skeleton_joints": ss.n_joints,
        "map": {ss.joint_names[s]: target.joint_names[t] for t, s in sorted(pairs.items())},
        "scale": float(scale),
        "source_rest": source_rest.label,
        "target_rest": target_rest.label,
        "translated_joint": moved,
        "floor_shift_m": floor_shift,
        "twist_joints": {target.joint_names[k]: float(sh) for k, _, _, _, _, sh in twists},
    }
    out = Motion(target, values, motion.fps)
    out, info["plants"] = _keep_plants(motion, out, rs, rt, float(scale), floor_m, keep_plants)
    ends = end_effector_agreement(motion, out, info["map"], source_rest, target_rest)
    info["end_effectors"] = {k: v for k, v in ends.items() if k != "warnings"}
    info["warnings"] = ends["warnings"]
    for w in ends["warnings"]:
        warnings.warn(w, UserWarning, stacklevel=2)
    meta = {k: v for k, v in motion.meta.items() if k != "retarget"}
    return out.replace(meta={**meta, "retarget": info})


def _keep_plants(source: Motion, out: Motion, rs: Mapping[str, str], rt: Mapping[str, str], scale: float,
                 floor_m: float | None, enabled: bool) -> tuple[Motion, dict]:
    """``out`` with the source's plants pinned (:func:`hhtsim.edit.plants.pin_plants`) and the
    report: per foot the plant count, median drift (mm) and planted sole and ankle heights (mm
    above z = 0) of the source scaled to the target (``"source"``), of the plain transfer
    (``"transfer"``) and of the result (``"result"``). The target's floor is ``floor_m`` or the
    source's (the lowest foot points' median), scaled."""
    ls = leg_length_m(source.skeleton, rs)
    legs_s, legs_t = legs_of(source.skeleton, rs), legs_of(out.skeleton, rt)
    sides = [s for s in legs_s if s in legs_t]
    info: dict = {"enabled": bool(enabled), "fade_s": PIN_FADE_S}
    if not ls or not sides:
        info["skipped"] = "no legs in both skeletons"
        return out, info
    legs_s = {s: legs_s[s] for s in sides}
    legs_t = {s: legs_t[s] for s in sides}
    Ps = world_points_m(source)
    floor_s = floor_level_m(Ps, legs_s)
    floor_t = scale * floor_s if floor_m is None else float(floor_m)
    plants = foot_plants(Ps, legs_s, ls, source.fps, floor_s)
    src = plant_report(Ps, legs_s, plants, scale)
    before = plant_report(world_points_m(out), legs_t, plants)
    result = out
    if enabled:
        result = pin_plants(source, legs_s, out, legs_t, plants, scale=scale, floor_ref_m=floor_s, floor_m=floor_t)
    after = plant_report(world_points_m(result), legs_t, plants) if enabled else before
    for side in sides:
        info[side] = {"plants": src[side]["plants"],
                      **{k: {x: v for x, v in rep[side].items() if x != "plants"}
                         for k, rep in (("source", src), ("transfer", before), ("result", after))}}
    return result, info


def _place_pelvis(sk: Skeleton, values: np.ndarray, fps: float, mover: int, pelvis: int,
                  want_m: np.ndarray) -> np.ndarray:
    """Values whose ``mover`` position channels put ``pelvis`` at ``want_m`` (T, 3), world m.

    Forward kinematics is affine in a joint's position channels: p = p(0) + R_parent c.
    """
    out = np.array(values, copy=True)
    cols = sk.position_columns[mover]
    out[:, cols] = 0.0
    R0, P0 = global_transforms(Motion(sk, out, fps))
    want = np.einsum("ba,tb->ta", _axes(sk), want_m) / sk.length_unit_m
    p = sk.parents[mover]
    Rp = R0[:, p] if p >= 0 else np.broadcast_to(np.eye(3), (len(out), 3, 3))
    out[:, cols] = np.einsum("tba,tb->ta", Rp, want - P0[:, pelvis])
    return out


def _lowest_m(motion: Motion, pelvis: int) -> np.ndarray:
    """(T,) lowest point of the body below (and at) the pelvis in each frame, metres."""
    sk = motion.skeleton
    below = np.array(sk.descendants(pelvis))
    ends = np.flatnonzero(np.isin(sk.end_site_parents, below))
    P = forward_kinematics(motion, end_sites=True)[:, np.concatenate([below, sk.n_joints + ends])]
    return P[:, :, 2].min(axis=1)


def _floor_m(motion: Motion, pelvis: int) -> float:
    """Median over frames of the lowest point of the body below (and at) the pelvis, metres."""
    return float(np.median(_lowest_m(motion, pelvis)))


def lowest_point_m(motion: Motion) -> np.ndarray:
    """(T,) height of the lowest point (joint or End Site) of the body from the pelvis down in
    each frame, metres above z = 0 (a dummy root at the origin, as Bandai's, does not count)."""
    sk = motion.skeleton
    p = _pelvis(sk, skeleton_roles(sk), {j: j for j in range(sk.n_joints)})
    return _lowest_m(motion, p if p is not None else sk.moving_roots[-1])


def floor_height_m(motion: Motion) -> float:
    """Median over frames of :func:`lowest_point_m`: where this rig's points sit when the
    dancer stands on the floor (markers sit above the sole by a rig-dependent height)."""
    return float(np.median(lowest_point_m(motion)))


def _pelvis(sk: Skeleton, roles: Mapping[str, str], pairs: Mapping[int, int]) -> int | None:
    if "pelvis" in roles:
        return sk.index(roles["pelvis"])
    mapped_roots = [j for j in sk.moving_roots if j in pairs]
    return mapped_roots[-1] if mapped_roots else None
