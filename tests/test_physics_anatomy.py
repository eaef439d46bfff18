"""Body-part maps (hhtsim.physics.anatomy) do not depend on where a file places its body."""

from __future__ import annotations

import pytest

import hhtsim
from conftest import DATA_DIR
from hhtsim.physics.anatomy import anatomy, body_regions

BANDAI_PLACED = DATA_DIR.parent / "corpus" / "bandai1" / "dash_active.bvh"


def _roles(sk):
    a = anatomy(sk)
    return ({s: (l.hip, l.knee, l.ankle, l.toe) for s, l in a.legs.items()},
            {s: (x.shoulder, x.elbow, x.hand) for s, x in a.arms.items()}, a.head, a.main_path)


def test_bandai_hips_placed_in_the_room_keep_their_limbs():
    """bandai1 files carry the hips' world position (4.5 m off) as their OFFSET: limbs found
    with it started at the root and the hips (45 of the 101 clean clips)."""
    if not BANDAI_PLACED.is_file():
        pytest.skip(f"{BANDAI_PLACED} not found: this needs ../shared/corpus")
    sk = hhtsim.read_bvh(BANDAI_PLACED).skeleton
    legs, arms, head, _ = _roles(sk)
    names = sk.joint_names
    assert {s: names[v[0]] for s, v in legs.items()} == {"left": "UpperLeg_L", "right": "UpperLeg_R"}
    assert {s: names[v[1]] for s, v in arms.items()} == {"left": "LowerArm_L", "right": "LowerArm_R"}
    assert names[head] == "Head"
    assert dict(zip(names, body_regions(sk)))["Spine"] == ("abdomen", "centre")
