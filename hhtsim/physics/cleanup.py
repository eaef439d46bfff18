"""The footskate cleanup's pass over a motion: which frames are plants, the drift walked back,
each plant held and released, the legs' IK and the smoothness guard (:func:`hhtsim.physics.repair.repair`
runs it; the array pieces are in :mod:`hhtsim.physics.footlock`, the order in the repair's
module docstring)."""

from __future__ import annotations

import numpy as np

from ..motion.ik import SOFT_IK_FRACTION, leg_ik
from ..motion.kinematics import global_transforms
from ..motion.motion import Motion
from ..motion.rotations import rotation_angles_deg
from .anatomy import anatomy
from .change import motion_change
from .footlock import runs as _runs
from .mjcf import Humanoid, world_rotation
from .thresholds import Thresholds

__all__ = ["BLEND_S", "HALFLIFE_FACTORS", "PLANT_MAX_SPEED_M_S", "PLANT_MIN_S", "REACH_SLACK_M", "SMOOTH_LIMIT",
           "feet_of", "hold_plants", "plant_turns", "shift_root", "source_feet", "walk_back"]

BLEND_S = 0.2          # corrections fade in and out over this many seconds
PLANT_MIN_S = 0.1      # with lock_sliding, a foot low this long is planted even while it slides


#: Feet in contact slower than this (m/s, for a 1.70 m figure) are held still by the repair;
#: faster ones are stepping (a walk's swing foot leaves the floor at 1-3 m/s).
PLANT_MAX_SPEED_M_S = 0.6


def _plants(contact: np.ndarray, sole_m: np.ndarray, height_m: float, hysteresis: float,
            fps: float, lock_sliding: bool) -> np.ndarray:
    """Frames to lock: the foot contacts, and with ``lock_sliding`` every run of at least
    PLANT_MIN_S in which the sole stays low (below ``height_m``, leaving above ``hysteresis``
    x it) however fast the foot slides there (a skating foot is low but too fast to count as
    a contact)."""
    from .footwork import _hysteresis

    if not lock_sliding:
        return contact
    low = _hysteresis(sole_m <= height_m, sole_m <= hysteresis * height_m)
    edges = np.flatnonzero(np.diff(np.r_[0, low.astype(int), 0]))
    keep = np.zeros_like(low)
    for a, b in zip(edges[::2], edges[1::2]):
        if (b - a) / fps >= PLANT_MIN_S:
            keep[a:b] = True
    return contact | keep


def _plant_masks(report, feet_rep, th: Thresholds, body: Humanoid, fps: float, lock_sliding: bool,
                 trim: bool = False) -> dict:
    """side -> (T,) frames in which the repair holds that foot still (see the module docstring);
    with ``trim`` a long contact run is held from its first frame slower than a step to its
    last (a foot still landing or already lifting is not held back to the run's mean; the
    drift fit reads those frames too)."""
    out = {}
    for side in anatomy(body.skeleton).legs:
        fs = feet_rep[side]
        heights = fs.centres[..., 2] - fs.radii
        contact = np.asarray(report.series[f"contact_{side}"])
        if not lock_sliding:
            # the gate's contacts are low feet however fast they move: a run of them that lasts
            # a plant is held still however it slides (a skating foot); in a shorter one only
            # the frames slower than a step (a heel strike or toe-off brushing the floor)
            slip = fs.horizontal_slips(heights.argmin(axis=1))
            speed = np.linalg.norm(slip, axis=1) * fps
            slow = speed <= PLANT_MAX_SPEED_M_S * th.scale(body.height_m)
            held = contact & slow
            for a, b in _runs(contact):
                # from the first slow frame to the last: a foot still landing (or already
                # lifting) faster than a step at the run's ends is not held back to its mean
                inner = np.flatnonzero(slow[a:b]) if trim else np.array([0, b - a - 1])
                if (b - a) / fps >= PLANT_MIN_S and inner.size:
                    held[a + inner[0]:a + inner[-1] + 1] = True
            contact = held
        out[side] = _plants(contact, heights.min(axis=1), th.contact_height_m * th.scale(body.height_m),
                            th.hysteresis, fps, lock_sliding)
    return out


