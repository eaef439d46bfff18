"""Artefacts of the limbs, driven by two-bone IK and calibrated on MuJoCo replays: a hand in
the chest, forearms through each other, a shin through a shin (:mod:`hhtsim.physics.artefacts`
gives their sizes)."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..motion.ik import set_world_rotations, two_bone_ik
from ..motion.kinematics import forward_kinematics, global_transforms, local_rotations
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .anatomy import anatomy
from .mjcf import Humanoid, world_rotation

from .artefacts_base import (
    CALIBRATION_ITERS,
    CALIBRATION_TOL,
    RAMP_S,
    _body,
    _check_motion,
    _common_ancestor,
    _contact_setup,
    _need,
    _number,
    _penetration,
    _smoothstep,
    _to_file,
    _torso_geoms,
    limb_chains,
    part_geoms,
)

__all__ = ["forearms_through_each_other", "hand_into_chest", "shin_through_shin"]

# --------------------------------------------------------------------------------------------
# IK-driven contact artefacts


def _solve(motion: Motion, frames: np.ndarray, targets: dict, bend: dict) -> np.ndarray:
    """(N, C) values of ``frames`` with each chain's end at its target.

    targets : chain (top, mid, end) -> (N, 3) world metres; bend : chain -> (N, 3) world
    direction a straight limb bends away from (the IK's fallback plane).
    """
    sk = motion.skeleton
    sub = motion.with_values(motion.values[frames])
    R, p = global_transforms(sub)
    R_loc = local_rotations(sub)
    R_new = R.copy()
    A = world_rotation(sk)
    for chain, tgt in targets.items():
        top, mid, end = chain
        dR_mid, dR_top = two_bone_ik(p[:, top], p[:, mid], p[:, end], _to_file(sk, tgt), bend[chain] @ A)
        below_top, below_mid = set(sk.descendants(top)), set(sk.descendants(mid))
        for j in below_top:
            if j in below_mid:
                R_new[:, j] = np.einsum("nab,nbc,ncd->nad", dR_top, dR_mid, R[:, j])
            else:
                R_new[:, j] = np.einsum("nab,nbc->nac", dR_top, R[:, j])
    return set_world_rotations(sk, R_new, R_loc, sub.values)


def _window(motion: Motion, duration_s: float, start_s, clearance: np.ndarray | None):
    """(a, b, r): full-depth frames [a, b) and ramp length r frames; the default start is the
    first where the smallest ``clearance`` (T,) over the ramps and the window is largest."""
    T = motion.n_frames
    dur = _number("duration_s", duration_s, positive=True)
    n = max(1, int(round(dur * motion.fps)))
    r = max(1, int(round(RAMP_S * motion.fps)))
    if n + 2 * r > T:
        raise ParameterError(f"duration_s={duration_s} plus the {RAMP_S} s ramps needs {n + 2 * r} frames; "
                             f"the motion has {T}: use a shorter duration_s or a longer clip")
    if start_s is None:
        starts = np.arange(r, T - n - r + 1, max(1, int(round(0.05 * motion.fps))))
        if clearance is None:
            a = int(starts[0])
        else:
            score = [clearance[s - r: s + n + r].min() for s in starts]
            a = int(starts[int(np.argmax(score))])
    else:
        a = int(round(_number("start_s", start_s, nonneg=True) * motion.fps))
        if a < r or a + n + r > T:
            raise ParameterError(f"start_s={start_s} leaves no room for the {RAMP_S} s ramps and "
                                 f"duration_s={duration_s} in a {motion.duration_s:.2f} s clip: "
                                 f"choose start_s in [{r / motion.fps:.2f}, {(T - n - r) / motion.fps:.2f}]")
    return a, a + n, r


def _weights(a: int, b: int, r: int) -> np.ndarray:
    """Blend weights of frames a - r .. b + r - 1: 0 -> 1 over the ramp in, 1 inside, 1 -> 0 out."""
    k = np.arange(1, r + 1) / (r + 1)
    return np.concatenate([_smoothstep(k), np.ones(b - a), _smoothstep(k[::-1])])


def _seg_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ab = b - a
    t = np.clip(np.sum((p - a) * ab, axis=-1) / np.maximum(np.sum(ab * ab, axis=-1), 1e-30), 0, 1)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def _inject(motion: Motion, humanoid: Humanoid, a: int, b: int, r: int, fixed: dict, driven,
            base: np.ndarray, normal: np.ndarray, s0: float, depth: float, bend: dict,
            geoms_a, geoms_b, info: dict) -> Motion:
    """Drive chains to targets and tune the driven chain's target along ``normal`` per frame.

    fixed : chain -> (N, 3) world targets of the window frames a - r .. b + r - 1;
    driven : a chain whose target is ``base + s * normal`` (N, 3), s tuned so that the
    deepest contact between ``geoms_a`` and ``geoms_b`` is ``depth`` in each of [a, b).
    """
    from .replay import replay

    frames = np.arange(a - r, b + r)
    full = np.arange(r, r + b - a)            # window frames inside ``frames``
    w = _weights(a, b, r)[:, None]
    p0 = forward_kinematics(motion.with_values(motion.values[frames]))
    nearest = np.clip(np.arange(len(frames)), full[0], full[-1]) - full[0]

    def attempt(s):
        s_all = s[nearest][:, None]
        targets = {c: p0[:, c[2]] + w * (t - p0[:, c[2]]) for c, t in fixed.items()}
        tgt = base + s_all * normal
        targets[driven] = p0[:, driven[2]] + w * (tgt - p0[:, driven[2]])
        values = _solve(motion, frames, targets, bend)
        sub = motion.with_values(values[full])
        pen = _penetration(replay(sub, humanoid, progress=False).contacts, b - a, geoms_a, geoms_b)
        return values, pen

    # pen falls as s grows: per frame a secant step inside a bracket [too deep, too shallow],
    # bisecting when the secant leaves it (contacts switch between geom pairs, so the depth is
    # only piecewise smooth in s); the best s of every frame is kept
    n = b - a
    s = np.full(n, s0)
    lo, hi = np.full(n, -np.inf), np.full(n, np.inf)
    best_s, best_err = s.copy(), np.full(n, np.inf)
    prev = None
    for _ in range(CALIBRATION_ITERS):
        values, pen = attempt(s)
        err = pen - depth
        better = np.abs(err) < best_err
        best_s[better], best_err[better] = s[better], np.abs(err[better])
        if np.all(best_err <= CALIBRATION_TOL * depth):
            break
        lo = np.where(err > 0, np.maximum(lo, s), lo)
        hi = np.where(err < 0, np.minimum(hi, s), hi)
        slope = np.full(n, -1.0)
        if prev is not None:
            ds = s - prev[0]
            ok = (np.abs(ds) > 1e-7) & (pen > 0) & (prev[1] > 0)
            slope[ok] = np.clip((pen[ok] - prev[1][ok]) / ds[ok], -3.0, -0.1)
        prev = (s.copy(), pen.copy())
        step = np.where(pen > 0, s - err / slope, s - depth)  # no contact: move in by the depth
        inside = (step > lo) & (step < hi)
        both = np.isfinite(lo) & np.isfinite(hi)
        s = np.where(inside | ~both, step, 0.5 * (lo + hi))
        s = np.where(best_err <= CALIBRATION_TOL * depth, best_s, s)
    if not np.array_equal(s, best_s):
        values, pen = attempt(best_s)
    out = motion.values.copy()
    out[frames] = values
    info.update(frames=[int(a - r), int(b + r - 1)], window=[int(a), int(b - 1)],
                depth_mm=1000.0 * depth, measured_max_mm=1000.0 * float(pen.max()),
                measured_min_mm=1000.0 * float(pen.min()))
    return motion.with_values(out, artefact=info)


def _frame_axes(motion: Motion, chains: dict, kind: str, p: np.ndarray):
    """(T, 3) lateral (to the body's left) and forward world directions from the limb tops."""
    lat = p[:, chains[f"left_{kind}"][0]] - p[:, chains[f"right_{kind}"][0]]
    up = np.array([0.0, 0.0, 1.0])
    fwd = _unit(np.cross(lat, up))
    return _unit(lat), fwd


def _chest(motion: Motion, humanoid: Humanoid, chains: dict):
    """The chest capsule: the trunk capsule of the joint the arms branch from. Returns its
    geom id, radius (m) and the replay of ``motion`` (no collisions) it was read from."""
    from .replay import replay

    sk = motion.skeleton
    an = anatomy(sk)
    branch = _common_ancestor(sk, [chains["left_arm"][2], chains["right_arm"][2]])
    m = humanoid.model()
    import mujoco

    main = set(an.main_path)
    torso = set(int(g) for g in _torso_geoms(humanoid))
    body_of = {int(bid): j for j, bid in enumerate(humanoid.body_ids())}
    cands = []
    for g in torso:
        if m.geom_type[g] != mujoco.mjtGeom.mjGEOM_CAPSULE:
            continue
        j = body_of.get(int(m.geom_bodyid[g]))
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g)
        child = name.split(">", 1)[1] if ">" in name else ""
        if j in main and any(sk.joint_names[c] == child for c in main):
            # the branch joint's own trunk capsule first, else the nearest trunk capsule below it
            depth = 0 if j == branch else (1 if j in _ancestors(sk, branch) else 2)
            cands.append((depth, -len(_ancestors(sk, j)), g))
    if not cands:
        raise ParameterError("humanoid: no trunk capsule (part 'torso' on the spine) for the chest")
    g = min(cands)[2]
    rep = replay(motion, humanoid, collisions=False, progress=False)
    return int(g), float(m.geom_size[g, 0]), rep


def _ancestors(sk: Skeleton, j: int) -> set:
    out, x = set(), int(sk.parents[j])
    while x >= 0:
        out.add(x)
        x = int(sk.parents[x])
    return out


def hand_into_chest(motion: Motion, depth_m: float, duration_s: float, start_s: float | None = None,
                    side: str = "right", humanoid: Humanoid | None = None) -> Motion:
    """The hand pushed ``depth_m`` into the chest for ``duration_s``.

    Parameters
    ----------
    motion : Motion
    depth_m : float
        Deepest MuJoCo contact between the side's forearm and hand geoms and the torso geoms, in
        each frame of the window (metres).
    duration_s : float
        The window at full depth; the arm eases in over RAMP_S before it and out after it.
    start_s : float, optional
        Start of the window. Default: the window (with its ramps) in which the wrist stays
        farthest from the chest capsule in the original.
    side : "left" or "right"
    humanoid : Humanoid, optional
        The body the depth is measured on (pass the one the clip is judged with); default
        ``build_model(motion.skeleton, reference=motion)``.

    Returns
    -------
    Motion
        Rotation channels of that arm's shoulder and elbow change in the window and its ramps:
        the wrist goes to a point in front of the chest capsule's midpoint, on the line from
        its axis along the body's forward direction (perpendicular to the axis), the point's
        distance from the axis tuned per frame so that the measured depth is ``depth_m``.
        ``meta["artefact"]`` has the frames and the measured depths (mm).
    """
    depth, body, chains = _contact_setup(motion, depth_m, side, humanoid, "left_arm", "right_arm")
    arm = chains[f"{side}_arm"]
    g, radius, rep = _chest(motion, body, chains)
    mid = rep.geom_xpos[:, g]
    axis = rep.geom_xmat[:, g, :, 2]
    axis = axis * np.sign(axis[:, 2:3] + 1e-12)  # pointing up
    half = body.model().geom_size[g, 1]
    p = forward_kinematics(motion)
    clearance = _seg_dist(p[:, arm[2]], mid - half * axis, mid + half * axis) - radius
    a, b, r = _window(motion, duration_s, start_s, clearance)
    fr = np.arange(a - r, b + r)
    lat, _ = _frame_axes(motion, chains, "arm", p[fr])
    fwd = _unit(np.cross(lat - np.sum(lat * axis[fr], axis=1, keepdims=True) * axis[fr], axis[fr]))
    hand_r = max(float(body.model().geom_size[gg, 0]) for gg in part_geoms(body, [arm[2]])) \
        if len(part_geoms(body, [arm[2]])) else 0.0
    limb = part_geoms(body, [j for j in motion.skeleton.descendants(arm[1])])
    return _inject(motion, body, a, b, r, {}, arm, mid[fr], fwd, radius + hand_r - depth, depth,
                   {arm: -fwd}, limb, _torso_geoms(body),
                   {"kind": "hand_into_chest", "side": side, "depth_m": depth,
                    "duration_s": (b - a) / motion.fps})


def _presolve(motion: Motion, a: int, b: int, r: int, chain, target: np.ndarray, bend) -> Motion:
    """``motion`` with ``chain``'s end eased onto ``target`` (N, 3 world m) over frames a - r ..
    b + r - 1 (the limb the other one is driven into)."""
    frames = np.arange(a - r, b + r)
    p0 = forward_kinematics(motion.with_values(motion.values[frames]))[:, chain[2]]
    w = _weights(a, b, r)[:, None]
    values = motion.values.copy()
    values[frames] = _solve(motion, frames, {chain: p0 + w * (target - p0)}, {chain: bend})
    return motion.with_values(values)


def _onto_axis(p: np.ndarray, chain, frac: float, toward: np.ndarray):
    """A point ``frac`` of the way from the mid joint to the end of ``chain`` (FK rows p,
    (N, J, 3)) and the unit direction from the segment towards ``toward`` (N, 3),
    perpendicular to it."""
    m, e = p[:, chain[1]], p[:, chain[2]]
    d = _unit(e - m)
    base = m + frac * (e - m)
    v = toward - base
    return base, _unit(v - np.sum(v * d, axis=1, keepdims=True) * d)


def forearms_through_each_other(motion: Motion, duration_s: float, depth_m: float = 0.03,
                                start_s: float | None = None, humanoid: Humanoid | None = None) -> Motion:
    """The right wrist pushed ``depth_m`` into the left forearm, in front of the chest.

    Parameters
    ----------
    motion : Motion
    duration_s : float
        The window at full depth (plus RAMP_S ramps on each side).
    depth_m : float
        Deepest MuJoCo contact between the right forearm and hand geoms and the left ones in each
        window frame (metres).
    start_s : float, optional
        Default: the window in which the wrists stay farthest apart in the original.
    humanoid : Humanoid, optional
        The body the depth is measured on (default: built with the clip as reference).

    Returns
    -------
    Motion
        Rotation channels of both shoulders and elbows change: the left wrist goes in front of
        the chest, to the right of its midline; the right wrist onto a point 60 % of the way
        down the left forearm, approaching from the side of the right shoulder, its distance
        from the forearm's axis tuned per frame so that the measured depth is ``depth_m``.
    """
    _check_motion(motion)
    depth = _number("depth_m", depth_m, positive=True)
    body = _body(motion, humanoid)
    chains = limb_chains(motion)
    _need(chains, "left_arm", "right_arm")
    L, R = chains["left_arm"], chains["right_arm"]
    g, radius, rep = _chest(motion, body, chains)
    p = forward_kinematics(motion)
    clearance = np.linalg.norm(p[:, L[2]] - p[:, R[2]], axis=1)
    a, b, r = _window(motion, duration_s, start_s, clearance)
    fr = np.arange(a - r, b + r)
    lat, fwd = _frame_axes(motion, chains, "arm", p[fr])
    H = body.height_m
    front = rep.geom_xpos[fr, g] + fwd * (radius + 0.12 * H)
    crossed = _presolve(motion, a, b, r, L, front - lat * 0.05 * H, -fwd)
    pc = forward_kinematics(crossed.with_values(crossed.values[fr]))
    base, normal = _onto_axis(pc, L, 0.6, pc[:, R[0]])
    geo_l = part_geoms(body, motion.skeleton.descendants(L[1]))
    geo_r = part_geoms(body, motion.skeleton.descendants(R[1]))
    rad = lambda gs: max(float(body.model().geom_size[x, 0]) for x in gs)  # noqa: E731
    return _inject(crossed, body, a, b, r, {}, R, base, normal, rad(geo_l) + rad(geo_r) - depth,
                   depth, {R: -fwd}, geo_r, geo_l,
                   {"kind": "forearms_through_each_other", "depth_m": depth,
                    "duration_s": (b - a) / motion.fps})


def shin_through_shin(motion: Motion, duration_s: float, depth_m: float = 0.03,
                      start_s: float | None = None, side: str = "right",
                      humanoid: Humanoid | None = None) -> Motion:
    """One lower leg pushed ``depth_m`` into the other shin from the front.

    Parameters
    ----------
    motion : Motion
    duration_s : float
        The window at full depth (plus RAMP_S ramps on each side).
    depth_m : float
        Deepest MuJoCo contact between the moving leg's shin and foot geoms and the other leg's
        shin geoms (knee to ankle) in each window frame (metres).
    start_s : float, optional
        Default: the window in which the ankles stay farthest apart in the original.
    side : "left" or "right"
        The leg that moves; the other keeps its pose.
    humanoid : Humanoid, optional

    Returns
    -------
    Motion
        Rotation channels of that leg's hip and knee change: its ankle goes onto a point half
        way up the other shin, approaching from the body's front, its distance from that shin's
        axis tuned per frame so that the measured depth is ``depth_m`` (the foot turns with the
        shin).
    """
    depth, body, chains = _contact_setup(motion, depth_m, side, humanoid, "left_leg", "right_leg")
    other = "left" if side == "right" else "right"
    D, S = chains[f"{side}_leg"], chains[f"{other}_leg"]
    p = forward_kinematics(motion)
    clearance = np.linalg.norm(p[:, D[2]] - p[:, S[2]], axis=1)
    a, b, r = _window(motion, duration_s, start_s, clearance)
    fr = np.arange(a - r, b + r)
    lat, fwd = _frame_axes(motion, chains, "leg", p[fr])
    base, normal = _onto_axis(p[fr], S, 0.5, p[fr, S[1]] + fwd * body.height_m)
    sk = motion.skeleton
    geo_d = part_geoms(body, sk.descendants(D[1]))
    geo_s = part_geoms(body, sorted(set(sk.descendants(S[1])) - set(sk.descendants(S[2]))))
    rad = lambda gs: max(float(body.model().geom_size[x, 0]) for x in gs)  # noqa: E731
    return _inject(motion, body, a, b, r, {}, D, base, normal, rad(geo_d) + rad(geo_s) - depth, depth,
                   {D: fwd}, geo_d, geo_s,
                   {"kind": "shin_through_shin", "side": side, "depth_m": depth,
                    "duration_s": (b - a) / motion.fps})
