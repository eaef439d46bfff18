"""The paper's dance analysis (Dong, Cai & Asai 2017) on real data, and the analyze command."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import real_bvh

import hhtsim
from hhtsim import ParameterError
from hhtsim.analysis import analyze_motions, comparison_table, format_comparison, write_analysis
from hhtsim.cli import main
from hhtsim.io.jsonio import loads_strict


def _load(rel):
    return hhtsim.drop_rest_frame(hhtsim.read_bvh(real_bvh(rel)))


@pytest.fixture(scope="module")
def perfume():
    """Perfume aachan + kashiyuka, hip Euler angles, one NA-MEMD at 10 % noise (the paper)."""
    motions = {"aachan": _load("perfume/aachan.bvh"), "kashiyuka": _load("perfume/kashiyuka.bvh")}
    return analyze_motions(motions, joints="root", representation="euler", noise_ratio=0.1,
                           seed=0, channel="Xrotation")


@pytest.fixture(scope="module")
def salsa():
    return analyze_motions({"salsa 60_01": _load("cmu/60_01_scaled.bvh")}, channel="Zrotation")


def test_perfume_joint_decomposition(perfume, capsys):
    a, k = perfume.dances
    assert a.channel == k.channel == "Hips/Xrotation_deg"
    # one joint NA-MEMD: both dancers have the same IMFs count and aligned bands
    assert a.n_imfs == k.n_imfs
    assert 10 <= a.n_imfs <= 13  # the paper: 11 on a 60.5 s clip; ours is 70.5 s
    ratio = a.wafa_pooled_hz / k.wafa_pooled_hz
    assert np.all(np.abs(np.log(ratio[:8])) < np.log(1.25))
    # WAFA falls from IMF to IMF like a dyadic filter bank (ratios 1.5-2.5) over the first 8
    steps = a.wafa_pooled_hz[:8] / a.wafa_pooled_hz[1:9]
    assert np.all((steps > 1.3) & (steps < 2.6)), steps
    # the IMFs with energy are inside the paper's 0.1-4.8 Hz band; 1-3 are high-frequency jitter
    energetic = a.energy_share >= 0.001
    assert np.all(a.wafa_hz[energetic] < 4.8) and np.all(a.wafa_hz[energetic] > 0.01)
    assert a.energy_share[:3].sum() < 0.001
    # tempo from the motion alone: the paper reports about 130 BPM for Perfume
    assert a.beats.source == "motion"
    assert a.beats.tempo_bpm == pytest.approx(130.0, rel=0.05)
    with capsys.disabled():
        print("\n" + format_comparison(perfume))
        print("  aachan WAFA (Hz):", np.round(a.wafa_hz, 3).tolist())


def test_salsa_and_comparison_table(perfume, salsa, capsys):
    (s,) = salsa.dances
    assert s.channel == "hip/Zrotation_deg"
    assert 9 <= s.n_imfs <= 14  # 120 fps: more octaves than the paper's 40 fps capture
    rows = comparison_table(perfume) + comparison_table(salsa)
    assert [r["dance"] for r in rows] == ["aachan", "kashiyuka", "salsa 60_01"]
    for r in rows:
        assert 0.0 <= r["fibonacci_score"] <= 1.0
        assert r["wafa_min_hz"] < r["wafa_max_hz"]
        assert 60.0 < r["tempo_bpm"] < 200.0
    with capsys.disabled():
        print("\n" + format_comparison(salsa))


def test_white_noise_meets_the_fibonacci_relation_as_often(perfume):
    """The measurement behind the README: a dyadic filter bank (successive WAFA ratio about 1.8)
    satisfies f_n = f_n+1 + f_n+2 within 15 % about as often as the dance does."""
    rng = np.random.default_rng(1)
    x = rng.standard_normal((perfume.dances[0].decomposition.n_samples, 6))
    dec = hhtsim.na_memd(x, fps=40.0, noise_ratio=0.1, seed=0)
    w = hhtsim.wafa(dec)
    score = hhtsim.fibonacci_relation(w.freq_hz[:, 0]).score
    assert score >= 0.3
    ratios = w.pooled_hz[:-1] / w.pooled_hz[1:]
    assert 1.6 < np.median(ratios) < 2.0


def test_write_analysis_files_and_json(perfume, tmp_path, capsys):
    written = write_analysis(perfume, tmp_path, progress=True)
    assert "drawing figures: 9/9 figure" in capsys.readouterr().err
    for label in ("aachan", "kashiyuka"):
        for kind in ("hilbert_spectrum", "hilbert_spectrum_zoom", "hht_vs_stft", "imfs"):
            p = written[f"{label}_{kind}"]
            assert p.exists() and p.stat().st_size > 10_000
    # strict JSON (a browser's JSON.parse rejects the bare NaN the old writer left)
    payload = loads_strict((tmp_path / "analysis.json").read_text())
    assert payload["format"] == "hhtsim.analysis" and payload["mode"] == "joint"
    for d in payload["dances"]:  # one per-beat row per beat, with its segment's times
        rows, beats = d["per_beat"]["rows"], d["beats"]["beat_times_s"]
        assert len(rows) == len(beats) == d["beats"]["n_beats"]
        assert [r["start_s"] for r in rows] == pytest.approx(beats)
        assert all(r["end_s"] > r["start_s"] for r in rows)
        assert rows[-1]["end_s"] <= d["duration_s"] + 1e-9
        assert len(rows[0]["wafa_hz"]) == d["n_imfs"]
    d = payload["dances"][0]
    assert d["n_imfs"] == len(d["imfs"]) == perfume.dances[0].n_imfs
    assert {"wafa_hz", "energy_share", "freq_range_hz", "singular"} <= set(d["imfs"][0])
    assert d["beats"]["source"] == "motion" and len(d["beats"]["beat_times_s"]) > 100
    assert 0 <= d["fibonacci"]["score"] <= 1 and d["fibonacci"]["triples"]
    assert len(payload["comparison"]) == 2
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave nothing behind


def test_joint_mode_needs_one_frame_rate():
    a = hhtsim.demo_motion(seconds=4.0, fps=60.0)
    b = hhtsim.demo_motion(seconds=4.0, fps=30.0)
    with pytest.raises(ParameterError, match=r"one frame rate.*--separate"):
        analyze_motions({"a": a, "b": b})
    with pytest.raises(ParameterError, match=r"method='fft' must be one of"):
        analyze_motions({"a": a}, method="fft")
    with pytest.raises(ParameterError, match=r"channel='Wrotation' matches none"):
        analyze_motions({"a": a}, channel="Wrotation")


def test_analyze_command_on_the_demo(tmp_path, capsys):
    bvh = tmp_path / "demo.bvh"
    hhtsim.write_bvh(hhtsim.demo_motion(seconds=12.0, bpm=120.0), bvh)
    out = tmp_path / "out"
    assert main(["analyze", str(bvh), "--channel", "Xrotation", "--dirs", "32", "--quiet",
                 "-o", str(out)]) == 0
    captured = capsys.readouterr()
    text = captured.out
    assert "sift in" not in captured.err and "drawing figures" not in captured.err
    assert "demo" in text and "BPM" in text
    payload = loads_strict((out / "analysis.json").read_text())
    (d,) = payload["dances"]
    assert d["beats"]["tempo_bpm"] == pytest.approx(120.0, rel=0.02)
    # the demo bounces on every beat: an IMF sits at the 2 Hz beat frequency
    assert min(abs(i["wafa_pooled_hz"] - 2.0) for i in d["imfs"]) < 0.25
    assert (out / "demo_hilbert_spectrum.png").exists()


def test_default_channel_carries_the_rhythm_not_the_heading(perfume):
    """The most energetic hip channel is the slow heading of a turning dancer."""
    from hhtsim.analysis import rhythm_channel

    a = perfume.dances[0]
    dec, w = a.decomposition, hhtsim.wafa(a.decomposition)
    most_energy = dec.channel_names[int(np.argmax(np.sum(dec.imfs ** 2, axis=(0, 1))))]
    chosen = dec.channel_names[rhythm_channel(w, a.beats.tempo_bpm / 60.0)]
    assert most_energy == "Hips/Yrotation_deg" and chosen != most_energy


def test_music_shorter_than_the_dance_warns_and_limits_beats(tmp_path):
    from conftest import DATA_DIR

    music = DATA_DIR / "audio" / "sorohanro_-_solo-trumpet-06.ogg"
    if not music.is_file():
        pytest.skip(f"{music} not found")
    dance = hhtsim.demo_motion(seconds=9.9, bpm=90.0, fps=30.0)
    with pytest.warns(UserWarning, match=r"music \(sorohanro.*5\.33 s\) is shorter than the dance "
                                         r"\(9\.9\d s\)"):
        rep = analyze_motions({"demo": dance}, audio=music, channel="Xrotation", n_dirs=16)
    (d,) = rep.dances
    assert d.beats.beat_times_s.max() < 5.34 and d.notes and "shorter" in d.beats.note
    assert d.segment_bounds_s[-1, 1] <= 5.34 + 60.0 / 90.0


def test_clip_too_short_for_a_tempo_has_none_in_the_report():
    short = hhtsim.demo_motion(seconds=0.75, fps=40.0)
    rep = analyze_motions({"short": short}, channel="Xrotation", n_dirs=8)
    (d,) = rep.dances
    assert np.isnan(d.beats.tempo_bpm) and "too short to estimate a tempo" in d.notes[0]
    payload = loads_strict(hhtsim.io.jsonio.dumps(rep.to_json()))
    assert payload["dances"][0]["beats"]["tempo_bpm"] is None
    assert payload["comparison"][0]["tempo_bpm"] is None
    assert format_comparison(rep).splitlines()[1].split()[-2] == "-"


def test_joint_analysis_that_crops_says_so():
    a = hhtsim.demo_motion(seconds=6.0, fps=30.0)
    b = hhtsim.demo_motion(seconds=4.0, fps=30.0)
    with pytest.warns(UserWarning, match=r"cropped to the shortest input \(b, 4\.0\d s .*a cut from "
                                         r"6\.0\d s"):
        rep = analyze_motions({"a": a, "b": b}, channel="Xrotation", n_dirs=16)
    assert rep.config["n_frames_used"] == b.n_frames
    assert rep.dances[0].decomposition.n_samples == b.n_frames
