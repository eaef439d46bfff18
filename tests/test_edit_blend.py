"""run_blend end to end: identity, trend-only, upper-body transfer, trend swap, alignment, cache,
and every shipped scenario on the shared data."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import DATA_DIR, HAVE_DATA, MISSING_DATA_REASON

import hhtsim
from hhtsim.edit.blend import prepare_blend, run_blend, write_blend
from hhtsim.io.jsonio import read_json
from hhtsim.io.scenario import load_scenario, write_scenario
from hhtsim.motion.groups import joint_groups
from hhtsim.motion.represent import from_signals, to_signals

FK = hhtsim.forward_kinematics
SCENARIOS = sorted((Path(__file__).resolve().parents[1] / "scenarios").glob("*.toml"))


@pytest.fixture(scope="module")
def dances(blend_dances) -> Path:
    return blend_dances


def _scenario(folder: Path, name: str, ops=(), *, inputs=("a", "b"), base="a", **tables) -> Path:
    output = {"skeleton": base, **tables.pop("output", {})}
    d = {"description": name, "inputs": {n: {"file": f"{n}.bvh"} for n in inputs},
         "decomposition": {"seed": 0}, **tables, "operations": list(ops), "output": output}
    return write_scenario(d, folder / f"{name}.toml")


def _run(path, cache):
    return run_blend(path, cache_dir=cache, progress=False)


def test_identity_reproduces_the_input_pose(dances, blend_cache_dir):
    r = _run(_scenario(dances, "identity", inputs=("a",)), blend_cache_dir)
    src = hhtsim.read_bvh(dances / "a.bvh")
    assert r.motion.skeleton == src.skeleton and r.motion.n_frames == src.n_frames
    assert np.abs(FK(r.motion, end_sites=True) - FK(src, end_sites=True)).max() < 1e-6
    assert r.fidelity["bvh_round_trip_max_m"] < 1e-6


def test_all_gains_zero_give_the_trends_motion(dances, blend_cache_dir):
    path = _scenario(dances, "trend_only", [{"op": "gain", "gain": 0.0}], output={"floor": "keep", "lock_plants": False})
    r = _run(path, blend_cache_dir)
    prep = prepare_blend(path, progress_on=False)
    sig = prep.signals["a"]
    values = np.array(sig.values, copy=True)
    values[:, prep.mask] = r.decompositions["a"].trend
    want = from_signals(sig.with_values(values))
    assert np.abs(FK(r.motion) - FK(want)).max() < 1e-9
    again = to_signals(r.motion, "rotvec", joints=list(r.motion.skeleton.joint_names), include_constant=True,
                       reference=sig).values[:, prep.mask]
    assert np.abs(again - r.decompositions["a"].trend).max() < 1e-9
    assert r.fidelity["operations"][0]["arrays_written"]["achieved_gain"] == pytest.approx(0.0, abs=1e-12)
    assert r.fidelity["operations"][0]["band_gain_achieved"] == pytest.approx(0.0, abs=1e-6)  # on the motion
    # the trend alone is slow: it moves far less than the dance
    speed = lambda m: np.abs(np.diff(FK(m), axis=0)).mean()
    assert speed(r.motion) < 0.1 * speed(r.sources["a"])


def test_upper_body_transfer_leaves_the_lower_body_equal(dances, blend_cache_dir):
    path = _scenario(dances, "upper", [{"op": "replace", "from": "b", "joints": "upper"}])
    r = _run(path, blend_cache_dir)
    sk = r.motion.skeleton
    lower = [sk.index(n) for n in joint_groups(sk)["lower"]]
    upper = [sk.index(n) for n in ("Head", "LeftHand", "RightHand")]
    out, base, other = FK(r.motion), FK(r.sources["a"]), FK(r.sources["b"])
    assert np.abs(out[:, lower] - base[:, lower]).max() < 1e-6  # no retargeting involved
    assert np.abs(out[:, upper] - base[:, upper]).max() > 0.02
    fid = r.fidelity
    assert fid["untouched_joints_max_dev_m"] < 1e-6 and {"LeftFoot", "RightToe", "Hips"} <= set(fid["untouched_joints"])
    op = fid["operations"][0]
    arrays = op["arrays_written"]
    assert arrays["corr_source"] > 0.999 and arrays["corr_intended"] > 0.999 and arrays["corr_before"] < 0.99
    assert min(arrays["per_imf_corr_source"]) > 0.999
    # on the output motion: b's band, and b's hands and head as seen from the chest
    assert op["band_energy_share_source"] > 0.999 and op["band_energy_share_base"] < 0.05
    assert op["end_effector_corr_source"] > 0.9 and op["end_effector_corr_base"] < 0.3 and not op["warnings"]
    # arm swing relative to the chest now follows b: its hands' motion correlates with b's
    rel = lambda P: (P[:, upper] - P[:, [sk.index("Chest")]]).reshape(len(P), -1)
    c_b = np.corrcoef(rel(out).ravel() - rel(out).mean(), rel(other).ravel() - rel(other).mean())[0, 1]
    c_a = np.corrcoef(rel(out).ravel() - rel(out).mean(), rel(base).ravel() - rel(base).mean())[0, 1]
    assert c_b > c_a
    written = write_blend(r, dances / "out_upper")
    rep = read_json(written["json"])
    assert rep["format"] == "hhtsim.blend" and rep["inputs"]["b"]["sha256"]
    assert rep["decomposition"]["seed"] == 0 and rep["provenance"]["hhtsim"] == hhtsim.__version__
    assert rep["output"]["length_unit_m"] == 0.01 and set(rep["timings_s"]) >= {"decompose_s", "total_s"}
    back = hhtsim.read_bvh(written["bvh"])
    assert back.skeleton.same_layout(sk) and np.abs(FK(back) - out).max() < 1e-6


def test_trend_swap_gives_the_other_dances_slow_posture(dances, blend_cache_dir):
    # (lock_plants off: the floor step alone; the plant lock moves the feet by its IK)
    r = _run(_scenario(dances, "trend_swap", [{"op": "trend", "from": "lean"}], inputs=("a", "lean"),
                       output={"lock_plants": False}), blend_cache_dir)
    op = r.fidelity["operations"][0]
    assert op["arrays_written"]["trend_max_abs_error"] == 0.0
    assert op["posture_rms_to_base_trend_m"] > 0.05 and op["root_path_rms_to_base_trend_m"] > 0.1  # they differ
    assert op["posture_rms_to_intended_trend_m"] < 0.5 * op["posture_rms_to_base_trend_m"]
    assert op["root_path_rms_to_intended_trend_m"] < 0.5 * op["root_path_rms_to_base_trend_m"]
    # a trend under another dance's IMFs is lifted to stand where the base dance stands
    from hhtsim.edit.retarget import floor_height_m

    assert r.report["output"]["floor"]["lift_m"] != 0.0
    assert floor_height_m(r.motion) == pytest.approx(floor_height_m(r.sources["a"]), abs=1e-9)


def test_trend_swap_locks_the_base_dances_plants(dances, blend_cache_dir):
    from hhtsim.edit.plants import near_floor_foot_speed
    from hhtsim.edit.retarget import legs_of

    op = [{"op": "trend", "from": "lean"}]
    off = _run(_scenario(dances, "trend_swap_free", op, inputs=("a", "lean"), output={"lock_plants": False}),
               blend_cache_dir)
    assert off.report["output"]["plants"] == {"mode": False, "of": "a", "locked": False}
    on = _run(_scenario(dances, "trend_swap_locked", op, inputs=("a", "lean")), blend_cache_dir)
    rep = on.report["output"]["plants"]
    assert rep["mode"] == "auto" and rep["locked"] and rep["of"] == "a"
    legs = legs_of(on.motion.skeleton)
    speed = rep["near_floor_foot_speed"]
    assert speed["blend"] == near_floor_foot_speed(on.motion, legs)
    assert speed["blend_before"] == near_floor_foot_speed(off.motion, legs)
    for side in ("left", "right"):
        before, after, base = (rep["plants"][k][side] for k in ("before", "after", "base"))
        assert after["drift_median_mm"] <= max(before["drift_median_mm"], base["drift_median_mm"] + 5.0)
    # only the legs moved
    sk = on.motion.skeleton
    head = sk.index("Head")
    assert np.abs(hhtsim.forward_kinematics(on.motion)[:, head] - hhtsim.forward_kinematics(off.motion)[:, head]).max() < 1e-9
    # keep_root_trend: the root's trend is the base's again
    kept = _run(_scenario(dances, "trend_swap_root", op, inputs=("a", "lean"),
                          output={"keep_root_trend": True, "lock_plants": False}), blend_cache_dir)
    root = sk.moving_roots[0]
    path = lambda m: hhtsim.forward_kinematics(m)[:, root, :2]
    assert np.abs(path(kept.motion) - path(kept.sources["a"])).max() < np.abs(path(off.motion) - path(off.sources["a"])).max()


def test_mixed_rates_separate_decompositions_loop_and_paste(dances, blend_cache_dir):
    path = _scenario(dances, "mixed", [
        {"op": "paste", "from": "c50", "joints": "arms", "imfs": {"fastest": 3}, "span": [0.3, 0.6], "fade_s": 0.5},
        {"op": "gain", "gain": 1.4, "joints": "legs", "imfs": {"min_hz": 1.0}},
    ], inputs=("a", "c50"), align={"length": "loop", "crossfade_s": 0.4},
        decomposition={"mode": "separate", "seed": 1},
        output={"lock_plants": False})  # the gain is measured on the output: no lock moves the legs
    r = _run(path, blend_cache_dir)
    a = hhtsim.read_bvh(dances / "a.bvh")
    assert r.motion.fps == pytest.approx(a.fps) and r.motion.n_frames == a.n_frames  # c50 looped, resampled
    assert r.report["inputs"]["c50"]["looped_s"] > 5.0
    paste, gain = r.fidelity["operations"]
    assert paste["band_energy_share_source"] > 0.98 and gain["band_gain_achieved"] == pytest.approx(1.4, rel=1e-4)
    assert gain["arrays_written"]["achieved_gain"] == pytest.approx(1.4)
    assert r.report["operations"][0]["window_s"] == pytest.approx([0.3 * 8.0, 0.6 * 8.0], abs=0.05)
    assert r.report["decomposition"]["calls"] == 2


def test_beat_alignment_warps_onto_the_base_tempo(dances, blend_cache_dir):
    r = _run(_scenario(dances, "beats", [{"op": "replace", "from": "b", "joints": "arms"}],
                       align={"beats": True}), blend_cache_dir)
    tm = r.report["inputs"]["b"]["time_map"]
    assert tm["kind"] == "beats" and tm["n_pairs"] >= 10
    assert tm["mean_speed"] == pytest.approx(120 / 100, rel=0.03)  # b's 100 BPM played at a's 120
    assert r.report["inputs"]["a"]["beats"]["tempo_bpm"] == pytest.approx(120, rel=0.02)


def test_cache_makes_the_second_run_identical_and_free(dances, tmp_path):
    path = _scenario(dances, "cached", [{"op": "gain", "gain": 1.2, "imfs": {"fastest": 2}}], inputs=("a",))
    first = run_blend(path, cache_dir=tmp_path, progress=False)
    second = run_blend(path, cache_dir=tmp_path, progress=False)
    assert first.report["decomposition"]["cache"]["misses"] == 1
    assert second.report["decomposition"]["cache"]["hits"] == 1 and second.report["decomposition"]["cache"]["misses"] == 0
    assert np.array_equal(first.motion.values, second.motion.values)
    plain = run_blend(path, progress=False)
    assert np.array_equal(plain.motion.values, first.motion.values) and plain.report["decomposition"]["cache"] is None


# ------------------------------------------------------------------------------ shipped

def _check_shipped(name: str, r) -> None:
    fid = r.fidelity
    ops = {o["label"]: o for o in fid["operations"]}
    if name == "identity":
        assert np.abs(FK(r.motion, end_sites=True) - FK(r.sources["dance"], end_sites=True)).max() < 1e-6
    elif name == "perfume_upper_on_salsa_steps":
        (op,) = ops.values()
        assert op["band_energy_share_source"] > 0.99  # Perfume's bands, under the salsa's posture:
        assert op["end_effector_corr_source"] > op["end_effector_corr_base"] + 0.5  # its hands, not quite (0.85)
        assert fid["untouched_joints_max_dev_m"] < 1e-6 and {"lFoot", "rShin", "hip"} <= set(fid["untouched_joints"])
        assert r.report["inputs"]["perfume"]["retarget"]["bone_agreement"]["median_cos"] > 0.99
        assert r.report["inputs"]["perfume"]["time_map"]["kind"] == "beats"
    elif name in ("perfume_with_salsa_trend", "salsa_with_perfume_trend"):
        (op,) = ops.values()
        # measured on the output, after the base's plants are locked (its legs pull the posture
        # back a little: 0.064-0.069 against 0.114-0.122 m for Perfume with the salsa trend)
        assert op["posture_rms_to_intended_trend_m"] < 0.7 * op["posture_rms_to_base_trend_m"]
        assert op["root_path_rms_to_intended_trend_m"] < 0.5 * op["root_path_rms_to_base_trend_m"]
    elif name == "perfume_trio_exchange":
        (op,) = ops.values()
        assert op["band_energy_share_source"] > 0.99 and op["band_energy_share_base"] < 0.81
        assert fid["untouched_joints_max_dev_m"] < 1e-6 and "LeftKnee" in fid["untouched_joints"]
    elif name == "exaggerate_fast_primitives":
        (op,) = ops.values()
        assert op["band_gain_achieved"] == pytest.approx(1.5, rel=1e-4) and r.report["operations"][0]["imfs"]
    else:
        pytest.fail(f"no fidelity check written for the shipped scenario {name}")


@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_shipped_scenario_runs_on_the_shared_data(path, blend_cache_dir, tmp_path):
    bvhio = pytest.importorskip("bvhio")
    r = run_blend(load_scenario(path), data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False)
    _check_shipped(path.stem, r)
    assert r.fidelity["bvh_round_trip_max_m"] < 1e-6
    written = write_blend(r, tmp_path)
    b = bvhio.readAsBvh(str(written["bvh"]))  # the independent parser
    layout = [j for j, _, _ in b.Root.layout()]
    assert [j.Name for j in layout] == list(r.motion.skeleton.joint_names)
    assert [tuple(j.Channels) for j in layout] == list(r.motion.skeleton.channels)
    assert b.FrameCount == r.motion.n_frames and all(len(j.Keyframes) == r.motion.n_frames for j in layout)
    assert b.FrameTime == pytest.approx(1.0 / r.motion.fps, rel=1e-6)
    base_file = hhtsim.read_bvh(r.report["inputs"][r.base]["path"])
    assert r.motion.skeleton == base_file.skeleton  # the base file's joints, layout and units


def test_the_demo_blend_of_make_demo(tmp_path, blend_cache_dir):
    from hhtsim.edit.demo import write_demo_blend

    path = write_demo_blend(tmp_path, seconds=6.0)
    r = run_blend(path, cache_dir=blend_cache_dir, progress=False)
    assert r.motion.fps == 30.0 and r.base == "steps" and r.motion.n_frames > 150
    replace, gain = r.fidelity["operations"]
    assert replace["band_energy_share_source"] > 0.9 and gain["band_gain_achieved"] == pytest.approx(1.3, rel=1e-4)
    assert r.fidelity["untouched_joints_max_dev_m"] < 1e-6
    assert r.report["inputs"]["arms"]["time_map"]["kind"] == "beats"


def test_euler_signals_and_uniform_stretch(dances, blend_cache_dir):
    path = _scenario(dances, "euler_stretch", [{"op": "replace", "from": "c50", "joints": "upper"}],
                     inputs=("a", "c50"), align={"length": "stretch", "root": "mean"},
                     decomposition={"representation": "euler", "seed": 0})
    r = _run(path, blend_cache_dir)
    assert r.report["inputs"]["c50"]["time_map"] == {"kind": "stretch", "factor": pytest.approx(4.98 / 8.0, rel=0.01)}
    assert r.motion.n_frames == hhtsim.read_bvh(dances / "a.bvh").n_frames
    sk = r.motion.skeleton
    lower = [sk.index(n) for n in joint_groups(sk)["lower"]]
    assert np.abs(FK(r.motion)[:, lower] - FK(r.sources["a"])[:, lower]).max() < 1e-6
    assert any(n.endswith("rotation_deg") for n in r.report["decomposition"]["channels"])
    assert r.fidelity["operations"][0]["band_energy_share_source"] > 0.99


def test_beats_from_music_and_a_fixed_grid(dances, blend_cache_dir, tmp_path):
    import soundfile as sf

    sr = 22050
    y = np.zeros(int(9.0 * sr))
    for t in np.arange(0.0, 9.0, 0.6):  # 100 BPM clicks: dance b's tempo
        i = int(t * sr)
        y[i : i + 200] = np.hanning(200) * np.sin(2 * np.pi * 1500 * np.arange(200) / sr)
    sf.write(tmp_path / "clicks.wav", y, sr)
    d = {"description": "music", "inputs": {
        "a": {"file": str(dances / "a.bvh"), "beats": {"source": "fixed", "bpm": 120.0}},
        "b": {"file": str(dances / "b.bvh"), "beats": {"audio": "clicks.wav"}}},
        "align": {"beats": True}, "decomposition": {"seed": 0},
        "operations": [{"op": "replace", "from": "b", "joints": "arms"}], "output": {"skeleton": "a"}}
    r = _run(write_scenario(d, tmp_path / "music.toml"), blend_cache_dir)
    assert r.report["inputs"]["b"]["beats"]["source"].startswith("audio")
    assert r.report["inputs"]["a"]["beats"]["tempo_bpm"] == 120.0
    assert r.report["inputs"]["b"]["time_map"]["mean_speed"] == pytest.approx(1.2, rel=0.02)


# ------------------------------------------------- other dances under the shipped names
# The shipped scenarios are run with other dances saved under their file names: rigs with
# Mixamo and 3ds Max biped names (with spaces), Z up, metres, other frame rates and tempi, a
# calibration T-pose frame 0 or none. Built from the demo dance, so nothing is downloaded.

def _rig_variant(motion, names=None, *, z_up=False, metres=False, rest_frame=False):
    """The demo dance on a renamed, Z-up and/or metre rig, optionally with a T-pose frame 0."""
    from hhtsim.motion.rotations import euler_to_matrix, matrix_to_euler
    from hhtsim.motion.skeleton import Skeleton

    sk = motion.skeleton
    v = np.array(motion.values, copy=True)
    if rest_frame:  # the zero pose (arms out: a T-pose), standing where the dance starts
        first = np.zeros_like(v[:1])
        first[0, sk.position_columns[0]] = v[0, sk.position_columns[0]]
        v = np.vstack([first, v])
    rc, pc = sk.rotation_columns[0], sk.position_columns[0]
    if z_up:  # the whole dance turned +90 deg about X through the root: Y up -> Z up
        turn = euler_to_matrix(np.array([90.0, 0.0, 0.0]), "XYZ")
        v[:, rc] = matrix_to_euler(turn @ euler_to_matrix(v[:, rc], sk.rotation_orders[0]), sk.rotation_orders[0])
        v[:, pc] = v[:, pc] @ turn.T
    scale = sk.length_unit_m if metres else 1.0
    v[:, pc] *= scale
    names = names or {n: n for n in sk.joint_names}
    new = Skeleton(tuple(names[n] for n in sk.joint_names), sk.parents, sk.offsets * scale, sk.channels,
                   sk.end_site_parents, sk.end_site_offsets * scale)
    return hhtsim.Motion(new, v, motion.fps)


@pytest.fixture(scope="module")
def other_root(tmp_path_factory, blend_dances) -> Path:
    """A data root holding the shipped scenarios' file names, none of them the original dance;
    the "salsa" is the leaning dance of ``blend_dances`` (a trend of its own: the demo dances
    share one slow drift)."""
    from test_motion_generality import BIPED, MIXAMO

    from hhtsim.motion.demo import demo_motion

    root = tmp_path_factory.mktemp("other-dances")
    files = {
        "perfume/aachan.bvh": _rig_variant(demo_motion(12.0, bpm=126, fps=60, seed=4), MIXAMO, z_up=True,
                                           metres=True, rest_frame=True),
        "cmu/60_01_scaled.bvh": _rig_variant(hhtsim.read_bvh(blend_dances / "lean.bvh"), BIPED),
        "perfume/A_test.bvh": _rig_variant(demo_motion(6.0, bpm=120, fps=24, seed=6)),
        "perfume/B_test.bvh": _rig_variant(demo_motion(7.0, bpm=128, fps=100, seed=7), MIXAMO),
        "perfume/C_test.bvh": _rig_variant(demo_motion(7.0, bpm=116, fps=30, seed=8), BIPED, rest_frame=True),
    }
    for rel, m in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        hhtsim.write_bvh(m, root / rel)
    return root


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_shipped_scenario_runs_on_other_rigs_under_its_names(path, other_root, blend_cache_dir):
    from hhtsim.edit.retarget import lowest_point_m

    r = run_blend(load_scenario(path), data_root=other_root, cache_dir=blend_cache_dir, progress=False)
    assert np.isfinite(r.motion.values).all() and r.motion.n_frames > 100
    base_file = hhtsim.read_bvh(r.report["inputs"][r.base]["path"])
    assert r.motion.skeleton == base_file.skeleton
    for name, info in r.report["inputs"].items():
        if "retarget" in info:  # every mapped bone points as in the source, whatever the rig
            assert info["retarget"]["bone_agreement"]["median_cos"] > 0.999, name
    aachan = r.report["inputs"].get("perfume") or r.report["inputs"].get("dance")
    if aachan is not None:  # the Z-up metre file with its T-pose frame 0
        assert aachan["rest_frame_dropped"] and aachan["rest_pose"] == "first frame"
    step = np.linalg.norm(np.diff(FK(r.motion)[:, 0], axis=0), axis=1) * r.motion.fps
    assert step.max() < 5.0  # m/s: the root path does not jump
    ops = r.fidelity["operations"]
    if path.stem in ("perfume_with_salsa_trend", "salsa_with_perfume_trend"):
        (op,) = ops  # nearer the intended trend than the base's own (8 s clips: fewer IMFs than the data's)
        assert op["posture_rms_to_intended_trend_m"] < 0.7 * op["posture_rms_to_base_trend_m"]
        floor = r.report["output"]["floor"]
        assert floor["mode"] == "base" and floor["standing_frames"] > 0.5
        # standing on the base dance's floor in the frames where both dances stand
        low, base_low = lowest_point_m(r.motion), lowest_point_m(r.sources[r.base])
        # the plant lock runs after the floor step and moves the feet in its fades (4 % of the
        # frames of the trend swap on other rigs)
        assert np.mean(np.abs(low - np.median(base_low)) < 0.02) >= floor["standing_frames"] - 0.06
    elif path.stem in ("perfume_upper_on_salsa_steps", "perfume_trio_exchange"):
        (op,) = ops
        assert op["band_energy_share_source"] > 0.98 and r.fidelity["untouched_joints_max_dev_m"] < 1e-6
        if path.stem == "perfume_upper_on_salsa_steps":
            assert r.report["inputs"]["perfume"]["time_map"]["kind"] == "beats"
    elif path.stem == "exaggerate_fast_primitives":
        assert ops[0]["band_gain_achieved"] == pytest.approx(1.5, rel=1e-4)
    elif path.stem == "identity":
        assert np.abs(FK(r.motion, end_sites=True) - FK(r.sources["dance"], end_sites=True)).max() < 1e-6


def test_trio_band_is_the_same_movement_at_any_frame_rate(other_root, blend_cache_dir):
    """IMF k's band halves with the frame rate; the trio scenario names its band in Hz."""
    r = run_blend(load_scenario(SCENARIOS[[p.stem for p in SCENARIOS].index("perfume_trio_exchange")]),
                  data_root=other_root, cache_dir=blend_cache_dir, progress=False)
    assert r.motion.fps == pytest.approx(24.0)
    freqs = r.report["decomposition"]["imf_freq_hz"]["a"]
    chosen = [freqs[k - 1] for k in r.report["operations"][0]["imfs"]]
    assert chosen and all(2.5 <= f < 8.0 for f in chosen)


