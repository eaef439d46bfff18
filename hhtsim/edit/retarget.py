"""Retargeting between skeletons: rest-pose-corrected transfer of world rotations.

Euler angles of two rigs cannot be added: their bones have other local axes, rotation orders
and rest poses. :func:`retarget` moves a motion onto another skeleton the way Blender's and
MotionBuilder's retargeters do: every mapped joint takes the source joint's *world* rotation
relative to the source rest pose, applied to the target's rest pose,

    W_t(f) = W_s(f) W_s_rest^-1 W_t_rest,

unmapped target joints keep their rest rotation relative to their parent, and the root (the
pelvis) moves along the source pelvis's world path scaled by the leg-length ratio.

Rest poses that mean the same posture
-------------------------------------
The formula is only right when the two rest poses are the same posture. They rarely are: the
Perfume and CMU salsa files start with a T-pose frame, the Bandai zero pose has every bone along
its parent's X axis and the iClone zero pose along Y (no T-pose frame at all). So the target's
rest is *re-aimed* before the transfer: top-down, each mapped target joint is turned so that the
bones from it to its nearest mapped descendants point where the source rest's corresponding
bones point (the minimal rotation for one bone, the best-fit (Kabsch) rotation for joints with
several, such as the pelvis and the chest). A joint with no mapped descendant (a hand without
mapped fingers, a foot without mapped toes) keeps its rest relation to its parent when both
rests are captured postures (T-pose frames: feet flat on the floor in both), and is aimed by the
mean of its children and End Sites when either rest is a zero pose. Then every mapped bone of the result points exactly where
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
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..motion.groups import joint_groups
from ..motion.kinematics import (
    Y_UP_TO_Z_UP,
    forward_kinematics,
    global_transforms,
    local_rotations,
)
from ..motion.motion import Motion
from ..motion.ops import detect_rest_frame
from ..motion.rotations import matrix_to_euler
from ..motion.skeleton import Skeleton, readonly

__all__ = [
    "CORE_ROLES",
    "ROLES",
    "RestPose",
    "bone_agreement",
    "joint_map",
    "leg_length_m",
    "lowest_point_m",
    "rest_pose",
    "retarget",
    "skeleton_roles",
]

_SIDE_ROLES = ("collar", "upperarm", "forearm", "hand", "thigh", "shin", "foot", "toe")
ROLES = ("pelvis", "spine_base", "chest", "neck", "head") + tuple(
    f"{side}_{r}" for side in ("left", "right") for r in _SIDE_ROLES
)
#: Roles a joint map must hold for a whole-body transfer (collars, toes, neck and spine base
#: are optional: many rigs lack them).
CORE_ROLES = ("pelvis", "chest", "head") + tuple(
    f"{side}_{r}" for side in ("left", "right")
    for r in ("upperarm", "forearm", "hand", "thigh", "shin", "foot")
)


# ----------------------------------------------------------------------------- rest poses

@dataclass(frozen=True, eq=False)
class RestPose:
    """A skeleton's rest posture.

    Attributes
    ----------
    skeleton : Skeleton
    values : np.ndarray [shape=(C,)]
        One frame of channel values (file units, degrees) in that posture.
    label : str
        Where it came from: ``"first frame"`` or ``"zero pose"``.
    captured : bool
        True for a posture a performer took (a calibration frame), False for a rig's zero pose,
        which may be no posture at all (every bone along its parent's X or Y axis).
    """

    skeleton: Skeleton
    values: np.ndarray
    label: str
    captured: bool = False

    def __post_init__(self):
        v = readonly(self.values)
        if v.shape != (self.skeleton.n_channels,):
            raise ParameterError(f"rest values have shape {v.shape}; expected ({self.skeleton.n_channels},)")
        object.__setattr__(self, "values", v)

    def motion(self) -> Motion:
        return Motion(self.skeleton, self.values[None], 1.0)

    @classmethod
    def zero(cls, skeleton: Skeleton) -> RestPose:
        """Every rotation zero; position channels that replace OFFSET hold the OFFSET (so no
        bone collapses), additive ones zero."""
        v = np.zeros(skeleton.n_channels)
        for j in np.flatnonzero(skeleton.has_position & skeleton.position_replaces_offset):
            v[skeleton.position_columns[j]] = skeleton.offsets[j]
        return cls(skeleton, v, "zero pose")


def rest_pose(motion: Motion, which: str = "auto") -> RestPose:
    """The rest posture of a motion's skeleton.

    Parameters
    ----------
    motion : Motion
        As read from the file (before a rest frame is dropped).
    which : {"auto", "zero", "first"}
        "first": the first frame; "zero": :meth:`RestPose.zero`; "auto": the first frame when
        :func:`hhtsim.motion.ops.detect_rest_frame` finds it is a calibration pose (Perfume,
        CMU salsa), else the zero pose.
    """
    if which not in ("auto", "zero", "first"):
        raise ParameterError(f"rest pose {which!r} must be 'auto', 'zero' or 'first'")
    if which == "first" or (which == "auto" and motion.n_frames >= 4 and detect_rest_frame(motion)):
        return RestPose(motion.skeleton, motion.values[0], "first frame", captured=True)
    return RestPose.zero(motion.skeleton)


# ---------------------------------------------------------------------------------- roles

def _ancestors(sk: Skeleton, j: int) -> list[int]:
    out = [j]
    while sk.parents[out[-1]] >= 0:
        out.append(int(sk.parents[out[-1]]))
    return out


def _lca(sk: Skeleton, joints: list[int]) -> int | None:
    if not joints:
        return None
    common = set(_ancestors(sk, joints[0]))
    for j in joints[1:]:
        common &= set(_ancestors(sk, j))
    # the deepest common ancestor comes first on any joint's ancestor path
    return next((a for a in _ancestors(sk, joints[0]) if a in common), None)


def _subtree_size(sk: Skeleton, j: int) -> int:
    return len(sk.descendants(j))


def skeleton_roles(skeleton: Skeleton, overrides: Mapping[str, str] | None = None) -> dict[str, str]:
    """The joint playing each anatomical role (:data:`ROLES`), for the roles this rig has.

    Parameters
    ----------
    skeleton : Skeleton
    overrides : mapping joint -> part or side_part, optional
        Passed to :func:`hhtsim.motion.groups.joint_groups` to fix a misread joint.

    Returns
    -------
    dict role -> joint name
    """
    sk = skeleton
    g = joint_groups(sk, overrides)
    idx = {n: i for i, n in enumerate(sk.joint_names)}
    roles: dict[str, int] = {}

    def parent_in(j: int, members: set) -> int | None:
        p = int(sk.parents[j])
        return p if p >= 0 and sk.joint_names[p] in members else None

    def tops(names, members: set) -> list[int]:
        return [idx[n] for n in names if parent_in(idx[n], members) is None]

    def limb(side: str, part: str, tips: str, chain: tuple[str, ...]) -> int | None:
        """Roles up a limb from its extremity (the top of the side's hands/feet group)."""
        members = set(g[f"{side}_{part}"])
        tip = tops([n for n in g[tips] if n in members], set(g[tips]))
        j = tip[0] if tip else None
        for role in chain:
            if j is None:
                break
            roles[f"{side}_{role}"] = j
            j = parent_in(j, members)
        return tip[0] if tip else None

    for side in ("left", "right"):
        limb(side, "arm", "hands", ("hand", "forearm", "upperarm", "collar"))
        foot = limb(side, "leg", "feet", ("foot", "shin", "thigh"))
        if foot is not None:
            toes = [c for c in sk.children[foot] if sk.joint_names[c] in set(g["feet"])]
            if toes:  # the toe with the most joints below it (not a helper "ShareBone")
                roles[f"{side}_toe"] = max(toes, key=lambda c: (_subtree_size(sk, c), -c))
    head_group = set(g["head"])
    head_tops = tops(g["head"], head_group)
    if head_tops:
        neck = head_tops[0]
        named = [idx[n] for n in g["head"] if "head" in n.lower() and idx[n] in sk.descendants(neck)]
        if named:
            head = named[0]
        else:
            below = [c for c in sk.children[neck] if sk.joint_names[c] in head_group]
            head = max(below, key=lambda c: (_subtree_size(sk, c), -c)) if below else neck
        roles["head"] = head
        if head != neck:
            roles["neck"] = neck
    arm_tops = [roles.get(f"{s}_collar", roles.get(f"{s}_upperarm")) for s in ("left", "right")]
    anchors = [j for j in arm_tops + [roles.get("neck", roles.get("head"))] if j is not None]
    chest = _lca(sk, anchors) if len(anchors) >= 2 else None
    if chest is not None and chest not in roles.values():
        roles["chest"] = chest
    legs = [roles[f"{s}_thigh"] for s in ("left", "right") if f"{s}_thigh" in roles]
    pelvis = _lca(sk, legs + ([chest] if chest is not None else []))
    if pelvis is not None and pelvis not in roles.values():
        roles["pelvis"] = pelvis
        if chest is not None:
            path = _ancestors(sk, chest)  # chest ... pelvis
            if pelvis in path:
                between = path[: path.index(pelvis)][::-1]  # pelvis's child ... chest
                if len(between) >= 2:
                    roles["spine_base"] = between[0]
    return {r: sk.joint_names[roles[r]] for r in ROLES if r in roles}


def joint_map(source: Skeleton, target: Skeleton, user: Mapping[str, str] | None = None, *,
              auto: bool = True) -> dict[str, str]:
    """Source joint -> target joint.

    Skeletons with the same joint names map by name (every joint with rotation channels in
    both); others by :func:`skeleton_roles`. ``user`` entries (source -> target names) are
    added last and win over automatic pairs with the same source or target joint; with
    ``auto=False`` only they are used.
    """
    out: dict[str, str] = {}
    if auto:
        if set(target.joint_names) == set(source.joint_names):
            out = {n: n for n in source.joint_names
                   if source.has_rotation[source.index(n)] and target.has_rotation[target.index(n)]}
        else:
            rs, rt = skeleton_roles(source), skeleton_roles(target)
            out = {rs[r]: rt[r] for r in ROLES if r in rs and r in rt}
    for src, dst in (user or {}).items():
        source.index(src)
        target.index(dst)
        out = {s: t for s, t in out.items() if s != src and t != dst}
        out[str(src)] = str(dst)
    return out


def missing_core_roles(source: Skeleton, target: Skeleton, mapping: Mapping[str, str]) -> list[str]:
    """Core roles (:data:`CORE_ROLES`) of the target that ``mapping`` leaves unmapped, by role."""
    rt = skeleton_roles(target)
    mapped = set(mapping.values())
    return [r for r in CORE_ROLES if rt.get(r) not in mapped]


def leg_length_m(skeleton: Skeleton, roles: Mapping[str, str] | None = None) -> float | None:
    """Thigh-to-ankle length along the hierarchy in metres, mean of both sides (None without legs).

    Posture-independent: the sum of the OFFSET lengths from the thigh joint down to the foot.
    """
    roles = skeleton_roles(skeleton) if roles is None else roles
    lengths = []
    for side in ("left", "right"):
        thigh, foot = roles.get(f"{side}_thigh"), roles.get(f"{side}_foot")
        if thigh is None or foot is None:
            continue
        t, j, total = skeleton.index(thigh), skeleton.index(foot), 0.0
        while j != t and j >= 0:
            total += float(np.linalg.norm(skeleton.offsets[j]))
            j = int(skeleton.parents[j])
        if j == t and total > 0:
            lengths.append(total * skeleton.length_unit_m)
    return float(np.mean(lengths)) if lengths else None


# ------------------------------------------------------------------------------ transfer

def _axes(sk: Skeleton) -> np.ndarray:
    return Y_UP_TO_Z_UP if sk.up_axis == "Y" else np.eye(3)


def _world(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """World rotations (T, J, 3, 3) and positions (T, J, 3) in metres, Z up."""
    R, p = global_transforms(motion)
    A = _axes(motion.skeleton)
    return np.einsum("ab,tjbc->tjac", A, R), np.einsum("ab,tjb->tja", A, p) * motion.skeleton.length_unit_m


def _aim_points(sk: Skeleton, P: np.ndarray, R: np.ndarray, j: int, mapped: set[int]) -> list[tuple[int | None, np.ndarray]]:
    """(mapped descendant or None, its position relative to joint j in j's frame) pairs."""
    out = []
    stack = list(sk.children[j])
    while stack:
        c = stack.pop(0)
        if c in mapped:
            out.append((c, R[j].T @ (P[c] - P[j])))
        else:
            stack.extend(sk.children[c])
    return out


def _child_mean(sk: Skeleton, P: np.ndarray, R: np.ndarray, j: int) -> np.ndarray | None:
    pts = [P[c] for c in sk.children[j]]
    pts += [P[j] + R[j] @ o for o, e in zip(sk.end_site_offsets, sk.end_site_parents) if e == j]
    if not pts:
        return None
    v = R[j].T @ (np.mean(pts, axis=0) - P[j])
    return v if np.linalg.norm(v) > 1e-9 else None


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = np.linalg.norm(v)
    return v / n if n > 1e-12 else None


def _minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a to unit vector b."""
    v = np.cross(a, b)
    c = float(a @ b)
    if c < -1.0 + 1e-12:  # opposite: half a turn about any axis normal to a
        e = np.eye(3)[int(np.argmin(np.abs(a)))]
        axis = _unit(np.cross(a, e))
        return 2.0 * np.outer(axis, axis) - np.eye(3)
    K = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + K + K @ K / (1.0 + c)


def _best_rotation(a: list[np.ndarray], b: list[np.ndarray]) -> np.ndarray:
    """Rotation R minimising sum |R a_i - b_i|^2 (unit vectors; Kabsch)."""
    if len(a) == 1:
        return _minimal_rotation(a[0], b[0])
    H = sum(np.outer(x, y) for x, y in zip(a, b))
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0
    return Vt.T @ np.diag([1.0, 1.0, d]) @ U.T


def _aligned_target_rest(src_rest: RestPose, tgt_rest: RestPose, pairs: dict[int, int]) -> np.ndarray:
    """(J_t, 3, 3) target rest world rotations re-aimed at the source rest (module notes)."""
    ss, st = src_rest.skeleton, tgt_rest.skeleton
    Rs_file, Ps_file = (x[0] for x in global_transforms(src_rest.motion()))
    Rt_file, Pt_file = (x[0] for x in global_transforms(tgt_rest.motion()))
    As, At = _axes(ss), _axes(st)
    Lt = local_rotations(tgt_rest.motion())[0]
    mapped = set(pairs)
    # Two captured rests (T-pose frames) mean the same posture where no mapped bone says
    # otherwise: a hand, a head or a foot without mapped toes keeps its own rest relation to its
    # parent (the two rigs' feet are flat on the floor in both, though their "foot bones" run
    # between points that do not correspond). A zero pose has no such meaning: aim those too.
    both_captured = src_rest.captured and tgt_rest.captured
    W = np.empty((st.n_joints, 3, 3))
    for j in range(st.n_joints):
        p = st.parents[j]
        W[j] = (W[p] if p >= 0 else At) @ Lt[j]
        if j not in pairs:
            continue
        s = pairs[j]
        below = set(ss.descendants(s))
        va, vb = [], []
        for c, local in _aim_points(st, Pt_file, Rt_file, j, mapped):
            a = _unit(W[j] @ local)
            b = _unit(As @ (Ps_file[pairs[c]] - Ps_file[s]))
            if a is not None and b is not None and pairs[c] in below and pairs[c] != s:
                va.append(a)
                vb.append(b)
        if not va and not both_captured:  # no mapped bone below: aim by the children and End Sites
            lt = _child_mean(st, Pt_file, Rt_file, j)
            ls = _child_mean(ss, Ps_file, Rs_file, s)
            if lt is not None and ls is not None:
                va, vb = [_unit(W[j] @ lt)], [_unit(As @ Rs_file[s] @ ls)]
        if va:
            W[j] = _best_rotation(va, vb) @ W[j]
    return W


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
        zero pose. Unmapped target joints keep its rotations; target position channels other
        than the root's keep its values.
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

    Returns
    -------
    Motion
        On ``target``, same frames and fps; ``meta["retarget"]`` records the map, the scale
        and the rest poses used.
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
    L0t = local_rotations(target_rest.motion())[0]
    A = _axes(target)
    T = motion.n_frames
    W = np.empty((T, target.n_joints, 3, 3))
    L = np.empty_like(W)
    for j in range(target.n_joints):
        p = target.parents[j]
        Wp = W[:, p] if p >= 0 else np.broadcast_to(A, (T, 3, 3))
        if j in pairs:
            s = pairs[j]
            W[:, j] = Ws[:, s] @ (W0s[s].T @ W0t[j])
        else:
            W[:, j] = Wp @ L0t[j]
        L[:, j] = np.swapaxes(Wp, -1, -2) @ W[:, j]
    # channels not set below (position channels of joints other than the root) keep the
    # target rest's values, or the motion's own on its own skeleton
    values = np.array(motion.values, copy=True) if target == ss else np.repeat(target_rest.values[None], T, axis=0)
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
    }
    meta = {k: v for k, v in motion.meta.items() if k != "retarget"}
    return Motion(target, values, motion.fps, {**meta, "retarget": info})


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


# ----------------------------------------------------------------------------- agreement

def bone_agreement(a: Motion, b: Motion, mapping: Mapping[str, str]) -> dict:
    """How well the mapped bones of two motions point the same way, frame by frame.

    A mapped bone is a mapped joint of ``a`` and its nearest mapped descendant whose image in
    ``b`` is a descendant of the first joint's image. Directions are world unit vectors (Z up).

    Parameters
    ----------
    a, b : Motion
        Same number of frames.
    mapping : mapping joint of a -> joint of b

    Returns
    -------
    dict
        ``median_cos``, ``mean_cos``, ``min_cos``, ``worst_frame`` (frame with the lowest mean
        cosine over bones), ``worst_frame_mean_cos``, ``worst_bone`` ("joint->joint" with the
        lowest median), ``n_bones``.
    """
    if a.n_frames != b.n_frames:
        raise ParameterError(f"motions have {a.n_frames} and {b.n_frames} frames; compare equal lengths")
    sa, sb = a.skeleton, b.skeleton
    pairs = {sa.index(k): sb.index(v) for k, v in mapping.items()}
    bones = []
    for j, jb in pairs.items():
        stack = list(sa.children[j])
        while stack:
            c = stack.pop(0)
            if c in pairs and pairs[c] in sb.descendants(jb) and pairs[c] != jb:
                bones.append((j, c))
            else:
                stack.extend(sa.children[c])
    if not bones:
        raise ParameterError("the joint map holds no bone (a mapped joint and a mapped descendant)")
    Pa, Pb = forward_kinematics(a), forward_kinematics(b)
    ia, ic = np.array([x for x, _ in bones]), np.array([y for _, y in bones])
    da = Pa[:, ic] - Pa[:, ia]
    db = Pb[:, [pairs[c] for c in ic]] - Pb[:, [pairs[x] for x in ia]]
    na, nb = np.linalg.norm(da, axis=-1), np.linalg.norm(db, axis=-1)
    ok = (na > 1e-9) & (nb > 1e-9)
    cos = np.where(ok, np.sum(da * db, axis=-1) / np.where(ok, na * nb, 1.0), 1.0)  # (T, B)
    per_frame = cos.mean(axis=1)
    per_bone = np.median(cos, axis=0)
    wb = int(np.argmin(per_bone))
    wf = int(np.argmin(per_frame))
    return {
        "median_cos": float(np.median(cos)),
        "mean_cos": float(cos.mean()),
        "min_cos": float(cos.min()),
        "worst_frame": wf,
        "worst_frame_mean_cos": float(per_frame[wf]),
        "worst_bone": f"{sa.joint_names[bones[wb][0]]}->{sa.joint_names[bones[wb][1]]}",
        "worst_bone_median_cos": float(per_bone[wb]),
        "n_bones": len(bones),
    }
