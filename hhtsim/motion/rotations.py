"""Rotation conventions and conversions used everywhere in hhtsim.

Glossary (fairmotion style)
---------------------------
R
    rotation matrix, shape (..., 3, 3); acts on column vectors: v_parent = R @ v_child.
q
    unit quaternion, **scalar last** (x, y, z, w) as in scipy; shape (..., 4).
rotvec
    rotation vector (axis * angle), radians, shape (..., 3).
euler
    Euler angles in **degrees**, in the order of a joint's BVH rotation channels.
order
    a string such as "ZXY": the BVH channel order. BVH rotations are *intrinsic*, applied
    in channel order, so R = R_Z(a) @ R_X(b) @ R_Y(c); this is scipy's uppercase sequence.

All functions are pure and vectorised over leading axes.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..errors import ParameterError

__all__ = [
    "euler_to_matrix",
    "euler_to_quat",
    "quat_to_euler",
    "matrix_to_euler",
    "quat_continuous",
    "quat_log",
    "quat_exp",
    "quat_multiply",
    "quat_conjugate",
    "quat_mean",
    "geodesic_deg",
    "rotation_angles_deg",
    "repair_euler",
    "slerp_quats",
]

_AXES = frozenset("XYZ")


def _check_order(order: str) -> str:
    if len(order) != 3 or set(order) != _AXES:
        raise ParameterError(
            f"rotation order {order!r} must be a permutation of 'XYZ' (e.g. 'ZXY')"
        )
    return order


def _flat(a: np.ndarray, k: int) -> tuple[np.ndarray, tuple[int, ...]]:
    a = np.asarray(a, dtype=np.float64)
    return a.reshape(-1, k), a.shape[:-1]


def euler_to_matrix(euler_deg: np.ndarray, order: str) -> np.ndarray:
    """Intrinsic Euler angles (degrees, channel order) -> rotation matrices (..., 3, 3)."""
    flat, lead = _flat(euler_deg, 3)
    m = Rotation.from_euler(_check_order(order), flat, degrees=True).as_matrix()
    return m.reshape(lead + (3, 3))


def euler_to_quat(euler_deg: np.ndarray, order: str) -> np.ndarray:
    """Intrinsic Euler angles (degrees) -> quaternions (..., 4), scalar last."""
    flat, lead = _flat(euler_deg, 3)
    q = Rotation.from_euler(_check_order(order), flat, degrees=True).as_quat()
    return q.reshape(lead + (4,))


def _check_quats(flat: np.ndarray) -> None:
    """A ParameterError, not scipy's "Found zero norm quaternions", for quaternions that are not
    rotations: non-finite entries or zero norm mean an edit overflowed upstream."""
    ok = np.isfinite(flat).all(axis=-1)
    ok[ok] = np.einsum("ij,ij->i", flat[ok], flat[ok]) > 0
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        raise ParameterError(
            f"{int((~ok).sum())} of {len(flat)} rotations are non-finite or zero quaternions (the first at row {i}): "
            "the values they come from overflowed, e.g. an IMF gain far too large; use smaller "
            "gains (|gain| <= 1000)")


def quat_to_euler(q: np.ndarray, order: str) -> np.ndarray:
    """Quaternions (..., 4), scalar last -> intrinsic Euler angles in degrees (..., 3).

    Raises
    ------
    ParameterError
        A quaternion is non-finite or zero (an upstream edit overflowed).
    """
    flat, lead = _flat(q, 4)
    _check_quats(flat)
    import warnings

    with warnings.catch_warnings():
        # Gimbal lock only makes the angle split non-unique; the rotation is still exact.
        warnings.simplefilter("ignore", UserWarning)
        e = Rotation.from_quat(flat).as_euler(_check_order(order), degrees=True)
    return e.reshape(lead + (3,))


def matrix_to_euler(m: np.ndarray, order: str) -> np.ndarray:
    """Rotation matrices (..., 3, 3) -> intrinsic Euler angles in degrees (..., 3)."""
    m = np.asarray(m, dtype=np.float64)
    lead = m.shape[:-2]
    q = Rotation.from_matrix(m.reshape(-1, 3, 3)).as_quat()
    return quat_to_euler(q, order).reshape(lead + (3,))


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a * b of quaternions (..., 4), scalar last; broadcasts."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    """Conjugate (inverse for unit quaternions), scalar last."""
    q = np.asarray(q, dtype=np.float64)
    return np.concatenate([-q[..., :3], q[..., 3:]], axis=-1)


def quat_continuous(q: np.ndarray, axis: int = 0) -> np.ndarray:
    """Flip quaternion signs along ``axis`` (time) so consecutive samples lie in one hemisphere.

    q and -q are the same rotation; choosing the sign nearest the previous sample removes the
    artificial 180-degree jumps that make quaternion channels discontinuous.

    Parameters
    ----------
    q : np.ndarray [shape=(..., T, ..., 4)]
    axis : int
        The time axis of ``q`` (not counting the last axis).
    """
    q = np.moveaxis(np.asarray(q, dtype=np.float64), axis, 0)
    dots = np.sum(q[1:] * q[:-1], axis=-1)
    flips = np.where(dots < 0.0, -1.0, 1.0)
    signs = np.concatenate([np.ones_like(flips[:1]), np.cumprod(flips, axis=0)], axis=0)
    return np.moveaxis(q * signs[..., None], 0, axis)


def quat_log(q: np.ndarray) -> np.ndarray:
    """Rotation vector (radians, (..., 3)) of quaternions *without* canonicalising the sign.

    For a sign-continuous quaternion sequence this gives a continuous rotation vector whose
    angle may exceed pi (up to 2 pi), unlike ``Rotation.as_rotvec`` which forces w >= 0 and
    therefore jumps when a rotation passes 180 degrees.
    """
    q = np.asarray(q, dtype=np.float64)
    v = q[..., :3]
    w = q[..., 3]
    s = np.linalg.norm(v, axis=-1)
    half = np.arctan2(s, w)
    # angle / sin(half) -> 2 as s -> 0 (w > 0); series keeps it exact near identity.
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.where(s > 1e-12, 2.0 * half / np.where(s > 1e-12, s, 1.0), 2.0 / np.where(w == 0, 1.0, w))
    return v * scale[..., None]


def quat_exp(rotvec: np.ndarray) -> np.ndarray:
    """Quaternions (..., 4), scalar last, of rotation vectors (radians); inverse of quat_log.

    Raises
    ------
    ParameterError
        A rotation vector is non-finite or so long that its angle overflows (an upstream
        edit overflowed, e.g. an IMF gain of 1e300).
    """
    r = np.asarray(rotvec, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is reported just below
        angle = np.linalg.norm(r, axis=-1)
        if not (np.isfinite(r).all() and np.isfinite(angle).all()):
            raise ParameterError(
                "rotation vectors hold inf or NaN or overflow: the signals they come from "
                "overflowed, e.g. an IMF gain far too large; use smaller gains (|gain| <= 1000)")
        half = 0.5 * angle
        # sin(half)/angle with its Taylor series near 0
        small = angle < 1e-8
        k = np.where(small, 0.5 - angle**2 / 48.0, np.sin(half) / np.where(small, 1.0, angle))
    return np.concatenate([r * k[..., None], np.cos(half)[..., None]], axis=-1)


def quat_mean(q: np.ndarray, axis: int = 0) -> np.ndarray:
    """Chordal L2 mean rotation of quaternions along ``axis`` (Markley et al. 2007), scalar last.

    Sign-invariant: q and -q count as the same rotation.
    """
    q = np.moveaxis(np.asarray(q, dtype=np.float64), axis, 0)
    lead = q.shape[1:-1]
    flat = q.reshape(q.shape[0], -1, 4)
    out = np.empty((flat.shape[1], 4))
    for j in range(flat.shape[1]):
        out[j] = Rotation.from_quat(flat[:, j]).mean().as_quat()
    return out.reshape(lead + (4,))


def geodesic_deg(qa: np.ndarray, qb: np.ndarray) -> np.ndarray:
    """Angle in degrees of the rotation taking qa to qb (sign-invariant), shape (...)."""
    d = np.abs(np.sum(np.asarray(qa) * np.asarray(qb), axis=-1))
    return np.degrees(2.0 * np.arccos(np.clip(d, 0.0, 1.0)))


def rotation_angles_deg(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    """Angles (degrees) of the rotations between matching rotation matrices.

    Parameters
    ----------
    Ra, Rb : np.ndarray [shape=(..., 3, 3)]

    Returns
    -------
    np.ndarray [shape=(...)]
        ``arccos((trace(Ra^T Rb) - 1) / 2)`` in degrees, 0..180.
    """
    tr = np.einsum("...ji,...ji->...", Ra, Rb)
    return np.degrees(np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0)))


def repair_euler(euler_deg: np.ndarray) -> np.ndarray:
    """Make Tait-Bryan Euler angle sequences continuous without changing any rotation.

    Every frame may be written as (a, b, c) or as its twin (a + 180, 180 - b, c + 180), and each
    angle may be shifted by any multiple of 360. Frame by frame this picks the twin and the
    multiples of 360 nearest the previous frame (the "Euler filter" of animation packages).

    Parameters
    ----------
    euler_deg : np.ndarray [shape=(T, ..., 3)]
        Angles in degrees, time first, in channel order of one or more joints.

    Returns
    -------
    np.ndarray [shape=(T, ..., 3)]
        Unwrapped angles in degrees; each frame is the same rotation as the input's.
    """
    e = np.array(euler_deg, dtype=np.float64, copy=True)
    if e.shape[0] < 2:
        return e
    twin_shift = np.array([180.0, 180.0, 180.0])
    twin_sign = np.array([1.0, -1.0, 1.0])
    prev = e[0]
    for t in range(1, e.shape[0]):
        cur = e[t]
        best = None
        best_cost = None
        for cand in (cur, twin_sign * cur + twin_shift):
            cand = cand - 360.0 * np.round((cand - prev) / 360.0)
            cost = np.sum((cand - prev) ** 2, axis=-1)
            if best is None:
                best, best_cost = cand, cost
            else:
                take = cost < best_cost - 1e-9
                best = np.where(take[..., None], cand, best)
                best_cost = np.where(take, cost, best_cost)
        e[t] = best
        prev = best
    return e


def slerp_quats(q: np.ndarray, times_s: np.ndarray, new_times_s: np.ndarray) -> np.ndarray:
    """Spherical linear interpolation of quaternion tracks.

    Parameters
    ----------
    q : np.ndarray [shape=(T, J, 4)]
        Quaternions (scalar last) sampled at ``times_s``.
    times_s : np.ndarray [shape=(T,)]
        Strictly increasing sample times in seconds.
    new_times_s : np.ndarray [shape=(T2,)]
        Times to sample, inside [times_s[0], times_s[-1]].

    Returns
    -------
    np.ndarray [shape=(T2, J, 4)]
    """
    q = quat_continuous(np.asarray(q, dtype=np.float64), axis=0)
    times_s = np.asarray(times_s, dtype=np.float64)
    new_times_s = np.clip(np.asarray(new_times_s, dtype=np.float64), times_s[0], times_s[-1])
    i = np.clip(np.searchsorted(times_s, new_times_s, side="right") - 1, 0, len(times_s) - 2)
    u = (new_times_s - times_s[i]) / (times_s[i + 1] - times_s[i])
    qa, qb = q[i], q[i + 1]
    rel = quat_multiply(quat_conjugate(qa), qb)
    step = quat_exp(quat_log(rel) * u[:, None, None])
    return quat_multiply(qa, step)
