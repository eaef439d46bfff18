"""Scene geometry from a MuJoCo model: meshes in each geom's frame, poses, floor, shadows."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pytest

from hhtsim.errors import ParameterError
from hhtsim.render.scene import (
    LIGHTS,
    floor_extent,
    floor_mesh,
    geom_poses,
    scene_geometry,
    shadow_matrix,
)

TINY = Path(__file__).parent / "fixtures" / "render_tiny.xml"


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_path(str(TINY))


def test_every_visible_geom_but_the_floor_becomes_a_mesh(model):
    geo = scene_geometry(model)
    names = [g.name for g in geo.geoms]
    assert "floor" not in names and len(names) == model.ngeom - 1
    assert geo.floor_geom == mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    assert geo.floor_height_m == 0.0
    assert {g.kind for g in geo.geoms} == {"capsule", "sphere", "box"}
    assert list(geo.geom_ids) == [g.geom_id for g in geo.geoms]
    np.testing.assert_allclose(geo.geoms[0].rgba, model.geom_rgba[geo.geoms[0].geom_id])


def test_meshes_are_in_the_geom_frame_at_the_geom_size(model):
    geo = scene_geometry(model)
    by = {g.name: g for g in geo.geoms}
    r, half = model.geom_size[by["torso"].geom_id][:2]
    ext = by["torso"].mesh.extents  # capsule along its local z
    assert ext[2] == pytest.approx(2 * (half + r), rel=0.01)
    assert ext[0] == pytest.approx(2 * r, rel=0.01)
    box = by["lfoot"]
    np.testing.assert_allclose(box.mesh.extents, 2 * model.geom_size[box.geom_id], rtol=1e-9)
    np.testing.assert_allclose(box.mesh.bounds.mean(axis=0), 0.0, atol=1e-12)


def test_posed_meshes_match_mujoco_geom_positions(model):
    data = mujoco.MjData(model)
    data.qpos[7:] = [0.3, -0.5, 0.4, 0.2, -0.6, 0.1, 0.5]
    mujoco.mj_kinematics(model, data)
    geo = scene_geometry(model)
    poses = geom_poses(data.geom_xpos[geo.geom_ids], data.geom_xmat[geo.geom_ids])
    assert poses.shape == (len(geo.geoms), 4, 4)
    for g, pose in zip(geo.geoms, poses):
        world = g.mesh.vertices @ pose[:3, :3].T + pose[:3, 3]
        np.testing.assert_allclose(world.mean(axis=0), data.geom_xpos[g.geom_id], atol=0.01)
    # a capsule's end caps lie along the geom's z axis in the world
    t = next(i for i, g in enumerate(geo.geoms) if g.name == "lthigh")
    axis = data.geom_xmat[geo.geom_ids[t]].reshape(3, 3)[:, 2]
    world = geo.geoms[t].mesh.vertices @ poses[t, :3, :3].T + poses[t, :3, 3]
    extent = (world - data.geom_xpos[geo.geom_ids[t]]) @ axis
    r, half = model.geom_size[geo.geom_ids[t]][:2]
    assert extent.max() == pytest.approx(half + r, rel=0.01)


def test_shadow_matrix_projects_along_the_light_onto_the_floor():
    d = np.asarray(LIGHTS[0].direction)
    S = shadow_matrix(d, 0.25, lift_m=0.0)
    p = np.array([0.3, -0.2, 1.4, 1.0])
    q = S @ p
    assert q[2] == pytest.approx(0.25)
    # q - p is parallel to the light direction
    diff = q[:3] - p[:3]
    np.testing.assert_allclose(np.cross(diff, d), 0.0, atol=1e-12)
    with pytest.raises(ParameterError, match="must point down"):
        shadow_matrix((0.0, 0.0, 1.0), 0.0)


def test_floor_covers_the_clip_and_is_two_triangles():
    pts = np.array([[-1.0, 0.5], [3.0, 2.0]])
    centre, half = floor_extent(pts, margin_m=1.0)
    assert half >= 0.5 * 4.0 + 1.0
    m = floor_mesh(centre, half, 0.1)
    assert len(m.faces) == 2 and np.allclose(m.vertices[:, 2], 0.1)
    lo, hi = m.bounds[0, :2], m.bounds[1, :2]
    assert np.all(lo <= pts.min(axis=0)) and np.all(hi >= pts.max(axis=0))
    assert np.allclose(m.face_normals, [0.0, 0.0, 1.0])


def test_bad_options_are_clear(model):
    with pytest.raises(ParameterError, match="sections=3"):
        scene_geometry(model, sections=3)
    with pytest.raises(ParameterError, match="no visible geoms"):
        scene_geometry(model, groups=(5,))
