"""Physics findings drawn on the preview: colours per geom and frame, floor marks, captions.

Everything here comes from a :class:`hhtsim.physics.report.QualityReport` (and, for where a
foot went through the floor, the replay's contacts), never from a second judgement:

- feet: green while the report has them in contact, red in exactly the frames it marks as
  sliding, the model's own colour in the air;
- bodies in self-penetration: violet for the frames of each event;
- ground penetration: an orange disc on the floor under the deepest floor contact (else under
  the lowest geom), in the frames where the report's ``ground_penetration_mm`` is deeper than
  :data:`GROUND_MARK_MM`;
- a caption: time, frame, penalty and verdict, and the findings of the current frame.

A ghost (the source motion, drawn translucent and without collisions) has its own colour.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._arrays import readonly
from ..errors import ParameterError
from .offscreen import Marker

__all__ = ["GHOST_RGBA", "GROUND_MARK_MM", "PALETTE", "OverlayTrack", "overlay_track", "plain_track"]

#: Overlay colours (RGBA). Red is kept for sliding feet alone, so a test (or a viewer) can
#: tell a sliding foot from anything else in the picture.
PALETTE = {
    "contact": (0.18, 0.68, 0.30, 1.0),
    "sliding": (0.92, 0.08, 0.06, 1.0),
    "self_penetration": (0.62, 0.30, 0.90, 1.0),
    "ground_mark": (1.0, 0.55, 0.0, 1.0),
}
#: The ghost's colour: translucent blue.
GHOST_RGBA = (0.30, 0.50, 0.95, 0.32)
#: Floor penetration shallower than this (mm) is not marked: soles a few millimetres into the
#: floor are capture noise (the same 5 mm the physics check ignores between body parts).
GROUND_MARK_MM = 5.0
_CODES = {"model": 0, "contact": 1, "sliding": 2, "self_penetration": 3}


@dataclass(frozen=True)
class OverlayTrack:
    """Per-frame overlay state of one replayed motion.

    Attributes
    ----------
    codes : np.ndarray [shape=(n_frames, n_geoms), dtype=int8]
        0 the model's colour, 1 contact, 2 sliding, 3 self-penetration; geoms in the order of
        the scene geometry.
    base_rgba : np.ndarray [shape=(n_geoms, 4)]
        The model's colours.
    mark_frames : np.ndarray [shape=(n_marks,), dtype=int]
    mark_pos : np.ndarray [shape=(n_marks, 3)]
        Where the deepest floor contact of a marked frame is, metres.
    mark_depth_mm : np.ndarray [shape=(n_marks,)]
    findings : tuple of str [length n_frames]
        What the caption lists for each frame ("" when nothing).
    header : str
        The clip-wide part of the caption ("penalty 0.31 FAIL").
    """

    codes: np.ndarray
    base_rgba: np.ndarray
    mark_frames: np.ndarray
    mark_pos: np.ndarray
    mark_depth_mm: np.ndarray
    findings: tuple[str, ...]
    header: str

    @property
    def n_frames(self) -> int:
        return int(self.codes.shape[0])

    def rgba(self, frame: int) -> np.ndarray:
        """(n_geoms, 4) colours of one frame."""
        table = np.vstack([np.zeros((1, 4)), [PALETTE[k] for k in ("contact", "sliding",
                                                                   "self_penetration")]])
        c = self.codes[frame]
        out = table[c]
        out[c == 0] = self.base_rgba[c == 0]
        return out

    def markers(self, frame: int) -> tuple[Marker, ...]:
        lo, hi = np.searchsorted(self.mark_frames, [frame, frame + 1])
        return tuple(Marker(pos=tuple(self.mark_pos[k]),
                            radius_m=float(0.06 + min(self.mark_depth_mm[k], 100.0) / 1000.0),
                            rgba=PALETTE["ground_mark"]) for k in range(lo, hi))

    def frames_with(self, code: str) -> np.ndarray:
        """(n_frames,) bool: frames where some geom shows ``code`` ("sliding", ...)."""
        return np.any(self.codes == _CODES[code], axis=1)


def plain_track(geometry, n_frames: int) -> OverlayTrack:
    """No overlays: every geom in the model's colour, no marks, no findings."""
    g = len(geometry.geoms)
    return OverlayTrack(codes=readonly(np.zeros((n_frames, g)), np.int8),
                        base_rgba=readonly([m.rgba for m in geometry.geoms]),
                        mark_frames=readonly(np.zeros(0), int), mark_pos=readonly(np.zeros((0, 3))),
                        mark_depth_mm=readonly(np.zeros(0)), findings=("",) * n_frames, header="")


def _series(report, name: str, n: int, dtype) -> np.ndarray:
    s = report.series.get(name)
    if s is None:
        raise ParameterError(f"the quality report has no series {name!r}; write it again with "
                             "`hhtsim check` (this hhtsim's format)")
    s = np.asarray(s)
    if s.shape != (n,):
        raise ParameterError(f"the quality report's series {name!r} has shape {s.shape}, "
                             f"the motion {n} frames: the report is of another motion")
    if dtype is bool:
        return np.nan_to_num(s.astype(float)) > 0.5
    return np.nan_to_num(s.astype(float))


