"""hhtsim on rigs it has not seen: other naming schemes, names with spaces, Z-up files, metres,
6-channel joints. Each variant is built from the demo dance, so the answer is known."""

from __future__ import annotations

import numpy as np
import pytest

import hhtsim
from hhtsim.io.bvh import bvh_text, parse_bvh_text
from hhtsim.motion.groups import joint_groups
from hhtsim.motion.skeleton import Skeleton

MIXAMO = {  # demo name -> Mixamo name
    "Hips": "mixamorig:Hips", "Spine": "mixamorig:Spine", "Chest": "mixamorig:Spine2",
    "Neck": "mixamorig:Neck", "Head": "mixamorig:Head",
    "LeftShoulder": "mixamorig:LeftShoulder", "LeftArm": "mixamorig:LeftArm",
    "LeftForeArm": "mixamorig:LeftForeArm", "LeftHand": "mixamorig:LeftHand",
    "RightShoulder": "mixamorig:RightShoulder", "RightArm": "mixamorig:RightArm",
    "RightForeArm": "mixamorig:RightForeArm", "RightHand": "mixamorig:RightHand",
    "LeftUpLeg": "mixamorig:LeftUpLeg", "LeftLeg": "mixamorig:LeftLeg",
    "LeftFoot": "mixamorig:LeftFoot", "LeftToe": "mixamorig:LeftToeBase",
    "RightUpLeg": "mixamorig:RightUpLeg", "RightLeg": "mixamorig:RightLeg",
    "RightFoot": "mixamorig:RightFoot", "RightToe": "mixamorig:RightToeBase",
}
BIPED = {  # 3ds Max biped, with spaces in the names
    "Hips": "Bip01 Pelvis", "Spine": "Bip01 Spine", "Chest": "Bip01 Spine1", "Neck": "Bip01 Neck",
    "Head": "Bip01 Head", "LeftShoulder": "Bip01 L Clavicle", "LeftArm": "Bip01 L UpperArm",
    "LeftForeArm": "Bip01 L Forearm", "LeftHand": "Bip01 L Hand", "RightShoulder": "Bip01 R Clavicle",
    "RightArm": "Bip01 R UpperArm", "RightForeArm": "Bip01 R Forearm", "RightHand": "Bip01 R Hand",
    "LeftUpLeg": "Bip01 L Thigh", "LeftLeg": "Bip01 L Calf", "LeftFoot": "Bip01 L Foot",
    "LeftToe": "Bip01 L Toe0", "RightUpLeg": "Bip01 R Thigh", "RightLeg": "Bip01 R Calf",
    "RightFoot": "Bip01 R Foot", "RightToe": "Bip01 R Toe0",
}
LIMBS = {"left_arm": "LeftShoulder", "right_arm": "RightShoulder", "left_leg": "LeftUpLeg",
         "right_leg": "RightUpLeg", "head": "Head", "spine": "Spine", "root": "Hips"}


@pytest.fixture(scope="module")
def demo():
    return hhtsim.demo_motion(seconds=4.0)


def _renamed(motion, mapping) -> hhtsim.Motion:
    sk = motion.skeleton
    new = Skeleton(
        joint_names=tuple(mapping[n] for n in sk.joint_names), parents=sk.parents, offsets=sk.offsets,
        channels=sk.channels, end_site_parents=sk.end_site_parents, end_site_offsets=sk.end_site_offsets,
        length_unit_m=sk.length_unit_m, up_axis=sk.up_axis,
    )
    return hhtsim.Motion(new, motion.values, motion.fps)


def _reparse(motion, **kw):
    """Through BVH text and back, with units and axes detected from the data."""
    return parse_bvh_text(bvh_text(motion), "variant.bvh", **kw)


