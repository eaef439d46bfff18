"""Foot plants: found on one motion, pinned on another with a leg IK.

A retargeted motion (or a blend whose operations change the legs or the root) moves its feet
with rotations made for another body: a foot the source holds still on the floor slides and
hovers on the result. :func:`foot_plants` finds the plants of a motion in a scale-free way and
:func:`pin_plants` puts them back on another motion of the same length.

Plants (:func:`foot_plants`)
----------------------------
Per foot (the foot joint, its descendants and their End Sites), in world metres, Z up:

* the floor is the clip's floor level: the median over frames of the lowest point of both feet;
* the foot's *sole* is its lowest point in each frame; the foot is low while the sole is within
  :data:`PLANT_HEIGHT_LEG` leg lengths of the floor, and stays low until it rises above
  :data:`PLANT_RELEASE_LEG` (hysteresis);
* the foot is slow while the horizontal speed of the point it stands on (the lowest point) is
  below :data:`PLANT_SPEED_LEG_S` leg lengths per second (smoothed over three frames);
* a plant is a run of low and slow frames of at least :data:`PLANT_MIN_S`.

Thresholds are fractions of the leg length (:func:`hhtsim.edit.retarget.leg_length_m`), so a
child's rig and a giant's find the same plants in the same dance.

Pinning (:func:`pin_plants`)
----------------------------
During each plant of the *reference* (the source, scaled by ``scale``), the result's ankle is
held at **its own mean position over the plant**, moving within the plant only as the
reference's ankle moves (scaled: a heel roll or a swivel on the ball stays, a slide that the
reference does not have goes). The result's own mean keeps the dance's path: the result's pelvis
already follows the (scaled) reference path, and the mean is where the result puts the foot, so
the corrections are the small in-plant slips, not the rigs' differences of proportion (hip width,
foot length). Vertically, the result's planted sole is put at the reference's planted sole
height above its floor (scaled) above the result's floor. Corrections fade in and out over
:data:`PIN_FADE_S` (2t^3 - 3t^2 + 1, :func:`hhtsim.motion.ik.smoothstep_blend`); a fade never
lowers a swinging foot's sole below the floor. A two-bone IK per leg (hip and knee rotate,
:func:`hhtsim.motion.ik.leg_ik`) moves the ankle while the foot keeps its world orientation, so
only rotation channels change and bone lengths stay exact.

:func:`plant_report` measures per foot the plant count, the median drift (horizontal
displacement of the planted ankle from where the plant starts, maximum over the plant) and the
planted sole and ankle heights, on the reference and on the result;
:func:`near_floor_foot_speed` the horizontal speed of feet near the floor (a trend swap's
skating feet).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..motion.ik import leg_ik, smoothstep_blend
from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion

__all__ = [
    "PIN_FADE_S",
    "PLANT_HEIGHT_LEG",
    "PLANT_MIN_S",
    "PLANT_RELEASE_LEG",
    "PLANT_SPEED_LEG_S",
    "Leg",
    "floor_level_m",
    "foot_plants",
    "near_floor_foot_speed",
    "pin_plants",
    "plant_report",
]

#: A foot is low while its sole is within this many leg lengths of the floor (3 cm for a
#: 0.85 m leg)...
PLANT_HEIGHT_LEG = 0.035
#: ... and stays low until its sole rises above this many (5 cm for a 0.85 m leg).
PLANT_RELEASE_LEG = 0.06
#: A low foot is planted while the point it stands on moves slower than this many leg lengths
#: per second horizontally (0.34 m/s for a 0.85 m leg; a stepping foot moves at 1-3 m/s).
PLANT_SPEED_LEG_S = 0.4
#: Shorter low-and-slow runs are a brush of the floor, not a plant.
PLANT_MIN_S = 0.1
#: Corrections fade in and out over this many seconds.
PIN_FADE_S = 0.15


@dataclass(frozen=True)
class Leg:
    """One leg's joints (indices into the skeleton).

    Attributes
    ----------
    hip, knee, ankle : int
        The thigh, shin and foot joints.
    toe : int or None
        The toe joint (which way a straight leg bends).
    points : tuple of int
        The foot's points in a ``forward_kinematics(..., end_sites=True)`` array: the foot
        joint, its descendants and their End Sites (index ``n_joints + e``).
    """

    hip: int
    knee: int
    ankle: int
    toe: int | None
    points: tuple[int, ...]


def _hysteresis(enter: np.ndarray, stay: np.ndarray) -> np.ndarray:
    """(T,) bool: on from a frame where ``enter`` holds, while ``stay`` holds."""
    out = np.zeros(len(enter), dtype=bool)
    on = False
    for t in range(len(enter)):
        on = bool(enter[t]) or (on and bool(stay[t]))
        out[t] = on
    return out


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[(start, stop), ...] of the True runs of a (T,) bool array."""
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def world_points_m(motion: Motion) -> np.ndarray:
    """(T, J + E, 3) joint and End Site positions, metres, Z up."""
    return forward_kinematics(motion, end_sites=True)


