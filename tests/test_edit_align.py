"""Alignment: time maps, beat warps, cross-fades, loops, root placement on the floor."""

from __future__ import annotations

import numpy as np
import pytest

import hhtsim
from hhtsim.edit.align import (
    beat_time_map,
    crossfade,
    dropped_anchors_warning,
    ground_transform,
    heading_rad,
    loop,
    place_root,
    raised_cosine,
    stretch_time_map,
)
from hhtsim.errors import ParameterError
from hhtsim.motion.ops import sample_at

FK = hhtsim.forward_kinematics


@pytest.fixture(scope="module")
def dance():
    return hhtsim.demo_motion(6.0, bpm=120, fps=30, seed=1)


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def test_ground_transform_is_a_rigid_motion_on_the_floor(dance):
    out = ground_transform(dance, 0.7, [0.5, -0.2], [1.0, 2.0])
    p0, p1 = FK(dance, end_sites=True), FK(out, end_sites=True)
    pivot = np.array([0.5, -0.2, 0.0])
    want = (p0 - pivot) @ _rz(0.7).T + pivot + [1.0, 2.0, 0.0]
    assert np.abs(p1 - want).max() < 1e-9
    assert out.skeleton == dance.skeleton and np.array_equal(dance.values, hhtsim.demo_motion(6.0, bpm=120, fps=30, seed=1).values)
    np.testing.assert_allclose(heading_rad(out, "Hips"), heading_rad(dance, "Hips") + 0.7, atol=1e-9)


def test_ground_transform_of_a_z_up_placeholder_rooted_rig():
    m = hhtsim.demo_motion(2.0, fps=30)
    sk = m.skeleton
    # Bandai-like: a 6-channel placeholder root holding a Hips that carries the translation
    from hhtsim.motion.skeleton import Skeleton

    root = ("Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation")
    sk2 = Skeleton(("Root",) + sk.joint_names, np.concatenate([[-1], sk.parents + 1]),
                   np.vstack([[0.0, 0.0, 0.0], sk.offsets]), (root,) + sk.channels,
                   sk.end_site_parents + 1, sk.end_site_offsets, length_unit_m=0.01)
    m2 = hhtsim.Motion(sk2, np.hstack([np.zeros((m.n_frames, 6)), m.values]), m.fps)
    out = ground_transform(m2, -1.2, [0.0, 0.0], [0.3, 0.0])
    want = FK(m2) @ _rz(-1.2).T + [0.3, 0.0, 0.0]
    assert np.abs(FK(out) - want).max() < 1e-9


def test_place_root_matches_start_position_and_facing(dance):
    ref = ground_transform(hhtsim.demo_motion(6.0, bpm=100, fps=30, seed=3), 2.5, [0, 0], [3.0, -1.0])
    placed, info = place_root(dance, ref, "Hips", "start")
    hip = dance.skeleton.index("Hips")
    assert np.abs(FK(placed)[0, hip, :2] - FK(ref)[0, hip, :2]).max() < 1e-9
    d = (heading_rad(placed, hip)[0] - heading_rad(ref, hip)[0]) % (2 * np.pi)
    assert min(d, 2 * np.pi - d) < 1e-9
    assert set(info) == {"turn_deg", "shift_m"}
    # heights are untouched
    assert np.abs(FK(placed)[..., 2] - FK(dance)[..., 2]).max() < 1e-9
    mean_placed, _ = place_root(dance, ref, "Hips", "mean")
    assert np.abs(FK(mean_placed)[:, hip, :2].mean(0) - FK(ref)[:, hip, :2].mean(0)).max() < 1e-9


def test_beat_time_map_puts_beats_on_the_reference_beats():
    ref = np.arange(10) * 0.5 + 0.2  # 120 BPM from 0.2 s
    src = np.arange(12) * 0.45 + 0.1  # 133 BPM from 0.1 s
    t, info = beat_time_map(ref, src, ref)
    np.testing.assert_allclose(t, src[:10], atol=1e-12)
    assert info["n_pairs"] == 10 and info["mean_speed"] == pytest.approx(0.9)
    tau = np.array([0.0, 10.0])  # outside the pairs: the mean tempo ratio
    out, _ = beat_time_map(tau, src, ref)
    assert out[0] == pytest.approx(0.1 - 0.2 * 0.9) and out[1] == pytest.approx(src[9] + (10.0 - ref[9]) * 0.9)
    assert info["pairing"] == "1:1" and info["n_dropped"] == 0
    with pytest.raises(ParameterError, match="at least 2 beats"):
        beat_time_map(ref, src[:1], ref)
    with pytest.raises(ParameterError, match="max_stretch"):
        beat_time_map(ref, np.arange(12) * 0.35, ref, max_stretch=1.2)  # 0.7x, or 1.4x at every 2nd


