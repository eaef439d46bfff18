"""hhtsim.beats: tempo and beats from music and from motion, downbeats, segmentation.

Real audio and mocap live outside the repository: ``../shared/data`` beside the repo (or
``HHTSIM_SHARED_DATA``); tests that need them skip with the reason. Everything else runs on
signals made here (click tracks) and on ``demo_motion`` (a dance at a known tempo).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hhtsim.beats import (
    AudioError,
    Beats,
    Segments,
    beats_from_audio,
    beats_from_motion,
    fixed_beats,
    load_audio,
    motion_onset_envelope,
    segment,
    segment_bounds_s,
)
from hhtsim.errors import HHTSimError, ParameterError
from hhtsim.motion.demo import demo_motion

SR = 22050


def _data_dir() -> Path:
    env = os.environ.get("HHTSIM_SHARED_DATA")
    return Path(env).expanduser() if env else Path(__file__).resolve().parents[2] / "shared" / "data"


DATA = _data_dir()
CHOICE = DATA / "audio" / "admiralbob77_-_Choice_-_Drum-bass.ogg"
TRUMPET = DATA / "audio" / "sorohanro_-_solo-trumpet-06.ogg"
AACHAN = DATA / "perfume" / "aachan.bvh"


def _need(path: Path) -> Path:
    if not path.is_file():
        pytest.skip(f"{path} not found: real-data tests need ../shared/data (or set HHTSIM_SHARED_DATA)")
    return path


def _within(value: float, target: float, rel: float) -> bool:
    return abs(value - target) <= rel * target


# --- shared, computed once per module (librosa import + numba JIT are the slow part) ---


@pytest.fixture(scope="module")
def librosa():
    return pytest.importorskip("librosa")


@pytest.fixture(scope="module")
def clicks_120(librosa) -> np.ndarray:
    """20 s of 1 kHz clicks every 0.5 s (120 BPM), 22050 Hz."""
    return librosa.clicks(times=np.arange(0.0, 20.0, 0.5), sr=SR, length=20 * SR)


@pytest.fixture(scope="module")
def click_beats(clicks_120) -> Beats:
    return beats_from_audio(clicks_120, sr=SR)


@pytest.fixture(scope="module")
def demo_120() -> "object":
    return demo_motion(20.0, bpm=120.0, fps=30.0)


@pytest.fixture(scope="module")
def demo_beats(demo_120) -> Beats:
    return beats_from_motion(demo_120)


# --- import cost ---


def test_importing_hhtsim_beats_does_not_import_librosa():
    code = "import sys, hhtsim.beats; print('librosa' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


# --- music ---


def test_click_track_tempo_within_2_percent_at_hop_256(click_beats):
    assert _within(click_beats.tempo_bpm, 120.0, 0.02), click_beats
    # Beat times are not quantised like the tempo: spacing 0.5 s to about one 11.6 ms frame.
    np.testing.assert_allclose(click_beats.intervals_s(), 0.5, atol=0.012)
    assert _within(click_beats.median_tempo_bpm, 120.0, 0.01)
    assert click_beats.source == "audio:<array>"
    assert click_beats.settings["hop_length"] == 256
    assert click_beats.duration_s == pytest.approx(20.0)


def test_click_beats_sit_on_the_clicks(click_beats):
    # Every tracked beat is on a click: onset detection puts it 1-2 frames (11.6 ms) late.
    lag = click_beats.beat_times_s[:, None] - np.arange(0.0, 20.0, 0.5)[None, :]
    nearest = lag[np.arange(lag.shape[0]), np.abs(lag).argmin(axis=1)]
    assert np.all((nearest >= 0.0) & (nearest < 2 * 256 / SR))
    assert click_beats.n_beats >= 35


def test_fixed_tempo_runs_the_dp_at_that_bpm(clicks_120):
    b = beats_from_audio(clicks_120, sr=SR, bpm=60.0)
    assert b.tempo_bpm == 60.0
    assert b.settings["bpm"] == 60.0
    # At 60 BPM on 120 BPM clicks the DP takes every other click.
    assert _within(b.median_tempo_bpm, 60.0, 0.02)


def test_audio_file_roundtrip_wav_and_flac_with_resampling(tmp_path, clicks_120):
    import soundfile as sf

    librosa = pytest.importorskip("librosa")
    y44 = librosa.resample(clicks_120, orig_sr=SR, target_sr=44100)
    stereo = np.stack([y44, y44], axis=1)  # (n, 2), time first like soundfile
    for ext in ("wav", "flac"):
        path = tmp_path / f"clicks.{ext}"
        sf.write(path, stereo, 44100)
        y, sr = load_audio(path)
        assert sr == SR and y.ndim == 1 and y.dtype == np.float32
        assert abs(y.size - 20 * SR) <= 2
        b = beats_from_audio(path)
        assert _within(b.tempo_bpm, 120.0, 0.02)
        assert b.source == f"audio:{path}"
    y, sr = load_audio(tmp_path / "clicks.wav", sr=None)
    assert sr == 44100


def test_choice_about_136_bpm_with_a_downbeat_every_4():
    b = beats_from_audio(_need(CHOICE))
    assert _within(b.tempo_bpm, 136.0, 0.02), b
    strong = np.flatnonzero(b.strong)
    assert np.all(np.diff(strong) == 4) and strong[0] < 4


def test_trumpet_octave_error_and_how_to_avoid_it():
    path = _need(TRUMPET)
    assert beats_from_audio(path).tempo_bpm > 160.0  # the known double-tempo answer (90 stated)
    hinted = beats_from_audio(path, start_bpm=90.0)
    assert 80.0 <= hinted.tempo_bpm <= 100.0, hinted
    ranged = beats_from_audio(path, tempo_range_bpm=(60.0, 120.0))
    assert 80.0 <= ranged.tempo_bpm <= 100.0, ranged
    fixed = beats_from_audio(path, bpm=90.0, trim=False)
    assert fixed.tempo_bpm == 90.0
    assert _within(float(np.median(fixed.intervals_s())), 60.0 / 90.0, 0.1)


def test_silence_gives_no_beats_and_one_segment():
    b = beats_from_audio(np.zeros(3 * SR), sr=SR)
    assert b.n_beats == 0 and np.isnan(b.tempo_bpm) and np.isnan(b.median_tempo_bpm)
    assert "no onsets" in b.note and not b.has_tempo
    segs = segment(90, 30.0, b)
    assert segs.as_list() == [(0, 90)] and not segs.complete.any()


# --- motion ---


@pytest.mark.parametrize("fps", [30.0, 60.0])
@pytest.mark.parametrize("bpm", [100.0, 120.0, 140.0])
def test_demo_motion_tempo_within_2_percent(bpm, fps):
    b = beats_from_motion(demo_motion(20.0, bpm=bpm, fps=fps))
    assert _within(b.tempo_bpm, bpm, 0.02), b
    assert _within(b.median_tempo_bpm, bpm, 0.02), b
    assert b.source == "motion"


def test_motion_onset_envelope_shape_range_and_no_mutation(demo_120):
    before = demo_120.values.copy()
    env, rate = motion_onset_envelope(demo_120)
    assert rate == 100.0
    last_frame_s = (demo_120.n_frames - 1) / demo_120.fps
    assert env.shape == (int(np.floor(last_frame_s * 100 + 1e-9)) + 1,)
    assert env.min() >= 0.0 and env.max() == pytest.approx(1.0)
    np.testing.assert_array_equal(demo_120.values, before)
    feet, _ = motion_onset_envelope(demo_120, joints=["LeftFoot", "RightFoot"], kind="fall")
    assert feet.shape == env.shape


def test_motionless_clip_has_no_beats(demo_120):
    still = demo_120.with_values(np.broadcast_to(demo_120.values[:1], demo_120.values.shape))
    env, _ = motion_onset_envelope(still)
    assert not env.any()
    b = beats_from_motion(still)
    assert b.n_beats == 0 and np.isnan(b.tempo_bpm) and "no onsets" in b.note


def test_tempo_range_is_a_soft_preference():
    # 75 BPM lies just below the default (80, 160) preference and is still found.
    b = beats_from_motion(demo_motion(20.0, bpm=75.0, fps=30.0))
    assert _within(b.tempo_bpm, 75.0, 0.03), b
    assert b.settings["tempo_range_bpm"] == (80.0, 160.0)


def test_fixed_tempo_from_motion(demo_120):
    b = beats_from_motion(demo_120, bpm=120.0)
    assert b.tempo_bpm == 120.0 and _within(b.median_tempo_bpm, 120.0, 0.02)


def test_perfume_about_130_bpm():
    from hhtsim import read_bvh

    m = read_bvh(_need(AACHAN))
    b = beats_from_motion(m.with_values(m.values[1:]))  # frame 0 is a T-pose
    assert _within(b.tempo_bpm, 130.0, 0.03), b  # the paper reports about 130 BPM


# --- downbeats ---


@pytest.mark.parametrize("beats_per_bar", [1, 3, 4])
def test_strong_beats_every_beats_per_bar(demo_120, beats_per_bar):
    b = beats_from_motion(demo_120, beats_per_bar=beats_per_bar)
    strong = np.flatnonzero(b.strong)
    assert strong[0] < beats_per_bar
    assert np.all(np.diff(strong) == beats_per_bar)
    assert np.all(b.bar_position[strong] == 0)
    assert b.bar_position.max() == beats_per_bar - 1
    np.testing.assert_array_equal(b.downbeat_times_s, b.beat_times_s[strong])


def test_click_downbeats_follow_the_accented_click(librosa):
    # Every 4th click is louder and lower (a "kick"): the bar phase must land on it.
    times = np.arange(0.25, 20.0, 0.5)
    kick = np.arange(times.size) % 4 == 2
    y = librosa.clicks(times=times[~kick], sr=SR, length=20 * SR, click_freq=1500.0) * 0.3
    y = y + librosa.clicks(times=times[kick], sr=SR, length=20 * SR, click_freq=80.0, click_duration=0.15)
    b = beats_from_audio(y, sr=SR)
    down = b.downbeat_times_s
    assert down.size >= 8
    # Within a few envelope frames of a kick (the next wrong candidate is 0.5 s away).
    assert np.abs(down[:, None] - times[kick][None, :]).min(axis=1).max() < 0.05


# --- segmentation ---


@pytest.mark.parametrize("per", ["beat", "bar"])
def test_segments_cover_the_clip_without_gaps(demo_120, demo_beats, per):
    segs = segment(demo_120, None, demo_beats, per=per)
    assert isinstance(segs, Segments)
    T = demo_120.n_frames
    assert segs.starts[0] == 0 and segs.ends[-1] == T
    np.testing.assert_array_equal(segs.starts[1:], segs.ends[:-1])
    assert np.all(segs.ends > segs.starts)
    assert sum(b - a for a, b in segs) == T
    cuts = demo_beats.beat_times_s if per == "beat" else demo_beats.downbeat_times_s
    np.testing.assert_array_equal(segs.bounds_frames[1:-1], np.rint(cuts * demo_120.fps))
    assert segs.complete.sum() == cuts.size - 1  # one complete primitive between each pair
    period = 0.5 * (1 if per == "beat" else 4)
    np.testing.assert_allclose(segs.durations_s[segs.complete], period, atol=0.15 * period)


def test_segment_from_frame_count_and_bounds_in_seconds(demo_beats):
    segs = segment(601, 30.0, demo_beats, per="bar")
    bounds = segment_bounds_s(demo_beats, per="bar")
    assert bounds[0] == 0.0 and bounds[-1] == pytest.approx(demo_beats.duration_s)
    np.testing.assert_allclose(segs.bounds_s, bounds, atol=0.5 / 30.0)
    assert len(segs.slices()) == len(segs)


def test_fixed_beats_grid_and_segments():
    b = fixed_beats(120.0, 4.0, offset_s=0.1, beats_per_bar=4, downbeat=1)
    np.testing.assert_allclose(b.beat_times_s, 0.1 + 0.5 * np.arange(8))
    assert b.strong.tolist() == [False, True, False, False, False, True, False, False]
    assert b.source == "fixed" and b.tempo_bpm == 120.0
    assert segment(200, 50.0, b, per="bar").as_list() == [(0, 30), (30, 130), (130, 200)]


def test_beats_are_immutable(click_beats):
    with pytest.raises(ValueError):
        click_beats.beat_times_s[0] = 1.0
    with pytest.raises(ValueError):
        click_beats.strong[0] = True
    with pytest.raises(TypeError):
        click_beats.settings["tightness"] = 1.0


# --- bad inputs ---


def test_missing_audio_file_names_it(tmp_path):
    path = tmp_path / "no_such_song.ogg"
    with pytest.raises(AudioError, match="no_such_song.ogg: no such file"):
        beats_from_audio(path)
    with pytest.raises(HHTSimError, match="no_such_song.ogg"):
        load_audio(str(path))


@pytest.mark.parametrize("content", [b"", b"HIERARCHY\nROOT Hips\n"])
def test_non_audio_file_names_it(tmp_path, content):
    path = tmp_path / "not_audio.wav"
    path.write_bytes(content)
    with pytest.raises(AudioError, match=r"not_audio\.wav: cannot read as audio"):
        load_audio(path)


def test_directory_is_not_audio(tmp_path):
    with pytest.raises(AudioError, match="is a directory"):
        load_audio(tmp_path)


def test_audio_with_no_samples_names_it(tmp_path):
    import soundfile as sf

    path = tmp_path / "empty.wav"
    sf.write(path, np.zeros(0), SR)
    with pytest.raises(AudioError, match=r"empty\.wav: contains no audio samples"):
        load_audio(path)


@pytest.mark.parametrize("bpm", [0.0, -120.0, float("nan")])
def test_bad_bpm(clicks_120, demo_120, bpm):
    with pytest.raises(ParameterError, match="bpm="):
        beats_from_audio(clicks_120, sr=SR, bpm=bpm)
    with pytest.raises(ParameterError, match="bpm="):
        beats_from_motion(demo_120, bpm=bpm)
    with pytest.raises(ParameterError, match="bpm="):
        fixed_beats(bpm, 4.0)


@pytest.mark.parametrize("beats_per_bar", [0, -1, 2.5, True])
def test_bad_beats_per_bar(clicks_120, demo_120, beats_per_bar):
    with pytest.raises(ParameterError, match="beats_per_bar="):
        beats_from_audio(clicks_120, sr=SR, beats_per_bar=beats_per_bar)
    with pytest.raises(ParameterError, match="beats_per_bar="):
        beats_from_motion(demo_120, beats_per_bar=beats_per_bar)


def test_other_bad_parameters(clicks_120, demo_120, demo_beats):
    with pytest.raises(ParameterError, match="sr .* required"):
        beats_from_audio(clicks_120)
    with pytest.raises(ParameterError, match=r"\(n_channels, n_samples\).*y\.T"):
        beats_from_audio(np.stack([clicks_120, clicks_120]), sr=SR)
    with pytest.raises(ParameterError, match="hop_length="):
        beats_from_audio(clicks_120, sr=SR, hop_length=0)
    with pytest.raises(ParameterError, match="start_bpm="):
        beats_from_motion(demo_120, start_bpm=0)
    with pytest.raises(ParameterError, match="tempo_range_bpm="):
        beats_from_motion(demo_120, tempo_range_bpm=(160, 80))
    with pytest.raises(ParameterError, match="kind="):
        motion_onset_envelope(demo_120, kind="speed")
    with pytest.raises(ParameterError, match="per="):
        segment(demo_120, None, demo_beats, per="phrase")
    with pytest.raises(ParameterError, match="fps=.* differs"):
        segment(demo_120, 60.0, demo_beats)
    with pytest.raises(ParameterError, match="fps is required"):
        segment(100, None, demo_beats)
    with pytest.raises(ParameterError, match="beats is required"):
        segment(demo_120)
    with pytest.raises(ParameterError, match="must be a hhtsim Motion"):
        beats_from_motion(np.zeros((100, 3)))


# --- issue 11: short clips, music shorter than the dance, joint groups, spans per beat ---


def test_clip_too_short_for_a_tempo_gets_none_with_the_reason():
    """30 frames used to give a number; now NaN and a note, unless a tempo is given."""
    clip = demo_motion(20.0, bpm=120.0, fps=40.0)
    short = clip.with_values(clip.values[:30])
    b = beats_from_motion(short)
    assert np.isnan(b.tempo_bpm) and b.n_beats == 0
    assert "0.75 s is too short to estimate a tempo" in b.note and "80 BPM" in b.note
    fixed = beats_from_motion(short, bpm=120.0)
    assert fixed.tempo_bpm == 120.0 and fixed.note is None
    y = np.zeros(SR * 2, dtype=np.float32)
    y[:: SR // 2] = 1.0
    assert "too short" in beats_from_audio(y, sr=SR).note


def test_max_duration_limits_music_to_the_overlap():
    import librosa

    y = librosa.clicks(times=np.arange(0, 20, 0.5), sr=SR, length=20 * SR)
    b = beats_from_audio(y, sr=SR, max_duration_s=8.0)
    assert b.duration_s == pytest.approx(8.0) and b.beat_times_s.max() < 8.0
    assert b.settings["audio_duration_s"] == pytest.approx(20.0)
    assert _within(b.tempo_bpm, 120.0, 0.02)


def test_motion_beats_from_a_joint_group(demo_120):
    from hhtsim import select_joints

    feet = select_joints(demo_120.skeleton, "feet")
    assert select_joints(demo_120, "feet") == feet  # a Motion works as well as its Skeleton
    b = beats_from_motion(demo_120, joints="feet")
    assert b.settings["joints"] == feet and _within(b.tempo_bpm, 120.0, 0.02)
    env_group, _ = motion_onset_envelope(demo_120, joints="feet")
    env_names, _ = motion_onset_envelope(demo_120, joints=list(feet))
    np.testing.assert_array_equal(env_group, env_names)
    with pytest.raises(ParameterError, match="neither a joint nor a group"):
        beats_from_motion(demo_120, joints="tail")


def test_beat_spans_one_per_beat_with_times():
    from hhtsim.beats import beat_spans_s, fixed_beats

    b = fixed_beats(120.0, 4.2, offset_s=0.3)
    spans = beat_spans_s(b)
    assert spans.shape == (b.n_beats, 2)
    np.testing.assert_allclose(spans[:, 0], b.beat_times_s)
    np.testing.assert_allclose(spans[:-1, 1], b.beat_times_s[1:])
    assert spans[-1, 1] == pytest.approx(4.2)  # the last beat: one interval, cut at the end
    assert beat_spans_s(b, "bar").shape == (int(b.strong.sum()), 2)


def test_librosa_cache_folder(monkeypatch, tmp_path):
    from hhtsim.beats._librosa import numba_cache_dir

    monkeypatch.setenv("HHTSIM_CACHE_DIR", str(tmp_path / "c"))
    assert numba_cache_dir() == tmp_path / "c" / "numba"
    monkeypatch.delenv("HHTSIM_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "x"))
    assert numba_cache_dir() == tmp_path / "x" / "hhtsim" / "numba"


def test_travel_across_the_floor_is_no_accent():
    """Root travel (here a 0.7 Hz sway of the whole body, off the beat grid) leaves the motion
    envelope unchanged: joint speeds are taken relative to the root horizontally."""
    from hhtsim.beats.kinematic import motion_onset_envelope

    m = demo_motion(8.0, bpm=120, fps=60)
    sk = m.skeleton
    cols = sk.position_columns[sk.moving_roots[0]]
    moved = np.array(m.values)
    moved[:, cols[0]] += 40.0 * np.sin(2 * np.pi * 0.7 * m.times_s)  # cm, file x
    moved[:, cols[2]] += 25.0 * np.cos(2 * np.pi * 0.3 * m.times_s)
    travelling = m.with_values(moved)
    a, _ = motion_onset_envelope(m)
    b, _ = motion_onset_envelope(travelling)
    np.testing.assert_allclose(a, b, atol=1e-9)
    world_a, _ = motion_onset_envelope(m, relative_to_root=False)
    world_b, _ = motion_onset_envelope(travelling, relative_to_root=False)
    assert np.abs(world_a - world_b).max() > 0.05
