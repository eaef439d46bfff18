"""Fidelity measured on the output motion: the figures' functions, a blend that carries what it
says (reads high) and one that carries another dance's IMFs (reads low and warns), and Fig. 2."""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
from conftest import DATA_DIR, HAVE_DATA, MISSING_DATA_REASON

from hhtsim.edit import blend as blend_mod
from hhtsim.edit import fidelity as F
from hhtsim.edit.blend import run_blend, write_blend
from hhtsim.errors import ParameterError
from hhtsim.io.jsonio import loads_strict
from hhtsim.io.scenario import load_scenario, write_scenario
from hhtsim.motion.rotations import euler_to_matrix

SCENARIOS = Path(__file__).resolve().parents[1] / "scenarios"


# ------------------------------------------------------------------------ pure functions

def test_bandpass_keeps_its_band_and_not_the_others():
    fps = 40.0
    t = np.arange(800) / fps
    slow, fast = np.sin(2 * np.pi * 0.2 * t), np.sin(2 * np.pi * 5.0 * t)
    x = np.stack([slow + fast, 3.0 + fast], axis=1)
    y = F.bandpass(x, fps, 1.5, None)
    inner = slice(100, -100)  # away from the edges
    assert np.abs(y[inner] - fast[inner, None]).max() < 0.02
    assert np.abs(F.bandpass(x, fps, None, 1.0)[inner, 0] - slow[inner]).max() < 0.02
    assert np.allclose(F.bandpass(x, fps, None, None).mean(axis=0), 0.0)
    assert np.array_equal(x[:, 1], 3.0 + fast)  # the input is not changed
    with pytest.raises(ParameterError):
        F.bandpass(x, fps, 3.0, 2.0)


def test_band_edges_lie_between_the_chosen_imfs_and_their_neighbours():
    f = np.array([8.0, 4.0, 2.0, 1.0, 0.5])
    assert F.band_edges_hz(f, [0, 1, 2, 3, 4]) == (pytest.approx(0.25), None)
    lo, hi = F.band_edges_hz(f, [1, 2])
    assert lo == pytest.approx(np.sqrt(2.0)) and hi == pytest.approx(np.sqrt(32.0))
    assert F.band_edges_hz(f, []) == (None, None)


def test_energy_share_and_mean_pearson():
    rng = np.random.default_rng(0)
    s, b = rng.normal(size=(500, 4)), rng.normal(size=(500, 4))
    assert F.energy_share(2.0 * s, s) == pytest.approx(1.0)
    assert F.energy_share(s, b) < 0.02
    assert F.energy_share(s + b, s) == pytest.approx(0.5, abs=0.05)
    assert F.energy_share(np.zeros((5, 2)), s[:5, :2]) is None
    a = rng.normal(size=(300, 2, 3))
    assert F.mean_pearson(a, 3.0 * a + 1.0) == pytest.approx(1.0)
    assert F.mean_pearson(a, -a) == pytest.approx(-1.0)
    still = np.array(a, copy=True)
    still[:, 0] = 1.0  # a column that does not move is left out, not NaN
    assert F.mean_pearson(still, a) == pytest.approx(1.0)
    assert F.mean_pearson(np.ones((10, 3)), a[:10, 0]) is None


def test_rotation_angles_and_effectors_in_the_chest_frame():
    from hhtsim.motion.demo import demo_motion

    R = euler_to_matrix(np.array([[0.0, 0.0, 30.0], [90.0, 0.0, 0.0]]), "ZXY")
    assert F.rotation_angles_deg(R, np.broadcast_to(np.eye(3), R.shape)) == pytest.approx([30.0, 90.0])
    # turning the whole dancer (root rotation) does not move the hands as seen from the chest
    m = demo_motion(2.0, fps=30, seed=1)
    sk = m.skeleton
    v = np.array(m.values, copy=True)
    root = sk.rotation_columns[0]
    v[:, root] += np.array([40.0, 10.0, -20.0])
    hands = [sk.index("LeftHand"), sk.index("RightHand")]
    a = F.effector_positions(m, hands, sk.index("Chest"))
    b = F.effector_positions(m.with_values(v), hands, sk.index("Chest"))
    assert a.shape == (m.n_frames, 2, 3) and np.abs(a - b).max() < 1e-9
    assert 0.2 < np.linalg.norm(a, axis=-1).mean() < 1.5  # metres


# --------------------------------------------------------------- right and wrong blends

@pytest.fixture(scope="module")
def three_dances(tmp_path_factory) -> Path:
    """a (120 BPM), b (100 BPM) and c (137 BPM): built-in dances, 8 s at 30 fps, one skeleton."""
    from hhtsim.io.bvh import write_bvh
    from hhtsim.motion.demo import demo_motion

    d = tmp_path_factory.mktemp("fidelity-dances")
    for name, bpm, seed in (("a", 120, 1), ("b", 100, 2), ("c", 137, 3)):
        write_bvh(demo_motion(8.0, bpm=bpm, fps=30, seed=seed), d / f"{name}.bvh")
    return d


