"""Feet on the floor: the clip's floor offset, contacts by sole height, and skating.

A foot is *down* when its sole (the bottom of its lowest end sphere) is within a contact height
of the clip's floor level, with hysteresis; its speed is what skating measures and is no part
of the definition (a speed condition caps the skating that can be measured: a foot sliding
faster than it would count as in the air). The floor level the labels use is the clip's own
(:func:`floor_offset`), so a clip raised or lowered as a whole keeps its contacts and its
skating is still measured; the offset itself is judged as a metric of its own, against the
world floor (z = 0, or the floor height the user declares).

Skating is the horizontal displacement of the body point a planted foot stands on (rolling
over the sole does not count, sliding does) per contact frame, per plant (how far it slid and
how fast), per window (a short slide is not averaged away by a long clip) and per stance core
(the slowest tenth of a second of each plant: what a drifting body moves and a low swing
does not).

Metres, seconds, Z up; arrays are time-first.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "PLANT_SPEED_M_S",
    "SKATE_WINDOW_S",
    "STANCE_WINDOW_S",
    "FeetSummary",
    "floor_offset",
    "foot_contacts",
    "lower_soles",
    "plants",
    "skating_summary",
]

#: A sole moving slower than this (horizontally and vertically) is taken as planted when the
#: clip's floor level is estimated; for a 1.70 m figure, scaled with height.
PLANT_SPEED_M_S = 0.25
#: Window of the windowed skating figure (seconds): shorter than a step, longer than a frame.
SKATE_WINDOW_S = 0.5
#: Plants at least this long (seconds) make ``slide_speed_long_plants_m_s``: a stance of a walk
#: or a stand, not the brief touchdown of a run or a dash, whose foot brakes as it lands.
LONG_PLANT_S = 0.4
#: Window (seconds) of a plant's stance core: its slowest stretch of this length.
STANCE_WINDOW_S = 0.1
#: Below this share of planted frames the floor level is the lower soles' 5th percentile.
_MIN_PLANTED_SHARE = 0.05


def _speeds(sole_xyz: np.ndarray, fps: float) -> tuple[np.ndarray, np.ndarray]:
    """(T,) horizontal and vertical speed of a point, central differences (m/s)."""
    T = len(sole_xyz)
    h = np.zeros(T)
    v = np.zeros(T)
    if T > 1:
        d = np.diff(sole_xyz, axis=0) * fps
        hh = np.linalg.norm(d[:, :2], axis=1)
        vv = np.abs(d[:, 2])
        h[:-1] += hh
        h[1:] += hh
        v[:-1] += vv
        v[1:] += vv
        h[1:-1] *= 0.5
        v[1:-1] *= 0.5
    return h, v


def lower_soles(feet: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Sole height and lowest point of each foot over a replay.

    Parameters
    ----------
    feet : dict side -> FootSpheres (:func:`hhtsim.physics.contacts.foot_spheres`)

    Returns
    -------
    soles_m : np.ndarray [shape=(T, F)]
        Height of each foot's lowest sphere bottom (sides in ``feet``'s order).
    points_m : np.ndarray [shape=(T, F, 3)]
        That bottom point.
    lowest : np.ndarray [shape=(T, F), dtype=int]
        Which sphere of the foot it is.
    """
    cols, pts, idx = [], [], []
    for fs in feet.values():
        heights = fs.centres[..., 2] - fs.radii
        T = len(heights)
        k = heights.argmin(axis=1)
        cols.append(heights[np.arange(T), k])
        p = fs.centres[np.arange(T), k].copy()
        p[:, 2] -= fs.radii[k]
        pts.append(p)
        idx.append(k)
    if not cols:
        return np.zeros((0, 0)), np.zeros((0, 0, 3)), np.zeros((0, 0), dtype=int)
    return np.stack(cols, axis=1), np.stack(pts, axis=1), np.stack(idx, axis=1)


