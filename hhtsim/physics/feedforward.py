"""The reference as simulation states, and its inverse dynamics with its floor contacts.

``mj_inverse`` with MuJoCo's soft contacts reads the forces off the reference's penetration
depths, which capture does not get right (a sole 2 cm under the floor pushes several body
weights; one 2 mm above pushes nothing). So the inverse dynamics run with contacts off, and
the root wrench they need (what the floor would supply) is distributed over the reference's
contacts: the geoms (foot spheres, and any other part in floor work) near the floor and slow, each with a linearised friction cone of
:data:`CONE_FRICTION` (four edges, non-negative weights; least squares, ``scipy.optimize.nnls``).
Their forces, mapped through the contact Jacobians, come off the joint torques; what they
cannot supply stays at the root: the feed-forward part of the residual.
"""

from __future__ import annotations

import numpy as np

from ..motion.motion import Motion
from .dynamics import euler_quat_wxyz, velocities_accelerations

__all__ = ["CONE_FRICTION", "ContactGeoms", "CUT_SPEED_M_S", "VELOCITY_CUTOFF_HZ", "contact_share", "feedforward_torques",
           "planned_contacts", "reference_state", "segment_starts"]

VELOCITY_CUTOFF_HZ = 8.0
#: Friction coefficient of the planned contact forces (below the model's 1.0, for a margin).
CONE_FRICTION = 0.8
#: A reference contact: the sphere's bottom within this fraction of the height of the floor
#: and its centre slower than :data:`CONTACT_SPEED` x height per second.
CONTACT_HEIGHT = 0.012
CONTACT_SPEED = 0.6
#: A root faster than this (m/s) between two frames is a cut, not motion (a sprinter's
#: pelvis stays under 10 m/s).
CUT_SPEED_M_S = 12.0
#: Weight of the root torque against the force in the contact fit, per height (1/m): low, so
#: that the contacts supply the force first (while tuning, on the 24 calibration clips of
#: ``simulate_acceptance.py --quick``: residual force RMS median 20 -> 17.5 % against 2.0).
TORQUE_WEIGHT = 0.1


def _ball_adr(model, n_balls: int):
    """qpos (4 per ball) and dof (3 per ball) addresses of the ball joints (model joints 1..B)."""
    qa = np.concatenate([model.jnt_qposadr[k + 1] + np.arange(4) for k in range(n_balls)])
    va = np.concatenate([model.jnt_dofadr[k + 1] + np.arange(3) for k in range(n_balls)])
    return qa.astype(int), va.astype(int)


def reference_state(motion: Motion, sim):
    """The clip as states of the simulation model.

    Parameters
    ----------
    motion : Motion
        On ``sim``'s skeleton.
    sim : SimHumanoid

    Returns
    -------
    qpos : np.ndarray [shape=(T, nq)]
    qvel, qacc : np.ndarray [shape=(T, nv)]
        Finite differences low-passed at :data:`VELOCITY_CUTOFF_HZ`, per segment between cuts.
    starts : np.ndarray [shape=(T,), dtype=bool]
        First frame of each segment (:func:`segment_starts`): the simulation restarts there.
    """
    import mujoco

    from ..motion.rotations import quat_continuous
    from .mjcf import joint_plan
    from .replay import qpos_from_motion

    sk = sim.skeleton
    hum = sim.humanoid
    m0 = hum.model()
    model = sim.model()
    T = motion.n_frames
    q0, _, _ = qpos_from_motion(motion, m0, hum.joint_bodies, joint_plan(sk))
    jid = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_JOINT, f"{hum.joint_bodies[sim.root]}:free")
    a = int(m0.jnt_qposadr[jid])
    qpos = np.zeros((T, model.nq))
    qpos[:, :7] = q0[:, a: a + 7]
    qpos[:, 3:7] = quat_continuous(qpos[:, 3:7])
    qa, _ = _ball_adr(model, len(sim.balls))
    for k, j in enumerate(sim.balls):
        q = euler_quat_wxyz(motion.values[:, sk.rotation_columns[j]], sk.rotation_orders[j])
        qpos[:, qa[4 * k: 4 * k + 4]] = quat_continuous(q)
    starts = segment_starts(qpos[:, :3], motion.fps)
    qvel = np.zeros((T, model.nv))
    qacc = np.zeros((T, model.nv))
    bounds = list(np.flatnonzero(starts)) + [T]
    for a, b in zip(bounds[:-1], bounds[1:]):
        if b - a < 3:  # a lone frame (a calibration pose before the take): no motion
            continue
        qvel[a:b], qacc[a:b] = velocities_accelerations(model, qpos[a:b], motion.fps,
                                                        VELOCITY_CUTOFF_HZ)
    return qpos, qvel, qacc, starts


