"""Roles of a skeleton's joints and joint maps between skeletons.

:func:`skeleton_roles` finds the pelvis, spine base, chest, neck, head and per side collar,
upper arm, forearm, hand, thigh, shin, foot and toe of any skeleton (:data:`ROLES`;
:data:`CORE_ROLES` a whole-body transfer needs); :func:`joint_map` pairs two skeletons' joints
by role or name (plus a user map), :func:`missing_core_roles` says what a map lacks;
:func:`leg_length_m` and :func:`legs_of` read the legs. The module notes of
:mod:`hhtsim.edit.retarget` say how the roles are found.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..motion.groups import joint_groups
from ..motion.skeleton import Skeleton
from .plants import Leg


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
