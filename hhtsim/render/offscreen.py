"""Offscreen rendering with no display and no GPU: pyrender (EGL or OSMesa) and mujoco.Renderer.

The OpenGL platform is chosen once per process, before any GL library is imported, by
:mod:`hhtsim._headless`: EGL (Mesa llvmpipe, no extra packages) when ``libEGL`` is found, else
OSMesa (``libosmesa6``). Environment variables, read at import:

``HHTSIM_GL``
    ``egl`` or ``osmesa``: force a platform for both libraries.
``MUJOCO_GL`` / ``PYOPENGL_PLATFORM``
    Honoured when set (``HHTSIM_GL`` wins); hhtsim sets the other one to match.
``EGL_DEVICE_ID`` / ``MUJOCO_EGL_DEVICE_ID``
    Which EGL device pyrender / MuJoCo use (default 0).
``LP_NUM_THREADS``
    Mesa llvmpipe's rasteriser threads (default: one per core).

Two backends draw the same :class:`FrameSpec` (geom poses, colours, camera):

- ``"pyrender"``: a pyrender scene of trimesh meshes, with hhtsim's own light-weight shaders,
  4x multisampling, projected shadows and colour-only read-back (see :mod:`._shaders`);
- ``"mujoco"``: ``mujoco.Renderer`` on the humanoid's own model, its geoms placed from the same
  poses (no kinematics), shadows and reflections off.

Under EGL, deleting a pyrender renderer terminates the EGL display that MuJoCo's renderers
share. So a process holds ONE pyrender OffscreenRenderer, reused across frames, clips and sizes,
and :func:`close` releases everything in a safe order (MuJoCo renderers first, the pyrender
display last); it also runs at interpreter exit.
"""

from __future__ import annotations

import atexit
import sys
import time
from dataclasses import dataclass, field

import numpy as np

from .. import _headless  # sets the GL platform; GL libraries are imported lazily
from .._limits import MAX_SIZE_PX, MIN_SIZE_PX
from ..errors import DependencyError, ParameterError
from . import scene as _scene
from ._shaders import CHECKER, LIT, UNLIT
from .camera import look_at
from .pyrender_renderer import DEFAULT_SAMPLES, _pyrender, _pyrender_classes

__all__ = [
    "BACKENDS",
    "ActorPose",
    "FrameSpec",
    "Marker",
    "MujocoBackend",
    "PyrenderBackend",
    "check_platform_libraries",
    "close",
    "gl_platform",
    "open_backend",
]

BACKENDS = ("pyrender", "mujoco")
_MARKER_SLOTS = 8


def gl_platform() -> str:
    """The OpenGL platform of this process: "egl" or "osmesa" (or "glfw" when a user asked)."""
    return _headless.gl_backend()


@dataclass(frozen=True)
class Marker:
    """A flat disc on the floor (e.g. where a foot went through it)."""

    pos: tuple[float, float, float]
    radius_m: float
    rgba: tuple[float, float, float, float]


@dataclass(frozen=True)
class ActorPose:
    """One posed copy of a model in a frame.

    Attributes
    ----------
    actor : int
        Which of the backend's geometries (0 = the main one; ghosts, comparison panels follow).
    poses : np.ndarray [shape=(n_geoms, 4, 4)]
        World poses of that geometry's geoms, rigid, metres.
    rgba : np.ndarray [shape=(n_geoms, 4)]
        Colour of every geom in this frame (alpha < 1 blends).
    shadow : bool
        Cast a projected shadow on the floor.
    """

    actor: int
    poses: np.ndarray
    rgba: np.ndarray
    shadow: bool = True


@dataclass(frozen=True)
class FrameSpec:
    """Everything one picture needs; actors not listed are hidden.

    ``eye``/``target`` are metres in the world frame (Z up), ``yfov_deg`` the vertical field
    of view.
    """

    actors: tuple[ActorPose, ...]
    eye: np.ndarray
    target: np.ndarray
    yfov_deg: float = 45.0
    markers: tuple[Marker, ...] = field(default_factory=tuple)


def check_platform_libraries() -> None:
    """Raise a DependencyError naming the Debian packages when the chosen platform's library
    is missing (cheap: no GL is loaded), so commands can fail before any heavy work."""
    import ctypes.util

    lib = {"egl": "EGL", "osmesa": "OSMesa"}.get(gl_platform())
    if lib and not ctypes.util.find_library(lib):
        pkgs = "libegl1 libgl1 libegl-mesa0" if lib == "EGL" else "libosmesa6"
        raise DependencyError(f"rendering needs lib{lib} ({gl_platform()}); install the Debian "
                              f"packages {pkgs}, or set HHTSIM_GL=osmesa / HHTSIM_GL=egl")


