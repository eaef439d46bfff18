"""Footskate cleanup in three steps: the root's drift first, then each plant's foot held in
position and orientation, released by inertialization.

1. **Drift** (:func:`drift_correction`): during a plant the point a foot stands on should not
   slide. A smooth horizontal offset of the root, ``c`` (T, 2), is fitted by least squares so
   that over every pair of consecutive plant frames it undoes the slip of the planted feet
   (``c[t] - c[t-1] = -slip[t]``), does not move while no foot is held, with a penalty on its
   second difference (a time constant :data:`DRIFT_SMOOTH_S`) and ``c[0] = 0`` (the clip
   starts where it starts). A body that drifts while its feet stand is walked back along its
   whole path, so it does not end metres from where the dance put it, and the legs' IK is left
   only the small local slips.
2. **Hold** (:func:`plant_offsets`): during each plant the point the foot stands on does not
   slide and its lowest sphere is on the floor (with sources: at the motion's own sole height,
   lifted only out of a floor deeper than theirs); the foot (the ankle and every joint below
   it, rigidly) holds its orientation while the input's stays within :data:`PIVOT_SPAN_DEG`
   of it (locked); a roll onto heel or toes or a pivot further than that is the dance's and is
   followed, that far behind.
3. **Release** (:func:`hhtsim.motion.ik.spring_blend`): outside the plants the offsets (ankle
   position, foot rotation vector) decay with a critically damped spring of half-life
   :data:`RELEASE_HALFLIFE_S`, from the offset and rate of change at the plant's edge (as in
   motion-matching foot locking, Holden's inertialization), so the foot leaves a plant with the
   velocity it had in it instead of jumping to the input's.

The ankle goes to its target by the soft two-bone IK of :func:`hhtsim.motion.ik.leg_ik`: only
rotations and the root's translation change, so every bone keeps its length.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import ParameterError
from ..motion.ik import spring_blend

__all__ = ["DRIFT_SMOOTH_S", "PIVOT_SPAN_DEG", "RELEASE_HALFLIFE_S", "ROBUST_ITERATIONS", "ROBUST_SCALE_FLOOR_M", "drift_correction", "flat_feet", "plant_offsets", "runs"]

#: Time constant (s) of the drift correction's smoothness penalty: its second difference weighs
#: (DRIFT_SMOOTH_S x fps)^2 against the plants' slips, so the correction's velocity changes over
#: about this long, not frame by frame.
DRIFT_SMOOTH_S = 0.1

#: Half-life (s) of the critically damped spring that releases a locked foot (and brings it in):
#: the offset's exponential halves every RELEASE_HALFLIFE_S; after 4 half-lives 3 % is left. The
#: repair's smoothness guard lengthens it (x2, x4) where the shorter one makes the motion rougher.
RELEASE_HALFLIFE_S = 0.05

#: The play (degrees) of a planted foot's held orientation: while the input's stays within it
#: of the held one the foot is locked; a turn further (rolling onto heel or toes, a pivot) is the
#: dance's own and drags the held orientation along, this far behind.
PIVOT_SPAN_DEG = 2.0


#: The robust drift fit (:func:`drift_correction` with ``robust``): reweighting passes, and the
#: least residual scale (m per frame), about a capture's own jitter of a standing foot.
ROBUST_ITERATIONS = 8
ROBUST_SCALE_FLOOR_M = 0.0005


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) frame ranges where ``mask`` (T,) holds."""
    edges = np.flatnonzero(np.diff(np.r_[0, np.asarray(mask, dtype=int), 0]))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def drift_correction(slips: dict, plants: dict, fps: float, smooth_s: float = DRIFT_SMOOTH_S,
                     touching: bool = False, max_slip_m: float | None = None,
                     robust: bool = False) -> np.ndarray:
    """The smooth root offset that holds the plants still (step 1 of the module docstring).

    Parameters
    ----------
    slips : dict side -> np.ndarray [shape=(T, 2)]
        Horizontal slip (world metres) from t - 1 to t of the point the foot stands on (row 0
        ignored; :meth:`hhtsim.physics.contacts.FootSpheres.horizontal_slips`).
    plants : dict side -> np.ndarray [shape=(T,), dtype=bool]
        Frames in which each foot is planted.
    fps : float
    smooth_s : float
        Time constant of the smoothness penalty, seconds (>= 0).
    touching : bool
        Also hold the steps from t - 1 to t in which the foot is planted at only one of the two
        frames (touching down or lifting off): right where ``slips`` are the excess over the
        dance's own sliding (a repair with sources), which a drift adds at every step.
    max_slip_m : float, optional
        Steps whose slip is longer than this (m per frame) are the foot's own (a stamp, a
        swivel), not the body's drift: they hold nothing, and the smoothness carries the
        correction's speed through them.
    robust : bool
        Fit by iteratively reweighted least squares with Tukey's biweight (scale from the
        residuals' median absolute deviation, at least :data:`ROBUST_SCALE_FLOOR_M`): a slip that
        the smooth correction does not explain (a foot's own stamp, swivel or shuffle) loses its
        weight, so only what all plants share, a drift of the whole body, is walked back. For a
        repair without sources, where nothing else tells the dance's slides from a drift.

    Returns
    -------
    np.ndarray [shape=(T, 2)]
        World horizontal offset (metres) to add to the root; 0 at frame 0, and 0 everywhere
        without two consecutive plant frames.
    """
    from scipy.sparse import diags, vstack
    from scipy.sparse.linalg import spsolve

    if not (smooth_s >= 0 and np.isfinite(smooth_s)) or not (fps > 0 and np.isfinite(fps)):
        raise ParameterError(f"drift_correction: smooth_s={smooth_s!r}, fps={fps!r}: need smooth_s >= 0, fps > 0")
    T = len(next(iter(plants.values()))) if plants else 0
    rows, rhs = [], []
    D1 = diags([-np.ones(T - 1), np.ones(T - 1)], [0, 1], shape=(T - 1, T), format="csr")  # row t-1: c[t]-c[t-1]
    held = np.zeros(max(T - 1, 0), dtype=bool)
    for side, mask in plants.items():
        m = np.asarray(mask, dtype=bool)
        both = np.flatnonzero((m[1:] | m[:-1]) if touching else (m[1:] & m[:-1]))  # pairs (t-1, t)
        held[both] = True
        slip = np.asarray(slips[side], dtype=float)
        if max_slip_m is not None:
            both = both[np.linalg.norm(slip[both + 1], axis=1) <= max_slip_m]
        if both.size:
            rows.append(D1[both])
            rhs.append(-slip[both + 1])
    if T < 3 or not rows:
        return np.zeros((max(T, 0), 2))
    # with no foot held the correction does not move (a drift slides feet on the floor; the
    # smoothness alone would carry its speed on through a jump)
    free = np.flatnonzero(~held)
    if free.size:
        rows.append(D1[free])
        rhs.append(np.zeros((free.size, 2)))
    lam = (smooth_s * fps) ** 2
    D2 = diags([np.ones(T - 2), -2 * np.ones(T - 2), np.ones(T - 2)], [0, 1, 2], shape=(T - 2, T), format="csr")
    A = vstack(rows).tocsr()
    b = np.vstack(rhs)
    n_slip = len(b) - (free.size if free.size else 0)  # the slip rows come first
    anchor = np.zeros(T)
    anchor[0] = 1e6  # c[0] = 0
    prior = lam * (D2.T @ D2) + diags(anchor + 1e-12)  # the ridge: a frame every weight left
    w = np.ones(len(b))
    for _ in range(ROBUST_ITERATIONS if robust else 1):
        W = diags(w)
        c = np.asarray(spsolve((A.T @ W @ A + prior).tocsc(), A.T @ (w[:, None] * b))).reshape(T, 2)
        if not robust or not n_slip:
            break
        r = np.linalg.norm(A[:n_slip] @ c - b[:n_slip], axis=1)
        scale = max(1.4826 * float(np.median(r)), ROBUST_SCALE_FLOOR_M)
        u = r / (4.685 * scale)  # Tukey's biweight, 95 % efficient at the normal
        w[:n_slip] = np.where(u < 1.0, (1.0 - u**2) ** 2, 0.0)
    return c


