"""Foot contacts and body-part contacts from a replay.

Feet: each foot geom contributes its end spheres (a capsule's two ends, a sphere's centre); a
foot's *sole height* is the lowest of them minus its radius (when it is down:
:mod:`hhtsim.physics.footwork`). Body parts: MuJoCo's contacts between two non-floor geoms
with negative distance, per frame and body pair (:func:`self_penetration_table`) and grouped
into events per body pair (:mod:`hhtsim.physics.selfpen`).
"""

from __future__ import annotations

import numpy as np

from .humanoid import Humanoid
from .selfpen import PenetrationTable, penetration_events

__all__ = [
    "FootSpheres",
    "foot_spheres",
    "geom_spheres",
    "lowest_points",
    "self_penetration",
    "self_penetration_table",
]


def geom_spheres(humanoid: Humanoid, geom_xpos: np.ndarray, geom_xmat: np.ndarray, geom_ids,
                 *, with_geoms: bool = False):
    """End spheres of the given geoms.

    Parameters
    ----------
    geom_xpos : np.ndarray [shape=(T, ngeom, 3)]
    geom_xmat : np.ndarray [shape=(T, ngeom, 3, 3)]
    geom_ids : sequence of int (capsules and spheres)
    with_geoms : bool
        Also return which geom each sphere belongs to.

    Returns
    -------
    centres : np.ndarray [shape=(T, K, 3)]
    radii : np.ndarray [shape=(K,)]
    geoms : np.ndarray [shape=(K,), dtype=int]  (only ``with_geoms``)
    """
    import mujoco

    m = humanoid.model()
    cs, rs, gs = [], [], []
    for g in geom_ids:
        r, half = m.geom_size[g, 0], m.geom_size[g, 1]
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE:
            axis = geom_xmat[:, g, :, 2] * half
            cs += [geom_xpos[:, g] - axis, geom_xpos[:, g] + axis]
            rs += [r, r]
            gs += [g, g]
        else:
            cs.append(geom_xpos[:, g])
            rs.append(r)
            gs.append(g)
    T = geom_xpos.shape[0]
    centres = np.stack(cs, axis=1) if cs else np.zeros((T, 0, 3))
    out = (centres, np.array(rs))
    return out + (np.array(gs, dtype=int),) if with_geoms else out


class FootSpheres:
    """The end spheres of one foot over a replay: centres (T, K, 3), radii (K,) and the
    orientation of the geom each belongs to (T, K, 3, 3), for the slip of the material point
    a sphere touches the floor with."""

    def __init__(self, centres, radii, rotations):
        self.centres, self.radii, self.rotations = centres, radii, rotations

    def slip(self, k: np.ndarray) -> np.ndarray:
        """(T - 1, 3) displacement from t to t + 1 of the body point at the bottom of sphere
        k[t] at time t (a sphere that rolls without slipping gives 0)."""
        T = len(self.centres)
        idx = np.arange(T - 1)
        c0, c1 = self.centres[idx, k], self.centres[idx + 1, k]
        R0, R1 = self.rotations[idx, k], self.rotations[idx + 1, k]
        bottom = np.zeros((T - 1, 3))
        bottom[:, 2] = -self.radii[k]
        moved = np.einsum("tab,tcb,tc->ta", R1, R0, bottom)  # R1 R0^T bottom
        return c1 + moved - (c0 + bottom)

    def horizontal_slips(self, lowest: np.ndarray) -> np.ndarray:
        """(T, 2) row t: the horizontal :meth:`slip` from t - 1 to t of the point the foot
        stood on at t - 1 (``lowest[t - 1]``, the index of the lowest sphere); row 0 is 0."""
        T = len(lowest)
        out = np.zeros((T, 2))
        if T > 1:
            out[1:] = self.slip(lowest[:-1])[:, :2]
        return out


def foot_spheres(humanoid: Humanoid, geom_xpos, geom_xmat) -> dict:
    """side -> :class:`FootSpheres` of that foot's geoms."""
    out = {}
    for side, names in humanoid.foot_geoms.items():
        c, r, g = geom_spheres(humanoid, geom_xpos, geom_xmat, humanoid.geom_ids(names), with_geoms=True)
        out[side] = FootSpheres(c, r, geom_xmat[:, g])
    return out


def lowest_points(humanoid: Humanoid, geom_xpos, geom_xmat) -> np.ndarray:
    """(T,) height of the lowest point of the body (every geom but the floor), metres."""
    import mujoco

    m = humanoid.model()
    ids = [g for g in range(m.ngeom) if m.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE]
    c, r = geom_spheres(humanoid, geom_xpos, geom_xmat, ids)
    if c.shape[1] == 0:
        return np.full(geom_xpos.shape[0], np.inf)
    return (c[..., 2] - r).min(axis=1)


