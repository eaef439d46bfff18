"""Collision-aware arm pass: hands, forearms and upper arms moved out of the torso, the head,
the legs and the other arm where the source dance had no such contact.

:func:`separate_limbs` finds the self-penetration events a motion has that its sources do not
(:func:`hhtsim.physics.selfpen.added_self_penetration` at matched frames; without sources every
event past a touch and a severity threshold), and moves only the offending arm: per frame of an
event, a small optimisation (scipy L-BFGS-B) over the Euler channels of that arm's collar,
shoulder, elbow and wrist minimises the squared depth the arm goes past what the sources excuse
(their own depth of the same body pair at that frame plus a margin), plus a cost on losing a
contact the sources have (hands on hips stay on the hips), plus a cost on the change. The
per-frame changes are smoothed over time and faded in and out over a width chosen so that the
fade turns each joint no faster than half its own typical speed in the clip: the repaired
arm's angular speed and acceleration stay within the clip's own range (measured and reported).

Legs through legs are not treated here (a hip rotation moves the foot off its plant; the
footskate repair's leg swivel handles crossed legs): such events are listed as left alone.

Everything is on arrays of one replay; the input Motion is never modified.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import local_rotations
from ..motion.motion import Motion
from .anatomy import anatomy, body_regions, pair_class
from .humanoid import Humanoid
from .selfpen import PenetrationTable, added_self_penetration, penetration_events
from .arm_frames import KEEP_WEIGHT_DEG, MAX_DEG, WEIGHT_DEG, _per_frame, _still_penetrating  # noqa: F401
from .thresholds import Thresholds

__all__ = ["angular_speed_acc", "blend_arm_pass", "joint_change_deg", "separate_limbs", "smooth_changes"]

#: Depth (metres, for a 1.70 m figure) a source's contact may deepen before it counts as
#: added: the blend moves the limb a little from where the source had it.
MARGIN_M = 0.01
#: Without sources, events below this severity (ratio-seconds past a touch) are left alone:
#: brief skin-on-skin contact of a clean clip.
MIN_SEVERITY = 0.05
#: Optimisation passes over the frames still penetrating after the smoothing (Fig. 2 blend:
#: 3 passes left a hand 42 mm in a thigh, added 0.09 ratio-s; 6 passes 12 mm, 0.013; +2 s).
PASSES = 6
#: Event frames are padded by this many seconds on each side before solving (a contact
#: starts below the tolerance: the arm must already be clear when it would cross it).
PAD_S = 0.05
#: Fades in and out last at least and at most this long (seconds).
FADE_MIN_S, FADE_MAX_S = 0.1, 0.6
#: A fade turns a joint at most this fraction of the joint's own 90th-percentile speed.
FADE_SPEED_FRACTION = 0.5

_ARM_REGIONS = ("hand", "forearm", "upper_arm")
_DISTAL = {"hand": 3, "forearm": 2, "upper_arm": 1}


def angular_speed_acc(motion: Motion, joints: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
    """Angular speed and acceleration of the local rotations of ``joints``.

    Parameters
    ----------
    motion : Motion
    joints : sequence of int [length J]

    Returns
    -------
    speed : np.ndarray [shape=(T-1, J)]
        deg/s between consecutive frames.
    acc : np.ndarray [shape=(T-2, J)]
        deg/s^2: the change of the angular velocity (local rotation vectors) between frames.
    """
    from scipy.spatial.transform import Rotation

    joints = list(joints)
    T = motion.n_frames
    if not joints or T < 3:
        return np.zeros((max(T - 1, 0), len(joints))), np.zeros((max(T - 2, 0), len(joints)))
    R = local_rotations(motion)[:, joints]                      # (T, J, 3, 3)
    rel = np.einsum("tjba,tjbc->tjac", R[:-1], R[1:])            # R_t^T R_{t+1}
    w = Rotation.from_matrix(rel.reshape(-1, 3, 3)).as_rotvec().reshape(T - 1, len(joints), 3)
    w = np.degrees(w) * motion.fps
    speed = np.linalg.norm(w, axis=2)
    acc = np.linalg.norm(np.diff(w, axis=0), axis=2) * motion.fps
    return speed, acc


def joint_change_deg(before: Motion, after: Motion, joints: Sequence[int]) -> np.ndarray:
    """(T, J) angle (degrees) by which each joint's local rotation changed, frame by frame."""
    joints = list(joints)
    if not joints:
        return np.zeros((before.n_frames, 0))
    Ra = local_rotations(before)[:, joints]
    Rb = local_rotations(after)[:, joints]
    # |Ra - Rb|_F = 2 sqrt(2) sin(angle / 2): exact 0 for equal rotations, where the arccos of
    # the trace reads float noise as a micro-degree
    chord = np.linalg.norm(Ra - Rb, axis=(2, 3)) / (2.0 * np.sqrt(2.0))
    return np.degrees(2.0 * np.arcsin(np.clip(chord, 0.0, 1.0)))


