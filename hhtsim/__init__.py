"""hhtsim: physics-validated dance motion synthesis with the Hilbert-Huang transform.

The names here are the everyday API; each also lives in its layer's package. The layers,
lowest first (a module imports only from layers below its own): ``hhtsim.errors`` and the
private helpers, ``hhtsim.motion``, ``hhtsim.io``, ``hhtsim.hht`` (arrays only), ``hhtsim.beats``
and ``hhtsim.edit``, ``hhtsim.physics``, ``hhtsim.render``, ``hhtsim.analysis`` (the paper's
analysis of dances), ``hhtsim.batch`` (the batch gate on dask), ``hhtsim.cli``.
They are imported on first use (PEP 562), so ``import hhtsim`` and the command line start
fast; scipy.signal, numba and librosa load only when something needs them.
"""

from __future__ import annotations

try:
    from . import _headless  # noqa: F401  (sets MUJOCO_GL / PYOPENGL_PLATFORM before any GL import)
    from ._lazy import lazy_exports
    from ._version import __version__
    from .errors import BVHError, ConvergenceError, HHTSimError, ParameterError, ScenarioError
except KeyboardInterrupt:  # Ctrl-C while the command line loads: its one line, not a traceback
    from .cli._loading import interrupted_while_loading

    interrupted_while_loading()
    raise

_LAZY = {
    "hhtsim.beats": ("Beats", "beats_from_audio", "beats_from_motion", "segment"),
    "hhtsim.hht": (
        "Decomposition", "decompose_together", "detect_over_decomposition", "emd",
        "fibonacci_relation", "hilbert_spectrum", "instantaneous", "marginal_spectrum", "memd",
        "merge_imfs", "na_memd", "singular_imfs", "stft_spectrogram", "wafa",
    ),
    "hhtsim.edit": ("BlendResult", "retarget", "run_blend", "write_blend"),
    "hhtsim.io.bvh": ("read_bvh", "write_bvh"),
    "hhtsim.io.scenario": ("Scenario", "load_scenario"),
    "hhtsim.physics": (
        "Humanoid", "QualityReport", "build_model", "check_motion", "optimise_blend",
        "read_report",
    ),
    # from their own modules: once hhtsim.physics.repair (the module) is imported, the package
    # attribute of that name is the module, not the function
    "hhtsim.physics.repair": ("repair",),
    "hhtsim.physics.replay": ("replay",),
    "hhtsim.render": ("render_comparison", "render_contact_sheet", "render_thumbnail", "render_video"),
    "hhtsim.motion.demo": ("demo_motion", "demo_skeleton"),
    "hhtsim.motion.groups": ("joint_groups", "select_joints"),
    "hhtsim.motion.kinematics": ("forward_kinematics",),
    "hhtsim.motion.motion": ("Motion",),
    "hhtsim.motion.ops": ("detect_rest_frame", "drop_rest_frame", "resample", "trim"),
    "hhtsim.motion.represent": ("Signals", "from_signals", "to_signals"),
    "hhtsim.motion.skeleton": ("Skeleton",),
}
_WHERE = {name: module for module, names in _LAZY.items() for name in names}
_SUBPACKAGES = ("motion", "io", "hht", "beats", "edit", "physics", "render", "analysis", "batch", "cli")

__all__ = sorted(
    ["BVHError", "ConvergenceError", "HHTSimError", "ParameterError", "ScenarioError", *_WHERE]
)


__getattr__, __dir__ = lazy_exports(__name__, _WHERE, globals(), _SUBPACKAGES)
