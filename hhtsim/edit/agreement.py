"""How well a retargeted motion agrees with its source: bones and end effectors.

:func:`bone_agreement` compares the mapped bones' directions; :func:`end_effector_agreement`
what they cannot see, the head's facing and the palms' and soles' directions in each rig's
chest frame (warning level :data:`END_EFFECTOR_WARN_DEG`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .rest_poses import RestPose
from .rig_geometry import _minimal_rotation, _unit, _world
from .roles import skeleton_roles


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
