"""Artefacts of known size injected into clean motion, to measure what the physics gate detects.

Every function takes a clean :class:`~hhtsim.motion.motion.Motion` and returns an edited copy
(the input is never changed); the same arguments give the same result. The returned motion's
``meta["artefact"]`` says what was done: the kind, the size asked for, the frames touched and,
for the contact artefacts, the penetration depth MuJoCo measured on the humanoid.

Sizes
-----
``shift_floor``
    Every joint and End Site moves by exactly ``offset_m`` along the world's up axis.
``drift_root``
    The body slides horizontally by ``mm_per_frame_at_30fps`` x 30 / fps millimetres per frame
    (a speed of 30 x that mm/s) in every frame in which a foot is planted in the original; the
    drift accumulates (held, not undone, while no foot is planted).
``leg_jitter``
    ``amplitude_deg`` x sin(2 pi f t + phase) is added to every rotation channel of the hips,
    knees and ankles.
``hand_into_chest``, ``forearms_through_each_other``, ``shin_through_shin``
    An analytic two-bone IK (:func:`hhtsim.motion.ik.two_bone_ik`, the elbow or knee kept
    in the plane of the original pose) drives a wrist or ankle onto a target; the target's
    distance along one direction is then tuned frame by frame from MuJoCo replays until the
    deepest contact between the named geoms is ``depth_m`` (to CALIBRATION_TOL) in every frame of
    the window. The edit eases in and out over RAMP_S before and after the window.
"""

from .artefacts_base import (  # noqa: F401  (PLANT_* and CALIBRATION_ITERS: the old names)
    CALIBRATION_ITERS,
    CALIBRATION_TOL,
    PLANT_HEIGHT_M,
    PLANT_SPEED_M_S,
    RAMP_S,
    limb_chains,
    limb_penetration,
    part_geoms,
)
from .artefacts_feet import drift_root, feet_down, foot_plants, leg_jitter, shift_floor
from .artefacts_limbs import forearms_through_each_other, hand_into_chest, shin_through_shin

__all__ = [
    "CALIBRATION_TOL",
    "RAMP_S",
    "drift_root",
    "feet_down",
    "foot_plants",
    "forearms_through_each_other",
    "hand_into_chest",
    "leg_jitter",
    "limb_chains",
    "limb_penetration",
    "part_geoms",
    "shift_floor",
    "shin_through_shin",
]
