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
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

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
from ..motion.rotations import euler_to_quat, matrix_to_euler, quat_mean, quat_to_euler
from ..motion.skeleton import Skeleton, readonly
from .plants import PIN_FADE_S, Leg, floor_level_m, foot_plants, pin_plants, plant_report, world_points_m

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
    natural : np.ndarray [shape=(C,)] or None
        A natural posture of the rig (file units, degrees) when the rest is none: each joint's
        mean rotation relative to its parent over a take on the rig (:func:`rest_pose` of a
        take without calibration frame). Joints without a mapped bone below them and unmapped
        joints take their relation to their parent from it: an iClone zero pose, for one, has
        the face bones turned 90 degrees from the face and the feet along the shins. None: the
        rest itself.
    """

    skeleton: Skeleton
    values: np.ndarray
    label: str
    captured: bool = False
    natural: np.ndarray | None = None

    def __post_init__(self):
        v = readonly(self.values)
        if v.shape != (self.skeleton.n_channels,):
            raise ParameterError(f"rest values have shape {v.shape}; expected ({self.skeleton.n_channels},)")
        object.__setattr__(self, "values", v)
        if self.natural is not None:
            n = readonly(self.natural)
            if n.shape != v.shape:
                raise ParameterError(f"natural values have shape {n.shape}; expected ({self.skeleton.n_channels},)")
            object.__setattr__(self, "natural", n)

    def motion(self) -> Motion:
        return Motion(self.skeleton, self.values[None], 1.0)

    def natural_motion(self) -> Motion:
        """One frame of the rig's natural posture: :attr:`natural`, or the rest itself when
        there is none (a captured rest is a natural posture)."""
        return Motion(self.skeleton, (self.values if self.natural is None else self.natural)[None], 1.0)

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
        CMU salsa), else the zero pose. A zero pose carries the take's natural posture
        (:func:`natural_values`) for the joints that keep their relation to their parent.
    """
    if which not in ("auto", "zero", "first"):
        raise ParameterError(f"rest pose {which!r} must be 'auto', 'zero' or 'first'")
    if which == "first" or (which == "auto" and motion.n_frames >= 4 and detect_rest_frame(motion)):
        return RestPose(motion.skeleton, motion.values[0], "first frame", captured=True)
    zero = RestPose.zero(motion.skeleton)
    return RestPose(motion.skeleton, zero.values, zero.label, natural=natural_values(motion, zero.values))


def natural_values(motion: Motion, base: np.ndarray) -> np.ndarray:
    """One frame of channel values: every joint at its mean rotation relative to its parent
    over ``motion`` (chordal mean), other channels as in ``base``.

    Parameters
    ----------
    motion : Motion
    base : np.ndarray [shape=(C,)]
        Values of the channels that are not rotations (file units).

    Returns
    -------
    np.ndarray [shape=(C,)]
        File units, degrees. A joint held still in the take (iClone's face bones) keeps exactly
        its constant rotation.
    """
    sk = motion.skeleton
    out = np.array(base, dtype=float, copy=True)
    for j in np.flatnonzero(sk.has_rotation):
        cols, order = sk.rotation_columns[j], sk.rotation_orders[j]
        e = motion.values[:, cols]
        if np.ptp(e, axis=0).max() <= 0.0:  # still: the mean would only add rounding
            out[cols] = e[0]
            continue
        out[cols] = quat_to_euler(quat_mean(euler_to_quat(e, order)), order)
    return out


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


def _posed_rest(rest: RestPose, mapped: set[int]) -> np.ndarray:
    """(C,) values of the posture the transfer starts from: the rest for mapped joints (they are
    re-aimed anyway), the natural posture for the others (they keep it relative to their parent)."""
    if rest.natural is None:
        return np.array(rest.values, copy=True)
    sk = rest.skeleton
    out = np.array(rest.values, copy=True)
    for j in np.flatnonzero(sk.has_rotation):
        if j not in mapped:
            out[sk.rotation_columns[j]] = rest.natural[sk.rotation_columns[j]]
    return out