def self_penetration_table(humanoid: Humanoid, contacts, n_frames: int, fps: float) -> PenetrationTable:
    """Deepest contact of every body pair in every frame.

    Parameters
    ----------
    humanoid : Humanoid
    contacts : Contacts
        Of a replay on ``humanoid`` (``replay.contacts``).
    n_frames : int
        Frames of the replay (T).
    fps : float

    Returns
    -------
    PenetrationTable
        Pairs (BVH joint names) that penetrate in some frame; depth (T, P) in metres and
        depth / min(r1, r2) of the deepest contact of the pair that frame (r of a capsule or
        sphere: its radius).
    """
    import mujoco

    m = humanoid.model()
    floor = [g for g in range(m.ngeom) if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE]
    g1, g2 = contacts.geom1, contacts.geom2
    mask = ~(np.isin(g1, floor) | np.isin(g2, floor)) & (contacts.dist_m < 0)
    names = humanoid.skeleton.joint_names
    if not mask.any():
        return PenetrationTable((), np.zeros((n_frames, 0)), np.zeros((n_frames, 0)), fps)
    fr, d = contacts.frame[mask], -contacts.dist_m[mask]
    ga, gb = g1[mask], g2[mask]
    ratio = d / np.minimum(m.geom_size[ga, 0], m.geom_size[gb, 0])
    body_joint = np.full(m.nbody, -1)
    body_joint[humanoid.body_ids()] = np.arange(len(names))
    ja, jb = body_joint[m.geom_bodyid[ga]], body_joint[m.geom_bodyid[gb]]
    lo, hi = np.minimum(ja, jb), np.maximum(ja, jb)
    keys, col = np.unique(np.stack([lo, hi], axis=1), axis=0, return_inverse=True)
    col = col.ravel()
    depth = np.zeros((n_frames, len(keys)))
    rat = np.zeros((n_frames, len(keys)))
    cell = fr * len(keys) + col
    order = np.lexsort((d, cell))  # by cell, then depth: each cell's deepest contact last
    last = order[np.r_[cell[order][1:] != cell[order][:-1], True]]
    depth[fr[last], col[last]] = d[last]
    rat[fr[last], col[last]] = ratio[last]
    return PenetrationTable(tuple((names[a], names[b]) for a, b in keys), depth, rat, fps)


def self_penetration(humanoid: Humanoid, contacts, n_frames: int, *, tolerance_m: float,
                     fps: float | None = None, table: bool = False):
    """Depth of body-part interpenetration per frame and the events behind it.

    Parameters
    ----------
    humanoid, contacts, n_frames
        As for :func:`self_penetration_table`.
    tolerance_m : float
        Contacts no deeper than this (metres) start no event.
    fps : float, optional
        Frame rate for the events' durations and severities (default 30).
    table : bool
        Also return the :class:`~hhtsim.physics.selfpen.PenetrationTable`.

    Returns
    -------
    depth_m : np.ndarray [shape=(T,)]
        Deepest contact between two body parts each frame (0 without).
    events : list of dict
        :func:`~hhtsim.physics.selfpen.penetration_events` (``bodies``, ``frames``,
        ``duration_s``, ``max_depth_mm``, ``max_depth_ratio``, ``severity``) plus ``geoms``
        (names of the geoms in contact during the event), most severe first.
    table : PenetrationTable (only with ``table=True``)
    """
    import mujoco

    tab = self_penetration_table(humanoid, contacts, n_frames, 30.0 if fps is None else fps)
    depth = tab.depth_m.max(axis=1) if tab.pairs else np.zeros(n_frames)
    events = penetration_events(tab, tolerance_m=tolerance_m)
    if events:
        m = humanoid.model()
        names = humanoid.skeleton.joint_names
        body_joint = np.full(m.nbody, -1)
        body_joint[humanoid.body_ids()] = np.arange(len(names))
        g1, g2 = contacts.geom1, contacts.geom2
        deep = -contacts.dist_m > tolerance_m
        ja, jb = body_joint[m.geom_bodyid[g1]], body_joint[m.geom_bodyid[g2]]
        for e in events:
            a, b = (names.index(x) for x in e["bodies"])
            sel = deep & (contacts.frame >= e["frames"][0]) & (contacts.frame <= e["frames"][1]) & (
                ((ja == a) & (jb == b)) | ((ja == b) & (jb == a)))
            e["geoms"] = sorted({mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, int(g))
                                 for g in np.r_[g1[sel], g2[sel]]})
    return (depth, events, tab) if table else (depth, events)
