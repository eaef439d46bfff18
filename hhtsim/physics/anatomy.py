"""Where the body parts of a BVH skeleton are: pelvis, legs, feet, toes, hands, head.

Read from joint names (:func:`hhtsim.motion.groups.classify_joints`) and from the hierarchy, so
it works for rigs hhtsim has never seen: the ankle is the first ``feet`` joint of each leg, its
toe the child with the most descendants, the knee and hip the nearest ancestors at a real bone
length. Everything here is in the skeleton's own frame and units; the MJCF builder and the
foot-skate repair both use it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..motion.groups import classify_joints, joint_groups
from ..motion.skeleton import Skeleton

__all__ = ["SIDES", "Anatomy", "anatomy", "require_two_legs", "rest_positions"]

SIDES = ("left", "right")


@dataclass(frozen=True)
class Leg:
    """Joint indices of one leg; ``toe`` is None when the foot has no toe joint."""

    hip: int
    knee: int
    ankle: int
    toe: int | None


@dataclass(frozen=True)
class Arm:
    """Joint indices of one arm (shoulder = upper-arm joint, hand = wrist/hand joint)."""

    shoulder: int
    elbow: int
    hand: int


@dataclass(frozen=True)
class Anatomy:
    """Body-part map of a skeleton (joint indices).

    Attributes
    ----------
    parts : tuple of (side, part) per joint
        From :func:`classify_joints`: side in left/right/centre, part in root/spine/head/arm/leg.
    legs : dict side -> Leg (only the sides found)
    arms : dict side -> Arm (only the sides with a hand joint)
    hands : dict side -> joint index of the wrist/hand joint
    head : int or None
        The skull joint (its descendants, eyes and jaw, get no geometry of their own).
    pelvis : int
        Body root: the joint where the legs and the spine branch.
    main_path : tuple of int
        The trunk, pelvis to skull (torso capsules run along it only; side branches of the
        spine such as iClone's rib and breast helpers get no geometry).
    no_geometry : frozenset of int
        Joints whose bones are covered by a hand, head or foot geom, or that are placeholders.
    """

    parts: tuple[tuple[str, str], ...]
    legs: dict
    arms: dict
    hands: dict
    head: int | None
    pelvis: int
    main_path: tuple[int, ...]
    no_geometry: frozenset

    def limb_segment(self, skeleton: Skeleton, j: int) -> str | None:
        """"upper_arm", "forearm", "thigh", "shin", "above_shoulder", "above_hip" or None for
        the bone that starts at joint ``j`` (its body)."""
        def between(top, bottom):  # joints on the path from top (incl.) to bottom (excl.)
            out, x = [], int(skeleton.parents[bottom])
            while x >= 0:
                out.append(x)
                if x == top:
                    return set(out)
                x = int(skeleton.parents[x])
            return set()

        limbs = [(a.shoulder, a.elbow, a.hand, ("upper_arm", "forearm", "above_shoulder"))
                 for a in self.arms.values()]
        limbs += [(g.hip, g.knee, g.ankle, ("thigh", "shin", "above_hip")) for g in self.legs.values()]
        for top, mid, end, names in limbs:
            if j in between(top, mid):
                return names[0]
            if j in between(mid, end):
                return names[1]
            if j in _ancestors(skeleton, top):
                return names[2]
        return None


def _ancestors(sk: Skeleton, j: int) -> set[int]:
    out, x = set(), int(sk.parents[j])
    while x >= 0:
        out.add(x)
        x = int(sk.parents[x])
    return out


def rest_positions(skeleton: Skeleton) -> tuple[np.ndarray, np.ndarray]:
    """Zero-pose (all channels 0, OFFSETs as given) joint and End Site positions, file frame/units.

    Returns
    -------
    joints : np.ndarray [shape=(J, 3)]
    end_sites : np.ndarray [shape=(E, 3)]
    """
    p = np.zeros((skeleton.n_joints, 3))
    for j, par in enumerate(skeleton.parents):
        p[j] = skeleton.offsets[j] + (p[par] if par >= 0 else 0.0)
    e = p[skeleton.end_site_parents] + skeleton.end_site_offsets
    return p, e


def _body_rest(skeleton: Skeleton) -> tuple[np.ndarray, np.ndarray]:
    """:func:`rest_positions` without the moving roots' OFFSETs: those place the body in the
    world (a Bandai file's hips sit 4.5 m from their parent), they are no bone, and a body's
    extent or a limb's length read with them would be the room's."""
    roots = list(skeleton.moving_roots)
    if not roots or not np.any(skeleton.offsets[roots]):
        return rest_positions(skeleton)
    offsets = skeleton.offsets.copy()
    offsets[roots] = 0.0
    p = np.zeros((skeleton.n_joints, 3))
    for j, par in enumerate(skeleton.parents):
        p[j] = offsets[j] + (p[par] if par >= 0 else 0.0)
    return p, p[skeleton.end_site_parents] + skeleton.end_site_offsets


def _ancestor_at_distance(sk: Skeleton, start: int, rest: np.ndarray, min_len: float) -> int:
    """Nearest ancestor of ``start`` at least ``min_len`` away in the zero pose (skips helpers)."""
    j = int(sk.parents[start])
    while j >= 0:
        if np.linalg.norm(rest[start] - rest[j]) >= min_len or sk.parents[j] < 0:
            return j
        j = int(sk.parents[j])
    return int(sk.parents[start])


def _main_child(sk: Skeleton, j: int, allowed: set[int]) -> int | None:
    kids = [c for c in sk.children[j] if c in allowed]
    if not kids:
        return None
    # the toe that carries the toes (most descendants), then the longest, then file order
    return max(kids, key=lambda c: (len(sk.descendants(c)), np.linalg.norm(sk.offsets[c]), -c))


def chain_length(sk: Skeleton, top: int, bottom: int) -> float:
    """Sum of OFFSET lengths on the path from ``top`` down to its descendant ``bottom`` (units)."""
    total, j = 0.0, bottom
    while j != top and j >= 0:
        total += float(np.linalg.norm(sk.offsets[j]))
        j = int(sk.parents[j])
    return total


def anatomy(skeleton: Skeleton) -> Anatomy:
    """The body-part map of ``skeleton`` (see :class:`Anatomy`)."""
    sk = skeleton
    cls = classify_joints(sk)
    parts = tuple(cls[n] for n in sk.joint_names)
    groups = joint_groups(sk)
    rest, ends = _body_rest(sk)
    extent = float(np.ptp(np.vstack([rest, ends]), axis=0).max()) or 1.0
    feet = {sk.index(n) for n in groups["feet"]}
    hands = {sk.index(n) for n in groups["hands"]}

    legs: dict[str, Leg] = {}
    arms: dict[str, Arm] = {}
    hand_joints: dict[str, int] = {}
    for side in SIDES:
        leg = [sk.index(n) for n in groups[f"{side}_leg"]]
        foot = [j for j in leg if j in feet]
        if foot:
            ankle = foot[0]
            toe = _main_child(sk, ankle, feet)
            knee = _ancestor_at_distance(sk, ankle, rest, 0.1 * extent)
            hip = _ancestor_at_distance(sk, knee, rest, 0.1 * extent)
            legs[side] = Leg(hip=hip, knee=knee, ankle=ankle, toe=toe)
        arm_hands = [sk.index(n) for n in groups[f"{side}_arm"] if sk.index(n) in hands]
        if arm_hands:
            hand = arm_hands[0]
            hand_joints[side] = hand
            elbow = _ancestor_at_distance(sk, hand, rest, 0.07 * extent)
            shoulder = _ancestor_at_distance(sk, elbow, rest, 0.07 * extent)
            arms[side] = Arm(shoulder=shoulder, elbow=elbow, hand=hand)

    head_part = [j for j, (s, p) in enumerate(parts) if p == "head"]
    named = [j for j in head_part if "head" in sk.joint_names[j].lower()]
    head = named[0] if named else (max(head_part, key=lambda j: (chain_length(sk, 0, j), -j))
                                   if head_part else None)

    # Pelvis: the deepest common ancestor of the ankles and the head.
    def ancestors(j):
        out = []
        while j >= 0:
            out.append(j)
            j = int(sk.parents[j])
        return out[::-1]

    ends = [leg.ankle for leg in legs.values()] + ([head] if head is not None else [])
    if ends:
        paths = [ancestors(j) for j in ends]
        pelvis = paths[0][0]
        for k in range(min(len(p) for p in paths)):
            if all(p[k] == paths[0][k] for p in paths):
                pelvis = paths[0][k]
    else:
        pelvis = sk.moving_roots[-1] if sk.moving_roots else 0

    main_path: list[int] = []
    top = head if head is not None else pelvis
    x = top
    while x >= 0:
        main_path.append(x)
        if x == pelvis:
            break
        x = int(sk.parents[x])
    main_path = main_path[::-1]

    skip: set[int] = set(sk.placeholder_roots)
    for leg in legs.values():
        covered = set(sk.descendants(leg.ankle)) - {leg.ankle}
        if leg.toe is not None:
            covered -= {leg.toe}
        skip |= covered
    for j in hand_joints.values():
        skip |= set(sk.descendants(j)) - {j}
    if head is not None:
        skip |= set(sk.descendants(head)) - {head}
    # joints above the pelvis on its root chain carry no body (ground-projection roots)
    j = int(sk.parents[pelvis])
    while j >= 0:
        skip.add(j)
        j = int(sk.parents[j])
    return Anatomy(parts=parts, legs=legs, arms=arms, hands=hand_joints, head=head,
                   pelvis=int(pelvis), main_path=tuple(int(x) for x in main_path),
                   no_geometry=frozenset(int(s) for s in skip))


def require_two_legs(skeleton: Skeleton) -> Anatomy:
    """The anatomy of ``skeleton``, or a ParameterError when it lacks a left or a right foot.

    Floor contact, skating and PFC are measured on the feet: a rig without them (one joint, an
    upper body alone, joints named so that no leg is found) would be judged on nothing and
    "floating" by its whole height, so the physics check refuses it up front.
    """
    an = anatomy(skeleton)
    missing = [side for side in SIDES if side not in an.legs]
    if missing:
        found = "no feet found" if len(missing) == 2 else f"no {missing[0]} foot found"
        raise ParameterError(
            f"{found} (joints named like foot/ankle/toe on a left and a right leg chain; "
            f"{skeleton.n_joints} joint(s) in all): the physics check needs two legs; name the feet "
            "in the BVH file or retarget the clip onto a full-body rig")
    return an


#: Classes of self-contact (:func:`pair_class`): where a limb may rest on the body in clean
#: capture (hands on hips: ``arm_abdomen``) and where it hardly ever goes in (a hand inside the
#: chest or head: ``arm_chest_head``), so each gets its own limit.
PAIR_CLASSES = ("arm_chest_head", "arm_abdomen", "limbs", "other")
_ARM = ("hand", "forearm", "upper_arm")
_LEG = ("thigh", "shin", "foot")


def body_regions(skeleton: Skeleton, an: Anatomy | None = None) -> tuple[tuple[str, str], ...]:
    """(region, side) of every joint's body: region in hand, forearm, upper_arm, thigh, shin,
    foot, head, chest (the trunk from where the arms branch up to the neck) or abdomen (the
    trunk below, and the pelvis); side left/right for limbs, centre otherwise."""
    sk = skeleton
    an = an if an is not None else anatomy(sk)
    out: dict[int, tuple[str, str]] = {}
    for side, g in an.legs.items():
        for top, name in ((g.hip, "thigh"), (g.knee, "shin"), (g.ankle, "foot")):
            for j in sk.descendants(top):
                out[j] = (name, side)
    for side, a in an.arms.items():
        for top, name in ((a.shoulder, "upper_arm"), (a.elbow, "forearm"), (a.hand, "hand")):
            for j in sk.descendants(top):
                out[j] = (name, side)
    if an.head is not None:
        for j in sk.descendants(an.head):
            out[j] = ("head", "centre")
    path = list(an.main_path)
    shoulders = [a.shoulder for a in an.arms.values()]
    branch = len(path)
    for k, j in enumerate(path):  # the highest trunk joint above which both arms hang
        if shoulders and all(j in _ancestors(sk, s) | {s} for s in shoulders):
            branch = k
    chest = set(path[branch:]) if branch < len(path) else set()
    for j in range(sk.n_joints):
        if j in out:
            continue
        up = _ancestors(sk, j) | {j}
        out[j] = ("chest", "centre") if up & chest else ("abdomen", "centre")
    return tuple(out[j] for j in range(sk.n_joints))


def pair_class(a: tuple[str, str], b: tuple[str, str]) -> str:
    """The :data:`PAIR_CLASSES` entry of a contact between body regions ``a`` and ``b``
    (from :func:`body_regions`)."""
    (ra, sa), (rb, sb) = a, b
    if (ra in _ARM and rb in _ARM) or (ra in _LEG and rb in _LEG):
        return "limbs" if sa != sb else "other"
    if (ra in _ARM and rb in _LEG) or (ra in _LEG and rb in _ARM):
        return "limbs"
    for x, y in ((ra, rb), (rb, ra)):
        if x in ("hand", "forearm") and y == "chest":
            return "arm_chest_head"
        if x in _ARM and y == "head":
            return "arm_chest_head"
        if x in _ARM and y == "abdomen":
            return "arm_abdomen"
    return "other"
