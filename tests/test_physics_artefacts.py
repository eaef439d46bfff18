"""Artefact injection (hhtsim.physics.artefacts): each artefact has exactly the size asked for."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.motion.demo import demo_motion
from hhtsim.motion.kinematics import forward_kinematics
from hhtsim.physics import artefacts as A

CORPUS = Path(__file__).resolve().parents[1].parent / "shared" / "corpus"
CLIP = CORPUS / "bandai2" / "wave-right-hand_active_001.bvh"


@pytest.fixture(scope="module")
def demo():
    return demo_motion(4.0, bpm=120, fps=30, seed=3)


@pytest.fixture(scope="module")
def real():
    if not CLIP.is_file():
        pytest.skip(f"{CLIP} not found: the corpus clip tests need ../shared/corpus")
    from hhtsim.physics.check import humanoid_for

    m = hhtsim.drop_rest_frame(hhtsim.read_bvh(CLIP))
    return m, humanoid_for(m)


def _max_contact(motion, humanoid, geoms_a, geoms_b):
    """Deepest hand/forearm-vs-torso (etc.) contact of a replay, read off replay.contacts."""
    from hhtsim.physics.replay import replay

    c = replay(motion, humanoid, progress=False).contacts
    a, b = np.asarray(geoms_a), np.asarray(geoms_b)
    pair = (np.isin(c.geom1, a) & np.isin(c.geom2, b)) | (np.isin(c.geom1, b) & np.isin(c.geom2, a))
    depth = np.zeros(motion.n_frames)
    np.maximum.at(depth, c.frame[pair & (c.dist_m < 0)], -c.dist_m[pair & (c.dist_m < 0)])
    return depth


@pytest.mark.parametrize("offset", [-0.05, -0.01, 0.02])
def test_shift_floor_moves_every_joint_by_the_offset(demo, offset):
    before = demo.values.copy()
    out = A.shift_floor(demo, offset)
    d = forward_kinematics(out, end_sites=True) - forward_kinematics(demo, end_sites=True)
    np.testing.assert_allclose(d[..., 2], offset, atol=1e-9)
    np.testing.assert_allclose(d[..., :2], 0.0, atol=1e-9)
    assert np.array_equal(demo.values, before)
    assert out.meta["artefact"]["kind"] == "shift_floor"


def test_shift_floor_on_a_bandai_clip(real):
    m, _ = real  # position channels replace OFFSET, placeholder root, Y up, centimetres
    d = forward_kinematics(A.shift_floor(m, -0.02)) - forward_kinematics(m)
    np.testing.assert_allclose(d[..., 2], -0.02, atol=1e-9)
    np.testing.assert_allclose(d[..., :2], 0.0, atol=1e-9)


def test_drift_only_while_planted_at_the_stated_rate(demo):
    before = demo.values.copy()
    # strict plant detection: the demo always stands on one foot at the defaults
    kw = dict(height_m=0.004, speed_m_s=0.05)
    out = A.drift_root(demo, 4.0, direction=(1.0, 0.0), **kw)
    planted = np.zeros(demo.n_frames, dtype=bool)
    for down in A.foot_plants(demo, **kw).values():
        planted |= down
    assert 0 < planted.sum() < demo.n_frames
    d = (forward_kinematics(out) - forward_kinematics(demo))[:, 0]  # the root joint, metres
    step = np.diff(d, axis=0)
    expected = 4.0e-3 * 30.0 / demo.fps  # 4 mm per frame at 30 fps
    np.testing.assert_allclose(step[:, 0], np.where(planted[1:], expected, 0.0), atol=1e-12)
    np.testing.assert_allclose(step[:, 1:], 0.0, atol=1e-12)
    assert out.meta["artefact"]["frames"] == (np.flatnonzero(planted[1:]) + 1).tolist()
    # every joint follows the root (planted feet slide)
    every = forward_kinematics(out) - forward_kinematics(demo)
    np.testing.assert_allclose(every, np.broadcast_to(every[:, :1], every.shape), atol=1e-9)
    assert np.array_equal(demo.values, before)


def test_drift_while_the_gate_sees_a_foot_down(demo):
    """With a humanoid, "a foot is down" is the gate's own label (sole height, any speed), so
    every frame the gate judges as a contact carries the drift."""
    from hhtsim.physics import check_motion
    from hhtsim.physics.mjcf import build_model

    body = build_model(demo.skeleton, reference=demo)
    down = A.feet_down(demo, body)
    rep = check_motion(demo, body, progress=False)
    assert np.array_equal(down, rep.series["contact_left"] | rep.series["contact_right"])
    assert 0 < down.sum()
    out = A.drift_root(demo, 3.0, direction=(0.0, 1.0), humanoid=body)
    assert out.meta["artefact"]["frames"] == (np.flatnonzero(down[1:]) + 1).tolist()
    step = np.diff((forward_kinematics(out) - forward_kinematics(demo))[:, 0], axis=0)
    np.testing.assert_allclose(step[:, 1], np.where(down[1:], 3.0e-3 * 30.0 / demo.fps, 0.0), atol=1e-12)


def test_drift_scales_with_the_frame_rate():
    m = demo_motion(3.0, fps=60, seed=1)
    out = A.drift_root(m, 2.0, seed=5)
    info = out.meta["artefact"]
    assert info["step_mm"] == pytest.approx(1.0)  # 2 mm/frame at 30 fps = 1 mm/frame at 60
    assert info["total_m"] == pytest.approx(1e-3 * len(info["frames"]))
    assert out.meta["artefact"]["direction"] == A.drift_root(m, 2.0, seed=5).meta["artefact"]["direction"]


def test_leg_jitter_amplitude_is_exact_on_the_leg_channels(demo):
    before = demo.values.copy()
    out = A.leg_jitter(demo, 2.0)
    info = out.meta["artefact"]
    diff = out.values - demo.values
    cols = info["columns"]
    assert set(info["joints"]) == {"LeftUpLeg", "LeftLeg", "LeftFoot", "RightUpLeg", "RightLeg", "RightFoot"}
    assert len(cols) == 18
    others = np.setdiff1d(np.arange(demo.skeleton.n_channels), cols)
    assert np.all(diff[:, others] == 0)
    t = demo.times_s
    basis = np.stack([np.sin(2 * np.pi * 5.0 * t), np.cos(2 * np.pi * 5.0 * t)], axis=1)
    coef, *_ = np.linalg.lstsq(basis, diff[:, cols], rcond=None)
    np.testing.assert_allclose(np.hypot(*coef), 2.0, rtol=1e-9)
    np.testing.assert_allclose(basis @ coef, diff[:, cols], atol=1e-9)  # a pure 5 Hz sinusoid
    assert np.array_equal(demo.values, before)


@pytest.mark.parametrize("depth", [0.02, 0.06])
def test_hand_into_chest_depth_measured_by_mujoco(demo, depth):
    from hhtsim.physics.mjcf import build_model

    body = build_model(demo.skeleton, reference=demo)
    before = demo.values.copy()
    out = A.hand_into_chest(demo, depth, 0.5, humanoid=body)
    a, b = out.meta["artefact"]["window"]
    arm = A.limb_chains(demo)["right_arm"]
    limb = A.part_geoms(body, demo.skeleton.descendants(arm[1]))
    torso = body.geom_ids([n for n, p in body.geom_parts.items() if p == "torso"])
    pen = _max_contact(out, body, limb, torso)
    assert pen[a:b + 1].max() == pytest.approx(depth, rel=0.15)
    assert pen[a:b + 1].min() == pytest.approx(depth, rel=0.15)
    assert _max_contact(demo, body, limb, torso)[a:b + 1].max() == 0  # clean there before
    first, last = out.meta["artefact"]["frames"]
    changed = np.flatnonzero(np.any(out.values != demo.values, axis=1))
    assert changed.min() >= first and changed.max() <= last
    assert np.array_equal(demo.values, before)


def test_hand_into_chest_on_a_corpus_clip(real):
    m, body = real
    out = A.hand_into_chest(m, 0.04, 1.0, side="left", humanoid=body)
    a, b = out.meta["artefact"]["window"]
    arm = A.limb_chains(m)["left_arm"]
    limb = A.part_geoms(body, m.skeleton.descendants(arm[1]))
    torso = body.geom_ids([n for n, p in body.geom_parts.items() if p == "torso"])
    pen = _max_contact(out, body, limb, torso)[a:b + 1]
    assert pen.max() == pytest.approx(0.04, rel=0.15)
    assert pen.min() == pytest.approx(0.04, rel=0.15)


@pytest.mark.parametrize("kind", ["forearms", "shins"])
def test_limb_crossings_reach_the_stated_depth(real, kind):
    m, body = real
    chains = A.limb_chains(m)
    sk = m.skeleton
    if kind == "forearms":
        out = A.forearms_through_each_other(m, 0.5, depth_m=0.03, humanoid=body)
        ga = A.part_geoms(body, sk.descendants(chains["right_arm"][1]))
        gb = A.part_geoms(body, sk.descendants(chains["left_arm"][1]))
    else:
        out = A.shin_through_shin(m, 0.5, depth_m=0.03, humanoid=body)
        ga = A.part_geoms(body, sk.descendants(chains["right_leg"][1]))
        left = chains["left_leg"]
        gb = A.part_geoms(body, sorted(set(sk.descendants(left[1])) - set(sk.descendants(left[2]))))
    info = out.meta["artefact"]
    a, b = info["window"]
    pen = _max_contact(out, body, ga, gb)[a:b + 1]
    assert pen.max() == pytest.approx(0.03, rel=0.15)
    # where a limb cannot reach the depth in every frame (a Bandai shin against the other, on
    # the anatomically sized capsules), the injection says so: gate_power counts it apart
    assert info["measured_min_mm"] == pytest.approx(1000 * pen.min(), abs=0.5)
    assert info["measured_max_mm"] == pytest.approx(1000 * pen.max(), abs=0.5)
    if kind == "forearms":
        assert pen.min() == pytest.approx(0.03, rel=0.15)


def test_deterministic_and_bad_parameters(demo):
    a = A.hand_into_chest(demo, 0.03, 0.3)
    b = A.hand_into_chest(demo, 0.03, 0.3)
    assert np.array_equal(a.values, b.values)
    with pytest.raises(ParameterError, match="duration_s"):
        A.hand_into_chest(demo, 0.03, 10.0)
    with pytest.raises(ParameterError, match="start_s"):
        A.hand_into_chest(demo, 0.03, 0.5, start_s=3.9)
    with pytest.raises(ParameterError, match="side"):
        A.hand_into_chest(demo, 0.03, 0.5, side="middle")
    with pytest.raises(ParameterError, match="depth_m"):
        A.hand_into_chest(demo, -0.01, 0.5)
    with pytest.raises(ParameterError, match="offset_m"):
        A.shift_floor(demo, float("nan"))
    with pytest.raises(ParameterError, match="direction"):
        A.drift_root(demo, 1.0, direction=(0.0, 0.0))