#: The repair's smoothness guard: peak joint acceleration and knee angular speed of the
#: cleanup's output at most this many times the input's (:func:`hhtsim.physics.change.motion_change`)...
SMOOTH_LIMIT = 1.2
#: ...else the release half-life is lengthened by these factors in turn (the smoothest is kept).
HALFLIFE_FACTORS = (1.0, 2.0, 4.0)


def _stood_slips(feet_rep: dict) -> dict:
    """side -> (T, 2) horizontal slip of the point each foot stands on (its lowest sphere)."""
    return {side: fs.horizontal_slips((fs.centres[..., 2] - fs.radii).argmin(axis=1))
            for side, fs in feet_rep.items()}


def feet_of(motion: Motion, body: Humanoid) -> dict:
    """side -> FootSpheres of ``motion`` on ``body`` (a replay without collisions)."""
    from .contacts import foot_spheres
    from .replay import replay

    rep = replay(motion, body, collisions=False, progress=False)
    return foot_spheres(body, rep.geom_xpos, rep.geom_xmat)


def source_feet(sources, body: Humanoid, th: Thresholds) -> dict:
    """What the ``sources``' own feet do: ``slips`` (side -> (T, 2) mean of :func:`_stood_slips`,
    their sliding), ``soles`` (side -> (T,) lowest sole height, world m: how deep they stand) and
    ``offset_m`` (the mean of their floor levels as the gate reads them)."""
    from .metrics import foot_labels

    slips, soles, offsets = [], [], []
    for m in sources:
        feet = feet_of(m, body)
        slips.append(_stood_slips(feet))
        soles.append({side: (fs.centres[..., 2] - fs.radii).min(axis=1) for side, fs in feet.items()})
        offsets.append(foot_labels(body, feet, th, m.fps).offset_m)
    offset = float(np.mean(offsets))
    return {"slips": {side: np.mean([s[side] for s in slips], axis=0) for side in slips[0]},
            "soles": {side: np.min([s[side] for s in soles], axis=0) for side in soles[0]},
            "offset_m": offset if np.isfinite(offset) else 0.0}


def plant_turns(motion: Motion, body: Humanoid, report, th: Thresholds) -> dict:
    """How much each foot of ``motion`` turns while it stands, measured on the motion itself.

    The frames are the gate's contacts of ``report`` (a check of ``motion`` on ``body``); of
    them, those in which the foot stands flat (:func:`~hhtsim.physics.footlock.flat_feet`,
    heel and toes level within the contact height) are its plants, the others rolls (heel
    strike, toe-off, on the toes). The turn of a step is the angle between the ankle's world
    orientations at t - 1 and t.

    Returns
    -------
    dict
        side -> ``plant_steps`` and ``contact_steps`` (frame steps with the foot flat, resp. in
        contact, at both ends), ``plant_steps_over_0_2_deg`` (plant steps turning more than 0.2
        degrees, the limit of issue 18), ``plant_turn_max_deg``, ``plant_turn_p99_deg`` (per frame, over
        the plant steps; ``None`` without any), ``contact_turn_p95_deg`` (over all contact
        steps, rolls included).
    """
    from .change import joint_world_positions
    from .footlock import flat_feet

    an = anatomy(motion.skeleton)
    feet = feet_of(motion, body)
    R, p = joint_world_positions(motion)
    out = {}
    for side, fs in feet.items():
        ankle = an.legs[side].ankle
        contact = np.asarray(report.series[f"contact_{side}"], dtype=bool)
        local = np.einsum("tba,tkb->tka", R[:, ankle], fs.centres - p[:, None, ankle])
        flat = flat_feet(local, fs.centres[..., 2] - fs.radii, contact, th.contact_height_m * th.scale(body.height_m))
        turn = rotation_angles_deg(R[:-1, ankle], R[1:, ankle])
        on_flat, on_contact = turn[flat[1:] & flat[:-1]], turn[contact[1:] & contact[:-1]]
        out[side] = {"plant_steps": int(on_flat.size), "contact_steps": int(on_contact.size),
                     "plant_steps_over_0_2_deg": int((on_flat > 0.2).sum()),
                     "plant_turn_max_deg": float(on_flat.max()) if on_flat.size else None,
                     "plant_turn_p99_deg": float(np.percentile(on_flat, 99)) if on_flat.size else None,
                     "contact_turn_p95_deg": float(np.percentile(on_contact, 95)) if on_contact.size else None}
    return out