def _table(motion: Motion, body: Humanoid) -> PenetrationTable:
    from .contacts import self_penetration_table
    from .replay import replay

    rep = replay(motion, body, progress=False)
    return self_penetration_table(body, rep.contacts, motion.n_frames, motion.fps)


def _excused(source_tables: Sequence[PenetrationTable], names, margin_m: float) -> dict:
    """(joint a, joint b) sorted -> (T,) depth the sources excuse (their deepest + margin where
    one has the pair in contact, else 0), metres; and -> (T,) the sources' deepest depth."""
    excused: dict[tuple[int, int], np.ndarray] = {}
    held: dict[tuple[int, int], np.ndarray] = {}
    for tab in source_tables:
        for k, (a, b) in enumerate(tab.pairs):
            key = tuple(sorted((names.index(a), names.index(b))))
            d = tab.depth_m[:, k]
            ex = np.where(d > 0, d + margin_m, 0.0)
            excused[key] = np.maximum(excused.get(key, 0.0), ex)
            held[key] = np.maximum(held.get(key, 0.0), d)
    return {"excused": excused, "held": held}


def _arm_chains(sk, an) -> dict[str, list[int]]:
    """side -> rotating joints of the arm: collar (when the shoulder's parent is an arm
    joint), shoulder, elbow, wrist."""
    out = {}
    for side, arm in an.arms.items():
        chain = [arm.shoulder, arm.elbow, arm.hand]
        parent = int(sk.parents[arm.shoulder])
        if parent >= 0 and an.parts[parent][1] == "arm":
            chain.insert(0, parent)
        out[side] = [j for j in chain if sk.has_rotation[j]]
    return out


def _offender(regions, a: int, b: int):
    """(sides to move, reason left alone or None) for a penetrating body pair."""
    (ra, sa), (rb, sb) = regions[a], regions[b]
    arms = [(r, s) for r, s in ((ra, sa), (rb, sb)) if r in _ARM_REGIONS]
    if not arms:
        if pair_class(regions[a], regions[b]) == "limbs":
            return [], "leg through leg: a hip rotation would move the foot off its plant"
        return [], "no arm involved"
    if len(arms) == 2:
        if arms[0][1] == arms[1][1]:
            return [], "an arm folded into itself (elbow flexion): left to the dance"
        # arm through arm: move the one whose more distal part goes in (a hand into a forearm)
        da, db = _DISTAL[arms[0][0]], _DISTAL[arms[1][0]]
        if da == db:
            return sorted({arms[0][1], arms[1][1]}), None
        return [arms[0][1] if da > db else arms[1][1]], None
    return [arms[0][1]], None


