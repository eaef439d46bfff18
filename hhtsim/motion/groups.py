"""Joint groups (upper, lower, left_leg, right_arm, ...) from joint names and the hierarchy.

Every joint gets a *side* (left, right, centre) and a *part* (root, spine, head, arm, leg) from
its name; joints whose name says nothing (fingers named ``Index1``, twist bones, helpers)
inherit from their parent, so a whole limb follows its first named joint. Naming presets
add the few names the generic rules cannot read (Perfume, CMU in ASF names and in the cgspeed
release, CMU DAZ/SecondLife, iClone CC_Base, Bandai Namco); Mixamo and 3ds Max biped rigs are
read by the generic rules once their name prefix is stripped. Users can override any joint or
group.

Groups: ``root``, ``spine``, ``head``, ``left_arm``, ``right_arm``, ``left_leg``,
``right_leg``, ``arms``, ``legs``, ``upper`` (spine + head + arms), ``lower`` (root + legs),
``left``, ``right``, ``feet`` (ankles/feet and everything below them), ``hands`` (wrists/hands
and everything below them), ``all``.
"""

from __future__ import annotations

import re
from typing import Iterable, Mapping

from ..errors import ParameterError
from .skeleton import Skeleton

__all__ = ["PRESETS", "GROUP_NAMES", "detect_naming", "classify_joints", "joint_groups", "select_joints"]

GROUP_NAMES = (
    "root", "spine", "head", "left_arm", "right_arm", "left_leg", "right_leg",
    "arms", "legs", "upper", "lower", "left", "right", "feet", "hands", "all",
)
# Extremities: a joint whose name says foot or hand, and everything below it.
_FOOT = re.compile(r"ankle|foot|feet|toe", re.I)
_HAND = re.compile(r"wrist|hand|carpal", re.I)

# Name-part rules, checked in order on the lower-cased name with side marks removed.
_PART_RULES = [
    ("leg", r"toe"),  # before fingers: "PinkyToe1" is a toe
    ("head", r"head|neck|eye|jaw|face|skull|nose|tongue|teeth|brow|ear\b"),
    ("arm", r"collar|clavicle|shoulder|shldr|arm|elbow|wrist|hand|finger|thumb|index|middle|"
            r"\bmid|ring|pinky|carpal"),
    ("leg", r"thigh|upleg|upperleg|lowerleg|knee|shin|calf|leg|ankle|foot|feet|toe|buttock|"
            r"hipjoint|\bhip\b"),
    ("spine", r"spine|chest|abdomen|back|waist|torso|ribs|pelvis|belly|hips?\b"),
]
# "Shoulder_L", "L_Thigh", "left.arm" (any case); "lCollar", "LHipJoint" (a camel-case prefix).
_LEFT_WORD = re.compile(r"(^|[_.\s:-])(l|left)([_.\s:-]|$)|left", re.I)
_RIGHT_WORD = re.compile(r"(^|[_.\s:-])(r|right)([_.\s:-]|$)|right", re.I)
_LEFT_PREFIX = re.compile(r"^[lL](?=[A-Z][a-z])")
_RIGHT_PREFIX = re.compile(r"^[rR](?=[A-Z][a-z])")

# Presets: names that identify a rig family, and joints the generic rules would misread.
PRESETS: dict[str, dict] = {
    "perfume": {
        "markers": {"Hips", "Chest4", "RightCollar", "LeftHip", "RightToe"},
        "parts": {"LeftHip": "leg", "RightHip": "leg"},
    },
    "cmu": {  # CMU conversions in ASF joint names (LeftHip, lowerback: 131_01)
        "markers": {"LHipJoint", "lowerback", "lowerneck", "LeftHip"},
        "parts": {"lowerback": "spine", "lowerneck": "head", "LHipJoint": "leg", "RHipJoint": "leg",
                  "LeftHip": "leg", "RightHip": "leg"},
    },
    "cmu_cgspeed": {  # Bruce Hahne's cgspeed BVH release of CMU (LeftUpLeg, LowerBack, Neck1)
        "markers": {"LHipJoint", "LeftUpLeg", "LowerBack", "LeftToeBase"},
        "parts": {"LowerBack": "spine", "LHipJoint": "leg", "RHipJoint": "leg"},
    },
    "cmu_daz": {  # CMU in DAZ / SecondLife naming (e.g. the salsa 60/61 files)
        "markers": {"hip", "abdomen", "rButtock", "lShldr"},
        "parts": {"hip": "root"},
    },
    "iclone_cmu": {  # Reallusion CC_Base rigs (IClone-CMU-Mocap)
        "markers": {"CC_Base_Hip", "CC_Base_Pelvis", "CC_Base_L_Thigh"},
        "parts": {"CC_Base_Hip": "root", "CC_Base_Pelvis": "spine", "RL_BoneRoot": "root"},
    },
    "bandai": {  # Bandai Namco Research Motion Dataset
        "markers": {"joint_Root", "UpperLeg_L", "Shoulder_R"},
        "parts": {"joint_Root": "root"},
    },
}