def _child_mean(sk: Skeleton, P: np.ndarray, R: np.ndarray, j: int) -> np.ndarray | None:
    """Mean of joint j's children and End Sites in j's frame (None when degenerate)."""
    pts = [P[c] for c in sk.children[j]]
    pts += [P[j] + R[j] @ o for o, e in zip(sk.end_site_offsets, sk.end_site_parents) if e == j]
    if not pts:
        return None
    v = R[j].T @ (np.mean(pts, axis=0) - P[j])
    return v if np.linalg.norm(v) > 1e-9 else None


def _nearest_mapped_ancestor(sk: Skeleton, j: int, mapped: set[int]) -> int | None:
    a = int(sk.parents[j])
    while a >= 0 and a not in mapped:
        a = int(sk.parents[a])
    return a if a >= 0 else None


def _yaw_part(R: np.ndarray) -> np.ndarray:
    """(3, 3) the rotation about Z (up) nearest to ``R`` (2-D Procrustes on its XY block)."""
    a = np.arctan2(R[1, 0] - R[0, 1], R[0, 0] + R[1, 1])
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _aligned_target_rest(src_rest: RestPose, tgt_rest: RestPose, pairs: dict[int, int]) -> np.ndarray:
    """(J_t, 3, 3) target rest world rotations re-aimed at the source rest (module notes).

    Unmapped joints are in the target's natural relation to their parent (:func:`_posed_rest`).
    """
    ss, st = src_rest.skeleton, tgt_rest.skeleton
    mapped = set(pairs)
    posed = Motion(st, _posed_rest(tgt_rest, mapped)[None], 1.0)
    Rs_file, Ps_file = (x[0] for x in global_transforms(src_rest.motion()))
    Ns_file = global_transforms(src_rest.natural_motion())[0][0]
    Rt_file, Pt_file = (x[0] for x in global_transforms(posed))
    Nt = local_rotations(tgt_rest.natural_motion())[0]
    As, At = _axes(ss), _axes(st)
    Lt = local_rotations(posed)[0]
    roles = skeleton_roles(st)
    feet = {st.index(roles[r]) for r in ("left_foot", "right_foot") if r in roles}
    head = st.index(roles["head"]) if "head" in roles else None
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
        if va:
            W[j] = _best_rotation(va, vb) @ W[j]
            continue
        if j in feet and not (src_rest.captured and tgt_rest.captured):
            # a foot without mapped toes is aimed by its children and End Sites: on every rig
            # they run along the sole to the toes (a natural relation taken from a take turned
            # a salsa foot backwards on the Bandai rig); two captured rests need no aiming
            lt = _child_mean(st, Pt_file, Rt_file, j)
            ls = _child_mean(ss, Ps_file, Rs_file, s)
            if lt is not None and ls is not None:
                W[j] = _best_rotation([_unit(W[j] @ lt)], [_unit(As @ Rs_file[s] @ ls)]) @ W[j]
                continue
        if j == head and src_rest.captured and tgt_rest.captured:
            # Two captured rests both look ahead: the head keeps its world orientation of the
            # target's rest, turned only as the rest's facing turns. Kept relative to its parent
            # it took the neck's re-aim: the salsa neck re-aimed at Perfume's tilted the head 12
            # degrees off the source's in every frame. (Not the hands: T-pose palms differ.)
            W[j] = _yaw_part(W[0] @ (At @ Rt_file[0]).T) @ At @ Rt_file[j]
            continue
        # No mapped bone below (a head, a hand without fingers, a foot without toes): the joint
        # keeps the target's natural relation to its nearest mapped ancestor, placed where the
        # source's natural relation is. Its children and End Sites are not aimed at the
        # source's: they need not correspond (a head-top End Site against face bones in front
        # of the head turned iClone's face by 110 degrees).
        a_t = _nearest_mapped_ancestor(st, j, mapped)
        a_s = pairs.get(a_t) if a_t is not None else None
        if a_s is None or s not in ss.descendants(a_s):
            W[j] = (W[p] if p >= 0 else At) @ Nt[j]
            continue
        # The world turn taking the source joint from its natural relation to the ancestor
        # to its rest: identity when the source rest is natural (a T-pose frame); a source zero
        # pose (a foot along the shin) turns the target's natural foot the same way.
        natural_s = Rs_file[a_s] @ Ns_file[a_s].T @ Ns_file[s]
        turn = As @ Rs_file[s] @ natural_s.T @ As.T
        W[j] = turn @ (W[p] if p >= 0 else At) @ Nt[j]
    return W


