"""EDGE's Physical Foot Contact score (PFC) and the foot points it reads.

:func:`pfc` is the score of a motion (Tseng et al. 2023, EDGE: resampled to 30 fps, 5 s clips);
:func:`pfc_clip` the term of one clip; :func:`foot_joint_points` the ankle and toe positions
of a replay. Both the quality report (:mod:`hhtsim.physics.metrics`) and the published
metrics (:mod:`hhtsim.physics.published`) use them, so they sit below both.
"""

from __future__ import annotations

import numpy as np

from .anatomy import anatomy

__all__ = ["PFC_CLIP_S", "PFC_FPS", "PFC_STILL_M_S2", "foot_joint_points", "pfc", "pfc_clip", "resample_linear"]

PFC_FPS = 30.0    # EDGE evaluates at 30 fps ...
PFC_CLIP_S = 5.0  # ... on 5 s clips
#: Root accelerations below this (m/s^2) count as none (see :func:`pfc_clip`).
PFC_STILL_M_S2 = 1e-6


def pfc_clip(root: np.ndarray, left: np.ndarray, right: np.ndarray) -> float:
    """EDGE's Physical Foot Contact term of one clip (before the 1e4 factor).

    Parameters
    ----------
    root : np.ndarray [shape=(S, 3)]
        Root (pelvis) positions, metres, Z up, one row per frame at 30 fps.
    left, right : np.ndarray [shape=(S, 2, 3)]
        Ankle and toe positions of each foot.

    Returns
    -------
    float
        mean_t(vL * vR * a): a = ``|root acceleration|`` with its vertical part clamped at >= 0,
        divided by its maximum over the clip; vL, vR = the smaller horizontal displacement per
        frame of ankle and toe (not divided by the frame time). A root that never accelerates
        (maximum below :data:`PFC_STILL_M_S2`, i.e. still or at constant velocity up to
        rounding, where EDGE's code divides 0 by 0 or normalises rounding noise to 1) scores 0:
        it needs no support.
    """
    dt = 1.0 / PFC_FPS
    if len(root) < 3:
        return 0.0
    v = (root[1:] - root[:-1]) / dt
    a = (v[1:] - v[:-1]) / dt
    a[:, 2] = np.maximum(a[:, 2], 0.0)
    a = np.linalg.norm(a, axis=-1)
    peak = a.max()
    if not peak > PFC_STILL_M_S2:
        return 0.0
    a = a / peak
    vl = np.linalg.norm(left[2:, :, :2] - left[1:-1, :, :2], axis=-1).min(axis=1)
    vr = np.linalg.norm(right[2:, :, :2] - right[1:-1, :, :2], axis=-1).min(axis=1)
    return float(np.mean(vl * vr * a))


def resample_linear(x: np.ndarray, fps: float, new_fps: float) -> np.ndarray:
    """(N, ...) ``x`` (T, ...) sampled at ``fps`` re-sampled at ``new_fps`` by linear
    interpolation over the same span (N = floor(duration x new_fps) + 1)."""
    T = len(x)
    t = np.arange(T) / fps
    n = int(np.floor(t[-1] * new_fps + 1e-9)) + 1 if T else 0
    tn = np.arange(n) / new_fps
    flat = x.reshape(T, -1)
    out = np.stack([np.interp(tn, t, flat[:, c]) for c in range(flat.shape[1])], axis=1)
    return out.reshape((n,) + x.shape[1:])


def pfc(root: np.ndarray, left: np.ndarray, right: np.ndarray, fps: float) -> float:
    """EDGE's PFC of a motion: resampled to 30 fps (linear), cut into 5 s clips, 1e4 x the mean
    of :func:`pfc_clip` over the clips.

    A motion shorter than 5 s is one clip; the remainder after the last whole clip counts as a
    clip when it is at least 1 s long. Shapes as in :func:`pfc_clip`, at ``fps``.
    """
    r = resample_linear(root, fps, PFC_FPS)
    lf = resample_linear(left, fps, PFC_FPS)
    rf = resample_linear(right, fps, PFC_FPS)
    n = round(PFC_CLIP_S * PFC_FPS)
    starts = list(range(0, max(len(r) - n + 1, 1), n))
    spans = [(s, min(s + n, len(r))) for s in starts]
    tail = spans[-1][1]
    if len(r) - tail >= PFC_FPS:
        spans.append((tail, len(r)))
    scores = [pfc_clip(r[a:b], lf[a:b], rf[a:b]) for a, b in spans]
    return 1e4 * float(np.mean(scores))


def foot_joint_points(replay, humanoid) -> tuple[dict, np.ndarray]:
    """The points EDGE's PFC reads from a replay.

    Returns
    -------
    feet : dict
        side -> (T, 2, 3) ankle and toe (toe joint, else toe End Site, else ankle) positions,
        metres, Z up.
    root : np.ndarray [shape=(T, 3)]
        The pelvis body's positions.
    """
    sk = humanoid.skeleton
    an = anatomy(sk)
    bids = humanoid.body_ids()
    out = {}
    for side, leg in an.legs.items():
        ankle = replay.body_xpos[:, bids[leg.ankle]]
        if leg.toe is not None:
            toe = replay.body_xpos[:, bids[leg.toe]]
        else:
            es = np.flatnonzero(sk.end_site_parents == leg.ankle)
            toe = replay.site_xpos[:, _site_index(humanoid, int(es[0]))] if es.size else ankle
        out[side] = np.stack([ankle, toe], axis=1)
    return out, replay.body_xpos[:, bids[an.pelvis]]


def _site_index(humanoid, end_site: int) -> int:
    # sites are written in joint order, End Sites of one joint in file order
    order = np.argsort(humanoid.skeleton.end_site_parents, kind="stable")
    return int(np.flatnonzero(order == end_site)[0])