def floor_level_m(P: np.ndarray, legs: Mapping[str, Leg]) -> float:
    """The clip's floor: median over frames of the lowest point of all feet (metres).

    Parameters
    ----------
    P : np.ndarray [shape=(T, J + E, 3)]
        World positions, metres, Z up (:func:`world_points_m`).
    legs : mapping side -> Leg
    """
    pts = np.concatenate([np.asarray(leg.points) for leg in legs.values()])
    return float(np.median(P[:, pts, 2].min(axis=1)))


def _sole(P: np.ndarray, leg: Leg) -> tuple[np.ndarray, np.ndarray]:
    """(T,) sole height (lowest foot point, metres) and (T,) index into P of that point."""
    z = P[:, list(leg.points), 2]
    k = np.asarray(leg.points)[z.argmin(axis=1)]
    return z.min(axis=1), k


def _stance_speed(P: np.ndarray, lowest: np.ndarray, fps: float) -> np.ndarray:
    """(T,) horizontal speed (m/s) of the point the foot stands on: the point lowest at t,
    from t - 1 to t + 1 (central difference; one-sided at the ends)."""
    T = len(P)
    if T < 2:
        return np.zeros(T)
    a = np.clip(np.arange(T) - 1, 0, T - 1)
    b = np.clip(np.arange(T) + 1, 0, T - 1)
    d = P[b, lowest, :2] - P[a, lowest, :2]
    return np.linalg.norm(d, axis=1) * fps / np.maximum(b - a, 1)


def foot_plants(P: np.ndarray, legs: Mapping[str, Leg], leg_m: float, fps: float,
                floor_m: float | None = None) -> dict[str, np.ndarray]:
    """The frames in which each foot is planted (module notes).

    Parameters
    ----------
    P : np.ndarray [shape=(T, J + E, 3)]
        World positions, metres, Z up.
    legs : mapping side -> Leg
    leg_m : float
        Leg length, metres: the thresholds are fractions of it.
    fps : float
    floor_m : float, optional
        Floor height; default :func:`floor_level_m`.

    Returns
    -------
    dict side -> np.ndarray [shape=(T,), dtype=bool]
    """
    if not leg_m > 0:
        raise ParameterError(f"foot_plants needs a positive leg length, got {leg_m}")
    floor = floor_level_m(P, legs) if floor_m is None else float(floor_m)
    min_frames = max(2, int(np.ceil(PLANT_MIN_S * fps)))
    out = {}
    for side, leg in legs.items():
        sole, lowest = _sole(P, leg)
        h = sole - floor
        low = _hysteresis(h <= PLANT_HEIGHT_LEG * leg_m, h <= PLANT_RELEASE_LEG * leg_m)
        speed = _stance_speed(P, lowest, fps)
        # three-frame median: one noisy frame neither starts nor splits a plant
        if len(speed) >= 3:
            speed = np.median(np.stack([np.r_[speed[:1], speed[:-1]], speed, np.r_[speed[1:], speed[-1:]]]), axis=0)
        planted = low & (speed <= PLANT_SPEED_LEG_S * leg_m)
        keep = np.zeros_like(planted)
        for a, b in _runs(planted):
            if b - a >= min_frames:
                keep[a:b] = True
        out[side] = keep
    return out


