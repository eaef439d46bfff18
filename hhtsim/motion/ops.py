"""Operations on motions: rest-frame removal, trimming, resampling. Each returns a new Motion."""

from __future__ import annotations

import weakref

import numpy as np

from ..errors import ParameterError
from .kinematics import local_rotations
from .motion import Motion
from .rotations import euler_to_quat, quat_to_euler, rotation_angles_deg, slerp_quats

__all__ = ["rest_frame_score", "detect_rest_frame", "drop_rest_frame", "trim", "resample", "sample_at"]

REST_SCORE_THRESHOLD = 1.5
#: Frame 0's change against the clip's median change above which a frame 0 that is also the
#: largest change of the clip counts as a rest pose (see :func:`detect_rest_frame`).
REST_MEDIAN_RATIO = 8.0


def _frame_jumps_deg(motion: Motion) -> np.ndarray:
    """(T - 1, J_rot) geodesic angle each rotating joint turns between consecutive frames."""
    sk = motion.skeleton
    R = local_rotations(motion)[:, sk.has_rotation]
    return rotation_angles_deg(R[:-1], R[1:])


def rest_frame_score(motion: Motion) -> float:
    """How much frame 0 stands apart from the rest of the clip.

    The mean geodesic angle (over joints that move at all) by which the pose changes from
    frame 0 to frame 1, divided by the 99.9th percentile of the same per-frame change over the
    rest of the clip. A calibration T-pose prepended to a take (Perfume, CMU salsa) scores
    2.3-8.2 on the shared data; ordinary first frames score at most 0.51.
    """
    return _rest_scores(motion)[0]


def _rest_scores(motion: Motion) -> tuple[float, float]:
    """(rest_frame_score, frame 0's change / the median per-frame change of the rest)."""
    if motion.n_frames < 4:
        return 0.0, 0.0
    ang = _frame_jumps_deg(motion)
    moving = ang[1:].max(axis=0) > 1e-3
    if not moving.any():
        return 0.0, 0.0
    per_frame = ang[:, moving].mean(axis=1)
    first = float(per_frame[0])
    typical, median = np.percentile(per_frame[1:], 99.9), np.median(per_frame[1:])
    return (first / typical if typical > 0 else float("inf") * (first > 0),
            first / median if median > 0 else float("inf") * (first > 0))


def detect_rest_frame(motion: Motion, threshold: float = REST_SCORE_THRESHOLD) -> bool:
    """True when frame 0 is a rest (calibration) pose.

    Either ``rest_frame_score > threshold``, or frame 0's change is the largest of the clip
    (score >= 1) and more than ``REST_MEDIAN_RATIO`` times its median change: a T-pose whose
    next frames still swing into the take (the CMU salsa files change 11, 9 and 6 degrees in
    their first three frames), which in a clip of a few seconds leaves frame 0 no more than
    1.2-1.4 times the percentile. On the shared data this finds the T-pose of the salsa files
    cut to 0.5-10 s; over 2000 windows cut from the middle of every shared file it adds 3
    detections to the percentile rule's 3.
    """
    key = (id(motion), float(threshold))
    kept = _RESTS.get(key)
    if kept is not None and kept[0]() is motion:  # the same (immutable) Motion: same answer
        return kept[1]
    score, ratio = _rest_scores(motion)
    found = score > threshold or (score >= 1.0 and ratio > REST_MEDIAN_RATIO)
    _RESTS[key] = (weakref.ref(motion), found)
    while len(_RESTS) > _RESTS_MAX:
        _RESTS.pop(next(iter(_RESTS)))
    return found


#: The last answers of detect_rest_frame, by the Motion's identity (a batch worker asks it of
#: the same dance, kept by :func:`hhtsim.io.bvh.keep_parsed`, in every scenario: 0.17 s for a
#: 70 s Perfume dance); a weak reference tells a reused id from the Motion it was.
_RESTS: dict = {}
_RESTS_MAX = 16


