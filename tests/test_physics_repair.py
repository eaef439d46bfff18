"""Repair: a root drift on a real walk is removed, the skeleton and channels are kept, IK and
blending pieces do what they say, a forearm is pushed back out of the torso."""

from __future__ import annotations

import numpy as np
import pytest
from physics_clips import clip

import hhtsim
from hhtsim.io.bvh import read_bvh, write_bvh
from hhtsim.motion.rotations import euler_to_matrix
from hhtsim.physics import build_model, check_motion
from hhtsim.physics.repair import euler_near, repair, smoothstep_blend, two_bone_ik


@pytest.fixture(scope="module")
def drifted_walk():
    c = clip("bandai/dataset-1_walk_normal_001.bvh")
    sk = c.motion.skeleton
    values = c.motion.values.copy()
    root = sk.moving_roots[-1]
    drift_m = 0.3 * np.arange(c.motion.n_frames) / c.motion.n_frames  # 30 cm over the walk
    values[:, sk.position_columns[root][0]] += drift_m / sk.length_unit_m
    drifted = c.motion.with_values(values)
    fixed, info = repair(drifted, c.humanoid, progress=False, only_failing=False)  # a drift the gate passes
    return c, drifted, fixed, info


def test_root_drift_is_removed(drifted_walk):
    c, _drifted, _fixed, info = drifted_walk
    orig = check_motion(c.motion, c.humanoid, progress=False, dynamics=False).summary["skating_total_m"]
    added = info["before"]["skating_total_m"] - orig
    assert added > 0.1  # the drift made the feet skate
    removed = info["before"]["skating_total_m"] - info["after"]["skating_total_m"]
    assert removed >= 0.8 * added
    assert info["plants"] >= 8
    assert info["after"]["ground_penetration_max_mm"] <= info["before"]["ground_penetration_max_mm"] + 5


def test_repair_keeps_skeleton_channels_and_upper_body(drifted_walk, tmp_path):
    _c, drifted, fixed, info = drifted_walk
    assert fixed.skeleton == drifted.skeleton and fixed.fps == drifted.fps
    assert fixed.values.shape == drifted.values.shape
    assert info["upper_body_rms_deg"] <= 5.0
    path = write_bvh(fixed, tmp_path / "fixed.bvh")
    back = read_bvh(path)
    assert back.skeleton.channels == drifted.skeleton.channels
    np.testing.assert_allclose(back.values, fixed.values, rtol=1e-9, atol=1e-6)


def test_two_bone_ik_reaches_a_target_within_reach(rng):
    N = 50
    hip = np.zeros((N, 3))
    knee = np.tile([0.0, 0.05, -0.45], (N, 1))
    ankle = np.tile([0.0, 0.0, -0.9], (N, 1))
    target = ankle + rng.uniform(-0.15, 0.15, (N, 3)) * [1, 1, 0] + [0, 0, 0.1]
    dK, dH = two_bone_ik(hip, knee, ankle, target, np.tile([0, 1.0, 0], (N, 1)))
    new_knee = hip + np.einsum("nab,nb->na", dH, knee - hip)
    new_ankle = new_knee + np.einsum("nab,nbc,nc->na", dH, dK, ankle - knee)
    np.testing.assert_allclose(new_ankle, target, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(new_knee - hip, axis=1), np.linalg.norm(knee - hip, axis=1))


def test_straight_leg_bends_the_knee_forwards():
    hip, knee, ankle = np.zeros((1, 3)), np.array([[0, 0, -0.45]]), np.array([[0, 0, -0.9]])
    _dK, dH = two_bone_ik(hip, knee, ankle, np.array([[0, 0, -0.8]]), np.array([[0, 1.0, 0]]))
    new_knee = (hip + dH[0] @ (knee - hip)[0])[0]
    assert new_knee[1] > 0.05  # toes along +y: the knee goes forwards