def walk_back(motion: Motion, body: Humanoid, th: Thresholds, report, feet_rep, lock_sliding: bool,
               own: dict | None) -> tuple[Motion, np.ndarray]:
    """``motion`` with its root walked back along its plants' slips (step 1 of
    :mod:`hhtsim.physics.footlock`; with the sources' feet ``own``, along the slip beyond theirs
    wherever a foot is down), and that offset (T, 3), world m."""
    from .footlock import drift_correction

    T = motion.n_frames
    plants = _plant_masks(report, feet_rep, th, body, motion.fps, lock_sliding)
    drift = np.zeros((T, 3))
    if not plants:
        return motion, drift
    slips = {side: v for side, v in _stood_slips(feet_rep).items() if side in plants}
    if own:
        slips = {side: v - own["slips"][side] for side, v in slips.items()}
        # the slip beyond the sources' is drift wherever the foot is down, fast or not
        plants = {side: m | np.asarray(report.series[f"contact_{side}"], dtype=bool) for side, m in plants.items()}
    # without sources nothing tells the dance's own slides (a stamp, a swivel, a shuffle) from a
    # drift of the body but that a drift is shared by the plants: a robust fit keeps only that
    # (a slip the smooth correction does not explain loses its weight)
    drift[:, :2] = drift_correction(slips, plants, motion.fps, touching=bool(own), robust=not own)
    return motion.with_values(shift_root(motion, drift)), drift


def hold_plants(motion: Motion, body: Humanoid, th: Thresholds, report, feet_rep, fps: float,
               lock_sliding: bool = False, own: dict | None = None):
    """Corrected values, plants locked, the root drop (T,), the plant masks, the locked frames
    and the guard's figures (steps 2 and 3 of :mod:`hhtsim.physics.footlock`, on a motion whose
    drift :func:`walk_back` has taken out). With the sources' feet ``own`` their own sliding and
    sole heights are kept."""
    from .change import joint_world_positions
    from .footlock import RELEASE_HALFLIFE_S, flat_feet, plant_offsets

    sk = motion.skeleton
    an = anatomy(sk)
    T = motion.n_frames
    width = max(1, round(BLEND_S * fps))
    locked = _plant_masks(report, feet_rep, th, body, fps, lock_sliding, trim=True)
    if not locked:
        return motion.values.copy(), 0, np.zeros(T), {}, {}, {}
    n_plants = sum(1 for m in locked.values() for a, b in _runs(m) if b - a >= 2)
    own_slips, own_soles = (own["slips"], own["soles"]) if own else ({}, {})
    walked = motion
    R, p = joint_world_positions(walked)
    floor_z = th.floor_height_m + float(body.build.get("sole_offset_m", 0.0))
    legs = {side: (leg.hip, leg.knee, leg.ankle, leg.toe) for side, leg in an.legs.items()}
    local = {side: np.einsum("tba,tkb->tka", R[:, an.legs[side].ankle],
                             feet_rep[side].centres - p[:, None, an.legs[side].ankle])
             for side in locked}
    # where the soles go: on the floor; with sources the motion's own heights, lifted only out
    # of a floor deeper than the sources' own feet stand
    bottoms = {side: feet_rep[side].centres[..., 2] - feet_rep[side].radii for side in locked}
    soles = {side: np.maximum(bottoms[side].min(axis=1), np.minimum(floor_z, own_soles[side]))
             for side in own_soles if side in locked}
    # the foot is locked in orientation too where it stands flat (heel and toes level within
    # the gate's contact height); in a heel strike or toe-off it rolls about the point held
    flat = {side: flat_feet(local[side], bottoms[side], locked[side], th.contact_height_m * th.scale(body.height_m))
            for side in locked}
    best = None
    for factor in HALFLIFE_FACTORS:
        # 2. each plant locked in position and orientation, 3. released by inertialization
        halflife = factor * RELEASE_HALFLIFE_S * fps
        shifts, turns, still = {}, {}, {}
        for side in locked:
            leg = an.legs[side]
            shifts[side], turns[side], still[side] = plant_offsets(
                R[:, leg.ankle], p[:, leg.ankle], local[side], feet_rep[side].radii, locked[side],
                soles.get(side, floor_z), fps, halflife, own_slip=own_slips.get(side),
                sphere_R=feet_rep[side].rotations, every_frame=side in soles, flat=flat[side])
        drop = _reach_drop(p, an, shifts, width, (0.0 if own else REACH_SLACK_M) * th.scale(body.height_m))
        lowered = walked.with_values(shift_root(walked, -drop[:, None] * [0.0, 0.0, 1.0]))
        ik_shift = {side: shifts[side] + drop[:, None] * [0.0, 0.0, 1.0] for side in shifts}
        out = leg_ik(lowered, legs, ik_shift, turns)
        sm = motion_change(motion, out)["smoothness"]
        ratio = max(sm["acceleration_m_s2"]["ratio"], sm.get("knee_speed_deg_s", {}).get("ratio", 1.0))
        ratio = ratio if np.isfinite(ratio) else np.inf
        guard = {"release_halflife_s": halflife / fps, "rough_ratio": float(ratio)}
        if best is None or ratio < best[0]:
            best = (ratio, out.values, drop, guard, still)
        if ratio <= SMOOTH_LIMIT:
            break
    _ratio, values, drop, guard, still = best
    return values, n_plants, drop, locked, still, guard