def _fixed_beats_scenario(dances: Path, folder: Path, name: str, bpm_a: float, bpm_b: float, **inputs_b) -> Path:
    d = {"description": name, "inputs": {
        "a": {"file": str(dances / "a.bvh"), "beats": {"source": "fixed", "bpm": bpm_a}},
        "b": {"file": str(dances / "b.bvh"), "beats": {"source": "fixed", "bpm": bpm_b}, **inputs_b}},
        "align": {"beats": True}, "decomposition": {"seed": 0},
        "operations": [{"op": "replace", "from": "b", "joints": "arms"}], "output": {"skeleton": "a"}}
    return write_scenario(d, folder / f"{name}.toml")


def test_beat_warp_pairs_every_second_beat_an_octave_apart(dances, blend_cache_dir, tmp_path):
    r = _run(_fixed_beats_scenario(dances, tmp_path, "octave", 130.0, 60.0), blend_cache_dir)
    tm = r.report["inputs"]["b"]["time_map"]
    assert tm["kind"] == "beats" and tm["pairing"] == "every 2nd reference beat"
    assert tm["mean_speed"] == pytest.approx(130.0 / (2 * 60.0), rel=1e-6)  # 1.08, not 2.17


def test_too_few_beats_keep_the_dances_speed_with_a_warning(dances, blend_cache_dir, tmp_path):
    # a 1.5 s part at 30 BPM holds one beat: no grid to warp along
    path = _fixed_beats_scenario(dances, tmp_path, "weak", 120.0, 30.0, duration_s=1.5)
    with pytest.warns(UserWarning, match=r"beat alignment of b onto a skipped: 1 and \d+ beat"):
        r = _run(path, blend_cache_dir)
    assert r.report["inputs"]["b"]["time_map"]["kind"] == "identity"
    assert "keeps its own speed" in r.report["inputs"]["b"]["time_map"]["fallback"]


