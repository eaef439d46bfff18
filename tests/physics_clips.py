"""Shared, cached physics results for the physics tests (each real clip replayed once per run).

Not a test module: ``from physics_clips import clip``. ``lru_cache`` shares the work between
test files, which session fixtures defined in one module cannot.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from conftest import DATA_DIR, real_bvh

import hhtsim


@dataclass(frozen=True)
class Clip:
    raw: object          # the file as read (every frame)
    motion: object       # rest frame dropped
    humanoid: object     # built with the clip as reference
    replay: object       # replay of ``raw`` (every frame)


@cache
def clip(relative: str) -> Clip:
    """Read, build and replay one real file (skips the test when the data is absent)."""
    from hhtsim.physics.mjcf import build_model
    from hhtsim.physics.replay import replay

    path = real_bvh(relative)
    raw = hhtsim.read_bvh(path)
    motion = hhtsim.drop_rest_frame(raw)
    humanoid = build_model(raw.skeleton, reference=motion)
    return Clip(raw, motion, humanoid, replay(raw, humanoid, progress=False))


def relative(path) -> str:
    return path.relative_to(DATA_DIR).as_posix()
