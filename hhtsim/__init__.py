"""hhtsim: physics-validated dance motion synthesis with the Hilbert-Huang transform."""

from . import _headless  # noqa: F401  (sets MUJOCO_GL / PYOPENGL_PLATFORM before any GL import)
from .errors import BVHError, ConvergenceError, HHTSimError, ParameterError, ScenarioError
from .io.bvh import read_bvh, write_bvh
from .motion.kinematics import forward_kinematics
from .motion.demo import demo_motion, demo_skeleton
from .motion.groups import joint_groups, select_joints
from .motion.motion import Motion
from .motion.ops import detect_rest_frame, drop_rest_frame, resample, trim
from .motion.represent import Signals, from_signals, to_signals
from .motion.skeleton import Skeleton
from .hht.memd import memd, na_memd
from .hht.emd import emd

__version__ = "0.1.0"

__all__ = [
    "BVHError",
    "ConvergenceError",
    "HHTSimError",
    "Motion",
    "Signals",
    "demo_motion",
    "demo_skeleton",
    "detect_rest_frame",
    "drop_rest_frame",
    "from_signals",
    "joint_groups",
    "resample",
    "select_joints",
    "to_signals",
    "trim",
    "ParameterError",
    "ScenarioError",
    "Skeleton",
    "forward_kinematics",
    "read_bvh",
    "write_bvh",
    "memd",
    "na_memd",
    "emd",
]
