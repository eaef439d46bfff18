"""Kinematic helpers shared by retargeting, blending and physics repair.

An analytic two-bone IK (:func:`two_bone_ik`: hip-knee-ankle or shoulder-elbow-wrist, the middle
joint bending in its own plane, with a soft reach limit, :func:`soft_reach`, so a knee eases
towards straight instead of snapping), writing new world rotations back into Euler channels near the
old angles (:func:`set_world_rotations`, :func:`euler_near`), a smooth fade of per-frame
corrections into neighbouring frames (:func:`smoothstep_blend`), and :func:`leg_ik`, which moves
ankles onto targets frame by frame while the feet keep their world orientation. Only rotation
channels change, so every bone keeps its length.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import ParameterError
from .kinematics import Y_UP_TO_Z_UP, global_transforms, local_rotations
from .motion import Motion
from .rotations import matrix_to_euler

__all__ = ["SOFT_IK_FRACTION", "STRAIGHT_KNEE_DEG", "euler_near", "leg_ik", "set_world_rotations", "smoothstep_blend", "soft_reach",
           "spring_blend", "spring_tail", "two_bone_ik"]


def euler_near(R: np.ndarray, order: str, reference_deg: np.ndarray) -> np.ndarray:
    """Euler angles (degrees, channel order) of rotations ``R`` (..., 3, 3), choosing among
    the equivalent triples (the twin and shifts by 360) the one nearest ``reference_deg``."""
    e = matrix_to_euler(R, order)
    twin = np.stack([e[..., 0] + 180.0, 180.0 - e[..., 1], e[..., 2] + 180.0], axis=-1)
    best = None
    for cand in (e, twin):
        cand = cand - 360.0 * np.round((cand - reference_deg) / 360.0)
        cost = np.sum((cand - reference_deg) ** 2, axis=-1)
        if best is None:
            best, best_cost = cand, cost
        else:
            take = cost < best_cost
            best = np.where(take[..., None], cand, best)
    return best


def smoothstep_blend(values: np.ndarray, active: np.ndarray, width: int) -> np.ndarray:
    """Extend per-frame corrections past the frames where they are defined.

    Parameters
    ----------
    values : np.ndarray [shape=(T, ...)]
        Corrections; only rows where ``active`` holds are used.
    active : np.ndarray [shape=(T,), dtype=bool]
    width : int
        Frames over which a correction fades to zero on each side, with 2t^3 - 3t^2 + 1.

    Returns
    -------
    np.ndarray [shape=(T, ...)]
        ``values`` where active; elsewhere the corrections of the nearest active frames on
        either side, each weighted by its fade; where the two fades overlap so that their
        weights exceed 1 together, the weights are scaled to sum to 1 (an interpolation).
    """
    T = len(active)
    out = np.where(active.reshape((T,) + (1,) * (values.ndim - 1)), values, 0.0)
    if not active.any() or width < 1:
        return out
    idx = np.arange(T)
    act = np.flatnonzero(active)
    prev = np.searchsorted(act, idx, side="right") - 1   # last active frame <= t
    nxt = np.searchsorted(act, idx, side="left")          # first active frame >= t

    def fade(dist):
        x = np.clip(dist / (width + 1), 0.0, 1.0)
        return 2 * x**3 - 3 * x**2 + 1

    gap = ~active
    weights, sources = [], []
    for ref in (prev, nxt):
        ok = gap & (ref >= 0) & (ref < len(act))
        src = act[np.clip(ref, 0, len(act) - 1)]
        weights.append(np.where(ok, fade(np.abs(idx - src)), 0.0))
        sources.append(src)
    # between two corrections closer than 2 widths: interpolate, never add up past either
    total = weights[0] + weights[1]
    norm = np.where(total > 1.0, 1.0 / np.maximum(total, 1e-30), 1.0)
    shape = (T,) + (1,) * (values.ndim - 1)
    for w, src in zip(weights, sources):
        out[gap] += ((w * norm).reshape(shape) * values[src])[gap]
    return out


def spring_tail(x0: np.ndarray, v0: np.ndarray, n: int, halflife_frames: float) -> np.ndarray:
    """A critically damped spring's decay of an offset towards 0 (inertialization).

    ``x(k) = exp(-y k) (x0 + (v0 + y x0) k)`` with ``y = 2 ln 2 / halflife_frames``: the offset
    and its rate of change continue from ``x0`` and ``v0`` (per frame) and die out; the
    exponential halves every ``halflife_frames`` frames (Holden's damper/spring convention).

    Parameters
    ----------
    x0, v0 : np.ndarray [shape=(...)]
        Offset at the last frame before the tail and its change over that frame.
    n : int
        Frames of tail.
    halflife_frames : float
        > 0.

    Returns
    -------
    np.ndarray [shape=(n, ...)]
        The offset at 1 .. n frames after the start.
    """
    if not (halflife_frames > 0 and np.isfinite(halflife_frames)):
        raise ParameterError(f"halflife_frames={halflife_frames!r} must be a positive number of frames")
    y = 2.0 * np.log(2.0) / halflife_frames
    k = np.arange(1, n + 1, dtype=float).reshape((n,) + (1,) * np.ndim(x0))
    x0, v0 = np.asarray(x0, dtype=float), np.asarray(v0, dtype=float)
    return np.exp(-y * k) * (x0 + (v0 + y * x0) * k)


def spring_blend(values: np.ndarray, active: np.ndarray, halflife_frames: float) -> np.ndarray:
    """Extend per-frame offsets past their runs by inertialization (:func:`spring_tail`).

    After each run of ``active`` frames the offset decays from its last value and rate of
    change, before each run it grows into its first value and rate (the same tail, backwards in
    time), so the corrected curve keeps its position and velocity at both edges (an offset that
    holds a moving foot still releases it with the foot's own velocity, not a jump of it).
    Between two runs the tail leaving the first and the one entering the second are
    cross-faded with 3t^2 - 2t^3 over the gap, so each run's own offset is met exactly.

    Parameters
    ----------
    values : np.ndarray [shape=(T, ...)]
        Offsets; only rows where ``active`` holds are used.
    active : np.ndarray [shape=(T,), dtype=bool]
    halflife_frames : float
        Half-life of the tails' exponential, frames (> 0).

    Returns
    -------
    np.ndarray [shape=(T, ...)]
        ``values`` where active, the tails elsewhere (0 with no active frame).
    """
    active = np.asarray(active, dtype=bool)
    T = len(active)
    out = np.where(active.reshape((T,) + (1,) * (values.ndim - 1)), values, 0.0)
    edges = np.flatnonzero(np.diff(np.r_[0, active.astype(int), 0]))
    runs = list(zip(edges[::2], edges[1::2]))
    for i, (a, b) in enumerate(runs):
        # leaving the run: frames b .. next run's start - 1
        end = runs[i + 1][0] if i + 1 < len(runs) else T
        if end > b:
            v = values[b - 1] - values[b - 2] if b - a >= 2 else np.zeros_like(values[b - 1])
            tail = spring_tail(values[b - 1], v, end - b, halflife_frames)
            if i + 1 < len(runs):
                x = np.arange(1, end - b + 1) / (end - b + 1)
                tail = tail * (1.0 - (3 * x**2 - 2 * x**3)).reshape((-1,) + (1,) * (values.ndim - 1))
            out[b:end] += tail
        # entering the run: frames previous run's end .. a - 1, backwards from a
        start = runs[i - 1][1] if i > 0 else 0
        if a > start:
            v = values[a] - values[a + 1] if b - a >= 2 else np.zeros_like(values[a])
            tail = spring_tail(values[a], v, a - start, halflife_frames)
            if i > 0:
                x = np.arange(1, a - start + 1) / (a - start + 1)
                tail = tail * (1.0 - (3 * x**2 - 2 * x**3)).reshape((-1,) + (1,) * (values.ndim - 1))
            out[start:a] += tail[::-1]
    return out


def _rotation_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N, 3, 3) minimal rotations taking directions a to b (N, 3)."""
    a = a / np.linalg.norm(a, axis=1, keepdims=True)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    axis = np.cross(a, b)
    s = np.linalg.norm(axis, axis=1)
    c = np.sum(a * b, axis=1)
    angle = np.arctan2(s, c)
    safe = np.where(s[:, None] > 1e-12, axis / np.maximum(s, 1e-12)[:, None], 0.0)
    return Rotation.from_rotvec(safe * angle[:, None]).as_matrix()


#: Default softness of :func:`two_bone_ik`'s reach limit, as a fraction of the leg length
#: l1 + l2: the soft zone starts at 0.995 of the leg (a knee at 11.5 degrees with equal bones),
#: where the hard limit of earlier versions clamped, and eases to the full length.
SOFT_IK_FRACTION = 0.005


def soft_reach(d: np.ndarray, d_input: np.ndarray, length: np.ndarray,
               softness: float = SOFT_IK_FRACTION) -> np.ndarray:
    """The hip-ankle distance a two-bone limb takes for a target at distance ``d``.

    The standard soft IK: up to the start of the soft zone ``d_soft`` the limb reaches the
    target exactly (``d' = d``); beyond it the reached distance approaches the full length
    ``L`` exponentially, ``d' = L - s' exp(-(d - d_soft) / s')`` with ``s' = L - d_soft``, so
    ``d'`` and its slope (1 at ``d_soft``, then falling to 0) are continuous and the knee never
    snaps straight. ``d_soft = max(L - s, d_input)`` with ``s = softness * L``: the soft zone
    never starts below where the limb already is, so a limb straighter than ``L - s`` is
    reproduced when asked to reach where it already reaches, and only extends (towards ``L``,
    over the ``L - d_input`` left) when asked to reach further; a straight limb (``d_input =
    L``) stays straight.

    Parameters
    ----------
    d : np.ndarray [shape=(N,)]
        Target distances from the limb's root (any unit, >= 0).
    d_input : np.ndarray [shape=(N,)]
        The limb's own root-to-end distance before the IK (same unit).
    length : np.ndarray [shape=(N,)]
        ``L = l1 + l2`` (same unit).
    softness : float
        ``s / L``, in [0, 1): 0 gives the hard limit ``d' = min(d, L)``.

    Returns
    -------
    np.ndarray [shape=(N,)]
        Reached distances, <= ``L``; equal to ``d`` wherever ``d <= d_soft``.
    """
    if not (0.0 <= softness < 1.0) or not np.isfinite(softness):
        raise ParameterError(f"softness={softness!r} must be in [0, 1) (a fraction of the leg length)")
    d, d_input, L = (np.asarray(a, dtype=float) for a in (d, d_input, length))
    d_soft = np.maximum((1.0 - softness) * L, np.minimum(d_input, L))
    s_eff = L - d_soft
    x = np.maximum(d - d_soft, 0.0) / np.maximum(s_eff, 1e-300)
    eased = np.where(s_eff > 0, L - s_eff * np.exp(-x), L)
    return np.where(d <= d_soft, d, eased)


#: A knee within this many degrees of straight has no plane of its own to bend in: capture
#: noise, or a hyperextension, flips it from frame to frame (:func:`_knee_plane`).
STRAIGHT_KNEE_DEG = 5.0


def _knee_plane(u, v, l1, l2, toe_dir, sequential: bool) -> np.ndarray:
    """(N, 3) unit normal of the plane a knee bends in (thigh ``u`` = hip - knee, shank ``v`` =
    ankle - knee; lengths ``l1``, ``l2``).

    The input's plane, ``u x v``. About a straight knee it is ill-conditioned: with
    ``sequential`` (rows in time order) the plane of the nearest frame in which the knee was
    bent by :data:`STRAIGHT_KNEE_DEG` or more (the last before, else the next after) is blended
    in as the knee straightens (smoothstep in the flexion's sine), so the knee never swings
    sideways between two frames; where the leg is never bent enough, or without ``sequential``
    for an exactly straight knee, the anatomical plane (the ankle moving away from the toes,
    ``u x -toe_dir``). Any normal at right angles to the thigh is within that angle of the
    shank's normal there, so the reach stays as asked.
    """
    n = np.cross(u, v)
    sin_flex = np.linalg.norm(n, axis=1) / np.maximum(l1 * l2, 1e-30)
    unit = n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    fallback = np.cross(u, -toe_dir)
    fallback = fallback / np.maximum(np.linalg.norm(fallback, axis=1, keepdims=True), 1e-30)
    if not sequential:
        return np.where((sin_flex > 1e-6)[:, None], unit, fallback)
    w = np.clip(sin_flex / np.sin(np.radians(STRAIGHT_KNEE_DEG)), 0.0, 1.0)
    bent = np.flatnonzero(w >= 1.0)
    if not bent.size:
        return fallback
    idx = np.arange(len(n))
    last = np.maximum.accumulate(np.where(w >= 1.0, idx, -1))
    nxt = np.minimum.accumulate(np.where(w >= 1.0, idx, len(n))[::-1])[::-1]
    held = unit[np.where(last >= 0, last, nxt)]
    held = held - np.sum(held * u, axis=1, keepdims=True) * u / np.maximum(l1**2, 1e-30)[:, None]
    held = held / np.maximum(np.linalg.norm(held, axis=1, keepdims=True), 1e-30)
    # the input's own plane weighs in only where it points the held one's way
    w = np.where(np.sum(unit * held, axis=1) > 0.0, w * w * (3.0 - 2.0 * w), 0.0)
    out = w[:, None] * unit + (1.0 - w[:, None]) * held
    return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-30)


def two_bone_ik(hip: np.ndarray, knee: np.ndarray, ankle: np.ndarray, target: np.ndarray,
                toe_dir: np.ndarray, softness: float = SOFT_IK_FRACTION,
                sequential: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Analytic two-bone IK with a soft reach limit.

    Parameters
    ----------
    hip, knee, ankle, target : np.ndarray [shape=(N, 3)]
        Joint positions and where the ankle should go (any one frame and unit).
    toe_dir : np.ndarray [shape=(N, 3)]
        Where the toes point; a straight leg bends with the ankle moving away from it (the
        knee forwards), as a knee does.
    softness : float
        Width of the soft zone below the full leg length, as a fraction of it (see
        :func:`soft_reach`; default :data:`SOFT_IK_FRACTION`, 0 for a hard limit).
    sequential : bool
        The rows are frames of one leg in time order: a knee within :data:`STRAIGHT_KNEE_DEG`
        of straight bends in the plane it last bent in (see :func:`_knee_plane`), not in one
        its capture noise gives it.

    Returns
    -------
    dR_knee : np.ndarray [shape=(N, 3, 3)]
        World rotation of the shank about the knee, in the leg's plane (the knee angle).
    dR_hip : np.ndarray [shape=(N, 3, 3)]
        World rotation of the whole leg about the hip, applied after ``dR_knee``.
        The ankle ends at the target when it is within ``max(L - s, d_input)`` of the hip
        (the input pose exactly when the target is where the ankle is), else on the line to
        the target at the soft reach of :func:`soft_reach`: the knee angle is a C1 function of
        the target distance, with no snap to straight.
    """
    u, v = hip - knee, ankle - knee
    l1, l2 = np.linalg.norm(u, axis=1), np.linalg.norm(v, axis=1)
    d_in = np.linalg.norm(ankle - hip, axis=1)
    d = soft_reach(np.linalg.norm(target - hip, axis=1), d_in, l1 + l2, softness)
    d = np.maximum(d, np.abs(l1 - l2) + 1e-9)
    cos0 = np.sum(u * v, axis=1) / np.maximum(l1 * l2, 1e-30)
    phi0 = np.arccos(np.clip(cos0, -1, 1))
    phi1 = np.arccos(np.clip((l1**2 + l2**2 - d**2) / np.maximum(2 * l1 * l2, 1e-30), -1, 1))
    # the same distance is the same knee: no rounding of the two arccos near a straight knee
    # (where arccos is ill-conditioned) may bend a leg that is asked to stay as it is
    dphi = np.where(np.abs(d - d_in) <= 1e-12 * (l1 + l2), 0.0, phi1 - phi0)
    n = _knee_plane(u, v, l1, l2, toe_dir, sequential)
    # the shank at the knee angle phi0 + dphi in that plane (exactly: the law of cosines gives
    # the reach even where the plane is not the input's own, about a straight knee)
    u_hat = u / np.maximum(l1, 1e-30)[:, None]
    e = np.cross(n, u_hat)
    e = e / np.maximum(np.linalg.norm(e, axis=1, keepdims=True), 1e-30)
    phi = (phi0 + dphi)[:, None]
    v_new = l2[:, None] * (np.cos(phi) * u_hat + np.sin(phi) * e)
    dR_knee = np.where((dphi == 0.0)[:, None, None], np.eye(3), _rotation_between(v, v_new))
    ankle1 = knee + np.einsum("nab,nb->na", dR_knee, v)
    dR_hip = _rotation_between(ankle1 - hip, target - hip)
    return dR_knee, dR_hip


def set_world_rotations(sk, R_world: np.ndarray, R_local_before: np.ndarray,
                        values: np.ndarray) -> np.ndarray:
    """``values`` (T, C) with the Euler channels of every joint whose local rotation differs
    from ``R_local_before`` (T, J, 3, 3) under the new world rotations ``R_world`` (T, J, 3, 3,
    file axes): each written near its old angles (:func:`euler_near`), the rest untouched."""
    out = np.array(values, copy=True)
    T = len(out)
    for j in range(sk.n_joints):
        if not sk.has_rotation[j]:
            continue
        par = int(sk.parents[j])
        Rp = R_world[:, par] if par >= 0 else np.broadcast_to(np.eye(3), (T, 3, 3))
        local = np.einsum("tba,tbc->tac", Rp, R_world[:, j])
        changed = np.abs(local - R_local_before[:, j]).max(axis=(1, 2)) > 1e-12
        if changed.any():
            cols = sk.rotation_columns[j]
            out[np.ix_(changed, cols)] = euler_near(local[changed], sk.rotation_orders[j],
                                                    out[np.ix_(changed, cols)])
    return out




def _world_axes(sk) -> np.ndarray:
    """(3, 3) file axes -> world axes (Z up)."""
    return Y_UP_TO_Z_UP if sk.up_axis == "Y" else np.eye(3)


def leg_ik(motion: Motion, legs, shifts_m, turns_rad=None) -> Motion:
    """Move ankles by per-frame world displacements with a two-bone IK per leg; the feet keep
    their world orientation (or turn by ``turns_rad``).

    Parameters
    ----------
    motion : Motion
    legs : mapping side -> (hip, knee, ankle, toe or None)
        Joint indices of each leg (thigh, shin and foot joints; the toe sets which way a
        straight leg bends, the knee forwards).
    shifts_m : mapping side -> np.ndarray [shape=(T, 3)]
        Where each ankle should move, world metres, Z up; a zero row leaves the frame alone.
    turns_rad : mapping side -> np.ndarray [shape=(T, 3)], optional
        World rotation vectors (radians, Z up) premultiplied on the foot's world orientation
        (the ankle and every joint below it turn rigidly about the ankle); default none.

    Returns
    -------
    Motion
        Same skeleton and channel layout; only rotation channels of the hips, knees and ankles
        (and joints between them, rigidly) change, so bone lengths are exact. An ankle out of
        reach ends on the line to its target at the soft reach of :func:`two_bone_ik` (the
        knee eases towards straight; a straight knee asked to stay stays).
    """
    sk = motion.skeleton
    T = motion.n_frames
    A = _world_axes(sk)
    R_file, p_file = global_transforms(motion)
    R_loc = local_rotations(motion)
    R_new = R_file.copy()
    for side, (hip, knee, ankle, toe) in legs.items():
        d = np.asarray(shifts_m[side], dtype=float)
        if d.shape != (T, 3):
            raise ParameterError(f"leg_ik: shifts of the {side} leg have shape {d.shape}; expected ({T}, 3)")
        if not (knee in sk.descendants(hip) and ankle in sk.descendants(knee)):
            raise ParameterError(f"leg_ik: {side} leg joints {hip}, {knee}, {ankle} are not a chain")
        turn = np.zeros((T, 3)) if turns_rad is None or side not in turns_rad else np.asarray(turns_rad[side], float)
        if turn.shape != (T, 3):
            raise ParameterError(f"leg_ik: turns of the {side} leg have shape {turn.shape}; expected ({T}, 3)")
        ts = np.flatnonzero((np.linalg.norm(d, axis=1) > 1e-12) | (np.linalg.norm(turn, axis=1) > 1e-12))
        if not ts.size:
            continue
        target = p_file[ts, ankle] + (d[ts] @ A) / sk.length_unit_m  # world m -> file axes, units
        H, K, Aq = p_file[ts, hip], p_file[ts, knee], p_file[ts, ankle]
        tip = p_file[ts, toe] if toe is not None else Aq + (Aq - K)
        dR_knee, dR_hip = two_bone_ik(H, K, Aq, target, tip - Aq, sequential=True)
        below_knee = set(sk.descendants(knee))
        for j in sk.descendants(hip):
            if j in below_knee:
                R_new[ts, j] = np.einsum("nab,nbc,ncd->nad", dR_hip, dR_knee, R_file[ts, j])
            else:
                R_new[ts, j] = np.einsum("nab,nbc->nac", dR_hip, R_file[ts, j])
        # the foot keeps its world orientation (turned by its turn, in file axes): it moves
        # rigidly with the ankle
        turn_file = np.einsum("ba,nbc,cd->nad", A, Rotation.from_rotvec(turn[ts]).as_matrix(), A)
        for j in sk.descendants(ankle):
            R_new[ts, j] = np.einsum("nab,nbc->nac", turn_file, R_file[ts, j])
    return motion.with_values(set_world_rotations(sk, R_new, R_loc, motion.values))