def _upper_from_b(folder: Path) -> Path:
    return write_scenario({"description": "b's upper body on a", "inputs": {n: {"file": f"{n}.bvh"} for n in "abc"},
                           "decomposition": {"seed": 0},
                           "operations": [{"op": "replace", "from": "b", "joints": "upper", "label": "b's arms"}],
                           "output": {"skeleton": "a"}}, folder / "upper_from_b.toml")


def _run_quiet(path, cache):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = run_blend(path, cache_dir=cache, progress=False)
    return r, [str(w.message) for w in caught if "fidelity" in str(w.message)]


def test_a_blend_that_carries_its_source_reads_high(three_dances, blend_cache_dir, tmp_path):
    r, warned = _run_quiet(_upper_from_b(three_dances), blend_cache_dir)
    (op,) = r.fidelity["operations"]
    assert op["measured_on"].startswith("output motion")
    assert op["band_energy_share_source"] > 0.999 and op["band_energy_share_base"] < 0.05
    assert set(op["band_energy_share_by_group"]) == {"spine", "head", "left_arm", "right_arm"}
    assert op["end_effector_frame"] == "Chest" and op["end_effector_all_bands"]
    assert {"LeftHand", "RightHand", "LeftForeArm", "RightForeArm", "Head"} == set(op["end_effector_corr_by_joint"])
    assert op["end_effector_corr_source"] > 0.95 and op["end_effector_corr_base"] < 0.3
    assert op["end_effector_rms_to_source_m"] < op["end_effector_rms_to_base_m"]
    assert op["posture_angle_to_source_deg"] < 0.5 * op["posture_angle_to_base_deg"]
    assert not op["warnings"] and not r.fidelity["warnings"] and not warned
    rep = loads_strict(write_blend(r, tmp_path)["json"].read_text())  # strict JSON: no NaN
    assert rep["fidelity"]["operations"][0]["arrays_written"]["corr_source"] > 0.999


def test_a_blend_that_carries_another_dance_reads_low_and_warns(three_dances, blend_cache_dir, monkeypatch):
    """The operation says it takes b's upper-body IMFs but carries c's: the arrays it wrote
    would pass a check against what it copied; the motion, measured against b, does not."""
    apply = blend_mod._apply

    def wrong_source(prep, decs):
        return apply(prep, {**decs, "b": decs["c"]})

    monkeypatch.setattr(blend_mod, "_apply", wrong_source)
    r, warned = _run_quiet(_upper_from_b(three_dances), blend_cache_dir)
    (op,) = r.fidelity["operations"]
    assert op["band_energy_share_source"] < 0.2
    assert op["end_effector_corr_source"] < 0.5
    assert len(op["warnings"]) == 2 and r.fidelity["warnings"] == op["warnings"]
    assert any("end effectors" in w and "correlate" in w for w in warned)
    assert any("band energy" in w for w in warned)


def test_a_paste_of_the_fast_bands_is_measured_in_its_window(three_dances, blend_cache_dir):
    path = write_scenario({"description": "paste", "inputs": {n: {"file": f"{n}.bvh"} for n in "abc"},
                           "decomposition": {"seed": 0},
                           "operations": [{"op": "paste", "from": "c", "joints": "arms", "imfs": {"fastest": 3},
                                           "span": [0.3, 0.6]}],
                           "output": {"skeleton": "a"}}, three_dances / "paste.toml")
    r, warned = _run_quiet(path, blend_cache_dir)
    (op,) = r.fidelity["operations"]
    lo, hi = op["band_hz"]
    assert lo > 1.0 and hi is None
    assert op["band_energy_share_source"] > 0.99
    # a band-pass of the hands lets a's next IMF through: reported, not held to the minimum
    assert not op["end_effector_all_bands"] and not warned


# ------------------------------------------------------------------------------ Fig. 2

@pytest.mark.slow
@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_carries_perfumes_bands_but_not_quite_its_hands(blend_cache_dir):
    """Perfume's upper-body IMFs on the salsa's whole upper-body trend (Fig. 2 with trend =
    false): the rotation bands are Perfume's, the hands and forearms seen from the chest are
    less so (the salsa's posture under them). The shipped file takes the arms' trend from
    Perfume (tests/test_edit_weights.py)."""
    from hhtsim.io.scenario import scenario_from_dict

    sc = load_scenario(SCENARIOS / "perfume_upper_on_salsa_steps.toml")
    d = sc.to_dict()
    d["operations"][0]["trend"] = False
    sc = scenario_from_dict(d, base_dir=sc.base_dir, source=sc.source)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        r = run_blend(sc, data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False)
    warned = [str(w.message) for w in caught if "fidelity" in str(w.message)]
    (op,) = r.fidelity["operations"]
    assert op["band_energy_share_source"] > 0.99 and op["band_energy_share_base"] < 0.05
    assert 0.6 < op["end_effector_corr_source"] < F.END_EFFECTOR_CORR_MIN  # measured 0.80
    assert op["end_effector_corr_base"] < 0.3
    assert op["posture_angle_to_source_deg"] > 10.0  # the salsa's posture, not Perfume's
    assert any("end effectors" in w for w in warned) and r.fidelity["warnings"]
