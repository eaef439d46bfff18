"""Footskate cleanup in three steps: the root's drift first, then each plant's foot locked in
position and orientation, released by inertialization.

1. **Drift** (:func:`drift_correction`): during a plant the point a foot stands on should not
   slide. A smooth horizontal offset of the root, ``c`` (T, 2), is fitted by least squares so
   that over every pair of consecutive plant frames it undoes the slip of the planted feet
   (``c[t] - c[t-1] = -slip[t]``), with a penalty on its second difference (a time constant
   :data:`DRIFT_SMOOTH_S`) and ``c[0] = 0`` (the clip starts where it starts). A body that
   drifts while its feet stand is walked back along its whole path, so it does not end metres
   from where the dance put it, and the legs' IK is left only the small local slips.
2. **Lock** (:func:`plant_offsets`): during each plant the point the foot stands on does not
   slide and its lowest sphere is on the floor (or, when the clip's floor level is right, only
   out of it); where the foot is flat (the input turns it
   slower than :data:`PIVOT_TURN_DEG_S`) the foot (the ankle and every joint below it,
   rigidly) also holds one world orientation, the run's mean; a roll onto heel or toes faster
   than that is the dance's and is followed.
3. **Release** (:func:`hhtsim.motion.ik.spring_blend`): outside the plants the offsets (ankle
   position, foot rotation vector) decay with a critically damped spring of half-life
   :data:`RELEASE_HALFLIFE_S`, from the offset and rate of change at the plant's edge (as in
   motion-matching foot locking, Holden's inertialization), so the foot leaves a plant with the
   velocity it had in it (0) instead of jumping to the input's.

The ankle goes to its target by the soft two-bone IK of :func:`hhtsim.motion.ik.leg_ik`: only
rotations and the root's translation change, so every bone keeps its length.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import ParameterError
from ..motion.ik import spring_blend

__all__ = ["DRIFT_SMOOTH_S", "PIVOT_TURN_DEG_S", "RELEASE_HALFLIFE_S", "drift_correction", "plant_offsets", "runs"]

#: Time constant (s) of the drift correction's smoothness penalty: its second difference weighs
#: (DRIFT_SMOOTH_S x fps)^2 against the plants' slips, so the correction's velocity changes over
#: about this long, not frame by frame.
DRIFT_SMOOTH_S = 0.1

#: Half-life (s) of the critically damped spring that releases a locked foot (and brings it in):
#: the offset's exponential halves every RELEASE_HALFLIFE_S; after 4 half-lives 3 % is left. The
#: repair's smoothness guard lengthens it (x2, x4) where the shorter one makes the motion rougher.
RELEASE_HALFLIFE_S = 0.05

#: A planted foot that the input turns slower than this (deg/s) is flat on the floor and locked
#: in orientation; a faster turn (rolling onto heel or toes, a pivot) is the dance's own and is
#: followed. 30 deg/s is 1 degree per frame at 30 fps.
PIVOT_TURN_DEG_S = 30.0


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """[start, end) frame ranges where ``mask`` (T,) holds."""
    edges = np.flatnonzero(np.diff(np.r_[0, np.asarray(mask, dtype=int), 0]))
    return [(int(a), int(b)) for a, b in zip(edges[::2], edges[1::2])]


def drift_correction(slips: dict, plants: dict, fps: float, smooth_s: float = DRIFT_SMOOTH_S,
                     touching: bool = False) -> np.ndarray:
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
    for side, mask in plants.items():
        m = np.asarray(mask, dtype=bool)
        both = np.flatnonzero((m[1:] | m[:-1]) if touching else (m[1:] & m[:-1]))  # pairs (t-1, t)
        if both.size:
            rows.append(D1[both])
            rhs.append(-np.asarray(slips[side], dtype=float)[both + 1])
    if T < 3 or not rows:
        return np.zeros((max(T, 0), 2))
    lam = (smooth_s * fps) ** 2
    D2 = diags([np.ones(T - 2), -2 * np.ones(T - 2), np.ones(T - 2)], [0, 1, 2], shape=(T - 2, T), format="csr")
    A = vstack(rows).tocsr()
    b = np.vstack(rhs)
    anchor = np.zeros(T)
    anchor[0] = 1e6  # c[0] = 0
    M = (A.T @ A + lam * (D2.T @ D2) + diags(anchor)).tocsc()
    c = spsolve(M, A.T @ b)
    return np.asarray(c).reshape(T, 2)


def plant_offsets(R_foot: np.ndarray, p_ankle: np.ndarray, local: np.ndarray, radii: np.ndarray,
                  plants: np.ndarray, floor_z: float, fps: float, halflife_frames: float,
                  pivot_deg_s: float = PIVOT_TURN_DEG_S, own_slip: np.ndarray | None = None,
                  ground: bool = True, sphere_R: np.ndarray | None = None):
    """Ankle shifts and foot turns that hold one foot in its plants (steps 2 and 3).

    Orientation: in each run of plant frames over which the input turns the foot slower than
    ``pivot_deg_s`` from frame to frame (flat on the floor) the foot holds the run's mean world
    orientation; the turn offset is released by :func:`hhtsim.motion.ik.spring_blend` into the
    frames around, where the foot rolls onto its heel or toes as in the input. Position: over
    each whole plant the point the foot stands on (its lowest sphere's centre) stays where it was
    in the frame before, the hold centred on the plant's mean so the foot stays where it mostly
    was, and the lowest sphere is on the floor; released by the same spring.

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
    floor_z : float
        World height of the floor, m.
    fps : float
    halflife_frames : float
        Of the release (:func:`hhtsim.motion.ik.spring_blend`), frames.
    pivot_deg_s : float
        A planted foot turning slower than this (deg/s, >= 0) is flat and locked.
    own_slip : np.ndarray [shape=(T, 2)], optional
        Horizontal slip (m, from t - 1 to t) the point stood on keeps: the dance's own sliding
        (a repair with sources keeps theirs); default 0, a full hold.
    ground : bool
        Put the lowest sphere on the floor (default); else only lift it out of the floor (the
        height a plant stands at is the dance's own, when its floor level is right).
    sphere_R : np.ndarray [shape=(T, K, 3, 3)], optional
        World orientation of the geom each sphere belongs to (a toe's turns with the toe;
        :attr:`hhtsim.physics.contacts.FootSpheres.rotations`); default the ankle's.

    Returns
    -------
    shift : np.ndarray [shape=(T, 3)]
        Where the ankle moves, world metres.
    turn : np.ndarray [shape=(T, 3)]
        World rotation vector (radians) premultiplied on the foot's orientation.
    locked : np.ndarray [shape=(T,), dtype=bool]
        Frames of the foot locked in orientation and position (its flat runs, >= 2 frames).
    """
    if not (pivot_deg_s >= 0 and np.isfinite(pivot_deg_s)):
        raise ParameterError(f"pivot_deg_s={pivot_deg_s!r} must be >= 0 (deg/s)")
    T = len(plants)
    plants = np.asarray(plants, dtype=bool)
    R_in = Rotation.from_matrix(R_foot)
    step = np.zeros(T)
    step[1:] = (R_in[1:] * R_in[:-1].inv()).magnitude()  # turn from t - 1 to t, rad
    flat = plants & np.r_[False, plants[:-1]] & (step <= np.deg2rad(pivot_deg_s) / fps)
    locked = flat | np.r_[flat[1:], False]  # a flat step holds both its frames
    locked &= plants
    turn = np.zeros((T, 3))
    for a, b in runs(locked):
        if b - a >= 2:
            turn[a:b] = (R_in[a:b].mean() * R_in[a:b].inv()).as_rotvec()
        else:
            locked[a:b] = False
    if locked.any():
        turn = spring_blend(turn, locked, halflife_frames)
    # the sphere centres around the ankle with the turned foot, world axes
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
        on_floor = floor_z - (world[a:b, :, 2] - radii).min(axis=1)
        target[:, 2] = on_floor if ground else np.maximum(p_ankle[a:b, 2], on_floor)
        shift[a:b] = target - p_ankle[a:b]
    if held.any():
        shift = spring_blend(shift, held, halflife_frames)
    return shift, turn, locked
