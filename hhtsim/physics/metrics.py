"""Physical plausibility metrics, from their definitions (DESIGN.md section 3).

The functions on arrays are pure and documented with shapes and units; :func:`measure` puts
them together for a replay. Metres, Z up, seconds throughout; the summary reports millimetres
where the literature does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .contacts import foot_spheres, lowest_points, self_penetration
from .pfc import PFC_CLIP_S, PFC_FPS, PFC_STILL_M_S2, foot_joint_points, pfc, pfc_clip
from .thresholds import Thresholds

__all__ = [
    "FootLabels",
    "PFC_CLIP_S",
    "PFC_FPS",
    "PFC_STILL_M_S2",
    "foot_labels",
    "foot_steps",
    "measure",
    "pfc",
    "pfc_clip",
    "skate_flags",
    "skating_m",
]


def foot_steps(feet, lowest: np.ndarray) -> np.ndarray:
    """Horizontal slip of the point a foot stands on.

    Parameters
    ----------
    feet : FootSpheres
        The foot's end spheres over the replay (:func:`hhtsim.physics.contacts.foot_spheres`).
    lowest : np.ndarray [shape=(T,), dtype=int]
        Which sphere is lowest each frame (the one the foot stands on).

    Returns
    -------
    np.ndarray [shape=(T,)]
        Entry t (>= 1): how far the body point at the bottom of the sphere that was lowest at
        t - 1 moved horizontally from t - 1 to t, metres (rolling over the sole does not count,
        sliding does); entry 0 is 0.
    """
    return np.linalg.norm(feet.horizontal_slips(lowest), axis=1)


def skating_m(step_m: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """(T,) foot skating: ``step_m`` (see :func:`foot_steps`) where the foot is down at t - 1
    and t, else 0. Metres per frame."""
    both = np.zeros(len(contact), dtype=bool)
    both[1:] = contact[1:] & contact[:-1]
    return np.where(both, step_m, 0.0)


def skate_flags(sole_m: np.ndarray, step_m: np.ndarray, fps: float, *, height_m: float,
                speed_m_s: float, window_s: float) -> np.ndarray:
    """GMD's skating frames of one foot.

    Parameters
    ----------
    sole_m : np.ndarray [shape=(T,)]
        Height of the foot's lowest point.
    step_m : np.ndarray [shape=(T,)]
        Horizontal displacement of that point from t - 1 to t (entry 0 unused).

    Returns
    -------
    np.ndarray [shape=(T,), dtype=bool]
        Entry t (>= 1): the foot is below ``height_m`` at t - 1 and t, and both its horizontal
        speed and that speed's centred moving average over ``window_s`` exceed ``speed_m_s``.
    """
    T = len(sole_m)
    out = np.zeros(T, dtype=bool)
    if T < 2:
        return out
    speed = step_m[1:] * fps
    w = max(1, round(window_s * fps))
    kernel = np.ones(w) / w
    avg = np.convolve(np.pad(speed, (w // 2, w - 1 - w // 2), mode="edge"), kernel, mode="valid")
    low = (sole_m[1:] < height_m) & (sole_m[:-1] < height_m)
    out[1:] = low & (speed > speed_m_s) & (avg > speed_m_s)
    return out


#: Window (seconds) of the net slide speed behind the ``sliding_left/right`` series.
SLIDING_WINDOW_S = 0.1


def _net_speed(slip_xy: np.ndarray, fps: float) -> np.ndarray:
    """(T,) speed of the net slide over a centred ``SLIDING_WINDOW_S`` window: a foot that
    jitters in place by capture noise does not slide, one that drifts does."""
    T = len(slip_xy)
    w = max(1, round(SLIDING_WINDOW_S * fps))
    cs = np.vstack([np.zeros((1, 2)), np.cumsum(slip_xy, axis=0)])
    lo = np.clip(np.arange(T) - w // 2, 0, T)
    hi = np.clip(np.arange(T) - w // 2 + w, 0, T)
    span = np.maximum(hi - lo, 1) / fps
    return np.linalg.norm(cs[hi] - cs[lo], axis=1) / span


@dataclass(frozen=True)
class FootLabels:
    """Where the feet of a replay stand (see :func:`foot_labels`); metres, time-first."""

    floor_z_m: float
    soles_m: dict          # side -> (T,) sole height above floor_z_m
    lowest: dict           # side -> (T,) index of the foot's lowest sphere
    offset_m: float        # the clip's floor level above floor_z_m (NaN without feet)
    planted: np.ndarray    # (T,) frames the offset was estimated from
    contacts: dict         # side -> (T,) bool, the foot is down


def foot_labels(humanoid, feet: dict, thresholds: Thresholds, fps: float) -> FootLabels:
    """The gate's reading of the feet: the world floor under this body's calibrated soles
    (``models/`` humanoids: the reads of their reference clip; a body with the rig's own feet:
    0), the clip's own floor level (:func:`hhtsim.physics.footwork.floor_offset`) and each
    foot's contacts by sole height (:func:`hhtsim.physics.footwork.foot_contacts`).

    Parameters
    ----------
    humanoid : Humanoid
    feet : dict side -> FootSpheres (:func:`hhtsim.physics.contacts.foot_spheres`)
    thresholds : Thresholds
    fps : float
    """
    from .footwork import floor_offset, foot_contacts, lower_soles

    th = thresholds
    s = th.scale(humanoid.height_m)
    floor_z = th.floor_height_m + float(humanoid.build.get("sole_offset_m", 0.0))
    sides = [side for side in ("left", "right") if side in feet]
    lower, points, lowest = lower_soles({k: feet[k] for k in sides})
    T = lower.shape[0] if sides else 0
    if sides:
        offset_m, planted = floor_offset(lower - floor_z, points, fps,
                                         plant_speed_m_s=th.plant_speed_m_s * s)
    else:
        offset_m, planted = float("nan"), np.zeros(T, dtype=bool)
    soles = {side: lower[:, i] - floor_z for i, side in enumerate(sides)}
    contacts = {side: foot_contacts(soles[side], offset_m, height_m=th.contact_height_m * s,
                                    hysteresis=th.hysteresis) for side in sides}
    return FootLabels(floor_z, soles, {side: lowest[:, i] for i, side in enumerate(sides)},
                      offset_m, planted, contacts)


def measure(replay, humanoid, thresholds: Thresholds, wrench=None, *, with_table: bool = False):
    """Every metric of a replay.

    Parameters
    ----------
    replay : Replay
    humanoid : Humanoid
    thresholds : Thresholds
        Detection settings (scaled to ``humanoid.height_m``).
    wrench : RootWrench, optional
        From :func:`hhtsim.physics.dynamics.root_wrench`; without it the dynamics metrics are
        NaN and floating is measured over every frame.

    Returns
    -------
    series : dict name -> np.ndarray [shape=(T,)]
    summary : dict
    events : list of dict
        Self-penetration events.
    table : PenetrationTable
        Only with ``with_table``: depth per frame and body pair
        (:func:`hhtsim.physics.contacts.self_penetration_table`).
    """
    from .footwork import skating_summary

    th = thresholds
    s = th.scale(humanoid.height_m)
    fps = replay.fps
    T = replay.n_frames
    series: dict[str, np.ndarray] = {}
    feet = foot_spheres(humanoid, replay.geom_xpos, replay.geom_xmat)
    labels = foot_labels(humanoid, feet, th, fps)
    floor_z, soles, lowest_of = labels.floor_z_m, labels.soles_m, labels.lowest
    offset_m, planted = labels.offset_m, labels.planted
    series["planted"] = planted
    contact_any = np.zeros(T, dtype=bool)
    skate_any = np.zeros(T, dtype=bool)
    steps, contacts = {}, {}
    for side in ("left", "right"):
        if side not in feet:
            for k in ("contact", "sliding"):
                series[f"{k}_{side}"] = np.zeros(T, dtype=bool)
            series[f"skate_{side}_mm"] = np.zeros(T)
            series[f"sole_{side}_mm"] = np.full(T, np.nan)
            continue
        sole = soles[side]
        contact = labels.contacts[side]
        slip = feet[side].horizontal_slips(lowest_of[side])
        step = np.linalg.norm(slip, axis=1)
        skate = skating_m(step, contact)
        both = np.zeros(T, dtype=bool)
        both[1:] = contact[1:] & contact[:-1]
        series[f"contact_{side}"] = contact
        series[f"sliding_{side}"] = both & (_net_speed(np.where(both[:, None], slip, 0.0), fps)
                                            > th.slide_speed_m_s * s)
        series[f"skate_{side}_mm"] = 1000.0 * skate
        series[f"sole_{side}_mm"] = 1000.0 * sole
        skate_any |= skate_flags(sole, step, fps, height_m=th.skate_height_m * s,
                                 speed_m_s=th.skate_speed_m_s * s, window_s=th.skate_window_s)
        contact_any |= contact
        steps[side], contacts[side] = slip, contact
    skating = skating_summary(steps, contacts, fps)

    lowest_z = lowest_points(humanoid, replay.geom_xpos, replay.geom_xmat) - floor_z
    series["lowest_point_mm"] = 1000.0 * lowest_z
    series["ground_penetration_mm"] = 1000.0 * np.maximum(-lowest_z, 0.0)
    self_depth, events, self_table = self_penetration(
        humanoid, replay.contacts, T, tolerance_m=th.self_penetration_tolerance_m * s, fps=fps,
        table=True)
    series["self_penetration_mm"] = 1000.0 * self_depth
    from .anatomy import body_regions, pair_class

    regions = body_regions(humanoid.skeleton)
    index = {n: j for j, n in enumerate(humanoid.skeleton.joint_names)}
    for e in events:  # where on the body: a hand inside the chest is no hand on a hip
        a, b = (regions[index[n]] for n in e["bodies"])
        e["class"] = pair_class(a, b)
    self_frames = int((self_depth > th.self_penetration_tolerance_m * s).sum())

    if wrench is not None:
        f_bw = wrench.force_bw
        series["root_force_x_bw"], series["root_force_y_bw"], series["root_force_z_bw"] = f_bw.T
        supported = f_bw[:, 2] >= th.support_force_bw
        violation = contact_any & ((f_bw[:, 2] < 0) | (np.linalg.norm(f_bw[:, :2], axis=1)
                                                       > th.friction_coefficient * f_bw[:, 2]))
        # the root wrench no admissible contact force supplies: forces at the planted (and the
        # unlabelled but low) sole points, inside friction pyramids, force and torque
        from .support import support_from_replay, support_summary

        solved = support_from_replay(replay, humanoid, wrench, mu=th.friction_coefficient,
                                     contact_height_m=th.contact_height_m * s + max(offset_m, 0.0)
                                     if np.isfinite(offset_m) else th.contact_height_m * s,
                                     labelled=contacts)
        support = support_summary(solved, wrench.mass_kg, humanoid.height_m)
        weight_n = wrench.mass_kg * 9.81
        series["root_residual_bw"] = np.asarray(solved["residual_force_n"]) / weight_n
        series["root_residual_torque_bw_m"] = (np.asarray(solved["residual_torque_nm"])
                                               / (weight_n * humanoid.height_m))
        residual_p95 = support["residual_force_bw_p95"]
        torque_p95 = support["residual_torque_bw_m_p95"]
        cop_outside = support["cop_outside_ratio"]
        violation_ratio = float(violation.sum() / contact_any.sum()) if contact_any.any() else 0.0
    else:
        supported = np.ones(T, dtype=bool)
        residual_p95 = torque_p95 = cop_outside = violation_ratio = float("nan")
    series["supported"] = supported
    floating = np.maximum(lowest_z, 0.0)
    series["floating_mm"] = 1000.0 * np.where(supported, floating, 0.0)

    pts, root = foot_joint_points(replay, humanoid)
    pfc_value = (pfc(root, pts["left"], pts["right"], fps)
                 if {"left", "right"} <= set(pts) else float("nan"))
    from .published import published_metrics

    published = published_metrics(lowest_z, pts.get("left"), pts.get("right"), root, fps)

    summary = {
        "n_frames": T,
        "duration_s": T / fps,
        "height_m": humanoid.height_m,
        "mass_kg": humanoid.mass_kg,
        "skating_mm_per_contact_frame": skating.per_contact_frame_mm,
        "slide_speed_median_m_s": skating.slide_speed_median_m_s,
        "slide_speed_long_plants_m_s": skating.slide_speed_long_plants_m_s,
        "slide_speed_window_p95_m_s": skating.slide_speed_window_p95_m_s,
        "plant_slide_max_mm": skating.plant_slide_max_mm,
        "slide_speed_stance_m_s": skating.slide_speed_stance_m_s,
        "n_plants": skating.n_plants,
        "skating_total_m": skating.total_m,
        "skate_ratio": float(skate_any[1:].mean()) if T > 1 else 0.0,
        "contact_ratio": float(contact_any.mean()),
        "floor_offset_mm": 1000.0 * offset_m,
        "floor_sink_mm": 1000.0 * max(-offset_m, 0.0) if np.isfinite(offset_m) else float("nan"),
        "floor_lift_mm": 1000.0 * max(offset_m, 0.0) if np.isfinite(offset_m) else float("nan"),
        "ground_penetration_max_mm": float(series["ground_penetration_mm"].max()),
        "ground_penetration_mean_mm": float(series["ground_penetration_mm"].mean()),
        "floating_mean_mm": float(1000.0 * floating[supported].mean()) if supported.any() else 0.0,
        "self_penetration_max_mm": float(series["self_penetration_mm"].max()),
        "self_penetration_frames": self_frames,
        "self_penetration_frame_ratio": self_frames / T,
        "self_penetration_events": len(events),
        # the worst event's integral of depth / smaller radius over time (ratio-seconds)
        "self_penetration_severity": max((e["severity"] for e in events), default=0.0),
        **{f"self_penetration_severity_{c}": max((e["severity"] for e in events if e["class"] == c),
                                                 default=0.0) for c in ("arm_chest_head", "arm_abdomen", "limbs")},
        "self_penetration_depth_ratio_max": float(self_table.depth_ratio.max(initial=0.0)),
        "pfc": pfc_value,
        "root_residual_bw_p95": residual_p95,
        "root_residual_torque_bw_m_p95": torque_p95,
        "cop_outside_ratio": cop_outside,
        "support_violation_ratio": violation_ratio,
        **published,
    }
    if with_table:
        return series, summary, events, self_table
    return series, summary, events