def flat_feet(local: np.ndarray, bottoms_m: np.ndarray, plants: np.ndarray, tolerance_m: float) -> np.ndarray:
    """(T,) frames of ``plants`` in which the foot stands flat: heel and ball on the floor.

    Of the foot's spheres, ordered along the foot (the direction from the ankle to the spheres'
    mean, in the ankle's frame), the rearmost is the heel and the foremost the toes' tip (the
    ball, between them, stays down in a toe-off); the foot is flat where their bottoms are level,
    within ``tolerance_m`` of the height difference they have over most of the plants (its
    median: the rig's own foot need not be level when the sole is). A heel strike, a toe-off,
    a stand on the toes is not flat: there the foot rolls about the point it stands on.

    Parameters
    ----------
    local : np.ndarray [shape=(T, K, 3)]
        The sphere centres in the ankle's frame, m.
    bottoms_m : np.ndarray [shape=(T, K)]
        World height of each sphere's bottom, m.
    plants : np.ndarray [shape=(T,), dtype=bool]
    tolerance_m : float
        Of the heel-ball height difference, m (> 0); 1 cm is about 3 degrees of pitch on a 20 cm foot.
    """
    plants = np.asarray(plants, dtype=bool)
    if not (tolerance_m > 0 and np.isfinite(tolerance_m)):
        raise ParameterError(f"tolerance_m={tolerance_m!r} must be > 0 (metres)")
    K = local.shape[1]
    if K < 2 or not plants.any():
        return plants.copy()
    fwd = local.reshape(-1, 3).mean(axis=0)
    along = np.median(local @ (fwd / max(float(np.linalg.norm(fwd)), 1e-12)), axis=0)  # (K,)
    level = bottoms_m[:, int(np.argmin(along))] - bottoms_m[:, int(np.argmax(along))]
    return plants & (np.abs(level - np.median(level[plants])) <= tolerance_m)


