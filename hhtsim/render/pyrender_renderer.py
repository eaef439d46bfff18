"""hhtsim's subclasses of pyrender's renderer, program cache and shader program: the
light-weight shaders of :mod:`._shaders`, 4x multisampling with a blit, colour-only read-back,
background nodes drawn last and vertex data uploaded per frame. Built on first use
(:func:`_pyrender_classes`), because importing pyrender imports OpenGL, which must come after
:mod:`hhtsim._headless` has chosen the platform."""

from __future__ import annotations

import ctypes
import re
import time

import numpy as np

from ..errors import DependencyError
from ._shaders import SOURCES

__all__ = ["DEFAULT_SAMPLES"]

#: pyrender's multisample count: 4x, as pyrender itself.
DEFAULT_SAMPLES = 4


def _pyrender():
    try:
        import pyrender
    except ImportError as exc:  # pragma: no cover - a dependency of hhtsim
        raise DependencyError("pyrender is missing: pip install scikit-robot-pyrender") from exc
    return pyrender


_PR = None  # the pyrender classes below, built on first use (pyrender imports OpenGL)


def _pyrender_classes():
    """hhtsim's subclasses of pyrender's renderer, program cache and shader program."""
    global _PR
    if _PR is not None:
        return _PR
    pyrender = _pyrender()
    from OpenGL import GL
    from OpenGL.raw.GL.VERSION.GL_1_0 import glReadPixels as raw_read_pixels
    from pyrender.shader_program import ShaderProgram, ShaderProgramCache

    class SourceProgram(ShaderProgram):
        """A program whose sources come from :mod:`._shaders`; uniform locations cached."""

        def _load(self, shader_filename):
            text = SOURCES[shader_filename]
            # pyrender's preprocessing: #ifdef/#ifndef resolved here, then names substituted
            text = re.sub(r"#ifdef\s+([A-Za-z_]\w*)\s*$",
                          lambda m: "#if 1" if m.group(1) in self.defines else "#if 0",
                          text, flags=re.MULTILINE)
            text = re.sub(r"#ifndef\s+([A-Za-z_]\w*)\s*$",
                          lambda m: "#if 0" if m.group(1) in self.defines else "#if 1",
                          text, flags=re.MULTILINE)
            for name, value in self.defines.items():
                text = re.sub(rf"\b{name}\b", str(value), text)
            return text

        def set_uniform(self, name, value, unsigned=False):
            # pyrender looks every location up again and re-sends every value for every draw
            # (the lights, the camera); a program keeps its uniforms, so send only changes
            st = self.__dict__.setdefault("_uniforms", {})
            hit = st.get(name)
            if hit is None:
                hit = st[name] = [GL.glGetUniformLocation(self._program_id, name), None]
            loc, last = hit
            if loc == -1:  # unused by our shaders (optimised away): nothing to send
                return
            if isinstance(value, np.ndarray):
                if last is not None and last.shape == value.shape and np.array_equal(last, value):
                    return
                hit[1] = value.copy()
                if value.ndim == 1:
                    kind = ("u" if unsigned or np.issubdtype(value.dtype, np.unsignedinteger) else
                            "i" if np.issubdtype(value.dtype, np.integer) else "f")
                    cast = {"u": np.uint32, "i": np.int32, "f": np.float32}[kind]
                    self._FUNC_MAP[(value.shape[0], kind)](loc, 1, value.astype(cast))
                else:
                    self._FUNC_MAP[value.shape](loc, 1, GL.GL_TRUE, value.astype(np.float32))
                return
            if last is not None and type(last) is type(value) and last == value:
                return
            hit[1] = value
            if isinstance(value, float):
                GL.glUniform1f(loc, value)
            elif unsigned:
                GL.glUniform1ui(loc, int(value))
            else:
                GL.glUniform1i(loc, int(value))

        def _remove_from_context(self):
            self.__dict__.pop("_uniforms", None)
            super()._remove_from_context()

    class ProgramCache(ShaderProgramCache):
        def get_program(self, vertex_shader, fragment_shader, geometry_shader=None, defines=None):
            if vertex_shader not in SOURCES or fragment_shader not in SOURCES:
                return super().get_program(vertex_shader, fragment_shader, geometry_shader, defines)
            defines = dict(defines or {})
            key = ("hhtsim", vertex_shader, fragment_shader, tuple(sorted(defines.items())))
            if key not in self._program_cache:
                self._program_cache[key] = SourceProgram(vertex_shader, fragment_shader,
                                                         defines=defines)
            return self._program_cache[key]

    from pyrender.constants import ProgramFlags

    class ColourRenderer(pyrender.Renderer):
        """pyrender's renderer with a lean forward pass, a chosen multisample count and
        colour-only read-back.

        pyrender's own pass re-derives every draw's program, re-sends the lights for every
        draw, sorts opaque meshes back to front and reads and linearises the depth buffer of
        every frame; in software GL that Python and fragment work was most of a frame. This
        pass draws what pyrender would (same programs, meshes, materials, camera) with the
        lights set once per program, opaque meshes front to back (llvmpipe's early depth test
        then skips hidden fragments), ``background`` nodes (the floor) after them, and
        transparent meshes back to front last.
        """

        samples = DEFAULT_SAMPLES
        background: frozenset = frozenset()
        uploads: dict | None = None
        timings: dict | None = None

        def _forward_pass(self, scene, flags, seg_node_map=None):
            t0 = time.perf_counter()
            self._configure_forward_pass_viewport(flags)
            GL.glClearColor(*scene.bg_color)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            (GL.glEnable if self.samples else GL.glDisable)(GL.GL_MULTISAMPLE)
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK)
            GL.glPolygonMode(GL.GL_FRONT_AND_BACK, GL.GL_FILL)
            GL.glDisable(GL.GL_PROGRAM_POINT_SIZE)
            V, P = self._get_camera_matrices(scene)
            cam = scene.get_pose(scene.main_camera_node)[:3, 3]
            solid, clear, back = [], [], []
            for node in scene.mesh_nodes:
                if not node.mesh.is_visible:
                    continue
                pose = scene.get_pose(node)
                d = float(np.sum((pose[:3, 3] - cam) ** 2))
                (back if node in self.background else
                 clear if node.mesh.is_transparent else solid).append((d, id(node), node, pose))
            solid.sort()
            clear.sort(reverse=True)
            lit = set()
            blend = None
            cache = self.__dict__.setdefault("_programs", {})
            for _, _, node, pose in solid + back + clear:
                for prim in node.mesh.primitives:
                    mat = prim.material
                    key = (prim.buf_flags, mat.tex_flags, type(mat), flags)
                    program = cache.get(key)
                    if program is None:
                        program = cache[key] = self._get_primitive_program(
                            prim, flags, ProgramFlags.USE_MATERIAL)
                    program._bind()
                    if id(program) not in lit:  # camera and lights: once per program and frame
                        lit.add(id(program))
                        program.set_uniform("V", V)
                        program.set_uniform("P", P)
                        program.set_uniform("cam_pos", cam)
                        self._bind_lighting(scene, program, node, flags)
                    program.set_uniform("M", pose)
                    program.set_uniform("material.emissive_factor", mat.emissiveFactor)
                    program.set_uniform("material.base_color_factor", mat.baseColorFactor)
                    program.set_uniform("material.metallic_factor", mat.metallicFactor)
                    program.set_uniform("material.roughness_factor", mat.roughnessFactor)
                    want = mat.alphaMode == "BLEND"
                    if want != blend:
                        blend = want
                        GL.glEnable(GL.GL_BLEND)
                        if want:
                            GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
                        else:
                            GL.glBlendFunc(GL.GL_ONE, GL.GL_ZERO)
                    prim._bind()
                    data = self.uploads.get(prim) if self.uploads else None
                    if data is not None:  # this frame's vertices (see PyrenderBackend)
                        GL.glBindBuffer(GL.GL_ARRAY_BUFFER, prim._buffers[0])
                        GL.glBufferSubData(GL.GL_ARRAY_BUFFER, 0, data.nbytes, data)
                    n = 1 if prim.poses is None else len(prim.poses)
                    if prim.indices is not None:
                        GL.glDrawElementsInstanced(prim.mode, prim.indices.size, GL.GL_UNSIGNED_INT,
                                                   ctypes.c_void_p(0), n)
                    else:
                        GL.glDrawArraysInstanced(prim.mode, 0, len(prim.positions), n)
            GL.glBindVertexArray(0)
            GL.glUseProgram(0)
            GL.glFlush()
            if self.timings is not None:
                t1 = time.perf_counter()
                GL.glFinish()
                t2 = time.perf_counter()
                self.timings["draw"] += t1 - t0
                self.timings["raster"] += t2 - t1
            if flags & pyrender.RenderFlags.OFFSCREEN:
                t3 = time.perf_counter()
                out = self._read_main_framebuffer(scene, flags)
                if self.timings is not None:
                    self.timings["read"] += time.perf_counter() - t3
                return out
            return None

        def _configure_main_framebuffer(self):
            w, h = self.viewport_width, self.viewport_height
            if self._main_fb is not None and self._main_fb_dims == (w, h, self.samples):
                return
            self._delete_main_framebuffer()
            self._main_cb, self._main_db = GL.glGenRenderbuffers(2)
            self._main_cb_ms, self._main_db_ms = GL.glGenRenderbuffers(2)
            self._main_fb, self._main_fb_ms = GL.glGenFramebuffers(2)
            for fb, cb, db, n in ((self._main_fb, self._main_cb, self._main_db, 0),
                                  (self._main_fb_ms, self._main_cb_ms, self._main_db_ms,
                                   self.samples)):
                for rb, fmt in ((cb, GL.GL_RGBA8), (db, GL.GL_DEPTH_COMPONENT24)):
                    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
                    GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, n, fmt, w, h)
                GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, fb)
                GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0,
                                             GL.GL_RENDERBUFFER, cb)
                GL.glFramebufferRenderbuffer(GL.GL_DRAW_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT,
                                             GL.GL_RENDERBUFFER, db)
            self._main_fb_dims = (w, h, self.samples)

        def _read_main_framebuffer(self, scene, flags):
            w, h = self._main_fb_dims[:2]
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb_ms)
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, self._main_fb)
            GL.glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, self._main_fb)
            return _read_rgb(w, h)

        def read_colour_default(self):
            """Colour of the default framebuffer (OSMesa has no framebuffer objects)."""
            return _read_rgb(self.viewport_width, self.viewport_height)

    def _read_rgb(w, h):
        out = np.empty((h, w, 3), np.uint8)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        raw_read_pixels(0, 0, w, h, GL.GL_RGB, GL.GL_UNSIGNED_BYTE,
                        out.ctypes.data_as(ctypes.c_void_p))
        return out[::-1]

    class Offscreen(pyrender.OffscreenRenderer):
        """The process's pyrender renderer (see :func:`_shared_offscreen`)."""

        def _create(self):
            super()._create()
            self._renderer = ColourRenderer(self.viewport_width, self.viewport_height)
            self._renderer._program_cache = ProgramCache()

        def render_colour(self, scene, samples: int, background=frozenset(), uploads=None,
                          timings=None) -> np.ndarray:
            """(H, W, 3) uint8 picture of ``scene`` (a view: flipped rows, not a copy).

            ``background`` nodes are drawn after the other opaque ones; ``uploads`` maps
            primitives to new interleaved vertex data for this frame; with ``timings`` (a
            dict) the phases are timed, waiting for the rasteriser before the read-back.
            """
            self._platform.make_current()
            r = self._renderer
            r.viewport_width, r.viewport_height = self.viewport_width, self.viewport_height
            r.samples = samples
            r.background = background
            r.uploads = uploads
            r.timings = timings
            try:
                if self._platform.supports_framebuffers():
                    return r.render(scene, pyrender.RenderFlags.OFFSCREEN)
                r.render(scene, pyrender.RenderFlags.NONE)
                return r.read_colour_default()
            finally:
                r.uploads = None
                self._platform.make_uncurrent()

    _PR = Offscreen
    return _PR
