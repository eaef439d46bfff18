"""A MuJoCo humanoid (MJCF) built from a BVH skeleton: :func:`build_model`, and loading,
saving and finding built models.

One body per BVH joint, hinges declared in the joint's channel order (MuJoCo composes the hinges
of a body in declaration order, which is BVH's intrinsic Euler convention, so replay is exact),
three slides for a non-root joint with position channels, a free joint for every moving root
(a direct child of the world; a placeholder root such as Bandai's ``joint_Root`` becomes a
mocap body and the moving root below it a free body of its own). Capsules run along the bones
with radii by body part, scaled to the figure's height; each foot is a heel-to-ball capsule and
a toe capsule (or one heel-to-tip capsule without a toe joint) whose soles sit where the
reference clip's planted feet are; the head is a sphere and each hand a capsule. Masses come
from the geom volumes at body density. Self-collision is on, minus parent-child pairs (MuJoCo),
the trunk's own pairs and its neighbours at the shoulder, hip and neck, and pairs that already
touch in the rest pose (``<exclude>``, see :func:`_anatomical_excludes`).

World frame = hhtsim's: metres, Z up (a Y-up file is turned +90 degrees about X at the roots).
The geometry is :mod:`.geometry`, the XML :mod:`.mjcf_xml`, the object and joint layout
:mod:`.humanoid`; this module puts them together, finds the pairs that touch in the rest pose
and the reference clip's floor.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from ..motion.motion import Motion
from ..motion.skeleton import Skeleton
from .anatomy import anatomy
from .geometry import (  # noqa: F401  (the geometry's names are re-exported: the old import paths)
    HEAD_FRACTION,
    HEEL_BACK,
    LIMB_INSET,
    RADIUS_FRACTIONS,
    ROOT_SEGMENTS,
    SPINE_INSET,
    TOE_EXTENSION,
    TRUNK_SEGMENTS,
    _estimate_height,
    _foot_frames,
    _Geom,
    _geometry,
    _has_crown,
    _head_length,
    _zero_pose_upright,
)
from .humanoid import (  # noqa: F401  (re-exported: the old import paths)
    _MODELS,
    Humanoid,
    JointPlan,
    _compiled,
    _offset_mismatch,
    _quat_wxyz,
    joint_names_for,
    joint_plan,
    world_rotation,
)
from .mjcf_xml import METADATA_NAME, _body_names, _fmt, _skeleton_from_meta, _skeleton_meta, _xml  # noqa: F401

__all__ = [
    "BODY_MASS_INDEX",
    "DENSITY_KG_M3",
    "METADATA_NAME",
    "RADIUS_FRACTIONS",
    "Humanoid",
    "build_model",
    "find_model",
    "load_model",
    "save_model",
]

#: Body mass index of the default figure (kg/m^2): the body's mass is this x height^2 unless
#: given. The collision capsules are thinner than the body (so that clean capture with hands
#: on hips reads as touching), so their volume at body density would under-weigh it; they
#: distribute the mass over the segments and the density is set to reach the total.
BODY_MASS_INDEX = 22.0
#: Body density (kg/m^3) for the masses; the human body is 985-1070 kg/m^3.
DENSITY_KG_M3 = 1000.0
REST_TOUCH = 0.003    # geoms nearer than this fraction of the height count as touching at rest



# --------------------------------------------------------------------------------------------
# rest-pose contacts


def _collapsed_tree_distance(sk: Skeleton, has_geom: np.ndarray) -> np.ndarray:
    """(J, J) number of geom-carrying links between bodies (geomless helpers do not count)."""
    J = sk.n_joints
    parent = [int(p) for p in sk.parents]

    def chain(j):
        out = []
        while j >= 0:
            out.append(j)
            j = parent[j]
        return out

    chains = [chain(j) for j in range(J)]
    D = np.full((J, J), 99, dtype=int)
    for a in range(J):
        ca = chains[a]
        pos_a = {x: i for i, x in enumerate(ca)}
        for b in range(a, J):
            cb = chains[b]
            common = next((x for x in cb if x in pos_a), None)
            if common is None:
                continue
            path = ca[: pos_a[common] + 1] + cb[: cb.index(common)]
            inner = [x for x in path if x not in (a, b)]
            D[a, b] = D[b, a] = 1 + sum(bool(has_geom[x]) for x in inner)
    np.fill_diagonal(D, 0)
    return D


def _anatomical_excludes(sk: Skeleton, an, geoms: list[_Geom], D: np.ndarray) -> set:
    """Body pairs whose contact is anatomy, not penetration: (a, b) with a < b.

    Trunk with trunk (spine, pelvis, neck, shoulder girdle: its capsules overlap by design);
    a limb root or the head with a trunk body at most two links away (upper arm - chest at the
    shoulder, thigh - abdomen at the hip, head - chest at the neck); the shin with the toe of
    its own leg (they meet over the ankle when the foot flexes). Everything else, thigh -
    thigh, arm - torso, hand - head, is checked unless it touches in the rest pose.
    """
    segs: dict[int, set] = {}
    for g in geoms:
        segs.setdefault(g.body, set()).add(g.segment or "foot")
    trunk = {j for j, s in segs.items() if s <= TRUNK_SEGMENTS}
    roots = {j for j, s in segs.items() if s & ROOT_SEGMENTS}
    out = set()
    for a in segs:
        for b in segs:
            if a >= b:
                continue
            if (a in trunk and b in trunk) or (D[a, b] <= 2 and (
                    (a in trunk and b in roots) or (b in trunk and a in roots))):
                out.add((a, b))
    for leg in an.legs.values():
        if leg.toe is not None and leg.knee in segs and leg.toe in segs:
            out.add((min(leg.knee, leg.toe), max(leg.knee, leg.toe)))
    return out


def _rest_contacts(xml: str, sk: Skeleton, bodies, plan: JointPlan, reference: Motion | None,
                   upright: bool, H: float):
    """Body pairs whose geoms touch in the rest pose, and which pose that was."""
    import mujoco

    from .replay import qpos_from_motion

    model = mujoco.MjModel.from_xml_string(xml)
    model.geom_margin[:] = REST_TOUCH * H
    data = mujoco.MjData(model)
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")

    def pairs_at(qpos, mpos, mquat):
        data.qpos[:] = qpos
        if model.nmocap:
            data.mocap_pos[:] = mpos
            data.mocap_quat[:] = mquat
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        out = {}
        for i in range(data.ncon):
            g1, g2 = data.contact.geom[i]
            if floor in (g1, g2):
                continue
            b1, b2 = sorted((int(model.geom_bodyid[g1]), int(model.geom_bodyid[g2])))
            out[(b1, b2)] = min(out.get((b1, b2), 0.0), float(data.contact.dist[i]))
        return out

    zero = Motion(sk, np.zeros((1, sk.n_channels)), 30.0)
    if not upright and reference is not None and reference.n_frames:
        # the reference frame with the least interpenetration stands in for a rest pose
        idx = np.unique(np.linspace(0, reference.n_frames - 1, min(reference.n_frames, 64)).astype(int))
        sample = reference.with_values(reference.values[idx])
        q, mp, mq = qpos_from_motion(sample, model, bodies, plan)
        best = None
        for k in range(len(idx)):
            pr = pairs_at(q[k], mp[k], mq[k])
            score = (sum(-min(v, 0.0) for v in pr.values()), len(pr))
            if best is None or score < best[0]:
                best = (score, k, pr)
        rest_pose = {"pose": "reference frame", "frame": int(idx[best[1]])}
        pairs = best[2]
    else:
        q, mp, mq = qpos_from_motion(zero, model, bodies, plan)
        pairs = pairs_at(q[0], mp[0], mq[0])
        rest_pose = {"pose": "zero pose (BVH OFFSETs)"}
    body_of = {mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, n): j for j, n in enumerate(bodies)}
    return [(body_of[a], body_of[b]) for a, b in pairs if a in body_of and b in body_of], rest_pose


# --------------------------------------------------------------------------------------------
# public


def _short_source(motion: Motion) -> str:
    """"folder/file.bvh" of a motion's source (no machine-specific path in a model)."""
    src = motion.meta.get("source")
    if not src:
        return "motion"
    p = Path(str(src))
    return f"{p.parent.name}/{p.name}" if p.parent.name else p.name


