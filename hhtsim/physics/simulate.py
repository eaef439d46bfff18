"""Perform a clip on the simulation-ready humanoid: a tracking controller that steps MuJoCo.

Per 2 ms step (implicitfast): the joint torques are the reference's inverse dynamics
(``mj_inverse`` at the reference's pose, velocity and acceleration, contacts off) plus PD
feedback towards the reference (kp from the model, kd as the joints' own damping so that it is
integrated implicitly, plus kd x the reference velocity). The root gets a residual wrench
(residual force control, Yuan & Kitani 2020, "Residual Force Control for Agile Human Behavior
Imitation and Extended Motion Synthesis", NeurIPS): the root's inverse-dynamics wrench plus a
PD on its pose (its position gain growing with the error, :data:`ROOT_STIFFEN`), less what the
floor contacts take; its size is the measure of the non-physical help the clip needs. Every
:data:`FEEDBACK_EVERY` steps:

* the contacts take what they can of that demand (:func:`hhtsim.physics.feedforward.contact_share`:
  forces in friction cones at the geoms the reference has on the floor at that instant and those
  touching it), applied through the leg (and any touching part's) joints instead of the root;
  the PD part less the further the root strays (:data:`SHARE_OFF`);
* the legs carry the root: a standing leg integrates hip and knee target offsets that move the
  root towards the reference's through its foot (:data:`LEG_GAIN`, capped: :data:`LEG_SHIFT_MAX`,
  :data:`LEG_LIFT_MAX`), a leg the reference has down reaches for the floor
  (:data:`LEG_REACH_MAX`), any other leg's offset fades.

Without the residual the character may fall: a fall (the root more than
:data:`FALL_DISTANCE` x height from the reference's, or the trunk or head on the floor) is
recorded with its time and cause, and the state is reset to the reference to go on.

The reference runs between frames by linear interpolation (normalised for the quaternions).
Everything is deterministic: the same input gives the same output bit for bit.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from .._arrays import readonly
from .._progress import progress as _progress
from ..errors import ParameterError
from ..motion.motion import Motion
from .dynamics import GRAVITY
from .feedforward import _ball_adr, contact_share, feedforward_torques, planned_contacts, reference_state
from .simmodel import SimHumanoid

__all__ = ["FALL_DISTANCE", "Simulation", "simulate"]

#: A fall: the root further than this fraction of the height from the reference's root.
FALL_DISTANCE = 0.2
#: Steps between two control updates (the contact share of the root's demand, the legs'
#: offsets).
FEEDBACK_EVERY = 4
#: Which of the root PD's six components are asked of the contacts (all: with the standing
#: legs carrying the root, :data:`LEG_GAIN`, the contacts deliver the horizontal force and the
#: torque too; residual force RMS median 9.8 -> 3.8 % of body weight on the 101 clean clips).
FEEDBACK_AXES = np.ones(6)
#: The PD part of the share falls to 0 as the root's error grows to this fraction of the
#: height (legs that cannot deliver it let the root drift: the residual takes it back).
SHARE_OFF = 0.06
#: The root's position gain grows as 1 + (error / (this x height))^2.
ROOT_STIFFEN = 0.03
#: Share of the root's position error a standing leg takes per control update into its hip
#: and knee targets (integrated: the legs carry the root where the reference's is).
LEG_GAIN = 0.05
#: Per control update, the offset of a leg in the air keeps this share.
LEG_FADE = 0.8
#: Longest horizontal and vertical shifts of the root against a foot the legs take, per
#: height (vertically little: a clip whose feet stand on its floor needs none).
LEG_SHIFT_MAX = 0.02
LEG_LIFT_MAX = 0.003
LEG_REACH_MAX = 0.02
#: Damping of the legs' least squares (m^2).
LEG_DAMPING = 1e-3


@dataclass(frozen=True, eq=False)
class Simulation:
    """A simulated performance of a clip (read-only arrays; T frames, times of the clip).

    Attributes
    ----------
    motion : Motion
        The simulated motion on the clip's skeleton and channels (merged joints and the
        position channels below the root keep the clip's values).
    residual : bool
        Whether the root residual was on.
    residual_force_n : np.ndarray [shape=(T, 3)]
        Root residual force, world frame, N (zeros without the residual).
    residual_torque_nm : np.ndarray [shape=(T, 3)]
        Root residual torque, root frame, N m.
    grf_n : np.ndarray [shape=(T, 2, 3)]
        Ground reaction force on the left and right foot, world frame, N.
    zmp_m : np.ndarray [shape=(T, 2)]
        Where the floor would have to push (contacts + residual), x y metres; NaN airborne.
    zmp_outside_m : np.ndarray [shape=(T,)]
        Its distance outside the support polygon of the floor contacts (0 inside; NaN airborne).
    joint_torque_nm : np.ndarray [shape=(T, B)]
        Torque magnitude at each ball joint (``sim.balls``), N m.
    falls : tuple of (float, str)
        Time (s) and cause of each fall.
    mass_kg : float
    sim : SimHumanoid
    """

    motion: Motion
    residual: bool
    residual_force_n: np.ndarray
    residual_torque_nm: np.ndarray
    grf_n: np.ndarray
    zmp_m: np.ndarray
    zmp_outside_m: np.ndarray
    joint_torque_nm: np.ndarray
    falls: tuple
    mass_kg: float
    sim: SimHumanoid

    def __post_init__(self):
        for k in ("residual_force_n", "residual_torque_nm", "grf_n", "zmp_m", "zmp_outside_m",
                  "joint_torque_nm"):
            object.__setattr__(self, k, readonly(getattr(self, k)))
        object.__setattr__(self, "falls", tuple((float(t), str(c)) for t, c in self.falls))

    @property
    def body_weight_n(self) -> float:
        return self.mass_kg * GRAVITY


def _interp(x: np.ndarray, idx: np.ndarray, w: np.ndarray) -> np.ndarray:
    wb = w.reshape((-1,) + (1,) * (x.ndim - 1))
    return (1 - wb) * x[idx] + wb * x[np.minimum(idx + 1, len(x) - 1)]


def _hull(points: np.ndarray) -> list:
    """Convex hull (counter-clockwise vertices) of a few xy points: Andrew's monotone chain
    (a handful of contacts per frame; cheaper than Qhull's setup)."""
    pts = sorted({(round(float(x), 9), round(float(y), 9)) for x, y in points})
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _support_distance(points: np.ndarray, p: np.ndarray) -> float:
    """Distance (m) of p outside the convex hull of points (xy), 0 inside."""
    hull = np.array(_hull(points))
    if len(hull) == 1:
        return float(np.linalg.norm(p - hull[0]))
    a, b = hull, np.roll(hull, -1, axis=0)
    ab = b - a
    if len(hull) >= 3:
        inside = (ab[:, 0] * (p[1] - a[:, 1]) - ab[:, 1] * (p[0] - a[:, 0])) >= 0
        if inside.all():
            return 0.0
    t = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-30), 0, 1)
    return float(np.linalg.norm(a + t[:, None] * ab - p, axis=1).min())


