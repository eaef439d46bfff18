"""The soft two-bone IK: an input pose is reproduced exactly (straight knees stay straight),
the knee angle is a C1 function of the target distance near full extension, bones keep their
lengths."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.motion.ik import SOFT_IK_FRACTION, soft_reach, two_bone_ik

L1, L2 = 0.45, 0.43  # unequal bones: the general case


def _leg(flexion_deg: float, n: int = 1):
    """(hip, knee, ankle, toe_dir), each (n, 3): a leg hanging from the origin with the knee
    bent forwards (+y) by ``flexion_deg`` (0 = straight)."""
    th = np.radians(flexion_deg)
    # thigh tilted forwards by a, shank back so the knee angle is th
    a = np.arctan2(L2 * np.sin(th), L1 + L2 * np.cos(th))
    hip = np.zeros(3)
    knee = hip + L1 * np.array([0.0, np.sin(a), -np.cos(a)])
    ankle = knee + L2 * np.array([0.0, np.sin(a - th), -np.cos(a - th)])
    rep = (lambda x: np.tile(x, (n, 1)))
    return rep(hip), rep(knee), rep(ankle), rep([0.0, 1.0, 0.0])


def _solve(hip, knee, ankle, target, toe, **kw):
    """New knee and ankle positions after the IK."""
    dK, dH = two_bone_ik(hip, knee, ankle, target, toe, **kw)
    new_knee = hip + np.einsum("nab,nb->na", dH, knee - hip)
    new_ankle = new_knee + np.einsum("nab,nbc,nc->na", dH, dK, ankle - knee)
    return new_knee, new_ankle


def _flexion_deg(hip, knee, ankle):
    u, v = hip - knee, ankle - knee
    return 180.0 - np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.sum(u * v, axis=1)))


@pytest.mark.parametrize("flexion", [0.0, 5.0, 11.0])
def test_the_input_pose_is_reproduced_exactly(flexion):
    hip, knee, ankle, toe = _leg(flexion)
    assert _flexion_deg(hip, knee, ankle)[0] == pytest.approx(flexion, abs=1e-9)
    dK, dH = two_bone_ik(hip, knee, ankle, ankle.copy(), toe)
    np.testing.assert_allclose(dK, np.eye(3)[None], atol=1e-12)
    np.testing.assert_allclose(dH, np.eye(3)[None], atol=1e-12)
    new_knee, new_ankle = _solve(hip, knee, ankle, ankle.copy(), toe)
    np.testing.assert_allclose(new_ankle, ankle, atol=1e-12)
    np.testing.assert_allclose(_flexion_deg(hip, new_knee, new_ankle), flexion, atol=1e-6)


def _sweep(flexion, softness=SOFT_IK_FRACTION, step_m=5e-5):
    """Targets along the input's hip-ankle line from 0.9 to 1.3 leg lengths."""
    d = np.arange(0.9, 1.3, step_m / (L1 + L2)) * (L1 + L2)
    hip, knee, ankle, toe = _leg(flexion, len(d))
    axis = (ankle - hip) / np.linalg.norm(ankle - hip, axis=1, keepdims=True)
    target = hip + axis * d[:, None]
    new_knee, new_ankle = _solve(hip, knee, ankle, target, toe, softness=softness)
    return d, hip, new_knee, new_ankle, target


@pytest.mark.parametrize("flexion", [5.0, 30.0])
def test_the_knee_angle_is_smooth_in_the_target_distance(flexion):
    d, hip, knee, ankle, _t = _sweep(flexion)
    theta = _flexion_deg(hip, knee, ankle)
    step_mm = (d[1] - d[0]) * 1000
    slope = np.diff(theta) / step_mm  # deg per mm of target distance
    # no jump: at most ~3 deg per mm (the steepest is a 5-degree knee at its own extension,
    # about 4 / (L theta) rad/m), and the slope itself changes by little between samples (C1;
    # the 5-degree knee eases to straight over the 0.8 mm it has left, hence the 0.25)
    assert np.abs(np.diff(theta)).max() < 3.5 * step_mm
    assert np.abs(slope).max() < 3.5
    assert np.abs(np.diff(slope)).max() < 0.25
    # the knee straightens monotonically towards, never to, 0 as the target moves away
    assert np.all(np.diff(theta) <= 1e-9) and theta[-1] >= 0.0


