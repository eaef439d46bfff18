"""Repair: footskate cleanup, grounding, self-penetration removal.

Footskate cleanup after Kovar, Schreiner & Gleicher (2002), in the order issue 18 asks for
(:mod:`hhtsim.physics.footlock` has the pieces): the plants are the foot-contact runs of the
quality check (with ``lock_sliding`` also every run of at least 0.1 s with the sole low: a
sliding foot is too fast to count as a contact). First the drift: a smooth horizontal root
offset, fitted by least squares, walks the body back along its plants' slips (with sources,
along the slip beyond theirs), so a drifting body ends where the dance put it. Then the floor
level, read as the gate reads it on the walked-back motion, is restored by a constant root
shift (to the sources' own level; without sources the lowest point is also put on the floor
frame by frame, smoothed). Then each plant is held: the point the foot stands on does not slide
(with sources: slides only as theirs do), its lowest sphere is on the floor (with sources: at
the motion's own sole height, lifted only out of a floor deeper than theirs), and the foot keeps
one world orientation while the input's stays within :data:`~hhtsim.physics.footlock.PIVOT_SPAN_DEG`
of it (rolls and pivots beyond are the dance's). The offsets are released around each plant by a
critically damped spring of half-life :data:`~hhtsim.physics.footlock.RELEASE_HALFLIFE_S`
(inertialization: the foot leaves a plant with the velocity it had in it), and the soft
two-bone IK of :func:`hhtsim.motion.ik.leg_ik` puts ankle and foot there (the root is lowered,
smoothly, where a leg falls short; without sources only by what exceeds 3 cm). A smoothness
guard measures the result (:func:`hhtsim.physics.change.motion_change`): while its peak joint
acceleration or knee angular speed is more than 1.2 times the input's, the release is spread
over longer half-lives (x2, x4), and the smoothest is kept. :mod:`hhtsim.physics.cleanup` runs these steps.

Self-penetration removal runs first (a leg moved off the other leg moves its foot, which the
footskate cleanup then puts back; legs the cleanup's IK crosses again are then turned apart
about their hip-ankle axes, which moves knees and keeps feet): for each frame where an arm or
a leg penetrates another body part deeper than the tolerance, a small optimisation (scipy
L-BFGS-B) over the Euler channels of the offending limb's joints (an arm: shoulder and elbow;
leg against leg: both hips) minimises the squared penetration depth of the frame plus a cost on
the change (1 cm of depth weighs as much as 5 degrees), warm-started from the previous frame;
the changes are blended into the neighbouring frames with 2t^3 - 3t^2 + 1
(:func:`hhtsim.motion.ik.smoothstep_blend`).

The result has the input's skeleton and channel layout; only rotation channels of the legs
and the treated limbs and the moving root's position change.
"""

from __future__ import annotations

import numpy as np

from .._progress import note
from .._progress import progress as _progress
from ..errors import ParameterError
# the kinematic helpers live in hhtsim.motion.ik (retargeting and blending use them too);
# imported here under their old names
from ..motion.ik import euler_near, set_world_rotations, smoothstep_blend, two_bone_ik
from ..motion.kinematics import global_transforms, local_rotations
from ..motion.motion import Motion
from ..motion.rotations import rotation_angles_deg
from .anatomy import anatomy
from .change import motion_change
from .cleanup import BLEND_S, feet_of, hold_plants, plant_turns, shift_root, source_feet, walk_back
from .footlock import runs as _runs
from .mjcf import Humanoid
from .thresholds import Thresholds

__all__ = ["DRIFT_ONLY_MIN_M", "euler_near", "repair", "set_world_rotations", "smoothstep_blend", "two_bone_ik", "upper_body_change_deg"]

SELF_WEIGHT_DEG = 5.0  # 1 cm of penetration costs as much as this change of a channel
SELF_MAX_DEG = 60.0    # a channel moves at most this far
SELF_PASSES = 3        # optimisation passes over the frames still penetrating
#: With one source and feet the relative gate passes, a drift over the source's plants this
#: large (m, for a 1.70 m figure; the most it reaches over the clip) is still walked back, root only.
DRIFT_ONLY_MIN_M = 0.02



