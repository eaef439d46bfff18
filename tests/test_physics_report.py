"""QualityReport (strict JSON round trip, fingerprint), Thresholds (scaling, unknown keys),
the penalty formula and the verdict."""

from __future__ import annotations

import math

import numpy as np
import pytest
from physics_clips import clip

from hhtsim.errors import ParameterError
from hhtsim.io.jsonio import loads_strict
from hhtsim.physics import check_motion
from hhtsim.physics.penalty import judge, penalty
from hhtsim.physics.report import QualityReport, read_report
from hhtsim.physics.thresholds import (
    DEFAULT_WEIGHTS,
    LIMIT_KEYS,
    Thresholds,
    read_thresholds,
)

ISSUE_KEYS = ("skating_mm_per_contact_frame", "skating_total_m", "skate_ratio",
              "ground_penetration_max_mm", "ground_penetration_mean_mm", "floating_mean_mm",
              "self_penetration_max_mm", "self_penetration_frames", "pfc", "root_residual_bw_p95",
              "penalty")


@pytest.fixture(scope="module")
def walk_report():
    c = clip("bandai/dataset-1_walk_normal_001.bvh")
    return c, check_motion(c.motion, c.humanoid, progress=False)


def test_report_json_is_strict_and_round_trips(walk_report, tmp_path):
    c, rep = walk_report
    path = rep.write(tmp_path / "q.json")
    data = loads_strict(path.read_text())
    assert data["format"] == "hhtsim.quality"
    assert set(ISSUE_KEYS) <= set(data["summary"])
    assert data["verdict"] in ("pass", "fail") and data["thresholds"]["contact_height_m"] == 0.012
    back = read_report(path)
    assert back.verdict == rep.verdict and back.penalty == pytest.approx(rep.penalty)
    for k in ("contact_left", "sliding_right", "skate_left_mm", "ground_penetration_mm",
              "self_penetration_mm", "root_residual_bw"):
        np.testing.assert_array_equal(back.series[k], rep.series[k])
        assert len(rep.series[k]) == c.motion.n_frames
    assert back.series["contact_left"].dtype == bool
    assert back.self_penetration_events == rep.self_penetration_events


def test_report_knows_its_motion(walk_report, tmp_path):
    import hhtsim

    c, rep = walk_report
    assert rep.matches(c.motion)
    # the same motion written to BVH (10 significant digits, frame time too) and read back
    resampled = hhtsim.resample(c.motion, 120.0)  # a frame time of 1/120 s does not round trip
    rep120 = check_motion(resampled, c.humanoid, dynamics=False, progress=False)
    back = hhtsim.read_bvh(hhtsim.write_bvh(resampled, tmp_path / "walk120.bvh"))
    assert back.fps != resampled.fps or not np.array_equal(back.values, resampled.values)
    assert rep120.matches(back)
    # any real change is another motion: one value of one frame, one frame less, another rate
    moved = c.motion.values.copy()
    moved[5, 0] += 1e-3 * (1.0 + np.abs(moved[:, 0]).max())
    assert not rep.matches(c.motion.with_values(moved))
    assert not rep.matches(c.motion.with_values(c.motion.values[:-1]))
    assert not rep.matches(c.motion.replace(fps=c.motion.fps * 1.001))


def test_not_a_report_is_refused(tmp_path):
    p = tmp_path / "x.json"
    p.write_text('{"format": "something else"}')
    with pytest.raises(ParameterError, match="not an hhtsim quality report"):
        read_report(p)
    with pytest.raises(ParameterError, match="malformed quality report"):
        QualityReport.from_json({"format": "hhtsim.quality", "summary": {}})


def test_penalty_is_the_documented_weighted_sum(walk_report):
    c, rep = walk_report
    th, H = rep.thresholds, c.humanoid.height_m
    fps = c.motion.fps
    expected = sum(DEFAULT_WEIGHTS[k] * rep.summary[k] / th.limit(k, H, fps) for k in LIMIT_KEYS
                   if math.isfinite(rep.summary[k]))
    assert rep.penalty == pytest.approx(expected, rel=1e-12)
    assert rep.summary["penalty"] == rep.penalty
    at_limits = {k: th.limit(k, H, fps) for k in LIMIT_KEYS}
    assert penalty(at_limits, th, H, fps)[0] == pytest.approx(1.0)  # the weights sum to 1
    verdict, failures, missing = judge({**at_limits, "pfc": 1.01 * at_limits["pfc"]}, th, H, fps)
    assert verdict == "fail" and [f["metric"] for f in failures] == ["pfc"] and not missing


def test_limits_scale_with_height():
    th = Thresholds()
    assert th.limit("skating_mm_per_contact_frame", 0.85) == pytest.approx(0.5 * th.max_skating_mm_per_contact_frame)
    assert th.limit("pfc", 0.85) == pytest.approx(0.25 * th.max_pfc)
    assert th.limit("skate_ratio", 0.85) == th.max_skate_ratio
    assert th.limit("skating_mm_per_contact_frame", 1.7, fps=120.0) == pytest.approx(
        0.25 * th.max_skating_mm_per_contact_frame)  # 4 x the frames for the same speed
    fixed = Thresholds(scale_with_height=False)
    assert fixed.limit("floating_mean_mm", 0.85) == fixed.max_floating_mean_mm


