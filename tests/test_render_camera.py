"""Cameras: every view frames the body, follow is smooth, directions follow the dancer."""

from __future__ import annotations

import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.render.camera import VIEWS, camera_path, facing_direction, look_at


def _walk(n=120, fps=60.0, rng=None):
    """A 1.7 m 'dancer' of 12 points walking 2 m along +x with a bounce and jitter."""
    rng = rng or np.random.default_rng(0)
    t = np.arange(n) / fps
    root = np.stack([2.0 * t / t[-1], 0.1 * np.sin(4 * t), 0.95 + 0.03 * np.sin(12 * t)], 1)
    root += rng.normal(0, 0.01, root.shape)  # step-to-step shake the follow view must not copy
    body = np.array([[0, 0, z] for z in np.linspace(-0.9, 0.7, 8)] +
                    [[0.25, 0, 0.4], [-0.25, 0, 0.4], [0.1, 0, -0.9], [-0.1, 0, -0.9]])
    return root[:, None, :] + body[None], root


def _project(pose, yfov_deg, aspect, pts):
    """Normalised device x, y in [-1, 1] of world points seen by a camera pose."""
    cam = (pts - pose[:3, 3]) @ pose[:3, :3]  # camera axes: x right, y up, -z forward
    tan_y = np.tan(np.radians(yfov_deg) / 2)
    x = cam[:, 0] / (-cam[:, 2] * tan_y * aspect)
    y = cam[:, 1] / (-cam[:, 2] * tan_y)
    return x, y, cam[:, 2]


@pytest.mark.parametrize("view", list(VIEWS))
def test_every_view_keeps_the_whole_body_in_the_picture(view):
    pts, root = _walk()
    rad = np.full(pts.shape[1], 0.05)
    aspect = 4 / 3
    cam = camera_path(view, pts, rad, root, fps=60.0, aspect=aspect, facing=(0.0, -1.0, 0.0))
    assert cam.eye.shape == (len(pts), 3) and cam.target.shape == (len(pts), 3)
    worst = 0.0
    for k in range(0, len(pts), 7):
        x, y, z = _project(cam.pose(k), cam.yfov_deg, aspect, pts[k])
        assert np.all(z < 0), "points behind the camera"
        worst = max(worst, np.abs(x).max(), np.abs(y).max())
    assert worst < 1.0
    assert worst > 0.5, "the body should fill a good part of the picture"


def test_follow_tracks_the_root_smoothly_and_fixed_views_hold_still():
    pts, root = _walk()
    rad = np.full(pts.shape[1], 0.05)
    follow = camera_path("follow", pts, rad, root, fps=60.0, aspect=1.0)
    jerk_root = np.abs(np.diff(root, 2, axis=0)).mean()
    jerk_cam = np.abs(np.diff(follow.target, 2, axis=0)).mean()
    assert jerk_cam < 0.2 * jerk_root
    assert follow.target[-1, 0] - follow.target[0, 0] > 1.5  # it went along
    fixed = camera_path("fixed", pts, rad, root, fps=60.0, aspect=1.0)
    assert np.ptp(fixed.eye, axis=0).max() == 0.0


def test_named_views_look_from_the_front_side_and_top():
    pts, root = _walk(n=10)
    rad = np.full(pts.shape[1], 0.05)
    facing = np.array([0.0, -1.0, 0.0])
    def back(view):
        c = camera_path(view, pts, rad, root, fps=60.0, aspect=1.0, facing=facing)
        d = c.eye[0] - c.target[0]
        return d / np.linalg.norm(d)
    assert back("front") @ facing > 0.95
    assert abs(back("side") @ facing) < 0.05
    assert back("top")[2] > 0.99


def test_facing_from_left_and_right_points():
    left = np.array([[0.1, 0.0, 1.0]] * 5)
    right = np.array([[-0.1, 0.0, 1.0]] * 5)
    np.testing.assert_allclose(facing_direction(left, right), [0.0, -1.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(facing_direction(right, left), [0.0, 1.0, 0.0], atol=1e-12)


def test_look_at_is_a_rigid_pose_looking_at_the_target():
    pose = look_at((2.0, -3.0, 1.5), (0.0, 0.0, 1.0))
    R = pose[:3, :3]
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    fwd = -R[:, 2]
    np.testing.assert_allclose(fwd, -np.array([2.0, -3.0, 0.5]) / np.linalg.norm([2.0, -3.0, 0.5]))
    assert R[2, 1] > 0  # up stays up


def test_bad_views_and_shapes_are_clear():
    pts, root = _walk(n=5)
    with pytest.raises(ParameterError, match="unknown view 'sky'.*follow"):
        camera_path("sky", pts, np.zeros(pts.shape[1]), root, fps=60.0, aspect=1.0)
    with pytest.raises(ParameterError, match="expected"):
        camera_path("follow", pts[0], np.zeros(pts.shape[1]), root, fps=60.0, aspect=1.0)
    with pytest.raises(ParameterError, match="fps"):
        camera_path("follow", pts, np.zeros(pts.shape[1]), root, fps=0.0, aspect=1.0)