def plant_offsets(R_foot: np.ndarray, p_ankle: np.ndarray, local: np.ndarray, radii: np.ndarray,
                  plants: np.ndarray, floor_z: float, fps: float, halflife_frames: float,
                  pivot_deg: float = PIVOT_SPAN_DEG, own_slip: np.ndarray | None = None,
                  sphere_R: np.ndarray | None = None, every_frame: bool = False,
                  flat: np.ndarray | None = None):
    """Ankle shifts and foot turns that hold one foot in its plants (steps 2 and 3).

    Orientation, with ``flat`` (:func:`flat_feet`): over each run of frames in which the planted
    foot stands flat the foot holds one world orientation exactly (the input's mean over the
    run: its jitter and a flat foot's swivel, which only sliding makes, are taken out); the
    offset is brought in and released around the run by :func:`hhtsim.motion.ik.spring_blend`,
    so in a heel strike or a toe-off the foot rolls as the input's does. Without ``flat``: from
    a plant's first frame the foot holds its world orientation as long as
    the input's stays within ``pivot_deg`` of it (a foot flat on the floor, its capture
    jitter and small wobbles: locked); a turn further than that (a roll onto heel or toes, a
    pivot) drags the held orientation along, so it lags the input's by ``pivot_deg`` at most;
    the offset is released after the plant by :func:`hhtsim.motion.ik.spring_blend`. Position: over
    each whole plant the point the foot stands on (its lowest sphere's centre) stays where it was
    in the frame before, the hold centred on the plant's mean so the foot stays where it mostly
    was, and the lowest sphere's bottom is at ``floor_z``; released by the same spring.

    Parameters
    ----------
    R_foot : np.ndarray [shape=(T, 3, 3)]
        World orientation of the ankle joint (world axes, Z up).
    p_ankle : np.ndarray [shape=(T, 3)]
        World position of the ankle, metres.
    local : np.ndarray [shape=(T, K, 3)]
        The foot's sphere centres in the ankle's frame (``R_foot^T (centre - p_ankle)``), m.
    radii : np.ndarray [shape=(K,)]
        The spheres' radii, m.
    plants : np.ndarray [shape=(T,), dtype=bool]
    floor_z : float or np.ndarray [shape=(T,)]
        World height (m) the lowest sphere's bottom is put at: the floor, or per frame (the
        height the dance's own foot stands at).
    fps : float
    halflife_frames : float
        Of the release (:func:`hhtsim.motion.ik.spring_blend`), frames.
    pivot_deg : float
        The play of the held orientation, degrees (>= 0).
    own_slip : np.ndarray [shape=(T, 2)], optional
        Horizontal slip (m, from t - 1 to t) the point stood on keeps: the dance's own sliding
        (a repair with sources keeps theirs); default 0, a full hold.
    sphere_R : np.ndarray [shape=(T, K, 3, 3)], optional
        World orientation of the geom each sphere belongs to (a toe's turns with the toe;
        :attr:`hhtsim.physics.contacts.FootSpheres.rotations`); default the ankle's.
    every_frame : bool
        Put the lowest sphere at ``floor_z`` in every frame, the releases too (``floor_z`` the
        motion's own sole heights: a released turn then never lifts or lowers a sole, which
        would move where the gate sees the foot touch down); default only in the plants.
    flat : np.ndarray [shape=(T,), dtype=bool], optional
        Frames in which the foot stands flat (:func:`flat_feet`): the orientation lock above.

    Returns
    -------
    shift : np.ndarray [shape=(T, 3)]
        Where the ankle moves, world metres.
    turn : np.ndarray [shape=(T, 3)]
        World rotation vector (radians) premultiplied on the foot's orientation.
    locked : np.ndarray [shape=(T,), dtype=bool]
        Frames t of a plant whose foot orientation is the one of frame t - 1 (the foot held in
        position and orientation from t - 1 to t).
    """
    if not (pivot_deg >= 0 and np.isfinite(pivot_deg)):
        raise ParameterError(f"pivot_deg={pivot_deg!r} must be >= 0 (degrees)")
    T = len(plants)
    plants = np.asarray(plants, dtype=bool)
    R_in = Rotation.from_matrix(R_foot)
    span = np.deg2rad(pivot_deg)
    floor = np.broadcast_to(np.asarray(floor_z, dtype=float), (T,))
    turn = np.zeros((T, 3))
    locked = np.zeros(T, dtype=bool)
    if flat is not None:
        standing = plants & np.asarray(flat, dtype=bool)
        for a, b in runs(standing):
            if b - a < 2:
                continue
            held = R_in[a:b].mean()
            turn[a:b] = (held * R_in[a:b].inv()).as_rotvec()
            locked[a + 1:b] = True
        turned = np.zeros(T, dtype=bool)
        for a, b in runs(standing):
            turned[a:b] = b - a >= 2
    else:
        turned = plants
        for a, b in runs(plants):
            if b - a < 2:
                continue
            # the held orientation: still while the input stays within the span of it, dragged
            # along (at the input's own rate) by a turn that goes further (backlash)
            held = R_in[a]
            for t in range(a + 1, b):
                dev = (R_in[t] * held.inv()).as_rotvec()
                angle = float(np.linalg.norm(dev))
                if angle > span:
                    held = Rotation.from_rotvec(dev * (1.0 - span / angle)) * held
                else:
                    locked[t] = True
                turn[t] = (held * R_in[t].inv()).as_rotvec()
    if turned.any():
        turn = spring_blend(turn, turned, halflife_frames)
    dR = Rotation.from_rotvec(turn).as_matrix()
    world = np.einsum("tab,tkb->tka", dR @ R_foot, local)
    # the turned geoms: the bottom point of sphere k at t - 1 is at world[t-1, k] - r_k z and
    # moves with its geom to world[t, k] + G_t G_{t-1}^T (-r_k z) (the gate's slip)
    G = np.einsum("tab,tkbc->tkac", dR, sphere_R if sphere_R is not None else
                  np.broadcast_to(R_foot[:, None], local.shape + (3,)))
    shift = np.zeros((T, 3))
    held = np.zeros(T, dtype=bool)
    for a, b in runs(plants):
        if b - a < 2:
            continue
        held[a:b] = True
        target = np.empty((b - a, 3))
        target[0] = p_ankle[a]
        for i in range(1, b - a):
            t = a + i
            k = int(np.argmin(world[t - 1, :, 2] - radii))  # the sphere stood on at t - 1
            bottom = np.array([0.0, 0.0, -radii[k]])
            rolled = G[t, k] @ (G[t - 1, k].T @ bottom)
            target[i, :2] = target[i - 1, :2] + (world[t - 1, k, :2] + bottom[:2]) - (world[t, k, :2] + rolled[:2])
            if own_slip is not None:
                target[i, :2] += own_slip[a + i]
        target[:, :2] += (p_ankle[a:b, :2] - target[:, :2]).mean(axis=0)
        target[:, 2] = floor[a:b] - (world[a:b, :, 2] - radii).min(axis=1)
        shift[a:b] = target - p_ankle[a:b]
    if held.any():
        shift = spring_blend(shift, held, halflife_frames)
    if every_frame:
        shift[:, 2] = floor - (world[..., 2] - radii).min(axis=1) - p_ankle[:, 2]
    return shift, turn, locked