def test_like_accents_take_the_base_dances_joints():
    from hhtsim.edit.blend import like_accent_options

    written = {"a": {"joints": "feet", "tempo_range_bpm": (120, 240)}, "b": {}, "c": {"joints": "arms"},
               "m": {"source": "audio", "audio": "x.ogg"}, "f": {"source": "fixed", "bpm": 100.0}}
    before = {k: dict(v) for k, v in written.items()}
    opts, unlike = like_accent_options(written, "a")
    assert written == before  # the scenario's tables are not changed
    assert opts["b"]["joints"] == "feet" and "tempo_range_bpm" not in opts["b"]  # accents, not the tempo
    assert opts["c"]["joints"] == "arms" and set(unlike) == {"c", "m"}  # named otherwise / music
    assert "unlike accents" in unlike["c"] and "motion:feet/rise" in unlike["c"]
    assert like_accent_options({"a": {}, "b": {}}, "a")[1] == {}


def test_blend_json_reports_the_beat_alignment(dances, blend_cache_dir, tmp_path):
    d = {"description": "bas", "inputs": {
        "a": {"file": str(dances / "a.bvh"), "span": [0.1, 0.9], "beats": {"joints": "lower"}},
        "b": {"file": str(dances / "b.bvh")}},
        "align": {"beats": True}, "decomposition": {"seed": 0},
        "operations": [{"op": "replace", "from": "b", "joints": "arms"}], "output": {"skeleton": "a"}}
    r = _run(write_scenario(d, tmp_path / "bas.toml"), blend_cache_dir)
    a, b = r.report["inputs"]["a"]["beats"], r.report["inputs"]["b"]["beats"]
    # like accents: b tracks a's joint group; a (the base) is tracked on its part, b on its take
    assert a["settings"]["joints"] == b["settings"]["joints"] and a["accents"] == b["accents"]
    assert a["settings"]["tracked_on"] == "part" and b["settings"]["tracked_on"] == "take"
    assert r.report["inputs"]["b"]["time_map"]["dropped_fraction"] <= 0.25
    assert np.all(np.diff(a["output_beat_times_s"]) > 0)
    ba = r.report["beat_alignment"]
    assert ba["enabled"] and ba["bas_sigma_s"] == pytest.approx(0.05) and ba["music_given"] is False
    assert ba["accent_joints"] and "Head" not in ba["accent_joints"]  # the arms the operation changes
    base = ba["against"]["base"]
    assert set(base["scores"]) == {"blend", "a", "b"} and base["grid"]["of"] == "a"
    for sc in base["scores"].values():
        assert {"bas", "bas_null_p95", "resultant", "resultant_null_p95", "locked", "sigma_s"} <= set(sc)
        assert 0.0 <= sc["bas"] <= 1.0
    assert base["bas_blend_minus_base"] == pytest.approx(base["scores"]["blend"]["bas"] - base["scores"]["a"]["bas"])
    js = write_blend(r, tmp_path / "out")["json"]
    again = read_json(js)  # strict: NaN would raise
    assert again["beat_alignment"]["against"]["base"]["scores"]["blend"] == base["scores"]["blend"]


