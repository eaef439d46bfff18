"""Joint groups from names and hierarchy, with presets and overrides."""

from __future__ import annotations

import pytest
from conftest import real_bvh, real_bvh_params

import hhtsim
from hhtsim import ParameterError
from hhtsim.motion.groups import detect_naming, joint_groups

EXPECTED_NAMING = {
    "perfume/aachan.bvh": "perfume",
    "cmu/131_01.bvh": "cmu",
    "cmu/60_01_scaled.bvh": "cmu_daz",
    "cmu/005_02.bvh": "iclone_cmu",
    "cmu/007_01.bvh": "iclone_cmu",
    "bandai/dataset-1_walk_normal_001.bvh": "bandai",
}

LIMB_HEADS = {  # first joint of each limb and the end effector per family
    "perfume/aachan.bvh": ("LeftCollar", "LeftWrist", "RightHip", "RightToe"),
    "cmu/131_01.bvh": ("LeftCollar", "LThumb", "RHipJoint", "RightToe"),
    "cmu/60_01_scaled.bvh": ("lCollar", "lPinky2", "rButtock", "rFoot"),
    "cmu/005_02.bvh": ("CC_Base_L_Clavicle", "CC_Base_L_Thumb3", "CC_Base_R_Thigh", "CC_Base_R_BigToe1"),
    "bandai/dataset-1_walk_normal_001.bvh": ("Shoulder_L", "Hand_L", "UpperLeg_R", "Toes_R"),
}


@pytest.mark.parametrize("rel", sorted(EXPECTED_NAMING))
def test_presets_are_recognised(rel):
    assert detect_naming(hhtsim.read_bvh(real_bvh(rel)).skeleton) == EXPECTED_NAMING[rel]


@pytest.mark.parametrize("rel", sorted(LIMB_HEADS))
def test_limbs_hold_their_joints(rel):
    sk = hhtsim.read_bvh(real_bvh(rel)).skeleton
    g = joint_groups(sk)
    arm_start, hand, leg_start, foot = LIMB_HEADS[rel]
    assert arm_start in g["left_arm"] and hand in g["left_arm"]
    assert leg_start in g["right_leg"] and foot in g["right_leg"]
    # the limb is a subtree: everything below the collar/hip belongs to it
    assert set(g["left_arm"]) >= {sk.joint_names[j] for j in sk.descendants(arm_start)}
    assert set(g["right_leg"]) >= {sk.joint_names[j] for j in sk.descendants(leg_start)}


@pytest.mark.parametrize("path", real_bvh_params())
def test_groups_partition_every_real_skeleton(path):
    sk = hhtsim.read_bvh(path).skeleton
    g = joint_groups(sk)
    names = set(sk.joint_names)
    assert set(g["upper"]) | set(g["lower"]) == names
    assert not set(g["upper"]) & set(g["lower"])
    assert not set(g["left"]) & set(g["right"])
    for side in ("left", "right"):
        assert g[f"{side}_arm"] and g[f"{side}_leg"], f"{side} limbs missing"
    assert len(g["left_leg"]) == len(g["right_leg"])
    assert len(g["root"]) >= 1


def test_demo_groups_and_mirrored_sizes():
    sk = hhtsim.demo_skeleton()
    g = joint_groups(sk)
    assert g["left_leg"] == ("LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe")
    assert g["root"] == ("Hips",)
    assert g["head"] == ("Neck", "Head")
    assert "Hips" in g["lower"] and "Chest" in g["upper"]


def test_overrides_and_custom_groups():
    sk = hhtsim.demo_skeleton()
    g = joint_groups(sk, overrides={"Neck": "spine", "LeftHand": "right_arm"}, groups={"hands": ["LeftHand", "RightHand"]})
    assert "Neck" in g["spine"] and "Neck" not in g["head"]
    assert "LeftHand" in g["right_arm"]
    assert g["hands"] == ("LeftHand", "RightHand")
    assert hhtsim.select_joints(sk, "hands,Head", groups={"hands": ["LeftHand", "RightHand"]}) == (
        "Head", "LeftHand", "RightHand")
    with pytest.raises(ParameterError, match=r"no joint named 'Nek'"):
        joint_groups(sk, overrides={"Nek": "spine"})
    with pytest.raises(ParameterError, match=r"must be a part or side_part"):
        joint_groups(sk, overrides={"Neck": "tail"})
    with pytest.raises(ParameterError, match=r"joints='uper' is neither a joint nor a group \(did you mean upper"):
        hhtsim.select_joints(sk, "uper")
    with pytest.raises(ParameterError, match=r"selection is empty"):
        hhtsim.select_joints(sk, " , ")


