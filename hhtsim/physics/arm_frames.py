"""The arm pass's per-frame work (:mod:`hhtsim.physics.contacts_pass`): one MuJoCo scene posed
frame by frame, the cost of a change of an arm's Euler channels at one frame (the squared depth
past what the sources excuse, the contact lost that they have, the size of the change), its
L-BFGS-B minimisation swept forward and backward over an event's frames, and the frames still
penetrating after a pass."""

from __future__ import annotations

import numpy as np

from .._progress import progress as _progress
from ..motion.motion import Motion
from .humanoid import Humanoid
from .selfpen import TOUCH_RATIO

#: 1 cm of added depth costs as much as this change of one channel (degrees).
WEIGHT_DEG = 20.0
#: Losing 1 cm of a contact the sources have costs as much as this (degrees).
KEEP_WEIGHT_DEG = 10.0
#: A channel moves at most this far (degrees).
MAX_DEG = 60.0


class _Scene:
    """One MuJoCo model and data for the per-frame costs, with the geom -> BVH joint map."""

    def __init__(self, motion: Motion, body: Humanoid):
        import mujoco

        from .replay import qpos_from_motion

        self.mujoco = mujoco
        self.model = body.model()
        self.data = mujoco.MjData(self.model)
        m = self.model
        body_joint = np.full(m.nbody, -1)
        body_joint[body.body_ids()] = np.arange(motion.skeleton.n_joints)
        self.geom_joint = body_joint[m.geom_bodyid]
        self.floor = np.array([m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE for g in range(m.ngeom)])
        self.radius = m.geom_size[:, 0].copy()
        self.qpos, self.mpos, self.mquat = qpos_from_motion(motion, m, body.joint_bodies)

    def contacts(self, t: int, adrs=None, dq=None):
        """(joint a, joint b, depth m, min radius m) of the self-contacts at frame t, with
        ``dq`` (radians) added at qpos addresses ``adrs``."""
        mj, m, d = self.mujoco, self.model, self.data
        d.qpos[:] = self.qpos[t]
        if adrs is not None:
            d.qpos[adrs] += dq
        if m.nmocap:
            d.mocap_pos[:] = self.mpos[t]
            d.mocap_quat[:] = self.mquat[t]
        mj.mj_kinematics(m, d)
        mj.mj_collision(m, d)
        n = d.ncon
        g = d.contact.geom[:n]
        dist = d.contact.dist[:n]
        keep = ~self.floor[g[:, 0]] & ~self.floor[g[:, 1]] & (dist < 0)
        g = g[keep]
        ja, jb = self.geom_joint[g[:, 0]], self.geom_joint[g[:, 1]]
        return (np.minimum(ja, jb), np.maximum(ja, jb), -dist[keep],
                np.minimum(self.radius[g[:, 0]], self.radius[g[:, 1]]))


def _allowed(lookup: dict, relative: bool, key, t: int, radius_m: float) -> float:
    """Depth (metres) the pair ``key`` may reach at frame t for free: what the sources excuse
    there, or without sources a touch (TOUCH_RATIO x the smaller radius)."""
    if not relative:
        return TOUCH_RATIO * radius_m
    ex = lookup["excused"].get(key)
    return float(ex[t]) if ex is not None else 0.0


def _excess(scene: _Scene, t: int, moved: set, lookup: dict, relative: bool, held0: dict,
            adrs=None, dq=None) -> tuple[float, float, dict]:
    """At frame t: (sum over the moved arm's body pairs of the squared depth past what is
    allowed; sum of the squared depth lost of the contacts to keep ``held0``; pair -> (deepest
    depth, allowed depth), metres)."""
    lo, hi, depth, rad = scene.contacts(t, adrs, dq)
    per: dict = {}
    for a, b, d, r in zip(lo.tolist(), hi.tolist(), depth.tolist(), rad.tolist()):
        if a not in moved and b not in moved:
            continue
        key = (a, b)
        if d > per.get(key, (0.0, r))[0]:
            per[key] = (d, r)
    per = {k: (d, _allowed(lookup, relative, k, t, r)) for k, (d, r) in per.items()}
    bad = sum(max(d - allow, 0.0) ** 2 for d, allow in per.values())
    lost = sum(max(d0 - per.get(k, (0.0, 0.0))[0], 0.0) ** 2 for k, d0 in held0.items())
    return bad, lost, per


