"""decompose_together: one decomposition over several inputs, split back per input."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

import hhtsim
from hhtsim import ParameterError
from hhtsim.hht import decompose_together, na_memd

FPS = 40.0


def _tones(T, freqs, phase=0.0):
    t = np.arange(T) / FPS
    return np.stack([np.sin(2 * np.pi * f * t + phase + i) for i, f in enumerate(freqs)], axis=1)


@pytest.fixture(scope="module")
def pair():
    a = _tones(400, [2.0, 0.5]) + 0.3 * _tones(400, [6.0, 6.0])
    b = _tones(400, [2.0], phase=1.0)
    return a, b


def test_equals_one_decomposition_of_the_stacked_channels(pair):
    a, b = pair
    da, db = decompose_together([a, b], fps=FPS, labels=["a", "b"], seed=3)
    joint = na_memd(np.hstack([a, b]), fps=FPS, seed=3)
    assert da.n_imfs == db.n_imfs == joint.n_imfs
    assert np.array_equal(da.imfs, joint.imfs[:, :, :2])
    assert np.array_equal(db.imfs, joint.imfs[:, :, 2:])
    assert np.array_equal(db.trend, joint.trend[:, 2:])
    for d, x in ((da, a), (db, b)):
        assert np.max(np.abs(d.imfs.sum(0) + d.trend - x)) < 1e-13
    assert da.config["joint_labels"] == ["a", "b"] and db.config["joint_label"] == "b"
    assert da.config["joint_channels"] == [2, 1] and da.config["seed"] == 3
    sha = hashlib.sha256(np.ascontiguousarray(np.hstack([a, b])).tobytes()).hexdigest()
    assert da.provenance["input_sha256"] == db.provenance["input_sha256"] == sha
    assert da.channel_names == ("ch0", "ch1") and db.channel_names == ("ch0",)


def test_signals_bring_fps_and_channel_names(pair):
    m = hhtsim.demo_motion(seconds=2.0)
    s = hhtsim.to_signals(m, "rotvec", joints="root")
    d1, d2 = decompose_together([s, s.values], labels=["m", "copy"], seed=0, max_imfs=2)
    assert d1.fps == s.fps == d2.fps
    assert d1.channel_names == s.channel_names
    assert d1.imfs.shape == (2, s.n_frames, len(s.channel_names))
    with pytest.raises(ParameterError, match="fps=30 was given"):
        decompose_together([s], fps=30.0)


def test_lengths_error_or_crop_with_both_durations(pair):
    a, b = pair
    short = b[:300]
    with pytest.raises(ParameterError, match=r"b is 7\.50 s \(300 frames\), a 10\.00 s"):
        decompose_together([a, short], fps=FPS, labels=["a", "b"], seed=0)
    with pytest.warns(UserWarning, match=r"cropped to the shortest input \(b, 7\.50 s .*a cut from 10\.00 s \(400 frames\) to 7\.50 s"):
        da, db = decompose_together([a, short], fps=FPS, labels=["a", "b"], seed=0,
                                    on_length="crop")
    assert da.n_samples == db.n_samples == 300
    assert da.config["joint_n_frames"] == [400, 300] and da.config["joint_n_frames_used"] == 300
    assert np.max(np.abs(da.imfs.sum(0) + da.trend - a[:300])) < 1e-13


def test_per_channel_methods_share_the_imf_count(pair):
    a, b = pair
    da, db = decompose_together([a, b], method="emd", fps=FPS, seed=0)
    assert da.n_imfs == db.n_imfs and da.method == "emd"
    assert np.max(np.abs(db.imfs.sum(0) + db.trend - b)) < 1e-12


@pytest.mark.parametrize("kwargs, match", [
    (dict(method="hht"), "method='hht' must be one of"),
    (dict(on_length="pad"), "on_length='pad'"),
    (dict(noise=0.1), r"unknown option\(s\) \['noise'\] for method='na-memd'; valid options"),
    (dict(method="memd", seed=1), r"unknown option\(s\) \['seed'\] for method='memd'"),
    (dict(labels=["x"]), "1 labels for 2 inputs"),
    (dict(labels=["x", "x"]), "labels must be distinct"),
])
def test_bad_arguments(pair, kwargs, match):
    with pytest.raises(ParameterError, match=match):
        decompose_together(list(pair), fps=FPS, **kwargs)


def test_unequal_fps_and_empty():
    m = hhtsim.demo_motion(seconds=1.5)
    s = hhtsim.to_signals(m, "rotvec", joints="root")
    s2 = hhtsim.to_signals(hhtsim.resample(m, 2 * m.fps), "rotvec", joints="root")
    with pytest.raises(ParameterError, match="needs one frame rate"):
        decompose_together([s, s2])
    with pytest.raises(ParameterError, match="at least one input"):
        decompose_together([])


def test_frame_times_rounded_in_the_file_are_one_rate():
    """Two "30 fps" files whose Frame Time was written with 6 and 7 digits decompose together;
    30 and 30.1 fps do not."""
    import dataclasses

    m = hhtsim.demo_motion(seconds=2.0, fps=30.0)
    s = hhtsim.to_signals(m, "rotvec", joints="root")
    for fps, ok in ((1 / 0.0333333, True), (1 / 0.033333, True), (30.1, False)):
        other = dataclasses.replace(s, fps=fps)
        if ok:
            a, b = decompose_together([s, other], noise_ratio=0.1, seed=0)
            assert a.fps == b.fps == s.fps and a.n_imfs == b.n_imfs
        else:
            with pytest.raises(ParameterError, match="needs one frame rate"):
                decompose_together([s, other])


def test_a_short_clip_of_a_large_rig_is_not_taken_for_a_transposed_array():
    """Signals carry their time axis: 40 frames of 66 channels decompose without the
    transpose warning, which a plain (C > T) array still gets."""
    import warnings

    s = hhtsim.to_signals(hhtsim.demo_motion(seconds=40 / 30, fps=30.0), "rotvec")
    assert s.values.shape[1] > s.values.shape[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        (d,) = decompose_together([s], noise_ratio=0.1, seed=0)
    assert d.imfs.shape[1:] == s.values.shape
    with pytest.warns(UserWarning, match="more channels .* than samples"):
        decompose_together([s.values], fps=30.0, noise_ratio=0.1, seed=0)
