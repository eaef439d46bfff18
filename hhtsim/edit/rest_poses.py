"""Rest poses of a rig and the re-aiming that makes two rests the same posture.

:class:`RestPose` and :func:`rest_pose` (a detected calibration frame or the zero pose, with the
take's natural joint relations: :func:`natural_values`); :func:`_aligned_target_rest` re-aims a
target rest onto a source rest, as the module notes of :mod:`hhtsim.edit.retarget` describe.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import global_transforms, local_rotations
from ..motion.motion import Motion
from ..motion.ops import detect_rest_frame
from ..motion.rotations import euler_to_quat, quat_mean, quat_to_euler
from ..motion.skeleton import Skeleton, readonly
from .rig_geometry import (
    _aim_points,
    _axes,
    _best_rotation,
    _child_mean,
    _nearest_mapped_ancestor,
    _unit,
    _yaw_part,
)
from .roles import skeleton_roles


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
