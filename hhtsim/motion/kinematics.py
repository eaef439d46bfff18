"""Forward kinematics: world positions in metres, Z up."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .motion import Motion
from .rotations import euler_to_matrix

__all__ = [
    "forward_kinematics",
    "global_transforms",
    "local_rotations",
    "local_translations",
    "Y_UP_TO_Z_UP",
]

# (x, y, z)_Yup -> (x, -z, y)_Zup: a +90 degree rotation about X.
Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def local_rotations(motion: Motion) -> np.ndarray:
    """(T, J, 3, 3) each joint's rotation relative to its parent (identity without channels)."""
    sk = motion.skeleton
    T = motion.n_frames
    R = np.broadcast_to(np.eye(3), (T, sk.n_joints, 3, 3)).copy()
    for j, order in enumerate(sk.rotation_orders):
        if order is not None:
            R[:, j] = euler_to_matrix(motion.values[:, sk.rotation_columns[j]], order)
    return R


def local_translations(motion: Motion) -> np.ndarray:
    """(T, J, 3) each joint's translation in its parent's frame, file units.

    OFFSET, plus position channels where they are additive, or the channels alone where
    ``skeleton.position_replaces_offset`` says they are the absolute local translation.
    """
    sk = motion.skeleton
    t = np.broadcast_to(sk.offsets, (motion.n_frames, sk.n_joints, 3)).copy()
    for j in np.flatnonzero(sk.has_position):
        pos = motion.values[:, sk.position_columns[j]]
        t[:, j] = pos if sk.position_replaces_offset[j] else t[:, j] + pos
    return t


def global_transforms(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """World rotations and positions of every joint in the *file's* frame and units.

    Returns
    -------
    rotations : np.ndarray [shape=(T, J, 3, 3)]
    positions : np.ndarray [shape=(T, J, 3)]
        File units, file axes (usually Y up).
    """
    sk = motion.skeleton
    R_local = local_rotations(motion)
    t_local = local_translations(motion)
    R = np.empty_like(R_local)
    p = np.empty_like(t_local)
    for j, parent in enumerate(sk.parents):
        if parent < 0:
            R[:, j] = R_local[:, j]
            p[:, j] = t_local[:, j]
        else:
            R[:, j] = R[:, parent] @ R_local[:, j]
            p[:, j] = p[:, parent] + np.einsum("tab,tb->ta", R[:, parent], t_local[:, j])
    return R, p


def _to_world(points: np.ndarray, motion: Motion) -> np.ndarray:
    sk = motion.skeleton
    out = points * sk.length_unit_m
    if sk.up_axis == "Y":
        out = out @ Y_UP_TO_Z_UP.T
    return out


def forward_kinematics(motion: Motion, *, end_sites: bool = False) -> np.ndarray:
    """World positions of the joints in metres, Z up.

    Parameters
    ----------
    motion : Motion
    end_sites : bool
        Also return End Site positions (toe and finger tips, head top), appended after the
        joints in the order of ``motion.skeleton.end_site_names``.

    Returns
    -------
    np.ndarray [shape=(T, J, 3) or (T, J + E, 3)]
        Row j is ``motion.skeleton.joint_names[j]``; metres; Z up (a Y-up file is turned by
        +90 degrees about X: (x, y, z) -> (x, -z, y)).

    Examples
    --------
    >>> import hhtsim
    >>> m = hhtsim.demo_motion(seconds=1.0)
    >>> hhtsim.forward_kinematics(m).shape  # 61 frames, 21 joints
    (61, 21, 3)
    >>> hhtsim.forward_kinematics(m, end_sites=True).shape  # + 5 End Sites
    (61, 26, 3)
    """
    if not isinstance(motion, Motion):
        raise ParameterError(f"forward_kinematics needs a Motion, got {type(motion).__name__}")
    R, p = global_transforms(motion)
    if end_sites and motion.skeleton.end_site_parents.size:
        sk = motion.skeleton
        par = sk.end_site_parents
        tips = p[:, par] + np.einsum("tjab,jb->tja", R[:, par], sk.end_site_offsets)
        p = np.concatenate([p, tips], axis=1)
    return _to_world(p, motion)