def separate_limbs(motion: Motion, humanoid: Humanoid | None = None,
                   thresholds: Thresholds | None = None, *, sources: Sequence[Motion] | None = None,
                   margin_m: float = MARGIN_M, min_severity: float = MIN_SEVERITY,
                   progress: bool = False) -> tuple[Motion, dict]:
    """Move arms out of the body where the sources had no such contact.

    Parameters
    ----------
    motion : Motion
        At least 3 frames, on the humanoid's skeleton.
    humanoid : Humanoid, optional
        As in :func:`hhtsim.physics.check_motion`.
    thresholds : Thresholds, optional
        The self-penetration tolerance (``self_penetration_tolerance_m``).
    sources : sequence of Motion, optional
        The dances ``motion`` was made of, on its skeleton and frames (a blend's
        ``result.sources``; the original clip for a repair). Only the penetration ``motion``
        adds over them is treated and their contacts are kept. Without sources every event
        past a touch (:data:`~hhtsim.physics.selfpen.TOUCH_RATIO`) with severity above
        ``min_severity`` is treated.
    margin_m : float
        Depth (metres, for a 1.70 m figure) a source's contact may deepen before it counts.
    min_severity : float
        Without sources: events at or below this severity (ratio-seconds) are left alone.
    progress : bool

    Returns
    -------
    fixed : Motion
        Same skeleton, channel layout and fps; only the rotation channels of the treated arms
        change, and only in and around their events.
    info : dict
        ``events`` (treated: bodies, class, frames, times, severity, side), ``left_alone``
        (events not treated and why), ``frames_treated``, ``joints`` (per arm joint: max and
        RMS change in degrees, and max angular speed / acceleration before and after against
        the clip's own maximum), ``arm_change_rms_deg``, ``arm_change_max_deg``,
        ``added_severity_before`` / ``_after`` (ratio-seconds, worst added event),
        ``added_max_mm_before`` / ``_after``, ``within_own_range`` (bool).
    """
    from .check import humanoid_for

    if not isinstance(motion, Motion):
        raise ParameterError(f"separate_limbs needs a Motion, got {type(motion).__name__}")
    if motion.n_frames < 3:
        raise ParameterError(f"the motion has {motion.n_frames} frame(s); separate_limbs needs >= 3")
    if not (np.isfinite(margin_m) and margin_m >= 0):
        raise ParameterError(f"margin_m={margin_m} must be >= 0 (metres)")
    th = thresholds if thresholds is not None else Thresholds()
    if not isinstance(th, Thresholds):
        raise ParameterError(f"thresholds must be a Thresholds, got {type(th).__name__}")
    body = humanoid_for(motion, humanoid)
    motion = motion.replace(skeleton=body.skeleton)
    srcs = []
    for k, m in enumerate(sources or ()):
        if not isinstance(m, Motion):
            raise ParameterError(f"sources[{k}] must be a Motion, got {type(m).__name__}")
        body.check_motion(m)
        if m.n_frames != motion.n_frames:
            raise ParameterError(
                f"sources[{k}] has {m.n_frames} frames, the motion {motion.n_frames}: the contacts "
                "a source has are matched frame by frame; align it onto the motion's frames first")
        srcs.append(m.replace(skeleton=body.skeleton))
    scale = th.scale(body.height_m)
    tol = th.self_penetration_tolerance_m * scale
    margin = margin_m * scale
    sk = body.skeleton
    names = list(sk.joint_names)
    an = anatomy(sk)
    regions = body_regions(sk, an)
    chains = _arm_chains(sk, an)

    table = _table(motion, body)
    src_tables = [_table(m, body) for m in srcs]
    lookup = _excused(src_tables, names, margin)
    events = _events(table, src_tables, tol, margin, min_severity)
    before_added = _added_summary(table, src_tables, tol, margin) if srcs else None

    T = motion.n_frames
    pad = int(round(PAD_S * motion.fps))
    active = {s: np.zeros(T, dtype=bool) for s in chains}
    treated, left = [], []
    for e in events:
        a, b = names.index(e["bodies"][0]), names.index(e["bodies"][1])
        sides, why = _offender(regions, a, b)
        sides = [s for s in sides if s in chains and chains[s]]
        rec = {"bodies": list(e["bodies"]), "class": pair_class(regions[a], regions[b]),
               "frames": list(e["frames"]),
               "times_s": [e["frames"][0] / motion.fps, (e["frames"][1] + 1) / motion.fps],
               "severity": e["severity"], "max_depth_mm": e["max_depth_mm"]}
        if not sides:
            left.append({**rec, "why": why or "no arm chain with rotation channels"})
            continue
        lo, hi = max(0, e["frames"][0] - pad), min(T, e["frames"][1] + 1 + pad)
        for s in sides:
            active[s][lo:hi] = True
        treated.append({**rec, "sides": sides})

    values = motion.values.copy()
    frames_treated = 0
    if treated:
        values, frames_treated = _solve_events(motion, body, chains, active, lookup, bool(srcs),
                                               tol, progress)
    fixed = motion.with_values(values)
    info = _report(motion, fixed, body, chains, treated, left, frames_treated, src_tables, tol,
                   margin, before_added)
    return fixed, info


