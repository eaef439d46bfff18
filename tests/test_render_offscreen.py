"""Offscreen rendering: both backends draw the body inside the picture, on EGL and OSMesa,
and the process's GL resources close in an order that does not break MuJoCo under EGL."""

from __future__ import annotations

import ctypes.util
import os
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.render import offscreen
from hhtsim.render.camera import camera_path
from hhtsim.render.scene import floor_extent, geom_poses, scene_geometry

TINY = Path(__file__).parent / "fixtures" / "render_tiny.xml"
SIZE = (160, 120)


@pytest.fixture(scope="module")
def posed():
    """The tiny model in a pose, its geometry, a camera framing it, and the floor."""
    model = mujoco.MjModel.from_xml_path(str(TINY))
    data = mujoco.MjData(model)
    data.qpos[7:] = [0.2, 0.6, -0.6, 0.3, -0.4, -0.2, 0.1]
    mujoco.mj_kinematics(model, data)
    geo = scene_geometry(model)
    ids = geo.geom_ids
    poses = geom_poses(data.geom_xpos[ids], data.geom_xmat[ids])
    rgba = np.array([g.rgba for g in geo.geoms])
    pts = data.geom_xpos[ids][None]
    cam = camera_path("fixed", pts, model.geom_rbound[ids], pts[:, 0], fps=30.0,
                      aspect=SIZE[0] / SIZE[1])
    floor = (*floor_extent(pts[0, :, :2]), 0.0)
    return model, geo, poses, rgba, cam, floor


def _frame(posed, actors=True, markers=()):
    _model, _geo, poses, rgba, cam, _ = posed
    acts = (offscreen.ActorPose(0, poses, rgba),) if actors else ()
    return offscreen.FrameSpec(actors=acts, eye=cam.eye[0], target=cam.target[0],
                               yfov_deg=cam.yfov_deg, markers=tuple(markers))


def _silhouette(img, empty):
    return np.abs(img.astype(int) - empty.astype(int)).sum(axis=2) > 30


def _check_silhouette(mask):
    h, w = mask.shape
    frac = mask.mean()
    assert 0.03 < frac < 0.6, f"silhouette covers {frac:.1%} of the picture"
    ys, xs = np.nonzero(mask)
    assert ys.min() > 0 and xs.min() > 0 and ys.max() < h - 1 and xs.max() < w - 1, \
        "the silhouette touches the border"
    assert abs(xs.mean() / w - 0.5) < 0.2 and abs(ys.mean() / h - 0.5) < 0.25


@pytest.fixture(scope="module")
def pictures(posed):
    _model, geo, *_, floor = posed
    out = {}
    xml = TINY.read_text()
    for name in offscreen.BACKENDS:
        be = offscreen.open_backend(name, models=[xml], geometries=[geo], size=SIZE, floor=floor)
        try:
            out[name] = (be.render(_frame(posed)), be.render(_frame(posed, actors=False)))
        finally:
            be.close()
    return out


@pytest.mark.parametrize("backend", offscreen.BACKENDS)
def test_frames_show_the_body_inside_the_picture(pictures, backend):
    img, empty = pictures[backend]
    assert img.shape == (SIZE[1], SIZE[0], 3) and img.dtype == np.uint8
    assert img.std() > 10, "blank frame"
    _check_silhouette(_silhouette(img, empty))


def test_both_backends_see_the_same_body_from_the_same_camera(pictures):
    a = _silhouette(*pictures["pyrender"])
    b = _silhouette(*pictures["mujoco"])
    # pyrender also draws a shadow: compare the body's rows above the floor contact
    iou = (a & b).sum() / (a | b).sum()
    assert iou > 0.6, f"silhouettes overlap {iou:.2f}"