def _grounding(motion: Motion, body: Humanoid, report, per_frame: bool = True, level_m: float = 0.0) -> np.ndarray:
    """Values with the root raised or lowered by the clip's floor level as the gate reads it
    (``floor_offset_mm``: where its planted feet stand) less ``level_m`` (the sources' own
    level), a constant that restores a sunk or lifted clip exactly; with ``per_frame`` also so
    that the body's lowest point is on the floor where the body must be supported (floating and
    penetration) and out of the floor elsewhere (in flight only penetration counts), smoothed
    over BLEND_S (a blend of dances standing at different heights)."""
    from scipy.ndimage import uniform_filter1d

    offset_m = float(report.summary.get("floor_offset_mm", 0.0)) / 1000.0
    offset_m = offset_m if np.isfinite(offset_m) else 0.0
    dz = np.full(motion.n_frames, level_m - offset_m)
    if per_frame:
        lowest = np.asarray(report.series["lowest_point_mm"]) / 1000.0 - offset_m
        supported = np.asarray(report.series["supported"], dtype=bool)
        want = np.where(supported, -lowest, np.maximum(-lowest, 0.0))
        width = max(1, round(BLEND_S * motion.fps))
        dz += uniform_filter1d(want, size=2 * width + 1, mode="nearest")
    return shift_root(motion, dz[:, None] * [0.0, 0.0, 1.0])


def _limb_joints(body: Humanoid, an, part_a: str, part_b: str) -> list[int]:
    """Joints to move for a penetrating pair of body parts (e.g. "left_arm", "torso")."""
    def side_part(p):
        s, _, kind = p.partition("_")
        return (s, kind) if kind else (None, p)

    (sa, ka), (sb, kb) = side_part(part_a), side_part(part_b)
    arms = [(s, k) for s, k in ((sa, ka), (sb, kb)) if k in ("arm", "hand") and s in an.arms]
    if arms:
        if len(arms) == 2 and arms[0][0] != arms[1][0]:
            return sorted({an.arms[s].shoulder for s, _ in arms})
        s = arms[0][0]
        arm = an.arms[s]
        sk = body.skeleton
        chain = [arm.shoulder, arm.elbow, arm.hand]
        parent = int(sk.parents[arm.shoulder])
        if parent >= 0 and an.parts[parent][1] == "arm":  # the collar
            chain.insert(0, parent)
        return [j for j in chain if sk.has_rotation[j]]
    legs = [s for s, k in ((sa, ka), (sb, kb)) if k in ("leg", "foot") and s in an.legs]
    if len(set(legs)) == 2:
        return sorted({an.legs[s].hip for s in legs})
    return []


def _self_penetration(motion: Motion, body: Humanoid, th: Thresholds, progress: bool):
    """Values with arms and legs moved out of other body parts; (values, frames treated).

    Passes repeat (up to SELF_PASSES) on the frames still or newly penetrating: a change
    faded into a neighbouring frame can push a fast limb into the body there.
    """
    treated: set[int] = set()
    current = motion
    for k in range(SELF_PASSES):
        values, frames = _self_pass(current, body, th, progress and k == 0)
        if not frames:
            break
        treated |= frames
        current = motion.with_values(values)
    return current.values.copy(), len(treated)