#: What :func:`blend_arm_pass` keeps of :func:`separate_limbs`' info for ``blend.json``.
_BLEND_KEYS = ("frames_treated", "frames_changed", "arm_change_rms_deg", "arm_change_max_deg",
               "within_own_range", "added_severity_before", "added_severity_after",
               "added_max_mm_before", "added_max_mm_after")


def blend_arm_pass(motion: Motion, sources: Sequence[Motion], reference: Motion,
                   progress: bool = False, *, humanoid: Humanoid | None = None) -> tuple[Motion, dict]:
    """The arm pass of a blend, as :func:`hhtsim.edit.blend.run_blend` calls it (``arm_pass=``)
    for a scenario with ``[output] separate_arms = true``.

    Parameters
    ----------
    motion : Motion
        The blend (on the base dance's skeleton).
    sources : sequence of Motion
        The dances aligned onto the blend's skeleton and frames: their own contacts are kept.
    reference : Motion
        The base dance's whole unedited performance, which the humanoid is fitted to (as
        :func:`hhtsim.physics.check.humanoid_for_blend`).
    progress : bool
    humanoid : Humanoid, optional
        That body when the caller has it already (the batch judges the blend on it): not
        built again.

    Returns
    -------
    motion : Motion
        The blend with the offending arms moved (:func:`separate_limbs`).
    info : dict
        The pass's figures (ratio-seconds, mm, degrees), the number of events treated and left
        alone; strict-JSON-ready.
    """
    from .mjcf import build_model

    body = humanoid if humanoid is not None else build_model(motion.skeleton, reference=reference)
    fixed, info = separate_limbs(motion, body, sources=list(sources), progress=progress)
    out = {k: info[k] for k in _BLEND_KEYS if k in info}
    out["events_treated"] = len(info["events"])
    out["events_left_alone"] = len(info["left_alone"])
    return fixed.replace(skeleton=motion.skeleton), out


def _events(table, src_tables, tol: float, margin: float, min_severity: float) -> list[dict]:
    """The events to treat: added over the sources, or (no sources) past a touch and
    ``min_severity``."""
    if src_tables:
        return added_self_penetration(table, src_tables, tolerance_m=tol, margin_m=margin).events
    return [e for e in penetration_events(table, tolerance_m=tol) if e["severity"] > min_severity]


def _added_summary(table, src_tables, tol: float, margin: float) -> dict:
    added = added_self_penetration(table, src_tables, tolerance_m=tol, margin_m=margin)
    return {"severity": float(added.severity), "max_mm": float(added.depth_max_mm),
            "events": len(added.events)}