def segment_starts(root_m: np.ndarray, fps: float) -> np.ndarray:
    """(T,) True at frame 0 and after every cut: a root jump faster than :data:`CUT_SPEED_M_S`
    (a calibration pose before the take, a spliced clip)."""
    starts = np.zeros(len(root_m), dtype=bool)
    starts[0] = True
    if len(root_m) > 1:
        starts[1:] = np.linalg.norm(np.diff(root_m, axis=0), axis=1) * fps > CUT_SPEED_M_S
    return starts


def _cone_basis(mu: float) -> np.ndarray:
    """(4, 3) unit edges of the linearised friction cone about +Z."""
    e = np.array([[mu, 0, 1], [-mu, 0, 1], [0, mu, 1], [0, -mu, 1]], dtype=float)
    return e / np.linalg.norm(e, axis=1, keepdims=True)


_BASIS = _cone_basis(CONE_FRICTION)


def contact_share(model, data, points: np.ndarray, bodies, wrench: np.ndarray,
                  height_m: float) -> np.ndarray:
    """(nv,) generalised force of the floor contact forces that best supply a root wrench.

    Parameters
    ----------
    model, data
        MuJoCo model and data at the pose (``mj_kinematics`` done).
    points : np.ndarray [shape=(K, 3)]
        Contact points, world, metres; ``bodies`` (K,) their body ids.
    wrench : np.ndarray [shape=(6,)]
        The root's generalised force to supply (world force N, root-frame torque N m).
    height_m : float
        Figure height: the torque rows weigh :data:`TORQUE_WEIGHT` / height (1/m) against
        the force rows (the force first: what the contacts cannot turn stays a residual torque).

    Returns
    -------
    np.ndarray [shape=(nv,)]
        Sum of J^T f over the contacts; its first six entries are the part of ``wrench`` they
        supply, each force in its linearised friction cone (non-negative least squares).
    """
    import mujoco
    from scipy.optimize import nnls

    K = len(points)
    J = np.empty((K, 3, model.nv))
    for k in range(K):
        mujoco.mj_jac(model, data, J[k], None, points[k], int(bodies[k]))
    # (nv, 4K): each cone edge's generalised force, contact by contact
    E = np.einsum("kcn,ec->nke", J, _BASIS).reshape(model.nv, 4 * K)
    wrow = np.concatenate([np.ones(3), np.full(3, TORQUE_WEIGHT / height_m)])
    n = E.shape[1]
    A6 = E[:6] * wrow[:, None]
    # the ridge solution without the sign constraints (a 6 x 6 solve) is the answer when no
    # weight comes out negative (the problem is convex); else non-negative least squares
    beta = A6.T @ np.linalg.solve(A6 @ A6.T + _REG * np.eye(6), wrench * wrow)
    if beta.min() < 0:
        A = np.vstack([A6, np.sqrt(_REG) * np.eye(n)])
        beta, _ = nnls(A, np.concatenate([wrench * wrow, np.zeros(n)]), maxiter=50 * n)
    return E @ beta


#: Ridge weight of the contact fit (N^2 per unit edge force^2): spreads the load over contacts.
_REG = 1e-3


