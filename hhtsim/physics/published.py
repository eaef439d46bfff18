"""Published physical-plausibility metrics under their own names (DESIGN.md section 3).

Each function computes one metric the way its paper or public evaluation code does, at the
frame rate that code assumes, so hhtsim's numbers can stand beside the published tables:

- :func:`physdiff_metrics`: PhysDiff (Yuan et al., ICCV 2023) Penetrate, Float, Skate (mm).
- :func:`gmd_skate_ratio`: GMD's skate ratio (Karunratanakul et al., ICCV 2023; HumanML3D,
  20 fps).
- :func:`lodge_skate_ratio`: LODGE's foot-skating ratio (Li et al., CVPR 2024; 30 fps).
- :func:`edge_pfc_windows`: EDGE's Physical Foot Contact score (Tseng et al., CVPR 2023) per
  5 s window, with the median and 95th percentile over windows.
- :func:`published_metrics`: all of them from what a replay gives, one flat dict;
  :func:`published_metrics_of_replay` reads those inputs from a :class:`Replay`.

Inputs are metres, Z up, the floor at z = 0, time on the first axis; none is modified. Frame
rates are resampled (linear interpolation, :func:`hhtsim.physics.pfc.resample_linear`) to the
rate each metric was published at, because per-frame thresholds and displacements depend on it.
Non-finite input raises a :class:`~hhtsim.errors.ParameterError` (a NaN frame would otherwise
turn into a silent NaN or a silently skipped frame); NaN is returned only where a metric is not
defined, as each function documents (too few frames, no feet, no contact frame for LODGE).
"""

from __future__ import annotations

import math

import numpy as np

from .._validate import check_positive
from ..errors import ParameterError
from .pfc import PFC_CLIP_S, PFC_FPS, foot_joint_points, pfc_clip, resample_linear

__all__ = [
    "GMD_FPS",
    "LODGE_FPS",
    "PHYSDIFF_FPS",
    "PUBLISHED_KEYS",
    "edge_pfc_windows",
    "gmd_skate_ratio",
    "lodge_skate_ratio",
    "physdiff_metrics",
    "published_metrics",
    "published_metrics_of_replay",
]

#: PhysDiff's table is on HumanML3D, stored at 20 fps: its per-frame Skate is at that rate.
PHYSDIFF_FPS = 20.0
PHYSDIFF_TOLERANCE_M = 0.005
#: Foot-joint contact height for PhysDiff's Skate (the paper gives none for joints; GMD's, on
#: the same HumanML3D joints).
PHYSDIFF_CONTACT_M = 0.05

GMD_FPS = 20.0          # GMD's code hard-codes fps = 20 (HumanML3D)
GMD_HEIGHT_M = 0.05     # foot below 5 cm in both frames
GMD_SPEED_M_S = 0.5     # horizontal speed and its moving average above 0.5 m/s
GMD_WINDOW = 5          # frames (scipy uniform_filter1d, mode="constant", origin=0)

LODGE_FPS = 30.0
LODGE_ANKLE_M = 0.08    # ankle <= 8 cm ...
LODGE_TOE_M = 0.05      # ... and toe <= 5 cm above the first frame's toe height
LODGE_SLIDE_M = 0.01    # > 1 cm per frame
LODGE_TOE_TIE_M = 0.02  # toes within 2 cm at frame 0: the ground is their mean, else the lower

#: Keys of :func:`published_metrics`, in order.
PUBLISHED_KEYS = ("physdiff_penetrate_mm", "physdiff_float_mm", "physdiff_skate_mm",
                  "gmd_skate_ratio", "lodge_skate_ratio", "edge_pfc_median", "edge_pfc_p95")

_NAN = float("nan")


# --- validation ---------------------------------------------------------------------------

def _array(name: str, x, tail: tuple, T: int | None = None) -> np.ndarray:
    """``x`` as a float array of shape (T,) + ``tail`` (None in ``tail``: any size), finite."""
    a = np.asarray(x, dtype=np.float64)
    want = "(T" + "".join(f", {'n' if d is None else d}" for d in tail) + ")"
    if a.ndim != 1 + len(tail) or any(d is not None and a.shape[1 + i] != d
                                      for i, d in enumerate(tail)):
        raise ParameterError(f"{name} has shape {a.shape}; it must be {want} (time first)")
    if T is not None and a.shape[0] != T:
        raise ParameterError(f"{name} has {a.shape[0]} frames, the other inputs {T}; "
                             "pass arrays of one clip")
    bad = ~np.isfinite(a.reshape(a.shape[0], math.prod(a.shape[1:]))).all(axis=1)
    if bad.any():
        raise ParameterError(f"{name} is not finite at frame {int(np.flatnonzero(bad)[0])} "
                             f"({int(bad.sum())} frame(s)); fill or trim those frames first")
    return a


