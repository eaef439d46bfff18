"""Replay a motion on its humanoid: qpos per frame, ``mj_kinematics`` + ``mj_collision``.

Mocap bodies make no contacts, so the skeleton is driven through qpos (hinge angles are the
BVH Euler channels in radians, slides the position channels, free joints the roots' world
poses) and every frame gets the same contacts ``mj_forward`` would find. Body positions equal
:func:`hhtsim.forward_kinematics` to rounding (the tests check 1e-6 m on every shared file).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._arrays import readonly
from .._progress import progress as _progress
from ..errors import ParameterError
from ..motion.kinematics import local_translations
from ..motion.motion import Motion
from .humanoid import (
    Humanoid,
    JointPlan,
    _quat_wxyz,
    joint_names_for,
    joint_plan,
    world_rotation,
)

__all__ = ["Contacts", "Replay", "kinematics_only", "qpos_from_motion", "replay"]


@dataclass(frozen=True, eq=False)
class Contacts:
    """Every MuJoCo contact of a replay, one row per contact (read-only arrays).

    Attributes
    ----------
    frame : np.ndarray [shape=(N,), dtype=int]
    geom1, geom2 : np.ndarray [shape=(N,), dtype=int]
        Geom ids (``mujoco.mj_id2name(model, mjOBJ_GEOM, id)``).
    dist_m : np.ndarray [shape=(N,)]
        Signed distance; negative is penetration depth in metres.
    pos : np.ndarray [shape=(N, 3)]
        Contact point, metres, world frame.
    """

    frame: np.ndarray
    geom1: np.ndarray
    geom2: np.ndarray
    dist_m: np.ndarray
    pos: np.ndarray

    def __post_init__(self):
        for k, dt in (("frame", np.int64), ("geom1", np.int64), ("geom2", np.int64),
                      ("dist_m", np.float64), ("pos", np.float64)):
            object.__setattr__(self, k, readonly(getattr(self, k), dt))

    def __len__(self) -> int:
        return int(self.frame.size)


@dataclass(frozen=True, eq=False)
class Replay:
    """A motion replayed on a humanoid (metres, Z up, MuJoCo world = hhtsim world).

    Attributes
    ----------
    fps : float
    qpos : np.ndarray [shape=(T, nq)]
    mocap_pos : np.ndarray [shape=(T, nmocap, 3)]
    mocap_quat : np.ndarray [shape=(T, nmocap, 4)]
        Placeholder roots (w-first quaternions).
    body_xpos : np.ndarray [shape=(T, nbody, 3)]
    body_xmat : np.ndarray [shape=(T, nbody, 3, 3)]
    geom_xpos : np.ndarray [shape=(T, ngeom, 3)]
    geom_xmat : np.ndarray [shape=(T, ngeom, 3, 3)]
    site_xpos : np.ndarray [shape=(T, nsite, 3)]
        End Sites.
    contacts : Contacts
        Empty when replayed with ``collisions=False``.
    humanoid : Humanoid
    """

    fps: float
    qpos: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    body_xpos: np.ndarray
    body_xmat: np.ndarray
    geom_xpos: np.ndarray
    geom_xmat: np.ndarray
    site_xpos: np.ndarray
    contacts: Contacts
    humanoid: Humanoid

    @property
    def n_frames(self) -> int:
        return int(self.qpos.shape[0])

    def joint_xpos(self) -> np.ndarray:
        """(T, J, 3) world position of each BVH joint's body (what forward_kinematics gives)."""
        return self.body_xpos[:, self.humanoid.body_ids()]


def _addresses(model, names) -> np.ndarray:
    import mujoco

    out = []
    for n in names:
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, n)
        if jid < 0:
            raise ParameterError(f"the model has no joint {n!r}; it does not fit this skeleton")
        out.append(int(model.jnt_qposadr[jid]))
    return np.array(out, dtype=np.int64)