def test_colours_and_markers_reach_the_picture(posed):
    _model, geo, poses, rgba, cam, floor = posed
    be = offscreen.PyrenderBackend([geo], SIZE, floor=floor, shadows=False)
    red = rgba.copy()
    red[:] = (0.9, 0.05, 0.05, 1.0)
    img = be.render(offscreen.FrameSpec(actors=(offscreen.ActorPose(0, poses, red),),
                                        eye=cam.eye[0], target=cam.target[0]))
    reddish = (img[..., 0] > 120) & (img[..., 1] < 60) & (img[..., 2] < 60)
    assert reddish.mean() > 0.03
    mark = offscreen.Marker(pos=tuple(poses[0, :3, 3]), radius_m=0.6, rgba=(1.0, 0.55, 0.0, 1.0))
    img = be.render(_frame(posed, actors=False, markers=[mark]))
    orange = (img[..., 0] > 200) & (img[..., 1] > 100) & (img[..., 1] < 180) & (img[..., 2] < 60)
    assert orange.mean() > 0.01


def test_bad_sizes_and_backends_are_clear(posed):
    _, geo, *_ = posed
    with pytest.raises(ParameterError, match="size=0x120"):
        offscreen.PyrenderBackend([geo], (0, 120))
    with pytest.raises(ParameterError, match="unknown backend 'vulkan'"):
        offscreen.open_backend("vulkan", models=[], geometries=[geo], size=SIZE)


_SCRIPT = r"""
import sys, numpy as np, mujoco  # mujoco before hhtsim on purpose: the platform must still agree
from hhtsim.render import offscreen
from hhtsim.render.scene import scene_geometry, geom_poses
m = mujoco.MjModel.from_xml_path(sys.argv[1]); d = mujoco.MjData(m); mujoco.mj_kinematics(m, d)
geo = scene_geometry(m); ids = geo.geom_ids
spec = offscreen.FrameSpec(actors=(offscreen.ActorPose(0, geom_poses(d.geom_xpos[ids], d.geom_xmat[ids]),
                                                       np.array([g.rgba for g in geo.geoms])),),
                           eye=np.array([3.0, -3.0, 1.5]), target=np.array([0.0, 0.0, 0.9]))
xml = open(sys.argv[1]).read()
stats = []
for rnd in range(2):  # the second round runs after a full close(): contexts come back
    for name in ("mujoco", "pyrender"):
        be = offscreen.open_backend(name, models=[xml], geometries=[geo], size=(64, 48),
                                    floor=((0.0, 0.0), 5.0, 0.0))
        img = be.render(spec)
        stats.append(f"{name}:{img.std():.1f}")
    # a mujoco renderer still open while pyrender renders again: the EGL trap
    mj = offscreen.open_backend("mujoco", models=[xml], geometries=[geo], size=(64, 48))
    offscreen.open_backend("pyrender", models=[xml], geometries=[geo], size=(80, 60)).render(spec)
    stats.append(f"mujoco-after:{mj.render(spec).std():.1f}")
    offscreen.close()
print(offscreen.gl_platform(), " ".join(stats))
"""


def _run_platform(platform: str):
    env = {**os.environ, "HHTSIM_GL": platform}
    env.pop("MUJOCO_GL", None)
    env.pop("PYOPENGL_PLATFORM", None)
    res = subprocess.run([sys.executable, "-c", _SCRIPT, str(TINY)], capture_output=True,
                         text=True, env=env, timeout=120, check=False)
    assert res.returncode == 0, res.stderr[-2000:]
    assert "Exception ignored" not in res.stderr and "Traceback" not in res.stderr, res.stderr
    got, *stats = res.stdout.split()
    assert got == platform
    assert len(stats) == 6
    for s in stats:
        assert float(s.split(":")[1]) > 5, stats  # not blank


def test_egl_platform_renders_both_backends_and_closes_cleanly():
    if not ctypes.util.find_library("EGL"):
        pytest.skip("libEGL is not installed (Debian: libegl1 libegl-mesa0)")
    _run_platform("egl")


def test_osmesa_platform_renders_both_backends_and_closes_cleanly():
    if not ctypes.util.find_library("OSMesa"):
        pytest.skip("libOSMesa is not installed (Debian: libosmesa6)")
    _run_platform("osmesa")