def _stance_point(P: np.ndarray, leg: Leg, a: int, b: int) -> int:
    """Index into P of the foot point lowest on average over frames a:b: the point the foot
    stands on during that plant (a heel, a ball, a toe tip)."""
    pts = np.asarray(leg.points)
    return int(pts[np.argmin(P[a:b, pts, 2].mean(axis=0))])


def _drifts_mm(P: np.ndarray, leg: Leg, plants: np.ndarray, scale: float = 1.0,
               point: str = "stance") -> list[float]:
    """Per plant: the largest horizontal distance of the foot's stance point
    (:func:`_stance_point`) or of the ankle (``point="ankle"``) from its place at the plant's
    start, millimetres (times ``scale``)."""
    out = []
    for a, b in _runs(plants):
        k = leg.ankle if point == "ankle" else _stance_point(P, leg, a, b)
        d = np.linalg.norm(P[a:b, k, :2] - P[a, k, :2], axis=1)
        out.append(float(d.max()) * 1000.0 * scale)
    return out


def _median(x) -> float | None:
    return float(np.median(x)) if len(x) else None


def plant_report(P: np.ndarray, legs: Mapping[str, Leg], plants: Mapping[str, np.ndarray],
                 scale: float = 1.0) -> dict:
    """Per foot: plant count, median drift (mm) and median planted sole and ankle heights (mm
    above z = 0), times ``scale`` (a source measured at the target's size).

    Parameters
    ----------
    P : np.ndarray [shape=(T, J + E, 3)]
        World positions, metres, Z up.
    legs : mapping side -> Leg
    plants : mapping side -> np.ndarray [shape=(T,), dtype=bool]
    scale : float
    """
    out = {}
    for side, leg in legs.items():
        m = np.asarray(plants[side], dtype=bool)
        sole, _ = _sole(P, leg)
        out[side] = {
            "plants": len(_runs(m)),
            "drift_median_mm": _median(_drifts_mm(P, leg, m, scale)),
            "ankle_drift_median_mm": _median(_drifts_mm(P, leg, m, scale, "ankle")),
            "sole_height_mm": _median(sole[m] * 1000.0 * scale),
            "ankle_height_mm": _median(P[m, leg.ankle, 2] * 1000.0 * scale),
        }
    return out


def pin_shifts_m(P_ref: np.ndarray, legs_ref: Mapping[str, Leg], P: np.ndarray, legs: Mapping[str, Leg],
                 plants: Mapping[str, np.ndarray], fps: float, *, scale: float = 1.0,
                 floor_ref_m: float, floor_m: float, swing_clearance: bool = False) -> dict[str, np.ndarray]:
    """Per foot, the (T, 3) world displacement (metres) of the result's ankle that pins the
    reference's plants (module notes), faded in and out.

    Parameters
    ----------
    P_ref, P : np.ndarray [shape=(T, J + E, 3)]
        Reference and result world positions, metres, Z up (each on its own skeleton).
    legs_ref, legs : mapping side -> Leg
        The same sides in both.
    plants : mapping side -> (T,) bool
        The reference's plants.
    fps : float
    scale : float
        Result size / reference size.
    floor_ref_m, floor_m : float
        The two floors, metres.
    swing_clearance : bool
        Between the plants, lift a foot that is lower above its floor than the reference's
        (scaled) to the reference's height (never lower it).
    """
    T = len(P)
    width = max(1, round(PIN_FADE_S * fps))
    out = {}
    for side, leg in legs.items():
        ref = legs_ref[side]
        m = np.asarray(plants[side], dtype=bool)
        corr = np.zeros((T, 3))
        sole_ref, _ = _sole(P_ref, ref)
        sole, _ = _sole(P, leg)
        for a, b in _runs(m):
            # the result's stance point at its own mean over the plant, moving as the
            # reference's stance point does (the foot moves rigidly with the ankle, so the
            # ankle's shift is the stance point's)
            ra = P_ref[a:b, _stance_point(P_ref, ref, a, b)]
            aa = P[a:b, _stance_point(P, leg, a, b)]
            corr[a:b] = scale * (ra - ra.mean(axis=0)) - (aa - aa.mean(axis=0))
            # the planted sole at the reference's height above its floor (scaled)
            want = floor_m + scale * (sole_ref[a:b].mean() - floor_ref_m)
            corr[a:b, 2] += want - (sole[a:b] + corr[a:b, 2]).mean()
        blended = smoothstep_blend(corr, m, width)
        swing = ~m
        # a swinging foot at least as high as the reference's (scaled): a trend swap that lowers
        # the hips would otherwise brush the floor between the plants (and skate there); with
        # that, a fade never pushes a swinging foot into the floor either
        blended[swing, 2] = np.maximum(blended[swing, 2], np.minimum(0.0, floor_m - sole[swing]))
        if swing_clearance:
            lift = floor_m + scale * (sole_ref - floor_ref_m) - sole
            blended[swing, 2] = np.maximum(blended[swing, 2], lift[swing])
        out[side] = blended
    return out


