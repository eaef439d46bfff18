"""The gate catches artefacts of the acceptance sizes (benchmarks/gate_power.py measures the rates
on the whole corpus): injected into clean clips and judged by the relative gate with the clean
clip as the source, and by the absolute gate where it can tell them from clean capture."""

from __future__ import annotations

from pathlib import Path

import pytest

from conftest import DATA_DIR

import hhtsim
from hhtsim.physics import artefacts as A
from hhtsim.physics import check_motion
from hhtsim.physics.check import humanoid_for

CORPUS = DATA_DIR.parent / "corpus"
CLIPS = ("bandai2/walk_active_001.bvh", "cmu_salsa/60_02_scaled.bvh")

# the acceptance sizes of issue 16
RELATIVE = {
    "lowered 2 cm": lambda m, b: A.shift_floor(m, -0.02),
    "raised 2 cm": lambda m, b: A.shift_floor(m, 0.02),
    "drift 3 mm per frame at 30 fps": lambda m, b: A.drift_root(m, 3.0, humanoid=b),
    "leg jitter 2 deg": lambda m, b: A.leg_jitter(m, 2.0),
    "hand 30 mm into the chest for 0.5 s": lambda m, b: A.hand_into_chest(m, 0.03, 0.5, humanoid=b),
}


def _load(relative: str):
    path = CORPUS / relative
    if not path.is_file():
        pytest.skip(f"{path} not found: the gate's power tests need ../shared/corpus")
    m = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
    return Path(relative).name, m, humanoid_for(m)


@pytest.fixture(scope="module", params=CLIPS)
def clean(request):
    return _load(request.param)


def test_a_clean_clip_passes_both_gates(clean):
    name, m, body = clean
    assert check_motion(m, body, progress=False).verdict == "pass", name
    assert check_motion(m, body, sources=[m], progress=False).verdict == "pass", name


@pytest.mark.parametrize("kind", list(RELATIVE))
def test_the_relative_gate_catches_artefacts_of_the_acceptance_sizes(clean, kind):
    name, m, body = clean
    bad = RELATIVE[kind](m, body)
    rep = check_motion(bad, body, sources=[m], progress=False)
    assert rep.verdict == "fail", (name, kind)
    assert any(f["gate"] == "relative" for f in rep.failures)


@pytest.mark.parametrize("kind, make", [
    ("lowered 5 cm", lambda m, b: A.shift_floor(m, -0.05)),
    ("leg jitter 2 deg", lambda m, b: A.leg_jitter(m, 2.0)),
    ("drift 8 mm per frame at 30 fps", lambda m, b: A.drift_root(m, 8.0, humanoid=b)),
])
def test_the_absolute_gate_catches_what_clean_capture_never_shows(clean, kind, make):
    name, m, body = clean
    assert check_motion(make(m, body), body, progress=False).verdict == "fail", (name, kind)


def test_the_absolute_gate_catches_a_hand_deep_in_the_chest():
    """On the Bandai rig (its own family limit); on the salsa rig the hand goes into the capsule
    below the arms' branch, which the absolute gate counts with the hands on the hips (gate_power:
    75 % of the salsa clips at 60 mm for 1 s; the relative gate catches all)."""
    _, m, body = _load(CLIPS[0])
    bad = A.hand_into_chest(m, 0.06, 1.0, humanoid=body)
    rep = check_motion(bad, body, progress=False)
    assert rep.verdict == "fail" and any(f["metric"].startswith("self_penetration") for f in rep.failures)
