"""The public API, as it stood before the large modules were split (issue 21).

Moving code between modules must not change what ``hhtsim`` and its ``edit``, ``io`` and
``hht`` packages offer, nor what the old module paths offer: every name listed here was
importable before the split and must stay so, the same object wherever it is reached from.
"""

from __future__ import annotations

import importlib
import inspect

import pytest

import hhtsim

TOP_ALL = [
    "BVHError", "Beats", "BlendResult", "ConvergenceError", "Decomposition", "HHTSimError",
    "Humanoid", "Motion", "ParameterError", "QualityReport", "Scenario", "ScenarioError",
    "Signals", "Skeleton", "beats_from_audio", "beats_from_motion", "build_model",
    "check_motion", "decompose_together", "demo_motion", "demo_skeleton",
    "detect_over_decomposition", "detect_rest_frame", "drop_rest_frame", "emd",
    "fibonacci_relation", "forward_kinematics", "from_signals", "hilbert_spectrum",
    "instantaneous", "joint_groups", "load_scenario", "marginal_spectrum", "memd", "merge_imfs",
    "na_memd", "optimise_blend", "read_bvh", "read_report", "render_comparison",
    "render_contact_sheet", "render_thumbnail", "render_video", "repair", "replay", "resample",
    "retarget", "run_blend", "segment", "select_joints", "singular_imfs", "stft_spectrogram",
    "to_signals", "trim", "wafa", "write_blend", "write_bvh",
]

PACKAGE_ALL = {
    "hhtsim.edit": [
        "BlendResult", "RestPose", "bone_agreement", "joint_map", "prepare_blend", "rest_pose",
        "retarget", "run_blend", "skeleton_roles", "write_blend",
    ],
    "hhtsim.io": ["read_bvh", "write_bvh"],
    "hhtsim.hht": [
        "ConvergenceWarning", "Decomposition", "EMDConfig", "FibonacciReport", "HilbertSpectrum",
        "IMFSummary", "Instantaneous", "MEMDConfig", "MarginalSpectrum", "NAMEMDConfig",
        "OverDecompositionReport", "STFTSpectrogram", "SingularIMFReport", "WAFA",
        "as_signal_array", "decompose_together", "detect_over_decomposition", "emd",
        "fibonacci_relation", "frequency_edges", "hammersley_directions", "hilbert_spectrum",
        "imf_summary", "instantaneous", "marginal_spectrum", "mean_envelope", "memd", "merge_imfs",
        "merge_over_decomposed", "na_memd", "segment_bounds", "singular_imfs", "stft_spectrogram",
        "wafa", "zero_crossing_freq_hz",
    ],
}

#: Each split module's ``__all__`` before the split.
MODULE_ALL = {
    "hhtsim.edit.blend": [
        "BlendResult", "PreparedBlend", "PreparedDance", "beat_alignment_report",
        "decompose_prepared", "decomposition_cache_key", "like_accent_options", "prepare_blend",
        "run_blend", "write_blend",
    ],
    "hhtsim.edit.retarget": [
        "CORE_ROLES", "ROLES", "RestPose", "bone_agreement", "end_effector_agreement",
        "joint_map", "leg_length_m", "legs_of", "lowest_point_m", "rest_pose", "retarget",
        "skeleton_roles", "twist_joints",
    ],
    "hhtsim.edit.fidelity": [
        "BAND_SHARE_MIN", "END_EFFECTOR_CORR_MIN", "TREND_CUTOFF_HZ", "band_edges_hz", "bandpass",
        "bvh_round_trip_m", "cosine", "effector_positions", "energy_share", "lowpass",
        "measure_fidelity", "mean_pearson", "posture", "rotation_angles_deg", "trend_cutoff_hz",
    ],
    "hhtsim.io.scenario": [
        "OPERATIONS", "AlignSpec", "DecompositionSpec", "ImfSpec", "InputSpec", "Operation",
        "OutputSpec", "Scenario", "WeightSpec", "load_scenario", "resolve_data_root",
        "scenario_from_dict", "scenario_toml", "write_scenario",
    ],
    "hhtsim.hht.spectra": [
        "Instantaneous", "HilbertSpectrum", "MarginalSpectrum", "instantaneous",
        "hilbert_spectrum", "marginal_spectrum", "frequency_edges",
    ],
    "hhtsim.hht.memd": [
        "MEMDConfig", "NAMEMDConfig", "ConvergenceWarning", "memd", "na_memd", "mean_envelope",
        "STOP_RULES",
    ],
}

