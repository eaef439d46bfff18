"""A MuJoCo humanoid (MJCF) built from a BVH skeleton.

One body per BVH joint, hinges declared in the joint's channel order (MuJoCo composes the hinges
of a body in declaration order, which is BVH's intrinsic Euler convention, so replay is exact),
three slides for a non-root joint with position channels, a free joint for every moving root
(a direct child of the world; a placeholder root such as Bandai's ``joint_Root`` becomes a
mocap body and the moving root below it a free body of its own). Capsules run along the bones
with radii by body part, scaled to the figure's height; each foot is a heel-to-ball capsule and
a toe capsule (or one heel-to-tip capsule without a toe joint) whose soles sit where the
reference clip's planted feet are; the head is a sphere and each hand a capsule. Masses come
from the geom volumes at body density. Self-collision is on, minus parent-child pairs (MuJoCo),
the trunk's own pairs and its neighbours at the shoulder, hip and neck, and pairs that already
touch in the rest pose (``<exclude>``, see :func:`_anatomical_excludes`).

World frame = hhtsim's: metres, Z up (a Y-up file is turned +90 degrees about X at the roots).
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import global_transforms
from ..motion.motion import Motion
from ..motion.skeleton import POSITION_CHANNELS, ROTATION_CHANNELS, Skeleton
from .anatomy import SIDES, anatomy, chain_length, rest_positions
from .humanoid import (  # noqa: F401  (re-exported: the old import paths)
    _MODELS,
    Humanoid,
    JointPlan,
    _compiled,
    _offset_mismatch,
    _quat_wxyz,
    joint_names_for,
    joint_plan,
    world_rotation,
)

__all__ = [
    "BODY_MASS_INDEX",
    "DENSITY_KG_M3",
    "METADATA_NAME",
    "RADIUS_FRACTIONS",
    "Humanoid",
    "build_model",
    "find_model",
    "load_model",
    "save_model",
]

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
#: Body mass index of the default figure (kg/m^2): the body's mass is this x height^2 unless
#: given. The collision capsules are thinner than the body (so that clean capture with hands
#: on hips reads as touching), so their volume at body density would under-weigh it; they
#: distribute the mass over the segments and the density is set to reach the total.
BODY_MASS_INDEX = 22.0
#: Body density (kg/m^3) for the masses; the human body is 985-1070 kg/m^3.
DENSITY_KG_M3 = 1000.0
#: Name of the MJCF ``<custom><text>`` element holding what :func:`load_model` needs.
METADATA_NAME = "hhtsim.humanoid"
HEAD_FRACTION = 0.115  # head (skull base to crown) per height, when the rig has no head-top site
TOE_EXTENSION = 0.35  # toe length per ankle-ball length, when the toe has no End Site
HEEL_BACK = 0.25      # heel behind the ankle per ankle-ball horizontal length
REST_TOUCH = 0.003    # geoms nearer than this fraction of the height count as touching at rest

_AXIS_VEC = {"X": (1.0, 0.0, 0.0), "Y": (0.0, 1.0, 0.0), "Z": (0.0, 0.0, 1.0)}
_NAME_OK = re.compile(r"[^A-Za-z0-9_.:\-]")


# --------------------------------------------------------------------------------------------
# names and numbers


def _fmt(v) -> str:
    return " ".join(repr(float(x)) if x != 0 else "0" for x in np.ravel(v))


def _body_names(sk: Skeleton) -> tuple[str, ...]:
    out: list[str] = []
    seen: set[str] = set()
    for name in sk.joint_names:
        base = _NAME_OK.sub("_", name) or "joint"
        cand, k = base, 1
        while cand in seen:
            k += 1
            cand = f"{base}_{k}"
        seen.add(cand)
        out.append(cand)
    return tuple(out)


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


# --------------------------------------------------------------------------------------------
# XML


def _xml(sk: Skeleton, bodies, plan: JointPlan, geoms: list[_Geom], excludes, meta: dict,
         name: str, density: float) -> str:
    unit = sk.length_unit_m
    A = world_rotation(sk)
    qA = _quat_wxyz(A)
    root = ET.Element("mujoco", model=name)
    ET.SubElement(root, "compiler", angle="radian", boundmass="1e-5", boundinertia="1e-9",
                  autolimits="true")
    ET.SubElement(root, "option", timestep="0.005", gravity="0 0 -9.81")
    ET.SubElement(root, "size", memory="8M")
    custom = ET.SubElement(root, "custom")
    ET.SubElement(custom, "text", name=METADATA_NAME, data=json.dumps(meta, separators=(",", ":")))
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", density=repr(float(density)), contype="1", conaffinity="1",
                  condim="3", friction="0.8 0.005 0.0001", rgba="0.75 0.72 0.68 1")
    ET.SubElement(default, "joint", damping="0", armature="0", limited="false")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", width="256",
                  height="256", rgb1="0.32 0.34 0.38", rgb2="0.42 0.44 0.48")
    ET.SubElement(asset, "material", name="grid", texture="grid", texrepeat="8 8", reflectance="0")
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="sun", pos="0 0 6", dir="0 0 -1", directional="true")
    ET.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05", material="grid",
                  rgba="1 1 1 1")
    by_body: dict[int, list[_Geom]] = {}
    for g in geoms:
        by_body.setdefault(g.body, []).append(g)
    elems: dict[int, ET.Element] = {}
    world_set = set(plan.world)
    for j in range(sk.n_joints):
        par = int(sk.parents[j])
        if j in world_set:
            parent_el = world
            pos = A @ (sk.offsets[j] * unit)  # free bodies: only qpos0; qpos places them
            attrs = {"name": bodies[j], "pos": _fmt(pos), "quat": _fmt(qA)}
            if j in plan.mocap:
                attrs["mocap"] = "true"
        else:
            parent_el = elems[par]
            attrs = {"name": bodies[j], "pos": _fmt(sk.offsets[j] * unit)}
        el = ET.SubElement(parent_el, "body", **attrs)
        elems[j] = el
        if j in plan.free:
            ET.SubElement(el, "freejoint", name=f"{bodies[j]}:free")
        elif j not in plan.mocap:
            slides, hinges = joint_names_for(sk, bodies, j)
            if j in plan.slides:
                for nm, c in zip(slides, POSITION_CHANNELS):
                    ET.SubElement(el, "joint", name=nm, type="slide", axis=_fmt(_AXIS_VEC[c[0]]))
            if j in plan.hinges:
                rot = [c for c in sk.channels[j] if c in ROTATION_CHANNELS]
                for nm, c in zip(hinges, rot):
                    ET.SubElement(el, "joint", name=nm, type="hinge", axis=_fmt(_AXIS_VEC[c[0]]))
        for g in by_body.get(j, []):
            attrs = {"name": g.name, "type": g.kind, "size": repr(float(g.radius))}
            if g.kind == "capsule":
                attrs["fromto"] = _fmt(np.concatenate([g.p0, g.p1]))
            else:
                attrs["pos"] = _fmt(g.p0)
            if g.part.endswith("_foot"):
                attrs["rgba"] = "0.55 0.6 0.7 1"
            ET.SubElement(el, "geom", **attrs)
        for e in np.flatnonzero(sk.end_site_parents == j):
            ET.SubElement(el, "site", name=f"{bodies[j]}:{_NAME_OK.sub('_', sk.end_site_names[e])}",
                          pos=_fmt(sk.end_site_offsets[e] * unit), size="0.005")
    if excludes:
        contact = ET.SubElement(root, "contact")
        for a, b in excludes:
            ET.SubElement(contact, "exclude", body1=a, body2=b)
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _skeleton_meta(sk: Skeleton) -> dict:
    return {
        "joint_names": list(sk.joint_names),
        "parents": [int(p) for p in sk.parents],
        "offsets": [[float(x) for x in row] for row in sk.offsets],
        "channels": [list(c) for c in sk.channels],
        "end_site_parents": [int(p) for p in sk.end_site_parents],
        "end_site_offsets": [[float(x) for x in row] for row in sk.end_site_offsets],
        "position_replaces_offset": [bool(b) for b in sk.position_replaces_offset],
        "length_unit_m": float(sk.length_unit_m),
        "up_axis": sk.up_axis,
    }


def _skeleton_from_meta(d: Mapping) -> Skeleton:
    return Skeleton(
        joint_names=tuple(d["joint_names"]), parents=np.array(d["parents"], dtype=np.int64),
        offsets=np.array(d["offsets"], dtype=float).reshape(-1, 3),
        channels=tuple(tuple(c) for c in d["channels"]),
        end_site_parents=np.array(d["end_site_parents"], dtype=np.int64),
        end_site_offsets=np.array(d["end_site_offsets"], dtype=float).reshape(-1, 3),
        position_replaces_offset=np.array(d["position_replaces_offset"], dtype=bool),
        length_unit_m=float(d["length_unit_m"]), up_axis=d["up_axis"],
    )


# --------------------------------------------------------------------------------------------
# rest-pose contacts


def _collapsed_tree_distance(sk: Skeleton, has_geom: np.ndarray) -> np.ndarray:
    """(J, J) number of geom-carrying links between bodies (geomless helpers do not count)."""
    J = sk.n_joints
    parent = [int(p) for p in sk.parents]

    def chain(j):
        out = []
        while j >= 0:
            out.append(j)
            j = parent[j]
        return out

    chains = [chain(j) for j in range(J)]
    D = np.full((J, J), 99, dtype=int)
    for a in range(J):
        ca = chains[a]
        pos_a = {x: i for i, x in enumerate(ca)}
        for b in range(a, J):
            cb = chains[b]
            common = next((x for x in cb if x in pos_a), None)
            if common is None:
                continue
            path = ca[: pos_a[common] + 1] + cb[: cb.index(common)]
            inner = [x for x in path if x not in (a, b)]
            D[a, b] = D[b, a] = 1 + sum(bool(has_geom[x]) for x in inner)
    np.fill_diagonal(D, 0)
    return D


def _anatomical_excludes(sk: Skeleton, an, geoms: list[_Geom], D: np.ndarray) -> set:
    """Body pairs whose contact is anatomy, not penetration: (a, b) with a < b.

    Trunk with trunk (spine, pelvis, neck, shoulder girdle: its capsules overlap by design);
    a limb root or the head with a trunk body at most two links away (upper arm - chest at the
    shoulder, thigh - abdomen at the hip, head - chest at the neck); the shin with the toe of
    its own leg (they meet over the ankle when the foot flexes). Everything else, thigh -
    thigh, arm - torso, hand - head, is checked unless it touches in the rest pose.
    """
    segs: dict[int, set] = {}
    for g in geoms:
        segs.setdefault(g.body, set()).add(g.segment or "foot")
    trunk = {j for j, s in segs.items() if s <= TRUNK_SEGMENTS}
    roots = {j for j, s in segs.items() if s & ROOT_SEGMENTS}
    out = set()
    for a in segs:
        for b in segs:
            if a >= b:
                continue
            if (a in trunk and b in trunk) or (D[a, b] <= 2 and (
                    (a in trunk and b in roots) or (b in trunk and a in roots))):
                out.add((a, b))
    for leg in an.legs.values():
        if leg.toe is not None and leg.knee in segs and leg.toe in segs:
            out.add((min(leg.knee, leg.toe), max(leg.knee, leg.toe)))
    return out


def _rest_contacts(xml: str, sk: Skeleton, bodies, plan: JointPlan, reference: Motion | None,
                   upright: bool, H: float):
    """Body pairs whose geoms touch in the rest pose, and which pose that was."""
    import mujoco

    from .replay import qpos_from_motion

    model = mujoco.MjModel.from_xml_string(xml)
    model.geom_margin[:] = REST_TOUCH * H
    data = mujoco.MjData(model)
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")

    def pairs_at(qpos, mpos, mquat):
        data.qpos[:] = qpos
        if model.nmocap:
            data.mocap_pos[:] = mpos
            data.mocap_quat[:] = mquat
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        out = {}
        for i in range(data.ncon):
            g1, g2 = data.contact.geom[i]
            if floor in (g1, g2):
                continue
            b1, b2 = sorted((int(model.geom_bodyid[g1]), int(model.geom_bodyid[g2])))
            out[(b1, b2)] = min(out.get((b1, b2), 0.0), float(data.contact.dist[i]))
        return out

    zero = Motion(sk, np.zeros((1, sk.n_channels)), 30.0)
    if not upright and reference is not None and reference.n_frames:
        # the reference frame with the least interpenetration stands in for a rest pose
        idx = np.unique(np.linspace(0, reference.n_frames - 1, min(reference.n_frames, 64)).astype(int))
        sample = reference.with_values(reference.values[idx])
        q, mp, mq = qpos_from_motion(sample, model, bodies, plan)
        best = None
        for k in range(len(idx)):
            pr = pairs_at(q[k], mp[k], mq[k])
            score = (sum(-min(v, 0.0) for v in pr.values()), len(pr))
            if best is None or score < best[0]:
                best = (score, k, pr)
        rest_pose = {"pose": "reference frame", "frame": int(idx[best[1]])}
        pairs = best[2]
    else:
        q, mp, mq = qpos_from_motion(zero, model, bodies, plan)
        pairs = pairs_at(q[0], mp[0], mq[0])
        rest_pose = {"pose": "zero pose (BVH OFFSETs)"}
    body_of = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n): j for j, n in enumerate(bodies)}
    return [(body_of[a], body_of[b]) for a, b in pairs if a in body_of and b in body_of], rest_pose


# --------------------------------------------------------------------------------------------
# public


def _short_source(motion: Motion) -> str:
    """"folder/file.bvh" of a motion's source (no machine-specific path in a model)."""
    src = motion.meta.get("source")
    if not src:
        return "motion"
    p = Path(str(src))
    return f"{p.parent.name}/{p.name}" if p.parent.name else p.name