@pytest.mark.parametrize("mapping", [MIXAMO, BIPED], ids=["mixamo", "biped-with-spaces"])
def test_other_naming_schemes(demo, mapping):
    m = _reparse(_renamed(demo, mapping))
    assert m.skeleton.joint_names == tuple(mapping[n] for n in demo.skeleton.joint_names)
    assert m.skeleton.length_unit_m == 0.01  # cm detected from the height
    g = joint_groups(m.skeleton)
    ref = joint_groups(demo.skeleton)
    for group in LIMBS:
        assert g[group] == tuple(mapping[n] for n in ref[group]), group
    np.testing.assert_allclose(hhtsim.forward_kinematics(m), hhtsim.forward_kinematics(demo), atol=1e-8)
    back = hhtsim.from_signals(hhtsim.to_signals(m))
    np.testing.assert_allclose(hhtsim.forward_kinematics(back), hhtsim.forward_kinematics(m), atol=1e-9)


def test_metres_and_millimetres_are_detected(demo):
    for scale, unit in ((0.01, 1.0), (10.0, 0.001)):
        vals = np.array(demo.values)
        pos = demo.skeleton.position_columns[0]
        vals[:, pos] *= scale
        sk = demo.skeleton
        scaled = hhtsim.Motion(
            Skeleton(sk.joint_names, sk.parents, sk.offsets * scale, sk.channels, sk.end_site_parents,
                     sk.end_site_offsets * scale), vals, demo.fps)
        m = _reparse(scaled)
        assert m.skeleton.length_unit_m == unit
        np.testing.assert_allclose(hhtsim.forward_kinematics(m), hhtsim.forward_kinematics(demo), atol=1e-8)


def test_a_z_up_file_is_detected_and_stands_upright(demo):
    # rotate the whole dance +90 deg about X (Y up -> Z up) through the root
    from hhtsim.motion.rotations import euler_to_matrix, matrix_to_euler

    sk = demo.skeleton
    turn = euler_to_matrix(np.array([90.0, 0.0, 0.0]), "XYZ")
    rc, pc = sk.rotation_columns[0], sk.position_columns[0]
    vals = np.array(demo.values)
    R = euler_to_matrix(vals[:, rc], sk.rotation_orders[0])
    vals[:, rc] = matrix_to_euler(turn @ R, sk.rotation_orders[0])
    vals[:, pc] = vals[:, pc] @ turn.T
    zup = _reparse(demo.with_values(vals))
    assert zup.skeleton.up_axis == "Z"
    assert zup.skeleton.length_unit_m == 0.01
    np.testing.assert_allclose(hhtsim.forward_kinematics(zup), hhtsim.forward_kinematics(demo), atol=1e-8)


def test_six_channels_on_every_joint(demo):
    """Bandai-style: every joint has position channels equal to its OFFSET."""
    sk = demo.skeleton
    pos = ("Xposition", "Yposition", "Zposition")
    chans = tuple(c if c[0] in pos else pos + c for c in sk.channels)
    cols = []
    for j in range(sk.n_joints):
        block = demo.values[:, sk.channel_offsets[j] : sk.channel_offsets[j + 1]]
        cols.append(block if j == 0 else np.hstack([np.tile(sk.offsets[j], (demo.n_frames, 1)), block]))
    six = hhtsim.Motion(Skeleton(sk.joint_names, sk.parents, sk.offsets, chans, sk.end_site_parents,
                                 sk.end_site_offsets), np.hstack(cols), demo.fps)
    m = _reparse(six)
    assert m.skeleton.position_replaces_offset[1:].all()
    np.testing.assert_allclose(hhtsim.forward_kinematics(m), hhtsim.forward_kinematics(demo), atol=1e-8)
    sig = hhtsim.to_signals(m)
    # constant position channels are not signals; the root's are
    assert [n for n in sig.channel_names if n.endswith("_m")] == ["Hips/Xposition_m", "Hips/Yposition_m", "Hips/Zposition_m"]
    np.testing.assert_allclose(hhtsim.from_signals(sig).values, m.values, atol=1e-9)