def _event_geoms(humanoid, geometry, event) -> np.ndarray:
    """Positions in ``geometry.geoms`` of an event's geoms (its ``geoms`` list, else every geom
    of its two bodies, named by BVH joint or MuJoCo body)."""
    import mujoco

    names = event.get("geoms")
    if names:
        return geometry.index_of(names)
    model = humanoid.model()
    joints = humanoid.skeleton.joint_names
    ids = set()
    for name in event["bodies"]:
        body = humanoid.joint_bodies[joints.index(name)] if name in joints else str(name)
        b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
        if b >= 0:
            ids.update(np.flatnonzero(model.geom_bodyid == b).tolist())
    return np.flatnonzero(np.isin(geometry.geom_ids, sorted(ids)))


def _short(name: str) -> str:
    return str(name).split(":")[0]


def overlay_track(report, humanoid, geometry, replay, *,
                  ground_mark_mm: float = GROUND_MARK_MM) -> OverlayTrack:
    """The overlays of a quality report on its replayed motion.

    Parameters
    ----------
    report : QualityReport
        Of this motion (the caller checks ``report.matches(motion)``).
    humanoid : Humanoid
        The model the motion was replayed on (its foot geoms name the feet).
    geometry : SceneGeometry
        The rendered geoms of ``humanoid.model()``.
    replay : Replay
        The replay (its floor contacts place the ground-penetration marks).
    ground_mark_mm : float
        Floor penetration deeper than this is marked.

    Returns
    -------
    OverlayTrack
    """
    n = replay.n_frames
    codes = np.zeros((n, len(geometry.geoms)), np.int8)
    findings = [[] for _ in range(n)]
    for side in ("left", "right"):
        feet = geometry.index_of(humanoid.foot_geoms.get(side, ()))
        contact = _series(report, f"contact_{side}", n, bool)
        sliding = _series(report, f"sliding_{side}", n, bool)
        skate = report.series.get(f"skate_{side}_mm")
        skate = None if skate is None else np.nan_to_num(np.asarray(skate, float))
        codes[np.ix_(contact, feet)] = _CODES["contact"]
        codes[np.ix_(sliding, feet)] = _CODES["sliding"]
        for t in np.flatnonzero(sliding):
            mm = f" {skate[t]:.0f} mm" if skate is not None and skate.shape == (n,) else ""
            findings[t].append(f"{side[0].upper()} foot sliding{mm}")
    for ev in getattr(report, "self_penetration_events", ()) or ():
        first, last = (int(v) for v in ev["frames"])
        first, last = max(first, 0), min(last, n - 1)
        if last < first:
            continue
        geoms = _event_geoms(humanoid, geometry, ev)
        sel = codes[first:last + 1][:, geoms]
        sel[sel != _CODES["sliding"]] = _CODES["self_penetration"]
        codes[first:last + 1, geoms] = sel
        pair = "/".join(_short(b) for b in ev["bodies"])
        depth = ev.get("max_depth_mm")
        txt = f"{pair} intersect" + (f" {float(depth):.0f} mm" if depth is not None else "")
        for t in range(first, last + 1):
            findings[t].append(txt)
    ground = _series(report, "ground_penetration_mm", n, float)
    marked = np.flatnonzero(ground > ground_mark_mm)
    mark_frames, mark_pos, mark_depth = _ground_marks(replay, geometry, marked)
    for t in marked:
        findings[t].append(f"{ground[t]:.0f} mm into the floor")
    verdict = str(getattr(report, "verdict", "") or "").upper()
    penalty = getattr(report, "penalty", None)
    header = " ".join(x for x in (
        f"penalty {float(penalty):.3g}" if penalty is not None and np.isfinite(penalty) else "",
        verdict) if x)
    return OverlayTrack(codes=readonly(codes, np.int8),
                        base_rgba=readonly([m.rgba for m in geometry.geoms]),
                        mark_frames=readonly(mark_frames, int), mark_pos=readonly(mark_pos),
                        mark_depth_mm=readonly(mark_depth),
                        findings=tuple(", ".join(f) for f in findings), header=header)


def _ground_marks(replay, geometry, frames: np.ndarray):
    """Where to mark each frame in ``frames``: its deepest floor contact, else (no contact with
    the floor recorded) under its lowest rendered geom. Returns frames, positions (on the
    floor) and depths in mm (0 where only the lowest geom is known)."""
    if frames.size == 0:
        return np.zeros(0, int), np.zeros((0, 3)), np.zeros(0)
    pos = replay.geom_xpos[frames][:, geometry.geom_ids]  # (F, G, 3)
    lowest = pos[np.arange(len(frames)), np.argmin(pos[..., 2], axis=1)].copy()
    depth = np.zeros(len(frames))
    c = replay.contacts
    if geometry.floor_geom is not None and len(c):
        floor = geometry.floor_geom
        sel = ((c.geom1 == floor) | (c.geom2 == floor)) & (c.dist_m < 0) & np.isin(c.frame, frames)
        idx = np.flatnonzero(sel)
        if idx.size:
            # per frame, the deepest contact: sort by (frame, dist) and keep each frame's first
            order = idx[np.lexsort((c.dist_m[idx], c.frame[idx]))]
            first = np.concatenate([[True], np.diff(c.frame[order]) != 0])
            keep = order[first]
            k = np.searchsorted(frames, c.frame[keep])
            lowest[k] = c.pos[keep]
            depth[k] = -c.dist_m[keep] * 1000.0
    lowest[:, 2] = geometry.floor_height_m
    return frames.astype(int), lowest, depth