def simulate(motion: Motion, sim: SimHumanoid, *, residual: bool = True,
             feedforward: bool = True, progress: bool = True) -> Simulation:
    """Perform ``motion`` on ``sim`` with the tracking controller.

    Parameters
    ----------
    motion : Motion
        On the skeleton the model was built for, >= 3 frames.
    sim : SimHumanoid
        From :func:`hhtsim.physics.simmodel.build_sim_model`.
    residual : bool
        Apply the root residual wrench (False: the character must balance on its own; falls
        are recorded and reset).
    feedforward : bool
        Add the reference's inverse dynamics (with its floor contacts) to the PD torques.
    progress : bool

    Returns
    -------
    Simulation
    """
    import mujoco

    if not isinstance(sim, SimHumanoid):
        raise ParameterError(f"simulate needs a SimHumanoid (build_sim_model), got {type(sim).__name__}")
    if not isinstance(motion, Motion):
        raise ParameterError(f"simulate needs a Motion, got {type(motion).__name__}")
    sim.humanoid.check_motion(motion)
    if motion.n_frames < 3:
        raise ParameterError(f"a simulation needs >= 3 frames, the motion has {motion.n_frames}")
    skeleton = motion.skeleton  # the output's (a shipped model's may differ in unused OFFSETs)
    motion = motion.replace(skeleton=sim.skeleton)
    # a private copy: with the residual, the root's damping is the model's (implicit) damping
    model = copy.copy(sim.model())
    model.dof_damping[:6] = sim.kd[:6] if residual else 0.0
    data = mujoco.MjData(model)
    T, fps, dt = motion.n_frames, motion.fps, float(model.opt.timestep)
    qref, vref, aref, starts = reference_state(motion, sim)
    ff = feedforward_torques(sim, qref, vref, aref, fps, plan_contacts=False) \
        if feedforward else np.zeros_like(vref)
    nb = len(sim.balls)
    qa, _ = _ball_adr(model, nb)  # the ball dofs are 6..nv-1, in order
    kp, kd = sim.kp, sim.kd
    kp_b, kd_b = kp[6:], kd[6:]
    frame_step = np.round(np.arange(T) / (fps * dt)).astype(int)
    S = int(frame_step[-1]) + 1
    pos_f = np.minimum(np.arange(S) * dt * fps, T - 1)
    idx = np.minimum(np.floor(pos_f).astype(int), T - 1)
    w = pos_f - idx
    q_steps = _interp(qref, idx, w)
    v_steps = _interp(vref, idx, w)
    f_steps = _interp(ff, idx, w)
    qb_steps = q_steps[:, qa].reshape(S, nb, 4)
    q_steps[:, qa] = (qb_steps / np.linalg.norm(qb_steps, axis=2, keepdims=True)).reshape(S, -1)
    q_steps[:, 3:7] /= np.linalg.norm(q_steps[:, 3:7], axis=1, keepdims=True)
    ctrl_ff = f_steps[:, 6:] + kd_b * v_steps[:, 6:]
    # the root's inverse dynamics (less what the contacts take, each control update) plus
    # kd x v_ref (the -kd x v part is the root's implicit damping)
    root_ff = f_steps[:, :6] + kd[:6] * v_steps[:, :6]
    kp_root = kp[:6].copy()
    kp_root0 = kp[:6].copy()
    stiffen_m = ROOT_STIFFEN * sim.height_m
    err = np.zeros(model.nv)
    share = np.zeros(model.nv)
    share_off_m = SHARE_OFF * sim.height_m
    jacp = np.zeros((3, model.nv))

    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    side_of = np.full(model.ngeom, -1)
    for k, side in enumerate(("left", "right")):
        for n in sim.foot_geoms.get(side, ()):
            side_of[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, n)] = k
    trunk_bodies = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, sim.body_name(j))
                    for j, s in sim.segments.items() if s in ("trunk", "head")}
    trunk_geom = np.isin(model.geom_bodyid, list(trunk_bodies))
    fall_m = FALL_DISTANCE * sim.height_m

    feet = np.flatnonzero(side_of >= 0)
    cg, planned, _ = planned_contacts(sim, qref, fps)
    cgeoms_idx = np.arange(len(cg.geoms))
    k_of_geom = np.full(model.ngeom, -1)
    k_of_geom[cg.geoms] = cgeoms_idx
    plan_frame = np.minimum(np.round(pos_f).astype(int), T - 1)
    legs = _leg_chains(model, sim)
    cside = side_of[cg.geoms]
    leg_off = np.zeros(model.nv - 6)
    leg_shift = np.zeros((len(legs), 3))
    leg_cap_m = (LEG_SHIFT_MAX * sim.height_m, LEG_LIFT_MAX * sim.height_m, LEG_REACH_MAX * sim.height_m)

    def reset(k: int) -> None:
        """Start from the reference at frame k, lifted out of the floor (a sole below it would
        start with a kick of several body weights)."""
        data.qpos[:], data.qvel[:] = qref[k], vref[k]
        leg_off[:] = 0.0
        leg_shift[:] = 0.0
        share[:] = 0.0
        mujoco.mj_kinematics(model, data)
        if feet.size:
            low = float((data.geom_xpos[feet, 2] - model.geom_size[feet, 0]).min())
            data.qpos[2] += max(0.0, sim.floor_m - low)
        data.qacc_warmstart[:] = 0
        mujoco.mj_forward(model, data)

    bad_qacc = int(mujoco.mjtWarning.mjWARN_BADQACC)
    reset(0)
    qpos_out = np.empty((T, model.nq))
    res_out = np.zeros((T, 6))
    grf = np.zeros((T, 2, 3))
    zmp = np.full((T, 2), np.nan)
    zmp_out = np.full(T, np.nan)
    tau_out = np.zeros((T, nb))
    falls = []
    f6 = np.zeros(6)
    rec = 0
    bw = sim.mass_kg * GRAVITY
    every = max(1, S // 50)
    with _progress(f"simulate {T} frames", total=S, unit="step", show=progress) as bar:
        for s in range(S):
            recording = rec < T and s == frame_step[rec]
            if recording and rec > 0 and starts[rec]:
                reset(rec)
            q, v = data.qpos, data.qvel
            # PD errors of every dof in one call: world position and local rotation vectors
            mujoco.mj_differentiatePos(model, err, 1.0, q, q_steps[s])
            control = s % FEEDBACK_EVERY == 0
            if control:
                on = np.flatnonzero(data.contact.geom[: data.ncon] == floor)
                touching = data.contact.geom[on // 2, 1 - on % 2]
                fp = planned[plan_frame[s]]
                low = cg.lowest(data)
                sides_on = side_of[touching]
                reach = []
                for k in range(len(legs)):
                    mine = fp & (cside == k)
                    reach.append(float(low[mine, 2].min()) - sim.floor_m if mine.any() else None)
                _leg_offsets(model, data, legs, [bool((sides_on == k).any()) for k in range(len(legs))],
                             q_steps[s, :3] - q[:3], reach, leg_shift, leg_cap_m, leg_off, jacp)
            data.ctrl[:] = kp_b * (err[6:] + leg_off) + ctrl_ff[s]
            if residual:
                # the root's spring stiffens with its error: soft while the legs carry the root,
                # firm once it strays (a body that cannot follow is held near the reference)
                e2 = (err[0] ** 2 + err[1] ** 2 + err[2] ** 2) / (stiffen_m * stiffen_m)
                kp_root[:3] = kp_root0[:3] * (1.0 + e2)
                if control:
                    share[:] = 0.0
                    # the root's inverse dynamics and (the vertical force of) its PD, as far as
                    # the planned and the touching contacts can push them: joint torques, not
                    # residual; the PD part less the further the root strays (legs that
                    # cannot deliver it let the root drift)
                    cand = fp.copy()
                    kt = k_of_geom[touching]
                    cand[kt[kt >= 0]] = True
                    ks = np.flatnonzero(cand)
                    if ks.size:
                        trust = max(0.0, 1.0 - np.sqrt(err[0] ** 2 + err[1] ** 2 + err[2] ** 2) / share_off_m)
                        w_fb = f_steps[s, :6] + trust * FEEDBACK_AXES * (
                            kp_root * err[:6] + kd[:6] * (v_steps[s, :6] - v[:6]))
                        share[:] = contact_share(model, data, low[ks], cg.bodies[ks], w_fb,
                                                 sim.height_m)
                data.ctrl[:] -= share[6:]
                data.qfrc_applied[:6] = kp_root * err[:6] + root_ff[s] - share[:6]
            if recording:
                qpos_out[rec] = q
                tau_out[rec] = np.linalg.norm(data.ctrl.reshape(nb, 3), axis=1)
                if residual:  # the applied part and the root's damping
                    res_out[rec] = data.qfrc_applied[:6] - kd[:6] * v[:6]
            mujoco.mj_step(model, data)
            if recording:
                _contacts(model, data, floor, side_of, res_out[rec], rec, grf, zmp, zmp_out, f6, bw)
                cause = _fall_cause(model, data, floor, trunk_geom, qpos_out[rec], qref[rec], fall_m)
                if cause and not residual:
                    falls.append((rec / fps, cause))
                    reset(min(rec + 1, T - 1))
                rec += 1
            if data.warning[bad_qacc].number or not np.all(np.isfinite(data.qpos)):
                raise ParameterError(f"the simulation diverged at {s * dt:.3f} s (non-finite state)")
            if (s + 1) % every == 0:
                bar.update(every)
        bar.update(S - (S // every) * every)
    out = _to_motion(motion, sim, qpos_out).replace(skeleton=skeleton)
    return Simulation(motion=out, residual=residual, residual_force_n=res_out[:, :3],
                      residual_torque_nm=res_out[:, 3:], grf_n=grf, zmp_m=zmp,
                      zmp_outside_m=zmp_out, joint_torque_nm=tau_out, falls=tuple(falls),
                      mass_kg=sim.mass_kg, sim=sim)


def _leg_chains(model, sim) -> list:
    """Per side with a foot: (ankle body id, dof addresses of the hip-to-knee chain above it)."""
    import mujoco

    out = []
    for side in ("left", "right"):
        feet = [j for j, seg in sim.segments.items() if seg == f"{side}_foot"]
        if not feet:
            continue
        sk = sim.skeleton
        ankle = min(feet)  # BVH order: the ankle comes before its toe
        dofs = []
        x = int(sk.parents[ankle])
        while x >= 0 and x != sim.root:
            if x in sim.balls and sim.segments.get(x, "").startswith(side):
                k = sim.balls.index(x)
                a = int(model.jnt_dofadr[k + 1])
                dofs += [a, a + 1, a + 2]
            x = int(sk.parents[x])
        if dofs:
            out.append((mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, sim.body_name(ankle)),
                        np.array(sorted(dofs))))
    return out


def _solve_spd3(A: np.ndarray, lam: float, b: np.ndarray) -> np.ndarray:
    """x of (A + lam I) x = b for a 3 x 3 symmetric A (Cramer's rule in floats: a numpy solve
    call costs more than the arithmetic)."""
    a, bb, c = float(A[0, 0]) + lam, float(A[0, 1]), float(A[0, 2])
    d, e, f = float(A[1, 1]) + lam, float(A[1, 2]), float(A[2, 2]) + lam
    c00, c01, c02 = d * f - e * e, c * e - bb * f, bb * e - c * d
    c11, c12, c22 = a * f - c * c, bb * c - a * e, a * d - bb * bb
    det = a * c00 + bb * c01 + c * c02
    x, y, z = float(b[0]), float(b[1]), float(b[2])
    return np.array([c00 * x + c01 * y + c02 * z, c01 * x + c11 * y + c12 * z,
                     c02 * x + c12 * y + c22 * z]) / det


def _leg_offsets(model, data, legs, on, root_err, reach, shift, cap_m, out, jacp) -> None:
    """Update the legs' shifts of the root against the foot (``shift``, (legs, 3), world m) and
    their joint-target offsets (``out``, (nv-6,), rad: damped least squares of the shift on
    the ankle's position Jacobian over the hip-to-knee dofs).

    A leg whose foot touches the floor (``on[k]``) takes :data:`LEG_GAIN` of the root's error
    (``root_err``, world m) into its shift, so that the legs, not the residual, carry the root
    to the reference's through the standing foot; a leg whose foot is planned on the floor but
    does not touch it reaches down by that share of its height above the floor (``reach``, m,
    None when not planned); any other leg's shift fades (:data:`LEG_FADE`). A shift is at most
    ``cap_m`` long: the legs absorb foot-placement errors of a few cm, not a clip lowered into
    the floor or a root that drifts away from its feet (the residual's part).
    """
    import mujoco

    for k, (b, dofs) in enumerate(legs):
        if on[k]:
            shift[k] -= LEG_GAIN * root_err
        elif reach[k] is not None:
            shift[k, 2] -= LEG_GAIN * max(reach[k], 0.0)
        else:
            shift[k] *= LEG_FADE
        n = float(np.linalg.norm(shift[k, :2]))
        if n > cap_m[0]:
            shift[k, :2] *= cap_m[0] / n
        shift[k, 2] = min(max(shift[k, 2], -cap_m[2]), cap_m[1])
        n = float(np.linalg.norm(shift[k]))
        if n < 1e-9:
            out[dofs - 6] = 0.0
            continue
        mujoco.mj_jacBody(model, data, jacp, None, b)
        J = jacp[:, dofs]
        out[dofs - 6] = J.T @ _solve_spd3(J @ J.T, LEG_DAMPING, shift[k])


def _contacts(model, data, floor, side_of, wrench, t, grf, zmp, zmp_out, f6, bw) -> None:
    """Ground reaction per foot and the ZMP of (contacts + residual) at frame t."""
    import mujoco

    n = data.ncon
    if n == 0:
        return
    geom = data.contact.geom
    on_floor = np.flatnonzero((geom[:, 0] == floor) | (geom[:, 1] == floor))
    if not on_floor.size:
        return
    frames = data.contact.frame[on_floor].reshape(-1, 3, 3)
    pos = data.contact.pos[on_floor]
    forces = np.empty((len(on_floor), 3))
    for k, i in enumerate(on_floor):
        mujoco.mj_contactForce(model, data, int(i), f6)
        forces[k] = f6[:3]
    f = np.einsum("kji,kj->ki", frames, forces)  # contact frame (rows) -> world
    g1, g2 = geom[on_floor, 0], geom[on_floor, 1]
    f[g1 != floor] *= -1  # the force acts on geom2: make it the floor's push on the body
    side = side_of[np.where(g1 == floor, g2, g1)]
    for k in (0, 1):
        grf[t, k] = f[side == k].sum(axis=0)
    F = f.sum(axis=0)
    M = np.cross(pos, f).sum(axis=0)
    # the residual acts at the root's origin, its torque in the root's frame
    R = data.xmat[1].reshape(3, 3)
    F_tot = F + wrench[:3]
    M_tot = M + np.cross(data.xpos[1], wrench[:3]) + R @ wrench[3:]
    if F_tot[2] > 0.2 * bw:
        p = np.array([-M_tot[1], M_tot[0]]) / F_tot[2]
        zmp[t] = p
        zmp_out[t] = _support_distance(pos[:, :2], p)


def _fall_cause(model, data, floor, trunk_geom, q, q_ref, fall_m) -> str | None:
    for i in range(data.ncon):
        g1, g2 = int(data.contact.geom[i, 0]), int(data.contact.geom[i, 1])
        if floor in (g1, g2) and trunk_geom[g2 if g1 == floor else g1]:
            return "trunk or head on the floor"
    if np.linalg.norm(q[:3] - q_ref[:3]) > fall_m:
        return f"root more than {fall_m:.2f} m from the reference"
    return None


def _nearest_euler(e: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Of the two Euler triples of each rotation (a, b, c) and (a+180, 180-b, c+180), each angle
    wrapped by 360s, the one nearest the reference's values (degrees, (T, 3))."""
    alt = np.stack([e[:, 0] + 180.0, 180.0 - e[:, 1], e[:, 2] + 180.0], axis=1)
    cands = [x + 360.0 * np.round((ref - x) / 360.0) for x in (e, alt)]
    d = [np.abs(c - ref).sum(axis=1) for c in cands]
    return np.where((d[1] < d[0])[:, None], cands[1], cands[0])


def _to_motion(motion: Motion, sim: SimHumanoid, qpos: np.ndarray) -> Motion:
    """The simulated states as BVH values on the clip's skeleton."""
    from ..motion.kinematics import local_translations
    from ..motion.rotations import euler_to_matrix, matrix_to_euler, quat_to_euler
    from .mjcf import world_rotation

    sk = motion.skeleton
    values = motion.values.copy()
    unit = sk.length_unit_m
    A = world_rotation(sk)
    model = sim.model()
    qa, _ = _ball_adr(model, len(sim.balls))
    for k, j in enumerate(sim.balls):
        wxyz = qpos[:, qa[4 * k: 4 * k + 4]]
        e = quat_to_euler(np.concatenate([wxyz[:, 1:], wxyz[:, :1]], axis=1), sk.rotation_orders[j])
        cols = sk.rotation_columns[j]
        values[:, cols] = _nearest_euler(e, motion.values[:, cols])
    from scipy.spatial.transform import Rotation

    j = sim.root
    quat = qpos[:, 3:7]
    R_world = A.T @ Rotation.from_quat(np.concatenate([quat[:, 1:], quat[:, :1]], axis=1)).as_matrix()
    p_world = (qpos[:, :3] @ A) / unit  # file axes and units
    par = int(sk.parents[j])
    if par >= 0:  # under a placeholder root: back into its frame
        t_par = local_translations(motion)[:, par]
        R_par = euler_to_matrix(motion.values[:, sk.rotation_columns[par]], sk.rotation_orders[par]) \
            if sk.has_rotation[par] else np.broadcast_to(np.eye(3), (motion.n_frames, 3, 3))
        R_world = np.einsum("tba,tbc->tac", R_par, R_world)
        p_world = np.einsum("tba,tb->ta", R_par, p_world - t_par)
    if sk.has_rotation[j]:
        cols = sk.rotation_columns[j]
        values[:, cols] = _nearest_euler(matrix_to_euler(R_world, sk.rotation_orders[j]),
                                         motion.values[:, cols])
    pos_cols = sk.position_columns[j]
    values[:, pos_cols] = p_world if sk.position_replaces_offset[j] else p_world - sk.offsets[j]
    return motion.with_values(values, simulated=True)