class ContactGeoms:
    """The body geoms that may touch the floor (feet, and hands, knees or the back in floor
    work) and how to find their lowest point: a sphere's bottom, a capsule's lower cap."""

    def __init__(self, model):
        import mujoco

        self.floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
        self.geoms = np.array([g for g in range(model.ngeom)
                               if g != self.floor and model.geom_bodyid[g] > 0], dtype=int)
        self.bodies = model.geom_bodyid[self.geoms].astype(int)
        self.radius = model.geom_size[self.geoms, 0].copy()
        self.half = np.where(model.geom_type[self.geoms] == int(mujoco.mjtGeom.mjGEOM_CAPSULE),
                             model.geom_size[self.geoms, 1], 0.0)
        self._sign = np.array([-1.0, 1.0])[None, :, None]

    def lowest(self, data, ks=None) -> np.ndarray:
        """(K, 3) lowest surface points of geoms ``ks`` (indices into ``geoms``; default all),
        world metres, at ``data``'s kinematics."""
        ks = slice(None) if ks is None else ks
        g = self.geoms[ks]
        axis = data.geom_xmat[g].reshape(-1, 3, 3)[:, :, 2]  # capsule axis, world
        ends = data.geom_xpos[g][:, None] + self._sign * (self.half[ks][:, None] * axis)[:, None]
        low = ends[np.arange(len(g)), ends[:, :, 2].argmin(axis=1)]
        low[:, 2] -= self.radius[ks]
        return low


def planned_contacts(sim, qpos: np.ndarray, fps: float | None = None):
    """The reference's floor contacts: (ContactGeoms, (T, G) bool near, (T, G, 3) lowest points).

    A geom is a planned contact at a frame when its lowest point is within
    :data:`CONTACT_HEIGHT` x height of the model's floor and (with ``fps``) it moves slower than
    :data:`CONTACT_SPEED` x height per second.
    """
    import mujoco

    model = sim.model()
    data = mujoco.MjData(model)
    cg = ContactGeoms(model)
    T = len(qpos)
    low = np.empty((T, len(cg.geoms), 3))
    for t in range(T):
        data.qpos[:] = qpos[t]
        mujoco.mj_kinematics(model, data)
        low[t] = cg.lowest(data)
    H = sim.height_m
    near = low[:, :, 2] - sim.floor_m <= CONTACT_HEIGHT * H
    if fps is not None and T > 1:
        speed = np.zeros((T, len(cg.geoms)))
        speed[1:] = np.linalg.norm(np.diff(low[:, :, :2], axis=0), axis=2) * fps
        near &= speed <= CONTACT_SPEED * H
    return cg, near, low


def feedforward_torques(sim, qpos: np.ndarray, qvel: np.ndarray, qacc: np.ndarray,
                        fps: float | None = None, *, plan_contacts: bool = True) -> np.ndarray:
    """(T, nv) generalised forces of the reference with its floor contacts.

    The joint entries are the torques that make the reference with the planned contact
    forces (:func:`planned_contacts`); the root's six entries are what those contacts cannot
    supply (world force, N; root-frame torque, N m).

    Parameters
    ----------
    sim : SimHumanoid
    qpos : np.ndarray [shape=(T, nq)]
    qvel, qacc : np.ndarray [shape=(T, nv)]
        From :func:`reference_state`.
    fps : float, optional
        Frame rate, for the contact speeds (default: no speed test).
    plan_contacts : bool
        Spread the root wrench over the reference's contacts (False: the plain inverse
        dynamics with contacts off, the whole root wrench in the root's six entries).
    """
    import mujoco

    model = sim.model()
    data = mujoco.MjData(model)
    T = len(qpos)
    if plan_contacts:
        cg, near, low = planned_contacts(sim, qpos, fps)
    flags = model.opt.disableflags
    model.opt.disableflags = flags | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    out = np.empty_like(qvel)
    try:
        for t in range(T):
            data.qpos[:], data.qvel[:], data.qacc[:] = qpos[t], qvel[t], qacc[t]
            mujoco.mj_inverse(model, data)
            tau = data.qfrc_inverse.copy()
            if plan_contacts:
                ks = np.flatnonzero(near[t])
                if ks.size:
                    tau -= contact_share(model, data, low[t, ks], cg.bodies[ks], tau[:6],
                                         sim.height_m)
            out[t] = tau
    finally:
        model.opt.disableflags = flags
    return out
