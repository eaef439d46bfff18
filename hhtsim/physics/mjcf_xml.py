"""The MJCF text of a generated humanoid: bodies, hinges in BVH channel order, slides, free
joints and mocap roots, geoms, End Site sites, excludes, and the metadata element
(:data:`METADATA_NAME`) that :func:`hhtsim.physics.mjcf.load_model` reads back (the skeleton,
the joint bodies, the feet, the figure).
"""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from collections.abc import Mapping

import numpy as np

from ..motion.skeleton import POSITION_CHANNELS, ROTATION_CHANNELS, Skeleton
from .humanoid import JointPlan, _quat_wxyz, joint_names_for, world_rotation
from .geometry import _AXIS_VEC, _NAME_OK, _Geom

#: Name of the MJCF ``<custom><text>`` element holding what :func:`load_model` needs.
METADATA_NAME = "hhtsim.humanoid"


# --------------------------------------------------------------------------------------------
# names and numbers


def _fmt(v) -> str:
    return " ".join(repr(float(x)) if x != 0 else "0" for x in np.ravel(v))


def _body_names(sk: Skeleton) -> tuple[str, ...]:
    out: list[str] = []
    seen: set[str] = set()
    for name in sk.joint_names:
        base = _NAME_OK.sub("_", name) or "joint"
        cand, k = base, 1
        while cand in seen:
            k += 1
            cand = f"{base}_{k}"
        seen.add(cand)
        out.append(cand)
    return tuple(out)


# --------------------------------------------------------------------------------------------
# XML


def _xml(sk: Skeleton, bodies, plan: JointPlan, geoms: list[_Geom], excludes, meta: dict,
         name: str, density: float) -> str:
    unit = sk.length_unit_m
    A = world_rotation(sk)
    qA = _quat_wxyz(A)
    root = ET.Element("mujoco", model=name)
    ET.SubElement(root, "compiler", angle="radian", boundmass="1e-5", boundinertia="1e-9",
                  autolimits="true")
    ET.SubElement(root, "option", timestep="0.005", gravity="0 0 -9.81")
    ET.SubElement(root, "size", memory="8M")
    custom = ET.SubElement(root, "custom")
    ET.SubElement(custom, "text", name=METADATA_NAME, data=json.dumps(meta, separators=(",", ":")))
    default = ET.SubElement(root, "default")
    ET.SubElement(default, "geom", density=repr(float(density)), contype="1", conaffinity="1",
                  condim="3", friction="0.8 0.005 0.0001", rgba="0.75 0.72 0.68 1")
    ET.SubElement(default, "joint", damping="0", armature="0", limited="false")
    asset = ET.SubElement(root, "asset")
    ET.SubElement(asset, "texture", name="grid", type="2d", builtin="checker", width="256",
                  height="256", rgb1="0.32 0.34 0.38", rgb2="0.42 0.44 0.48")
    ET.SubElement(asset, "material", name="grid", texture="grid", texrepeat="8 8", reflectance="0")
    world = ET.SubElement(root, "worldbody")
    ET.SubElement(world, "light", name="sun", pos="0 0 6", dir="0 0 -1", directional="true")
    ET.SubElement(world, "geom", name="floor", type="plane", size="0 0 0.05", material="grid",
                  rgba="1 1 1 1")
    by_body: dict[int, list[_Geom]] = {}
    for g in geoms:
        by_body.setdefault(g.body, []).append(g)
    elems: dict[int, ET.Element] = {}
    world_set = set(plan.world)
    for j in range(sk.n_joints):
        par = int(sk.parents[j])
        if j in world_set:
            parent_el = world
            pos = A @ (sk.offsets[j] * unit)  # free bodies: only qpos0; qpos places them
            attrs = {"name": bodies[j], "pos": _fmt(pos), "quat": _fmt(qA)}
            if j in plan.mocap:
                attrs["mocap"] = "true"
        else:
            parent_el = elems[par]
            attrs = {"name": bodies[j], "pos": _fmt(sk.offsets[j] * unit)}
        el = ET.SubElement(parent_el, "body", **attrs)
        elems[j] = el
        if j in plan.free:
            ET.SubElement(el, "freejoint", name=f"{bodies[j]}:free")
        elif j not in plan.mocap:
            slides, hinges = joint_names_for(sk, bodies, j)
            if j in plan.slides:
                for nm, c in zip(slides, POSITION_CHANNELS):
                    ET.SubElement(el, "joint", name=nm, type="slide", axis=_fmt(_AXIS_VEC[c[0]]))
            if j in plan.hinges:
                rot = [c for c in sk.channels[j] if c in ROTATION_CHANNELS]
                for nm, c in zip(hinges, rot):
                    ET.SubElement(el, "joint", name=nm, type="hinge", axis=_fmt(_AXIS_VEC[c[0]]))
        for g in by_body.get(j, []):
            attrs = {"name": g.name, "type": g.kind, "size": repr(float(g.radius))}
            if g.kind == "capsule":
                attrs["fromto"] = _fmt(np.concatenate([g.p0, g.p1]))
            else:
                attrs["pos"] = _fmt(g.p0)
            if g.part.endswith("_foot"):
                attrs["rgba"] = "0.55 0.6 0.7 1"
            ET.SubElement(el, "geom", **attrs)
        for e in np.flatnonzero(sk.end_site_parents == j):
            ET.SubElement(el, "site", name=f"{bodies[j]}:{_NAME_OK.sub('_', sk.end_site_names[e])}",
                          pos=_fmt(sk.end_site_offsets[e] * unit), size="0.005")
    if excludes:
        contact = ET.SubElement(root, "contact")
        for a, b in excludes:
            ET.SubElement(contact, "exclude", body1=a, body2=b)
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def _skeleton_meta(sk: Skeleton) -> dict:
    return {
        "joint_names": list(sk.joint_names),
        "parents": [int(p) for p in sk.parents],
        "offsets": [[float(x) for x in row] for row in sk.offsets],
        "channels": [list(c) for c in sk.channels],
        "end_site_parents": [int(p) for p in sk.end_site_parents],
        "end_site_offsets": [[float(x) for x in row] for row in sk.end_site_offsets],
        "position_replaces_offset": [bool(b) for b in sk.position_replaces_offset],
        "length_unit_m": float(sk.length_unit_m),
        "up_axis": sk.up_axis,
    }


def _skeleton_from_meta(d: Mapping) -> Skeleton:
    return Skeleton(
        joint_names=tuple(d["joint_names"]), parents=np.array(d["parents"], dtype=np.int64),
        offsets=np.array(d["offsets"], dtype=float).reshape(-1, 3),
        channels=tuple(tuple(c) for c in d["channels"]),
        end_site_parents=np.array(d["end_site_parents"], dtype=np.int64),
        end_site_offsets=np.array(d["end_site_offsets"], dtype=float).reshape(-1, 3),
        position_replaces_offset=np.array(d["position_replaces_offset"], dtype=bool),
        length_unit_m=float(d["length_unit_m"]), up_axis=d["up_axis"],
    )