def _self_pass(motion: Motion, body: Humanoid, th: Thresholds, progress: bool):
    """One pass of the self-penetration optimisation: (values, set of frames treated)."""
    import mujoco
    from scipy.optimize import minimize

    from .replay import qpos_from_motion, replay

    sk = motion.skeleton
    an = anatomy(sk)
    model = body.model()
    data = mujoco.MjData(model)
    tol = th.self_penetration_tolerance_m * th.scale(body.height_m)
    rep = replay(motion, body, progress=False)
    c = rep.contacts
    floor = 0
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(model.ngeom)]
    parts = [body.geom_parts.get(n, "torso") for n in names]
    deep = (c.geom1 != floor) & (c.geom2 != floor) & (-c.dist_m > tol)
    per_frame: dict[int, set] = {}
    for t, g1, g2 in zip(c.frame[deep], c.geom1[deep], c.geom2[deep]):
        joints = _limb_joints(body, an, parts[g1], parts[g2])
        if joints:
            per_frame.setdefault(int(t), set()).update(joints)
    values = motion.values.copy()
    if not per_frame:
        return values, set()
    qpos, mpos, mquat = qpos_from_motion(motion, model, body.joint_bodies)
    from .mjcf import joint_names_for
    from .replay import _addresses

    deltas = np.zeros_like(values)
    active = np.zeros(motion.n_frames, dtype=bool)
    lam = (0.01 / SELF_WEIGHT_DEG) ** 2  # per degree^2, against depth in m^2
    warm: dict[tuple, np.ndarray] = {}
    frames = sorted(per_frame)
    with _progress("self-penetration", total=len(frames), unit="frame", show=progress) as bar:
        for t in frames:
            joints = tuple(sorted(per_frame[t]))
            cols = np.concatenate([sk.rotation_columns[j] for j in joints])
            adrs = np.concatenate([_addresses(model, joint_names_for(sk, body.joint_bodies, j)[1])
                                   for j in joints])
            q0 = qpos[t].copy()

            def depth2(x, q0=q0, adrs=adrs, t=t):
                data.qpos[:] = q0
                data.qpos[adrs] = q0[adrs] + np.deg2rad(x)
                if model.nmocap:
                    data.mocap_pos[:] = mpos[t]
                    data.mocap_quat[:] = mquat[t]
                mujoco.mj_kinematics(model, data)
                mujoco.mj_collision(model, data)
                n = data.ncon
                if not n:
                    return 0.0
                g = data.contact.geom
                dist = data.contact.dist
                self_c = (g[:, 0] != floor) & (g[:, 1] != floor) & (dist < 0)
                return float(np.sum(dist[self_c] ** 2))

            def cost(x):
                return depth2(x) + lam * float(np.dot(x, x))

            x0 = warm.get(joints, np.zeros(len(cols)))
            if t - 1 not in per_frame:
                x0 = np.zeros(len(cols))
            res = minimize(cost, x0, method="L-BFGS-B",
                           bounds=[(-SELF_MAX_DEG, SELF_MAX_DEG)] * len(cols),
                           options={"maxiter": 60, "eps": 0.05})
            x = res.x if cost(res.x) < cost(np.zeros(len(cols))) else np.zeros(len(cols))
            warm[joints] = x
            deltas[t, cols] = x
            active[t] = True
            bar.update(1)
    width = max(1, round(0.5 * BLEND_S * motion.fps))
    values += smoothstep_blend(deltas, active, width)
    return values, set(frames)


def _swivel_values(motion: Motion, an, psi_deg: dict, frames: np.ndarray, R_file, p_file) -> np.ndarray:
    """Values with each leg turned by psi_deg[side] (degrees, per frame of ``frames``) about
    its hip-ankle axis: the knee swings, the ankle stays and the foot keeps its orientation."""
    from scipy.spatial.transform import Rotation

    sk = motion.skeleton
    values = motion.values.copy()
    for side, psi in psi_deg.items():
        leg = an.legs[side]
        axis = p_file[frames, leg.ankle] - p_file[frames, leg.hip]
        axis /= np.maximum(np.linalg.norm(axis, axis=1, keepdims=True), 1e-12)
        rot = Rotation.from_rotvec(axis * np.deg2rad(psi)[:, None]).as_matrix()
        hp, ap = int(sk.parents[leg.hip]), int(sk.parents[leg.ankle])
        R_hp = R_file[frames, hp] if hp >= 0 else np.broadcast_to(np.eye(3), rot.shape)
        hip_local = np.einsum("tba,tbc,tcd->tad", R_hp, rot, R_file[frames, leg.hip])
        ankle_local = np.einsum("tba,tcb,tcd->tad", R_file[frames, ap], rot, R_file[frames, leg.ankle])
        for j, local in ((leg.hip, hip_local), (leg.ankle, ankle_local)):
            cols = sk.rotation_columns[j]
            values[np.ix_(frames, cols)] = euler_near(local, sk.rotation_orders[j], values[np.ix_(frames, cols)])
    return values