def build_model(
    skeleton: Skeleton,
    *,
    reference: Motion | None = None,
    fit_feet: bool = True,
    density_kg_m3: float = DENSITY_KG_M3,
    mass_kg: float | None = None,
    name: str = "hhtsim_humanoid",
) -> Humanoid:
    """Build the MuJoCo humanoid of a BVH skeleton.

    Parameters
    ----------
    skeleton : Skeleton
        Any BVH rig: 3- or 6-channel joints, any rotation orders, Y or Z up, any unit.
    reference : Motion, optional
        An unedited clip on this skeleton. The body is fitted to it, never the reverse: the
        figure's height (median crown-to-sole extent), the feet's down direction and the sole
        heights (where its planted feet are), and, when the zero pose is not a standing pose
        (Bandai's bones point along X), the rest pose for the touching-pair excludes. Without
        it the zero pose and the rig's proportions are used.
    fit_feet : bool
        Fit the soles to the reference's planted feet (a rig's calibration from one clip of
        it: ``hhtsim model build``, the shipped models). False keeps the feet the rig gives
        (spheres on the foot's bones, the heel at the level of the toes): the body to judge a
        clip on that has no model of its own, so that the clip's own floor offset shows
        instead of being absorbed by its feet.
    density_kg_m3 : float
        The geoms' density when ``mass_kg`` is 0 (volume x density); otherwise the density is
        set so that the masses sum to ``mass_kg``.
    mass_kg : float, optional
        The body's mass; default :data:`BODY_MASS_INDEX` x height^2. The geoms' volumes
        distribute it (one density for all), 0 keeps volume x ``density_kg_m3``.
    name : str
        The MJCF model name.

    Returns
    -------
    Humanoid
    """
    if not isinstance(skeleton, Skeleton):
        raise ParameterError(f"build_model needs a Skeleton, got {type(skeleton).__name__}")
    if reference is not None:
        if not isinstance(reference, Motion):
            raise ParameterError(f"reference must be a Motion, got {type(reference).__name__}")
        if not reference.skeleton.same_layout(skeleton):
            raise ParameterError("reference must be a motion on the same skeleton")
        reference = reference.replace(skeleton=skeleton)
    if not (np.isfinite(density_kg_m3) and density_kg_m3 > 0):
        raise ParameterError(f"density_kg_m3={density_kg_m3} must be > 0")
    if mass_kg is not None and not (np.isfinite(mass_kg) and 0 <= mass_kg <= 500):
        raise ParameterError(f"mass_kg={mass_kg} must be between 0 and 500 (0: volume x density)")
    sk = skeleton
    an = anatomy(sk)
    bodies = _body_names(sk)
    plan = joint_plan(sk)
    upright = _zero_pose_upright(sk, an)
    H0 = _estimate_height(sk, an, reference)
    feet = _foot_frames(reference, sk, an, H0, fit=fit_feet)
    H = H0
    if an.head is not None and reference is not None and not _has_crown(sk, an, H0):
        # the clip's extent lacks the crown when the rig marks nothing above the skull joint
        H = H0 + 0.85 * _head_length(sk, an, H0)[1]
    geoms = _geometry(sk, an, bodies, H, feet)
    foot_geoms = {side: tuple(g.name for g in geoms if g.part == f"{side}_foot") for side in an.legs}
    geom_parts = {"floor": "floor", **{g.name: g.part for g in geoms}}

    meta = {
        "format": "hhtsim.humanoid", "version": 1, "skeleton": _skeleton_meta(sk),
        "joint_bodies": list(bodies), "foot_geoms": foot_geoms, "geom_parts": geom_parts,
        "height_m": H,
    }
    draft = _xml(sk, bodies, plan, geoms, [], {**meta, "mass_kg": 0.0}, name, density_kg_m3)
    touching, rest_pose = _rest_contacts(draft, sk, bodies, plan, reference, upright, H)
    has_geom = np.zeros(sk.n_joints, dtype=bool)
    for g in geoms:
        has_geom[g.body] = True
    D = _collapsed_tree_distance(sk, has_geom)
    parent_child = {(min(j, int(p)), max(j, int(p))) for j, p in enumerate(sk.parents) if p >= 0}
    pairs = _anatomical_excludes(sk, an, geoms, D)
    pairs |= {tuple(sorted(p)) for p in touching}
    pairs -= parent_child  # MuJoCo filters those itself
    excludes = [(bodies[a], bodies[b]) for a, b in sorted(pairs)]
    build = {
        "reference": None if reference is None else _short_source(reference),
        "reference_frames": None if reference is None else int(reference.n_frames),
        "rest_pose": rest_pose, "zero_pose_upright": upright,
        "feet_fitted": {s: bool(f["fitted"]) for s, f in feet.items()},
        "foot_planted_frames": {s: dict(f["planted_frames"]) for s, f in feet.items()},
        "density_kg_m3": float(density_kg_m3), "n_excludes": len(excludes),
        "n_rest_touching": len(touching),
    }
    meta["build"] = build
    xml = _xml(sk, bodies, plan, geoms, excludes, {**meta, "mass_kg": 0.0}, name, density_kg_m3)
    volume_mass = float(_compiled(xml).body_mass.sum())
    target = BODY_MASS_INDEX * H * H if mass_kg is None else float(mass_kg)
    density = density_kg_m3 * target / volume_mass if target > 0 and volume_mass > 0 else density_kg_m3
    build["density_kg_m3"] = float(density)
    xml = _xml(sk, bodies, plan, geoms, excludes, {**meta, "mass_kg": 0.0}, name, density)
    mass = float(_compiled(xml).body_mass.sum())
    meta["mass_kg"] = mass
    if fit_feet and reference is not None and any(f["fitted"] for f in feet.values()):
        # the fitted soles, read as the check reads a clip (the median lower sole over the
        # planted frames), stand a few mm off 0 on their own reference (the lower of several
        # noisy sphere bottoms is biased low): that reading is this body's floor, so that its
        # reference clip measures 0 and every other clip its offset from it
        draft = Humanoid(xml=xml, skeleton=sk, joint_bodies=bodies, foot_geoms=foot_geoms,
                         geom_parts=geom_parts, height_m=float(H), mass_kg=mass, build=build)
        build["sole_offset_m"] = _reference_floor_offset(draft, reference)
        meta["build"] = build
    xml = _xml(sk, bodies, plan, geoms, excludes, meta, name, density)
    return Humanoid(xml=xml, skeleton=sk, joint_bodies=bodies, foot_geoms=foot_geoms,
                    geom_parts=geom_parts, height_m=float(H), mass_kg=mass, build=build)


