"""hhtsim: physics-validated dance motion synthesis with the Hilbert-Huang transform.

The names here are the everyday API; each also lives in its layer's package
(``hhtsim.motion``, ``hhtsim.io``, ``hhtsim.hht``, ``hhtsim.beats``, ``hhtsim.render``).
"""

from . import _headless  # noqa: F401  (sets MUJOCO_GL / PYOPENGL_PLATFORM before any GL import)
from .beats import Beats, beats_from_audio, beats_from_motion, segment
from .errors import BVHError, ConvergenceError, HHTSimError, ParameterError, ScenarioError
from .hht import (
    Decomposition,
    detect_over_decomposition,
    emd,
    fibonacci_relation,
    hilbert_spectrum,
    instantaneous,
    marginal_spectrum,
    memd,
    merge_imfs,
    na_memd,
    singular_imfs,
    stft_spectrogram,
    wafa,
)
from .io.bvh import read_bvh, write_bvh
from .motion.demo import demo_motion, demo_skeleton
from .motion.groups import joint_groups, select_joints
from .motion.kinematics import forward_kinematics
from .motion.motion import Motion
from .motion.ops import detect_rest_frame, drop_rest_frame, resample, trim
from .motion.represent import Signals, from_signals, to_signals
from .motion.skeleton import Skeleton

from ._version import __version__

__all__ = [
    "BVHError",
    "Beats",
    "ConvergenceError",
    "Decomposition",
    "HHTSimError",
    "Motion",
    "ParameterError",
    "ScenarioError",
    "Signals",
    "Skeleton",
    "beats_from_audio",
    "beats_from_motion",
    "demo_motion",
    "demo_skeleton",
    "detect_over_decomposition",
    "detect_rest_frame",
    "drop_rest_frame",
    "emd",
    "fibonacci_relation",
    "forward_kinematics",
    "from_signals",
    "hilbert_spectrum",
    "instantaneous",
    "joint_groups",
    "marginal_spectrum",
    "memd",
    "merge_imfs",
    "na_memd",
    "read_bvh",
    "resample",
    "segment",
    "select_joints",
    "singular_imfs",
    "stft_spectrogram",
    "to_signals",
    "trim",
    "wafa",
    "write_bvh",
]