def smooth_changes(x: np.ndarray, weight: np.ndarray, stiffness: float, clamp: int = 2, *,
                   clamp_start: bool = True, clamp_end: bool = True) -> np.ndarray:
    """A smooth curve through weighted per-frame changes, zero with zero slope at both ends.

    Minimises ``sum_t weight[t] |y[t] - x[t]|^2 + stiffness sum_t |y[t+1] - 2 y[t] + y[t-1]|^2``
    (a Whittaker smoother) with y = 0 on the first and last ``clamp`` frames, so that a
    change fades in and out with no jump in angle or speed and with the least acceleration.
    ``clamp_start`` / ``clamp_end`` False leave that end free: a segment that runs into the
    clip's first or last frame has nothing to fade into there (else an event at the clip's end
    could never be treated).

    Parameters
    ----------
    x : np.ndarray [shape=(N, C)]
        Per-frame changes (degrees); rows with weight 0 are free.
    weight : np.ndarray [shape=(N,)]
        >= 0.
    stiffness : float
        > 0; the curve bends over about stiffness ** 0.25 frames.
    clamp : int

    Returns
    -------
    np.ndarray [shape=(N, C)]
    """
    from scipy.linalg import solveh_banded

    x = np.asarray(x, dtype=float)
    w = np.asarray(weight, dtype=float).copy()
    N = x.shape[0]
    if N <= 2 * clamp + 1:
        return np.zeros_like(x)
    big = 1e9 * (1.0 + stiffness)
    target = x.copy()
    if clamp_start:
        w[:clamp] = big
        target[:clamp] = 0.0
    if clamp_end:
        w[N - clamp:] = big
        target[N - clamp:] = 0.0
    if not w.any():
        return np.zeros_like(x)
    if not (clamp_start and clamp_end):
        # a free end leaves a straight line undetermined by one weighted frame: hold the free
        # rows at 0 ever so lightly
        free = w == 0
        w[free] = 1e-9 * (1.0 + stiffness)
        target[free] = 0.0
    # D^T D of the second difference (pentadiagonal), in upper banded form for solveh_banded
    d0 = np.full(N, 6.0)
    d0[[0, -1]] = 1.0
    d0[[1, -2]] = 5.0
    d1 = np.full(N - 1, -4.0)
    d1[[0, -1]] = -2.0
    d2 = np.ones(N - 2)
    ab = np.zeros((3, N))
    ab[2] = w + stiffness * d0
    ab[1, 1:] = stiffness * d1
    ab[0, 2:] = stiffness * d2
    return solveh_banded(ab, w[:, None] * target)


def _segments(active: np.ndarray, width: int) -> list[tuple[int, int]]:
    """[lo, hi) runs of ``active`` widened by ``width`` frames each side and merged."""
    T = len(active)
    idx = np.flatnonzero(active)
    if not idx.size:
        return []
    out = []
    breaks = np.flatnonzero(np.diff(idx) > 2 * width + 1)
    for a, b in zip(np.r_[idx[0], idx[breaks + 1]], np.r_[idx[breaks], idx[-1]]):
        lo, hi = max(0, int(a) - width), min(T, int(b) + 1 + width)
        out.append((lo, hi))
    return out


def _solve_events(motion: Motion, body: Humanoid, chains: dict, active: dict, lookup: dict,
                  relative: bool, tol: float, progress: bool) -> tuple[np.ndarray, int]:
    """Values with the active arms moved; (values, frames solved).

    Passes: per-frame optima over the frames to treat, then per event (widened by its fade)
    a smooth curve through them that is zero with zero slope at the event's fade ends
    (:func:`smooth_changes`); frames still (or newly) penetrating past what is excused are
    solved again from the result, with more weight, up to PASSES times.
    """
    sk = motion.skeleton
    T = motion.n_frames
    cols = {s: np.concatenate([sk.rotation_columns[j] for j in c]) for s, c in chains.items()}
    delta = {s: np.zeros((T, len(cols[s]))) for s in chains}
    target = {s: np.zeros((T, len(cols[s]))) for s in chains}
    weight = {s: np.zeros(T) for s in chains}
    treat = {s: a.copy() for s, a in active.items()}
    width = {}
    solved = set()
    todo = {s: a.copy() for s, a in active.items()}
    current = motion
    for k in range(PASSES):
        if not any(a.any() for a in todo.values()):
            break
        raw = _per_frame(current, body, chains, cols, todo, lookup, relative, tol,
                         progress and k == 0)
        for s, (x, on) in raw.items():
            if not on.any():
                continue
            solved |= set(np.flatnonzero(on).tolist())
            # a frame solved again gets its new optimum and more weight: the curve must pass it
            target[s][on] = delta[s][on] + x[on]
            weight[s][on] = np.where(weight[s][on] > 0, 10.0 * weight[s][on], 1.0)
            treat[s] |= on
            if s not in width:  # fixed after the first pass, so the fades do not grow each pass
                width[s] = _fade_width(motion, chains[s], float(np.abs(target[s][treat[s]]).max()))
            stiffness = (width[s] / 2.0) ** 4
            new = np.zeros_like(delta[s])
            for lo, hi in _segments(treat[s], width[s]):
                w = np.where(treat[s][lo:hi], weight[s][lo:hi], 0.0)
                new[lo:hi] = smooth_changes(target[s][lo:hi], w, stiffness,
                                            clamp_start=lo > 0, clamp_end=hi < T)
            delta[s] = new
        values = motion.values.copy()
        for s in chains:
            values[:, cols[s]] += delta[s]
        current = motion.with_values(values)
        todo = _still_penetrating(current, body, chains, active, lookup, relative, tol,
                                  reach_s=FADE_MAX_S)
    values = motion.values.copy()
    for s in chains:
        values[:, cols[s]] += delta[s]
    return values, len(solved)


