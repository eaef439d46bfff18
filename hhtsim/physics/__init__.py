"""hhtsim.physics: a MuJoCo humanoid from the skeleton, exact replay, plausibility metrics,
the quality report and penalty, and repair (see DESIGN.md).

The names below load on first use, so ``import hhtsim.physics`` does not import MuJoCo.
"""

from __future__ import annotations

import importlib

_LAZY = {
    "build_model": "mjcf", "load_model": "mjcf", "save_model": "mjcf", "find_model": "mjcf",
    "Humanoid": "mjcf", "replay": "replay", "Replay": "replay", "check_motion": "check",
    "QualityReport": "report", "read_report": "report", "Thresholds": "thresholds",
    "read_thresholds": "thresholds", "root_wrench": "dynamics", "repair": "repair",
    "optimise_blend": "optimise",
}
__all__ = ["Humanoid", "QualityReport", "Replay", "Thresholds", "build_model", "check_motion", "find_model",
           "load_model", "optimise_blend", "read_report", "read_thresholds", "repair", "replay",
           "root_wrench", "save_model"]


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'hhtsim.physics' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