def floor_offset(soles_m: np.ndarray, sole_xyz_m: np.ndarray, fps: float, *,
                 plant_speed_m_s: float = PLANT_SPEED_M_S) -> tuple[float, np.ndarray]:
    """The clip's own floor level: where its planted feet stand, relative to z = 0.

    Parameters
    ----------
    soles_m : np.ndarray [shape=(T, F)]
        Sole height of each foot (its lowest point), metres above the world floor.
    sole_xyz_m : np.ndarray [shape=(T, F, 3)]
        The lowest point of each foot.
    fps : float
    plant_speed_m_s : float
        A sole slower than this, horizontally and vertically, is planted (only for this
        estimate: contacts themselves are labelled by height).

    Returns
    -------
    offset_m : float
        Median height of the lower sole over the frames where it is planted (the 5th percentile
        of the lower sole when fewer than 5 % of frames are): 0 for a clip standing on the
        floor, -0.02 for one sunk 2 cm into it. NaN without feet or frames.
    planted : np.ndarray [shape=(T,), dtype=bool]
        The frames used.
    """
    T = soles_m.shape[0]
    if T == 0 or soles_m.shape[1] == 0:
        return float("nan"), np.zeros(T, dtype=bool)
    lower = soles_m.argmin(axis=1)
    level = soles_m[np.arange(T), lower]
    point = sole_xyz_m[np.arange(T), lower]
    h, v = _speeds(point, fps)
    # a foot that changes over (the other sole becomes the lower one) is no plant that frame
    same = np.ones(T, dtype=bool)
    same[1:] &= lower[1:] == lower[:-1]
    same[:-1] &= lower[1:] == lower[:-1]
    planted = (h < plant_speed_m_s) & (v < plant_speed_m_s) & same
    if planted.sum() >= max(3, _MIN_PLANTED_SHARE * T):
        return float(np.median(level[planted])), planted
    return float(np.percentile(level, 5)), np.zeros(T, dtype=bool)


def _hysteresis(on: np.ndarray, stay: np.ndarray) -> np.ndarray:
    """True from a frame where ``on`` holds until the first frame where ``stay`` fails."""
    out = np.zeros(on.shape, dtype=bool)
    state = False
    for t in range(len(on)):
        state = bool(stay[t]) if state else bool(on[t])
        out[t] = state
    return out


def foot_contacts(sole_m: np.ndarray, floor_m: float, *, height_m: float,
                  hysteresis: float) -> np.ndarray:
    """(T,) bool: the foot is down.

    Down from a frame where the sole is within ``height_m`` of the floor level ``floor_m``
    until the first frame it rises above ``hysteresis x height_m``. A sole below the floor is
    down (penetration is measured elsewhere).
    """
    above = sole_m - (floor_m if np.isfinite(floor_m) else 0.0)
    return _hysteresis(above <= height_m, above <= hysteresis * height_m)


def plants(contact: np.ndarray) -> list[tuple[int, int]]:
    """Runs of consecutive contact frames: [(first, last)] (inclusive)."""
    c = np.asarray(contact, dtype=bool)
    if not c.any():
        return []
    edges = np.diff(np.concatenate([[0], c.astype(np.int8), [0]]))
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist()))


@dataclass(frozen=True)
class FeetSummary:
    """Skating of both feet (see :func:`skating_summary`); lengths in mm, speeds in m/s."""

    per_contact_frame_mm: float
    slide_speed_median_m_s: float
    slide_speed_long_plants_m_s: float
    slide_speed_window_p95_m_s: float
    plant_slide_max_mm: float
    slide_speed_stance_m_s: float
    total_m: float
    contact_pairs: int
    n_plants: int


