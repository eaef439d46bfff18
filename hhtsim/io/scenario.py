"""Blend scenarios: TOML recipes -> frozen dataclasses, checked before any heavy work.

A scenario names its dances, how they are aligned and decomposed, the operations on the
decompositions, the output, and a ``[check]`` table for the physics gate::

    description = "Fig. 2: Perfume upper body on salsa steps"

    [inputs.salsa]                    # one table per dance; the name is used below
    file = "cmu/60_01_scaled.bvh"     # under the data root (--data, HHTSIM_DATA) or next to this file
    span = [0.1, 0.9]                 # relative part of the clip (or start_s / end_s / duration_s)
    max_duration_s = 10.0
    beats = { joints = "feet", tempo_range_bpm = [120, 240] }

    [inputs.perfume]
    file = "perfume/aachan.bvh"

    [align]
    length = "crop"                   # crop | loop | stretch
    beats = true                      # piecewise-linear warp onto the base dance's beat grid

    [decomposition]
    method = "na-memd"
    seed = 0

    [[operations]]
    op = "replace"
    from = "perfume"
    joints = "upper"
    imfs = "all"

    [output]
    skeleton = "salsa"                # the base dance: its skeleton, timing and root placement
    fps = 40

An operation's ``gain``, ``weight`` and ``trend`` may vary over the output's time (keyframes
``[[time_s, value], ...]``) and ``weight`` and ``trend`` between joint groups
(``trend = { arms = 1.0, spine = 0.0 }``): :class:`WeightSpec`. Every operation but ``merge``
may take a window (``span`` or ``start_s`` / ``end_s``) faded in and out over ``fade_s``.

Every table rejects unknown keys, naming the file, the table, the key and the valid keys.
Times are in seconds or fractions of a clip and IMFs are chosen by index (1 = fastest,
-1 = slowest), by range, by count from either end or by frequency band, so a scenario does not
depend on one file's frame numbers. Checks that need the data (files present, IMF indices
within what the clip can hold, joint maps, frame rates) run in :mod:`hhtsim.edit.blend` before
decomposing.

The format's pieces live in modules of their own, and every name is importable from here:
the keys, choices and value checks in :mod:`hhtsim.io.scenario_schema`, the dataclasses
(:class:`Scenario` and its tables) in :mod:`hhtsim.io.scenario_specs`, reading in
:mod:`hhtsim.io.scenario_parse` and writing in :mod:`hhtsim.io.scenario_write`.
"""

from __future__ import annotations

from .scenario_parse import load_scenario, scenario_from_dict
from .scenario_schema import (  # noqa: F401  (the keys and choices stay importable from here)
    ALIGN_KEYS,
    BEAT_KEYS,
    BEAT_SOURCES,
    DATA_ENV,
    DECOMPOSITION_KEYS,
    DEFAULT_FADE_S,
    FLOOR_MODES,
    INPUT_KEYS,
    LENGTH_MODES,
    METHODS,
    MODES,
    OPERATIONS,
    OUTPUT_KEYS,
    REPRESENTATIONS,
    REST_FRAME,
    REST_POSE,
    ROOT_MODES,
    TOP_KEYS,
)
from .scenario_specs import (  # noqa: F401
    AlignSpec,
    Curve,
    DecompositionSpec,
    ImfSpec,
    InputSpec,
    Operation,
    OutputSpec,
    Scenario,
    WeightSpec,
    resolve_data_root,
)
from .scenario_write import scenario_toml, write_scenario
__all__ = [
    "OPERATIONS",
    "AlignSpec",
    "DecompositionSpec",
    "ImfSpec",
    "InputSpec",
    "Operation",
    "OutputSpec",
    "Scenario",
    "WeightSpec",
    "load_scenario",
    "resolve_data_root",
    "scenario_from_dict",
    "scenario_toml",
    "write_scenario",
]