def build_model(
    skeleton: Skeleton,
    *,
    reference: Motion | None = None,
    fit_feet: bool = True,
    density_kg_m3: float = DENSITY_KG_M3,
    mass_kg: float | None = None,
    name: str = "hhtsim_humanoid",
) -> Humanoid:
    """Build the MuJoCo humanoid of a BVH skeleton.

    Parameters
    ----------
    skeleton : Skeleton
        Any BVH rig: 3- or 6-channel joints, any rotation orders, Y or Z up, any unit.
    reference : Motion, optional
        An unedited clip on this skeleton. The body is fitted to it, never the reverse: the
        figure's height (median crown-to-sole extent), the feet's down direction and the sole
        heights (where its planted feet are), and, when the zero pose is not a standing pose
        (Bandai's bones point along X), the rest pose for the touching-pair excludes. Without
        it the zero pose and the rig's proportions are used.
    fit_feet : bool
        Fit the soles to the reference's planted feet (a rig's calibration from one clip of
        it: ``hhtsim model build``, the shipped models). False keeps the feet the rig gives
        (spheres on the foot's bones, the heel at the level of the toes): the body to judge a
        clip on that has no model of its own, so that the clip's own floor offset shows
        instead of being absorbed by its feet.
    density_kg_m3 : float
        The geoms' density when ``mass_kg`` is 0 (volume x density); otherwise the density is
        set so that the masses sum to ``mass_kg``.
    mass_kg : float, optional
        The body's mass; default :data:`BODY_MASS_INDEX` x height^2. The geoms' volumes
        distribute it (one density for all), 0 keeps volume x ``density_kg_m3``.
    name : str
        The MJCF model name.

    Returns
    -------
    Humanoid
    """
    if not isinstance(skeleton, Skeleton):
        raise ParameterError(f"build_model needs a Skeleton, got {type(skeleton).__name__}")
    if reference is not None:
        if not isinstance(reference, Motion):
            raise ParameterError(f"reference must be a Motion, got {type(reference).__name__}")
        if not reference.skeleton.same_layout(skeleton):
            raise ParameterError("reference must be a motion on the same skeleton")
        reference = reference.replace(skeleton=skeleton)
    if not (np.isfinite(density_kg_m3) and density_kg_m3 > 0):
        raise ParameterError(f"density_kg_m3={density_kg_m3} must be > 0")
    if mass_kg is not None and not (np.isfinite(mass_kg) and 0 <= mass_kg <= 500):
        raise ParameterError(f"mass_kg={mass_kg} must be between 0 and 500 (0: volume x density)")
    sk = skeleton
    an = anatomy(sk)
    bodies = _body_names(sk)
    plan = joint_plan(sk)
    upright = _zero_pose_upright(sk, an)
    H0 = _estimate_height(sk, an, reference)
    feet = _foot_frames(reference, sk, an, H0, fit=fit_feet)
    H = H0
    if an.head is not None and reference is not None and not _has_crown(sk, an, H0):
        # the clip's extent lacks the crown when the rig marks nothing above the skull joint
        H = H0 + 0.85 * _head_length(sk, an, H0)[1]
    geoms = _geometry(sk, an, bodies, H, feet)
    foot_geoms = {side: tuple(g.name for g in geoms if g.part == f"{side}_foot") for side in an.legs}
    geom_parts = {"floor": "floor", **{g.name: g.part for g in geoms}}

    meta = {
        "format": "hhtsim.humanoid", "version": 1, "skeleton": _skeleton_meta(sk),
        "joint_bodies": list(bodies), "foot_geoms": foot_geoms, "geom_parts": geom_parts,
        "height_m": H,
    }
    draft = _xml(sk, bodies, plan, geoms, [], {**meta, "mass_kg": 0.0}, name, density_kg_m3)
    touching, rest_pose = _rest_contacts(draft, sk, bodies, plan, reference, upright, H)
    has_geom = np.zeros(sk.n_joints, dtype=bool)
    for g in geoms:
        has_geom[g.body] = True
    D = _collapsed_tree_distance(sk, has_geom)
    parent_child = {(min(j, int(p)), max(j, int(p))) for j, p in enumerate(sk.parents) if p >= 0}
    pairs = _anatomical_excludes(sk, an, geoms, D)
    pairs |= {tuple(sorted(p)) for p in touching}
    pairs -= parent_child  # MuJoCo filters those itself
    excludes = [(bodies[a], bodies[b]) for a, b in sorted(pairs)]
    build = {
        "reference": None if reference is None else _short_source(reference),
        "reference_frames": None if reference is None else int(reference.n_frames),
        "rest_pose": rest_pose, "zero_pose_upright": upright,
        "feet_fitted": {s: bool(f["fitted"]) for s, f in feet.items()},
        "foot_planted_frames": {s: dict(f["planted_frames"]) for s, f in feet.items()},
        "density_kg_m3": float(density_kg_m3), "n_excludes": len(excludes),
        "n_rest_touching": len(touching),
    }
    meta["build"] = build
    xml = _xml(sk, bodies, plan, geoms, excludes, {**meta, "mass_kg": 0.0}, name, density_kg_m3)
    volume_mass = float(_compiled(xml).body_mass.sum())
    target = BODY_MASS_INDEX * H * H if mass_kg is None else float(mass_kg)
    density = density_kg_m3 * target / volume_mass if target > 0 and volume_mass > 0 else density_kg_m3
    build["density_kg_m3"] = float(density)
    xml = _xml(sk, bodies, plan, geoms, excludes, {**meta, "mass_kg": 0.0}, name, density)
    mass = float(_compiled(xml).body_mass.sum())
    meta["mass_kg"] = mass
    if fit_feet and reference is not None and any(f["fitted"] for f in feet.values()):
        # the fitted soles, read as the check reads a clip (the median lower sole over the
        # planted frames), stand a few mm off 0 on their own reference (the lower of several
        # noisy sphere bottoms is biased low): that reading is this body's floor, so that its
        # reference clip measures 0 and every other clip its offset from it
        draft = Humanoid(xml=xml, skeleton=sk, joint_bodies=bodies, foot_geoms=foot_geoms,
                         geom_parts=geom_parts, height_m=float(H), mass_kg=mass, build=build)
        build["sole_offset_m"] = _reference_floor_offset(draft, reference)
        meta["build"] = build
    xml = _xml(sk, bodies, plan, geoms, excludes, meta, name, density)
    return Humanoid(xml=xml, skeleton=sk, joint_bodies=bodies, foot_geoms=foot_geoms,
                    geom_parts=geom_parts, height_m=float(H), mass_kg=mass, build=build)


