"""Replay on the MuJoCo humanoid equals forward kinematics exactly, on every frame of every
shared file and on synthetic rigs of the kinds users bring (Z up, metres, 6 channels on every
joint, animated non-root translations, placeholder roots, several roots)."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import real_bvh_params
from physics_clips import clip, relative

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.motion.skeleton import Skeleton
from hhtsim.physics.mjcf import build_model
from hhtsim.physics.replay import replay

TOL_M = 1e-6


def _assert_exact(motion, humanoid, rep):
    xyz = hhtsim.forward_kinematics(motion, end_sites=True)
    J = motion.skeleton.n_joints
    assert rep.joint_xpos().shape == xyz[:, :J].shape
    np.testing.assert_allclose(rep.joint_xpos(), xyz[:, :J], rtol=0, atol=TOL_M)
    np.testing.assert_allclose(rep.site_xpos, xyz[:, J:], rtol=0, atol=TOL_M)


@pytest.mark.parametrize("bvh_path", real_bvh_params())
def test_replay_equals_forward_kinematics_on_every_frame(bvh_path):
    c = clip(relative(bvh_path))
    assert c.replay.n_frames == c.raw.n_frames
    _assert_exact(c.raw, c.humanoid, c.replay)


@pytest.mark.parametrize("bvh_path", real_bvh_params("bandai/*"))
def test_placeholder_root_is_mocap_and_moving_root_is_free(bvh_path):
    import mujoco

    c = clip(relative(bvh_path))
    m = c.humanoid.model()
    sk = c.raw.skeleton
    root = sk.placeholder_roots[0]
    bid = c.humanoid.body_ids()
    assert m.body_mocapid[bid[root]] >= 0
    (hips,) = [j for j in sk.moving_roots if j != root]
    assert m.body_parentid[bid[hips]] == 0  # a direct child of the world
    jid = m.body_jntadr[bid[hips]]
    assert m.jnt_type[jid] == mujoco.mjtJoint.mjJNT_FREE


def _random_values(sk: Skeleton, T: int, rng) -> np.ndarray:
    vals = rng.uniform(-180, 180, size=(T, sk.n_channels))
    for j in range(sk.n_joints):
        cols = sk.position_columns[j]
        if np.all(cols >= 0):
            base = sk.offsets[j] if sk.position_replaces_offset[j] else 0.0
            vals[:, cols] = base + rng.normal(0, 5.0, size=(T, 3))
    return vals


def _rig(kind: str) -> Skeleton:
    rot6 = ("Xposition", "Yposition", "Zposition", "Yrotation", "Zrotation", "Xrotation")
    rot3 = ("Xrotation", "Zrotation", "Yrotation")
    names = ("Root", "Hips", "Spine", "Head", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe",
             "RightUpLeg", "RightLeg", "RightFoot", "RightToe")
    parents = np.array([-1, 0, 1, 2, 1, 4, 5, 6, 1, 8, 9, 10])
    offsets = np.array([[0, 0, 0], [0, 95, 0], [0, 30, 0], [0, 40, 0], [10, 0, 0], [0, -45, 0],
                        [0, -42, 0], [0, -7, 12], [-10, 0, 0], [0, -45, 0], [0, -42, 0],
                        [0, -7, 12]], float)
    if kind == "z_up_metres":
        offsets = offsets[:, [0, 2, 1]] * np.array([1, -1, 1]) * 0.01
        return Skeleton(names, parents, offsets, (rot6,) + (rot3,) * 11, np.array([3, 7, 11]),
                        np.array([[0, 0, 0.15], [0, 0.06, 0], [0, 0.06, 0]]), length_unit_m=1.0,
                        up_axis="Z")
    if kind == "six_channels_additive":  # every joint translates (added to OFFSET)
        return Skeleton(names, parents, offsets, (rot6,) * 12, np.array([3]), np.array([[0, 15, 0]]),
                        length_unit_m=0.01)
    if kind == "six_channels_replace":  # Bandai-style: placeholder root, positions replace OFFSET
        return Skeleton(names, parents, offsets, (rot6,) * 12, np.array([3]), np.array([[0, 15, 0]]),
                        position_replaces_offset=np.ones(12, bool), length_unit_m=0.01)
    if kind == "two_roots":  # a second, separate root (a prop) with rotations only
        names2 = names + ("Prop",)
        return Skeleton(names2, np.append(parents, -1), np.vstack([offsets, [50, 0, 0]]),
                        (rot6,) + (rot3,) * 11 + (rot3,), length_unit_m=0.01)
    raise AssertionError(kind)


@pytest.mark.parametrize("kind", ["z_up_metres", "six_channels_additive", "six_channels_replace",
                                  "two_roots"])
def test_replay_is_exact_on_other_rigs(kind, rng):
    sk = _rig(kind)
    motion = hhtsim.Motion(sk, _random_values(sk, 25, rng), 30.0)
    humanoid = build_model(sk)
    humanoid.model()  # compiles
    _assert_exact(motion, humanoid, replay(motion, humanoid, progress=False))


def test_model_of_another_skeleton_is_refused(rng):
    sk = _rig("six_channels_additive")
    other = _rig("z_up_metres")
    humanoid = build_model(other)
    motion = hhtsim.Motion(sk, _random_values(sk, 3, rng), 30.0)
    with pytest.raises(ParameterError, match="built for another skeleton"):
        replay(motion, humanoid, progress=False)


def test_model_with_other_offsets_is_refused(rng):
    sk = _rig("six_channels_additive")
    longer = Skeleton(sk.joint_names, sk.parents, sk.offsets * 1.1, sk.channels,
                      sk.end_site_parents, sk.end_site_offsets, length_unit_m=0.01)
    motion = hhtsim.Motion(sk, _random_values(sk, 3, rng), 30.0)
    with pytest.raises(ParameterError, match="another OFFSET"):
        replay(motion, build_model(longer), progress=False)


def test_replay_arrays_are_read_only(rng):
    sk = _rig("six_channels_replace")
    motion = hhtsim.Motion(sk, _random_values(sk, 4, rng), 30.0)
    rep = replay(motion, build_model(sk), progress=False)
    with pytest.raises(ValueError):
        rep.geom_xpos[0, 0, 0] = 1.0
    assert rep.geom_xmat.shape == (4, rep.humanoid.model().ngeom, 3, 3)


def test_an_in_place_clip_is_refused_with_the_reason():
    """A root with rotation channels only hangs at its OFFSET: floor contact would mean nothing."""
    from conftest import in_place

    from hhtsim.physics import check_motion

    still = in_place(hhtsim.demo_motion(2.0))
    with pytest.raises(ParameterError, match="root 'Hips' has no position channels .an in-place clip."):
        check_motion(still, progress=False)