def _rate(name: str, value) -> float:
    return check_positive(name, value, unit="Hz")


def _resampled(x: np.ndarray, fps: float, at_fps: float | None) -> tuple[np.ndarray, float]:
    if at_fps is None or len(x) == 0:
        return x, fps
    return resample_linear(x, fps, at_fps), at_fps


def _moving_mean_zero_padded(x: np.ndarray, w: int) -> np.ndarray:
    """Centred moving mean along axis 0 over ``w`` samples, zeros outside (what
    ``scipy.ndimage.uniform_filter1d(x, w, axis=0, mode="constant", origin=0)`` gives)."""
    pad = [(w // 2, w - 1 - w // 2)] + [(0, 0)] * (x.ndim - 1)
    c = np.cumsum(np.pad(x, pad), axis=0)
    c = np.concatenate([np.zeros((1,) + x.shape[1:]), c], axis=0)
    return (c[w:] - c[:-w]) / w


# --- PhysDiff -----------------------------------------------------------------------------

def physdiff_metrics(lowest_z_m, foot_z_m, foot_xy_m, fps: float, tolerance_m: float = 0.005,
                     *, contact_height_m: float = PHYSDIFF_CONTACT_M,
                     at_fps: float | None = PHYSDIFF_FPS) -> dict:
    """PhysDiff's Penetrate, Float and Skate.

    Parameters
    ----------
    lowest_z_m : np.ndarray [shape=(T,)]
        Height of the lowest body point each frame, metres (floor at 0).
    foot_z_m : np.ndarray [shape=(T, F)]
        Height of each foot joint (F may be 0: no feet), metres.
    foot_xy_m : np.ndarray [shape=(T, F, 2)]
        Horizontal position of the same joints, metres.
    fps : float
        Frame rate of the inputs, Hz.
    tolerance_m : float
        PhysDiff's tolerance (5 mm) for Penetrate and Float.
    contact_height_m : float
        A foot joint is in contact below this height. PhysDiff says "foot joints that contact
        the ground in two adjacent frames" without a height; 5 mm on joints (which sit
        centimetres above the sole) would find no contact, so the default is GMD's 5 cm on the
        same HumanML3D joints. Pass ``tolerance_m`` for the literal reading.
    at_fps : float or None
        Rate the Skate displacement is measured at (PhysDiff's table is on HumanML3D,
        20 fps); None keeps ``fps``.

    Returns
    -------
    dict
        ``penetrate_mm``: mean over all T frames of max(depth - tolerance, 0), depth = -lowest
        point (the excess beyond the tolerance: a 5 mm tolerance forgives the first 5 mm);
        ``float_mm``: mean over all T frames of max(height - tolerance, 0), height = lowest
        point; flight counts as floating, as in PhysDiff (no support test);
        ``skate_mm``: mean horizontal displacement per frame (at ``at_fps``) over the pairs
        (joint, t -> t + 1) where the joint is below ``contact_height_m`` at t and t + 1; 0.0
        when there is no such pair (nothing in contact slides).
        NaN: penetrate and float when T = 0; skate when F = 0 or fewer than 2 frames at
        ``at_fps``.

    Examples
    --------
    >>> import numpy as np
    >>> z = np.array([-0.015, -0.015, 0.025, 0.025])    # 15 mm deep, then 25 mm up
    >>> m = physdiff_metrics(z, np.zeros((4, 0)), np.zeros((4, 0, 2)), fps=20.0)  # no feet
    >>> round(m["penetrate_mm"], 9), round(m["float_mm"], 9)
    (5.0, 10.0)
    """
    fps = _rate("fps", fps)
    at_fps = None if at_fps is None else _rate("at_fps", at_fps)
    try:
        tol = float(tolerance_m)
    except (TypeError, ValueError):
        tol = float("nan")
    if not (math.isfinite(tol) and tol >= 0):
        raise ParameterError(f"tolerance_m={tolerance_m} must be a finite number >= 0 (metres)")
    h = check_positive("contact_height_m", contact_height_m, unit="metres")
    z = _array("lowest_z_m", lowest_z_m, ())
    T = len(z)
    fz = _array("foot_z_m", foot_z_m, (None,), T)
    fxy = _array("foot_xy_m", foot_xy_m, (fz.shape[1], 2), T)
    out = {"penetrate_mm": _NAN, "float_mm": _NAN, "skate_mm": _NAN}
    if T:
        out["penetrate_mm"] = 1000.0 * float(np.maximum(-z - tol, 0.0).mean())
        out["float_mm"] = 1000.0 * float(np.maximum(z - tol, 0.0).mean())
    if fz.shape[1] == 0 or T == 0:
        return out
    fz, _ = _resampled(fz, fps, at_fps)
    fxy, _ = _resampled(fxy, fps, at_fps)
    if len(fz) < 2:
        return out
    both = (fz[1:] < h) & (fz[:-1] < h)
    step = np.linalg.norm(fxy[1:] - fxy[:-1], axis=-1)
    out["skate_mm"] = 1000.0 * float(step[both].mean()) if both.any() else 0.0
    return out


# --- GMD ----------------------------------------------------------------------------------

def gmd_skate_ratio(foot_z_m, foot_xy_m, fps: float, *, at_fps: float | None = GMD_FPS) -> float:
    """GMD's skate ratio (``calculate_skating_ratio`` in its evaluation code).

    Parameters
    ----------
    foot_z_m : np.ndarray [shape=(T, F)]
        Height of each foot joint, metres (GMD: HumanML3D joints 10 and 11, the balls of the
        feet; hhtsim passes the toes).
    foot_xy_m : np.ndarray [shape=(T, F, 2)]
        Their horizontal positions, metres.
    fps : float
        Frame rate of the inputs, Hz.
    at_fps : float or None
        The inputs are resampled to this rate first: GMD's code multiplies displacements by a
        fixed 20 fps and averages over 5 frames, so the ratio is only GMD's at 20 fps. None
        measures at ``fps`` (speeds still in m/s).

    Returns
    -------
    float
        Fraction of the T - 1 frame steps (at ``at_fps``) where some foot skates: below 5 cm at
        both ends of the step, horizontal speed > 0.5 m/s, and that speed's centred 5-step
        moving average > 0.5 m/s. The average is zero-padded at the ends, as in GMD's code
        (scipy ``uniform_filter1d(mode="constant")``), which is why
        :func:`hhtsim.physics.metrics.skate_flags` (edge-padded) is not reused here. NaN when
        F = 0 or fewer than 2 frames at ``at_fps``.
    """
    fps = _rate("fps", fps)
    at_fps = None if at_fps is None else _rate("at_fps", at_fps)
    fz = _array("foot_z_m", foot_z_m, (None,))
    fxy = _array("foot_xy_m", foot_xy_m, (fz.shape[1], 2), len(fz))
    if fz.shape[1] == 0 or len(fz) == 0:
        return _NAN
    fz, rate = _resampled(fz, fps, at_fps)
    fxy, _ = _resampled(fxy, fps, at_fps)
    if len(fz) < 2:
        return _NAN
    speed = np.linalg.norm(fxy[1:] - fxy[:-1], axis=-1) * rate        # (T-1, F), m/s
    avg = _moving_mean_zero_padded(speed, GMD_WINDOW)
    contact = (fz[:-1] < GMD_HEIGHT_M) & (fz[1:] < GMD_HEIGHT_M)
    skating = contact & (speed > GMD_SPEED_M_S) & (avg > GMD_SPEED_M_S)
    return float(skating.any(axis=1).mean())


# --- LODGE --------------------------------------------------------------------------------

def lodge_skate_ratio(ankle_m, toe_m, fps: float, *, at_fps: float | None = LODGE_FPS,
                      distance: str = "code") -> float:
    """LODGE's foot-skating ratio (``calc_foot_skating_ratio`` in its evaluation code).

    Parameters
    ----------
    ankle_m, toe_m : np.ndarray [shape=(T, S, 3)]
        Ankle and toe positions of each of S feet (left, right), metres, Z up.
    fps : float
        Frame rate of the inputs, Hz.
    at_fps : float or None
        Resampled to this rate first (LODGE's 1 cm per frame is at 30 fps); None keeps ``fps``.
    distance : {"code", "euclidean"}
        The per-frame horizontal step of a joint. ``"code"``: ``|mean(dx, dy)|``, what LODGE's
        script computes (``abs(mean(vel[..., [x, z]]))`` with Y up) and what its published
        ratios come from; ``"euclidean"``: hypot(dx, dy), the "1 cm per frame" of the paper
        taken literally. They differ by direction: a 2 cm step along x is 1 cm by the code.

    Returns
    -------
    float
        The ground is the first frame's toe height (the toes' mean when they are within 2 cm
        of each other, else the lower toe). A foot is in contact at frame t when its ankle is
        <= 8 cm and its toe <= 5 cm above that ground; it slides at t when in contact and its
        ankle's or toe's step from t to t + 1 exceeds 1 cm (the last frame has no step, so it
        never slides, as in the code). Per foot: sliding frames / contact frames; the ratio
        is the mean over the feet (LODGE reports (left + right) / 2). A foot with no contact
        frame is left out of the mean (LODGE's code gives NaN for the clip). NaN when no foot
        has a contact frame, S = 0, or fewer than 2 frames at ``at_fps``. LODGE's script cuts
        one version of its input at 600 frames; nothing is cut here.
    """
    if distance not in ("code", "euclidean"):
        raise ParameterError(f"distance={distance!r} must be 'code' (LODGE's script) or "
                             "'euclidean' (the paper's 1 cm taken literally)")
    fps = _rate("fps", fps)
    at_fps = None if at_fps is None else _rate("at_fps", at_fps)
    ankle = _array("ankle_m", ankle_m, (None, 3))
    toe = _array("toe_m", toe_m, (ankle.shape[1], 3), len(ankle))
    if ankle.shape[1] == 0 or len(ankle) == 0:
        return _NAN
    ankle, _ = _resampled(ankle, fps, at_fps)
    toe, _ = _resampled(toe, fps, at_fps)
    if len(ankle) < 2:
        return _NAN
    toe0 = toe[0, :, 2]
    ground = toe0.mean() if np.ptp(toe0) < LODGE_TOE_TIE_M else toe0.min()
    contact = (ankle[..., 2] - ground <= LODGE_ANKLE_M) & (toe[..., 2] - ground <= LODGE_TOE_M)

    def steps(p):  # (T, S): step from t to t + 1, 0 at the last frame
        d = np.zeros(p.shape[:2] + (2,))
        d[:-1] = p[1:, :, :2] - p[:-1, :, :2]
        return np.abs(d.mean(axis=-1)) if distance == "code" else np.linalg.norm(d, axis=-1)

    slide = contact & ((steps(ankle) > LODGE_SLIDE_M) | (steps(toe) > LODGE_SLIDE_M))
    n = contact.sum(axis=0)
    if not n.any():
        return _NAN
    return float(np.mean(slide.sum(axis=0)[n > 0] / n[n > 0]))


# --- EDGE ---------------------------------------------------------------------------------

def _pfc_spans(n_frames: int) -> list[tuple[int, int]]:
    # the windows of hhtsim.physics.pfc.pfc: whole 5 s clips, plus a tail of >= 1 s
    n = round(PFC_CLIP_S * PFC_FPS)
    spans = [(s, min(s + n, n_frames)) for s in range(0, max(n_frames - n + 1, 1), n)]
    tail = spans[-1][1]
    if n_frames - tail >= PFC_FPS:
        spans.append((tail, n_frames))
    return spans


def edge_pfc_windows(root_m, left_m, right_m, fps: float) -> dict:
    """EDGE's PFC of each 5 s window of a motion, and its median and 95th percentile.

    Parameters
    ----------
    root_m : np.ndarray [shape=(T, 3)]
        Root (pelvis) positions, metres, Z up.
    left_m, right_m : np.ndarray [shape=(T, 2, 3)]
        Ankle and toe positions of each foot.
    fps : float
        Frame rate, Hz; resampled to 30 fps (EDGE's rate) first.

    Returns
    -------
    dict
        ``scores``: np.ndarray [shape=(W,)], 1e4 x :func:`~hhtsim.physics.pfc.pfc_clip`
        of each window, in time order (the windows of :func:`~hhtsim.physics.pfc.pfc`:
        consecutive 5 s, a motion shorter than 5 s is one window, a remainder of >= 1 s is a
        last, shorter window; their mean is ``pfc``); ``median`` and ``p95`` (linear
        interpolation, ``np.percentile``) over the windows, floats. EDGE reports the mean over
        its 5 s test clips; the median and p95 describe how the score spreads over one long
        dance. With fewer than 3 frames at 30 fps there is no acceleration: ``scores`` is
        empty and both are NaN.
    """
    fps = _rate("fps", fps)
    root = _array("root_m", root_m, (3,))
    left = _array("left_m", left_m, (2, 3), len(root))
    right = _array("right_m", right_m, (2, 3), len(root))
    empty = {"scores": np.zeros(0), "median": _NAN, "p95": _NAN}
    if len(root) == 0:
        return empty
    r, lf, rf = (resample_linear(x, fps, PFC_FPS) for x in (root, left, right))
    if len(r) < 3:
        return empty
    scores = np.array([1e4 * pfc_clip(r[a:b], lf[a:b], rf[a:b]) for a, b in _pfc_spans(len(r))])
    return {"scores": scores, "median": float(np.median(scores)),
            "p95": float(np.percentile(scores, 95))}


# --- all of them --------------------------------------------------------------------------

def published_metrics(lowest_z_m, left_m, right_m, root_m, fps: float) -> dict:
    """Every published metric of one replayed motion, under namespaced keys.

    Parameters
    ----------
    lowest_z_m : np.ndarray [shape=(T,)] or None
        Height of the lowest body point each frame, metres (None: the body has no geoms).
    left_m, right_m : np.ndarray [shape=(T, 2, 3)] or None
        Ankle (row 0) and toe (row 1) positions of each foot, metres, Z up (None: no such foot).
    root_m : np.ndarray [shape=(T, 3)]
        Root (pelvis) positions.
    fps : float
        Frame rate, Hz.

    Returns
    -------
    dict name -> float
        :data:`PUBLISHED_KEYS`: ``physdiff_penetrate_mm``, ``physdiff_float_mm``,
        ``physdiff_skate_mm`` (:func:`physdiff_metrics` with all ankles and toes as the foot
        joints), ``gmd_skate_ratio`` (:func:`gmd_skate_ratio` on the toes, GMD's foot joints
        being the balls of the feet), ``lodge_skate_ratio`` (:func:`lodge_skate_ratio`),
        ``edge_pfc_median``, ``edge_pfc_p95`` (:func:`edge_pfc_windows`). NaN where the metric
        is not defined: penetrate and float without ``lowest_z_m`` or frames; the foot metrics
        without feet and as their functions say; EDGE's unless both feet are given.
    """
    fps = _rate("fps", fps)
    root = _array("root_m", root_m, (3,))
    T = len(root)
    feet = {s: _array(f"{s}_m", a, (2, 3), T) for s, a in (("left", left_m), ("right", right_m))
            if a is not None}
    if lowest_z_m is not None:
        lowest_z_m = _array("lowest_z_m", lowest_z_m, (), T)
    out = dict.fromkeys(PUBLISHED_KEYS, _NAN)
    pts = np.stack(list(feet.values()), axis=1) if feet else np.zeros((T, 0, 2, 3))  # (T, S, 2, 3)
    joints = pts.reshape(T, 2 * pts.shape[1], 3)  # ankles and toes of every foot
    if lowest_z_m is not None or feet:
        z = np.zeros(T) if lowest_z_m is None else lowest_z_m
        pd = physdiff_metrics(z, joints[..., 2], joints[..., :2], fps)
        if lowest_z_m is not None:
            out["physdiff_penetrate_mm"], out["physdiff_float_mm"] = pd["penetrate_mm"], pd["float_mm"]
        out["physdiff_skate_mm"] = pd["skate_mm"]
    if feet:
        out["gmd_skate_ratio"] = gmd_skate_ratio(pts[:, :, 1, 2], pts[:, :, 1, :2], fps)
        out["lodge_skate_ratio"] = lodge_skate_ratio(pts[:, :, 0], pts[:, :, 1], fps)
    if len(feet) == 2:
        e = edge_pfc_windows(root, feet["left"], feet["right"], fps)
        out["edge_pfc_median"], out["edge_pfc_p95"] = e["median"], e["p95"]
    return out


def published_metrics_of_replay(replay, humanoid=None) -> dict:
    """:func:`published_metrics` of a :class:`~hhtsim.physics.replay.Replay`.

    The lowest body point is :func:`hhtsim.physics.contacts.lowest_points` (bottom of every
    body geom), the foot joints the ankle and toe bodies (the toe End Site when the rig has no
    toe joint), the root the pelvis body, as :func:`hhtsim.physics.metrics.measure` reads them.

    Parameters
    ----------
    replay : Replay
    humanoid : Humanoid, optional
        Defaults to ``replay.humanoid``.

    Returns
    -------
    dict name -> float
        As :func:`published_metrics`.
    """
    from .contacts import lowest_points

    humanoid = replay.humanoid if humanoid is None else humanoid
    lowest = lowest_points(humanoid, replay.geom_xpos, replay.geom_xmat)
    pts, root = foot_joint_points(replay, humanoid)
    return published_metrics(lowest if np.isfinite(lowest).all() else None,
                             pts.get("left"), pts.get("right"), root, replay.fps)