def skating_summary(slips_xy_m: dict, contacts: dict, fps: float, *,
                    window_s: float = SKATE_WINDOW_S) -> FeetSummary:
    """Skating figures of the feet.

    Parameters
    ----------
    slips_xy_m : dict side -> np.ndarray [shape=(T, 2)]
        Row t: horizontal displacement (metres) from t - 1 to t of the body point the foot
        stood on at t - 1 (:meth:`hhtsim.physics.contacts.FootSpheres.slip`); row 0 is 0.
    contacts : dict side -> np.ndarray [shape=(T,), dtype=bool]
    fps : float
    window_s : float
        Window of ``slide_speed_window_p95_m_s``.

    Returns
    -------
    FeetSummary
        ``per_contact_frame_mm``: mean length of the slide per frame over the frames a foot is
        down at t - 1 and t (capture noise adds to it at a high frame rate);
        ``slide_speed_median_m_s``: over the plants (runs of contact frames, each weighted by
        its length), the median of the net slide speed: the length of the summed slide vectors
        over the plant's duration, so noise that goes back and forth cancels and a drift does
        not; ``slide_speed_window_p95_m_s``: the same net speed within ``window_s`` windows
        (hop half a window, per foot, windows with at least a quarter of their frames in
        contact), 95th percentile over the clip: a short slide is not averaged away;
        ``plant_slide_max_mm``: the longest net slide within one plant;
        ``slide_speed_stance_m_s``: over the plants of at least ``STANCE_WINDOW_S`` (weighted by
        length), the median of each plant's stance core, its slowest ``STANCE_WINDOW_S`` of net
        slide: a foot that shuffles low before landing counts as down but its stance is still
        still, while a body drifting during its plants moves every core; ``total_m``: the
        summed slide lengths; ``contact_pairs``, ``n_plants``.
    """
    lengths, speeds, weights, windows = [], [], [], []
    cores, core_weights = [], []
    cw_n = max(2, round(STANCE_WINDOW_S * fps))
    long_min = max(2, round(LONG_PLANT_S * fps))
    plant_slide, total, n_plants, pairs = 0.0, 0.0, 0, 0
    w = max(2, round(window_s * fps))
    hop = max(1, w // 2)
    for side, slip in slips_xy_m.items():
        c = np.asarray(contacts[side], dtype=bool)
        both = np.zeros(len(c), dtype=bool)
        both[1:] = c[1:] & c[:-1]
        s = np.where(both[:, None], slip, 0.0)
        norm = np.linalg.norm(s, axis=1)
        lengths.append(norm[both])
        total += float(norm.sum())
        pairs += int(both.sum())
        for a, b in plants(c):
            n_plants += 1
            if b - a >= 2:
                net = float(np.linalg.norm(s[a + 1: b + 1].sum(axis=0)))
                plant_slide = max(plant_slide, net)
                speeds.append(net * fps / (b - a))
                weights.append(b - a)
            if b - a >= cw_n:
                cp = np.concatenate([np.zeros((1, 2)), np.cumsum(s[a + 1: b + 1], axis=0)])
                core = np.linalg.norm(cp[cw_n:] - cp[:-cw_n], axis=1).min() * fps / cw_n
                cores.append(float(core))
                core_weights.append(b - a)
        T = len(c)
        cs = np.concatenate([np.zeros((1, 2)), np.cumsum(s, axis=0)])
        cb = np.concatenate([[0], np.cumsum(both)])
        for a in range(0, max(T - w, 0) + 1, hop):
            n = cb[min(a + w, T)] - cb[a]
            if n >= max(2, 0.25 * w):
                windows.append(float(np.linalg.norm(cs[min(a + w, T)] - cs[a])) * fps / n)
    per = 1000.0 * float(np.concatenate(lengths).mean()) if pairs else 0.0
    median = _weighted_median(speeds, weights)
    long = [(v, w) for v, w in zip(speeds, weights) if w >= long_min]
    median_long = _weighted_median([v for v, _ in long], [w for _, w in long])
    p95 = float(np.percentile(windows, 95)) if windows else 0.0
    stance = _weighted_median(cores, core_weights)
    return FeetSummary(per, median, median_long, p95, 1000.0 * plant_slide, stance, total, pairs,
                       n_plants)


def _weighted_median(values, weights) -> float:
    """Median of ``values`` with ``weights`` (0 when empty)."""
    if not len(values):
        return 0.0
    order = np.argsort(values)
    cw = np.cumsum(np.asarray(weights, dtype=float)[order])
    return float(np.asarray(values)[order][np.searchsorted(cw, 0.5 * cw[-1])])
