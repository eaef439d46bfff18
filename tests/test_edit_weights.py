"""Weights that vary over time and between joint groups: keyframes, per-group trends, faded windows.

The ops on synthetic decompositions (exact arithmetic), then run_blend on the built-in demo
dances (the groups' channels exactly the source's or the base's trend, keyframed weights at the
frames, fades no steeper than their ramps), the checks before decomposing, and Fig. 2 on the
shared data (skipped without it).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import DATA_DIR, HAVE_DATA, MISSING_DATA_REASON

from hhtsim.edit import ops
from hhtsim.edit.blend import prepare_blend, run_blend
from hhtsim.errors import ParameterError, ScenarioError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.io.scenario import load_scenario, write_scenario
from hhtsim.motion.groups import joint_groups

FPS = 40.0
T = 400
REPO = Path(__file__).resolve().parents[1]
FIG2 = REPO / "scenarios" / "perfume_upper_on_salsa_steps.toml"


def _dec(seed: int) -> Decomposition:
    r = np.random.default_rng(seed)
    t = np.arange(T) / FPS
    imfs = np.stack([np.sin(2 * np.pi * f * t[:, None] + r.uniform(0, 6, 3)) for f in (6.0, 3.0, 1.0)])
    trend = np.linspace(0, 1, T)[:, None] * r.uniform(-1, 1, 3) + r.uniform(-1, 1, 3)
    return Decomposition(imfs, trend, FPS, ("a/x", "a/y", "b/x"), "na-memd", {"seed": seed})


# ------------------------------------------------------------------------------ keyframes

def test_keyframes_pass_through_their_keys_and_hold_outside():
    times, values = [1.0, 2.0, 5.0, 6.0], [0.0, 1.0, 1.0, 0.2]
    w = ops.keyframe_weights(times, values, T, FPS)
    for t, v in zip(times, values):  # the keys fall on frames (40 fps): exact there
        assert w[int(round(t * FPS))] == pytest.approx(v, abs=1e-12)
    assert np.all(w[: int(FPS)] == 0.0) and np.allclose(w[int(6 * FPS):], 0.2)
    assert w.min() >= 0.0 and w.max() <= 1.0  # no overshoot
    assert np.all(np.diff(w[40:81]) >= -1e-12) and np.all(np.diff(w[200:241]) <= 1e-12)  # monotone pieces
    assert np.allclose(w[80:201], 1.0)  # flat between equal keys
    # smooth: the first difference changes by O(1/fps^2), no kink at the keys
    assert np.abs(np.diff(w, 2)).max() < 6.0 / FPS**2


def test_two_keys_are_a_smoothstep():
    w = ops.keyframe_weights([0.5, 2.5], [0.2, 0.8], T, FPS)
    t = np.arange(T) / FPS
    u = np.clip((t - 0.5) / 2.0, 0.0, 1.0)
    np.testing.assert_allclose(w, 0.2 + 0.6 * (3 * u**2 - 2 * u**3), atol=1e-12)
    # the steepest step is the smoothstep's: 1.5 x the secant
    assert np.abs(np.diff(w)).max() <= 1.5 * 0.6 / 2.0 / FPS + 1e-12


def test_keyframe_steps_are_bounded_by_the_secants():
    times, values = [0.0, 0.3, 1.0, 4.0, 4.2], [0.0, 0.9, 0.1, 0.6, 1.0]
    w = ops.keyframe_weights(times, values, T, FPS)
    secant = np.abs(np.diff(values) / np.diff(times)).max()
    assert np.abs(np.diff(w)).max() <= 3.0 * secant / FPS  # Fritsch-Carlson: slopes <= 3 x secant


@pytest.mark.parametrize("times, values, needle", [
    ([0.0], [1.0], "at least two"),
    ([0.0, 1.0], [1.0], "at least two"),
    ([1.0, 1.0], [0.0, 1.0], "must increase"),
    ([0.0, np.nan], [0.0, 1.0], "finite"),
])
def test_keyframe_errors(times, values, needle):
    with pytest.raises(ParameterError, match=needle):
        ops.keyframe_weights(times, values, T, FPS)


# ------------------------------------------------------------------------- the operations

def test_per_channel_trend_weights_take_the_source_trend_exactly_where_1():
    a, b = _dec(1), _dec(2)
    tw = np.zeros((T, 2))
    tw[:, 0] = 1.0  # channel a/x from b, a/y kept
    out = ops.replace_imfs(a, b, [0], ["a/x", "a/y"], trend=tw)
    assert np.array_equal(out.trend[:, 0], b.trend[:, 0])
    assert np.array_equal(out.trend[:, 1:], a.trend[:, 1:])
    half = ops.replace_imfs(a, b, [0], trend=0.5)
    np.testing.assert_allclose(half.trend, 0.5 * (a.trend + b.trend), atol=1e-15)
    assert np.array_equal(ops.replace_imfs(a, b, [0], trend=True).trend, b.trend)
    assert np.array_equal(ops.replace_imfs(a, b, [0], trend=False).trend, a.trend)
    assert not a.provenance.get("edits")  # inputs never change


def test_weight_over_frames_mixes_imfs_and_scales_the_trend_weight():
    a, b = _dec(1), _dec(2)
    w = ops.keyframe_weights([1.0, 3.0], [0.0, 1.0], T, FPS)
    out = ops.replace_imfs(a, b, [1], weight=w, trend=True)
    np.testing.assert_allclose(out.imfs[1], (1 - w[:, None]) * a.imfs[1] + w[:, None] * b.imfs[1], atol=1e-15)
    np.testing.assert_allclose(out.trend, (1 - w[:, None]) * a.trend + w[:, None] * b.trend, atol=1e-15)
    assert np.array_equal(out.imfs[0], a.imfs[0])
    mixed = ops.mix_trend(a, b, w, ["b/x"])
    np.testing.assert_allclose(mixed.trend[:, 2], (1 - w) * a.trend[:, 2] + w * b.trend[:, 2], atol=1e-15)
    g = ops.scale_imfs(a, 1.0 + w, [0])
    np.testing.assert_allclose(g.imfs[0], (1.0 + w[:, None]) * a.imfs[0], atol=1e-15)
    with pytest.raises(ParameterError, match="within 0..1"):
        ops.mix_trend(a, b, 2 * w)
    with pytest.raises(ParameterError, match=r"shape \(7,\)"):
        ops.replace_imfs(a, b, weight=np.ones(7))


def test_paste_weight_multiplies_its_window():
    a, b = _dec(1), _dec(2)
    out = ops.paste_imfs(a, b, 2.0, 6.0, [0], fade_s=0.5, weight=0.5, trend=1.0)
    win = ops.window_weights(T, FPS, 2.0, 6.0, 0.5)[:, None] * 0.5
    np.testing.assert_allclose(out.imfs[0], (1 - win) * a.imfs[0] + win * b.imfs[0], atol=1e-15)
    np.testing.assert_allclose(out.trend, (1 - win) * a.trend + win * b.trend, atol=1e-15)


# ------------------------------------------------------------------------ run_blend, demo

@pytest.fixture(scope="module")
def dances(blend_dances) -> Path:
    return blend_dances


def _scenario(folder: Path, name: str, ops_, *, base="a", **output) -> Path:
    d = {"description": name, "inputs": {n: {"file": f"{n}.bvh"} for n in ("a", "b")},
         "decomposition": {"seed": 0}, "operations": list(ops_),
         "output": {"skeleton": base, "floor": "keep", "lock_plants": False, **output}}
    return write_scenario(d, folder / f"{name}.toml")


def _cols(r, joints) -> np.ndarray:
    names = r.result.channel_names
    return np.array([n.split("/", 1)[0] in set(joints) for n in names])


def test_per_group_trend_in_a_blend_is_exactly_the_sources_or_the_bases(dances, blend_cache_dir):
    op = {"op": "replace", "from": "b", "joints": "upper", "trend": {"upper": 0.0, "arms": 1.0}}
    r = run_blend(_scenario(dances, "per_group_trend", [op]), cache_dir=blend_cache_dir, progress=False)
    g = joint_groups(r.motion.skeleton)
    arms, spine, head = (_cols(r, g[k]) for k in ("arms", "spine", "head"))
    lower = _cols(r, g["lower"])
    a, b = r.decompositions["a"], r.decompositions["b"]
    assert arms.any() and spine.any() and head.any()
    assert np.array_equal(r.result.trend[:, arms], b.trend[:, arms])  # the last group wins: arms 1
    assert np.array_equal(r.result.trend[:, spine], a.trend[:, spine])
    assert np.array_equal(r.result.trend[:, head], a.trend[:, head])
    assert np.array_equal(r.result.trend[:, lower], a.trend[:, lower])  # outside the operation
    upper = arms | spine | head
    assert np.array_equal(r.result.imfs[:, :, upper], b.imfs[:, :, upper])
    rec = r.report["operations"][0]
    assert rec["trend"] == {"upper": 0.0, "arms": 1.0} and rec["weight"] == 1.0
    fid = r.fidelity["operations"][0]
    assert fid["band_energy_share_source"] > 0.999  # measured with the trend the operation left


def test_keyframed_trend_weight_follows_the_interpolation(dances, blend_cache_dir):
    keys = [[1.0, 0.0], [3.0, 1.0], [5.0, 1.0], [6.0, 0.25]]
    op = {"op": "trend", "from": "b", "joints": "arms", "weight": keys}
    r = run_blend(_scenario(dances, "keyed_trend", [op]), cache_dir=blend_cache_dir, progress=False)
    a, b = r.decompositions["a"], r.decompositions["b"]
    m = _cols(r, joint_groups(r.motion.skeleton)["arms"])
    w = ops.keyframe_weights([k[0] for k in keys], [k[1] for k in keys], r.result.n_samples, r.result.fps)
    np.testing.assert_allclose(r.result.trend[:, m], (1 - w[:, None]) * a.trend[:, m] + w[:, None] * b.trend[:, m],
                               atol=1e-14)
    for t, v in keys:  # 30 fps: the keys fall on frames
        k = int(round(t * r.result.fps))
        np.testing.assert_allclose(r.result.trend[k, m], (1 - v) * a.trend[k, m] + v * b.trend[k, m], atol=1e-14)
    assert np.array_equal(r.result.trend[:, ~m], a.trend[:, ~m])
    fid = r.fidelity["operations"][0]
    assert fid["weight"] == keys and fid["arrays_written"]["trend_max_abs_error"] < 1e-12


def test_a_faded_window_on_a_gain_is_smooth(dances, blend_cache_dir):
    fade, gain = 1.0, 2.0
    op = {"op": "gain", "gain": gain, "joints": "arms", "start_s": 2.0, "end_s": 5.0, "fade_s": fade}
    r = run_blend(_scenario(dances, "faded_gain", [op]), cache_dir=blend_cache_dir, progress=False)
    a = r.decompositions["a"]
    m = _cols(r, joint_groups(r.motion.skeleton)["arms"])
    win = ops.window_weights(a.n_samples, a.fps, 2.0, 5.0, fade)
    g = 1.0 + win * (gain - 1.0)
    np.testing.assert_allclose(r.result.imfs[:, :, m], g[None, :, None] * a.imfs[:, :, m], atol=1e-14)
    assert np.array_equal(r.result.imfs[:, :, ~m], a.imfs[:, :, ~m])
    # no step steeper than the raised-cosine ramp: (gain - 1) pi / (2 fade) per second
    assert np.abs(np.diff(g)).max() <= (gain - 1.0) * np.pi / (2 * fade) / a.fps + 1e-12
    rec = r.report["operations"][0]
    assert rec["window_s"] == [2.0, 5.0] and rec["fade_s"] == fade
    fid = r.fidelity["operations"][0]
    assert fid["expected_gain"] == pytest.approx(gain) and fid["band_gain_achieved"] == pytest.approx(gain, rel=1e-6)


def test_a_keyframed_replace_fades_the_source_in_and_out(dances, blend_cache_dir):
    keys = [[0.0, 0.0], [2.0, 1.0], [5.0, 1.0], [7.0, 0.0]]
    op = {"op": "replace", "from": "b", "joints": "arms", "weight": keys}
    r = run_blend(_scenario(dances, "keyed_replace", [op]), cache_dir=blend_cache_dir, progress=False)
    a, b = r.decompositions["a"], r.decompositions["b"]
    m = _cols(r, joint_groups(r.motion.skeleton)["arms"])
    w = ops.keyframe_weights([k[0] for k in keys], [k[1] for k in keys], a.n_samples, a.fps)[None, :, None]
    np.testing.assert_allclose(r.result.imfs[:, :, m], (1 - w) * a.imfs[:, :, m] + w * b.imfs[:, :, m], atol=1e-14)
    assert np.array_equal(r.result.trend, a.trend)
    fid = r.fidelity["operations"][0]
    assert fid["weight_full"] is False  # a mix: held to the intended mix, not to the source alone
    assert not any("correlate" in w for w in fid["warnings"])
    assert fid["arrays_written"]["corr_intended"] > 0.999


@pytest.mark.parametrize("op, needle", [
    ({"op": "replace", "from": "b", "joints": "upper", "trend": {"armz": 1.0}},
     "[operations[0]] trend.armz: joints='armz' is neither a joint nor a group (did you mean arms"),
    ({"op": "replace", "from": "b", "joints": "upper", "trend": {"legs": 1.0}},
     "[operations[0]] trend.legs: none of its joints is among the operation's joints = 'upper'"),
    ({"op": "trend", "from": "b", "weight": [[0.0, 0.0], [60.0, 1.0]]},
     "[operations[0]] weight: a keyframe at 60 s is beyond the 8.03 s output"),
    ({"op": "gain", "gain": [[0.0, 1.0], [30.0, 2.0]]}, "[operations[0]] gain: a keyframe at 30 s is beyond"),
])
def test_groups_and_keyframe_times_are_checked_before_decomposing(dances, op, needle):
    path = _scenario(dances, "bad_weights", [op])
    with pytest.raises(ScenarioError) as err:
        prepare_blend(path, progress_on=False)
    msg = str(err.value)
    assert msg.startswith(str(path)) and needle in msg and "\n" not in msg, msg


# --------------------------------------------------------------------------- Fig. 2, data

@pytest.mark.skipif(not HAVE_DATA, reason=MISSING_DATA_REASON)
def test_fig2_arms_posture_from_perfume_spine_from_the_salsa(blend_cache_dir):
    """The shipped Fig. 2 (per-group trend) on 60_01 + aachan: Perfume's hands and forearms in
    the chest frame, the salsa's spine posture (the chest relative to the pelvis as with
    trend = false, not folded as with trend = true)."""
    from hhtsim.edit.fidelity import rotation_angles_deg
    from hhtsim.edit.retarget import skeleton_roles
    from hhtsim.motion.kinematics import global_transforms

    sc = load_scenario(FIG2)
    assert dict(sc.operations[0].get("trend").to_toml()) == {"arms": 1.0, "spine": 0.0, "head": 0.0}
    with pytest.warns(UserWarning, match="correlate"):  # the salsa's whole upper-body posture
        off = run_blend(_with_trend(sc, False), data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False)
    r = run_blend(sc, data_root=DATA_DIR, cache_dir=blend_cache_dir, progress=False)
    op, op_off = r.fidelity["operations"][0], off.fidelity["operations"][0]
    assert op["end_effector_corr_source"] > 0.9 > op_off["end_effector_corr_source"]
    for j in ("lHand", "rHand", "lForeArm", "rForeArm"):
        assert op["end_effector_corr_by_joint"][j]["source"] > 0.99
    assert op["posture_angle_to_source_deg"] < op_off["posture_angle_to_source_deg"]
    assert not r.fidelity["warnings"]
    sk = r.motion.skeleton
    roles = skeleton_roles(sk)
    pel, chest = sk.index(roles["pelvis"]), sk.index(roles["chest"])

    def chest_in_pelvis(m):
        R = global_transforms(m)[0]
        return np.einsum("tji,tjk->tik", R[:, pel], R[:, chest])

    fold = rotation_angles_deg(chest_in_pelvis(r.motion), chest_in_pelvis(r.sources["salsa"]))
    fold_off = rotation_angles_deg(chest_in_pelvis(off.motion), chest_in_pelvis(off.sources["salsa"]))
    np.testing.assert_allclose(fold, fold_off, atol=1e-6)  # the spine as with trend = false
    assert fold.mean() < 25.0


def _with_trend(sc, trend):
    from hhtsim.io.scenario import scenario_from_dict

    d = sc.to_dict()
    d["operations"][0]["trend"] = trend
    return scenario_from_dict(d, base_dir=sc.base_dir, source=sc.source)