#: A twist bone's own bone (to its child) runs within this angle of the bone it twists.
_TWIST_ALONG_DEG = 10.0
#: ... and it lies on that bone: off its line by at most this fraction of the bone's length.
_ON_BONE = 0.05


def _twist_specs(sk: Skeleton, rest: np.ndarray, posed: np.ndarray, mapped: set[int]) -> list[tuple]:
    """Twist bones of a skeleton and the mapped bone each one twists with.

    A twist bone is an unmapped joint with rotation channels lying on a mapped bone a -> c (a
    mapped joint and its nearest mapped descendant) whose own bone runs along it, or whose name
    says "twist": iClone's ``CC_Base_L_UpperarmTwist01`` (a sibling of the forearm at the
    shoulder, its child half-way down the upper arm) or ``NeckTwist02`` (between the neck and
    the head). Branch joints (a pelvis above both thighs) are none.

    Parameters
    ----------
    sk : Skeleton
    rest : np.ndarray [shape=(C,)]
        Values of the rig's rest (file units, degrees): the rig's construction, where bones
        that continue one another are straight (a natural posture bends the neck).
    posed : np.ndarray [shape=(C,)]
        Values of the posture the transfer starts from (:func:`_posed_rest`): the axes are
        measured in it.
    mapped : set of int
        The target joints the joint map drives.

    Returns
    -------
    list of (k, a, c, axis_a, axis_k, share)
        Joint k takes ``share`` (i / (n + 1) for the i-th of n twist bones along a -> c) of the
        twist of c relative to a about the bone; ``axis_a`` (3,) is the bone's unit direction
        in a's frame, ``axis_k`` (3,) the axis k turns about in its own frame (towards c when k
        is between a and c, so c does not move). In joint order (parents first).
    """
    cos_along = np.cos(np.radians(_TWIST_ALONG_DEG))
    R, P = (x[0] for x in global_transforms(Motion(sk, np.asarray(rest)[None], 1.0)))
    Rp, Pp = (x[0] for x in global_transforms(Motion(sk, np.asarray(posed)[None], 1.0)))
    out = []
    for a in sorted(mapped):
        for c, _ in _aim_points(sk, P, R, a, mapped):
            length = float(np.linalg.norm(P[c] - P[a]))
            if length < 1e-9:
                continue
            u = (P[c] - P[a]) / length
            up = _unit(Pp[c] - Pp[a])  # the bone in the posture the transfer starts from
            path = set(_ancestors(sk, c))
            found = []
            stack = [k for k in sk.children[a] if k not in mapped]
            while stack:
                k = stack.pop(0)
                stack.extend(x for x in sk.children[k] if x not in mapped)
                inline = k in path
                others = [m for m in sk.descendants(k) if m in mapped and m != c]
                if not sk.has_rotation[k] or others or (not inline and c in sk.descendants(k)):
                    continue
                rel = P[k] - P[a]
                t = float(rel @ u) / length
                off = float(np.linalg.norm(rel - (rel @ u) * u)) / length
                # on the bone; a joint between a and c must be off a's own position (else it
                # is a's helper, e.g. a pelvis at the hips)
                if off > _ON_BONE or not (-_ON_BONE <= t < 1.0 - _ON_BONE) or (inline and t <= _ON_BONE):
                    continue
                ahead = [x for x in sk.children[k] if x in path or not inline]
                dirs = [_unit(P[x] - P[k]) for x in ahead]
                along = any(d is not None and float(d @ u) > cos_along for d in dirs)
                if along or "twist" in sk.joint_names[k].lower():
                    found.append((t, k, inline))
            found.sort(key=lambda x: (x[0], x[1]))
            for i, (t, k, inline) in enumerate(found, start=1):
                to_c = _unit(Pp[c] - Pp[k]) if inline else up
                axis_k = Rp[k].T @ (to_c if to_c is not None else up)
                out.append((k, a, c, Rp[a].T @ up, axis_k, i / (len(found) + 1)))
    return sorted(out, key=lambda x: x[0])