def test_beat_alignment_is_off_without_beats(dances, blend_cache_dir):
    r = _run(_scenario(dances, "nobeats", [{"op": "gain", "gain": 1.1}], inputs=("a",)), blend_cache_dir)
    assert r.report["beat_alignment"] == {"enabled": False}


@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_beats_are_measured(blend_cache_dir):
    """Issue 17.5 on Fig. 2: like accents (Perfume takes the salsa's feet), the salsa's beats
    from its 10 s part, few warp anchors dropped, and the blend's arms on the salsa's foot beats
    at least as well as the salsa's own arms (BAS within 0.02)."""
    path = SCENARIOS[[p.stem for p in SCENARIOS].index("perfume_upper_on_salsa_steps")]
    r = run_blend(load_scenario(path), data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False)
    salsa, perfume = r.report["inputs"]["salsa"], r.report["inputs"]["perfume"]
    assert perfume["beats"]["accents"] == salsa["beats"]["accents"] == "motion:feet/rise"
    assert salsa["beats"]["settings"]["tracked_on"] == "part"
    assert perfume["time_map"]["dropped_fraction"] <= 0.25 and "warning" not in perfume["time_map"]
    base = r.report["beat_alignment"]["against"]["base"]
    assert base["bas_blend_minus_base"] >= -0.02
    assert base["scores"]["perfume"]["locked"]  # the warped Perfume's arms lock onto the salsa's steps