def _reference_floor_offset(body: Humanoid, reference: Motion) -> float:
    """The floor offset (metres) the check measures for ``reference`` on ``body``."""
    from .contacts import foot_spheres
    from .footwork import PLANT_SPEED_M_S, floor_offset, lower_soles
    from .replay import replay

    rep = replay(reference, body, collisions=False, progress=False)
    soles, points, _ = lower_soles(foot_spheres(body, rep.geom_xpos, rep.geom_xmat))
    if soles.shape[1] == 0:
        return 0.0
    offset, _ = floor_offset(soles, points, reference.fps,
                             plant_speed_m_s=PLANT_SPEED_M_S * body.height_m / 1.70)
    return float(offset) if np.isfinite(offset) else 0.0


def humanoid_from_xml(xml: str, source: str = "<xml>") -> Humanoid:
    """The Humanoid of an MJCF text that :func:`build_model` wrote."""
    model = _compiled(xml)
    try:
        import mujoco

        tid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TEXT, METADATA_NAME)
        if tid < 0:
            raise KeyError
        adr, size = int(model.text_adr[tid]), int(model.text_size[tid])
        meta = json.loads(bytes(model.text_data[adr: adr + size]).rstrip(b"\x00").decode())
        sk = _skeleton_from_meta(meta["skeleton"])
        return Humanoid(xml=xml, skeleton=sk, joint_bodies=tuple(meta["joint_bodies"]),
                        foot_geoms=meta["foot_geoms"], geom_parts=meta["geom_parts"],
                        height_m=float(meta["height_m"]), mass_kg=float(meta["mass_kg"]),
                        build=meta.get("build", {}))
    except (KeyError, ValueError, TypeError) as exc:
        raise ParameterError(
            f"{source}: not an hhtsim humanoid (no valid <custom><text name={METADATA_NAME!r}>: "
            f"{type(exc).__name__}); make one with `hhtsim model build FILE.bvh -o MODEL.xml`"
        ) from None


