"""A simulation-ready MuJoCo humanoid from any BVH skeleton (beside the replay model).

Built from the replay model of :func:`hhtsim.physics.mjcf.build_model` (its capsules, fitted
feet and frames), then made fit to step:

* **Bodies.** The joints on the paths pelvis -> head, hands, ankles and toes (and root ->
  pelvis) keep a body; every other joint (fingers, face, twist and helper bones, end bones)
  has no kept joint below it and is merged, with its geoms, into its nearest kept ancestor in
  the zero pose. A placeholder root (Bandai's ``joint_Root``) is dropped; the moving root gets
  a free joint, each other kept joint one ball joint (no Euler gimbal lock in the dynamics).
  Position channels below the root are frozen at their median.
* **Masses.** Segment mass fractions of de Leva (1996) "Adjustments to Zatsiorsky-Seluyanov's
  segment inertia parameters", J Biomech 29:1223-1230, Table 4 (males): head+neck 6.94 %,
  trunk 43.46 %, upper arm 2.71 %, forearm 1.62 %, hand 0.61 %, thigh 14.16 %, shank 4.33 %,
  foot 1.37 %, of a body mass that defaults to BMI 22 x height^2. Within a segment the bodies
  share its mass by geom volume; inertias follow from the geoms' shapes.
* **Joints.** Each ball joint is limited to the clip's own largest rotation from the zero pose
  plus a margin (MuJoCo's ball limit is a cone on the rotation angle); armature and damping on
  every joint; three motors per ball joint (local x, y, z torques, N m). Gains are scaled by the
  joint's own inertia (the joint-space mass matrix diagonal at the zero pose): kp = I w^2,
  kd = 2 zeta I w, the kd as the joint's damping so that implicitfast integrates it implicitly.
* **Contacts.** Only with the floor (no self-collision: a captured clip's limbs brush through
  each other); each foot is a set of spheres (its heel, ball, toe and tip capsules' ends and
  middles) with friction 1.0.
* **Integrator.** implicitfast, 2 ms.
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from ..errors import ParameterError
from ..motion.motion import Motion
from .anatomy import anatomy
from .mjcf import BODY_MASS_INDEX, Humanoid, _compiled, _fmt, joint_plan

__all__ = ["SEGMENT_MASS_FRACTIONS", "SimHumanoid", "build_sim_model", "sim_segments"]

#: de Leva (1996) Table 4, male segment masses as fractions of body mass (the two-sided ones
#: per side); they sum to 1.
SEGMENT_MASS_FRACTIONS = MappingProxyType({
    "head": 0.0694, "trunk": 0.4346, "upper_arm": 0.0271, "forearm": 0.0162, "hand": 0.0061,
    "thigh": 0.1416, "shank": 0.0433, "foot": 0.0137,
})
TIMESTEP_S = 0.002
FLOOR_FRICTION = 1.0
#: Natural frequency (Hz) and damping ratio of the joint PD loops.
JOINT_FREQ_HZ = 8.0
JOINT_ZETA = 1.0
#: Natural frequency (Hz) of the root's residual PD loop.
ROOT_FREQ_HZ = 1.0
#: Contact softness of the feet on the floor (MuJoCo solref: time constant s, damping ratio).
CONTACT_SOLREF = (0.02, 1.0)
#: Rotor inertia added to every joint (kg m^2) for a 70 kg, 1.7 m figure (scaled by m H^2).
ARMATURE_KG_M2 = 0.02
LIMIT_MARGIN_DEG = 20.0
#: Every kept body counts a ball of this radius (per height) beside its geoms in its segment's
#: mass share; a body without geoms carries it as its inertia.
CORE_RADIUS = 0.03


@dataclass(frozen=True, eq=False)
class SimHumanoid:
    """A humanoid ready to step, and how its state maps to the BVH skeleton.

    Attributes
    ----------
    xml : str
        MJCF text (implicitfast, 2 ms, motors on every ball joint).
    humanoid : Humanoid
        The replay model it was built from (same skeleton).
    root : int
        BVH joint with the free joint.
    balls : tuple of int
        BVH joints with a ball joint, in model order (joint k = model joint k + 1).
    merged : Mapping int -> int
        Merged BVH joint -> the kept joint whose body carries it.
    slide_median : Mapping int -> tuple
        Frozen local translation (file units) of kept joints with position channels below the root.
    segments : Mapping int -> str
        Segment label of each kept joint (``SEGMENT_MASS_FRACTIONS`` key, side-prefixed).
    kp : np.ndarray [shape=(nv,)]
        Proportional gains per dof (N m / rad; the root's 6 dofs: N/m and N m / rad).
    kd : np.ndarray [shape=(nv,)]
        Derivative gains per dof (the model's dof damping for the ball joints).
    mass_kg, height_m : float
    floor_m : float
        Height of the floor plane (the replay model's sole offset: where its soles read 0).
    foot_geoms : Mapping side -> tuple of str
        Sphere geoms of each foot.
    limits_deg : Mapping int -> float
        Ball-joint limit (rotation angle from the zero pose) per kept joint.
    build : Mapping
        Provenance: the options and what the builder found.
    """

    xml: str
    humanoid: Humanoid
    root: int
    balls: tuple[int, ...]
    merged: Mapping
    slide_median: Mapping
    segments: Mapping
    kp: np.ndarray
    kd: np.ndarray
    mass_kg: float
    height_m: float
    floor_m: float
    foot_geoms: Mapping
    limits_deg: Mapping
    build: Mapping = field(default_factory=dict)

    def __post_init__(self):
        for k in ("merged", "slide_median", "segments", "foot_geoms", "limits_deg", "build"):
            object.__setattr__(self, k, MappingProxyType(dict(getattr(self, k))))
        for k in ("kp", "kd"):
            a = np.array(getattr(self, k), dtype=float)
            a.setflags(write=False)
            object.__setattr__(self, k, a)

    @property
    def skeleton(self):
        return self.humanoid.skeleton

    def model(self):
        """The compiled ``mujoco.MjModel`` (once per process for this XML)."""
        return _compiled(self.xml)

    def body_name(self, j: int) -> str:
        return self.humanoid.joint_bodies[j]


def _kept_joints(sk, an, plan) -> tuple[int, set]:
    """The root joint with the free joint and the set of joints that keep a body."""
    roots = [j for j in plan.free if an.pelvis in sk.descendants(j) or j == an.pelvis]
    if not roots:
        raise ParameterError("the skeleton has no moving root above the pelvis (no position "
                             "channels at a root): a simulation needs one")
    root = roots[0]
    targets = [an.pelvis] + ([an.head] if an.head is not None else [])
    targets += list(an.hands.values())
    for leg in an.legs.values():
        targets += [leg.ankle] + ([leg.toe] if leg.toe is not None else [])
    kept = {root}
    for t in targets:
        x = t
        while x >= 0 and x != root:
            kept.add(x)
            x = int(sk.parents[x])
    return root, kept


def sim_segments(sk, an, kept) -> dict:
    """Segment label of each kept joint: ``head``, ``trunk``, or a side-prefixed limb segment."""
    out = {}
    ankles = {leg.ankle: s for s, leg in an.legs.items()}
    toes = {leg.toe: s for s, leg in an.legs.items() if leg.toe is not None}
    hands = {j: s for s, j in an.hands.items()}
    head_set = set(sk.descendants(an.head)) if an.head is not None else set()
    for j in kept:
        side, part = an.parts[j]
        if j in ankles or j in toes:
            out[j] = f"{ankles.get(j) or toes.get(j)}_foot"
        elif j in hands:
            out[j] = f"{hands[j]}_hand"
        elif j in head_set or part == "head":
            out[j] = "head"
        elif part in ("arm", "leg") and side in ("left", "right"):
            seg = an.limb_segment(sk, j)
            label = {"upper_arm": "upper_arm", "forearm": "forearm", "thigh": "thigh",
                     "shin": "shank"}.get(seg)
            out[j] = f"{side}_{label}" if label else "trunk"
        else:
            out[j] = "trunk"
    return out


def _geom_volume(gtype: int, size: np.ndarray) -> float:
    r = float(size[0])
    if gtype == 3:  # capsule
        return float(np.pi * r * r * 2 * size[1] + 4 / 3 * np.pi * r ** 3)
    if gtype == 2:  # sphere
        return float(4 / 3 * np.pi * r ** 3)
    return float(8 * np.prod(size[:3]))


def _rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat([q[1], q[2], q[3], q[0]]).apply(v)


def _clip_max_angles_deg(reference: Motion, balls) -> dict:
    """Largest rotation angle from the zero pose of each joint over the clip (degrees)."""
    from .dynamics import euler_quat_wxyz

    sk = reference.skeleton
    out = {}
    for j in balls:
        q = euler_quat_wxyz(reference.values[:, sk.rotation_columns[j]], sk.rotation_orders[j])
        out[j] = float(np.degrees(2 * np.arccos(np.clip(np.abs(q[:, 0]), 0, 1))).max())
    return out


def build_sim_model(reference: Motion, *, mass_kg: float | None = None,
                    humanoid: Humanoid | None = None,
                    limit_margin_deg: float = LIMIT_MARGIN_DEG,
                    joint_freq_hz: float = JOINT_FREQ_HZ, floor: str = "clip") -> SimHumanoid:
    """Build the simulation-ready humanoid of a clip's skeleton.

    Parameters
    ----------
    reference : Motion
        The clip to perform (its skeleton, its planted feet for the soles, its joint range for
        the limits).
    mass_kg : float, optional
        Body mass, kg (20-300); default :data:`BODY_MASS_INDEX` x height^2.
    humanoid : Humanoid, optional
        The replay model to start from; default the one the physics check judges the clip on
        (:func:`hhtsim.physics.check.humanoid_for`: a shipped model of the rig, else feet not
        fitted to the clip), so that a clip lowered as a whole stands on its floor.
    limit_margin_deg : float
        Margin of each ball-joint limit over the clip's own largest rotation, degrees.
    joint_freq_hz : float
        Natural frequency of the joint PD loops (Hz, 1-20).
    floor : {"clip", "model"}
        Where the floor plane is: ``"clip"``, the reference's own floor level (where its
        planted soles stand on the body, as the physics check reads it:
        :func:`hhtsim.physics.footwork.floor_offset`), so that a take captured a few cm above
        or below z = 0 stands on its floor; ``"model"``, the body's sole offset (z = 0 of the
        rig's calibration), so that a clip lowered or raised as a whole must be held by the
        residual.

    Returns
    -------
    SimHumanoid
    """
    import mujoco

    if not isinstance(reference, Motion):
        raise ParameterError(f"build_sim_model needs a Motion, got {type(reference).__name__}")
    if reference.n_frames < 3:
        raise ParameterError(f"a simulation needs >= 3 frames, the clip has {reference.n_frames}")
    if mass_kg is not None and not (np.isfinite(mass_kg) and 20 <= mass_kg <= 300):
        raise ParameterError(f"mass_kg={mass_kg} must be between 20 and 300 kg")
    if not (np.isfinite(limit_margin_deg) and 0 <= limit_margin_deg <= 90):
        raise ParameterError(f"limit_margin_deg={limit_margin_deg} must be between 0 and 90")
    if not (np.isfinite(joint_freq_hz) and 1 <= joint_freq_hz <= 20):
        raise ParameterError(f"joint_freq_hz={joint_freq_hz} must be between 1 and 20 Hz")
    if floor not in ("clip", "model"):
        raise ParameterError(f"floor={floor!r} must be 'clip' or 'model'")
    sk = reference.skeleton
    from .check import humanoid_for

    hum = humanoid_for(reference, humanoid)
    an = anatomy(sk)
    plan = joint_plan(sk)
    root, kept = _kept_joints(sk, an, plan)
    below_root = set(sk.descendants(root))
    merged = {}
    for j in sorted(below_root - kept):
        x = j
        while x not in kept:
            x = int(sk.parents[x])
        merged[j] = x
    # the zero pose, with position channels below the root frozen at their median
    from ..motion.kinematics import local_translations

    t_local = local_translations(reference)
    slide_median = {j: tuple(float(v) for v in np.median(t_local[:, j], axis=0))
                    for j in plan.slides if j in kept}
    m0 = hum.model()
    d0 = mujoco.MjData(m0)
    bodies = hum.joint_bodies
    bid = {j: mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_BODY, bodies[j]) for j in range(sk.n_joints)}
    for j, t in slide_median.items():
        for k, axis in enumerate("XYZ"):
            jid = mujoco.mj_name2id(m0, mujoco.mjtObj.mjOBJ_JOINT, f"{bodies[j]}:{axis}position")
            if jid >= 0:
                d0.qpos[m0.jnt_qposadr[jid]] = (t[k] - sk.offsets[j][k]) * sk.length_unit_m
    mujoco.mj_kinematics(m0, d0)
    xpos, xquat = d0.xpos.copy(), d0.xquat.copy()

    def rel(parent_b, child_b):
        """Child body frame in the parent's (pos, wxyz quat) in the zero pose."""
        qp_inv = xquat[parent_b] * np.array([1, -1, -1, -1])
        pos = _rotate(qp_inv, xpos[child_b] - xpos[parent_b])
        q = np.empty(4)
        mujoco.mju_mulQuat(q, qp_inv, xquat[child_b])
        return pos, q

    segments = sim_segments(sk, an, kept)
    foot_names = {n for names in hum.foot_geoms.values() for n in names}
    geoms: dict[int, list] = {j: [] for j in kept}
    for g in range(m0.ngeom):
        b = int(m0.geom_bodyid[g])
        j = next((k for k, v in bid.items() if v == b), None)
        if j is None or (j not in kept and j not in merged):
            continue
        owner = j if j in kept else merged[j]
        pos, quat = m0.geom_pos[g].copy(), m0.geom_quat[g].copy()
        if owner != j:
            p_rel, q_rel = rel(bid[owner], b)
            pos = p_rel + _rotate(q_rel, pos)
            qq = np.empty(4)
            mujoco.mju_mulQuat(qq, q_rel, quat)
            quat = qq
        name = mujoco.mj_id2name(m0, mujoco.mjtObj.mjOBJ_GEOM, g)
        geoms[owner].append({"name": name, "type": int(m0.geom_type[g]), "size": m0.geom_size[g].copy(),
                             "pos": pos, "quat": quat, "foot": name in foot_names,
                             "volume": _geom_volume(int(m0.geom_type[g]), m0.geom_size[g])})
    H = hum.height_m
    core_volume = 4 / 3 * np.pi * (CORE_RADIUS * H) ** 3
    total = BODY_MASS_INDEX * H * H if mass_kg is None else float(mass_kg)
    # segment masses shared by volume among the kept bodies of each segment
    groups: dict[str, list[int]] = {}
    for j, s in segments.items():
        groups.setdefault(s, []).append(j)
    present = {s: SEGMENT_MASS_FRACTIONS[s if s in SEGMENT_MASS_FRACTIONS else s.split("_", 1)[1]]
               for s in groups}
    scale = total / sum(present.values())
    body_mass = {}
    for s, js in groups.items():
        # a body without geoms (a zero-length chain joint, iClone's hip above its pelvis) gets
        # the share of a small ball: a massless body between stiff PD loops would not step
        vols = np.array([sum(g["volume"] for g in geoms[j]) for j in js]) + core_volume
        share = vols / vols.sum()
        for j, w in zip(js, share):
            body_mass[j] = present[s] * scale * float(w)
    balls = tuple(j for j in sorted(kept) if j != root and sk.has_rotation[j])
    clip_max = _clip_max_angles_deg(reference, balls)
    limits = {j: min(clip_max[j] + limit_margin_deg, 179.0) for j in balls}
    armature = ARMATURE_KG_M2 * (total / 70.0) * (H / 1.7) ** 2
    meta = {"format": "hhtsim.simhumanoid", "version": 1, "root": root, "balls": list(balls),
            "mass_kg": total, "height_m": H}
    floor_m = float(hum.build.get("sole_offset_m", 0.0))
    if floor == "clip":
        from .mjcf import _reference_floor_offset

        floor_m = _reference_floor_offset(hum, reference)

    def xml_text(damping: dict) -> str:
        return _sim_xml(sk, hum, root, kept, balls, geoms, body_mass, limits, armature, damping,
                        slide_median, rel, bid, meta, floor_m)

    draft = mujoco.MjModel.from_xml_string(xml_text({j: 0.0 for j in balls}))
    dd = mujoco.MjData(draft)
    mujoco.mj_forward(draft, dd)
    full = np.zeros((draft.nv, draft.nv))
    mujoco.mj_fullM(draft, dd, full)
    diag = np.diag(full).copy()  # includes the armature
    w = 2 * np.pi * joint_freq_hz
    kp, kd = diag * w * w, 2 * JOINT_ZETA * diag * w
    damping = {j: float(kd[draft.jnt_dofadr[k + 1]: draft.jnt_dofadr[k + 1] + 3].mean())
               for k, j in enumerate(balls)}
    xml = xml_text(damping)
    model = _compiled(xml)
    kd = model.dof_damping.copy()
    # the root loop (the residual): critically damped, on the whole body
    wr = 2 * np.pi * ROOT_FREQ_HZ
    kp[:3], kd[:3] = total * wr * wr, 2 * total * wr
    kp[3:6], kd[3:6] = diag[3:6] * wr * wr, 2 * diag[3:6] * wr
    foot_geoms = {side: tuple(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g)
                              for g in range(model.ngeom)
                              if (mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "").startswith(f"foot:{side}:"))
                  for side in hum.foot_geoms}
    build = {"n_bodies": len(kept), "n_merged": len(merged), "armature_kg_m2": armature,
             "joint_freq_hz": joint_freq_hz, "limit_margin_deg": limit_margin_deg,
             "floor": floor, "floor_m": floor_m,
             "clip_max_deg": {sk.joint_names[j]: v for j, v in clip_max.items()},
             "body_mass_kg": {sk.joint_names[j]: v for j, v in body_mass.items()}}
    return SimHumanoid(xml=xml, humanoid=hum, root=root, balls=balls, merged=merged,
                       slide_median=slide_median, segments=segments, kp=kp, kd=kd,
                       mass_kg=float(model.body_mass.sum()), height_m=float(H), floor_m=floor_m,
                       foot_geoms=foot_geoms, limits_deg=limits, build=build)


def _sim_xml(sk, hum, root, kept, balls, geoms, body_mass, limits, armature, damping,
             slide_median, rel, bid, meta, floor_m) -> str:
    bodies = hum.joint_bodies
    foot_side = {n: side for side, names in hum.foot_geoms.items() for n in names}
    top = ET.Element("mujoco", model="hhtsim_sim_humanoid")
    ET.SubElement(top, "compiler", angle="radian", autolimits="true", boundmass="0.01",
                  boundinertia="1e-5")
    ET.SubElement(top, "option", timestep=repr(TIMESTEP_S), integrator="implicitfast",
                  gravity="0 0 -9.81")
    ET.SubElement(top, "size", memory="16M")
    custom = ET.SubElement(top, "custom")
    ET.SubElement(custom, "text", name="hhtsim.simhumanoid", data=json.dumps(meta))
    default = ET.SubElement(top, "default")
    # body geoms collide with the floor only (contype 2 never meets conaffinity 1 of another body)
    ET.SubElement(default, "geom", contype="2", conaffinity="1", condim="3",
                  solref=_fmt(CONTACT_SOLREF),
                  friction=f"{FLOOR_FRICTION} 0.01 0.001", rgba="0.75 0.72 0.68 1")
    ET.SubElement(default, "joint", armature=repr(armature))
    world = ET.SubElement(top, "worldbody")
    ET.SubElement(world, "light", name="sun", pos="0 0 6", dir="0 0 -1", directional="true")
    ET.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05", contype="1",
                  pos=f"0 0 {floor_m!r}",
                  conaffinity="2", rgba="0.4 0.42 0.46 1")
    elems = {}
    for j in sorted(kept, key=lambda x: (len(list(_chain(sk, x))), x)):
        if j == root:
            el = ET.SubElement(world, "body", name=bodies[j], pos="0 0 1")
            ET.SubElement(el, "freejoint", name=f"{bodies[j]}:free")
        else:
            par = int(sk.parents[j])
            pos, q = rel(bid[par], bid[j])
            el = ET.SubElement(elems[par], "body", name=bodies[j], pos=_fmt(pos), quat=_fmt(q))
            if j in balls:
                ET.SubElement(el, "joint", name=f"{bodies[j]}:ball", type="ball",
                              range=f"0 {float(np.radians(limits[j]))!r}",
                              damping=repr(float(damping[j])))
        elems[j] = el
        vol = sum(g["volume"] for g in geoms[j])
        if vol <= 0:
            inertia = 0.4 * body_mass[j] * (CORE_RADIUS * hum.height_m) ** 2
            ET.SubElement(el, "inertial", pos="0 0 0", mass=repr(body_mass[j]),
                          diaginertia=_fmt([inertia] * 3))
        for g in geoms[j]:
            mass = body_mass[j] * g["volume"] / vol if vol > 0 else 0.0
            if g["foot"] and g["type"] == 3:
                # a sphere set along the capsule: its two ends and its middle
                r, hl = float(g["size"][0]), float(g["size"][1])
                axis = _rotate(g["quat"], np.array([0.0, 0.0, 1.0]))
                side = foot_side[g["name"]]
                for k, s in enumerate((-1.0, 0.0, 1.0)):
                    ET.SubElement(el, "geom", name=f"foot:{side}:{g['name']}:{k}", type="sphere",
                                  size=repr(r), pos=_fmt(g["pos"] + s * hl * axis),
                                  mass=repr(mass / 3), rgba="0.55 0.6 0.7 1")
                continue
            if g["foot"]:
                side = foot_side[g["name"]]
                ET.SubElement(el, "geom", name=f"foot:{side}:{g['name']}", type="sphere",
                              size=repr(float(g["size"][0])), pos=_fmt(g["pos"]), mass=repr(mass))
                continue
            kind = {2: "sphere", 3: "capsule"}.get(g["type"], "box")
            size = g["size"][:1] if kind == "sphere" else g["size"][:2] if kind == "capsule" else g["size"]
            ET.SubElement(el, "geom", name=g["name"], type=kind, size=_fmt(size), pos=_fmt(g["pos"]),
                          quat=_fmt(g["quat"]), mass=repr(mass))
    act = ET.SubElement(top, "actuator")
    for j in balls:
        for axis, gear in (("x", "1 0 0"), ("y", "0 1 0"), ("z", "0 0 1")):
            ET.SubElement(act, "motor", name=f"{bodies[j]}:{axis}", joint=f"{bodies[j]}:ball",
                          gear=gear)
    ET.indent(top, space="  ")
    return ET.tostring(top, encoding="unicode") + "\n"


def _chain(sk, j):
    while j >= 0:
        yield j
        j = int(sk.parents[j])
