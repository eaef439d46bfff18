"""How much a repair changed a motion: displacements, and whether it made the motion rougher.

:func:`motion_change` compares a motion before and after (same skeleton, frames and fps):

* ``displacement``: per joint the largest distance (mm) its world position moved over the
  frames, and the upper body's change relative to the pelvis (the body's moving root; the
  spine, head and arm joints' positions in the pelvis frame, mean and max mm), which the
  footskate cleanup should leave alone;
* ``smoothness``: peak acceleration and jerk of every joint's world position (finite
  differences at the clip's fps, m/s^2 and m/s^3) and the peak angular speed of each knee
  (deg/s) before and after, and their ratios (after / before, per joint and overall).

A peak is the :data:`PEAK_PERCENTILE` th percentile over frames, not the maximum: one frame's
spike (a capture glitch, a touchdown) would make the maximum a figure of that frame alone. The
overall peak is that percentile over frames of the largest value over the joints (the knees).
A ratio is ``after / before``; 1 where both peaks are 0, NaN (``null`` in JSON) where only the
input's is. Of an unchanged motion every displacement is 0 and every ratio 1.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..motion.groups import joint_groups
from ..motion.kinematics import global_transforms
from ..motion.motion import Motion
from .anatomy import anatomy
from .mjcf import world_rotation

__all__ = ["PEAK_PERCENTILE", "format_change", "joint_world_positions", "knee_angles_deg", "motion_change",
           "peak", "peak_ratio", "time_derivative"]

#: Percentile over frames taken as a signal's peak (robust to a one-frame spike).
PEAK_PERCENTILE = 99.9


def joint_world_positions(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """World rotations and positions of every joint, hhtsim's world (Z up), metres.

    Returns
    -------
    R : np.ndarray [shape=(T, J, 3, 3)]
        World rotations (world axes).
    p : np.ndarray [shape=(T, J, 3)]
        World positions, metres.
    """
    sk = motion.skeleton
    A = world_rotation(sk)
    R_file, p_file = global_transforms(motion)
    R = np.einsum("ab,tjbc->tjac", A, R_file)
    p = np.einsum("ab,tjb->tja", A, p_file) * sk.length_unit_m
    return R, p


def time_derivative(x: np.ndarray, fps: float, order: int) -> np.ndarray:
    """``order`` th backward finite difference of ``x`` (T, ...) over frames, per second^order:
    (T - order, ...)."""
    if order < 1 or not np.isfinite(fps) or fps <= 0:
        raise ParameterError(f"time_derivative: order={order!r}, fps={fps!r}: need order >= 1, fps > 0")
    return np.diff(np.asarray(x, dtype=float), n=order, axis=0) * float(fps) ** order


def peak(x: np.ndarray, percentile: float = PEAK_PERCENTILE) -> np.ndarray:
    """The ``percentile`` over frames (axis 0) of ``x`` (T, ...): (...); NaN for no frames."""
    x = np.asarray(x, dtype=float)
    if len(x) == 0:
        return np.full(x.shape[1:], np.nan)
    return np.percentile(x, percentile, axis=0)


def peak_ratio(after: np.ndarray, before: np.ndarray) -> np.ndarray:
    """``after / before`` of peaks (...): 1 where both are 0, NaN where only ``before`` is."""
    a, b = np.asarray(after, dtype=float), np.asarray(before, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = a / b
    return np.where(b > 0, r, np.where(a == 0, 1.0, np.nan))


def knee_angles_deg(p: np.ndarray, legs) -> dict[str, np.ndarray]:
    """Knee flexion per frame, degrees (0 = straight): side -> (T,), from the world positions
    ``p`` (T, J, 3) of hip, knee and ankle (``legs``: side -> object with hip, knee, ankle)."""
    out = {}
    for side, leg in legs.items():
        u = p[:, leg.hip] - p[:, leg.knee]
        v = p[:, leg.ankle] - p[:, leg.knee]
        # atan2 of |u x v| and u.v: well-conditioned at a straight knee, where arccos is not
        inner = np.degrees(np.arctan2(np.linalg.norm(np.cross(u, v), axis=1), np.sum(u * v, axis=1)))
        out[side] = 180.0 - inner
    return out


def _upper_in_pelvis(sk, R: np.ndarray, p: np.ndarray, upper: list[int]) -> np.ndarray:
    """(T, U, 3) positions of the ``upper`` joints in the pelvis (moving root) frame, metres."""
    root = sk.moving_roots[-1] if sk.moving_roots else 0
    rel = p[:, upper] - p[:, root][:, None]
    return np.einsum("tba,tub->tua", R[:, root], rel)


def _series_summary(before: np.ndarray, after: np.ndarray, names) -> dict:
    """Peaks (..., per named column) before and after, and their ratios, per column and overall."""
    pb, pa = peak(before), peak(after)
    ob, oa = peak(before.max(axis=1)), peak(after.max(axis=1))
    return {
        "before": float(ob), "after": float(oa), "ratio": float(peak_ratio(oa, ob)),
        "per_joint": {n: {"before": float(b), "after": float(a), "ratio": float(r)}
                      for n, b, a, r in zip(names, pb, pa, peak_ratio(pa, pb))},
    }


def motion_change(before: Motion, after: Motion) -> dict:
    """Displacements and smoothness of ``after`` against ``before`` (see the module docstring).

    Parameters
    ----------
    before, after : Motion
        Same skeleton joints, frame count and fps (a repair's input and output).

    Returns
    -------
    dict
        ``displacement``: ``per_joint_max_mm`` (joint name -> mm), ``max_mm`` and
        ``max_joint``, ``upper_body_mean_mm`` and ``upper_body_max_mm`` (relative to the
        pelvis; 0 without upper-body joints).
        ``smoothness``: ``acceleration_m_s2``, ``jerk_m_s3`` (overall ``before``, ``after``,
        ``ratio`` and ``per_joint`` of each) and ``knee_speed_deg_s`` (the same, per knee),
        plus ``knee_step_max_deg`` (largest knee change between two frames, before and after),
        ``fps`` and ``peak_percentile``. Non-finite entries are NaN (``null`` in JSON).
    """
    sk = before.skeleton
    if (after.skeleton.n_joints != sk.n_joints or after.n_frames != before.n_frames
            or after.fps != before.fps):
        raise ParameterError(f"motion_change: after has {after.skeleton.n_joints} joints, "
                             f"{after.n_frames} frames at {after.fps:g} fps; before "
                             f"{sk.n_joints}, {before.n_frames} at {before.fps:g}")
    fps = before.fps
    names = list(sk.joint_names)
    Rb, pb = joint_world_positions(before)
    Ra, pa = joint_world_positions(after)
    disp = np.linalg.norm(pa - pb, axis=2) * 1000.0  # (T, J) mm
    per_joint = disp.max(axis=0) if len(disp) else np.zeros(len(names))
    upper = [sk.index(n) for n in joint_groups(sk)["upper"]]
    if upper:
        d_up = np.linalg.norm(_upper_in_pelvis(sk, Ra, pa, upper) - _upper_in_pelvis(sk, Rb, pb, upper),
                              axis=2) * 1000.0
        up_mean, up_max = float(d_up.mean()), float(d_up.max())
    else:
        up_mean = up_max = 0.0
    j_max = int(np.argmax(per_joint))
    displacement = {
        "per_joint_max_mm": {n: float(v) for n, v in zip(names, per_joint)},
        "max_mm": float(per_joint[j_max]), "max_joint": names[j_max],
        "upper_body_mean_mm": up_mean, "upper_body_max_mm": up_max,
    }

    def magnitude(p, order):
        return np.linalg.norm(time_derivative(p, fps, order), axis=2)  # (T - order, J)

    smooth = {
        "fps": float(fps), "peak_percentile": PEAK_PERCENTILE,
        "acceleration_m_s2": _series_summary(magnitude(pb, 2), magnitude(pa, 2), names),
        "jerk_m_s3": _series_summary(magnitude(pb, 3), magnitude(pa, 3), names),
    }
    legs = anatomy(sk).legs
    if legs:
        kb, ka = knee_angles_deg(pb, legs), knee_angles_deg(pa, legs)
        sides = list(legs)
        speed_b = np.stack([np.abs(time_derivative(kb[s], fps, 1)) for s in sides], axis=1)
        speed_a = np.stack([np.abs(time_derivative(ka[s], fps, 1)) for s in sides], axis=1)
        smooth["knee_speed_deg_s"] = _series_summary(speed_b, speed_a, sides)
        smooth["knee_step_max_deg"] = {
            "before": float(speed_b.max() / fps) if len(speed_b) else 0.0,
            "after": float(speed_a.max() / fps) if len(speed_a) else 0.0,
        }
    return {"displacement": displacement, "smoothness": smooth}


def format_change(change: dict) -> str:
    """One line: largest displacement, upper body, and the roughness ratios."""
    d, s = change["displacement"], change["smoothness"]

    def num(v, fmt):
        return "n/a" if v is None or not np.isfinite(v) else format(v, fmt)

    acc, jerk = s["acceleration_m_s2"], s["jerk_m_s3"]
    line = (f"change       joints moved {num(d['max_mm'], '.0f')} mm at most ({d['max_joint']}), upper "
            f"body {num(d['upper_body_mean_mm'], '.1f')} mm mean / {num(d['upper_body_max_mm'], '.1f')} "
            f"max vs the pelvis; peak accel x{num(acc['ratio'], '.2f')} ({num(acc['before'], '.0f')} -> "
            f"{num(acc['after'], '.0f')} m/s^2), jerk x{num(jerk['ratio'], '.2f')}")
    if "knee_speed_deg_s" in s:
        k = s["knee_speed_deg_s"]
        line += (f", knee speed x{num(k['ratio'], '.2f')} ({num(k['before'], '.0f')} -> "
                 f"{num(k['after'], '.0f')} deg/s)")
    return line