def qpos_from_motion(motion: Motion, model, bodies: tuple[str, ...], plan: JointPlan | None = None):
    """Generalised coordinates of every frame.

    Returns
    -------
    qpos : np.ndarray [shape=(T, nq)]
    mocap_pos : np.ndarray [shape=(T, nmocap, 3)]
    mocap_quat : np.ndarray [shape=(T, nmocap, 4)]
    """
    import mujoco

    sk = motion.skeleton
    plan = plan or joint_plan(sk)
    T = motion.n_frames
    unit = sk.length_unit_m
    A = world_rotation(sk)
    qpos = np.broadcast_to(model.qpos0, (T, model.nq)).copy()
    cols, adrs = [], []
    for j in plan.hinges:
        _, hinges = joint_names_for(sk, bodies, j)
        adrs.extend(_addresses(model, hinges))
        cols.extend(sk.rotation_columns[j])
    if cols:
        qpos[:, np.array(adrs)] = np.deg2rad(motion.values[:, np.array(cols)])
    needs_t = list(plan.slides) + list(plan.free) + list(plan.mocap)
    if needs_t:
        t_local = local_translations(motion)
        for j in plan.slides:
            slides, _ = joint_names_for(sk, bodies, j)
            qpos[:, _addresses(model, slides)] = (t_local[:, j] - sk.offsets[j]) * unit
        needed = set(plan.free) | set(plan.mocap)
        needed |= {int(sk.parents[j]) for j in plan.free if sk.parents[j] >= 0}
        R_local = {j: joint_rotation(motion, j) for j in needed}
        for j in plan.free:
            R, p = R_local[j], t_local[:, j]
            par = int(sk.parents[j])
            if par >= 0:  # moving root under a placeholder: compose to the world
                R = R_local[par] @ R
                p = t_local[:, par] + np.einsum("tab,tb->ta", R_local[par], p)
            adr = int(model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT,
                                                          f"{bodies[j]}:free")])
            qpos[:, adr: adr + 3] = (p @ A.T) * unit
            qpos[:, adr + 3: adr + 7] = _quat_wxyz(np.einsum("ab,tbc->tac", A, R))
    mocap_pos = np.zeros((T, model.nmocap, 3))
    mocap_quat = np.zeros((T, model.nmocap, 4))
    mocap_quat[..., 0] = 1.0
    for j in plan.mocap:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, bodies[j])
        k = int(model.body_mocapid[bid])
        mocap_pos[:, k] = (t_local[:, j] @ A.T) * unit
        mocap_quat[:, k] = _quat_wxyz(np.einsum("ab,tbc->tac", A, R_local[j]))
    return qpos, mocap_pos, mocap_quat


def joint_rotation(motion: Motion, j: int) -> np.ndarray:
    """(T, 3, 3) local rotation of joint ``j`` (identity without rotation channels)."""
    from ..motion.rotations import euler_to_matrix

    sk = motion.skeleton
    order = sk.rotation_orders[j]
    if order is None:
        return np.broadcast_to(np.eye(3), (motion.n_frames, 3, 3))
    return euler_to_matrix(motion.values[:, sk.rotation_columns[j]], order)


def _check_input(motion: Motion, humanoid: Humanoid) -> None:
    if not isinstance(motion, Motion):
        raise ParameterError(f"replay needs a Motion, got {type(motion).__name__}")
    if not isinstance(humanoid, Humanoid):
        raise ParameterError(f"replay needs a Humanoid (build_model), got {type(humanoid).__name__}")
    humanoid.check_motion(motion)
    if motion.n_frames < 1:
        raise ParameterError("the motion has no frames")