#: Without sources a leg short of its target by up to this (m, for a 1.70 m figure) is left to
#: the soft IK (the foot stops a few mm short) and the root is lowered only by the rest: lowering
#: it lowers the swinging feet too, which then touch down early and slide. With sources every
#: sole is held at its own height frame by frame (swinging ones too), and the root is lowered by
#: all a leg falls short.
REACH_SLACK_M = 0.03


def _reach_drop(p: np.ndarray, an, shifts: dict, width: int, slack_m: float) -> np.ndarray:
    """(T,) metres to lower the root by where a leg cannot reach its ankle's target ``p`` (T, J,
    3, world m) + ``shifts[side]`` (T, 3) by more than ``slack_m``, smoothed over ``width``
    frames each side."""
    from scipy.ndimage import maximum_filter1d, uniform_filter1d

    drop = np.zeros(len(p))
    for side, shift in shifts.items():
        leg = an.legs[side]
        H, K, Aq = p[:, leg.hip], p[:, leg.knee], p[:, leg.ankle]
        # what the soft IK reaches exactly: the start of its soft zone, never below the leg's
        # own extension (a straight leg is lowered with, not bent, where it must reach further)
        L = np.linalg.norm(K - H, axis=1) + np.linalg.norm(Aq - K, axis=1)
        reach = np.maximum((1.0 - SOFT_IK_FRACTION) * L, np.minimum(np.linalg.norm(Aq - H, axis=1), L))
        tgt = Aq + shift
        horiz = np.linalg.norm((tgt - H)[:, :2], axis=1)
        vert_ok = np.sqrt(np.maximum(reach**2 - horiz**2, 0.0))
        need = (H[:, 2] - tgt[:, 2]) - vert_ok
        drop = np.maximum(drop, np.where(np.linalg.norm(tgt - H, axis=1) > reach, need - slack_m, 0.0))
    if drop.any():
        drop = uniform_filter1d(maximum_filter1d(drop, size=2 * width + 1), size=2 * width + 1)
    return drop


def shift_root(motion: Motion, d_world_m: np.ndarray) -> np.ndarray:
    """Values with the body's moving root moved by ``d_world_m`` (T, 3) metres (world, Z up)."""
    sk = motion.skeleton
    values = motion.values.copy()
    root = sk.moving_roots[-1]
    if not sk.has_position[root] or not np.any(d_world_m):
        return values
    T = motion.n_frames
    par = int(sk.parents[root])
    R_par = global_transforms(motion)[0][:, par] if par >= 0 else np.broadcast_to(np.eye(3), (T, 3, 3))
    d_file = (np.asarray(d_world_m, dtype=float) @ world_rotation(sk)) / sk.length_unit_m
    values[:, sk.position_columns[root]] += np.einsum("tba,tb->ta", R_par, d_file)  # parent frame
    return values