def test_many_dropped_anchors_give_a_warning():
    ref = np.arange(20) * 0.5
    _, clean = beat_time_map(ref, ref * 1.1, ref)
    assert clean["n_dropped"] == 0 and clean["dropped_fraction"] == 0.0
    assert dropped_anchors_warning(clean) is None
    # every third source beat a third of a beat late: too many pairs are dropped to follow the beats
    src = ref + np.where(np.arange(20) % 3 == 1, 0.17, 0.0)
    _, info = beat_time_map(ref, src, ref, max_stretch=1.2)
    assert info["dropped_fraction"] == pytest.approx(info["n_dropped"] / (info["n_dropped"] + info["n_pairs"]))
    assert info["dropped_fraction"] > 0.25
    msg = dropped_anchors_warning(info, "the warp of b onto a")
    assert msg.startswith("the warp of b onto a dropped") and f"{info['n_dropped']} of 20" in msg
    assert dropped_anchors_warning({"n_pairs": 3, "n_dropped": 1}) is None  # exactly a quarter


def test_beat_time_map_folds_an_octave_and_drops_a_jittered_beat():
    ref = np.arange(16) * 0.5  # 120 BPM
    double = np.arange(32) * 0.25 + 0.1  # a tracker at double tempo: every second beat is paired
    t, info = beat_time_map(ref, double, ref)
    assert info["pairing"] == "every 2nd source beat" and info["mean_speed"] == pytest.approx(1.0)
    np.testing.assert_allclose(t, double[::2][:16], atol=1e-12)
    # one beat 0.2 s late and one missing: a warp through them would change the speed by 2.3x
    # and 2x; those pairs are dropped as anchors and every other beat still lands on its pair
    src = np.arange(20) * 0.45
    src[5] += 0.2
    src = np.delete(src, 12)
    t, info = beat_time_map(ref, src, ref, max_stretch=1.6)
    assert 1 <= info["n_dropped"] <= 8 and info["speed_max"] <= 1.6 and info["speed_min"] >= 1 / 1.6
    assert np.all(np.diff(t) > 0)
    on_beat = np.isclose(t[:, None], src[None, :], atol=1e-9).any(axis=1)
    assert on_beat.sum() >= 16 - info["n_dropped"]


def test_stretch_and_sample_at(dance):
    t = stretch_time_map(60, 30.0, 4.0, 2.0)
    assert t[1] == pytest.approx(2.0 / 30.0)
    fast = sample_at(dance, t, 30.0)
    np.testing.assert_allclose(FK(fast)[::2], FK(dance)[: 120 : 4], atol=1e-9)


def test_crossfade_ends_and_raised_cosine(dance):
    a = dance.with_values(dance.values[:30])
    b = dance.with_values(dance.values[60:90])
    np.testing.assert_allclose(FK(a.with_values(crossfade(a, b, np.zeros(30)))), FK(a), atol=1e-9)
    np.testing.assert_allclose(FK(a.with_values(crossfade(a, b, np.ones(30)))), FK(b), atol=1e-9)
    w = raised_cosine(9)
    assert 0 < w[0] < w[-1] < 1 and np.all(np.diff(w) > 0)
    assert w[4] == pytest.approx(0.5) and w[0] == pytest.approx(1 - w[-1])


def test_loop_continues_where_the_last_repetition_ended(dance):
    out = loop(dance, 500, joint="Hips", crossfade_s=0.5)
    assert out.n_frames == 500 and out.skeleton == dance.skeleton
    step = np.linalg.norm(np.diff(FK(out), axis=0), axis=-1).max()
    own = np.linalg.norm(np.diff(FK(dance), axis=0), axis=-1).max()
    assert step < 1.5 * own  # no jump at the seams
    np.testing.assert_allclose(out.values[: dance.n_frames - 15], dance.values[: dance.n_frames - 15])
    with pytest.raises(ParameterError, match="cannot loop"):
        loop(dance.with_values(dance.values[:1]), 10, joint="Hips", crossfade_s=0.0)
