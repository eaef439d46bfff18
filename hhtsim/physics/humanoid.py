"""The generated humanoid as hhtsim holds it, and how each BVH joint is driven in MuJoCo.

:class:`Humanoid` (the MJCF text, the skeleton it replays, the body of each joint, the feet,
the figure's height and mass), the compiled-model cache, and the joint layout
(:class:`JointPlan`, :func:`joint_plan`, :func:`joint_names_for`, :func:`world_rotation`).
:mod:`hhtsim.physics.mjcf` builds humanoids; :mod:`hhtsim.physics.replay` and the metrics
drive and read them. Both import this module, which imports neither.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import Y_UP_TO_Z_UP
from ..motion.motion import Motion
from ..motion.skeleton import POSITION_CHANNELS, ROTATION_CHANNELS, Skeleton

__all__ = ["Humanoid", "JointPlan", "joint_names_for", "joint_plan", "world_rotation"]


@dataclass(frozen=True, eq=False)
class Humanoid:
    """A generated MuJoCo humanoid and what hhtsim needs to drive and read it.

    Attributes
    ----------
    xml : str
        The MJCF text (with the metadata element :data:`METADATA_NAME`).
    skeleton : Skeleton
        The BVH skeleton the model replays exactly.
    joint_bodies : tuple of str [length J]
        MuJoCo body name of each BVH joint, in ``skeleton.joint_names`` order.
    foot_geoms : Mapping side -> tuple of str
        Geom names of the left and right foot (heel capsule first).
    geom_parts : Mapping geom name -> part
        ``"torso"``, ``"head"``, ``"left_arm"``, ``"left_hand"``, ``"left_leg"``,
        ``"left_foot"``, (and right), ``"floor"``.
    height_m : float
        The figure's height (crown to sole), metres: what the thresholds scale with.
    mass_kg : float
        Total mass of the bodies (geom volumes at ``density_kg_m3``).
    build : Mapping
        How it was built (options, reference clip, rest pose used), for provenance.
    """

    xml: str
    skeleton: Skeleton
    joint_bodies: tuple[str, ...]
    foot_geoms: Mapping[str, tuple[str, ...]]
    geom_parts: Mapping[str, str]
    height_m: float
    mass_kg: float
    build: Mapping = field(default_factory=dict)

    def __post_init__(self):
        object.__setattr__(self, "foot_geoms", MappingProxyType(
            {k: tuple(v) for k, v in self.foot_geoms.items()}))
        object.__setattr__(self, "geom_parts", MappingProxyType(dict(self.geom_parts)))
        object.__setattr__(self, "build", MappingProxyType(dict(self.build)))

    @cached_property
    def sha256(self) -> str:
        return hashlib.sha256(self.xml.encode()).hexdigest()

    def model(self):
        """The compiled ``mujoco.MjModel`` (compiled once per process for this XML)."""
        return _compiled(self.xml)

    def check_motion(self, motion: Motion) -> None:
        """Raise a ParameterError unless ``motion`` is on the skeleton this model was built for."""
        a, b = self.skeleton, motion.skeleton
        if not a.same_layout(b):
            missing = [n for n in b.joint_names if n not in a.joint_names][:3]
            extra = f" (joints {missing} are not in the model)" if missing else ""
            raise ParameterError(
                f"the model was built for another skeleton: {a.n_joints} joints / "
                f"{a.n_channels} channels vs the motion's {b.n_joints} / {b.n_channels}{extra}; "
                "build one for this file with `hhtsim model build FILE.bvh -o MODEL.xml`"
            )
        bad = _offset_mismatch(a, b)
        if bad.size or a.up_axis != b.up_axis or not np.array_equal(
                a.position_replaces_offset, b.position_replaces_offset):
            what = (f"joint {b.joint_names[bad[0]]!r} has another OFFSET"
                    if bad.size else "the up axis or position-channel convention differs")
            raise ParameterError(
                f"the model was built for another skeleton: {what}; build one for this file "
                "with `hhtsim model build FILE.bvh -o MODEL.xml`"
            )

    def body_ids(self) -> np.ndarray:
        """(J,) MuJoCo body id of each BVH joint."""
        import mujoco

        m = self.model()
        return np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n) for n in self.joint_bodies])

    def geom_ids(self, names) -> np.ndarray:
        import mujoco

        m = self.model()
        return np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, n) for n in names], dtype=int)


_MODELS: dict[str, object] = {}


def _compiled(xml: str):
    key = hashlib.sha256(xml.encode()).hexdigest()
    model = _MODELS.get(key)
    if model is None:
        import mujoco

        try:
            model = mujoco.MjModel.from_xml_string(xml)
        except ValueError as exc:
            raise ParameterError(f"MuJoCo cannot compile the model: {exc}") from None
        _MODELS[key] = model
    return model


def _offset_mismatch(a: Skeleton, b: Skeleton) -> np.ndarray:
    """Joints (indices) whose OFFSETs differ in metres by more than 1 um. A joint whose position
    channels replace its OFFSET in both does not count: there the OFFSET never reaches a pose
    (a Bandai file's root OFFSET is its first frame's position, another in every clip)."""
    d = np.abs(a.offsets * a.length_unit_m - b.offsets * b.length_unit_m).max(axis=1)
    unused = a.position_replaces_offset & b.position_replaces_offset
    return np.flatnonzero((d > 1e-6) & ~unused)


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    x, y, z, w = np.moveaxis(Rotation.from_matrix(R.reshape(-1, 3, 3)).as_quat(), -1, 0)
    return np.stack([w, x, y, z], axis=-1).reshape(R.shape[:-2] + (4,))


def world_rotation(sk: Skeleton) -> np.ndarray:
    """(3, 3) rotation from the file's axes to hhtsim's world (Z up)."""
    return Y_UP_TO_Z_UP if sk.up_axis == "Y" else np.eye(3)


@dataclass(frozen=True)
class JointPlan:
    """How each BVH joint is driven in MuJoCo (what :mod:`replay` fills in)."""

    free: tuple[int, ...]        # joints whose body has a free joint (world children)
    mocap: tuple[int, ...]       # placeholder roots: mocap bodies
    world: tuple[int, ...]       # world children (free, mocap, or fixed roots)
    slides: tuple[int, ...]      # non-free joints with position channels
    hinges: tuple[int, ...]      # non-free, non-mocap joints with rotation channels


def joint_plan(sk: Skeleton) -> JointPlan:
    """Which joints get free, mocap, slide and hinge joints (see the module docstring)."""
    placeholders = set(sk.placeholder_roots)
    moving = set(sk.moving_roots)
    world = tuple(j for j in range(sk.n_joints) if sk.parents[j] < 0 or j in moving)
    free = tuple(j for j in world if j not in placeholders and sk.has_position[j])
    mocap = tuple(j for j in world if j in placeholders)
    slides = tuple(j for j in range(sk.n_joints) if sk.has_position[j] and j not in world)
    hinges = tuple(j for j in range(sk.n_joints)
                   if sk.has_rotation[j] and j not in free and j not in mocap)
    return JointPlan(free=free, mocap=mocap, world=world, slides=slides, hinges=hinges)


def joint_names_for(sk: Skeleton, bodies: tuple[str, ...], j: int) -> tuple[list[str], list[str]]:
    """MuJoCo joint names of BVH joint ``j``: (slides in X, Y, Z order, hinges in channel order)."""
    slides = [f"{bodies[j]}:{c}" for c in POSITION_CHANNELS] if sk.has_position[j] else []
    hinges = [f"{bodies[j]}:{c}" for c in sk.channels[j] if c in ROTATION_CHANNELS]
    return slides, hinges