def _reference_floor_offset(body: Humanoid, reference: Motion) -> float:
    """The floor offset (metres) the check measures for ``reference`` on ``body``."""
    from .contacts import foot_spheres
    from .footwork import PLANT_SPEED_M_S, floor_offset, lower_soles
    from .replay import replay

    rep = replay(reference, body, collisions=False, progress=False)
    soles, points, _ = lower_soles(foot_spheres(body, rep.geom_xpos, rep.geom_xmat))
    if soles.shape[1] == 0:
        return 0.0
    offset, _ = floor_offset(soles, points, reference.fps,
                             plant_speed_m_s=PLANT_SPEED_M_S * body.height_m / 1.70)
    return float(offset) if np.isfinite(offset) else 0.0


def humanoid_from_xml(xml: str, source: str = "<xml>") -> Humanoid:
    """The Humanoid of an MJCF text that :func:`build_model` wrote."""
    model = _compiled(xml)
    try:
        import mujoco

        tid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TEXT, METADATA_NAME)
        if tid < 0:
            raise KeyError
        adr, size = int(model.text_adr[tid]), int(model.text_size[tid])
        meta = json.loads(bytes(model.text_data[adr: adr + size]).rstrip(b"\x00").decode())
        sk = _skeleton_from_meta(meta["skeleton"])
        return Humanoid(xml=xml, skeleton=sk, joint_bodies=tuple(meta["joint_bodies"]),
                        foot_geoms=meta["foot_geoms"], geom_parts=meta["geom_parts"],
                        height_m=float(meta["height_m"]), mass_kg=float(meta["mass_kg"]),
                        build=meta.get("build", {}))
    except (KeyError, ValueError, TypeError) as exc:
        raise ParameterError(
            f"{source}: not an hhtsim humanoid (no valid <custom><text name={METADATA_NAME!r}>: "
            f"{type(exc).__name__}); make one with `hhtsim model build FILE.bvh -o MODEL.xml`"
        ) from None


