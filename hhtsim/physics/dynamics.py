"""The root wrench a motion needs: ``mj_inverse`` with contacts disabled.

Inverse dynamics needs velocities and accelerations, and raw BVH Euler channels jump (+-360
wraps, same-rotation flips), so the dynamics run on a twin of the humanoid in which each
joint's hinges are one ball joint (the same bodies, masses and frames; a sign-continuous
quaternion per joint). Velocities are finite differences of the poses (as
``mj_differentiatePos`` defines them: world linear and local angular velocity of a free joint,
local angular velocity of a ball joint), low-passed with a zero-phase Butterworth filter;
accelerations are their differences. With contacts disabled, ``qfrc_inverse`` at the root's free
joint is the external wrench the floor would have to supply.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

import numpy as np

from .._arrays import readonly
from .._progress import progress as _progress
from ..errors import ParameterError
from ..motion.motion import Motion
from .mjcf import _MODELS, Humanoid, joint_plan

__all__ = ["RootWrench", "ball_twin_xml", "finite_velocities", "root_wrench"]

GRAVITY = 9.81


@dataclass(frozen=True, eq=False)
class RootWrench:
    """External wrench on the body root, per frame (read-only arrays).

    Attributes
    ----------
    force_n : np.ndarray [shape=(T, 3)]
        World frame, newtons (what the floor must push with: +Z holds the body up).
    torque_nm : np.ndarray [shape=(T, 3)]
        About the root body's origin, in the root's frame.
    mass_kg : float
        Mass of the bodies the root carries.
    root : str
        Body name of that root.
    """

    force_n: np.ndarray
    torque_nm: np.ndarray
    mass_kg: float
    root: str

    @property
    def force_bw(self) -> np.ndarray:
        """(T, 3) force in body weights."""
        return self.force_n / (self.mass_kg * GRAVITY)


def ball_twin_xml(humanoid: Humanoid) -> str:
    """The humanoid's MJCF with each body's hinges replaced by one ball joint."""
    root = ET.fromstring(humanoid.xml)
    for body in root.iter("body"):
        joints = [j for j in body.findall("joint") if j.get("type") == "hinge"]
        if not joints:
            continue
        idx = list(body).index(joints[0])
        for j in joints:
            body.remove(j)
        ball = ET.Element("joint", name=f"{body.get('name')}:ball", type="ball")
        body.insert(idx, ball)
    return ET.tostring(root, encoding="unicode")


def _ball_qpos(motion: Motion, humanoid: Humanoid, model):
    """qpos of the ball twin: free roots as in replay, ball joints = local quaternions."""
    import mujoco

    from ..motion.rotations import quat_continuous
    from .replay import qpos_from_motion

    sk = motion.skeleton
    plan = joint_plan(sk)
    T = motion.n_frames
    # free joints and slides are identical in both models
    q_hinge, mpos, mquat = qpos_from_motion(motion, humanoid.model(), humanoid.joint_bodies, plan)
    q = np.broadcast_to(model.qpos0, (T, model.nq)).copy()
    m0 = humanoid.model()
    for jid in range(m0.njnt):
        if m0.jnt_type[jid] == mujoco.mjtJoint.mjJNT_HINGE:
            continue
        name = mujoco.mj_id2name(m0, mujoco.mjtObj.mjOBJ_JOINT, jid)
        a0 = int(m0.jnt_qposadr[jid])
        j2 = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        a1 = int(model.jnt_qposadr[j2])
        kind = int(m0.jnt_type[jid])
        n = 7 if kind == int(mujoco.mjtJoint.mjJNT_FREE) else 4 if kind == int(mujoco.mjtJoint.mjJNT_BALL) else 1
        q[:, a1: a1 + n] = q_hinge[:, a0: a0 + n]
    for j in plan.hinges:
        name = f"{humanoid.joint_bodies[j]}:ball"
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
        adr = int(model.jnt_qposadr[jid])
        wxyz = euler_quat_wxyz(motion.values[:, sk.rotation_columns[j]], sk.rotation_orders[j])
        xyzw = quat_continuous(np.concatenate([wxyz[:, 1:], wxyz[:, :1]], axis=1))
        q[:, adr: adr + 4] = np.concatenate([xyzw[:, 3:], xyzw[:, :3]], axis=1)
    return q, mpos, mquat


def euler_quat_wxyz(euler_deg: np.ndarray, order: str) -> np.ndarray:
    """(T, 4) w-first quaternions of intrinsic Euler angles (degrees, channel order): the
    product of the three axis rotations in channel order (what MuJoCo's hinges compose to).
    Pure numpy, so a long clip costs microseconds per joint."""
    half = np.deg2rad(euler_deg) * 0.5
    q = np.zeros((len(half), 4))
    q[:, 0] = 1.0
    for k, axis in enumerate(order):
        c, s = np.cos(half[:, k]), np.sin(half[:, k])
        a = "XYZ".index(axis) + 1
        w, v = q[:, 0].copy(), q[:, 1:].copy()
        # q * (c, s e_a): w' = w c - s v_a ; v' = c v + s w e_a + s (v x e_a)
        q[:, 0] = w * c - s * v[:, a - 1]
        nv = c[:, None] * v
        nv[:, a - 1] += s * w
        e = np.zeros(3)
        e[a - 1] = 1.0
        nv += s[:, None] * np.cross(v, e)
        q[:, 1:] = nv
    return q


def _quat_delta_rotvec(q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
    """Rotation vector of q0^-1 q1 (w-first quaternions, (N, 4)), in q0's frame."""
    from scipy.spatial.transform import Rotation

    r0 = Rotation.from_quat(np.concatenate([q0[:, 1:], q0[:, :1]], axis=1))
    r1 = Rotation.from_quat(np.concatenate([q1[:, 1:], q1[:, :1]], axis=1))
    return (r0.inv() * r1).as_rotvec()


def finite_velocities(model, qpos: np.ndarray, fps: float) -> np.ndarray:
    """(T - 1, nv) velocities between consecutive frames, as ``mj_differentiatePos`` gives them."""
    import mujoco

    T = len(qpos)
    v = np.zeros((max(T - 1, 0), model.nv))
    if T < 2:
        return v
    for jid in range(model.njnt):
        qa, va = int(model.jnt_qposadr[jid]), int(model.jnt_dofadr[jid])
        kind = model.jnt_type[jid]
        if kind == mujoco.mjtJoint.mjJNT_FREE:
            v[:, va: va + 3] = np.diff(qpos[:, qa: qa + 3], axis=0) * fps
            v[:, va + 3: va + 6] = _quat_delta_rotvec(qpos[:-1, qa + 3: qa + 7], qpos[1:, qa + 3: qa + 7]) * fps
        elif kind == mujoco.mjtJoint.mjJNT_BALL:
            v[:, va: va + 3] = _quat_delta_rotvec(qpos[:-1, qa: qa + 4], qpos[1:, qa: qa + 4]) * fps
        else:
            v[:, va] = np.diff(qpos[:, qa]) * fps
    return v


def velocities_accelerations(model, qpos: np.ndarray, fps: float, cutoff_hz: float):
    """(T, nv) velocities and (T, nv) accelerations at the frames of ``qpos`` (T >= 3): the
    low-passed finite differences, averaged to the frames, and their differences."""
    v_mid = _lowpass(finite_velocities(model, qpos, fps), fps, cutoff_hz)
    T = len(qpos)
    qvel = np.empty((T, model.nv))
    qvel[1:-1] = 0.5 * (v_mid[1:] + v_mid[:-1])
    qvel[0], qvel[-1] = v_mid[0], v_mid[-1]
    qacc = np.empty((T, model.nv))
    qacc[1:-1] = np.diff(v_mid, axis=0) * fps
    qacc[0], qacc[-1] = qacc[1], qacc[-2]
    return qvel, qacc


def _lowpass(x: np.ndarray, fps: float, cutoff_hz: float) -> np.ndarray:
    from scipy.signal import butter, filtfilt

    wn = cutoff_hz / (0.5 * fps)
    if wn >= 0.95 or len(x) <= 9:
        return x
    b, a = butter(2, wn)
    return filtfilt(b, a, x, axis=0)


def root_wrench(motion: Motion, humanoid: Humanoid, *, cutoff_hz: float = 6.0,
                progress: bool = True) -> RootWrench:
    """The external wrench on the body root each frame needs (``mj_inverse``, no contacts).

    Parameters
    ----------
    motion : Motion
        On the humanoid's skeleton, at least 3 frames.
    humanoid : Humanoid
    cutoff_hz : float
        Low-pass cutoff for the velocities (Hz); at or above 0.95 x Nyquist no filter is used.
    progress : bool

    Returns
    -------
    RootWrench
    """
    import mujoco

    humanoid.check_motion(motion)
    if motion.n_frames < 3:
        raise ParameterError(f"inverse dynamics needs >= 3 frames, the motion has {motion.n_frames}")
    motion = motion.replace(skeleton=humanoid.skeleton)
    model = _twin_model(humanoid)
    qpos, mpos, mquat = _ball_qpos(motion, humanoid, model)
    qvel, qacc = velocities_accelerations(model, qpos, motion.fps, cutoff_hz)
    T = motion.n_frames

    sk = motion.skeleton
    plan = joint_plan(sk)
    from .anatomy import anatomy

    pelvis = anatomy(sk).pelvis
    roots = [j for j in plan.free if pelvis in sk.descendants(j)] or list(plan.free)
    if not roots:
        raise ParameterError("the skeleton has no moving root (no position channels at a root); "
                             "inverse dynamics needs one")
    body = humanoid.joint_bodies[roots[0]]
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
    dof = int(model.jnt_dofadr[model.body_jntadr[bid]])
    subtree = [b for b in range(model.nbody) if _is_below(model, b, bid)]
    mass = float(model.body_mass[subtree].sum())

    data = mujoco.MjData(model)
    out = np.empty((T, 6))
    step = max(1, T // 20)
    with _progress("inverse dynamics", total=T, unit="frame", show=progress) as bar:
        for t in range(T):
            data.qpos[:] = qpos[t]
            data.qvel[:] = qvel[t]
            data.qacc[:] = qacc[t]
            if model.nmocap:
                data.mocap_pos[:] = mpos[t]
                data.mocap_quat[:] = mquat[t]
            mujoco.mj_inverse(model, data)
            out[t] = data.qfrc_inverse[dof: dof + 6]
            if (t + 1) % step == 0:
                bar.update(step)
        bar.update(T - (T // step) * step)
    return RootWrench(force_n=readonly(out[:, :3]), torque_nm=readonly(out[:, 3:]), mass_kg=mass,
                      root=body)


def _is_below(model, b: int, top: int) -> bool:
    while b > 0:
        if b == top:
            return True
        b = int(model.body_parentid[b])
    return top == 0


def _twin_model(humanoid: Humanoid):
    import mujoco

    key = "twin:" + humanoid.sha256
    m = _MODELS.get(key)
    if m is None:
        m = mujoco.MjModel.from_xml_string(ball_twin_xml(humanoid))
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        _MODELS[key] = m
    return m

