"""hhtsim.beats.score and kinematic accents: Bailando's BAS and the circular phase lock, each
against its seeded null, on arrays and on ``demo_motion`` (a dance at a known tempo)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hhtsim.beats import (
    BAS_SIGMA_S,
    beat_alignment,
    beat_alignment_score,
    beat_phases,
    fixed_beats,
    kinematic_beats_s,
    resultant_length,
)
from hhtsim.beats.score import alignment_null
from hhtsim.errors import ParameterError
from hhtsim.motion.demo import demo_motion

GRID = np.arange(40) * 0.5 + 0.25  # 120 BPM over 20 s
WINDOW = (0.0, 20.0)


def test_bas_is_bailandos_formula():
    assert BAS_SIGMA_S == pytest.approx(3 / 60)  # 3 frames at 60 fps
    # one reference beat 0.05 s (one sigma) from the nearest motion beat: exp(-1/2)
    assert beat_alignment_score([1.05, 3.0], [1.0]) == pytest.approx(np.exp(-0.5))
    # averaged over the *reference* beats: an extra motion beat costs nothing
    assert beat_alignment_score([1.0, 2.0, 2.7], [1.0, 2.0]) == pytest.approx(1.0)
    assert beat_alignment_score([], [1.0]) == 0.0 and np.isnan(beat_alignment_score([1.0], []))
    with pytest.raises(ParameterError, match="sigma_s"):
        beat_alignment_score([1.0], [1.0], sigma_s=0.0)


def test_phases_and_resultant():
    ph = beat_phases([0.25, 0.5, 0.625, 10.0, 0.0], [0.25, 0.75, 1.25])  # 10 s and 0 s: off the grid
    assert ph == pytest.approx([0.0, np.pi, 3 * np.pi / 2])
    assert resultant_length([0.3, 0.3, 0.3]) == pytest.approx(1.0)
    assert resultant_length([0.0, np.pi]) == pytest.approx(0.0, abs=1e-12)
    assert np.isnan(resultant_length([]))
    with pytest.raises(ParameterError, match="at least 2"):
        beat_phases([1.0], [1.0])


def test_aligned_accents_score_high_and_lock_above_the_null():
    rng = np.random.default_rng(3)
    accents = GRID + rng.normal(0.0, 0.02, GRID.size)  # on the beat, 20 ms jitter
    r = beat_alignment(accents, GRID, WINDOW)
    assert r["bas"] > 0.8 and r["bas"] > r["bas_null_p95"]
    assert r["resultant"] > 0.9 and r["resultant"] > r["resultant_null_p95"] and r["locked"]
    assert abs(r["mean_phase_deg"]) < 10
    # a lock a quarter beat late is a lock too, though BAS misses it
    late = beat_alignment(accents + 0.125, GRID, WINDOW)
    assert late["locked"] and late["mean_phase_deg"] == pytest.approx(90, abs=10)
    assert late["bas"] < late["bas_null_p95"]


def test_shuffled_accents_score_at_chance():
    rng = np.random.default_rng(4)
    accents = np.sort(rng.uniform(*WINDOW, GRID.size))
    r = beat_alignment(accents, GRID, WINDOW)
    assert r["bas"] < r["bas_null_p95"] and abs(r["bas"] - r["bas_null_mean"]) < 0.15
    assert r["resultant"] < r["resultant_null_p95"] and r["locked"] is False
    # the null: about 1 / sqrt(n) for n phases (Rayleigh), its 95th percentile near sqrt(3 / n)
    assert r["resultant_null_p95"] == pytest.approx(np.sqrt(3 / r["n_phases"]), rel=0.2)


def test_null_is_seeded_and_does_not_change_its_inputs():
    accents = GRID + 0.01
    before = accents.copy()
    a = alignment_null(accents, GRID, WINDOW, n_draws=50, seed=7)
    b = alignment_null(accents, GRID, WINDOW, n_draws=50, seed=7)
    c = alignment_null(accents, GRID, WINDOW, n_draws=50, seed=8)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and not np.array_equal(a[0], c[0])
    assert np.array_equal(accents, before)
    assert beat_alignment(accents, GRID, WINDOW) == beat_alignment(accents, GRID, WINDOW)


def test_report_is_strict_json_without_beats_or_accents():
    for accents, grid in (([], GRID), ([1.0, 2.0], [3.0]), ([1.0], [])):
        r = beat_alignment(accents, grid, WINDOW)
        json.dumps(r, allow_nan=False)  # None, never NaN
        assert r["resultant"] is None and r["locked"] is None


@pytest.fixture(scope="module")
def demo():
    return demo_motion(16.0, bpm=120, fps=60, seed=1)


def test_demo_accents_lock_to_its_tempo_and_not_to_another(demo):
    accents = kinematic_beats_s(demo)
    assert np.median(np.diff(accents)) == pytest.approx(0.5, abs=0.02)  # one accent per beat
    on = beat_alignment(accents, fixed_beats(120, 16.0).beat_times_s, (0.0, 16.0))
    assert on["locked"] and on["resultant"] > 0.8 and on["bas"] > on["bas_null_p95"]
    off = beat_alignment(accents, fixed_beats(97, 16.0).beat_times_s, (0.0, 16.0))
    assert not off["locked"] and off["bas"] < off["bas_null_p95"]


def test_kinematic_beats_any_frame_rate_and_checks(demo):
    slow = demo_motion(16.0, bpm=120, fps=30, seed=1)
    a, b = kinematic_beats_s(demo), kinematic_beats_s(slow)
    assert abs(a.size - b.size) <= 2  # smoothing in seconds: the same minima at any rate
    assert np.all(np.diff(kinematic_beats_s(demo, joints="arms")) > 0)
    with pytest.raises(ParameterError, match="Motion"):
        kinematic_beats_s(np.zeros((10, 3)))
    with pytest.raises(ParameterError, match="smooth_s"):
        kinematic_beats_s(demo, smooth_s=-1.0)