def replay(motion: Motion, humanoid: Humanoid, *, collisions: bool = True,
           progress: bool = True) -> Replay:
    """Replay ``motion`` on ``humanoid``: kinematics and contacts of every frame.

    Parameters
    ----------
    motion : Motion
        On the skeleton the humanoid was built for (else a ParameterError).
    humanoid : Humanoid
    collisions : bool
        Run ``mj_collision`` too (contacts with the floor and between body parts).
    progress : bool
        Show progress (one line off a terminal).

    Returns
    -------
    Replay
    """
    import mujoco

    _check_input(motion, humanoid)
    model = humanoid.model()
    data = mujoco.MjData(model)
    sk = motion.skeleton
    qpos, mpos, mquat = qpos_from_motion(motion.replace(skeleton=humanoid.skeleton), model,
                                         humanoid.joint_bodies)
    T = motion.n_frames
    body_xpos = np.empty((T, model.nbody, 3))
    body_xmat = np.empty((T, model.nbody, 9))
    geom_xpos = np.empty((T, model.ngeom, 3))
    geom_xmat = np.empty((T, model.ngeom, 9))
    site_xpos = np.empty((T, model.nsite, 3))
    frames, g1, g2, dist, pos = [], [], [], [], []
    kin, col = mujoco.mj_kinematics, mujoco.mj_collision
    d_qpos, d_xpos, d_xmat = data.qpos, data.xpos, data.xmat
    d_gpos, d_gmat, d_spos = data.geom_xpos, data.geom_xmat, data.site_xpos
    has_mocap = model.nmocap > 0
    step = max(1, T // 20)
    with _progress(f"replay {sk.n_joints} joints", total=T, unit="frame", show=progress) as bar:
        for t in range(T):
            d_qpos[:] = qpos[t]
            if has_mocap:
                data.mocap_pos[:] = mpos[t]
                data.mocap_quat[:] = mquat[t]
            kin(model, data)
            body_xpos[t] = d_xpos
            body_xmat[t] = d_xmat
            geom_xpos[t] = d_gpos
            geom_xmat[t] = d_gmat
            site_xpos[t] = d_spos
            if collisions:
                col(model, data)
                n = data.ncon
                if n:
                    c = data.contact
                    frames.append(np.full(n, t))
                    gg = c.geom
                    g1.append(gg[:, 0].copy())
                    g2.append(gg[:, 1].copy())
                    dist.append(c.dist.copy())
                    pos.append(c.pos.copy())
            if (t + 1) % step == 0:
                bar.update(step)
        bar.update(T - (T // step) * step)
    cat = (lambda xs, shape: np.concatenate(xs) if xs else np.zeros(shape))
    contacts = Contacts(cat(frames, (0,)).astype(np.int64), cat(g1, (0,)).astype(np.int64),
                        cat(g2, (0,)).astype(np.int64), cat(dist, (0,)), cat(pos, (0, 3)))
    return Replay(
        fps=motion.fps, qpos=readonly(qpos), mocap_pos=readonly(mpos), mocap_quat=readonly(mquat),
        body_xpos=readonly(body_xpos), body_xmat=readonly(body_xmat.reshape(T, -1, 3, 3)),
        geom_xpos=readonly(geom_xpos), geom_xmat=readonly(geom_xmat.reshape(T, -1, 3, 3)),
        site_xpos=readonly(site_xpos), contacts=contacts, humanoid=humanoid,
    )


def kinematics_only(humanoid: Humanoid, qpos: np.ndarray, mocap_pos=None, mocap_quat=None):
    """(T, nbody, 3) body positions for given qpos rows (no collisions); for tests and repair."""
    import mujoco

    model = humanoid.model()
    data = mujoco.MjData(model)
    qpos = np.atleast_2d(qpos)
    out = np.empty((len(qpos), model.nbody, 3))
    for t in range(len(qpos)):
        data.qpos[:] = qpos[t]
        if model.nmocap and mocap_pos is not None:
            data.mocap_pos[:] = mocap_pos[t]
            data.mocap_quat[:] = mocap_quat[t]
        mujoco.mj_kinematics(model, data)
        out[t] = data.xpos
    return out