#: Rig families known by a joint-name prefix only (their names need no preset: the generic rules
#: read them once the prefix is stripped); reported by :func:`detect_naming`.
PREFIX_FAMILIES = {"mixamo": ("mixamorig",), "biped": ("Bip01", "Bip001")}


def detect_naming(skeleton: Skeleton) -> str | None:
    """The preset whose marker joints all occur in the skeleton, else a family whose name
    prefix every joint but the root carries (Mixamo, 3ds Max biped), else None (generic)."""
    names = set(skeleton.joint_names)
    for preset, spec in PRESETS.items():
        if spec["markers"] <= names:
            return preset
    inner = skeleton.joint_names[1:] or skeleton.joint_names
    for family, prefixes in PREFIX_FAMILIES.items():
        if inner and all(n.startswith(prefixes) for n in inner):
            return family
    return None


def _strip(name: str) -> str:
    for prefix in ("CC_Base_", "mixamorig:", "mixamorig_", "Bip01 ", "Bip01_", "Bip001 ", "Bip001_", "RL_"):
        if name.startswith(prefix):
            name = name[len(prefix):]
    return name


def _side(name: str) -> str | None:
    n = _strip(name)
    left = bool(_LEFT_WORD.search(n) or _LEFT_PREFIX.search(n))
    right = bool(_RIGHT_WORD.search(n) or _RIGHT_PREFIX.search(n))
    if left == right:
        return None
    return "left" if left else "right"


def _part(name: str) -> str | None:
    n = _strip(name)
    # drop side marks so "LHipJoint" reads "hipjoint" and "Shoulder_L" reads "shoulder"
    n = re.sub(r"^(left|right)|(left|right)$", "", n, flags=re.I)
    n = re.sub(r"^[LlRr](?=[A-Z])|[_.\s:-][LlRr]\b|[_.\s:-][LlRr]$", " ", n)
    n = n.lower().replace("_", " ")
    for part, pattern in _PART_RULES:
        if re.search(pattern, n):
            return part
    return None


def classify_joints(
    skeleton: Skeleton, overrides: Mapping[str, str] | None = None
) -> dict[str, tuple[str, str]]:
    """(side, part) of every joint: side in {"left", "right", "centre"}, part in
    {"root", "spine", "head", "arm", "leg"}.

    Parameters
    ----------
    skeleton : Skeleton
    overrides : mapping joint name -> part or "left_arm"-style "side_part", optional
    """
    preset = PRESETS.get(detect_naming(skeleton) or "", {})
    fixed = dict(preset.get("parts", {}))
    for name, spec in (overrides or {}).items():
        skeleton.index(name)  # error for unknown names
        fixed[name] = spec
    moving_roots = set(skeleton.moving_roots)
    out: dict[str, tuple[str, str]] = {}
    for j, name in enumerate(skeleton.joint_names):
        parent = skeleton.parents[j]
        inherited = out[skeleton.joint_names[parent]] if parent >= 0 else ("centre", "root")
        side, part = _side(name), _part(name)
        spec = fixed.get(name)
        if spec:
            if "_" in spec:
                side, part = spec.split("_", 1)
            else:
                part = spec
        if j in moving_roots and not spec:
            part, side = "root", "centre"
        if part is None:
            part = inherited[1] if parent >= 0 else "root"
        if side is None:
            side = inherited[0] if part in ("arm", "leg") and inherited[1] == part else "centre"
        if part in ("arm", "leg") and side == "centre" and inherited[0] != "centre":
            side = inherited[0]
        if part == "root" and j not in moving_roots and not spec and parent >= 0:
            part = "spine"
        if part not in ("root", "spine", "head", "arm", "leg") or side not in ("left", "right", "centre"):
            raise ParameterError(f"override for joint {name!r} must be a part or side_part, got {spec!r}")
        out[name] = (side, part)
    return out