def _frame_cost(scene: _Scene, t: int, moved: set, lookup: dict, relative: bool, adrs, lam: float,
                keep_w: float):
    """The cost of a change x (degrees, one per qpos address in ``adrs``) at frame t: squared
    depth past what is allowed, plus keep_w x squared depth lost of the contacts the sources
    have there (and the motion too: hands stay on the hips), plus lam x |x|^2."""
    _, _, per0 = _excess(scene, t, moved, lookup, relative, {})
    held0 = {}
    if relative:
        for key, (d, _) in per0.items():
            h = lookup["held"].get(key)
            if h is not None and h[t] > 0:
                held0[key] = min(d, float(h[t]))

    def cost(x):
        bad, lost, _ = _excess(scene, t, moved, lookup, relative, held0, adrs, np.deg2rad(x))
        return bad + keep_w * lost + lam * float(np.dot(x, x))

    return cost


def _per_frame(motion: Motion, body: Humanoid, chains: dict, cols: dict, todo: dict, lookup: dict,
               relative: bool, tol: float, progress: bool) -> dict:
    """side -> ((T, C) per-frame change in degrees, (T,) frames solved); ``tol`` (metres):
    a frame left deeper than this past what is allowed is solved again backwards."""
    from scipy.optimize import minimize

    from .mjcf import joint_names_for
    from .replay import _addresses

    sk = motion.skeleton
    scene = _Scene(motion, body)
    T = motion.n_frames
    lam = (0.01 / WEIGHT_DEG) ** 2          # per degree^2, against depth in m^2
    keep_w = (WEIGHT_DEG / KEEP_WEIGHT_DEG) ** 2  # lost depth weighs KEEP/WEIGHT times more
    tol2 = tol ** 2
    out = {}
    total = int(sum(a.sum() for a in todo.values()))
    with _progress("arm contacts", total=total, unit="frame", show=progress) as bar:
        for s, chain in chains.items():
            on = todo[s]
            x_all = np.zeros((T, len(cols[s])))
            solved = np.zeros(T, dtype=bool)
            if not on.any():
                out[s] = (x_all, solved)
                continue
            moved = set()
            for j in chain:
                moved |= set(sk.descendants(j))
            adrs = np.concatenate([_addresses(scene.model, joint_names_for(sk, body.joint_bodies, j)[1])
                                   for j in chain])
            bounds = [(-MAX_DEG, MAX_DEG)] * len(adrs)
            zero = np.zeros(len(adrs))
            costs, best = {}, np.full(T, np.inf)
            prev = None
            for t in np.flatnonzero(on):  # forward, warm-started from the previous frame
                t = int(t)
                costs[t] = cost = _frame_cost(scene, t, moved, lookup, relative, adrs, lam, keep_w)
                c0 = cost(zero)
                best[t] = c0
                if c0 > 0:
                    x0 = prev if prev is not None and on[t - 1] else zero
                    res = minimize(cost, x0, method="L-BFGS-B", bounds=bounds,
                                   options={"maxiter": 100, "eps": 0.5})
                    if res.fun < c0:
                        x_all[t], best[t] = res.x, res.fun
                    solved[t] = True
                prev = x_all[t]
                bar.update(1)
            # backward, from the next frame's optimum where a frame is left deep: a limb that
            # enters the body fast is deepest at the event's first frames, where the forward
            # sweep starts from no change and stops in a local minimum
            for t in np.flatnonzero(on)[::-1]:
                t = int(t)
                if t + 1 >= T or not on[t + 1] or best[t] <= lam * float(np.dot(x_all[t], x_all[t])) + tol2:
                    continue
                res = minimize(costs[t], x_all[t + 1], method="L-BFGS-B", bounds=bounds,
                               options={"maxiter": 100, "eps": 0.5})
                if res.fun < best[t]:
                    x_all[t], best[t] = res.x, res.fun
                    solved[t] = True
            out[s] = (x_all, solved)
    return out


def _still_penetrating(motion: Motion, body: Humanoid, chains: dict, active: dict, lookup: dict,
                       relative: bool, tol: float, *, reach_s: float) -> dict:
    """side -> (T,) frames (in or near the side's events) where the arm still goes deeper than
    ``tol`` past what is excused."""
    sk = motion.skeleton
    scene = _Scene(motion, body)
    T = motion.n_frames
    out = {}
    for s, chain in chains.items():
        moved = set()
        for j in chain:
            moved |= set(sk.descendants(j))
        near = active[s].copy()
        if near.any():  # the fades reach past the events (reach_s): look there too
            from scipy.ndimage import maximum_filter1d

            w = int(round(reach_s * motion.fps))
            near = maximum_filter1d(near.astype(np.uint8), size=2 * w + 1).astype(bool)
        bad = np.zeros(T, dtype=bool)
        for t in np.flatnonzero(near):
            _, _, per = _excess(scene, int(t), moved, lookup, relative, {})
            for d, allow in per.values():
                if d - allow > tol:
                    bad[t] = True
                    break
        out[s] = bad
    return out