def test_a_band_without_imfs_changes_nothing_with_a_warning(dances, blend_cache_dir):
    path = _scenario(dances, "empty_band", [{"op": "gain", "gain": 2.0, "joints": "arms",
                                             "imfs": {"min_hz": 14.5, "max_hz": 14.6}}], inputs=("a",))
    with pytest.warns(UserWarning, match=r"no IMF of a has its mean frequency in \{min_hz: 14.5, max_hz: 14.6\}"):
        r = _run(path, blend_cache_dir)
    assert np.abs(FK(r.motion) - FK(r.sources["a"])).max() < 1e-6
    assert "changes nothing" in r.fidelity["operations"][0]["skipped"] and r.report["operations"][0]["imfs"] == []


def test_still_channels_are_carried_in_the_trend_not_sifted(dances, blend_cache_dir, tmp_path):
    """Channels that move less than the capture resolution in every dance (a large rig's toes,
    fingers, helper bones) are all trend: the identity is still exact, NA-MEMD sifts fewer."""
    a = hhtsim.read_bvh(dances / "a.bvh")
    sk = a.skeleton
    v = np.array(a.values, copy=True)
    for joint, deg in (("LeftHand", 12.0), ("RightHand", -7.0), ("Head", 3.0)):
        j = sk.index(joint)
        v[:, sk.rotation_columns[j]] = deg + 1e-3 * np.sin(np.arange(len(v)))[:, None]  # 0.002 deg
    hhtsim.write_bvh(a.with_values(v), tmp_path / "still.bvh")
    d = {"description": "still", "inputs": {"a": {"file": str(tmp_path / "still.bvh")}},
         "decomposition": {"seed": 0}, "operations": [], "output": {"skeleton": "a"}}
    r = _run(write_scenario(d, tmp_path / "still.toml"), blend_cache_dir)
    trend_only = r.report["decomposition"]["trend_only_channels"]
    assert {n.split("/")[0] for n in trend_only} == {"LeftHand", "RightHand", "Head"}
    dec = r.decompositions["a"]
    cols = [dec.channel_names.index(n) for n in trend_only]
    assert np.all(dec.imfs[:, :, cols] == 0.0) and dec.n_channels == len(r.report["decomposition"]["channels"])
    assert np.abs(FK(r.motion, end_sites=True) - FK(r.sources["a"], end_sites=True)).max() < 1e-6