def pin_plants(reference: Motion, legs_ref: Mapping[str, Leg], motion: Motion, legs: Mapping[str, Leg],
               plants: Mapping[str, np.ndarray], *, scale: float = 1.0, floor_ref_m: float | None = None,
               floor_m: float | None = None, swing_clearance: bool = False) -> Motion:
    """``motion`` with the reference's plants pinned (module notes).

    Parameters
    ----------
    reference : Motion
        Where the plants were found (any skeleton; same frames as ``motion``).
    legs_ref : mapping side -> Leg
        Its legs.
    motion : Motion
        The motion to correct.
    legs : mapping side -> Leg
        Its legs (the same sides).
    plants : mapping side -> (T,) bool
        :func:`foot_plants` of the reference.
    scale : float
        Size of ``motion`` / size of ``reference``.
    floor_ref_m, floor_m : float, optional
        Their floors (metres); default :func:`floor_level_m` of each.
    swing_clearance : bool
        Also lift swinging feet to the reference's height above its floor (see
        :func:`pin_shifts_m`).

    Returns
    -------
    Motion
        Only rotation channels of the legs differ from ``motion``.
    """
    if reference.n_frames != motion.n_frames:
        raise ParameterError(f"pin_plants: the reference has {reference.n_frames} frames, the motion {motion.n_frames}")
    if set(legs) != set(legs_ref) or not set(legs) <= set(plants):
        raise ParameterError("pin_plants: the reference, the motion and the plants need the same sides")
    if not legs or not any(np.any(plants[s]) for s in legs):
        return motion
    P_ref, P = world_points_m(reference), world_points_m(motion)
    fr = floor_level_m(P_ref, legs_ref) if floor_ref_m is None else float(floor_ref_m)
    ft = floor_level_m(P, legs) if floor_m is None else float(floor_m)
    shifts = pin_shifts_m(P_ref, legs_ref, P, legs, plants, motion.fps, scale=scale, floor_ref_m=fr, floor_m=ft,
                          swing_clearance=swing_clearance)
    chains = {s: (leg.hip, leg.knee, leg.ankle, leg.toe) for s, leg in legs.items()}
    return leg_ik(motion, chains, shifts)


def near_floor_foot_speed(motion: Motion, legs: Mapping[str, Leg], *, within_m: float = 0.02,
                          floor_m: float | None = None) -> dict:
    """Horizontal speed of the feet near the floor: a skating trend swap's figure.

    Parameters
    ----------
    motion : Motion
    legs : mapping side -> Leg
    within_m : float
        A foot is near the floor in a frame when its lowest point is within this of the floor.
    floor_m : float, optional
        Default :func:`floor_level_m` (the clip's floor).

    Returns
    -------
    dict
        ``median_m_s`` (None without any near-floor frame), ``p90_m_s`` and ``frames``: over all
        foot-frames near the floor, the horizontal speed of the foot's lowest point (central
        difference), m/s.
    """
    P = world_points_m(motion)
    floor = floor_level_m(P, legs) if floor_m is None else float(floor_m)
    speeds = []
    for leg in legs.values():
        sole, lowest = _sole(P, leg)
        v = _stance_speed(P, lowest, motion.fps)
        speeds.append(v[sole - floor <= within_m])
    s = np.concatenate(speeds) if speeds else np.zeros(0)
    return {"median_m_s": _median(s), "p90_m_s": float(np.percentile(s, 90)) if s.size else None,
            "frames": int(s.size), "within_m": float(within_m)}
