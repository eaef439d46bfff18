"""Retargeting: roles from joint groups, joint maps, rest poses, identity, round trips."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from conftest import real_bvh

import hhtsim
from hhtsim.edit.retarget import (
    CORE_ROLES,
    RestPose,
    bone_agreement,
    joint_map,
    leg_length_m,
    missing_core_roles,
    rest_pose,
    retarget,
    skeleton_roles,
)
from hhtsim.errors import ParameterError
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
    s = retarget(p, raw_s.skeleton, there, source_rest=rest_p, target_rest=rest_s)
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
    b = retarget(p, raw_b.skeleton, source_rest=rest_pose(raw_p), target_rest=rb)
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