def drop_rest_frame(motion: Motion, *, force: bool = False) -> Motion:
    """Remove a rest-pose frame 0 if :func:`detect_rest_frame` finds one (always with ``force``).

    Returns the motion unchanged when frame 0 is part of the performance. The result's
    ``meta["rest_frame_dropped"]`` says which happened.
    """
    if motion.n_frames < 2:
        raise ParameterError(f"{motion!r} has {motion.n_frames} frame(s); nothing to drop")
    if force or detect_rest_frame(motion):
        return motion.with_values(motion.values[1:], rest_frame_dropped=True)
    return motion.with_values(motion.values, rest_frame_dropped=False)


def trim(motion: Motion, start_s: float = 0.0, end_s: float | None = None) -> Motion:
    """Frames with time t (from frame 0) in ``[start_s, end_s)``; ``end_s=None`` keeps the end."""
    end = motion.duration_s if end_s is None else float(end_s)
    if not (0.0 <= start_s < end):
        raise ParameterError(
            f"trim needs 0 <= start_s < end_s; got start_s={start_s}, end_s={end_s}"
        )
    t = motion.times_s
    keep = (t >= start_s - 1e-9) & (t < end - 1e-9)
    if not keep.any():
        raise ParameterError(
            f"trim [{start_s}, {end}) s holds no frame of a {motion.duration_s:.3f} s motion"
        )
    return motion.with_values(motion.values[keep], trimmed_s=(float(start_s), float(end)))


def resample(motion: Motion, fps: float) -> Motion:
    """Resample to another frame rate: slerp for rotations, linear for positions.

    The new frames lie at ``k / fps`` for every ``k`` with ``k / fps`` up to the time of the
    last old frame, so the first frame is kept and the clip length changes by less than one
    new frame.
    """
    fps = float(fps)
    if not (np.isfinite(fps) and fps > 0):
        raise ParameterError(f"fps={fps} must be > 0")
    if motion.n_frames < 2:
        raise ParameterError("resample needs a motion with at least 2 frames")
    n_new = int(np.floor(motion.times_s[-1] * fps + 1e-9)) + 1
    out = sample_at(motion, np.arange(n_new) / fps, fps)
    return out.with_values(out.values, resampled_from_fps=motion.fps)


def sample_at(motion: Motion, times_s: np.ndarray, fps: float) -> Motion:
    """The motion's poses at arbitrary times (a time warp): slerp for rotations, linear for
    positions; times outside the clip are clamped to its ends.

    Parameters
    ----------
    motion : Motion
        At least 2 frames.
    times_s : np.ndarray [shape=(T2,)]
        Source time of each new frame, seconds from the first frame (any order).
    fps : float
        Frame rate of the result.
    """
    fps = float(fps)
    if not (np.isfinite(fps) and fps > 0):
        raise ParameterError(f"fps={fps} must be > 0")
    if motion.n_frames < 2:
        raise ParameterError("sample_at needs a motion with at least 2 frames")
    t_new = np.asarray(times_s, dtype=np.float64)
    if t_new.ndim != 1 or not np.all(np.isfinite(t_new)):
        raise ParameterError("times_s must be a 1-D array of finite times in seconds")
    sk = motion.skeleton
    t_old = motion.times_s
    out = np.empty((t_new.size, sk.n_channels))
    for c in range(sk.n_channels):
        out[:, c] = np.interp(t_new, t_old, motion.values[:, c])
    rot = np.flatnonzero(sk.has_rotation)
    if rot.size:
        q = np.stack(
            [euler_to_quat(motion.values[:, sk.rotation_columns[j]], sk.rotation_orders[j]) for j in rot],
            axis=1,
        )
        q_new = slerp_quats(q, t_old, t_new)
        for k, j in enumerate(rot):
            out[:, sk.rotation_columns[j]] = quat_to_euler(q_new[:, k], sk.rotation_orders[j])
    return Motion(sk, out, fps, dict(motion.meta))