def twist_joints(skeleton: Skeleton, mapping_targets, rest: RestPose | None = None) -> dict[str, dict]:
    """The twist bones :func:`retarget` turns on ``skeleton`` for a map onto these joints.

    Parameters
    ----------
    skeleton : Skeleton
        The target skeleton.
    mapping_targets : iterable of str
        The target joints of a joint map (its values).
    rest : RestPose, optional
        The target rest (default the zero pose).

    Returns
    -------
    dict joint -> {"bone": "a->c", "share": float}
    """
    rest = RestPose.zero(skeleton) if rest is None else rest
    mapped = {skeleton.index(n) for n in mapping_targets}
    names = skeleton.joint_names
    return {names[k]: {"bone": f"{names[a]}->{names[c]}", "share": float(sh)}
            for k, a, c, _, _, sh in _twist_specs(skeleton, rest.values, _posed_rest(rest, mapped), mapped)}


def _twist_angle(Q: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """(T,) radians in (-pi, pi]: the twist of rotations Q (T, 3, 3) about a unit axis (3,)
    (swing-twist split, Q = swing @ twist)."""
    q = Rotation.from_matrix(Q).as_quat()  # x, y, z, w
    theta = 2.0 * np.arctan2(q[:, :3] @ axis, q[:, 3])
    return np.angle(np.exp(1j * theta))  # q and -q are one rotation: 2 pi apart


def _axis_rotation(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """(T, 3, 3) rotations by ``angle`` (T,) radians about a unit ``axis`` (3,) (Rodrigues)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1.0 - c) * (K @ K)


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


def legs_of(skeleton: Skeleton, roles: Mapping[str, str] | None = None) -> dict[str, Leg]:
    """The legs of a skeleton (:class:`hhtsim.edit.plants.Leg`) by side, for the sides with a
    thigh, a shin and a foot (:func:`skeleton_roles`); the foot's points are the foot joint,
    its descendants and their End Sites."""
    roles = skeleton_roles(skeleton) if roles is None else roles
    out = {}
    for side in ("left", "right"):
        if not all(f"{side}_{r}" in roles for r in ("thigh", "shin", "foot")):
            continue
        hip, knee, ankle = (skeleton.index(roles[f"{side}_{r}"]) for r in ("thigh", "shin", "foot"))
        if knee not in skeleton.descendants(hip) or ankle not in skeleton.descendants(knee):
            continue
        toe = skeleton.index(roles[f"{side}_toe"]) if f"{side}_toe" in roles else None
        below = list(skeleton.descendants(ankle))
        ends = [skeleton.n_joints + e for e in np.flatnonzero(np.isin(skeleton.end_site_parents, below))]
        out[side] = Leg(hip, knee, ankle, toe, tuple(sorted(below)) + tuple(ends))
    return out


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


#: Median angle (degrees) between an end effector's direction in the source and in the target
#: above which :func:`retarget` warns: a head turned this far looks elsewhere.
END_EFFECTOR_WARN_DEG = 20.0


def _body_frames(sk: Skeleton, roles: Mapping[str, str], P: np.ndarray) -> np.ndarray | None:
    """(T, 3, 3) chest frames, columns left, up, forward: up along the chest -> neck (or head)
    bone, left along the shoulders. None without a chest, a head or both upper arms."""
    need = ("chest", "head", "left_upperarm", "right_upperarm")
    if not all(r in roles for r in need):
        return None
    c, n = sk.index(roles["chest"]), sk.index(roles.get("neck", roles["head"]))
    up = P[:, n] - P[:, c]
    side = P[:, sk.index(roles["left_upperarm"])] - P[:, sk.index(roles["right_upperarm"])]
    fwd = np.cross(side, up)
    up = up / np.maximum(np.linalg.norm(up, axis=-1, keepdims=True), 1e-12)
    fwd = fwd / np.maximum(np.linalg.norm(fwd, axis=-1, keepdims=True), 1e-12)
    return np.stack([np.cross(up, fwd), up, fwd], axis=-1)


def _tip_directions(sk: Skeleton, P: np.ndarray, j: int) -> np.ndarray | None:
    """(T, 3) from joint j to the mean of its children and End Sites (P has them, (T, J + E, 3));
    None without any, or when they sit on the joint."""
    pts = list(sk.children[j]) + [sk.n_joints + e for e in np.flatnonzero(sk.end_site_parents == j)]
    if not pts:
        return None
    v = P[:, pts].mean(axis=1) - P[:, j]
    return v if np.median(np.linalg.norm(v, axis=-1)) > 1e-6 else None


def _face_directions(motion: Motion, rest: RestPose | None, roles: Mapping[str, str],
                     P: np.ndarray, R: np.ndarray) -> tuple[np.ndarray | None, str]:
    """(T, 3) world direction the face looks, and how it was found.

    "face points": the head's descendants (eyes, jaw, face bones) sit in front of it: the mean
    of their positions off the chest's up axis in the rig's natural posture
    (:meth:`RestPose.natural_motion`), carried by the head's rotation, is the face.
    "rest forward": a head with nothing in front (a head-top End Site only) looks where the
    chest faces in a captured rest (a T-pose), carried by the head's rotation.
    """
    sk = motion.skeleton
    h = sk.index(roles["head"])
    below = [d for d in sk.descendants(h) if d != h]
    pts = below + [sk.n_joints + e for e in np.flatnonzero(np.isin(sk.end_site_parents, [h] + below))]
    if pts:
        # The face's direction in the head's frame, from the rig's natural posture: the mean
        # of the face points off the chest's up axis there (eyes sit above the head joint).
        pose = (rest or RestPose.zero(sk)).natural_motion()
        R0, P0 = _world(pose)[0][0], forward_kinematics(pose, end_sites=True)
        F0 = _body_frames(sk, roles, P0)
        if F0 is not None:
            v0 = P0[0, pts].mean(axis=0) - P0[0, h]
            up0 = F0[0, :, 1]
            front0 = v0 - (v0 @ up0) * up0
            # more than 30 degrees off the up axis: in front (a head-top End Site is above)
            if np.linalg.norm(front0) > 0.5 * np.linalg.norm(v0):
                return R[:, h] @ (R0[h].T @ front0), "face points"
    if rest is not None and rest.captured:
        R0, _ = _world(rest.motion())
        F0 = _body_frames(sk, roles, forward_kinematics(rest.motion()))
        if F0 is not None:
            local = R0[0, h].T @ F0[0, :, 2]
            return R[:, h] @ local, "rest forward"
    return None, "none"


def _tip_in_chest(motion: Motion, roles: Mapping[str, str], role: str) -> np.ndarray | None:
    """(3,) unit direction of :func:`_tip_directions` in the chest frame, first frame."""
    sk = motion.skeleton
    P = forward_kinematics(motion, end_sites=True)
    F, d = _body_frames(sk, roles, P), _tip_directions(sk, P, sk.index(roles[role]))
    return None if F is None or d is None else _unit(F[0].T @ d[0])


def _angle_stats(a: np.ndarray, b: np.ndarray) -> dict:
    na, nb = np.linalg.norm(a, axis=-1), np.linalg.norm(b, axis=-1)
    cos = np.sum(a * b, axis=-1) / np.maximum(na * nb, 1e-12)
    d = np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return {"median_deg": float(np.median(d)), "p95_deg": float(np.percentile(d, 95)), "max_deg": float(d.max())}


def end_effector_agreement(a: Motion, b: Motion, mapping: Mapping[str, str],
                           rest_a: RestPose | None = None, rest_b: RestPose | None = None) -> dict:
    """How differently the head, hands and feet of two motions face, frame by frame.

    Bone cosines (:func:`bone_agreement`) see only mapped bones; the orientation of a joint at
    the end of a chain (a head without mapped face, a hand without mapped fingers) moves no
    mapped joint, so they cannot see it. Each direction is taken in its rig's chest frame
    (:func:`_body_frames`: left along the shoulders, up along the chest -> neck bone), so a
    difference of the chests does not count twice.

    * ``head_facing``: where the face looks (:func:`_face_directions`: face points in front of
      the head, else the chest's forward in a captured rest carried by the head).
    * ``left_palm``/``right_palm``: from the hand to the mean of its children and End Sites
      (fingers or the hand's End Site).
    * ``left_sole``/``right_sole``: from the foot to the mean of its children and End Sites
      (the toes).

    Parameters
    ----------
    a, b : Motion
        Same number of frames (the source and the retargeted motion).
    mapping : mapping joint of a -> joint of b
    rest_a, rest_b : RestPose, optional
        Their rests; a head without face points needs a captured one.

    Returns
    -------
    dict
        Per measured effector ``{"median_deg", "p95_deg", "max_deg", "joints", "how"}``
        (angles between the two directions, degrees); ``"warnings"``: a sentence per effector
        whose median exceeds :data:`END_EFFECTOR_WARN_DEG`. Effectors missing in either rig or
        unmapped are left out.
    """
    if a.n_frames != b.n_frames:
        raise ParameterError(f"motions have {a.n_frames} and {b.n_frames} frames; compare equal lengths")
    sa, sb = a.skeleton, b.skeleton
    ra, rb = skeleton_roles(sa), skeleton_roles(sb)
    Pa, Pb = forward_kinematics(a, end_sites=True), forward_kinematics(b, end_sites=True)
    Fa, Fb = _body_frames(sa, ra, Pa), _body_frames(sb, rb, Pb)
    out: dict = {}
    warn: list[str] = []
    if Fa is None or Fb is None:
        return {"warnings": warn}
    Ra, Rb = _world(a)[0], _world(b)[0]
    effectors = [("head_facing", "head")] + [(f"{s}_{k}", f"{s}_{r}") for s in ("left", "right")
                                              for k, r in (("palm", "hand"), ("sole", "foot"))]
    for key, role in effectors:
        if role not in ra or role not in rb or mapping.get(ra[role]) != rb[role]:
            continue
        if role == "head":
            da, how_a = _face_directions(a, rest_a, ra, Pa, Ra)
            db, how_b = _face_directions(b, rest_b, rb, Pb, Rb)
            how = f"{how_a} / {how_b}"
        else:
            da, db = _tip_directions(sa, Pa, sa.index(ra[role])), _tip_directions(sb, Pb, sb.index(rb[role]))
            how = "to children and End Sites"
        if da is None or db is None:
            continue
        # in each rig's chest frame
        la, lb = np.einsum("tab,ta->tb", Fa, da), np.einsum("tab,ta->tb", Fb, db)
        if role.endswith("foot") and rest_a is not None and rest_b is not None and rest_a.captured and rest_b.captured:
            # Two T-poses stand with flat feet, but the feet's tip points need not correspond
            # (an ankle -> toe joint slopes down, a foot End Site may not): only the turn away
            # from the rest counts. (A T-pose's hands are not posed alike: not for them.)
            ra0, rb0 = (_tip_in_chest(r.motion(), rr, role) for r, rr in ((rest_a, ra), (rest_b, rb)))
            if ra0 is not None and rb0 is not None:
                lb = lb @ _minimal_rotation(rb0, ra0).T
                how += ", relative to the rests"
        out[key] = {**_angle_stats(la, lb), "joints": f"{ra[role]}->{rb[role]}", "how": how}
        if out[key]["median_deg"] > END_EFFECTOR_WARN_DEG:
            warn.append(f"retarget: {key.replace('_', ' ')} ({ra[role]} -> {rb[role]}) differs from the "
                        f"source by {out[key]['median_deg']:.0f} degrees (median over frames; "
                        f"{out[key]['p95_deg']:.0f} at the 95th percentile); check the rest poses "
                        f"or map that joint's children")
    out["warnings"] = warn
    return out