def test_a_clip_too_short_for_a_tempo_is_blended_unwarped_through_the_cache(blend_cache_dir, tmp_path):
    """One second of dance holds no tempo (NaN, stored as null in the cache's records)."""
    from hhtsim.motion.demo import demo_motion

    for name, bpm in (("a", 120.0), ("b", 100.0)):
        hhtsim.write_bvh(demo_motion(1.0, bpm=bpm, fps=40, seed=9), tmp_path / f"{name}.bvh")
    d = {"description": "short", "inputs": {n: {"file": f"{n}.bvh", "beats": {}} for n in ("a", "b")},
         "align": {"beats": True}, "decomposition": {"seed": 0},
         "operations": [{"op": "replace", "from": "b", "joints": "upper"}], "output": {"skeleton": "a"}}
    path = write_scenario(d, tmp_path / "short.toml")
    for _ in range(2):  # computed, then read back from the cache
        with pytest.warns(UserWarning, match="beat alignment of b onto a skipped"):
            r = _run(path, blend_cache_dir)
        assert r.report["inputs"]["b"]["time_map"]["kind"] == "identity" and np.isfinite(r.motion.values).all()
        assert np.isnan(r.report["inputs"]["b"]["beats"]["tempo_bpm"])


@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_with_bandai_as_perfume_and_iclone_as_salsa(blend_cache_dir, tmp_path):
    """Fig. 2 on two other real rigs under its names: Bandai (6 channels per joint, bones along
    X, no T-pose frame) onto iClone CC_Base (100 joints, Y-bone zero pose, 60 fps). Most of the
    iClone joints (toes, twist and ShareBone helpers) barely move: they are carried in the trend."""
    for rel, src in (("perfume/aachan.bvh", "bandai/dataset-1_dance-short_normal_001.bvh"),
                     ("cmu/60_01_scaled.bvh", "cmu/005_02.bvh")):
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / rel).symlink_to(DATA_DIR / src)
    path = SCENARIOS[[p.stem for p in SCENARIOS].index("perfume_upper_on_salsa_steps")]
    r = run_blend(load_scenario(path), data_root=tmp_path, cache_dir=blend_cache_dir, progress=False)
    perfume = r.report["inputs"]["perfume"]
    assert perfume["rest_pose"] == "zero pose" and perfume["time_map"]["kind"] == "beats"
    assert perfume["retarget"]["bone_agreement"]["median_cos"] > 0.999
    assert r.fidelity["operations"][0]["band_energy_share_source"] > 0.98
    assert r.fidelity["untouched_joints_max_dev_m"] < 1e-6
    dec = r.report["decomposition"]
    assert len(dec["trend_only_channels"]) > 0.3 * len(dec["channels"])
    assert np.isfinite(r.motion.values).all() and r.motion.skeleton.n_joints == 100


