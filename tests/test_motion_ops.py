"""Rest-frame detection, trimming and resampling."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import real_bvh_params

import hhtsim
from hhtsim import ParameterError
from hhtsim.motion.ops import rest_frame_score
from hhtsim.motion.rotations import euler_to_quat, geodesic_deg

# Files whose frame 0 is a calibration T-pose (DESIGN.md / SOURCES.md).
REST_FAMILIES = ("perfume/", "cmu/60_01_scaled", "cmu/61_01_scaled")


@pytest.mark.parametrize("path", real_bvh_params())
def test_rest_frame_detected_exactly_where_the_data_has_one(path):
    motion = hhtsim.read_bvh(path)
    expected = any(key in path.as_posix() for key in REST_FAMILIES)
    assert hhtsim.detect_rest_frame(motion) == expected, rest_frame_score(motion)
    dropped = hhtsim.drop_rest_frame(motion)
    assert dropped.meta["rest_frame_dropped"] == expected
    assert dropped.n_frames == motion.n_frames - int(expected)
    np.testing.assert_array_equal(dropped.values, motion.values[int(expected):])


@pytest.mark.parametrize("path", real_bvh_params())
@pytest.mark.parametrize("seconds", [10.0, 3.0, 1.0, 0.5])
def test_rest_frame_found_in_the_first_seconds_of_a_file_too(path, seconds):
    """A short excerpt from a file's start keeps its verdict (the salsa T-pose swings into the
    take over 3-4 frames, which in a short clip the percentile test alone missed)."""
    motion = hhtsim.read_bvh(path)
    head = motion.with_values(motion.values[: max(8, int(seconds * motion.fps))])
    expected = any(key in path.as_posix() for key in REST_FAMILIES)
    assert hhtsim.detect_rest_frame(head) == expected, rest_frame_score(head)


def test_a_t_pose_that_swings_into_the_take_is_a_rest_frame():
    motion = hhtsim.demo_motion(seconds=2.0, fps=120.0)
    vals = np.array(motion.values)
    rot = motion.skeleton.rotation_columns[motion.skeleton.has_rotation].ravel()
    # frame 0 a calibration pose 30 deg off on every rotation, frames 1-3 swinging into the
    # take in ever smaller steps, as the CMU salsa captures do
    take = vals[4, rot].copy()
    for k, w in enumerate((0.0, 0.3, 0.55, 0.8)):
        vals[k, rot] = take + (1.0 - w) * 30.0
    swing = motion.with_values(vals)
    assert rest_frame_score(swing) < 1.5  # the percentile test alone misses it
    assert hhtsim.detect_rest_frame(swing)
    assert not hhtsim.detect_rest_frame(motion)


def test_drop_rest_frame_on_a_constructed_t_pose():
    motion = hhtsim.demo_motion(seconds=3.0)
    assert not hhtsim.detect_rest_frame(motion)
    vals = np.array(motion.values)
    rot = motion.skeleton.rotation_columns[motion.skeleton.has_rotation].ravel()
    vals[0, rot] = 0.0  # zero rotations: arms out, legs straight
    with_rest = motion.with_values(vals)
    assert hhtsim.detect_rest_frame(with_rest)
    assert hhtsim.drop_rest_frame(with_rest).n_frames == motion.n_frames - 1
    forced = hhtsim.drop_rest_frame(motion, force=True)
    assert forced.n_frames == motion.n_frames - 1 and forced.meta["rest_frame_dropped"]


def test_trim_by_time():
    motion = hhtsim.demo_motion(seconds=4.0, fps=50.0)
    part = hhtsim.trim(motion, 1.0, 2.5)
    assert part.n_frames == 75
    np.testing.assert_array_equal(part.values, motion.values[50:125])
    assert hhtsim.trim(motion, 3.0).n_frames == motion.n_frames - 150
    with pytest.raises(ParameterError, match=r"0 <= start_s < end_s"):
        hhtsim.trim(motion, 2.0, 1.0)
    with pytest.raises(ParameterError, match=r"holds no frame"):
        hhtsim.trim(motion, 10.0, 11.0)


def test_resample_slerps_rotations_and_keeps_the_pose_at_shared_times():
    motion = hhtsim.demo_motion(seconds=2.0, fps=60.0)
    half = hhtsim.resample(motion, 30.0)
    assert half.fps == 30.0 and half.n_frames == 61
    # every second frame of the 60 fps clip is a frame of the 30 fps clip: same pose
    np.testing.assert_allclose(
        hhtsim.forward_kinematics(half), hhtsim.forward_kinematics(motion)[::2], atol=1e-9
    )
    up = hhtsim.resample(motion, 120.0)
    assert up.n_frames == 241
    # midpoints turn half way: the geodesic from frame k to the new midpoint is half the step
    sk = motion.skeleton
    j = sk.index("LeftArm")
    qa = euler_to_quat(motion.values[:-1, sk.rotation_columns[j]], "ZXY")
    qb = euler_to_quat(motion.values[1:, sk.rotation_columns[j]], "ZXY")
    qm = euler_to_quat(up.values[1:-1:2, sk.rotation_columns[j]], "ZXY")
    np.testing.assert_allclose(geodesic_deg(qa, qm), 0.5 * geodesic_deg(qa, qb), atol=1e-7)
    np.testing.assert_allclose(geodesic_deg(qm, qb), 0.5 * geodesic_deg(qa, qb), atol=1e-7)
    with pytest.raises(ParameterError, match=r"fps=0.0 must be > 0"):
        hhtsim.resample(motion, 0)


def test_operations_do_not_mutate_their_input():
    motion = hhtsim.demo_motion(seconds=1.0)
    before = motion.values.copy()
    hhtsim.resample(hhtsim.trim(hhtsim.drop_rest_frame(motion, force=True), 0.1), 24.0)
    np.testing.assert_array_equal(motion.values, before)
    with pytest.raises(ValueError, match="read-only"):
        motion.values[0, 0] = 1.0


def test_detect_rest_frame_answers_again_for_the_same_motion_only():
    """Its answer is kept by the Motion's identity (a batch worker asks it of one kept dance in
    every scenario); another Motion, even at a reused id, is measured."""
    import gc

    from hhtsim.motion import ops
    from hhtsim.motion.demo import demo_motion

    m = demo_motion(2.0, seed=1)
    rest = m.with_values(np.vstack([np.zeros((1, m.values.shape[1])), m.values]))
    assert bool(ops.detect_rest_frame(rest)) and bool(ops.detect_rest_frame(rest))
    assert not ops.detect_rest_frame(m)
    calls = []
    real = ops._rest_scores
    try:
        ops._rest_scores = lambda motion: calls.append(1) or real(motion)
        assert bool(ops.detect_rest_frame(rest)) and not calls  # kept
        ops.detect_rest_frame(rest, threshold=1e9)
        assert calls == [1]  # another threshold is measured
        del rest
        gc.collect()
        fresh = demo_motion(2.0, seed=3)
        assert not ops.detect_rest_frame(fresh) and len(calls) == 2  # a new Motion is measured
    finally:
        ops._rest_scores = real