def test_smoothstep_blend_fades_corrections_out():
    active = np.zeros(20, bool)
    active[8:12] = True
    values = np.zeros((20, 1))
    values[8:12] = 1.0
    out = smoothstep_blend(values, active, width=4)[:, 0]
    assert np.all(out[8:12] == 1.0) and out[0] == 0.0 and out[19] == 0.0
    assert np.all(np.diff(out[3:9]) >= 0) and np.all(np.diff(out[11:17]) <= 0)


def test_euler_near_keeps_the_rotation_and_picks_the_nearest_angles(rng):
    e = rng.uniform(-170, 170, (40, 3))
    R = euler_to_matrix(e, "ZXY")
    ref = e + 360.0 * rng.integers(-2, 3, (40, 3))
    near = euler_near(R, "ZXY", ref)
    np.testing.assert_allclose(euler_to_matrix(near, "ZXY"), R, atol=1e-12)
    np.testing.assert_allclose(near, ref, atol=1e-8)


def test_forearm_is_pushed_out_of_the_torso():
    m = hhtsim.demo_motion(seconds=0.2, noise_deg=0.0)
    sk = m.skeleton
    values = np.zeros((m.n_frames, sk.n_channels))
    values[:, sk.position_columns[0]] = m.values[:, sk.position_columns[0]]
    for ch, v in ((("LeftArm", "Zrotation"), -90.0), (("LeftForeArm", "Zrotation"), -60.0)):
        values[:, sk.channel_names.index("/".join(ch))] = v
    pose = m.with_values(values)
    body = build_model(sk)
    fixed, info = repair(pose, body, footskate=False, progress=False)
    assert info["before"]["self_penetration_max_mm"] > 20
    assert info["after"]["self_penetration_max_mm"] <= 0.5 * info["before"]["self_penetration_max_mm"]
    changed = np.flatnonzero(np.abs(fixed.values - pose.values).max(axis=0) > 1e-9)
    names = {sk.channel_names[c].split("/")[0] for c in changed}
    assert names <= {"LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand"}  # that arm only


def test_feet_that_slide_on_the_floor_are_held():
    """Feet that shuffle over the floor faster than a step (the demo dance with its whole body
    swept sideways at up to 0.94 m/s) are contacts (low feet), and a contact run as long as a
    plant is held still however it slides: GMD's skate ratio falls with the plain repair, and
    lock_sliding (which also holds runs low by the world floor alone) does no worse."""
    planted = hhtsim.demo_motion(seconds=6.0)
    body = build_model(planted.skeleton, reference=planted)
    sk = planted.skeleton
    values = np.array(planted.values)
    values[:, sk.position_columns[sk.moving_roots[0]][0]] += 10.0 * np.sin(2 * np.pi * 1.5 * planted.times_s)
    m = planted.with_values(values)
    _, info_plain = repair(m, body, self_penetration=False, dynamics=False, progress=False)
    _, info_lock = repair(m, body, self_penetration=False, lock_sliding=True, dynamics=False,
                          progress=False)
    before = info_plain["before"]["skate_ratio"]
    assert before > 0.5
    assert info_plain["after"]["skate_ratio"] < 0.2 * before
    assert info_lock["after"]["skate_ratio"] <= info_plain["after"]["skate_ratio"] + 0.05


def test_smoothstep_blend_interpolates_across_a_short_gap():
    active = np.array([1, 1, 0, 0, 1, 1], bool)
    values = np.where(active, 2.0, 0.0)[:, None]
    out = smoothstep_blend(values, active, width=5)[:, 0]
    assert np.all(out <= 2.0 + 1e-12) and np.all(out[2:4] > 1.9)  # no double counting


def _direct_peaks(motion, order):
    """Peak (99.9th percentile over frames) of each joint's |d^order p / dt^order|, m/s^order,
    straight from the file-frame positions (a fixed rotation to the world keeps the norms)."""
    from hhtsim.motion.kinematics import global_transforms

    p = global_transforms(motion)[1] * motion.skeleton.length_unit_m
    mag = np.linalg.norm(np.diff(p, n=order, axis=0), axis=2) * motion.fps ** order
    return np.percentile(mag, 99.9, axis=0), np.percentile(mag.max(axis=1), 99.9)


