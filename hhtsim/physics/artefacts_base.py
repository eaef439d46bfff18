"""What the artefact injectors of :mod:`hhtsim.physics.artefacts` share: their sizes and
tolerances, argument checks, moving a body in world metres, the limb chains of a skeleton, the
geoms of a body part, and the penetration depth MuJoCo measures between two parts."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import global_transforms, local_translations
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .anatomy import anatomy
from .mjcf import Humanoid, build_model, world_rotation

__all__ = ["CALIBRATION_TOL", "RAMP_S", "limb_chains", "limb_penetration", "part_geoms"]

RAMP_S = 0.1             # contact artefacts ease in and out over this many seconds
CALIBRATION_TOL = 0.04   # relative depth error the per-frame calibration stops at
CALIBRATION_ITERS = 14
PLANT_HEIGHT_M = 0.025   # a foot point within this of its 5th-percentile height is low...
PLANT_SPEED_M_S = 0.2    # ...and planted when it also moves slower than this horizontally


# --------------------------------------------------------------------------------------------
# small helpers


def _contact_setup(motion, depth_m, side, humanoid, *limbs):
    """The checked depth (m), the body and the limb chains of a contact artefact."""
    _check_motion(motion)
    depth = _number("depth_m", depth_m, positive=True)
    if side not in ("left", "right"):
        raise ParameterError(f"side={side!r} must be 'left' or 'right'")
    body = _body(motion, humanoid)
    chains = limb_chains(motion)
    _need(chains, *limbs)
    return depth, body, chains


def _check_motion(motion) -> None:
    if not isinstance(motion, Motion):
        raise ParameterError(f"motion must be a Motion, got {type(motion).__name__}")


def _number(name: str, value, *, positive: bool = False, nonneg: bool = False) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}={value!r} must be a number") from None
    if not np.isfinite(v) or (positive and v <= 0) or (nonneg and v < 0):
        need = "> 0" if positive else ">= 0" if nonneg else "finite"
        raise ParameterError(f"{name}={value!r} must be a finite number {need}")
    return v


def _to_file(sk: Skeleton, world_m: np.ndarray) -> np.ndarray:
    """World vectors (..., 3) in metres, Z up -> file axes and units."""
    return (world_m @ world_rotation(sk)) / sk.length_unit_m


def _translate(motion: Motion, d_world_m: np.ndarray) -> np.ndarray:
    """Values with the whole body moved by ``d_world_m`` (T, 3) metres (world axes).

    The roots' position channels take the displacement (in the file's axes and units); a
    root without them moves its children that carry position channels (in the root's frame).
    Adding to a position channel adds to the joint's local translation whether the channel
    replaces OFFSET (Bandai) or adds to it, so both conventions move by the same amount.
    """
    sk = motion.skeleton
    d_file = _to_file(sk, d_world_m)
    values = motion.values.copy()
    moved = False
    R = None
    for r in sk.roots:
        if sk.has_position[r]:
            values[:, sk.position_columns[r]] += d_file
            moved = True
            continue
        for c in sk.children[r]:
            if sk.has_position[c]:
                if R is None:
                    R = global_transforms(motion)[0]
                values[:, sk.position_columns[c]] += np.einsum("tba,tb->ta", R[:, r], d_file)
                moved = True
    if not moved:
        raise ParameterError("motion: the root has no position channels (an in-place clip), so the "
                             "body cannot be moved; use a clip exported with root translation")
    return values


def _smoothstep(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def _common_ancestor(sk: Skeleton, joints) -> int:
    paths = []
    for j in joints:
        p = []
        while j >= 0:
            p.append(int(j))
            j = int(sk.parents[j])
        paths.append(p[::-1])
    out = paths[0][0]
    for k in range(min(len(p) for p in paths)):
        if all(p[k] == paths[0][k] for p in paths):
            out = paths[0][k]
    return out


def limb_chains(motion: Motion) -> dict:
    """The two-bone chains of the limbs: ``{"left_arm": (shoulder, elbow, wrist), "left_leg":
    (hip, knee, ankle), ...}`` (joint indices; sides that exist).

    The wrists and ankles are :func:`hhtsim.physics.anatomy.anatomy`'s; the elbow (knee) is the
    nearest ancestor of the wrist (ankle) at least a quarter of the limb's length away along
    the chain, the shoulder (hip) the same above the elbow (knee). The limb's length is
    measured from the branch point of the two limbs (bone lengths: the median length of each
    joint's local translation, so rigs whose position channels replace OFFSET count as posed),
    which skips twist and helper bones and ignores a far-away root OFFSET.
    """
    sk = motion.skeleton
    an = anatomy(sk)
    bone = np.median(np.linalg.norm(local_translations(motion), axis=2), axis=0)  # (J,) units
    out = {}
    for kind, ends in (("arm", an.hands), ("leg", {s: g.ankle for s, g in an.legs.items()})):
        if not ends:
            continue
        branch = _common_ancestor(sk, list(ends.values())) if len(ends) > 1 else sk.roots[0]
        for side, end in ends.items():
            chain, j = [], end
            while j >= 0 and j != branch:
                chain.append(j)
                j = int(sk.parents[j])
            length = float(sum(bone[c] for c in chain))

            def up(start, _length=length):
                j, run = start, 0.0
                while sk.parents[j] >= 0 and j != branch:
                    run += bone[j]
                    j = int(sk.parents[j])
                    if run >= 0.25 * _length:
                        return j
                return j

            mid = up(end)
            top = up(mid)
            if len({top, mid, end}) == 3:
                out[f"{side}_{kind}"] = (top, mid, end)
    return out


def part_geoms(humanoid: Humanoid, joints) -> np.ndarray:
    """Geom ids of the humanoid on the bodies of the given BVH joints."""
    m = humanoid.model()
    bodies = set(int(b) for b in humanoid.body_ids()[list(joints)])
    return np.array([g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in bodies], dtype=int)


def _torso_geoms(humanoid: Humanoid) -> np.ndarray:
    names = [n for n, p in humanoid.geom_parts.items() if p == "torso"]
    return humanoid.geom_ids(names)


def limb_penetration(motion: Motion, humanoid: Humanoid, geoms_a, geoms_b) -> np.ndarray:
    """(T,) deepest MuJoCo contact (metres, >= 0) between any geom of ``geoms_a`` and any of
    ``geoms_b`` in each frame of a replay of ``motion`` on ``humanoid``."""
    from .replay import replay

    rep = replay(motion, humanoid, progress=False)
    return _penetration(rep.contacts, motion.n_frames, geoms_a, geoms_b)


def _penetration(contacts, T: int, geoms_a, geoms_b) -> np.ndarray:
    a, b = np.asarray(geoms_a), np.asarray(geoms_b)
    g1, g2 = contacts.geom1, contacts.geom2
    mask = ((np.isin(g1, a) & np.isin(g2, b)) | (np.isin(g1, b) & np.isin(g2, a))) & (contacts.dist_m < 0)
    depth = np.zeros(T)
    np.maximum.at(depth, contacts.frame[mask], -contacts.dist_m[mask])
    return depth


def _meta(motion: Motion, values: np.ndarray, **info) -> Motion:
    return motion.with_values(values, artefact=info)


def _need(chains: dict, *names) -> None:
    missing = [n for n in names if n not in chains]
    if missing:
        raise ParameterError(f"motion: the skeleton has no {', '.join(missing)} chain (shoulder-elbow-"
                             "wrist / hip-knee-ankle) for this artefact")


def _body(motion: Motion, humanoid) -> Humanoid:
    if humanoid is None:
        return build_model(motion.skeleton, reference=motion)
    if not isinstance(humanoid, Humanoid):
        raise ParameterError(f"humanoid must be a Humanoid (build_model), got {type(humanoid).__name__}")
    humanoid.check_motion(motion)
    return humanoid