@pytest.mark.parametrize("path", real_bvh_params())
def test_feet_and_hands_are_the_extremities_of_every_real_skeleton(path):
    sk = hhtsim.read_bvh(path).skeleton
    g = joint_groups(sk)
    for group, limb in (("feet", "legs"), ("hands", "arms")):
        assert g[group], f"no {group} found"
        assert set(g[group]) < set(g[limb])
        # closed under descendants, and both sides present
        for name in g[group]:
            assert {sk.joint_names[j] for j in sk.descendants(name)} <= set(g[group])
        assert set(g[group]) & set(g["left"]) and set(g[group]) & set(g["right"])


def test_demo_feet_and_hands():
    g = joint_groups(hhtsim.demo_skeleton())
    assert g["feet"] == ("LeftFoot", "LeftToe", "RightFoot", "RightToe")
    assert g["hands"] == ("LeftHand", "RightHand")


def _named_skeleton(pairs):
    """A skeleton of (name, parent) pairs (unit offsets along -Y for legs, +Y otherwise)."""
    import numpy as np

    from hhtsim.motion.skeleton import Skeleton

    names = [n for n, _ in pairs]
    parents = np.array([-1 if p is None else names.index(p) for _, p in pairs])
    offsets = np.array([[0.0, 0.0, 0.0]] + [[0.0, 1.0, 0.0]] * (len(pairs) - 1))
    rot = ("Zrotation", "Yrotation", "Xrotation")
    channels = tuple((("Xposition", "Yposition", "Zposition") + rot) if p is None else rot for _, p in pairs)
    return Skeleton(tuple(names), parents, offsets, channels, np.zeros(0, dtype=int), np.zeros((0, 3)))


# Bruce Hahne's cgspeed BVH release of the CMU database (the most common CMU BVH download)
CGSPEED = [("Hips", None), ("LHipJoint", "Hips"), ("LeftUpLeg", "LHipJoint"), ("LeftLeg", "LeftUpLeg"),
           ("LeftFoot", "LeftLeg"), ("LeftToeBase", "LeftFoot"), ("RHipJoint", "Hips"),
           ("RightUpLeg", "RHipJoint"), ("RightLeg", "RightUpLeg"), ("RightFoot", "RightLeg"),
           ("RightToeBase", "RightFoot"), ("LowerBack", "Hips"), ("Spine", "LowerBack"),
           ("Spine1", "Spine"), ("Neck", "Spine1"), ("Neck1", "Neck"), ("Head", "Neck1"),
           ("LeftShoulder", "Spine1"), ("LeftArm", "LeftShoulder"), ("LeftForeArm", "LeftArm"),
           ("LeftHand", "LeftForeArm"), ("LeftFingerBase", "LeftHand"), ("LeftHandIndex1", "LeftFingerBase"),
           ("LThumb", "LeftHand"), ("RightShoulder", "Spine1"), ("RightArm", "RightShoulder"),
           ("RightForeArm", "RightArm"), ("RightHand", "RightForeArm"), ("RightFingerBase", "RightHand"),
           ("RightHandIndex1", "RightFingerBase"), ("RThumb", "RightHand")]


def test_cgspeed_mixamo_and_biped_rigs_are_named_and_grouped():
    sk = _named_skeleton(CGSPEED)
    assert detect_naming(sk) == "cmu_cgspeed"
    g = joint_groups(sk)
    assert g["left_leg"] == ("LHipJoint", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase")
    assert g["spine"] == ("LowerBack", "Spine", "Spine1") and g["head"] == ("Neck", "Neck1", "Head")
    assert g["right_arm"][0] == "RightShoulder" and "RThumb" in g["right_arm"]
    mixamo = _named_skeleton([("mixamorig:" + n, None if p is None else "mixamorig:" + p)
                              for n, p in CGSPEED[:11]])
    assert detect_naming(mixamo) == "mixamo"
    biped = _named_skeleton([("Bip001 Pelvis", None), ("Bip001 L Thigh", "Bip001 Pelvis"),
                             ("Bip001 L Calf", "Bip001 L Thigh"), ("Bip001 R Thigh", "Bip001 Pelvis")])
    assert detect_naming(biped) == "biped"
    assert joint_groups(biped)["left_leg"] == ("Bip001 L Thigh", "Bip001 L Calf")