@pytest.fixture(scope="module")
def lowered_demo():
    from hhtsim.motion.demo import demo_motion
    from hhtsim.physics.artefacts import shift_floor

    m = shift_floor(demo_motion(4.0, bpm=120, fps=30, seed=3), -0.05)
    fixed, info = repair(m, progress=False, self_penetration=False, dynamics=False)
    return m.replace(skeleton=fixed.skeleton), fixed, info


def test_repair_reports_displacement_and_smoothness(lowered_demo):
    from hhtsim.io.jsonio import dumps
    from hhtsim.physics.anatomy import anatomy

    m, fixed, info = lowered_demo
    d, s = info["displacement"], info["smoothness"]
    names = m.skeleton.joint_names
    # displacement: world positions against the input's
    from hhtsim.motion.kinematics import global_transforms

    pb = global_transforms(m)[1] * m.skeleton.length_unit_m
    pa = global_transforms(fixed)[1] * m.skeleton.length_unit_m
    per = np.linalg.norm(pa - pb, axis=2).max(axis=0) * 1000
    np.testing.assert_allclose([d["per_joint_max_mm"][n] for n in names], per, rtol=1e-9, atol=1e-9)
    assert d["max_mm"] > 10.0  # the body was lowered 5 cm into the floor: it comes up
    assert d["upper_body_max_mm"] < 1.0  # the footskate cleanup leaves the upper body alone
    for key, order in (("acceleration_m_s2", 2), ("jerk_m_s3", 3)):
        (jb, ob), (ja, oa) = _direct_peaks(m, order), _direct_peaks(fixed, order)
        assert np.isfinite(s[key]["ratio"])
        np.testing.assert_allclose([s[key]["before"], s[key]["after"], s[key]["ratio"]],
                                   [ob, oa, oa / ob], rtol=1e-9)
        np.testing.assert_allclose([s[key]["per_joint"][n]["ratio"] for n in names
                                    if jb[names.index(n)] > 0],
                                   (ja / jb)[jb > 0], rtol=1e-9)
    # knee angular speed, from the angle between thigh and shank
    legs = anatomy(m.skeleton).legs
    peaks = []
    for motion, p in ((m, pb), (fixed, pa)):
        speeds = []
        for leg in legs.values():
            u, v = p[:, leg.hip] - p[:, leg.knee], p[:, leg.ankle] - p[:, leg.knee]
            ang = np.degrees(np.arccos(np.clip(np.sum(u * v, axis=1) / np.linalg.norm(u, axis=1)
                                               / np.linalg.norm(v, axis=1), -1, 1)))
            speeds.append(np.abs(np.diff(ang)) * motion.fps)
        peaks.append(np.percentile(np.max(speeds, axis=0), 99.9))
    k = s["knee_speed_deg_s"]
    np.testing.assert_allclose([k["before"], k["after"], k["ratio"]],
                               [peaks[0], peaks[1], peaks[1] / peaks[0]], rtol=1e-6)
    assert "NaN" not in dumps({"d": d, "s": s})  # strict JSON


def test_an_unchanged_clip_reports_no_change():
    from hhtsim.motion.demo import demo_motion
    from hhtsim.physics.change import format_change, motion_change

    m = demo_motion(2.0, fps=30, seed=1)
    c = motion_change(m, m)
    d, s = c["displacement"], c["smoothness"]
    assert d["max_mm"] == 0.0 and d["upper_body_max_mm"] == 0.0 and d["upper_body_mean_mm"] == 0.0
    assert set(d["per_joint_max_mm"].values()) == {0.0}
    for key in ("acceleration_m_s2", "jerk_m_s3", "knee_speed_deg_s"):
        assert s[key]["ratio"] == 1.0
        assert {v["ratio"] for v in s[key]["per_joint"].values()} == {1.0}  # 0/0 too
    assert "x1.00" in format_change(c)