def test_a_base_dance_without_root_translation_names_the_table_and_the_fix(dances, blend_cache_dir, tmp_path):
    """An in-place clip (root with rotation channels only) as the base: a trend from a dance
    placed onto it cannot be turned and shifted; the error says which table and what to set."""
    from conftest import in_place

    from hhtsim.errors import ScenarioError
    from hhtsim.io.bvh import read_bvh, write_bvh

    still = in_place(read_bvh(dances / "a.bvh"))
    write_bvh(still, tmp_path / "still.bvh")
    write_bvh(read_bvh(dances / "lean.bvh"), tmp_path / "lean.bvh")
    d = {"description": "in place", "inputs": {"still": {"file": "still.bvh"}, "lean": {"file": "lean.bvh"}},
         "decomposition": {"seed": 0}, "operations": [{"op": "trend", "from": "lean"}],
         "output": {"skeleton": "still"}}
    path = write_scenario(d, tmp_path / "in_place.toml")
    with pytest.raises(ScenarioError, match=r"\[align\] root = 'start' places lean on the skeleton of "
                                            r"still \(still.bvh\).*set root = \"keep\""):
        _run(path, blend_cache_dir)
    d["align"] = {"root": "keep"}
    with pytest.raises(ScenarioError, match=r"\[output\] floor = 'base' on still \(still.bvh\).*set floor = \"keep\""):
        _run(write_scenario(d, tmp_path / "in_place_keep.toml"), blend_cache_dir)
    d["output"]["floor"] = "keep"
    r = _run(write_scenario(d, tmp_path / "in_place_kept.toml"), blend_cache_dir)
    assert r.motion.skeleton.channels == still.skeleton.channels  # the layout of the in-place rig