def load_model(path) -> Humanoid:
    """Read a model written by :func:`save_model` / ``hhtsim model build`` (e.g. ``models/*.xml``)."""
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as exc:
        raise ParameterError(f"{p}: cannot read the model ({exc.strerror or exc})") from None
    return humanoid_from_xml(text, str(p))


def save_model(humanoid: Humanoid, path) -> Path:
    """Write the humanoid's MJCF atomically."""
    from ..io.atomic import atomic_write_text

    return atomic_write_text(path, humanoid.xml)


#: The models hhtsim ships (``models/`` beside the package in a source checkout).
MODELS_DIR = Path(__file__).resolve().parents[2] / "models"


def _same_skeleton(a: Skeleton, b: Skeleton) -> bool:
    return (a.same_layout(b) and a.up_axis == b.up_axis
            and np.array_equal(a.position_replaces_offset, b.position_replaces_offset)
            and not _offset_mismatch(a, b).size)


def find_model(skeleton: Skeleton, folder=None) -> Path | None:
    """The first ``*.xml`` in ``folder`` (default :data:`MODELS_DIR`) built for this skeleton."""
    folder = Path(folder) if folder is not None else MODELS_DIR
    if not folder.is_dir():
        return None
    for path in sorted(folder.glob("*.xml")):
        try:
            root = ET.parse(path).getroot()
            el = root.find(f"./custom/text[@name='{METADATA_NAME}']")
            if el is None:
                continue
            sk = _skeleton_from_meta(json.loads(el.get("data"))["skeleton"])
        except (ET.ParseError, ValueError, KeyError, TypeError, ParameterError):
            continue
        if _same_skeleton(sk, skeleton):
            return path
    return None
