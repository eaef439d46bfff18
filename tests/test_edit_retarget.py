"""Retargeting: roles from joint groups, joint maps, rest poses, identity, round trips."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from conftest import real_bvh

import hhtsim
from hhtsim.edit.retarget import (
    CORE_ROLES,
    END_EFFECTOR_WARN_DEG,
    RestPose,
    bone_agreement,
    end_effector_agreement,
    joint_map,
    leg_length_m,
    missing_core_roles,
    rest_pose,
    retarget,
    skeleton_roles,
    twist_joints,
)
from hhtsim.errors import ParameterError
from hhtsim.motion.kinematics import global_transforms, local_rotations
from hhtsim.motion.ops import drop_rest_frame, trim
from hhtsim.motion.rotations import euler_to_quat, geodesic_deg
from hhtsim.motion.skeleton import Skeleton

FK = hhtsim.forward_kinematics


@cache
def _raw(rel: str):
    return hhtsim.read_bvh(real_bvh(rel))


def _clip(rel: str, seconds: float = 12.0):
    return trim(drop_rest_frame(_raw(rel)), 0.0, seconds)


EXPECTED_ROLES = {
    "perfume/aachan.bvh": {"pelvis": "Hips", "spine_base": "Chest", "chest": "Chest4", "neck": "Neck",
                           "head": "Head", "left_upperarm": "LeftShoulder", "left_hand": "LeftWrist",
                           "right_thigh": "RightHip", "right_foot": "RightAnkle", "left_toe": "LeftToe"},
    "cmu/60_01_scaled.bvh": {"pelvis": "hip", "spine_base": "abdomen", "chest": "chest", "head": "head",
                             "left_collar": "lCollar", "left_upperarm": "lShldr", "left_forearm": "lForeArm",
                             "right_thigh": "rThigh", "right_shin": "rShin", "right_foot": "rFoot"},
    "bandai/dataset-1_dance-short_normal_001.bvh": {"pelvis": "Hips", "chest": "Chest", "left_collar": "Shoulder_L",
                                                    "left_upperarm": "UpperArm_L", "left_foot": "Foot_L",
                                                    "left_toe": "Toes_L"},
    "cmu/005_02.bvh": {"pelvis": "CC_Base_Hip", "spine_base": "CC_Base_Waist", "chest": "CC_Base_Spine02",
                       "neck": "CC_Base_NeckTwist01", "head": "CC_Base_Head", "left_forearm": "CC_Base_L_Forearm",
                       "left_hand": "CC_Base_L_Hand", "left_thigh": "CC_Base_L_Thigh",
                       "left_toe": "CC_Base_L_ToeBase"},
    "cmu/131_01.bvh": {"pelvis": "Hips", "spine_base": "lowerback", "chest": "Chest2", "neck": "lowerneck",
                       "left_thigh": "LeftHip", "left_foot": "LeftAnkle", "left_hand": "LeftWrist"},
}


@pytest.mark.parametrize("rel", sorted(EXPECTED_ROLES))
def test_roles_of_every_naming_preset(rel):
    sk = _raw(rel).skeleton
    roles = skeleton_roles(sk)
    for role, name in EXPECTED_ROLES[rel].items():
        assert roles[role] == name, (role, roles.get(role))
    assert set(CORE_ROLES) <= set(roles)


def test_roles_of_the_generic_demo_skeleton():
    roles = skeleton_roles(hhtsim.demo_skeleton())
    assert roles["left_collar"] == "LeftShoulder" and roles["left_upperarm"] == "LeftArm"
    assert roles["left_thigh"] == "LeftUpLeg" and roles["left_shin"] == "LeftLeg" and roles["left_foot"] == "LeftFoot"
    assert roles["pelvis"] == "Hips" and roles["chest"] == "Chest" and roles["spine_base"] == "Spine"


def _anonymous(motion):
    sk = motion.skeleton
    names = tuple(f"j{i}" for i in range(sk.n_joints))
    anon = Skeleton(names, sk.parents, sk.offsets, sk.channels, sk.end_site_parents, sk.end_site_offsets,
                    sk.position_replaces_offset, sk.length_unit_m, sk.up_axis)
    return motion.replace(skeleton=anon)


def test_skeleton_without_readable_names_has_no_map_until_given_one():
    demo = hhtsim.demo_motion(2.0, fps=30)
    anon = _anonymous(demo)
    auto = joint_map(anon.skeleton, demo.skeleton)
    assert set(missing_core_roles(anon.skeleton, demo.skeleton, auto)) == set(CORE_ROLES)
    user = {f"j{i}": n for i, n in enumerate(demo.skeleton.joint_names)}
    full = joint_map(anon.skeleton, demo.skeleton, user)
    assert missing_core_roles(anon.skeleton, demo.skeleton, full) == []
    out = retarget(anon, demo.skeleton, full, source_rest=RestPose.zero(anon.skeleton),
                   target_rest=RestPose.zero(demo.skeleton))
    assert np.abs(FK(out) - FK(demo)).max() < 1e-9
    with pytest.raises(ParameterError, match="no joint named 'nope'"):
        joint_map(anon.skeleton, demo.skeleton, {"nope": "Hips"})


def test_user_map_replaces_the_automatic_pair():
    sk_p, sk_s = _raw("perfume/aachan.bvh").skeleton, _raw("cmu/60_01_scaled.bvh").skeleton
    auto = joint_map(sk_p, sk_s)
    assert auto["Chest4"] == "chest" and auto["LeftHip"] == "lThigh"
    mine = joint_map(sk_p, sk_s, {"Chest3": "chest"})
    assert mine["Chest3"] == "chest" and "Chest4" not in mine
    only = joint_map(sk_p, sk_s, {"Hips": "hip"}, auto=False)
    assert only == {"Hips": "hip"}


@pytest.mark.parametrize("rel", ["perfume/aachan.bvh", "cmu/60_01_scaled.bvh",
                                 "bandai/dataset-1_dance-short_normal_001.bvh", "cmu/007_01.bvh"])
def test_retarget_to_the_same_skeleton_is_the_identity(rel):
    raw = _raw(rel)
    m = trim(raw, 0.0, 10.0)
    out = retarget(m, m.skeleton, source_rest=rest_pose(raw))
    assert out.skeleton == m.skeleton
    assert np.abs(FK(out, end_sites=True) - FK(m, end_sites=True)).max() < 1e-9
    assert out.meta["retarget"]["scale"] == 1.0


def test_perfume_to_salsa_and_back_keeps_bone_directions():
    raw_p, raw_s = _raw("perfume/aachan.bvh"), _raw("cmu/60_01_scaled.bvh")
    rest_p, rest_s = rest_pose(raw_p), rest_pose(raw_s)
    assert rest_p.label == rest_s.label == "first frame"  # both start with a T-pose
    p = _clip("perfume/aachan.bvh", 30.0)
    there = joint_map(p.skeleton, raw_s.skeleton)
    back = joint_map(raw_s.skeleton, p.skeleton)
    # the plain transfer (keep_plants pins the feet with a leg IK, which turns the legs)
    s = retarget(p, raw_s.skeleton, there, source_rest=rest_p, target_rest=rest_s, keep_plants=False)
    assert s.skeleton == raw_s.skeleton and s.n_frames == p.n_frames and s.fps == p.fps
    forward = bone_agreement(p, s, there)
    p2 = retarget(s, p.skeleton, back, source_rest=rest_s, target_rest=rest_p)
    both = {a: a for a, b in there.items() if back.get(b) == a}
    round_trip = bone_agreement(p, p2, both)
    print(f"\nPerfume -> salsa: {forward}\nand back: {round_trip}")
    assert forward["median_cos"] >= 0.99 and round_trip["median_cos"] >= 0.99
    assert 0 <= round_trip["worst_frame"] < p.n_frames and round_trip["worst_frame_mean_cos"] > 0.95
    assert forward["n_bones"] >= 16
    # limbs are exact: every arm and leg bone points as in the source in every frame
    limbs = {a: b for a, b in there.items() if any(k in a for k in ("Shoulder", "Elbow", "Wrist", "Hip", "Knee", "Ankle"))
             and a != "Hips"}
    assert bone_agreement(p, s, limbs)["min_cos"] > 1 - 1e-9


def test_unmapped_target_joints_keep_their_rest_rotation():
    raw_s = _raw("cmu/60_01_scaled.bvh")
    rest_s = rest_pose(raw_s)
    p = _clip("perfume/aachan.bvh", 4.0)
    jm = joint_map(p.skeleton, raw_s.skeleton)
    s = retarget(p, raw_s.skeleton, jm, source_rest=rest_pose(_raw("perfume/aachan.bvh")), target_rest=rest_s)
    sk = raw_s.skeleton
    unmapped = [j for j in range(sk.n_joints) if sk.joint_names[j] not in set(jm.values()) and sk.has_rotation[j]]
    assert {"lIndex1", "rEye" if "rEye" in sk.joint_names else "rightEye", "lButtock"} <= {sk.joint_names[j] for j in unmapped}
    for j in unmapped:
        cols = sk.rotation_columns[j]
        q = euler_to_quat(s.values[:, cols], sk.rotation_orders[j])
        q0 = euler_to_quat(rest_s.values[cols], sk.rotation_orders[j])
        assert geodesic_deg(q, q0[None]).max() < 1e-4, sk.joint_names[j]


def test_root_path_is_scaled_by_leg_length_and_feet_meet_the_floor_as_in_the_source():
    raw_p, raw_b = _raw("perfume/aachan.bvh"), _raw("bandai/dataset-1_dance-short_normal_001.bvh")
    p = _clip("perfume/aachan.bvh", 20.0)
    rb = rest_pose(raw_b)
    assert rb.label == "zero pose"  # Bandai: bones along local X, no T-pose frame
    b = retarget(p, raw_b.skeleton, source_rest=rest_pose(raw_p), target_rest=rb, keep_plants=False)
    k = leg_length_m(raw_b.skeleton) / leg_length_m(p.skeleton)
    assert b.meta["retarget"]["scale"] == pytest.approx(k)
    ps, pt = FK(p), FK(b)
    hip_s, hip_t = p.skeleton.index("Hips"), raw_b.skeleton.index("Hips")
    horizontal = pt[:, hip_t, :2] - pt[0, hip_t, :2]
    assert np.abs(horizontal - k * (ps[:, hip_s, :2] - ps[0, hip_s, :2])).max() < 1e-6
    low_s = np.median(FK(p, end_sites=True)[:, :, 2].min(axis=1))
    low_t = np.median(FK(b, end_sites=True)[:, 1:, 2].min(axis=1))  # without the placeholder root
    assert low_t == pytest.approx(k * low_s, abs=1e-6)
    assert bone_agreement(p, b, joint_map(p.skeleton, raw_b.skeleton))["median_cos"] > 0.99


def test_bad_arguments():
    m = hhtsim.demo_motion(1.0, fps=30)
    with pytest.raises(ParameterError, match="needs a Motion"):
        retarget(m.values, m.skeleton)
    with pytest.raises(ParameterError, match="pairs no joints"):
        retarget(m, m.skeleton, {})
    with pytest.raises(ParameterError, match="rest pose 'tpose'"):
        rest_pose(m, "tpose")
    with pytest.raises(ParameterError, match="frames"):
        bone_agreement(m, m.with_values(m.values[:5]), {"Hips": "Hips"})


# ------------------------------------------------- childless joints, twist bones, end effectors

def _angle_deg(a, b):
    cos = np.sum(a * b, axis=-1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def _rotation_deg(R):
    return np.degrees(np.arccos(np.clip((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)))


def _demo_variant(*, face_end_site=False, forearm_twist=False):
    """The demo skeleton with its head End Site in front of the face (not on top of the head)
    and/or a twist bone on the left forearm (a sibling of the hand at the elbow, as iClone's)."""
    sk = hhtsim.demo_skeleton()
    names, parents, offsets = list(sk.joint_names), list(sk.parents), list(sk.offsets)
    channels = list(sk.channels)
    ends_p, ends_o = list(sk.end_site_parents), [np.array(o) for o in sk.end_site_offsets]
    if face_end_site:
        ends_o[ends_p.index(names.index("Head"))] = np.array([0.0, 4.0, 12.0])
    if forearm_twist:  # inserted after LeftForeArm: file order, parents first
        i = names.index("LeftForeArm") + 1
        names.insert(i, "LeftForeArmTwist")
        parents = [p + (p >= i) for p in parents]
        parents.insert(i, i - 1)
        offsets.insert(i, np.zeros(3))
        channels.insert(i, channels[i - 1])
        ends_p = [p + (p >= i) for p in ends_p] + [i]
        ends_o.append(np.array([12.0, 0.0, 0.0]))  # half-way down the forearm, along it
    return Skeleton(tuple(names), np.array(parents), np.array(offsets), tuple(channels), np.array(ends_p),
                    np.array(ends_o), None, sk.length_unit_m, sk.up_axis)


def _tpose(sk):
    """The demo rig's zero pose is a T-pose: a captured-like rest (the head looks ahead)."""
    return RestPose(sk, RestPose.zero(sk).values, "first frame", captured=True)


def test_a_head_without_mapped_child_keeps_its_relation_to_the_neck_on_a_synthetic_rig():
    # The target's only difference: its head End Site is a face point in front of the head.
    # Aiming it at the source's head-top End Site (what retarget did with a zero-pose rest)
    # tilted the head back by some 70 degrees.
    src = hhtsim.demo_motion(4.0, fps=30)
    tgt_sk = _demo_variant(face_end_site=True)
    out = retarget(src, tgt_sk, source_rest=_tpose(src.skeleton), target_rest=RestPose.zero(tgt_sk))
    h = src.skeleton.index("Head")
    La, Lb = local_rotations(src)[:, h], local_rotations(out)[:, tgt_sk.index("Head")]
    assert _rotation_deg(np.swapaxes(La, -1, -2) @ Lb).max() < 1e-4  # arccos rounding near 0
    ends = out.meta["retarget"]["end_effectors"]
    assert ends["head_facing"]["how"] == "rest forward / face points"
    # the face point (off the chest's up in the target rest) against the chest's forward of
    # the source's T-pose carried by the head: the same head turn, measured two ways
    assert ends["head_facing"]["max_deg"] < 10.0
    assert out.meta["retarget"]["warnings"] == []


def test_twist_bone_takes_half_of_the_hand_twist_and_the_hand_keeps_its_world_rotation():
    src = hhtsim.demo_motion(4.0, fps=30, noise_deg=0.0)  # the hand turns about X only
    sk = src.skeleton
    t = np.arange(src.n_frames) / src.fps
    twist = 50.0 * np.sin(2.0 * np.pi * 0.5 * t)  # pronation: about the left forearm's X axis
    values = np.array(src.values, copy=True)
    cols = sk.rotation_columns[sk.index("LeftHand")]
    values[:, cols[list(sk.rotation_orders[sk.index("LeftHand")]).index("X")]] = twist
    src = src.with_values(values)
    tgt_sk = _demo_variant(forearm_twist=True)
    assert twist_joints(tgt_sk, sk.joint_names) == {"LeftForeArmTwist": {"bone": "LeftForeArm->LeftHand", "share": 0.5}}
    out = retarget(src, tgt_sk, source_rest=RestPose.zero(sk), target_rest=RestPose.zero(tgt_sk))
    assert out.meta["retarget"]["twist_joints"] == {"LeftForeArmTwist": 0.5}
    k = tgt_sk.index("LeftForeArmTwist")
    Lk = local_rotations(out)[:, k]
    angle = np.degrees(np.arctan2(Lk[:, 2, 1], Lk[:, 1, 1]))  # a turn about the bone's X axis
    assert np.abs(angle - 0.5 * twist).max() < 1e-6
    Ra, Rb = global_transforms(src)[0], global_transforms(out)[0]
    for name in sk.joint_names:  # split, not added: every mapped joint turns as in the source
        rel = np.swapaxes(Ra[:, sk.index(name)], -1, -2) @ Rb[:, tgt_sk.index(name)]
        assert _rotation_deg(rel).max() < 1e-4, name


def test_end_effector_agreement_sees_a_turned_head_and_warns():
    src = hhtsim.demo_motion(2.0, fps=30)
    sk = src.skeleton
    values = np.array(src.values, copy=True)
    head = sk.rotation_columns[sk.index("Head")]
    values[:, head[list(sk.rotation_orders[sk.index("Head")]).index("Y")]] += 45.0  # looks aside
    turned = src.with_values(values)
    ident = {n: n for n in sk.joint_names}
    rest = _tpose(sk)
    same = end_effector_agreement(src, src, ident, rest, rest)
    assert same["warnings"] == [] and same["head_facing"]["max_deg"] < 1e-6
    assert {"left_palm", "right_palm", "left_sole", "right_sole"} <= set(same)
    off = end_effector_agreement(src, turned, ident, rest, rest)
    assert off["head_facing"]["median_deg"] == pytest.approx(45.0, abs=1.0)
    assert off["left_palm"]["max_deg"] < 1e-6
    assert len(off["warnings"]) == 1 and "head facing" in off["warnings"][0]
    assert END_EFFECTOR_WARN_DEG == 20.0
    with pytest.raises(ParameterError, match="frames"):
        end_effector_agreement(src, src.with_values(src.values[:5]), ident)


def _face_and_chest(m, rest=None):
    """(T, 3) face direction and (T, 3) chest up, (T, 3) chest forward (shoulder line x chest ->
    neck) in the file's frame. The face runs from the head to the mean of the eyes where the rig
    has them, else it is the captured rest's chest forward carried by the head (a T-pose looks
    ahead)."""
    sk = m.skeleton
    r = skeleton_roles(sk)
    R, P = global_transforms(m)

    def chest(P):
        up = P[..., sk.index(r.get("neck", r["head"])), :] - P[..., sk.index(r["chest"]), :]
        side = P[..., sk.index(r["left_upperarm"]), :] - P[..., sk.index(r["right_upperarm"]), :]
        return up, np.cross(side, up)

    up, fwd = chest(P)
    h = sk.index(r["head"])
    eyes = [j for j, n in enumerate(sk.joint_names) if "eye" in n.lower()]
    if eyes:
        face = P[:, eyes].mean(axis=1) - P[:, h]
    else:
        R0, P0 = global_transforms(rest.motion())
        face = np.einsum("tij,j->ti", R[:, h], R0[0, h].T @ chest(P0[0])[1])
    return face, up, fwd


def _face_vs_chest_deg(m, rest=None):
    """(T,) angle between the face and the chest's forward, degrees: what the user measured on
    iClone takes."""
    face, _, fwd = _face_and_chest(m, rest)
    return _angle_deg(face, fwd)


def _face_pitch_up_deg(m, rest=None):
    """(T,) elevation of the face above the chest's forward (degrees, in the chest frame)."""
    face, up, _ = _face_and_chest(m, rest)
    return 90.0 - _angle_deg(face, up)


@cache
def _perfume_on(rel: str, keep_plants: bool = False):
    """Perfume's first 20 s after the intro on another rig; by default the plain transfer
    (the plant-keeping leg IK turns the legs away from the source's directions)."""
    import warnings

    raw_p, raw_t = _raw("perfume/aachan.bvh"), _raw(rel)
    p = _clip("perfume/aachan.bvh", 20.0)
    with warnings.catch_warnings():  # the report's warnings list is checked instead
        warnings.simplefilter("ignore", UserWarning)
        out = retarget(p, raw_t.skeleton, source_rest=rest_pose(raw_p), target_rest=rest_pose(raw_t),
                       keep_plants=keep_plants)
    return p, out


#: Native takes of each target rig in ../shared/data.
_RIG_TAKES = {"iclone": ("cmu/005_02.bvh", "cmu/007_01.bvh"), "salsa": ("cmu/60_01_scaled.bvh", "cmu/61_01_scaled.bvh")}


@pytest.mark.parametrize("rel", [t for takes in _RIG_TAKES.values() for t in takes])
def test_perfume_on_another_rig_looks_ahead_as_its_native_takes_do(rel):
    """Issue 17: head facing within 20 degrees of the target rig's native takes (the face against
    the chest's forward, median over frames). Measured: iClone natives 31.1 (005_02) and 19.2
    (007_01), Perfume on them 46.7 and 41.9 (15.6 and 10.8 from the nearest take); salsa natives
    45.4 and 53.1, Perfume on them 64.8 and 67.3 (11.7, 14.2). Perfume's own face is 24 degrees
    off her chest's forward (15 up): against the same take alone 007_01 reads 22.7."""
    takes = next(t for t in _RIG_TAKES.values() if rel in t)
    native = []
    for take in takes:
        raw = _raw(take)
        rest = rest_pose(raw)
        native.append(float(np.median(_face_vs_chest_deg(drop_rest_frame(raw) if rest.captured else raw, rest))))
    p, out = _perfume_on(rel)
    got = float(np.median(_face_vs_chest_deg(out, rest_pose(_raw(rel)))))
    print(f"\n{rel}: face vs chest forward, median: natives {native}, Perfume retargeted {got:.1f}")
    # before: 84 degrees on iClone (the head aimed at Perfume's head-top End Site, the face
    # bones at their zero pose)
    assert min(abs(got - n) for n in native) < 20.0


@pytest.mark.parametrize("rel", _RIG_TAKES["iclone"])
def test_perfume_on_the_iclone_rig_reports_its_head_and_keeps_its_limbs(rel):
    p, out = _perfume_on(rel)
    raw_t = _raw(rel)
    rep = out.meta["retarget"]
    assert rep["end_effectors"]["head_facing"]["median_deg"] < END_EFFECTOR_WARN_DEG  # before: 152
    assert not any("head facing" in w for w in rep["warnings"])
    assert rep["end_effectors"]["left_sole"]["median_deg"] < 5.0
    # the arms and legs point as in the source in every frame (the twist bones move no joint)
    limbs = {a: b for a, b in joint_map(p.skeleton, raw_t.skeleton).items() if a != "Hips" and any(
        k in a for k in ("Shoulder", "Elbow", "Wrist", "Hip", "Knee", "Ankle"))}
    assert bone_agreement(p, out, limbs)["min_cos"] > 1 - 1e-9


def test_iclone_twist_bones_move_and_the_limbs_stay_exact():
    p, out = _perfume_on("cmu/005_02.bvh")
    sk = out.skeleton
    twists = out.meta["retarget"]["twist_joints"]
    for side in ("L", "R"):
        for part in ("Upperarm", "Forearm", "Thigh", "Calf"):
            assert f"CC_Base_{side}_{part}Twist01" in twists
    assert "CC_Base_NeckTwist02" in twists and "CC_Base_L_RibsTwist" not in twists  # off the bone
    L = local_rotations(out)
    for name in ("CC_Base_L_UpperarmTwist01", "CC_Base_R_ForearmTwist01", "CC_Base_L_ThighTwist01"):
        j = sk.index(name)
        moved = _rotation_deg(np.swapaxes(L[:1, j], -1, -2) @ L[:, j]).max()
        assert moved > 5.0, (name, moved)  # before: 0 (still)
    # the face bones hold the rig's constant rotation of the native take, not the zero pose's
    f = sk.index("CC_Base_FacialBone")
    assert np.allclose(out.values[:, sk.rotation_columns[f]], _raw("cmu/005_02.bvh").values[0, sk.rotation_columns[f]])


@pytest.mark.parametrize("rel", ["cmu/005_02.bvh", "cmu/007_01.bvh"])
def test_perfume_on_the_iclone_rig_carries_her_head_pitch(rel):
    """Perfume carries her face 15 degrees above her chest's forward (median, against her
    T-pose); on the iClone rig (no T-pose: its natural posture is the take's mean) the face
    rises that much above the native take's. Measured: 005_02 native 19.1, retargeted 41.0
    (+22); 007_01 native 18.0, retargeted 35.8 (+18), against +14.7 expected."""
    p, out = _perfume_on(rel)
    raw_p, raw_t = _raw("perfume/aachan.bvh"), _raw(rel)
    own = float(np.median(_face_pitch_up_deg(p, rest_pose(raw_p))))
    native = float(np.median(_face_pitch_up_deg(raw_t, rest_pose(raw_t))))
    got = float(np.median(_face_pitch_up_deg(out, rest_pose(raw_t))))
    print(f"\n{rel}: face above chest forward: Perfume {own:.1f}, native {native:.1f}, retargeted {got:.1f}")
    assert abs(got - (native + own)) < 10.0


def test_perfume_on_salsa_head_facing_agrees_with_the_source():
    p, out = _perfume_on("cmu/60_01_scaled.bvh")
    rep = out.meta["retarget"]
    assert rep["end_effectors"]["head_facing"]["how"] == "rest forward / face points"
    # before: 12 degrees in every frame (the head kept its relation to the re-aimed neck)
    assert rep["end_effectors"]["head_facing"]["median_deg"] < 8.0
    assert rep["twist_joints"] == {}
    assert rep["warnings"] == []


@pytest.mark.parametrize("src, tgt", [("cmu/60_01_scaled.bvh", "bandai/dataset-1_walk_normal_001.bvh"),
                                      ("perfume/aachan.bvh", "bandai/dataset-1_walk_normal_001.bvh")])
def test_feet_without_mapped_toes_point_where_the_source_feet_point(src, tgt):
    """The salsa rig has no toe joint: its foot took the Bandai take's mean relation to the shin
    and pointed backwards (cos -0.85 with the hips' facing, the source +0.95); a foot is aimed by
    its toes and End Sites, which run along the sole on every rig."""
    import warnings

    raw_s, raw_t = _raw(src), _raw(tgt)
    s = _clip(src, 10.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        out = retarget(s, raw_t.skeleton, source_rest=rest_pose(raw_s), target_rest=rest_pose(raw_t))
    rep = out.meta["retarget"]
    for side in ("left_sole", "right_sole"):
        assert rep["end_effectors"][side]["median_deg"] < END_EFFECTOR_WARN_DEG, (side, rep["end_effectors"][side])
    assert not any("sole" in w for w in rep["warnings"])


# --------------------------------------------------------------------------- foot plants

def _scaled_demo(k: float, shin: float = 1.0):
    """The demo skeleton with every bone times k, the shins times another factor (so the leg's
    proportions differ and the plain transfer slides the feet)."""
    sk = hhtsim.demo_skeleton()
    off = np.array(sk.offsets, dtype=float) * k
    for n in ("LeftFoot", "RightFoot"):  # the ankle's offset is the shin bone
        off[sk.index(n)] *= shin
    return Skeleton(sk.joint_names, sk.parents, off, sk.channels, sk.end_site_parents,
                    np.array(sk.end_site_offsets) * k, None, sk.length_unit_m, sk.up_axis)


def _bone_lengths(m):
    P = FK(m)
    sk = m.skeleton
    kids = [j for j in range(sk.n_joints) if sk.parents[j] >= 0]
    return np.linalg.norm(P[:, kids] - P[:, sk.parents[kids]], axis=-1)


def test_plants_of_the_source_are_pinned_on_another_skeleton_with_exact_bones():
    from hhtsim.edit.plants import foot_plants, plant_report, world_points_m
    from hhtsim.edit.retarget import legs_of

    src = hhtsim.demo_motion(8.0, fps=60, seed=3)
    sk = _scaled_demo(1.25, shin=0.8)
    rest_s, rest_t = _tpose(src.skeleton), _tpose(sk)
    plain = retarget(src, sk, source_rest=rest_s, target_rest=rest_t, keep_plants=False)
    out = retarget(src, sk, source_rest=rest_s, target_rest=rest_t)
    rep = out.meta["retarget"]["plants"]
    assert rep["enabled"] and rep["fade_s"] == pytest.approx(0.15)
    legs_s, legs_t = legs_of(src.skeleton), legs_of(sk)
    plants = foot_plants(world_points_m(src), legs_s, leg_length_m(src.skeleton), src.fps)
    P0, P1 = world_points_m(plain), world_points_m(out)
    for side in ("left", "right"):
        r = rep[side]
        assert r["plants"] >= 4, r  # a step every two beats at 120 bpm
        print(f"\n{side}: {r}")
        # drift of the result within the source's (scaled) + 5 mm, and below the plain transfer's
        assert r["result"]["drift_median_mm"] <= r["source"]["drift_median_mm"] + 5.0
        assert r["result"]["drift_median_mm"] < r["transfer"]["drift_median_mm"]
        assert abs(r["result"]["sole_height_mm"] - r["source"]["sole_height_mm"]) < 5.0
        # the planted ankle moves as the source's does (scaled: the demo's feet roll)
        assert r["result"]["ankle_drift_median_mm"] <= r["source"]["ankle_drift_median_mm"] + 1.0
        assert {**plant_report(P1, legs_t, plants)[side], "plants": 0} == {**r["result"], "plants": 0}
        assert {**plant_report(P0, legs_t, plants)[side], "plants": 0} == {**r["transfer"], "plants": 0}
    # the IK turns rotations only: every bone keeps its length
    assert np.abs(_bone_lengths(out) - _bone_lengths(plain)).max() < 1e-9
    # the upper body is untouched
    upper = [sk.index(n) for n in ("Head", "LeftHand", "RightHand")]
    assert np.abs(FK(out)[:, upper] - FK(plain)[:, upper]).max() < 1e-9


def test_leg_ik_moves_the_ankle_and_keeps_the_foot_world_orientation(rng):
    from hhtsim.edit.retarget import legs_of
    from hhtsim.motion.ik import leg_ik

    m = hhtsim.demo_motion(2.0, fps=30, seed=1)
    leg = legs_of(m.skeleton)["left"]
    shift = np.zeros((m.n_frames, 3))
    shift[:, 0] = 0.03 * np.sin(np.linspace(0, 3, m.n_frames))  # metres, world
    shift[:, 1] = 0.02
    shift[:, 2] = 0.04  # up: the ankle stays within reach of the bent leg
    out = leg_ik(m, {"left": (leg.hip, leg.knee, leg.ankle, leg.toe)}, {"left": shift})
    P0, P1 = FK(m), FK(out)
    assert np.abs(P1[:, leg.ankle] - (P0[:, leg.ankle] + shift)).max() < 1e-6
    R0, _ = global_transforms(m)
    R1, _ = global_transforms(out)
    for j in (leg.ankle, leg.toe):
        assert np.abs(R1[:, j] - R0[:, j]).max() < 1e-9
    right = m.skeleton.index("RightFoot")
    assert np.abs(P1[:, right] - P0[:, right]).max() < 1e-12
    assert np.abs(_bone_lengths(out) - _bone_lengths(m)).max() < 1e-9
    with pytest.raises(ParameterError, match="shape"):
        leg_ik(m, {"left": (leg.hip, leg.knee, leg.ankle, leg.toe)}, {"left": shift[:5]})


def test_keep_plants_off_is_the_plain_transfer():
    src = hhtsim.demo_motion(3.0, fps=30, seed=2)
    sk = _scaled_demo(0.9, shin=1.1)
    kw = dict(source_rest=_tpose(src.skeleton), target_rest=_tpose(sk))
    off = retarget(src, sk, keep_plants=False, **kw)
    rep = off.meta["retarget"]["plants"]
    assert rep["enabled"] is False
    assert rep["left"]["result"] == rep["left"]["transfer"]


@pytest.mark.parametrize("rel", ["cmu/005_02.bvh", "cmu/60_01_scaled.bvh"])
def test_perfume_keeps_its_plants_on_the_iclone_and_salsa_rigs(rel):
    p, out = _perfume_on(rel, keep_plants=True)
    _, plain = _perfume_on(rel)
    rep = out.meta["retarget"]["plants"]
    for side in ("left", "right"):
        r = rep[side]
        print(f"\n{rel} {side}: {r}")
        assert r["plants"] >= 10
        # acceptance (issue 17.1b): drift at most the source's (scaled) + 5 mm
        assert r["result"]["drift_median_mm"] <= r["source"]["drift_median_mm"] + 5.0
        assert abs(r["result"]["sole_height_mm"] - r["source"]["sole_height_mm"]) < 5.0
    assert np.abs(_bone_lengths(out) - _bone_lengths(plain)).max() < 1e-9


def test_near_floor_foot_speed_sees_a_sliding_foot():
    from hhtsim.edit.plants import near_floor_foot_speed
    from hhtsim.edit.retarget import legs_of

    m = hhtsim.demo_motion(4.0, fps=60, seed=0)
    legs = legs_of(m.skeleton)
    still = near_floor_foot_speed(m, legs)
    assert still["frames"] > 0 and still["within_m"] == 0.02
    # the whole dancer glides at 0.5 m/s: every foot near the floor moves at least that fast
    sk = m.skeleton
    v = np.array(m.values, copy=True)
    x = sk.position_columns[0][0]  # Xposition, centimetres
    v[:, x] += 50.0 * m.times_s
    glide = near_floor_foot_speed(m.with_values(v), legs)
    assert still["median_m_s"] < 0.1
    assert glide["median_m_s"] == pytest.approx(0.5 + still["median_m_s"], abs=0.1)
    assert glide["frames"] == still["frames"]