#: Further names the old module paths offered that the project (code or tests) reaches for:
#: the public top-level names outside ``__all__`` and the private ones other modules import.
MODULE_ALSO = {
    "hhtsim.edit.blend": ["_apply"],
    "hhtsim.edit.retarget": [
        "END_EFFECTOR_WARN_DEG", "floor_height_m", "missing_core_roles", "natural_values",
    ],
    "hhtsim.edit.fidelity": [],
    "hhtsim.io.scenario": [
        "ALIGN_KEYS", "BEAT_KEYS", "BEAT_SOURCES", "Curve", "DATA_ENV", "DECOMPOSITION_KEYS",
        "DEFAULT_FADE_S", "FLOOR_MODES", "INPUT_KEYS", "LENGTH_MODES", "METHODS", "MODES",
        "OUTPUT_KEYS", "REPRESENTATIONS", "REST_FRAME", "REST_POSE", "ROOT_MODES", "TOP_KEYS",
    ],
    "hhtsim.hht.spectra": ["_as_imfs", "_as_instantaneous", "_check_fps"],
    "hhtsim.hht.memd": [
        "BATCH_BYTES", "Envelope", "SMALL_MODE", "TIME_BLOCK_BYTES", "UNIT_SUFFIXES",
        "_provenance", "channel_scale", "channel_units", "noise_std",
    ],
}


def _public(module) -> list[str]:
    return sorted(n for n in dir(module) if not n.startswith("_") and not inspect.ismodule(getattr(module, n)))


def test_top_level_all_is_unchanged():
    assert sorted(hhtsim.__all__) == sorted(TOP_ALL)
    for name in TOP_ALL:
        assert getattr(hhtsim, name) is not None


def test_top_level_dir_is_unchanged():
    assert _public(hhtsim) == sorted([*TOP_ALL, "annotations", "lazy_exports"])


@pytest.mark.parametrize("package", sorted(PACKAGE_ALL))
def test_package_api_is_unchanged(package):
    module = importlib.import_module(package)
    assert sorted(module.__all__) == sorted(PACKAGE_ALL[package])
    assert _public(module) == sorted(PACKAGE_ALL[package])


@pytest.mark.parametrize("path", sorted(MODULE_ALL))
def test_old_module_paths_keep_their_names(path):
    module = importlib.import_module(path)
    assert sorted(module.__all__) == sorted(MODULE_ALL[path])
    for name in [*MODULE_ALL[path], *MODULE_ALSO[path]]:
        assert hasattr(module, name), f"{path}.{name} is gone"


def test_a_name_is_one_object_wherever_it_is_reached_from():
    for package, names in PACKAGE_ALL.items():
        module = importlib.import_module(package)
        for name in names:
            if name in TOP_ALL:
                assert getattr(hhtsim, name) is getattr(module, name), name
    for path, names in MODULE_ALL.items():
        module = importlib.import_module(path)
        package = importlib.import_module(path.rsplit(".", 1)[0])
        for name in names:
            if name in getattr(package, "__all__", ()):
                assert getattr(package, name) is getattr(module, name), f"{path}.{name}"


def test_top_level_functions_stay_functions_after_their_modules_load():
    """hhtsim.repair and hhtsim.replay share their names with modules of hhtsim.physics: once
    those modules are imported, the package attribute is the module (Python binds a loaded
    submodule on its package). The top level must still give the functions."""
    import subprocess
    import sys

    code = ("import hhtsim.physics.repair, hhtsim.physics.replay, hhtsim, inspect; "
            "assert inspect.isfunction(hhtsim.repair), hhtsim.repair; "
            "assert inspect.isfunction(hhtsim.replay), hhtsim.replay")
    subprocess.run([sys.executable, "-c", code], check=True)
