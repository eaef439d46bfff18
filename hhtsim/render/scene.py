"""The rendered scene: trimesh meshes of a MuJoCo model's geoms, a floor with a grid, lights.

Each geom's mesh is built once, in the geom's own frame and at its size, from the compiled
``mujoco.MjModel`` (capsules, boxes, spheres, cylinders, ellipsoids, meshes). A frame poses the
meshes with the replay's ``geom_xpos`` / ``geom_xmat``: the geometry MuJoCo checked, with no
second kinematics. Planes become the floor: a finite checkerboard sized to the clip. Shadows are
planar projections of the meshes onto the floor along the key light (one cheap extra draw per
geom instead of a shadow-map pass).

Coordinates are hhtsim's world frame: metres, Z up (the MuJoCo world frame).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh

from .._arrays import readonly
from ..errors import ParameterError

__all__ = [
    "AMBIENT",
    "BACKGROUND",
    "FLOOR_TILES",
    "LIGHTS",
    "TILE_M",
    "GeomMesh",
    "Light",
    "SceneGeometry",
    "floor_extent",
    "floor_mesh",
    "geom_poses",
    "scene_geometry",
    "shadow_matrix",
]

#: Background (sky) colour, RGBA in [0, 1].
BACKGROUND = (0.93, 0.94, 0.97, 1.0)
#: Ambient light colour (RGB).
AMBIENT = (0.32, 0.32, 0.34)
#: The two floor tile colours (RGBA) and the tile size: a light checkerboard that stays
#: readable under shadows. Tiles are aligned to the world axes (the grid stays put when the
#: camera follows the dancer).
FLOOR_TILES = ((0.80, 0.81, 0.83, 1.0), (0.68, 0.70, 0.74, 1.0))
TILE_M = 0.5
#: Shadows multiply the floor's colour by this (opaque: overlapping shadows do not add up).
SHADOW_TONE = (0.62, 0.63, 0.68, 1.0)


@dataclass(frozen=True)
class Light:
    """A directional light fixed in the world: ``direction`` points from the light to the scene."""

    direction: tuple[float, float, float]
    intensity: float


def _unit(v) -> tuple[float, float, float]:
    v = np.asarray(v, float)
    return tuple(float(x) for x in v / np.linalg.norm(v))


#: Key light (high, front-left; casts the projected shadows) and a weak fill from the back.
LIGHTS = (Light(_unit((0.35, 0.45, -1.0)), 0.95), Light(_unit((-0.5, -0.3, -0.6)), 0.35))

# MuJoCo geom type codes (mjtGeom), so this module needs no mujoco import.
_PLANE, _HFIELD, _SPHERE, _CAPSULE, _ELLIPSOID, _CYLINDER, _BOX, _MESH = 0, 1, 2, 3, 4, 5, 6, 7
_KIND = {_SPHERE: "sphere", _CAPSULE: "capsule", _ELLIPSOID: "ellipsoid", _CYLINDER: "cylinder",
         _BOX: "box", _MESH: "mesh"}


@dataclass(frozen=True)
class GeomMesh:
    """One rendered geom.

    Attributes
    ----------
    geom_id : int
        Index into the model's geoms (and the replay's ``geom_xpos`` second axis).
    name : str
        The geom's name ("" when unnamed).
    kind : str
        "capsule", "box", "sphere", "cylinder", "ellipsoid" or "mesh".
    mesh : trimesh.Trimesh
        Vertices in the geom's own frame, metres.
    rgba : np.ndarray [shape=(4,)]
        The model's colour for the geom (its material's when it has one).
    smooth : bool
        Smooth normals (curved shapes) or flat faces (boxes).
    mj_type : int
        MuJoCo's geom type code (mjtGeom).
    size : np.ndarray [shape=(3,)]
        MuJoCo's geom size parameters, metres.
    """

    geom_id: int
    name: str
    kind: str
    mesh: trimesh.Trimesh
    rgba: np.ndarray
    smooth: bool
    mj_type: int
    size: np.ndarray


@dataclass(frozen=True)
class SceneGeometry:
    """The renderable part of a MuJoCo model.

    Attributes
    ----------
    geoms : tuple of GeomMesh
        Every visible non-plane geom, in model order.
    geom_ids : np.ndarray [shape=(n_geoms,)]
        ``geoms[i].geom_id``: the columns of the replay's geom arrays to pose them with.
    floor_geom : int or None
        The first visible plane (the floor), or None when the model has none.
    floor_height_m : float
        Height of the floor plane (0 without a floor).
    """

    geoms: tuple[GeomMesh, ...]
    geom_ids: np.ndarray
    floor_geom: int | None
    floor_height_m: float

    def index_of(self, names) -> np.ndarray:
        """Positions in ``geoms`` of the named geoms (names not rendered are skipped)."""
        wanted = set(names)
        return np.array([i for i, g in enumerate(self.geoms) if g.name in wanted], dtype=int)


def _name(model, kind_obj: int, i: int) -> str:
    import mujoco

    return mujoco.mj_id2name(model, kind_obj, i) or ""


# Rendered radii grow by 0, 0.15 or 0.3 % by geom id: MJCF humanoids chain capsules of equal
# radius whose walls coincide where they overlap, and coincident surfaces flicker in a depth
# buffer; a tenth of a millimetre apart they do not (physics keeps the exact sizes).
_RADIUS_STEP = 0.0015


def _geom_trimesh(model, i: int, kind: int, size: np.ndarray, sections: int) -> trimesh.Trimesh:
    size = size.copy()
    if kind in (_CAPSULE, _CYLINDER, _SPHERE):
        size[0] *= 1.0 + _RADIUS_STEP * (i % 3)
    if kind == _CAPSULE:
        return trimesh.creation.capsule(height=2 * size[1], radius=size[0],
                                        count=[sections, sections // 2 + 1])
    if kind == _CYLINDER:
        return trimesh.creation.cylinder(radius=size[0], height=2 * size[1], sections=sections)
    if kind == _BOX:
        return trimesh.creation.box(extents=2 * size[:3])
    if kind in (_SPHERE, _ELLIPSOID):
        m = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        scale = np.full(3, size[0]) if kind == _SPHERE else size[:3]
        return trimesh.Trimesh(m.vertices * scale, m.faces, process=False)
    # mesh: MuJoCo stores compiled vertices in the geom's frame
    mid = int(model.geom_dataid[i])
    v0, nv = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
    f0, nf = int(model.mesh_faceadr[mid]), int(model.mesh_facenum[mid])
    return trimesh.Trimesh(np.array(model.mesh_vert[v0:v0 + nv]),
                           np.array(model.mesh_face[f0:f0 + nf]), process=False)


def scene_geometry(model, *, groups=(0, 1, 2), sections: int = 12) -> SceneGeometry:
    """Meshes of a compiled MuJoCo model's visible geoms.

    Parameters
    ----------
    model : mujoco.MjModel
        The humanoid the replay used (``Humanoid.model()``).
    groups : sequence of int
        Geom groups to render: MuJoCo's viewer default (0, 1, 2), so both backends agree.
    sections : int
        Segments around a capsule or cylinder (>= 6). Vertices cost in software GL (20
        sections took 9 ms more per frame than 14 on the Perfume model); at preview sizes 12
        look the same.

    Returns
    -------
    SceneGeometry
    """
    if sections < 6:
        raise ParameterError(f"sections={sections} must be >= 6")
    import mujoco

    shown = {int(g) for g in groups}
    geoms, floor, floor_z = [], None, 0.0
    for i in range(model.ngeom):
        kind = int(model.geom_type[i])
        rgba = np.array(model.geom_rgba[i], float)
        if model.geom_matid[i] >= 0:
            rgba = np.array(model.mat_rgba[model.geom_matid[i]], float)
        if int(model.geom_group[i]) not in shown or rgba[3] == 0:
            continue
        if kind == _PLANE:
            if floor is None and model.geom_bodyid[i] == 0:
                floor, floor_z = i, float(model.geom_pos[i][2])
            continue
        if kind not in _KIND:  # height fields, SDFs: not used by hhtsim's humanoids
            continue
        size = np.array(model.geom_size[i], float)
        mesh = _geom_trimesh(model, i, kind, size, sections)
        geoms.append(GeomMesh(geom_id=i, name=_name(model, mujoco.mjtObj.mjOBJ_GEOM, i),
                              kind=_KIND[kind], mesh=mesh, rgba=readonly(rgba),
                              smooth=kind not in (_BOX, _MESH), mj_type=kind,
                              size=readonly(size)))
    if not geoms:
        raise ParameterError("the model has no visible geoms to render (groups "
                             f"{sorted(shown)}); check its geom groups and rgba")
    return SceneGeometry(geoms=tuple(geoms), geom_ids=readonly([g.geom_id for g in geoms], int),
                         floor_geom=floor, floor_height_m=floor_z)


def geom_poses(xpos: np.ndarray, xmat: np.ndarray) -> np.ndarray:
    """4x4 world poses of geoms from MuJoCo's positions and rotation matrices.

    Parameters
    ----------
    xpos : np.ndarray [shape=(n_geoms, 3)]
        Geom centres, metres.
    xmat : np.ndarray [shape=(n_geoms, 3, 3)] or [shape=(n_geoms, 9)]
        Geom rotations (MuJoCo's row-major ``geom_xmat``).

    Returns
    -------
    np.ndarray [shape=(n_geoms, 4, 4)]
    """
    n = len(xpos)
    out = np.zeros((n, 4, 4))
    out[:, :3, :3] = np.reshape(xmat, (n, 3, 3))
    out[:, :3, 3] = xpos
    out[:, 3, 3] = 1.0
    return out


def floor_extent(points_xy: np.ndarray, *, margin_m: float = 30.0):
    """Centre and half size (metres) of a square floor under ``points_xy`` (N, 2), reaching
    far enough around the clip to meet the horizon in every view (it is two triangles)."""
    pts = np.asarray(points_xy, float).reshape(-1, 2)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    return 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo)) + margin_m


def floor_mesh(centre_xy, half_size_m: float, height_m: float = 0.0) -> trimesh.Trimesh:
    """A square floor quad, normal +Z; the renderer paints the checkerboard on it
    (:data:`FLOOR_TILES`, :data:`TILE_M`) from the world position, so any size costs two
    triangles."""
    cx, cy, h = float(centre_xy[0]), float(centre_xy[1]), float(half_size_m)
    verts = np.array([[cx - h, cy - h, height_m], [cx + h, cy - h, height_m],
                      [cx + h, cy + h, height_m], [cx - h, cy + h, height_m]])
    return trimesh.Trimesh(verts, np.array([[0, 1, 2], [0, 2, 3]]), process=False)


def shadow_matrix(direction, height_m: float, *, lift_m: float = 0.002) -> np.ndarray:
    """The 4x4 map that flattens points onto the floor along a directional light.

    Parameters
    ----------
    direction : array_like [shape=(3,)]
        Light direction (from the light to the scene), z < 0.
    height_m : float
        Floor height; the shadow lies ``lift_m`` above it so it does not fight the floor.

    Returns
    -------
    np.ndarray [shape=(4, 4)]
        Premultiply a geom's pose with it. Singular on purpose (it flattens), so shaders must
        not invert it: the shadow material is unlit.
    """
    d = np.asarray(direction, float)
    if d[2] >= -1e-6:
        raise ParameterError(f"light direction {tuple(d)} must point down (z < 0) to cast a shadow")
    z0 = height_m + lift_m
    m = np.eye(4)
    m[0, 2] = -d[0] / d[2]
    m[1, 2] = -d[1] / d[2]
    m[2, 2] = 0.0
    m[0, 3] = d[0] / d[2] * z0
    m[1, 3] = d[1] / d[2] * z0
    m[2, 3] = z0
    return m