def _check_pyopengl() -> None:
    """PyOpenGL fixes its platform at its first import; if that happened before hhtsim chose
    one (another library imported OpenGL first), pyrender cannot work: say how to fix it."""
    mod = sys.modules.get("OpenGL.platform")
    plat = type(getattr(mod, "PLATFORM", None)).__name__.lower() if mod else ""
    if plat and plat != "nonetype" and gl_platform() not in plat:
        raise DependencyError(
            f"PyOpenGL was imported before hhtsim chose the OpenGL platform (it uses {plat}, "
            f"hhtsim {gl_platform()}); import hhtsim first, or set PYOPENGL_PLATFORM and "
            "MUJOCO_GL (both egl or both osmesa) in the environment")


def _mujoco_renderer(model, width: int, height: int):
    """``mujoco.Renderer`` on hhtsim's platform. MuJoCo picks its context class when it is
    first imported; if that was before hhtsim set ``MUJOCO_GL`` (mujoco imported first), the
    renderer is given the context class of hhtsim's platform instead."""
    import importlib

    import mujoco

    ctx = importlib.import_module("mujoco.rendering.classic.gl_context")
    want = gl_platform()
    if want in ("egl", "osmesa") and getattr(ctx, "_MUJOCO_GL", want) != want:
        saved = getattr(ctx, "GLContext", None)
        ctx.GLContext = importlib.import_module(f"mujoco.{want}").GLContext
        try:
            return mujoco.Renderer(model, height=height, width=width, max_geom=20000)
        finally:
            ctx.GLContext = saved
    return mujoco.Renderer(model, height=height, width=width, max_geom=20000)


def _check_size(size) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in size)
    except (TypeError, ValueError):
        raise ParameterError(f"size={size!r} must be (width, height) in pixels") from None
    if not (MIN_SIZE_PX <= w <= MAX_SIZE_PX and MIN_SIZE_PX <= h <= MAX_SIZE_PX):
        raise ParameterError(f"size={w}x{h} must be between {MIN_SIZE_PX}x{MIN_SIZE_PX} and "
                             f"{MAX_SIZE_PX}x{MAX_SIZE_PX} pixels")
    return w, h


# --------------------------------------------------------------------------- pyrender

_SHARED = {"pyrender": None, "mujoco": {}}


def _shared_offscreen(width: int, height: int):
    """The one pyrender renderer of this process, at the asked size."""
    r = _SHARED["pyrender"]
    if r is None:
        _check_pyopengl()
        cls = _pyrender_classes()
        try:
            r = cls(width, height)
        except Exception as exc:  # EGL/OSMesa failures surface as assorted GL errors
            raise DependencyError(
                f"cannot open an offscreen OpenGL context on {gl_platform()} ({exc}); install "
                "the Debian packages libegl1 libgl1 libegl-mesa0 (EGL) or libosmesa6 and set "
                "HHTSIM_GL=osmesa") from exc
        _SHARED["pyrender"] = r
    elif (r.viewport_width, r.viewport_height) != (width, height):
        if r._platform.supports_framebuffers():
            r.viewport_width, r.viewport_height = width, height
        else:  # OSMesa renders into a buffer of the context's size: make a new one (its
            _drop_pyrender()  # own context: MuJoCo's OSMesa contexts are not affected)
            return _shared_offscreen(width, height)
    return r


def _disc_mesh():
    import trimesh

    return trimesh.creation.cylinder(radius=1.0, height=1.0, sections=24)