def _leg_swivel(motion: Motion, body: Humanoid, th: Thresholds, contact: dict,
                skip: np.ndarray | None = None) -> tuple[np.ndarray, int]:
    """Legs that penetrate each other, moved apart: a planted leg turns about its hip-ankle
    axis (the knee swings, the foot stays where the footskate cleanup put it), a free leg
    moves at the hip; frames where ``skip`` (T,) holds are left alone. (values, frames
    treated)."""
    import mujoco
    from scipy.optimize import minimize

    from .replay import qpos_from_motion, replay

    sk = motion.skeleton
    an = anatomy(sk)
    if set(an.legs) != {"left", "right"}:
        return motion.values.copy(), 0
    model = body.model()
    tol = th.self_penetration_tolerance_m * th.scale(body.height_m)
    c = replay(motion, body, progress=False).contacts
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(model.ngeom)]
    parts = [body.geom_parts.get(n, "") for n in names]
    side_of = [p.split("_")[0] if p.endswith(("_leg", "_foot")) else "" for p in parts]
    bad = (-c.dist_m > tol) & np.array([{side_of[a], side_of[b]} == {"left", "right"}
                                        for a, b in zip(c.geom1, c.geom2)], dtype=bool)
    frames = np.unique(c.frame[bad])
    if skip is not None:
        frames = frames[~np.asarray(skip, dtype=bool)[frames]]
    if not frames.size:
        return motion.values.copy(), 0
    R_file, p_file = global_transforms(motion)
    data = mujoco.MjData(model)
    lam = (0.01 / SELF_WEIGHT_DEG) ** 2
    T = motion.n_frames
    psi = {"left": np.zeros(T), "right": np.zeros(T)}
    hip_cols = {s: sk.rotation_columns[an.legs[s].hip] for s in ("left", "right")}
    delta = np.zeros_like(motion.values)
    width = max(1, round(0.5 * BLEND_S * motion.fps))
    # a leg moves at the hip only away from its plants (the fade must not reach a plant)
    from scipy.ndimage import maximum_filter1d

    near_plant = {s: maximum_filter1d(np.asarray(contact.get(s, np.zeros(T, bool))).astype(np.uint8),
                                      size=2 * width + 1).astype(bool) for s in ("left", "right")}

    def values_for(t, x, free):
        t_arr = np.array([t])
        vals = _swivel_values(motion, an, {"left": x[:1], "right": x[1:2]}, t_arr, R_file, p_file)
        k = 2
        for s in free:
            vals[t, hip_cols[s]] += x[k:k + 3]
            k += 3
        return vals

    for t in frames:
        free = [s for s in ("left", "right") if not near_plant[s][t]]

        def cost(x, t=t, free=free):
            vals = values_for(t, x, free)
            q, mp, mq = qpos_from_motion(motion.with_values(vals[t:t + 1]), model, body.joint_bodies)
            data.qpos[:] = q[0]
            if model.nmocap:
                data.mocap_pos[:], data.mocap_quat[:] = mp[0], mq[0]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            d = data.contact.dist[: data.ncon]
            g = data.contact.geom[: data.ncon]
            self_c = (g[:, 0] != 0) & (g[:, 1] != 0) & (d < 0)
            return float(np.sum(d[self_c] ** 2)) + lam * float(np.dot(x, x))

        x0 = np.zeros(2 + 3 * len(free))
        res = minimize(cost, x0, method="L-BFGS-B", bounds=[(-45.0, 45.0)] * len(x0),
                       options={"maxiter": 40, "eps": 0.05})
        if cost(res.x) < cost(x0):
            psi["left"][t], psi["right"][t] = res.x[:2]
            k = 2
            for s in free:
                delta[t, hip_cols[s]] = res.x[k:k + 3]
                k += 3
    active = np.zeros(T, dtype=bool)
    active[frames] = True
    smooth = {k: smoothstep_blend(v, active, width) for k, v in psi.items()}
    touched = np.flatnonzero((np.abs(smooth["left"]) > 1e-9) | (np.abs(smooth["right"]) > 1e-9))
    values = motion.values.copy()
    if touched.size:
        values = _swivel_values(motion, an, {k: v[touched] for k, v in smooth.items()}, touched,
                                R_file, p_file)
    values += smoothstep_blend(delta, active, width)
    return values, int(frames.size)


def _with_support(report, source):
    """``report`` with the ``supported`` series of ``source`` (same frames)."""
    from dataclasses import replace

    return replace(report, series={**report.series, "supported": source.series["supported"]})


