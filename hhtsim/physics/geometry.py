"""The collision geometry of a generated humanoid: capsules along the bones with radii by body
part (:data:`RADIUS_FRACTIONS`, from anthropometric tables), scaled to the figure's height; each
foot a heel-to-ball capsule and a toe capsule whose soles sit where the reference clip's planted
feet are; the head a sphere, each hand a capsule (:func:`_geometry`, :func:`_foot_frames`).
:mod:`hhtsim.physics.mjcf` builds the model from them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from ..motion.kinematics import global_transforms
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .anatomy import SIDES, chain_length, rest_positions
from .humanoid import world_rotation

#: Capsule radius of each body part as a fraction of the figure's height H (a 1.70 m figure:
#: torso 9.4 cm, abdomen 7.7 cm, pelvis 5.9 cm, thigh 5.6 cm, shin 4.1 cm, upper arm 4.3 cm, forearm 3.4 cm,
#: hand 2.0 cm, head 8.5 cm). A capsule is round, so each radius is the segment's smaller half
#: thickness (depth, or circumference / 2 pi): real contact (hands on hips, thighs together)
#: then reads as touching or shallow, and a limb inside another reads as deep. Sources:
#: de Leva (1996) J Biomech 29:1223 (segment lengths), Dempster (1955) WADC-TR-55-159 and the
#: ANSUR II (2012) anthropometric survey (circumferences, depths, breadths) as ratios to stature:
#:
#: - torso 0.055: chest depth 0.12-0.13 H -> half 0.06-0.065; abdominal depth 0.11 H -> 0.055
#:   (the smaller, so that arms hanging at the sides of narrow-shouldered rigs stay clear);
#: - abdomen 0.045: the spine bone leaving the pelvis; waist breadth 0.15-0.16 H, depth 0.11 H,
#:   less than half the depth so that arms hanging at the sides stay clear of the waist;
#: - pelvis 0.035: the hip-joint-to-hip-joint bone; its surface reaches 0.05 + 0.035 = 0.085 H
#:   from the midline = half the bi-iliac breadth (0.16-0.17 H), where hands rest on the hips;
#: - shoulder 0.022: clavicle / trapezius thickness over the shoulder girdle (~3.5-4 cm);
#: - neck 0.030: neck circumference 0.19-0.22 H / 2 pi;
#: - upper_arm 0.025: upper-arm circumference 0.16-0.18 H / 2 pi (biceps, relaxed);
#: - forearm 0.020: mean of forearm (0.15 H) and wrist (0.10 H) circumferences / 2 pi;
#: - arm 0.020: an arm bone not split into upper arm and forearm;
#: - hand 0.012: hand thickness 0.015-0.02 H and breadth 0.05 H (a round capsule in between);
#: - thigh 0.033: mid-thigh circumference 0.30 H / 2 pi = 0.048, knee 0.22 H / 2 pi = 0.035,
#:   taken at the knee end so that thighs together read as touching;
#: - shin 0.024: calf 0.21 H and ankle 0.13 H circumferences / 2 pi, mean;
#: - leg 0.028: a leg bone not split into thigh and shin;
#: - foot 0.014: foot height at the ball ~0.03 H / 2 (the foot code's own);
#: - head 0.050: head breadth 0.09 H and length 0.115 H, halved and averaged (a sphere).
RADIUS_FRACTIONS = MappingProxyType({
    "torso": 0.055, "abdomen": 0.045, "pelvis": 0.035, "shoulder": 0.022, "neck": 0.030,
    "upper_arm": 0.025, "forearm": 0.020, "arm": 0.020, "hand": 0.012,
    "thigh": 0.033, "shin": 0.024, "leg": 0.028, "foot": 0.014, "head": 0.050,
})
#: Inset of a limb capsule's segment at each joint, per bone length, and at most the capsule's
#: radius: the cap then reaches the joint centre, so neighbours meet there (no gap at the knee
#: or ankle for a hand or the other knee to pass through unseen) without overlapping along
#: the bone.
LIMB_INSET = 0.20
#: Inset of a spine capsule at each joint, per bone length (more than a limb's: the trunk's
#: large caps overlap their neighbours anyway, and the top one must not reach into the chin).
SPINE_INSET = 0.25
#: Segments of the trunk (spine, pelvis, neck, shoulder girdle): contacts among them are the
#: trunk's shape, not a penetration, and are excluded.
TRUNK_SEGMENTS = frozenset({"torso", "pelvis", "neck", "shoulder"})
#: Segments next to the trunk: excluded against trunk bodies within two links (upper arm -
#: chest at the shoulder, thigh - abdomen at the hip, head - chest at the neck).
ROOT_SEGMENTS = frozenset({"upper_arm", "thigh", "arm", "leg", "head"})
HEAD_FRACTION = 0.115  # head (skull base to crown) per height, when the rig has no head-top site
TOE_EXTENSION = 0.35  # toe length per ankle-ball length, when the toe has no End Site
HEEL_BACK = 0.25      # heel behind the ankle per ankle-ball horizontal length

_AXIS_VEC = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
_NAME_OK = re.compile(r"[^A-Za-z0-9_.:\-]")



# --------------------------------------------------------------------------------------------
# geometry


@dataclass
class _Geom:
    body: int
    name: str
    part: str
    kind: str          # "capsule" | "sphere"
    p0: np.ndarray     # body-frame metres
    p1: np.ndarray | None
    radius: float
    segment: str = ""  # RADIUS_FRACTIONS key (the feet leave it empty): drives the excludes


def _seg_point_dist(p, a, b) -> float:
    ab = b - a
    t = np.clip(np.dot(p - a, ab) / max(np.dot(ab, ab), 1e-30), 0.0, 1.0)
    return float(np.linalg.norm(p - (a + t * ab)))


def _unit(v, fallback=None):
    n = np.linalg.norm(v)
    if n < 1e-12:
        return fallback
    return v / n


def _trunk_scale(sk: Skeleton, an) -> float:
    """A height proxy from the rig alone (m): pelvis-to-skull plus pelvis-to-ankle lengths / 0.84."""
    legs = [chain_length(sk, an.pelvis, leg.ankle) for leg in an.legs.values()] or [0.0]
    up = chain_length(sk, an.pelvis, an.head) if an.head is not None else 0.0
    base = (up + float(np.mean(legs))) * sk.length_unit_m
    return base / (1.0 - HEAD_FRACTION - 0.04) if base > 0 else 1.7


def _bone_kind(sk: Skeleton, an, parent: int, child: int | None) -> str | None:
    """Body part of the bone from ``parent`` to ``child`` (None: an End Site), or None when
    the bone gets no capsule (helper branches off the trunk)."""
    main = set(an.main_path)
    part = an.parts[parent][1]
    child_part = an.parts[child][1] if child is not None else part
    if parent in main:
        if child is None or child in main:
            vec = sk.offsets[child] if child is not None else sk.end_site_offsets[
                np.flatnonzero(sk.end_site_parents == parent)].mean(axis=0)
            long = np.linalg.norm(vec) * sk.length_unit_m > 0.08 * _trunk_scale(sk, an)
            # a long spine-to-neck bone (DAZ "chest > neck") is upper chest, not neck
            return "neck" if part == "head" or (child_part == "head" and not long) else "torso"
        return {"leg": "pelvis", "arm": "shoulder"}.get(child_part)
    if part not in ("arm", "leg"):
        return None
    seg = an.limb_segment(sk, parent)
    return {"upper_arm": "upper_arm", "forearm": "forearm", "thigh": "thigh", "shin": "shin",
            "above_shoulder": "shoulder", "above_hip": "pelvis"}.get(seg, part)


def _part_label(an, j: int, kind: str) -> str:
    side, part = an.parts[j]
    if kind in ("pelvis", "torso"):
        return "torso"
    if kind == "foot":
        return f"{side}_foot"
    if kind == "hand":
        return f"{side}_hand"
    if part in ("arm", "leg") and side in SIDES:
        return f"{side}_{part}"
    if part == "head" or kind == "neck":
        return "head"
    return "torso"


def _fit_point(R: np.ndarray, p: np.ndarray, c0: np.ndarray, radius: float, weight: float) -> np.ndarray:
    """Body-frame centre c of a sphere of ``radius`` that stands on the floor in the given
    frames: least squares of (p_z + (R c)_z - radius) with a pull of ``weight`` per frame
    towards ``c0`` (the rig-based guess; it fixes what the frames do not constrain).

    R : (N, 3, 3) body rotations, p : (N, 3) body origins (world, metres).
    """
    A = R[:, 2, :]
    lam = weight * len(A)
    lhs = A.T @ A + lam * np.eye(3)
    rhs = A.T @ (radius - p[:, 2]) + lam * c0
    return np.linalg.solve(lhs, rhs)


def _planted(z: np.ndarray, xy: np.ndarray, fps: float, height_m: float) -> np.ndarray:
    """Frames where a point is near its lowest and slow: (T,) bool."""
    speed = np.zeros(len(z))
    if len(z) > 1:
        speed[1:] = np.linalg.norm(np.diff(xy, axis=0), axis=1) * fps
    level = np.percentile(z, 5) + 0.015 * height_m
    return (z <= level) & (speed <= 0.15 * height_m)


def _foot_frames(reference: Motion | None, sk: Skeleton, an, height_m: float, fit: bool = True):
    """Per leg, the foot's sphere centres in their bodies' frames (metres).

    ``heel`` and ``ball`` (or ``tip`` without a toe joint) in the ankle frame, ``toe`` and
    ``tip`` in the toe frame. The rig gives a first guess (spheres on the line through the
    joints, the heel under the ankle at the level of the toes, "down" from the zero pose when
    it stands, else perpendicular to the foot on the shin's side); with a reference clip each
    centre is then fitted by least squares so that it stands on the floor in the frames where
    it is planted (near its lowest and slow).
    """
    unit = sk.length_unit_m
    A = world_rotation(sk)
    upright = _zero_pose_upright(sk, an)
    r = RADIUS_FRACTIONS["foot"] * height_m
    have_ref = reference is not None and reference.n_frames >= 10
    if have_ref:
        R_file, p_file = global_transforms(reference)
        R = np.einsum("ab,tjbc->tjac", A, R_file)
        p = np.einsum("ab,tjb->tja", A, p_file) * unit
    out = {}
    for side, leg in an.legs.items():
        a, t = leg.ankle, leg.toe
        tip_joint = t if t is not None else a
        es = np.flatnonzero(sk.end_site_parents == tip_joint)
        tip = sk.end_site_offsets[es].mean(axis=0) * unit if es.size else None
        if tip is not None and np.linalg.norm(tip) < 0.006 * height_m:
            tip = None
        ball = sk.offsets[t] * unit if t is not None else None
        up_file = np.array(_AXIS_VEC[sk.up_axis])
        front = ball if ball is not None else tip
        d = -up_file
        if not upright:  # perpendicular to the foot, on the shin's side
            d = _unit(sk.offsets[a].astype(float), -up_file)
            if front is not None:
                d = _unit(d - np.dot(d, _unit(front)) * _unit(front), -up_file)
        if t is not None and tip is None:  # toe without End Site: extend along the foot
            fwd_t = _unit(ball)
            if have_ref:
                h = p[:, t] - p[:, a]
                h[:, 2] = 0.0
                lowz = p[:, t, 2]
                sel = _planted(lowz, p[:, t, :2], reference.fps, height_m)
                if sel.sum() >= 5:
                    hu = h[sel] / np.maximum(np.linalg.norm(h[sel], axis=1, keepdims=True), 1e-12)
                    fwd_t = _unit(np.einsum("tba,tb->a", R[sel, t], hu), fwd_t)
            tip = TOE_EXTENSION * np.linalg.norm(ball) * fwd_t
        # first guesses
        guess = {}
        if front is None:
            guess["heel"] = (a, d * r)
        else:
            tip_in_ankle = ball + tip if (t is not None and tip is not None) else front
            depth = max(float(np.dot(front, d)), float(np.dot(tip_in_ankle, d)))
            horiz = front - np.dot(front, d) * d
            guess["heel"] = (a, d * depth - HEEL_BACK * horiz)
            if t is not None:
                guess["ball"] = (a, ball)
                guess["toe"] = (t, np.zeros(3))
                guess["tip"] = (t, tip)
            else:
                guess["tip"] = (a, tip)
        info = {"radius": r, "fitted": False, "planted_frames": {}}
        for key, (body, c0) in guess.items():
            c = c0
            if have_ref and fit:
                world = p[:, body] + np.einsum("tab,b->ta", R[:, body], c0)
                sel = _planted(world[:, 2], world[:, :2], reference.fps, height_m)
                if sel.sum() >= 5:
                    c = _fit_point(R[sel, body], p[sel, body], c0, r, weight=0.1)
                    info["fitted"] = True
                    info["planted_frames"][key] = int(sel.sum())
            info[key] = c
        out[side] = info
    return out


def _zero_pose_upright(sk: Skeleton, an) -> bool:
    """True when the zero pose stands: the head above the pelvis and the ankles below it."""
    if an.head is None or not an.legs:
        return False
    up = np.array(_AXIS_VEC[sk.up_axis])
    rest, _ = rest_positions(sk)
    span = max(chain_length(sk, an.pelvis, an.head), 1e-9)
    head_up = np.dot(rest[an.head] - rest[an.pelvis], up) > 0.6 * span
    legs_down = all(
        np.dot(rest[leg.ankle] - rest[an.pelvis], up) < -0.6 * chain_length(sk, an.pelvis, leg.ankle)
        for leg in an.legs.values())
    return bool(head_up and legs_down)


def _has_crown(sk: Skeleton, an, height_m: float) -> bool:
    """True when a joint or End Site of the head reaches >= 6 % of the height past the skull joint."""
    rest, rest_es = rest_positions(sk)
    h = an.head
    desc = list(sk.descendants(h))
    pts = [rest[d] for d in desc if d != h] + [rest_es[e] for e in np.flatnonzero(np.isin(sk.end_site_parents, desc))]
    return any(np.linalg.norm(p - rest[h]) * sk.length_unit_m >= 0.06 * height_m for p in pts)


def _head_length(sk: Skeleton, an, height_m: float) -> tuple[np.ndarray, float]:
    """Direction (head frame) and length (m) from the skull joint to the crown."""
    unit = sk.length_unit_m
    h = an.head
    es = np.flatnonzero(sk.end_site_parents == h)
    tip = sk.end_site_offsets[es].mean(axis=0) * unit if es.size else np.zeros(3)
    along = _unit(sk.offsets[h].astype(float), np.array(_AXIS_VEC[sk.up_axis]))
    if np.linalg.norm(tip) >= 0.06 * height_m:
        return _unit(tip), max(float(np.linalg.norm(tip)), HEAD_FRACTION * height_m)
    return along, HEAD_FRACTION * height_m


def _estimate_height(sk: Skeleton, an, reference: Motion | None) -> float:
    """First height estimate (m): crown to ankle of the straightened figure, or the clip's."""
    unit = sk.length_unit_m
    if reference is not None and reference.n_frames:
        from ..motion.units import skeleton_height

        return float(skeleton_height(reference) * unit)
    return _trunk_scale(sk, an)


def _geometry(sk: Skeleton, an, bodies, H: float, feet: dict) -> list[_Geom]:
    unit = sk.length_unit_m
    rest, rest_es = rest_positions(sk)
    min_len = 0.012 * H
    geoms: list[_Geom] = []
    foot_joints = {leg.ankle: side for side, leg in an.legs.items()}
    toe_joints = {leg.toe: side for side, leg in an.legs.items() if leg.toe is not None}
    hand_joints = {j: side for side, j in an.hands.items()}

    # bones: from each joint (its body) to each child / End Site
    candidates = []  # (parent, child_or_None, p0_file, p1_file, local_vec_m)
    for j in range(sk.n_joints):
        if j in an.no_geometry or j in foot_joints or j in toe_joints or j in hand_joints or j == an.head:
            continue
        for c in sk.children[j]:
            vec = sk.offsets[c] * unit
            if np.linalg.norm(vec) >= min_len and _bone_kind(sk, an, j, c) is not None:
                candidates.append((j, c, rest[j], rest[c], vec))
        for e in np.flatnonzero(sk.end_site_parents == j):
            vec = sk.end_site_offsets[e] * unit
            if np.linalg.norm(vec) >= min_len and _bone_kind(sk, an, j, None) is not None:
                candidates.append((j, None, rest[j], rest_es[e], vec))
    # drop a bone lying inside a longer one (twist and share bones of iClone-style rigs)
    keep = []
    tol = 0.01 * H / unit
    for i, (j, c, a0, a1, vec) in enumerate(candidates):
        la = np.linalg.norm(a1 - a0)
        inside = False
        for k, (j2, c2, b0, b1, vec2) in enumerate(candidates):
            lb = np.linalg.norm(b1 - b0)
            if k == i or lb < la - 1e-12 or (abs(lb - la) <= 1e-12 and k > i):
                continue
            if _seg_point_dist(a0, b0, b1) <= tol and _seg_point_dist(a1, b0, b1) <= tol:
                inside = True
                break
        if not inside:
            keep.append((j, c, vec))
    for j, c, vec in keep:
        kind = _bone_kind(sk, an, j, c)
        if kind is None:
            continue
        r = RADIUS_FRACTIONS[kind] * H
        length = float(np.linalg.norm(vec))
        if kind in ("pelvis", "shoulder"):
            inset0 = inset1 = 0.0  # the caps round off the hip / shoulder joint
        elif kind == "torso":
            inset0 = inset1 = SPINE_INSET * length
            if c is None or an.parts[c][1] == "head":  # trunk top: the cap ends near the neck base
                inset1 = max(inset1, min(0.6 * r, 0.5 * length))
            if j == an.pelvis:  # the pelvis capsules cover the hips; arms hang beside them
                r = RADIUS_FRACTIONS["abdomen"] * H
                inset0 = max(inset0, min(r, 0.5 * length))
        else:
            inset0 = inset1 = min(LIMB_INSET * length, r)
        u = vec / length
        p0, p1 = u * inset0, vec - u * inset1
        target = sk.joint_names[c] if c is not None else "end"
        geoms.append(_Geom(j, f"{bodies[j]}>{_NAME_OK.sub('_', target)}", _part_label(an, j, kind),
                           "capsule", p0, p1, r, kind))

    # head: a sphere from the skull joint to the crown
    if an.head is not None:
        u, length = _head_length(sk, an, H)
        r = min(RADIUS_FRACTIONS["head"] * H, 0.5 * length)
        # centred mid-skull; a sphere as long as the head would be as wide too (too wide)
        geoms.append(_Geom(an.head, f"{bodies[an.head]}:head", "head", "sphere", u * 0.5 * length,
                           None, r, "head"))
    # hands: one capsule from the wrist over the fingers
    for j, side in hand_joints.items():
        desc = [d for d in sk.descendants(j) if d != j]
        pts = [rest[d] - rest[j] for d in desc]
        pts += [rest_es[e] - rest[j] for e in np.flatnonzero(np.isin(sk.end_site_parents, [j] + desc))]
        pts = [p * unit for p in pts if np.linalg.norm(p) * unit >= min_len]
        fore = _unit(sk.offsets[j].astype(float), np.array([1.0, 0, 0]))
        if pts:
            u = _unit(np.mean(pts, axis=0), fore)
            length = max(float(np.dot(p, u)) for p in pts) * 0.85
        else:
            u, length = fore, 0.1 * H
        r = RADIUS_FRACTIONS["hand"] * H
        length = max(length, 2.5 * r)
        geoms.append(_Geom(j, f"{bodies[j]}:hand", f"{side}_hand", "capsule",
                           u * 0.5 * r, u * (length - r), r, "hand"))
    # feet: heel-to-ball and toe capsules (one heel-to-tip capsule without a toe joint)
    for side, leg in an.legs.items():
        f = feet[side]
        r, label = f["radius"], f"{side}_foot"
        if "ball" in f:
            geoms.append(_Geom(leg.ankle, f"{bodies[leg.ankle]}:heel", label, "capsule",
                               f["heel"], f["ball"], r))
            geoms.append(_Geom(leg.toe, f"{bodies[leg.toe]}:toe", label, "capsule",
                               f["toe"], f["tip"], 0.9 * r))
        elif "tip" in f:
            geoms.append(_Geom(leg.ankle, f"{bodies[leg.ankle]}:foot", label, "capsule",
                               f["heel"], f["tip"], r))
        else:
            geoms.append(_Geom(leg.ankle, f"{bodies[leg.ankle]}:heel", label, "sphere",
                               f["heel"], None, r))
    return geoms


