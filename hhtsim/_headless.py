"""Headless OpenGL selection for MuJoCo and pyrender.

Both libraries read their platform from the environment when first imported, and must agree:
``MUJOCO_GL`` and ``PYOPENGL_PLATFORM`` are set together to "egl" (Mesa's EGL works with no
display) unless the user already chose. If only one is set, the other follows it. EGL falls
back to OSMesa when no EGL library can be found. Set ``HHTSIM_GL=osmesa`` to force OSMesa.
"""

from __future__ import annotations

import ctypes.util
import os

__all__ = ["gl_backend"]

_VALID = ("egl", "osmesa", "glfw")


def _choose() -> str:
    forced = os.environ.get("HHTSIM_GL", "").lower()
    if forced in _VALID:
        return forced
    for var in ("MUJOCO_GL", "PYOPENGL_PLATFORM"):
        val = os.environ.get(var, "").lower()
        if val in _VALID:
            return val
    if ctypes.util.find_library("EGL"):
        return "egl"
    if ctypes.util.find_library("OSMesa"):
        return "osmesa"
    return "egl"


def _apply() -> str:
    backend = _choose()
    os.environ["MUJOCO_GL"] = backend
    if backend == "glfw":
        os.environ.pop("PYOPENGL_PLATFORM", None)
    else:
        os.environ["PYOPENGL_PLATFORM"] = backend
    return backend


_BACKEND = _apply()


def gl_backend() -> str:
    """The OpenGL platform hhtsim selected: "egl", "osmesa" or "glfw"."""
    return _BACKEND
