"""World rotations and bone directions of a rig, the geometry retargeting works in.

Z-up file axes of a skeleton, world rotations and positions of a motion, the points a joint
aims its bones at, minimal and best-fit (Kabsch) rotations between directions, the yaw part of
a rotation.
"""

from __future__ import annotations

import numpy as np

from ..motion.kinematics import Y_UP_TO_Z_UP, global_transforms
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton


def _axes(sk: Skeleton) -> np.ndarray:
    return Y_UP_TO_Z_UP if sk.up_axis == "Y" else np.eye(3)


def _world(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """World rotations (T, J, 3, 3) and positions (T, J, 3) in metres, Z up."""
    R, p = global_transforms(motion)
    A = _axes(motion.skeleton)
    return np.einsum("ab,tjbc->tjac", A, R), np.einsum("ab,tjb->tja", A, p) * motion.skeleton.length_unit_m


def _aim_points(sk: Skeleton, P: np.ndarray, R: np.ndarray, j: int, mapped: set[int]) -> list[tuple[int | None, np.ndarray]]:
    """(mapped descendant or None, its position relative to joint j in j's frame) pairs."""
    out = []
    stack = list(sk.children[j])
    while stack:
        c = stack.pop(0)
        if c in mapped:
            out.append((c, R[j].T @ (P[c] - P[j])))
        else:
            stack.extend(sk.children[c])
    return out


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = np.linalg.norm(v)
    return v / n if n > 1e-12 else None


def _minimal_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The smallest rotation taking unit vector a to unit vector b."""
    v = np.cross(a, b)
    c = float(a @ b)
    if c < -1.0 + 1e-12:  # opposite: half a turn about any axis normal to a
        e = np.eye(3)[int(np.argmin(np.abs(a)))]
        axis = _unit(np.cross(a, e))
        return 2.0 * np.outer(axis, axis) - np.eye(3)
    K = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + K + K @ K / (1.0 + c)


def _best_rotation(a: list[np.ndarray], b: list[np.ndarray]) -> np.ndarray:
    """Rotation R minimising sum |R a_i - b_i|^2 (unit vectors; Kabsch)."""
    if len(a) == 1:
        return _minimal_rotation(a[0], b[0])
    H = sum(np.outer(x, y) for x, y in zip(a, b))
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0
    return Vt.T @ np.diag([1.0, 1.0, d]) @ U.T


def _child_mean(sk: Skeleton, P: np.ndarray, R: np.ndarray, j: int) -> np.ndarray | None:
    """Mean of joint j's children and End Sites in j's frame (None when degenerate)."""
    pts = [P[c] for c in sk.children[j]]
    pts += [P[j] + R[j] @ o for o, e in zip(sk.end_site_offsets, sk.end_site_parents) if e == j]
    if not pts:
        return None
    v = R[j].T @ (np.mean(pts, axis=0) - P[j])
    return v if np.linalg.norm(v) > 1e-9 else None


def _nearest_mapped_ancestor(sk: Skeleton, j: int, mapped: set[int]) -> int | None:
    a = int(sk.parents[j])
    while a >= 0 and a not in mapped:
        a = int(sk.parents[a])
    return a if a >= 0 else None


def _yaw_part(R: np.ndarray) -> np.ndarray:
    """(3, 3) the rotation about Z (up) nearest to ``R`` (2-D Procrustes on its XY block)."""
    a = np.arctan2(R[1, 0] - R[0, 1], R[0, 0] + R[1, 1])
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
