"""Weighted average frequency (WAFA) per IMF, clip and segments."""

import numpy as np
import pytest
from PyEMD import EMD

import hhtsim
from hhtsim.errors import ParameterError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.hht.spectra import Instantaneous, instantaneous
from hhtsim.hht.wafa import WAFA, segment_bounds, wafa


@pytest.mark.parametrize("fps, f0", [(30.0, 2.3), (40.0, 0.7), (120.0, 4.8), (1000.0, 20.0)])
def test_pure_tone_within_1_percent(fps, f0):
    t = np.arange(0, 12.3, 1 / fps)
    w = wafa(np.sin(2 * np.pi * f0 * t + 0.3)[None], fps)
    assert isinstance(w, WAFA)
    assert w.freq_hz.shape == (1, 1) and w.pooled_hz.shape == (1,)
    assert abs(w.pooled_hz[0] - f0) / f0 < 0.01


def test_formula_energy_versus_amplitude_weighting():
    # constructed instantaneous attributes: half the samples at 2 Hz with a = 1, half at 6 Hz
    # with a = 3 -> energy weights 1 : 9, amplitude weights 1 : 3
    T = 100
    freq = np.where(np.arange(T) < 50, 2.0, 6.0)[None, :, None]
    amp = np.where(np.arange(T) < 50, 1.0, 3.0)[None, :, None]
    inst = Instantaneous(amplitude=amp, freq_hz=freq, phase=np.zeros_like(freq), fps=10.0)
    we = wafa(inst, trim=0.0)
    wa = wafa(inst, trim=0.0, weighting="amplitude")
    np.testing.assert_allclose(we.pooled_hz, (1 * 2 + 9 * 6) / 10)
    np.testing.assert_allclose(wa.pooled_hz, (1 * 2 + 3 * 6) / 4)
    np.testing.assert_allclose(we.weight, [[50 * 1 + 50 * 9]])
    assert we.weighting == "energy" and wa.weighting == "amplitude"


def test_trimming_and_masked_samples_get_no_weight():
    T = 100
    freq = np.full((1, T, 1), 3.0)
    freq[0, :10] = 50.0  # junk at the start, removed by 10 % trimming
    freq[0, 40:45] = np.nan  # masked samples
    amp = np.ones_like(freq)
    inst = Instantaneous(amplitude=amp, freq_hz=freq, phase=np.zeros_like(freq), fps=10.0)
    assert wafa(inst, trim=0.0).pooled_hz[0] > 3.0
    w = wafa(inst, trim=0.1)
    np.testing.assert_allclose(w.pooled_hz, 3.0)
    np.testing.assert_allclose(w.weight, [[T - 20 - 5]])


def test_pooled_over_channels_sums_weights():
    fps = 50.0
    t = np.arange(0, 10, 1 / fps)
    imf = np.stack([np.sin(2 * np.pi * 3 * t), 2 * np.sin(2 * np.pi * 5 * t)], axis=1)[None]
    w = wafa(imf, fps)
    np.testing.assert_allclose(w.freq_hz[0], [3.0, 5.0], rtol=1e-3)
    # energy 1 : 4 -> (3 + 4 * 5) / 5
    np.testing.assert_allclose(w.pooled_hz[0], 4.6, rtol=1e-3)


def test_segments_in_seconds_and_samples():
    fps = 100.0
    t = np.arange(0, 10, 1 / fps)
    f_inst = np.where(t < 5, 2.0, 4.0)
    phase = 2 * np.pi * np.cumsum(f_inst) / fps
    x = np.cos(phase)[None]
    w = wafa(x, fps, segments=[0.0, 2.5, 5.0, 7.5, 10.0])
    assert w.segment_freq_hz.shape == (4, 1, 1)
    assert w.segment_pooled_hz.shape == (4, 1)
    np.testing.assert_allclose(w.segment_pooled_hz[:, 0], [2, 2, 4, 4], rtol=0.02)
    np.testing.assert_allclose(w.segment_bounds_s, [[0, 2.5], [2.5, 5], [5, 7.5], [7.5, 10]])
    # the same segments given as [start, end) sample pairs
    ws = wafa(x, fps, segments=[[0, 250], [250, 500], [500, 750], [750, 1000]],
              units="samples")
    np.testing.assert_allclose(ws.segment_pooled_hz, w.segment_pooled_hz)
    np.testing.assert_allclose(ws.segment_bounds_s, w.segment_bounds_s)
    # whole clip: weighted by equal energy halves -> about 3 Hz
    np.testing.assert_allclose(w.pooled_hz[0], 3.0, rtol=0.02)
    # no segments: empty arrays of fixed rank
    w0 = wafa(x, fps)
    assert w0.segment_freq_hz.shape == (0, 1, 1) and w0.n_segments == 0