def _fade_width(motion: Motion, chain: list[int], amplitude_deg: float) -> int:
    """Frames of a fade for a change of ``amplitude_deg``: a smoothstep over w frames peaks at
    1.5 x amplitude / w per frame; that is kept under FADE_SPEED_FRACTION of the chain's own
    90th-percentile angular speed, within FADE_MIN_S .. FADE_MAX_S."""
    speed, _ = angular_speed_acc(motion, chain)
    ref = float(np.percentile(speed, 90)) if speed.size else 0.0
    lo, hi = FADE_MIN_S * motion.fps, FADE_MAX_S * motion.fps
    if ref <= 0:
        return int(round(hi))
    need = 1.5 * amplitude_deg / (FADE_SPEED_FRACTION * ref / motion.fps)
    return int(round(np.clip(need, lo, hi)))


def _report(motion, fixed, body, chains, treated, left, frames_treated, src_tables, tol, margin,
            before_added) -> dict:
    sk = motion.skeleton
    joints = sorted({j for c in chains.values() for j in c})
    change = joint_change_deg(motion, fixed, joints)
    sp0, ac0 = angular_speed_acc(motion, joints)
    sp1, ac1 = angular_speed_acc(fixed, joints)
    per_joint = {}
    within = True
    for k, j in enumerate(joints):
        ok = bool(sp1[:, k].max() <= sp0[:, k].max() * 1.001 + 1e-9
                  and ac1[:, k].max() <= ac0[:, k].max() * 1.001 + 1e-9) if sp0.size else True
        within &= ok
        per_joint[sk.joint_names[j]] = {
            "max_change_deg": float(change[:, k].max()),
            "rms_change_deg": float(np.sqrt(np.mean(change[:, k] ** 2))),
            "max_speed_deg_s": [float(sp0[:, k].max()), float(sp1[:, k].max())] if sp0.size else [0.0, 0.0],
            "max_acc_deg_s2": [float(ac0[:, k].max()), float(ac1[:, k].max())] if ac0.size else [0.0, 0.0],
            "within_own_range": ok,
        }
    moved = change.max(axis=1) > 1e-9 if change.size else np.zeros(motion.n_frames, bool)
    info = {
        "events": treated, "left_alone": left, "frames_treated": int(frames_treated),
        "frames_changed": int(moved.sum()), "joints": per_joint,
        "arm_change_rms_deg": float(np.sqrt(np.mean(change[moved] ** 2))) if moved.any() else 0.0,
        "arm_change_max_deg": float(change.max()) if change.size else 0.0,
        "within_own_range": bool(within),
    }
    if before_added is not None:
        after = _added_summary(_table(fixed, body), src_tables, tol, margin) if treated else before_added
        info.update({"added_severity_before": before_added["severity"],
                     "added_severity_after": after["severity"],
                     "added_max_mm_before": before_added["max_mm"],
                     "added_max_mm_after": after["max_mm"]})
    return info