def test_a_hard_limit_fails_the_smoothness_bound():
    # what the soft limit is for: with softness 0 the knee snaps straight at full reach
    d, hip, knee, ankle, _t = _sweep(30.0, softness=0.0)
    theta = _flexion_deg(hip, knee, ankle)
    slope = np.diff(theta) / ((d[1] - d[0]) * 1000)
    assert np.abs(slope).max() > 10.0 and np.abs(np.diff(slope)).max() > 5.0


@pytest.mark.parametrize("flexion", [0.0, 30.0])
def test_bones_keep_their_lengths_and_the_ankle_points_at_the_target(flexion):
    d, hip, knee, ankle, target = _sweep(flexion)
    np.testing.assert_allclose(np.linalg.norm(knee - hip, axis=1), L1, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(ankle - knee, axis=1), L2, atol=1e-12)
    reach = np.linalg.norm(ankle - hip, axis=1)
    assert np.all(reach <= L1 + L2 + 1e-12)
    # within reach the ankle is on the target; beyond, on the line to it
    near = d <= (1 - SOFT_IK_FRACTION) * (L1 + L2)
    np.testing.assert_allclose(ankle[near], target[near], atol=1e-9)
    cos = np.sum((ankle - hip) * (target - hip), axis=1) / (reach * d)
    np.testing.assert_allclose(cos, 1.0, atol=1e-12)


def test_a_straight_leg_stays_straight_when_asked_to_reach_further():
    d, hip, knee, ankle, _t = _sweep(0.0)
    far = d >= L1 + L2
    np.testing.assert_allclose(_flexion_deg(hip, knee, ankle)[far], 0.0, atol=1e-6)


def test_soft_reach_is_c1_and_bounded():
    L = np.ones(4001)
    d = np.linspace(0.95, 1.2, len(L))
    s = 0.02
    out = soft_reach(d, np.full_like(d, 0.9), L, s)
    assert np.all(out <= 1.0) and np.all(np.diff(out) > 0)
    np.testing.assert_array_equal(out[d <= 1 - s], d[d <= 1 - s])
    np.testing.assert_allclose(out[d > 1 - s], 1 - s * np.exp(-(d[d > 1 - s] - (1 - s)) / s))
    slope = np.diff(out) / np.diff(d)
    assert slope.max() <= 1.0 + 1e-9 and np.abs(np.diff(slope)).max() < 0.01
    # a limb already in the soft zone starts it where it is
    np.testing.assert_allclose(soft_reach(np.array([0.995]), np.array([0.995]), np.array([1.0]), s), 0.995)
    for bad in (-0.1, 1.0, float("nan")):
        with pytest.raises(ParameterError):
            soft_reach(d, d, L, bad)


def test_a_straightening_knee_keeps_bending_in_its_own_plane_over_frames():
    # a knee bending in a plane turned 30 degrees out from where the toes point (a turned-out
    # leg), straightening to exactly straight over the frames, each asked to reach 3 cm closer:
    # frame by frame, the straight frames would bend in the toes' plane (the knee swinging
    # sideways by 30 degrees between two frames); in sequence they keep the plane they had
    from scipy.spatial.transform import Rotation

    turn = Rotation.from_euler("z", 30.0, degrees=True).as_matrix()
    legs = [_leg(f) for f in (12.0, 8.0, 3.0, 1.0, 0.0, 0.0)]
    hip, knee, ankle = (np.stack([leg[i][0] for leg in legs]) @ turn.T for i in range(3))
    toe = np.tile([0.0, 1.0, 0.0], (len(legs), 1))
    target = hip + (ankle - hip) * (1.0 - 0.03 / np.linalg.norm(ankle - hip, axis=1, keepdims=True))

    def plane(new_knee, new_ankle):
        n = np.cross(hip - new_knee, new_ankle - new_knee)
        return n / np.linalg.norm(n, axis=1, keepdims=True)

    k_seq, a_seq = _solve(hip, knee, ankle, target, toe, sequential=True)
    k_one, a_one = _solve(hip, knee, ankle, target, toe)
    np.testing.assert_allclose(a_seq, target, atol=2e-4)  # the reach as asked, in either
    np.testing.assert_allclose(a_one, target, atol=2e-4)
    own = plane(k_seq, a_seq)[0]
    swing_seq = np.degrees(np.arccos(np.clip(plane(k_seq, a_seq) @ own, -1, 1)))
    swing_one = np.degrees(np.arccos(np.clip(plane(k_one, a_one) @ own, -1, 1)))
    assert swing_seq.max() < 2.0
    assert swing_one[-2:].min() > 25.0
