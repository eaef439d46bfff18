"""Twist bones: which joints of a rig are twist bones, and their share of a bone's twist.

:func:`twist_joints` finds the twist bones on mapped bones (on the bone and running along it, or
named "twist"); the swing-twist helpers give each its share of the twist in retargeting.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..motion.kinematics import global_transforms
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .rest_poses import RestPose, _posed_rest
from .rig_geometry import _aim_points, _unit
from .roles import _ancestors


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