def upper_body_change_deg(before: Motion, after: Motion) -> float:
    """RMS over frames and upper-body joints (spine, head, arms) of the angle each joint's
    local rotation changed by, degrees."""
    from ..motion.groups import joint_groups

    sk = before.skeleton
    upper = [sk.index(n) for n in joint_groups(sk)["upper"] if sk.has_rotation[sk.index(n)]]
    if not upper:
        return 0.0
    angles = rotation_angles_deg(local_rotations(before)[:, upper], local_rotations(after)[:, upper])
    return float(np.sqrt(np.mean(angles ** 2)))


#: Metrics of the feet on the floor: with sources, the footskate cleanup and grounding run only
#: when the relative gate fails one of these (what the sources do themselves is no fault).
FOOT_METRIC_PREFIXES = ("skating_", "slide_speed_", "plant_slide_", "skate_ratio", "floor_",
                        "ground_penetration_", "floating_")


def _foot_failures(report) -> list[str]:
    """Names of the failed metrics of ``report`` that the footskate cleanup treats."""
    return [f["metric"] for f in report.failures if f["metric"].startswith(FOOT_METRIC_PREFIXES)]


def _self_failures(report) -> list[str]:
    """Names of the failed self-penetration metrics of ``report`` (what the limb passes treat)."""
    return [f["metric"] for f in report.failures if f["metric"].startswith("self_penetration_")]


def _source_leg_crossings(sources, body: Humanoid, th: Thresholds) -> np.ndarray:
    """(T,) frames where some source has its legs in each other deeper than the tolerance
    (a crossing the dance has is no fault of the repair's leg IK)."""
    import mujoco

    from .replay import replay

    model = body.model()
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(model.ngeom)]
    parts = [body.geom_parts.get(n, "") for n in names]
    side_of = [p.split("_")[0] if p.endswith(("_leg", "_foot")) else "" for p in parts]
    tol = th.self_penetration_tolerance_m * th.scale(body.height_m)
    T = sources[0].n_frames
    out = np.zeros(T, dtype=bool)
    for m in sources:
        c = replay(m, body, progress=False).contacts
        bad = (-c.dist_m > tol) & np.array([{side_of[a], side_of[b]} == {"left", "right"}
                                            for a, b in zip(c.geom1, c.geom2)], dtype=bool)
        out[np.unique(c.frame[bad])] = True
    return out