def test_segment_bounds_rule_and_outside_clip():
    # sample t is in [b0, b1) when b0 <= t / fps < b1
    b = segment_bounds([0.0, 0.1, 0.25], fps=10.0, n_samples=5)
    np.testing.assert_array_equal(b, [[0, 1], [1, 3]])
    b = segment_bounds([[0.3, 0.5], [0.6, 0.9]], fps=10.0, n_samples=5)
    np.testing.assert_array_equal(b, [[3, 5], [5, 5]])
    inst = Instantaneous(amplitude=np.ones((1, 5, 1)), freq_hz=np.full((1, 5, 1), 1.0),
                         phase=np.zeros((1, 5, 1)), fps=10.0)
    w = wafa(inst, trim=0.0, segments=[[0.3, 0.5], [0.6, 0.9]])
    assert w.segment_pooled_hz[0, 0] == 1.0 and np.isnan(w.segment_pooled_hz[1, 0])


def test_smoothing_window():
    T = 101
    freq = np.full((1, T, 1), 2.0)
    freq[0, 50] = 12.0  # a single spike
    freq[0, 20] = np.nan
    inst = Instantaneous(amplitude=np.ones_like(freq), freq_hz=freq,
                         phase=np.zeros_like(freq), fps=10.0)
    w1 = wafa(inst, trim=0.0)
    w5 = wafa(inst, trim=0.0, smooth=5)
    # a moving average preserves the mean of a spike away from the ends
    np.testing.assert_allclose(w5.pooled_hz, w1.pooled_hz)
    assert w5.smooth == 5
    # a pure tone is unchanged by smoothing
    t = np.arange(0, 10, 0.01)
    x = np.sin(2 * np.pi * 1.5 * t)[None]
    np.testing.assert_allclose(wafa(x, 100.0, smooth=11).pooled_hz,
                               wafa(x, 100.0).pooled_hz, rtol=1e-3)


def test_zero_imf_gives_nan_and_instantaneous_is_reused():
    fps = 20.0
    t = np.arange(200) / fps
    imfs = np.stack([np.sin(2 * np.pi * 2 * t), np.zeros_like(t)])
    dec = Decomposition(imfs=imfs[:, :, None], trend=np.zeros((200, 1)), fps=fps,
                        channel_names=("a",), method="emd")
    w = wafa(dec)
    assert np.isnan(w.pooled_hz[1]) and np.isfinite(w.pooled_hz[0])
    inst = instantaneous(dec)
    np.testing.assert_allclose(wafa(inst).pooled_hz, w.pooled_hz)
    assert w.channel_names == ("a",)


def test_pyemd_two_tones():
    fps = 100.0
    t = np.arange(0, 10, 1 / fps)
    x = np.sin(2 * np.pi * 8 * t) + 2 * np.sin(2 * np.pi * 1.5 * t)
    imfs = EMD().emd(x, t)
    w = wafa(imfs[:2], fps)
    np.testing.assert_allclose(w.pooled_hz, [8.0, 1.5], rtol=0.03)


def test_wafa_errors():
    x = np.zeros((1, 50))
    with pytest.raises(ParameterError, match="fps is required"):
        wafa(x)
    with pytest.raises(ParameterError, match="weighting='power'"):
        wafa(x, 10.0, weighting="power")
    with pytest.raises(ParameterError, match=r"trim=0.5 must be in \[0, 0.5\)"):
        wafa(x, 10.0, trim=0.5)
    with pytest.raises(ParameterError, match="smooth=4 must be an odd int"):
        wafa(x, 10.0, smooth=4)
    with pytest.raises(ParameterError, match="strictly increasing"):
        wafa(x, 10.0, segments=[0, 2, 1])
    with pytest.raises(ParameterError, match="start < end"):
        wafa(x, 10.0, segments=[[0, 2], [3, 3]])
    with pytest.raises(ParameterError, match=">= 2 boundaries"):
        wafa(x, 10.0, segments=[1.0])
    with pytest.raises(ParameterError, match="units='frames'"):
        wafa(x, 10.0, segments=[0, 1], units="frames")


def test_result_reprs_are_one_short_line():
    """repr(wafa(...)) printed pages of arrays; now a summary line for every result object."""
    t = np.arange(2000) / 100.0
    imfs = np.stack([np.sin(2 * np.pi * 8 * t), np.sin(2 * np.pi * 2 * t)])[:, :, None]
    inst = hhtsim.instantaneous(imfs, fps=100.0)
    w = hhtsim.wafa(inst, segments=np.arange(0.0, 20.5, 0.5))
    objs = [inst, w, hhtsim.hilbert_spectrum(inst), hhtsim.marginal_spectrum(inst),
            hhtsim.fibonacci_relation(w.pooled_hz), hhtsim.singular_imfs(w.pooled_hz),
            hhtsim.stft_spectrogram(imfs.sum(0), 100.0)]
    for o in objs:
        text = repr(o)
        assert "\n" not in text and len(text) < 200 and text.startswith(type(o).__name__ + "(")
    assert repr(w).startswith("WAFA(pooled_hz=[8, 2], imfs=2")
    assert "segments=40" in repr(w)
