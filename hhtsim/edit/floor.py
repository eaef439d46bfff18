"""A blend's feet: on the base dance's floor, plants locked, the base's root trend kept.

The ``[output]`` passes after the operations: ``floor`` (:func:`_onto_the_floor`),
``lock_plants`` (:func:`_lock_plants`) and ``keep_root_trend`` (:func:`_keep_root_trend`).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..hht.decomposition import Decomposition
from ..motion.groups import select_joints
from ..motion.motion import Motion
from . import ops as _ops
from .align import ground_transform
from .checks import _channel_joint
from .prepare import PreparedBlend
from .retarget import floor_height_m, leg_length_m, lowest_point_m


#: A dance stands in a frame when its lowest point is within this fraction of its leg length
#: of its floor (its median lowest point): 5 cm for an 0.8 m leg; jumps and lifts go higher.
_STANDING_FRACTION = 0.06


def _standing(motion: Motion) -> np.ndarray:
    """(T,) frames in which a dance stands on its floor (:data:`_STANDING_FRACTION`)."""
    low = lowest_point_m(motion)
    leg = leg_length_m(motion.skeleton) or 0.8
    return low - np.median(low) < _STANDING_FRACTION * leg


def _onto_the_floor(prep: PreparedBlend, motion: Motion, records, mode: str) -> tuple[Motion, dict | None]:
    """Stand a blend whose operations touch the root or the legs on the base dance's floor.

    Such a blend (a trend of one dance under the IMFs of another, legs of one dance under the
    root of another) has no reason to keep its feet on the floor: its pelvis height and its leg
    angles come from different dances. ``mode = "base"``: in every frame in which the base
    dance and every dance those operations take from stand on their floors, the blend is
    lifted or lowered so its lowest point is on the base dance's floor; between such frames
    (jumps, lifts) the lift is interpolated, so the blend's own flight stays. ``"median"``: one
    constant lift, so the median lowest point is the base's. Other blends are left as they are.
    """
    sk = motion.skeleton
    legs = set(select_joints(sk, "lower"))
    touching = [r for r in records if r.get("_mask") is not None and not r.get("skipped")
                and {prep.channel_names[c].split("/", 1)[0] for c in np.flatnonzero(r["_mask"])} & legs]
    if not touching:
        return motion, None
    base = prep.dances[prep.base].aligned
    floor = floor_height_m(base)
    low = lowest_point_m(motion)
    if mode == "median":
        lift = np.full(motion.n_frames, floor - float(np.median(low)))
        standing = None
    else:
        standing = _standing(base)
        for name in {r["from"] for r in touching if r.get("from")} - {prep.base}:
            standing &= _standing(prep.dances[name].aligned)
        if standing.any():
            frames = np.flatnonzero(standing)
            lift = np.interp(np.arange(motion.n_frames), frames, (floor - low)[frames])
        else:  # every frame in the air in some dance: keep the median on the floor at least
            lift = np.full(motion.n_frames, floor - float(np.median(low)))
    info = {"mode": mode, "lift_m": float(np.median(lift)), "lift_min_m": float(lift.min()),
            "lift_max_m": float(lift.max()),
            "standing_frames": None if standing is None else float(standing.mean())}
    return ground_transform(motion, 0.0, (0.0, 0.0), (0.0, 0.0), lift), info


def _touches_legs_or_root(prep: PreparedBlend, records) -> bool:
    """Whether an operation changes a channel of the legs or of a moving root."""
    sk = prep.dances[prep.base].aligned.skeleton
    joints = set(select_joints(sk, "lower")) | {sk.joint_names[j] for j in sk.moving_roots}
    return any(r.get("_mask") is not None and not r.get("skipped")
               and {_channel_joint(prep.channel_names[c]) for c in np.flatnonzero(r["_mask"])} & joints
               for r in records)


def _keep_root_trend(prep: PreparedBlend, decs: Mapping[str, Decomposition], result: Decomposition) -> Decomposition:
    """``[output] keep_root_trend``: the base dance's trend in the moving roots' channels (its
    travel, heading and pelvis height), whatever the operations put there."""
    sk = prep.dances[prep.base].aligned.skeleton
    roots = {sk.joint_names[j] for j in sk.moving_roots}
    mask = np.array([_channel_joint(n) in roots for n in prep.channel_names])
    return _ops.mix_trend(result, decs[prep.base], 1.0, mask) if mask.any() else result


def _lock_plants(prep: PreparedBlend, motion: Motion, records) -> tuple[Motion, dict]:
    """``[output] lock_plants``: pin the base dance's foot plants on the blend.

    The plants are the base dance's (aligned, on the output frames; :func:`foot_plants`): its
    IMFs carry the steps, its floor and clock are the blend's. They are pinned with the
    retargeting's leg IK (:func:`pin_plants`: the blend's planted foot held at its own mean
    position over the plant, moving as the base's foot does, its sole at the base's planted
    height). "auto" does so when an operation changes the legs or the root. The report has the
    plants and the horizontal speed of feet near the floor (:func:`near_floor_foot_speed`) in
    the blend before and after, and in every aligned dance.
    """
    from .plants import floor_level_m, foot_plants, near_floor_foot_speed, pin_plants, plant_report, world_points_m
    from .retarget import legs_of

    mode = prep.scenario.output.lock_plants
    base = prep.dances[prep.base].aligned
    sk = motion.skeleton
    legs = legs_of(sk)
    leg_m = leg_length_m(sk)
    info: dict = {"mode": mode, "of": prep.base}
    on = mode is True or (mode == "auto" and _touches_legs_or_root(prep, records))
    if not on or not legs or not leg_m:
        info["locked"] = False
        return motion, info
    P_ref, P_blend = world_points_m(base), world_points_m(motion)
    floor = floor_level_m(P_ref, legs)
    # floor = "keep" leaves the blend where its operations put it: its own floor
    floor_t = floor if prep.scenario.output.floor != "keep" else floor_level_m(P_blend, legs)
    plants = foot_plants(P_ref, legs, leg_m, base.fps, floor)
    out = pin_plants(base, legs, motion, legs, plants, floor_ref_m=floor, floor_m=floor_t,
                     swing_clearance=True)
    info.update({
        "locked": True,
        "plants": {"base": plant_report(P_ref, legs, plants),
                   "before": plant_report(P_blend, legs, plants),
                   "after": plant_report(world_points_m(out), legs, plants)},
        "near_floor_foot_speed": {"blend_before": near_floor_foot_speed(motion, legs),
                                  "blend": near_floor_foot_speed(out, legs),
                                  **{n: near_floor_foot_speed(d.aligned, legs) for n, d in prep.dances.items()}},
    })
    return out, info