def repair(motion: Motion, humanoid: Humanoid | None = None, thresholds: Thresholds | None = None,
           *, footskate: bool = True, self_penetration: bool = True, lock_sliding: bool = False,
           dynamics: bool = True, progress: bool = True, sources=None, only_failing: bool = True):
    """Clean up foot skating, ground the plants and push limbs out of the body.

    Parameters
    ----------
    motion : Motion
        At least 3 frames.
    humanoid : Humanoid, optional
        As in :func:`hhtsim.physics.check_motion` (default: a shipped model of the skeleton,
        else one fitted to the motion).
    thresholds : Thresholds, optional
        Contact detection and the self-penetration tolerance.
    footskate : bool
        Lock the plants and ground them (Kovar et al. 2002), only where the gate fails a foot
        metric (:data:`FOOT_METRIC_PREFIXES`; with ``sources`` the relative gate). Without
        sources every plant of a failing clip is cleaned up, and the drift is fitted robustly
        (a slip shared by the plants is drift, one foot's own slide is the dance's): the clip's
        own systematic sliding is then walked back too, which only ``sources`` can tell apart.
        The plants are held only if the gate still fails the feet once the drift is walked back
        and the floor level restored (a drift or a sunk clip is a fault of the root alone); with
        one source a drift its relative gate passes is walked back too, from
        :data:`DRIFT_ONLY_MIN_M` on.
    self_penetration : bool
        Move arms (and legs against legs) out of other body parts: with ``sources`` the
        contacts they do not have, without only when the gate fails a self-penetration metric
        (a clean clip's hands on its hips are the dance's).
    lock_sliding : bool
        Also lock feet that stay low for :data:`~hhtsim.physics.cleanup.PLANT_MIN_S` while
        sliding too fast to count as a contact (a shuffling dance's feet); off by default: the
        large corrections that moves a foot by can cross the legs.
    dynamics : bool
        Run the ``mj_inverse`` pass in the before/after checks.
    progress : bool
    only_failing : bool
        Treat the feet and the self-contacts only where the gate fails them (default; see
        ``footskate`` and ``self_penetration``). False treats them whatever the gate says
        (without sources the clip's own sliding and self-contacts are then changed too).
    sources : sequence of Motion, optional
        The dances ``motion`` was made of, on its skeleton and frames (a blend's aligned
        dances; the original clip of an edited one). Only what the motion gets wrong over them
        is treated: self-penetration by :func:`hhtsim.physics.contacts_pass.separate_limbs`
        (only the contacts the sources do not have; theirs are kept), the footskate cleanup
        and grounding only when the relative gate fails a foot metric, the legs' swivel only
        where no source crosses its legs.
        A clean clip repaired with itself as source, or one the gate passes without, is
        returned unchanged. The before and
        after checks are relative to the sources.

    Returns
    -------
    fixed : Motion
        Same skeleton, channel layout and fps.
    info : dict
        ``before`` and ``after`` summaries, ``plants``, ``root_drop_max_m``,
        ``self_frames_fixed``, ``upper_body_rms_deg``, ``report`` (the QualityReport of the
        repaired motion), ``before_report`` (of the input), ``held`` and ``locked`` (side ->
        [start, end) frame runs: the plants held in position; the frames t held in orientation
        too, from t - 1), ``footlock`` (``drift_m``: how far the drift fit walked the body back by
        the last frame; ``release_halflife_s`` the guard kept, ``rough_ratio`` its larger peak
        ratio, ``locked_share`` of the plants' frame steps), ``displacement`` and
        ``smoothness`` (what the repair changed and whether it made the motion rougher:
        per-joint maximum displacement, the upper body's change relative to the pelvis, peak
        acceleration, jerk and knee angular speed before and after and their ratios; see
        :func:`hhtsim.physics.change.motion_change`), ``plant_turns`` (``before`` and ``after``:
        :func:`~hhtsim.physics.cleanup.plant_turns` of the input and of the output, each on its
        own check), ``footskate`` ("treated", with sources
        the failed foot metrics, or why it was left alone), ``self_penetration`` (likewise); with
        ``sources`` also ``separate``
        (the info of :func:`~hhtsim.physics.contacts_pass.separate_limbs`).
    """
    from .check import check_motion, humanoid_for

    if not isinstance(motion, Motion):
        raise ParameterError(f"repair needs a Motion, got {type(motion).__name__}")
    th = thresholds if thresholds is not None else Thresholds()
    body = humanoid_for(motion, humanoid)
    motion = motion.replace(skeleton=body.skeleton)
    srcs = [m.replace(skeleton=body.skeleton) for m in sources] if sources else None
    before = check_motion(motion, body, th, progress=progress, dynamics=dynamics, sources=srcs)
    fixed, n_self, separate = motion, 0, None
    self_status = "treated" if self_penetration else "not asked"
    treat_self = self_penetration
    if self_penetration and only_failing and not srcs and not _self_failures(before):
        # only what is wrong: without sources the gate is the judge of what the dance may have
        treat_self, self_status = False, "left alone: the gate passes the body's self-contacts"
    if treat_self and srcs:  # only the contacts the sources do not have
        from .contacts_pass import separate_limbs

        if progress:
            note("self-penetration the sources do not have: arms moved out of the body")
        fixed, separate = separate_limbs(motion, body, th, sources=srcs, progress=progress)
        fixed = motion.with_values(fixed.values, repaired=True) if separate["frames_changed"] else motion
        n_self = separate["frames_treated"]
    elif treat_self:  # first, so that the feet the leg changes move are locked after
        values, n_self = _self_penetration(motion, body, th, progress)
        fixed = motion.with_values(values, repaired=True)
    footskate_status = "treated" if footskate else "not asked"
    footskate_asked = footskate
    before_fix = before
    if n_self:  # the feet as the self-penetration pass left them (it may move the legs)
        before_fix = check_motion(fixed, body, th, progress=False, dynamics=False)
        before_fix = before_fix if not dynamics else _with_support(before_fix, before)
    if footskate and (only_failing or srcs):  # only feet the gate fails (with sources: worse than theirs)
        failing = _foot_failures(before)
        if not failing:
            footskate, footskate_status = False, ("left alone: the feet are no worse than the sources'" if srcs
                                                  else "left alone: the gate passes the feet")
        else:
            footskate_status = "treated: " + ", ".join(failing)
    plants, drop, locked, still, guard = 0, np.zeros(motion.n_frames), {}, {}, {}
    if footskate:
        if progress:
            note("grounding and footskate cleanup: root height, plants, leg IK")
        own = source_feet(srcs, body, th) if srcs else None
        # 1. drift first, then the floor level read on the walked-back motion (a drift moves
        # which frames read as planted), then the plants locked
        fixed, drift = walk_back(fixed, body, th, before_fix, feet_of(fixed, body), lock_sliding, own)
        walked = check_motion(fixed, body, th, progress=False, dynamics=False)
        walked = walked if not dynamics else _with_support(walked, before)
        fixed = motion.with_values(_grounding(fixed, body, walked, per_frame=not srcs,
                                              level_m=own["offset_m"] if own else 0.0), repaired=True)
        # only as far as needed: a drift walked back or a floor restored may be all that was
        # wrong (a lowered clip comes back as it was); the plants are held only if the gate
        # still fails the feet
        grounded = check_motion(fixed, body, th, progress=False, dynamics=False, sources=srcs)
        hold = bool(_foot_failures(grounded)) or not only_failing
        if hold:
            labels = check_motion(fixed, body, th, progress=False, dynamics=False)
            values, plants, drop, locked, still, guard = hold_plants(fixed, body, th, labels, feet_of(fixed, body),
                                                                    motion.fps, lock_sliding, own)
            fixed = motion.with_values(values, repaired=True)
        else:
            footskate_status += "; the drift and floor level were all: no plant held"
        guard["drift_m"] = float(np.linalg.norm(drift[-1]))
        if self_penetration and hold:  # legs the IK crossed: swing the knees apart, feet stay
            skip = _source_leg_crossings(srcs, body, th) if srcs else None
            values, n_legs = _leg_swivel(fixed, body, th, locked, skip)
            fixed = motion.with_values(values, repaired=True)
            n_self += n_legs
    elif footskate_asked and srcs and len(srcs) == 1:
        # the feet pass the relative gate, yet the body may have drifted off the source's path
        # by less than a slide it would notice (a short clip): against the clip it was made from
        # the drift is exact, so it is walked back when it comes to DRIFT_ONLY_MIN_M; nothing
        # else moves (a blend of several dances has no one path to hold it to)
        walked, drift = walk_back(fixed, body, th, before_fix, feet_of(fixed, body), lock_sliding,
                                  source_feet(srcs, body, th))
        drift_m = float(np.linalg.norm(drift, axis=1).max())
        if drift_m >= DRIFT_ONLY_MIN_M * th.scale(body.height_m):
            fixed = motion.with_values(walked.values, repaired=True)
            guard = {"drift_m": float(np.linalg.norm(drift[-1]))}
            footskate_status += f"; the drift over the sources' plants walked back ({drift_m:.3f} m at most)"
    after = check_motion(fixed, body, th, progress=progress, dynamics=dynamics, sources=srcs)
    if locked:  # the share of the plants' frame steps held in orientation too
        steps = sum(max(b - a - 1, 0) for m in locked.values() for a, b in _runs(m))
        guard["locked_share"] = sum(int(m.sum()) for m in still.values()) / max(steps, 1)
    info = {
        "before": dict(before.summary), "after": dict(after.summary),
        "plants": plants, "root_drop_max_m": float(drop.max()) if drop.size else 0.0,
        "self_frames_fixed": n_self, "upper_body_rms_deg": upper_body_change_deg(motion, fixed),
        "report": after, "before_report": before,
        "held": {side: _runs(mask) for side, mask in locked.items()},
        "locked": {side: _runs(mask) for side, mask in still.items()}, "footlock": guard,
    }
    info.update(motion_change(motion, fixed))  # displacement, smoothness
    # measured on the output, as on the input: how far the standing feet turn
    info["plant_turns"] = {"before": plant_turns(motion, body, before, th), "after": plant_turns(fixed, body, after, th)}
    if srcs:
        info.update(separate=separate)
    info.update(footskate=footskate_status, self_penetration=self_status)
    return fixed, info
