"""hhtsim: physics-validated dance motion synthesis with the Hilbert-Huang transform."""

from . import _headless  # noqa: F401  (sets MUJOCO_GL / PYOPENGL_PLATFORM before any GL import)
from .errors import BVHError, ConvergenceError, HHTSimError, ParameterError, ScenarioError
from .io.bvh import read_bvh, write_bvh
from .motion.kinematics import forward_kinematics
from .motion.motion import Motion
from .motion.skeleton import Skeleton

__version__ = "0.1.0"

__all__ = [
    "BVHError",
    "ConvergenceError",
    "HHTSimError",
    "Motion",
    "ParameterError",
    "ScenarioError",
    "Skeleton",
    "forward_kinematics",
    "read_bvh",
    "write_bvh",
]
