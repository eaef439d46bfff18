"""Signals for decomposition: round trips keep the pose, rotvec leaves no artificial jumps."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import real_bvh, real_bvh_params

import hhtsim
from hhtsim import ParameterError
from hhtsim.motion.represent import rotation_jumps
from hhtsim.motion.skeleton import Skeleton


def _fk(m):
    return hhtsim.forward_kinematics(m, end_sites=True)


@pytest.mark.parametrize("path", real_bvh_params())
@pytest.mark.parametrize("representation", ["rotvec", "euler"])
def test_round_trip_keeps_the_pose_on_real_files(path, representation):
    motion = hhtsim.read_bvh(path)
    signals = hhtsim.to_signals(motion, representation)
    back = hhtsim.from_signals(signals)
    assert back.skeleton == motion.skeleton  # same skeleton and channel layout
    assert back.values.shape == motion.values.shape
    np.testing.assert_allclose(_fk(back), _fk(motion), rtol=0, atol=1e-6)
    assert np.all(np.isfinite(signals.values))


@pytest.mark.parametrize("name", ["aachan", "kashiyuka", "A_test", "B_test", "C_test"])
def test_jump_report_on_perfume(name, record_property, capsys):
    """Frame-to-frame jumps > 30 deg left by each representation (frame 0 dropped).

    rotvec may only jump where the joint really turns fast in that frame; the Euler path keeps
    the gimbal-lock swings of the knees that repair cannot remove.
    """
    motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(real_bvh(f"perfume/{name}.bvh")))
    assert motion.meta["rest_frame_dropped"]
    jumps = rotation_jumps(motion, 30.0)
    counts = {k: int(v.sum()) for k, v in jumps.items() if k != "joints"}
    record_property("jumps_over_30deg", counts)
    with capsys.disabled():
        print(f"\n  {name}: jumps > 30 deg per representation {counts}")
    # where rotvec jumps, the pose itself turns by > 25 deg in that frame (log-map stretch
    # makes a 27-30 deg turn read as 30-31 deg)
    real = rotation_jumps(motion, 25.0)["pose"]
    assert not np.any(jumps["rotvec"] & ~real)
    assert counts["rotvec"] <= counts["euler"]


def test_repaired_euler_removes_flips_on_aachan():
    motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(real_bvh("perfume/aachan.bvh")))
    jumps = rotation_jumps(motion, 30.0)
    assert jumps["euler"].sum() < jumps["euler_raw"].sum()
    assert jumps["rotvec"].sum() < jumps["euler"].sum() / 5


def _spin_motion(turns: float = 3.0, n: int = 400, fps: float = 50.0) -> hhtsim.Motion:
    sk = Skeleton(
        joint_names=("root", "spine"),
        parents=np.array([-1, 0]),
        offsets=np.array([[0.0, 0.0, 0.0], [0.0, 10.0, 0.0]]),
        channels=(
            ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"),
            ("Zrotation", "Xrotation", "Yrotation"),
        ),
        length_unit_m=0.01,
    )
    t = np.arange(n) / fps
    yaw = np.linspace(0.0, 360.0 * turns, n)
    tilt = 10.0 * np.sin(2 * np.pi * 1.5 * t)
    raw_yaw = (yaw + 180.0) % 360.0 - 180.0  # as a file would store it
    values = np.column_stack([
        np.zeros(n), 90 + np.zeros(n), np.zeros(n), tilt, 0.5 * tilt, raw_yaw,
        5 * np.sin(t), 3 * np.cos(t), np.zeros(n),
    ])
    return hhtsim.Motion(sk, values, fps)


def test_rotvec_heading_follows_many_turns_without_jumps():
    motion = _spin_motion(turns=3.0)
    sig = hhtsim.to_signals(motion, "rotvec")
    heading = sig.values[:, sig.channel_names.index("root/heading_rad")]
    assert np.degrees(np.ptp(heading)) == pytest.approx(1080.0, abs=15.0)
    assert np.degrees(np.abs(np.diff(sig.values, axis=0))).max() < 5.0
    np.testing.assert_allclose(_fk(hhtsim.from_signals(sig)), _fk(motion), atol=1e-9)


def test_channel_names_units_and_constant_channels():
    motion = hhtsim.demo_motion(seconds=2.0)
    sig = hhtsim.to_signals(motion)
    assert sig.channel_names[:3] == ("Hips/Xposition_m", "Hips/Yposition_m", "Hips/Zposition_m")
    assert sig.channel_names[3] == "Hips/heading_rad"
    assert "Spine/rotvec_x_rad" in sig.channel_names
    np.testing.assert_allclose(sig.values[:, :3], motion.values[:, :3] * 0.01)
    eul = hhtsim.to_signals(motion, "euler", include_positions=False)
    assert eul.channel_names[0] == "Hips/Zrotation_deg"
    assert eul.values.shape[1] == 3 * motion.skeleton.n_joints
    # a joint that never moves is left out by default and restored exactly
    vals = np.array(motion.values)
    vals[:, motion.skeleton.rotation_columns[motion.skeleton.index("Head")]] = 7.0
    still = motion.with_values(vals)
    sig2 = hhtsim.to_signals(still)
    assert not any(n.startswith("Head/") for n in sig2.channel_names)
    np.testing.assert_allclose(hhtsim.from_signals(sig2).values, still.values, atol=1e-9)


def test_joint_subset_round_trip_and_edit():
    motion = hhtsim.demo_motion(seconds=3.0)
    sig = hhtsim.to_signals(motion, joints="left_arm")
    assert {n.split("/")[0] for n in sig.channel_names} == set(hhtsim.select_joints(motion.skeleton, "left_arm"))
    same = hhtsim.from_signals(sig)
    np.testing.assert_allclose(_fk(same), _fk(motion), atol=1e-9)
    # zeroing the arm's deviation from its mean moves the hand but nothing outside the arm
    edited = hhtsim.from_signals(sig.with_values(np.zeros_like(sig.values)))
    p0, p1 = _fk(motion), _fk(edited)
    names = motion.skeleton.joint_names
    hand = names.index("LeftHand")
    assert np.abs(p1[:, hand] - p0[:, hand]).max() > 0.05
    for other in ("Head", "RightHand", "LeftToe"):
        np.testing.assert_allclose(p1[:, names.index(other)], p0[:, names.index(other)], atol=1e-12)


def test_different_length_only_when_the_rest_is_constant():
    motion = hhtsim.demo_motion(seconds=2.0)
    full = hhtsim.to_signals(motion)
    longer = hhtsim.from_signals(full.with_values(np.vstack([full.values, full.values])))
    assert longer.n_frames == 2 * motion.n_frames
    part = hhtsim.to_signals(motion, joints="Hips")
    with pytest.raises(ParameterError, match=r"include those joints"):
        hhtsim.from_signals(part.with_values(part.values[:-5]))


def test_bad_arguments():
    motion = hhtsim.demo_motion(seconds=1.0)
    with pytest.raises(ParameterError, match=r"representation='quat' must be one of rotvec, euler"):
        hhtsim.to_signals(motion, "quat")
    with pytest.raises(ParameterError, match=r"joints='Hipz' is neither a joint nor a group \(did you mean Hips"):
        hhtsim.to_signals(motion, joints="Hipz")
    with pytest.raises(ParameterError, match=r"from_signals needs Signals"):
        hhtsim.from_signals(motion.values)
