"""Bringing dances to one clock and one place before they are blended.

* Time maps (:func:`beat_time_map`, :func:`stretch_time_map`): for every output frame, the time
  in the source clip to take the pose from; :func:`hhtsim.motion.ops.sample_at` then samples
  the source once (slerp), whatever the frame rates, so a resample, a uniform stretch and a beat
  warp cost one interpolation together.
* :func:`loop` repeats a clip to a length, each repetition turned and shifted on the floor to
  continue where the last one was, joined by raised-cosine cross-fades.
* :func:`place_root` turns a dance about the vertical and shifts it on the floor so its root
  starts (or is on average) where, and facing where, another dance's root is. Only the
  top-level roots change: a rigid motion of the whole body on the ground plane, so contacts and
  speeds are those of the source.

World frame: metres, Z up (as :func:`hhtsim.motion.kinematics.forward_kinematics`).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import ParameterError
from ..motion.kinematics import (
    Y_UP_TO_Z_UP,
    global_transforms,
    local_rotations,
    local_translations,
)
from ..motion.motion import Motion
from ..motion.rotations import (
    euler_to_quat,
    matrix_to_euler,
    quat_conjugate,
    quat_continuous,
    quat_exp,
    quat_log,
    quat_multiply,
    quat_to_euler,
)
from ..motion.skeleton import Skeleton

__all__ = [
    "MAX_DROPPED_FRACTION",
    "beat_time_map",
    "crossfade",
    "dropped_anchors_warning",
    "ground_transform",
    "heading_rad",
    "loop",
    "place_root",
    "raised_cosine",
    "stretch_time_map",
]


def _axes(sk: Skeleton) -> np.ndarray:
    return Y_UP_TO_Z_UP if sk.up_axis == "Y" else np.eye(3)


# --------------------------------------------------------------------------- time maps

def stretch_time_map(n_frames: int, fps: float, source_duration_s: float, target_duration_s: float) -> np.ndarray:
    """(n_frames,) source times of a uniform stretch of a clip onto ``target_duration_s``."""
    if not (source_duration_s > 0 and target_duration_s > 0):
        raise ParameterError("stretch needs positive durations")
    return np.arange(n_frames) / fps * (source_duration_s / target_duration_s)


def _thin_anchors(b: np.ndarray, r: np.ndarray, max_log: float) -> np.ndarray | None:
    """Indices of the beat pairs kept as warp anchors: the fewest pairs dropped so that no
    segment between kept pairs changes the speed by more than ``exp(max_log)`` (a jittered,
    missed or extra beat spreads its error over the neighbouring beats), or None when even the
    first and last pair alone exceed it."""
    keep = list(range(b.size))
    while True:
        s = np.log(np.diff(b[keep]) / np.diff(r[keep]))
        worst = int(np.argmax(np.abs(s)))
        if abs(s[worst]) <= max_log:
            return np.array(keep)
        if len(keep) <= 2:
            return None
        best = None
        for drop in (worst, worst + 1):  # either end of the worst segment
            trial = keep[:drop] + keep[drop + 1 :]
            score = np.abs(np.log(np.diff(b[trial]) / np.diff(r[trial]))).max()
            if best is None or score < best[0]:
                best = (score, trial)
        keep = best[1]


def beat_time_map(times_s: np.ndarray, beats_s: np.ndarray, reference_beats_s: np.ndarray, *,
                  max_stretch: float = 1.6) -> tuple[np.ndarray, dict]:
    """Piecewise-linear time warp taking a reference dance's beat grid onto a source's.

    Beat k of the reference is paired with beat k of the source (from the first beat of each);
    between pairs time runs linearly, outside them at the mean tempo ratio. Two things beat
    trackers get wrong are absorbed rather than passed on as a jerky warp:

    * an **octave**: when one grid runs at about twice the other's tempo (a tracker locked to
      half or double time, or two dances that are), every second beat of the faster grid is
      paired (whichever pairing has the mean speed nearest 1, on a log scale);
    * **jitter, missed and extra beats**: pairs around which the local speed would change by
      more than ``max_stretch`` are dropped as anchors, the fewest needed, so time runs
      linearly across them.

    Parameters
    ----------
    times_s : np.ndarray [shape=(T,)]
        Output frame times (the reference's clock), seconds.
    beats_s, reference_beats_s : np.ndarray [shape=(B,), (B_ref,)]
        Beat times of the source and of the reference, seconds from each clip's start,
        increasing.
    max_stretch : float
        Largest allowed local speed factor (and its inverse), > 1.

    Returns
    -------
    source_times_s : np.ndarray [shape=(T,)]
        Where in the source each output frame is taken from (may fall outside the clip).
    info : dict
        ``n_pairs`` (anchors used), ``n_dropped`` (pairs dropped as anchors),
        ``dropped_fraction`` (of all pairs; see :func:`dropped_anchors_warning`), ``pairing``
        ("1:1", "every 2nd source beat" or "every 2nd reference beat"), ``speed_min``,
        ``speed_max``, ``mean_speed`` (source seconds per output second).

    Raises
    ------
    ParameterError
        Fewer than 2 beats in either grid, beat times that do not increase, or a mean tempo
        ratio beyond ``max_stretch`` whatever the pairing.
    """
    b0 = np.asarray(beats_s, dtype=np.float64)
    r0 = np.asarray(reference_beats_s, dtype=np.float64)
    if min(b0.size, r0.size) < 2:
        raise ParameterError(
            f"beat alignment needs at least 2 beats in each dance; found {b0.size} and {r0.size}"
        )
    if np.any(np.diff(b0) <= 0) or np.any(np.diff(r0) <= 0):
        raise ParameterError("beat times must increase")
    if not max_stretch > 1.0:
        raise ParameterError(f"max_stretch={max_stretch} must be > 1")
    max_log = float(np.log(max_stretch))
    best = None
    for label, (sb, sr) in (("1:1", (1, 1)), ("every 2nd source beat", (2, 1)),
                            ("every 2nd reference beat", (1, 2))):
        for phase in range(max(sb, sr)):
            b, r = b0[phase % sb :: sb], r0[phase % sr :: sr]
            n = min(b.size, r.size)
            if n < 2:
                continue
            b, r = b[:n], r[:n]
            keep = _thin_anchors(b, r, max_log)
            if keep is None:
                continue
            mean = (b[keep[-1]] - b[keep[0]]) / (r[keep[-1]] - r[keep[0]])
            # nearest speed 1 first (an octave apart is a factor 2: 0.69 in log), then the
            # fewest dropped anchors; 1:1 wins ties
            score = (round(abs(np.log(mean)) / 0.05), n - keep.size)
            if best is None or score < best[0]:
                best = (score, label, b[keep], r[keep], float(mean), n)
    if best is None:
        ratio = (b0[-1] - b0[0]) / (r0[-1] - r0[0])
        raise ParameterError(
            f"the beat grids cannot be warped onto each other within max_stretch = {max_stretch:g} "
            f"(tempo ratio {ratio:.2f}, also at double or half tempo); set the dances' "
            "tempo_range_bpm or bpm, or raise [align] max_stretch"
        )
    _, pairing, b, r, mean, n_pairs = best
    speed = np.diff(b) / np.diff(r)
    t = np.asarray(times_s, dtype=np.float64)
    out = np.interp(t, r, b)
    out = np.where(t < r[0], b[0] + (t - r[0]) * mean, out)
    out = np.where(t > r[-1], b[-1] + (t - r[-1]) * mean, out)
    return out, {"n_pairs": int(b.size), "n_dropped": int(n_pairs - b.size),
                 "dropped_fraction": float((n_pairs - b.size) / n_pairs), "pairing": pairing,
                 "speed_min": float(speed.min()), "speed_max": float(speed.max()), "mean_speed": mean}


#: More than this fraction of the beat pairs dropped as warp anchors and the warp no longer
#: follows the beats: the grids disagree (unlike accents, a tempo that changes in one dance),
#: and between the kept anchors time runs straight across the accents.
MAX_DROPPED_FRACTION = 0.25


def dropped_anchors_warning(info: dict, what: str = "the beat warp") -> str | None:
    """A warning when a beat warp dropped more than :data:`MAX_DROPPED_FRACTION` of its anchors.

    Parameters
    ----------
    info : dict
        The ``info`` of :func:`beat_time_map` (``n_pairs`` kept, ``n_dropped``).
    what : str
        Names the warp in the message.

    Returns
    -------
    str or None
        The message, or None when few enough were dropped.
    """
    kept, dropped = int(info["n_pairs"]), int(info["n_dropped"])
    total = kept + dropped
    if total == 0 or dropped / total <= MAX_DROPPED_FRACTION:
        return None
    return (f"{what} dropped {dropped} of {total} beat pairs as anchors (more than "
            f"{MAX_DROPPED_FRACTION:.0%}): the two beat grids disagree, so accents between the kept "
            "anchors are not aligned; track like accents in both dances (the same joints, or "
            "their music) or fix the tempo with bpm")


# ------------------------------------------------------------------------ cross-fades

def raised_cosine(n: int) -> np.ndarray:
    """(n,) weights rising from 0 to 1 as 0.5 - 0.5 cos (both ends excluded, so a fade of n
    frames changes every one of them)."""
    if n <= 0:
        return np.zeros(0)
    return 0.5 - 0.5 * np.cos(np.pi * (np.arange(n) + 1.0) / (n + 1.0))


def crossfade(a: Motion, b: Motion, weight: np.ndarray) -> np.ndarray:
    """Values of a pose-wise blend of two motions on one skeleton: ``(1 - w) a + w b``.

    Rotations are slerped per joint, positions interpolated linearly.

    Parameters
    ----------
    a, b : Motion
        Same skeleton, same number of frames.
    weight : np.ndarray [shape=(T,)]
        0 keeps ``a``, 1 gives ``b``.

    Returns
    -------
    np.ndarray [shape=(T, C)]
    """
    sk = a.skeleton
    if not sk.same_layout(b.skeleton) or a.n_frames != b.n_frames:
        raise ParameterError("crossfade needs two motions on one skeleton with the same frames")
    w = np.asarray(weight, dtype=np.float64)
    out = (1.0 - w)[:, None] * a.values + w[:, None] * b.values
    for j in np.flatnonzero(sk.has_rotation):
        cols, order = sk.rotation_columns[j], sk.rotation_orders[j]
        qa, qb = euler_to_quat(a.values[:, cols], order), euler_to_quat(b.values[:, cols], order)
        qb = qb * np.where(np.sum(qa * qb, axis=-1) < 0, -1.0, 1.0)[:, None]  # shorter arc
        step = quat_exp(quat_log(quat_multiply(quat_conjugate(qa), qb)) * w[:, None])
        out[:, cols] = quat_to_euler(quat_multiply(qa, step), order)
    return out


# ------------------------------------------------------------------------- the ground

def heading_rad(motion: Motion, joint: int | str) -> np.ndarray:
    """(T,) turn of a joint's world rotation about the vertical, radians, unwrapped.

    The twist about world Z of the joint's world rotation (Z up): comparable between motions
    on one skeleton.
    """
    sk = motion.skeleton
    j = sk.index(joint)
    R, _ = global_transforms(motion)
    W = np.einsum("ab,tbc->tac", _axes(sk), R[:, j])
    q = quat_continuous(Rotation.from_matrix(W).as_quat(), axis=0)
    return np.unwrap(2.0 * np.arctan2(q[:, 2], q[:, 3]))


def _root_position_m(motion: Motion, joint: int) -> np.ndarray:
    """(T, 3) world position of a joint, metres, Z up."""
    _, p = global_transforms(motion)
    return p[:, joint] @ _axes(motion.skeleton).T * motion.skeleton.length_unit_m


def ground_transform(motion: Motion, yaw_rad, pivot_m, shift_m, lift_m=0.0) -> Motion:
    """Turn the whole motion about the vertical through ``pivot_m``, shift it on the floor and
    lift it by ``lift_m``.

    Parameters
    ----------
    yaw_rad : float or np.ndarray [shape=(T,)]
        Turn about world Z, radians.
    pivot_m : array-like [shape=(2,) or (T, 2)]
        World (x, y) of the vertical axis turned about, metres.
    shift_m : array-like [shape=(2,) or (T, 2)]
        World (x, y) shift applied after the turn, metres.
    lift_m : float or np.ndarray [shape=(T,)]
        Vertical shift, metres (default 0).

    Returns
    -------
    Motion
        Same skeleton; only the top-level roots' channels change.
    """
    sk = motion.skeleton
    T = motion.n_frames
    yaw = np.broadcast_to(np.asarray(yaw_rad, dtype=np.float64), (T,))
    pivot = np.zeros((T, 3))
    pivot[:, :2] = np.broadcast_to(np.asarray(pivot_m, dtype=np.float64), (T, 2))
    shift = np.zeros((T, 3))
    shift[:, :2] = np.broadcast_to(np.asarray(shift_m, dtype=np.float64), (T, 2))
    shift[:, 2] = np.broadcast_to(np.asarray(lift_m, dtype=np.float64), (T,))
    c, s = np.cos(yaw), np.sin(yaw)
    Rz = np.zeros((T, 3, 3))
    Rz[:, 0, 0], Rz[:, 0, 1], Rz[:, 1, 0], Rz[:, 1, 1], Rz[:, 2, 2] = c, -s, s, c, 1.0
    A = _axes(sk)
    M = np.einsum("ba,tbc,cd->tad", A, Rz, A)  # the turn in file axes
    L = local_rotations(motion)
    tl = local_translations(motion)
    out = np.array(motion.values, copy=True)
    for r in sk.roots:
        if not sk.has_rotation[r] or not sk.has_position[r]:
            if np.any(yaw != 0) or np.any(shift != 0):
                raise ParameterError(
                    f"root {sk.joint_names[r]!r} needs position and rotation channels to be turned and shifted"
                )
            continue
        out[:, sk.rotation_columns[r]] = matrix_to_euler(M @ L[:, r], sk.rotation_orders[r])
        p = tl[:, r] @ A.T * sk.length_unit_m
        p_new = np.einsum("tab,tb->ta", Rz, p - pivot) + pivot + shift
        t_new = p_new @ A / sk.length_unit_m
        if not sk.position_replaces_offset[r]:
            t_new = t_new - sk.offsets[r]
        out[:, sk.position_columns[r]] = t_new
    return motion.with_values(out)


def place_root(motion: Motion, reference: Motion, joint: int | str, mode: str = "start") -> tuple[Motion, dict]:
    """Turn and shift ``motion`` on the floor so ``joint`` starts (``"start"``) or is on average
    (``"mean"``) where and facing where it is in ``reference`` (same skeleton).

    Returns the placed motion and ``{"turn_deg", "shift_m"}``.
    """
    if mode not in ("start", "mean"):
        raise ParameterError(f"root placement {mode!r} must be 'start' or 'mean'")
    if not motion.skeleton.same_layout(reference.skeleton):
        raise ParameterError("place_root needs two motions on one skeleton")
    j = motion.skeleton.index(joint)
    ha, hb = heading_rad(motion, j), heading_rad(reference, j)
    pa, pb = _root_position_m(motion, j)[:, :2], _root_position_m(reference, j)[:, :2]
    if mode == "start":
        turn = hb[0] - ha[0]
        ca, cb = pa[0], pb[0]
    else:
        turn = float(np.angle(np.mean(np.exp(1j * hb))) - np.angle(np.mean(np.exp(1j * ha))))
        ca, cb = pa.mean(axis=0), pb.mean(axis=0)
    turn = float((turn + np.pi) % (2.0 * np.pi) - np.pi)
    out = ground_transform(motion, turn, ca, cb - ca)
    return out, {"turn_deg": float(np.degrees(turn)), "shift_m": [float(x) for x in cb - ca]}


def loop(motion: Motion, n_frames: int, *, joint: int | str, crossfade_s: float = 0.5) -> Motion:
    """Repeat a clip to ``n_frames`` frames.

    Each repetition is turned and shifted on the floor so that its first frame stands where,
    and faces where, the previous repetition's frame at the start of the cross-fade does; the
    ``crossfade_s`` seconds of overlap are blended with raised-cosine weights (:func:`crossfade`).
    """
    if n_frames <= motion.n_frames:
        return motion.with_values(motion.values[:n_frames])
    L = motion.n_frames
    F = int(min(max(round(crossfade_s * motion.fps), 0), L // 2))
    if L < 2 or L - F < 1:
        raise ParameterError(f"a clip of {L} frames cannot loop with a {crossfade_s} s cross-fade")
    j = motion.skeleton.index(joint)
    out = motion
    while out.n_frames < n_frames:
        start = out.n_frames - F
        anchor = out.with_values(out.values[start : start + 1])
        placed, _ = place_root(motion, _repeat(anchor, L), j, "start")
        head = placed.with_values(placed.values[:F])
        tail = out.with_values(out.values[start:])
        fade = crossfade(tail, head, raised_cosine(F)) if F else np.zeros((0, out.values.shape[1]))
        values = np.concatenate([out.values[:start], fade, placed.values[F:]], axis=0)
        out = out.with_values(values)
    return out.with_values(out.values[:n_frames], looped_to_frames=int(n_frames))


def _repeat(one: Motion, n: int) -> Motion:
    return one.with_values(np.repeat(one.values, n, axis=0))