def test_thresholds_reject_unknown_keys_and_bad_values(tmp_path):
    with pytest.raises(ParameterError, match="unknown key 'max_skatin'.*valid keys: contact_height_m"):
        Thresholds.from_dict({"max_skatin": 1.0})
    with pytest.raises(ParameterError, match="hysteresis=0.5 must be >= 1"):
        Thresholds.from_dict({"hysteresis": 0.5})
    with pytest.raises(ParameterError, match="unknown weights"):
        Thresholds.from_dict({"weights": {"speed": 1.0}})
    p = tmp_path / "t.toml"
    p.write_text("[check]\nmax_pfc = 1.5\n[check.weights]\npfc = 0.5\n")
    th = read_thresholds(p)
    assert th.max_pfc == 1.5 and th.weights["pfc"] == 0.5 and th.weights["skate_ratio"] == DEFAULT_WEIGHTS["skate_ratio"]
    p.write_text("max_pfc = [1]\n")
    with pytest.raises(ParameterError, match="max_pfc=.*must be a finite number"):
        read_thresholds(p)


def test_default_thresholds_pass_every_unedited_real_clip():
    from conftest import MISSING_DATA_REASON, REAL_BVH
    from physics_clips import relative

    if not REAL_BVH:
        pytest.skip(MISSING_DATA_REASON)
    for path in REAL_BVH:  # with the humanoid ``hhtsim check FILE`` uses (models/ or fitted)
        c = clip(relative(path))
        rep = check_motion(c.motion, progress=False)
        assert rep.verdict == "pass", (path.name, rep.failures)


def test_relative_gate_is_a_difference_from_the_worst_source():
    th = Thresholds(relative=True)
    H, fps = 1.7, 30.0
    limits = th.limits(H, fps)
    m = {k: th.margin(k, H, fps) for k in limits}
    src_a = {k: 0.5 * v for k, v in limits.items()}
    src_b = {**src_a, "pfc": 2.0 * limits["pfc"], "skate_ratio": float("nan")}
    gate = th.relative_to([src_a, src_b])
    assert gate.sources["pfc"] == pytest.approx(2.0 * limits["pfc"])  # the worse source
    assert gate.sources["skate_ratio"] == pytest.approx(src_a["skate_ratio"])  # NaN left out
    # a limit the source breaks is excused only up to its value plus the margin
    assert gate.gate_limit("pfc", H, fps) == pytest.approx(2.0 * limits["pfc"] + m["pfc"])
    # below the limit, the source plus the margin (stricter than the absolute gate) ...
    assert gate.gate_limit("skate_ratio", H, fps) == pytest.approx(src_a["skate_ratio"] + m["skate_ratio"])
    # ... and never above the limit the source keeps
    near = th.relative_to([{**src_a, "floor_sink_mm": limits["floor_sink_mm"] - 0.1 * m["floor_sink_mm"]}])
    assert near.gate_limit("floor_sink_mm", H, fps) == pytest.approx(limits["floor_sink_mm"])
    same = judge(src_b, gate, H, fps)
    assert same[0] == "pass"  # a motion no worse than its worst source
    worse = {**src_a, "skate_ratio": src_a["skate_ratio"] + 1.5 * m["skate_ratio"]}
    verdict, failures, _ = judge(worse, gate, H, fps)
    assert verdict == "fail" and [f["metric"] for f in failures] == ["skate_ratio"]
    assert failures[0]["gate"] == "relative" and failures[0]["source"] == gate.sources["skate_ratio"]
    assert judge(worse, th, H, fps)[0] == "pass"  # the absolute gate alone lets it through
    assert penalty(worse, gate, H, fps) == penalty(worse, th, H, fps)  # absolute limits
    # off by default, and unchanged without sources
    assert Thresholds().relative_to([src_b]) == Thresholds() and th.relative_to([]) is th
    back = Thresholds.from_dict(gate.to_dict())
    assert dict(back.sources) == dict(gate.sources) and back.relative
    assert Thresholds(source_factor=1.25).relative  # hhtsim 0.2 scenario files turn it on


def test_relative_gate_settings_are_checked():
    with pytest.raises(ParameterError, match="source_factor=0.5 must be 0 .off. or >= 1"):
        Thresholds.from_dict({"source_factor": 0.5})
    with pytest.raises(ParameterError, match="unknown allow \\['speed'\\]"):
        Thresholds.from_dict({"allow": {"speed": 1.0}})
    with pytest.raises(ParameterError, match="allow.pfc=-1.0 must be a finite number >= 0"):
        Thresholds.from_dict({"allow": {"pfc": -1.0}})
    th = Thresholds.from_dict({"allow": {"pfc": 100.0}})
    assert judge({k: 0.0 for k in LIMIT_KEYS} | {"pfc": 99.0}, th, 1.7)[0] == "pass"