def load_model(path) -> Humanoid:
    """Read a model written by :func:`save_model` / ``hhtsim model build`` (e.g. ``models/*.xml``)."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise ParameterError(f"{p}: cannot read the model ({exc.strerror or exc})") from None
    return humanoid_from_xml(text, str(p))


def save_model(humanoid: Humanoid, path) -> Path:
    """Write the humanoid's MJCF atomically."""
    from ..io.atomic import atomic_write_text

    return atomic_write_text(path, humanoid.xml)


#: The models hhtsim ships (``models/`` beside the package in a source checkout).
MODELS_DIR = Path(__file__).resolve().parents[2] / "models"


def _same_skeleton(a: Skeleton, b: Skeleton) -> bool:
    return (a.same_layout(b) and a.up_axis == b.up_axis
            and np.array_equal(a.position_replaces_offset, b.position_replaces_offset)
            and not _offset_mismatch(a, b).size)


def find_model(skeleton: Skeleton, folder=None) -> Path | None:
    """The first ``*.xml`` in ``folder`` (default :data:`MODELS_DIR`) built for this skeleton."""
    folder = Path(folder) if folder is not None else MODELS_DIR
    if not folder.is_dir():
        return None
    for path in sorted(folder.glob("*.xml")):
        try:
            root = ET.parse(path).getroot()
            el = root.find(f"./custom/text[@name='{METADATA_NAME}']")
            if el is None:
                continue
            sk = _skeleton_from_meta(json.loads(el.get("data"))["skeleton"])
        except (ET.ParseError, ValueError, KeyError, TypeError, ParameterError):
            continue
        if _same_skeleton(sk, skeleton):
            return path
    return None