class _MergedGeometry:
    """All geoms of one actor as one vertex array, posed on the CPU each frame.

    One draw per actor instead of one per geom: in software GL the per-draw work (Python in
    pyrender, state changes in Mesa) cost more than moving ~10^4 vertices with numpy.
    ``local`` and ``normals`` are each vertex in its geom's frame; ``owner`` the geom index.
    """

    def __init__(self, geometry):
        verts, normals, faces, owner = [], [], [], []
        n = 0
        for i, g in enumerate(geometry.geoms):
            m = g.mesh
            if g.smooth:
                v, vn, f = np.asarray(m.vertices), np.asarray(m.vertex_normals), np.asarray(m.faces)
            else:  # flat faces: one vertex per face corner, the face's normal
                v = np.asarray(m.vertices)[m.faces].reshape(-1, 3)
                vn = np.repeat(np.asarray(m.face_normals), 3, axis=0)
                f = np.arange(len(v)).reshape(-1, 3)
            verts.append(v)
            normals.append(vn)
            faces.append(f + n)
            owner.append(np.full(len(v), i))
            n += len(v)
        self.local = np.concatenate(verts)
        self.normals = np.concatenate(normals)
        self.faces = np.concatenate(faces).astype(np.uint32)
        self.owner = np.concatenate(owner)

    def world(self, poses: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(positions, normals) in the world for (n_geoms, 4, 4) rigid poses."""
        R = poses[self.owner, :3, :3]
        pos = np.einsum("nij,nj->ni", R, self.local) + poses[self.owner, :3, 3]
        return pos, np.einsum("nij,nj->ni", R, self.normals)


class PyrenderBackend:
    """Draws :class:`FrameSpec` pictures of one or more geometries with pyrender.

    Parameters
    ----------
    actors : sequence of SceneGeometry
        The geometries a frame may pose (main model, ghost, comparison panels).
    size : (int, int)
        Width and height in pixels.
    floor : (centre_xy, half_size_m, height_m) or None
        A checkerboard floor (see :func:`hhtsim.render.scene.floor_mesh`).
    shadows : bool
        Projected shadows of the actors on the floor.
    samples : int
        Multisample count for anti-aliasing (0 = off).
    profile : bool
        Wait for the rasteriser before the read-back and keep the time of each phase in
        :attr:`timings` (seconds, summed over frames): "pose" (numpy), "draw" (pyrender and
        GL calls), "raster" (llvmpipe finishing the frame), "read" (resolve and read-back).
    """

    name = "pyrender"

    def __init__(self, actors, size, *, floor=None, shadows: bool = True, samples: int = DEFAULT_SAMPLES,
                 profile: bool = False):
        pyrender = _pyrender()
        self.size = _check_size(size)
        if samples not in (0, 2, 4, 8):
            raise ParameterError(f"samples={samples} must be 0, 2, 4 or 8")
        self.samples = samples
        self.profile = profile
        self.timings = {"pose": 0.0, "draw": 0.0, "raster": 0.0, "read": 0.0, "frames": 0}
        self._renderer = _shared_offscreen(*self.size)
        self._scene = pyrender.Scene(bg_color=_scene.BACKGROUND, ambient_light=_scene.AMBIENT)
        self._materials = {}
        floor_z = 0.0 if floor is None else float(floor[2])
        self._shadow_m = _scene.shadow_matrix(_scene.LIGHTS[0].direction, floor_z) \
            if (shadows and floor is not None) else None
        self._actors = []
        for geometry in actors:
            merged = _MergedGeometry(geometry)
            nv = len(merged.local)
            body = pyrender.Primitive(positions=merged.local, normals=merged.normals,
                                      color_0=np.ones((nv, 4)), indices=merged.faces,
                                      material=self._material((1, 1, 1, 1)))
            node = self._scene.add(pyrender.Mesh([body]))
            shadow = None
            if self._shadow_m is not None:
                sp = pyrender.Primitive(positions=merged.local, indices=merged.faces,
                                        material=self._material(_scene.SHADOW_TONE, CHECKER))
                shadow = (self._scene.add(pyrender.Mesh([sp])), sp)
            self._actors.append((merged, node, body, shadow))
        self._background = frozenset()
        if floor is not None:
            centre, half, z = floor
            self._background = frozenset({self._scene.add(self._mesh(
                _scene.floor_mesh(centre, half, z), self._material((1, 1, 1, 1), CHECKER), False))})
        self._floor_z = floor_z
        disc = _disc_mesh()
        self._markers = [self._scene.add(self._mesh(disc, self._material((1, 0.6, 0, 1), UNLIT), False))
                         for _ in range(_MARKER_SLOTS)]
        self._camera = pyrender.PerspectiveCamera(yfov=np.radians(45.0), znear=0.05, zfar=500.0,
                                                  aspectRatio=self.size[0] / self.size[1])
        self._camera_node = self._scene.add(self._camera)
        for light in _scene.LIGHTS:
            pose = np.eye(4)
            pose[:3, 2] = -np.asarray(light.direction)  # pyrender lights shine down their -Z
            self._scene.add(pyrender.DirectionalLight(intensity=light.intensity), pose=pose)

    @staticmethod
    def _mesh(tm, material, smooth: bool):
        # pyrender ignores a trimesh's colours when given a material, and copies the material:
        # build with the mesh's own colours, then attach ours (shared, swapped per frame)
        mesh = _pyrender().Mesh.from_trimesh(tm, smooth=smooth)
        mesh.primitives[0].material = material
        return mesh

    def _material(self, rgba, mode: float = LIT):
        pyrender = _pyrender()
        rgba = tuple(float(c) for c in rgba)
        key = (rgba, mode)
        m = self._materials.get(key)
        if m is None:
            m = self._materials[key] = pyrender.MetallicRoughnessMaterial(
                baseColorFactor=rgba, metallicFactor=mode, roughnessFactor=1.0,
                alphaMode="BLEND" if rgba[3] < 1.0 else "OPAQUE")
        return m

    def render(self, spec: FrameSpec) -> np.ndarray:
        """The picture of one frame: (height, width, 3) uint8 RGB."""
        t0 = time.perf_counter()
        sc = self._scene
        uploads = {}
        shown = {a.actor for a in spec.actors}
        for k, (_, node, _, shadow) in enumerate(self._actors):
            node.mesh.is_visible = k in shown
            if shadow is not None:
                shadow[0].mesh.is_visible = False
        for a in spec.actors:
            merged, node, body, shadow = self._actors[a.actor]
            pos, nrm = merged.world(np.asarray(a.poses, float))
            rgba = np.asarray(a.rgba, float)[merged.owner]
            transparent = bool(np.any(rgba[:, 3] < 1.0))
            body.material = self._material((1, 1, 1, 0.999 if transparent else 1.0))
            uploads[body] = np.ascontiguousarray(np.hstack([pos, nrm, rgba]), dtype=np.float32)
            if shadow is not None and a.shadow:
                shadow[0].mesh.is_visible = True
                S = self._shadow_m
                uploads[shadow[1]] = np.ascontiguousarray(pos @ S[:3, :3].T + S[:3, 3], dtype=np.float32)
        for node in self._markers:
            node.mesh.is_visible = False
        for node, m in zip(self._markers, spec.markers[:_MARKER_SLOTS]):
            pose = np.diag([m.radius_m, m.radius_m, 0.001, 1.0])
            pose[:3, 3] = (m.pos[0], m.pos[1], self._floor_z + 0.004)  # above the shadows
            sc.set_pose(node, pose)
            node.mesh.primitives[0].material = self._material(m.rgba, UNLIT)
            node.mesh.is_visible = True
        self._camera.yfov = np.radians(spec.yfov_deg)
        sc.set_pose(self._camera_node, look_at(spec.eye, spec.target))
        self.timings["pose"] += time.perf_counter() - t0
        self.timings["frames"] += 1
        return self._renderer.render_colour(sc, self.samples, self._background, uploads,
                                            self.timings if self.profile else None)

    def close(self) -> None:
        """Forget the scene (the process's GL context stays open for the next clip)."""
        self._scene = None


# --------------------------------------------------------------------------- mujoco


def _decorated_model(mjcf: str):
    """Compile MJCF text with the preview's look added (no geom is added or moved): a sky
    of the background colour, the checkerboard on every plane, a key light like pyrender's."""
    import mujoco

    spec = mujoco.MjSpec.from_string(mjcf)
    n_geoms = len(spec.geoms)
    sky = _scene.BACKGROUND[:3]
    spec.add_texture(name="hhtsim_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=sky, rgb2=sky,
                     width=8, height=8)
    spec.add_texture(name="hhtsim_tiles", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER, width=64, height=64,
                     rgb1=_scene.FLOOR_TILES[0][:3], rgb2=_scene.FLOOR_TILES[1][:3])
    # texuniform: texrepeat textures per metre; MuJoCo's checker texture is 2x2 tiles;
    # emission ~ unlit, like pyrender's floor
    mat = spec.add_material(name="hhtsim_floor", texuniform=True, texrepeat=[1.0 / _scene.TILE_M] * 2,
                            emission=0.75, specular=0.0, shininess=0.0)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "hhtsim_tiles"
    for g in spec.geoms:
        if g.type == mujoco.mjtGeom.mjGEOM_PLANE:
            g.material, g.rgba = "hhtsim_floor", [1.0, 1.0, 1.0, 1.0]
    key = np.asarray(_scene.LIGHTS[0].direction)
    light = spec.worldbody.add_light(pos=-4.0 * key, dir=key, castshadow=False)
    light.type = mujoco.mjtLightType.mjLIGHT_DIRECTIONAL
    light.diffuse = [0.55] * 3
    model = spec.compile()
    if model.ngeom != n_geoms:  # pragma: no cover - a guard for MuJoCo changes
        raise ParameterError("decorating the model changed its geoms")
    model.vis.headlight.ambient[:] = _scene.AMBIENT
    model.vis.headlight.diffuse[:] = 0.45
    model.vis.headlight.specular[:] = 0.1
    return model


class MujocoBackend:
    """Draws :class:`FrameSpec` pictures with ``mujoco.Renderer`` on the humanoids' own models.

    Parameters
    ----------
    models : sequence of str or mujoco.MjModel
        One per actor, in the order of ``geometries``: the MJCF text (``Humanoid.xml``; then
        the sky, floor tiles and key light of the pyrender look are added to a copy) or a
        compiled model (rendered with its own look, copied: the caller's is never changed).
    geometries : sequence of SceneGeometry
        The geoms each actor shows (built from the same models).
    size : (int, int)
        Width and height in pixels.
    samples : int
        Multisample count (MuJoCo's ``offsamples``; 0 = off).
    """

    name = "mujoco"

    def __init__(self, models, geometries, size, *, samples: int = DEFAULT_SAMPLES):
        import mujoco

        self._mj = mujoco
        self.size = _check_size(size)
        self.samples = int(samples)
        self._geometries = list(geometries)
        self._models = [self._render_model(m) for m in models]
        for m, g in zip(self._models, self._geometries):
            if g.geom_ids.size and int(g.geom_ids.max()) >= m.ngeom:
                raise ParameterError("the mujoco backend got a model with fewer geoms than its "
                                     "scene geometry; pass the model the geometry was built from")
        self._data = [mujoco.MjData(m) for m in self._models]
        for m, d in zip(self._models, self._data):
            mujoco.mj_kinematics(m, d)  # places the static world (floor); frames move the rest
        self._renderers = {}
        self._camera = mujoco.MjvCamera()
        self._camera.type = mujoco.mjtCamera.mjCAMERA_FREE

    def _render_model(self, model):
        """A model to render with, its offscreen buffer large enough for ``size`` (its field of
        view follows the camera per frame)."""
        import copy

        m = _decorated_model(model) if isinstance(model, str) else copy.deepcopy(model)
        w, h = self.size
        m.vis.global_.offwidth = max(w, int(m.vis.global_.offwidth))
        m.vis.global_.offheight = max(h, int(m.vis.global_.offheight))
        m.vis.quality.offsamples = self.samples
        # capsule tessellation like the pyrender scene's (vertices cost in software GL: 12x6
        # instead of MuJoCo's 28x16 took 50 -> 37 ms CPU a frame on the Perfume model)
        m.vis.quality.numslices, m.vis.quality.numstacks = 12, 6
        return m

    def _renderer(self, actor: int):
        r = self._renderers.get(actor)
        if r is None:
            w, h = self.size
            try:
                r = _mujoco_renderer(self._models[actor], w, h)
            except Exception as exc:
                raise DependencyError(f"mujoco.Renderer cannot start on {gl_platform()}: {exc}") from exc
            r.scene.flags[self._mj.mjtRndFlag.mjRND_SHADOW] = 0
            r.scene.flags[self._mj.mjtRndFlag.mjRND_REFLECTION] = 0
            self._renderers[actor] = r
            _SHARED["mujoco"][id(r)] = r
            # MuJoCo registers its own EGL teardown at its first context; exit handlers run
            # last-in first-out, so re-register ours to free the renderers before it
            atexit.unregister(close)
            atexit.register(close)
        return r

    def _add_geom(self, scn, kind: int, size, pose: np.ndarray, rgba) -> None:
        if scn.ngeom >= scn.maxgeom:
            return
        self._mj.mjv_initGeom(scn.geoms[scn.ngeom], kind, np.asarray(size, float),
                              pose[:3, 3].astype(float), pose[:3, :3].reshape(9).astype(float),
                              np.asarray(rgba, np.float32))
        scn.geoms[scn.ngeom].category = self._mj.mjtCatBit.mjCAT_DECOR
        scn.ngeom += 1

    def render(self, spec: FrameSpec) -> np.ndarray:
        """The picture of one frame: (height, width, 3) uint8 RGB."""
        if spec.actors:
            main = spec.actors[0]
        else:  # an empty stage: actor 0 with every geom transparent (MuJoCo skips alpha 0)
            g0 = self._geometries[0]
            main = ActorPose(0, np.broadcast_to(np.eye(4), (len(g0.geoms), 4, 4)),
                             np.zeros((len(g0.geoms), 4)))
        geo = self._geometries[main.actor]
        data = self._data[main.actor]
        ids = geo.geom_ids
        data.geom_xpos[ids] = main.poses[:, :3, 3]
        data.geom_xmat[ids] = main.poses[:, :3, :3].reshape(-1, 9)
        r = self._renderer(main.actor)
        az, el, dist = _azimuth_elevation(spec.eye, spec.target)
        cam = self._camera
        cam.lookat[:] = spec.target
        cam.azimuth, cam.elevation, cam.distance = az, el, dist
        model = self._models[main.actor]
        model.geom_rgba[ids] = main.rgba  # our copy: mjv_updateScene reads colours from it
        model.vis.global_.fovy = spec.yfov_deg
        r.update_scene(data, camera=cam)
        scn = r.scene
        for a in spec.actors[1:]:
            other = self._geometries[a.actor]
            for i, gm in enumerate(other.geoms):
                self._add_geom(scn, gm.mj_type, gm.size, a.poses[i], a.rgba[i])
        for m in spec.markers:
            pose = np.eye(4)
            pose[:3, 3] = m.pos
            self._add_geom(scn, self._mj.mjtGeom.mjGEOM_CYLINDER, (m.radius_m, 0.001, 0), pose, m.rgba)
        return r.render()

    def close(self) -> None:
        """Free this backend's MuJoCo renderers (their GL contexts)."""
        for r in self._renderers.values():
            _SHARED["mujoco"].pop(id(r), None)
            r.close()
        self._renderers = {}


def _azimuth_elevation(eye, target) -> tuple[float, float, float]:
    f = np.asarray(target, float) - np.asarray(eye, float)
    dist = float(np.linalg.norm(f))
    f = f / dist
    return (float(np.degrees(np.arctan2(f[1], f[0]))),
            float(np.degrees(np.arcsin(np.clip(f[2], -1.0, 1.0)))), dist)


def open_backend(name: str, *, models, geometries, size, floor=None, shadows: bool = True,
                 samples: int = DEFAULT_SAMPLES, profile: bool = False):
    """A backend by name ("pyrender" or "mujoco") for the given actors."""
    if name == "pyrender":
        return PyrenderBackend(geometries, size, floor=floor, shadows=shadows, samples=samples,
                               profile=profile)
    if name == "mujoco":
        return MujocoBackend(models, geometries, size, samples=samples)
    raise ParameterError(f"unknown backend {name!r}; use one of {', '.join(BACKENDS)}")


def close() -> None:
    """Release every GL resource of this process: MuJoCo renderers, then the pyrender display.

    The order matters under EGL: pyrender's teardown terminates the display MuJoCo shares.
    Safe to call more than once; the next render opens a fresh context.
    """
    for r in list(_SHARED["mujoco"].values()):
        r.close()
    _SHARED["mujoco"].clear()
    _drop_pyrender()


def _drop_pyrender() -> None:
    r = _SHARED["pyrender"]
    _SHARED["pyrender"] = None
    if r is not None:
        from OpenGL.error import Error as GLError

        try:
            r.delete()
        except GLError:  # the display is gone already (terminated at exit): nothing to free
            r = None
        _reinitialise_mujoco_display()


def _reinitialise_mujoco_display() -> None:
    """pyrender's teardown called ``eglTerminate`` on the device display MuJoCo keeps for all
    its contexts; initialise it again so MuJoCo renderers made later in this process work."""
    egl = sys.modules.get("mujoco.egl")
    display = getattr(egl, "EGL_DISPLAY", None)
    if display is None:
        return
    from OpenGL.error import Error as GLError

    try:
        egl.EGL.eglInitialize(display, None, None)
    except GLError:  # at interpreter exit EGL may be unloading: nothing more to render
        return


atexit.register(close)