def joint_groups(
    skeleton: Skeleton,
    overrides: Mapping[str, str] | None = None,
    groups: Mapping[str, Iterable[str]] | None = None,
) -> dict[str, tuple[str, ...]]:
    """Every named group as a tuple of joint names in skeleton order.

    Parameters
    ----------
    overrides : mapping joint -> part or side_part, optional
        Corrects the classification of single joints (see :func:`classify_joints`).
    groups : mapping group name -> joint names, optional
        Replaces (or adds) whole groups.
    """
    cls = classify_joints(skeleton, overrides)

    def pick(pred) -> tuple[str, ...]:
        return tuple(n for n in skeleton.joint_names if pred(*cls[n]))

    out = {
        "root": pick(lambda s, p: p == "root"),
        "spine": pick(lambda s, p: p == "spine"),
        "head": pick(lambda s, p: p == "head"),
        "left_arm": pick(lambda s, p: p == "arm" and s == "left"),
        "right_arm": pick(lambda s, p: p == "arm" and s == "right"),
        "left_leg": pick(lambda s, p: p == "leg" and s == "left"),
        "right_leg": pick(lambda s, p: p == "leg" and s == "right"),
        "arms": pick(lambda s, p: p == "arm"),
        "legs": pick(lambda s, p: p == "leg"),
        "upper": pick(lambda s, p: p in ("spine", "head", "arm")),
        "lower": pick(lambda s, p: p in ("root", "leg")),
        "left": pick(lambda s, p: s == "left"),
        "right": pick(lambda s, p: s == "right"),
        "feet": _extremities(skeleton, cls, "leg", _FOOT),
        "hands": _extremities(skeleton, cls, "arm", _HAND),
        "all": tuple(skeleton.joint_names),
    }
    for name, members in (groups or {}).items():
        members = tuple(members)
        for m in members:
            skeleton.index(m)
        out[str(name)] = tuple(n for n in skeleton.joint_names if n in set(members))
    return out


def _extremities(skeleton: Skeleton, cls, part: str, pattern) -> tuple[str, ...]:
    """Joints of ``part`` whose name matches ``pattern``, with all their descendants."""
    inside: set[int] = set()
    for j, name in enumerate(skeleton.joint_names):
        if j not in inside and cls[name][1] == part and pattern.search(_strip(name)):
            inside.update(skeleton.descendants(j))
    return tuple(n for j, n in enumerate(skeleton.joint_names) if j in inside)


def select_joints(skeleton: Skeleton, spec, **group_options) -> tuple[str, ...]:
    """Joint names from a group name, a comma-separated list, or an iterable of names/groups.

    ``"upper"``, ``"Hips,Chest"``, ``["left_leg", "Head"]`` all work; the result is in
    skeleton order without repeats. Unknown names raise a ParameterError listing the groups.
    ``skeleton`` may also be a Motion (its skeleton is used).
    """
    skeleton = getattr(skeleton, "skeleton", skeleton)
    if spec is None:
        return tuple(skeleton.joint_names)
    items = [s.strip() for s in spec.split(",")] if isinstance(spec, str) else [str(s) for s in spec]
    items = [s for s in items if s]
    if not items:
        raise ParameterError("joint selection is empty; give a group name or joint names")
    groups = joint_groups(skeleton, **group_options)
    chosen: set[str] = set()
    for item in items:
        if item in groups:
            chosen.update(groups[item])
        elif item in skeleton.joint_names:
            chosen.add(item)
        else:
            import difflib

            close = difflib.get_close_matches(item, list(groups) + list(skeleton.joint_names), n=3)
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ParameterError(
                f"joints={item!r} is neither a joint nor a group{hint}; groups: {', '.join(groups)}"
            )
    if not chosen:
        raise ParameterError(f"joint selection {spec!r} matches no joint of this skeleton")
    return tuple(n for n in skeleton.joint_names if n in chosen)
