"""Instantaneous attributes, Hilbert / marginal spectra and the STFT spectrogram."""

import numpy as np
import pytest

import hhtsim
from scipy.signal import chirp

from hhtsim.errors import ParameterError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.hht.spectra import (
    HilbertSpectrum,
    Instantaneous,
    frequency_edges,
    hilbert_spectrum,
    instantaneous,
    marginal_spectrum,
)
from hhtsim.hht.stft import stft_spectrogram

METHODS = ("hilbert", "nht", "dq")


def middle(n, frac):
    """Slice keeping the middle ``1 - 2 frac`` of n samples."""
    k = int(round(frac * n))
    return slice(k, n - k)


# --------------------------------------------------------------------------------------------
# instantaneous frequency and amplitude


@pytest.mark.parametrize("method", METHODS)
def test_chirp_frequency_within_5_percent_over_middle_80(method):
    fps = 100.0
    t = np.arange(0, 10, 1 / fps)
    x = chirp(t, f0=1.0, t1=10.0, f1=8.0)
    truth = 1.0 + 0.7 * t
    inst = instantaneous(x[None], fps, method=method)
    f = inst.freq_hz[0, :, 0]
    sl = middle(t.size, 0.1)
    assert np.all(np.isfinite(f[sl]))
    assert np.max(np.abs(f[sl] - truth[sl]) / truth[sl]) < 0.05


@pytest.mark.parametrize("method", METHODS)
def test_am_fm_amplitude_and_frequency(method):
    fps = 200.0
    t = np.arange(0, 8, 1 / fps)
    a = 1.0 + 0.5 * np.cos(2 * np.pi * 0.5 * t)
    x = a * np.cos(2 * np.pi * 10 * t + 2.0 * np.sin(2 * np.pi * 1.0 * t))
    f_true = 10.0 + 2.0 * np.cos(2 * np.pi * 1.0 * t)
    inst = instantaneous(x[None], fps, method=method)
    sl = middle(t.size, 0.1)
    amp, f = inst.amplitude[0, sl, 0], inst.freq_hz[0, sl, 0]
    assert np.max(np.abs(amp - a[sl]) / a[sl]) < 0.01
    assert np.max(np.abs(f - f_true[sl]) / f_true[sl]) < 0.01
    # the phase is the carrier's, up to a constant multiple of 2 pi
    phase_true = 2 * np.pi * 10 * t + 2.0 * np.sin(2 * np.pi * t)
    d = inst.phase[0, sl, 0] - phase_true[sl]
    assert np.ptp(d) < 0.05


def test_fm_tone_median_error_below_001_hz_and_mirror_helps():
    # MEMD.md: FM tone 20 +- 5 Hz at 1 kHz, median IF error < 0.01 Hz away from 5 % edges.
    # 3.73 s is not a whole number of modulation periods, so the ends do not match up.
    fps = 1000.0
    t = np.arange(0, 3.73, 1 / fps)
    x = np.cos(2 * np.pi * 20 * t + 5.0 * np.sin(2 * np.pi * 1.0 * t))
    truth = 20.0 + 5.0 * np.cos(2 * np.pi * t)
    sl = middle(t.size, 0.05)
    err = {}
    for edge in ("mirror", "none"):
        f = instantaneous(x[None], fps, edge=edge).freq_hz[0, :, 0]
        err[edge] = np.median(np.abs(f[sl] - truth[sl]))
    assert err["mirror"] < 0.01
    assert err["mirror"] < err["none"]


def test_tone_amplitude_phase_conventions():
    fps = 50.0
    t = np.arange(500) / fps
    x = 3.0 * np.cos(2 * np.pi * 2.0 * t + 0.4)
    inst = instantaneous(x[None], fps)
    sl = middle(t.size, 0.05)
    np.testing.assert_allclose(inst.amplitude[0, sl, 0], 3.0, rtol=2e-3)
    np.testing.assert_allclose(inst.freq_hz[0, sl, 0], 2.0, rtol=2e-3)
    assert -np.pi < inst.phase[0, 0, 0] <= np.pi
    np.testing.assert_allclose(inst.phase[0, 0, 0], 0.4, atol=0.01)
    np.testing.assert_allclose(inst.energy, inst.amplitude**2)
    np.testing.assert_allclose(inst.times_s, t)


def test_negative_frequencies_are_masked_as_nan():
    # cos(10 Hz) + 0.9 cos(20 Hz): at antiphase (t = 0.05 + 0.1 k) the analytic signal's phase
    # runs backwards, IF = (a1 f1 - a2 f2) / (a1 - a2) = -80 Hz
    fps = 1000.0
    t = np.arange(0, 1, 1 / fps)
    x = np.cos(2 * np.pi * 10 * t) + 0.9 * np.cos(2 * np.pi * 20 * t)
    f = instantaneous(x[None], fps).freq_hz[0, :, 0]
    bad = np.flatnonzero(np.isnan(f))
    assert bad.size > 0
    assert np.nanmin(f) >= 0
    # every masked sample lies near an antiphase instant
    phase_in_period = np.mod(t[bad] - 0.05, 0.1)
    assert np.all(np.minimum(phase_in_period, 0.1 - phase_in_period) < 0.006)
    # and the mask is in freq_hz only
    inst = instantaneous(x[None], fps)
    assert np.all(np.isfinite(inst.amplitude)) and np.all(np.isfinite(inst.phase))


def test_frequencies_never_exceed_nyquist():
    rng = np.random.default_rng(0)
    fps = 40.0
    inst = instantaneous(rng.standard_normal((2, 400, 3)), fps)
    f = inst.freq_hz
    assert np.nanmax(f) <= fps / 2
    assert np.nanmin(f) >= 0


def test_shapes_one_channel_and_decomposition_input():
    fps = 30.0
    t = np.arange(300) / fps
    imfs2d = np.stack([np.sin(2 * np.pi * 3 * t), np.sin(2 * np.pi * 1 * t)])
    inst = instantaneous(imfs2d, fps)
    assert inst.amplitude.shape == inst.freq_hz.shape == inst.phase.shape == (2, 300, 1)
    dec = Decomposition(imfs=imfs2d[:, :, None].repeat(2, axis=2), trend=np.ones((300, 2)),
                        fps=fps, channel_names=("a", "b"), method="emd")
    inst2 = instantaneous(dec)
    assert inst2.fps == fps and inst2.channel_names == ("a", "b")
    assert inst2.freq_hz.shape == (2, 300, 2)
    np.testing.assert_allclose(inst2.freq_hz[:, :, 1], inst.freq_hz[:, :, 0])
    # frozen, read-only results
    with pytest.raises(ValueError):
        inst2.freq_hz[0, 0, 0] = 1.0


def test_input_not_mutated():
    rng = np.random.default_rng(3)
    x = rng.standard_normal((2, 128, 2))
    copy = x.copy()
    for m in METHODS:
        instantaneous(x, 10.0, method=m)
    np.testing.assert_array_equal(x, copy)


def test_instantaneous_errors():
    x = np.zeros((1, 50))
    with pytest.raises(ParameterError, match="fps is required"):
        instantaneous(x)
    with pytest.raises(ParameterError, match="fps=-1"):
        instantaneous(x, -1)
    with pytest.raises(ParameterError, match="method='wavelet'"):
        instantaneous(x, 10.0, method="wavelet")
    with pytest.raises(ParameterError, match="edge='zero'"):
        instantaneous(x, 10.0, edge="zero")
    with pytest.raises(ParameterError, match=r"x\[None\]"):
        instantaneous(np.zeros(50), 10.0)
    with pytest.raises(ParameterError, match="at least 4 samples"):
        instantaneous(np.zeros((1, 3)), 10.0)
    bad = np.zeros((1, 50, 1))
    bad[0, 7, 0] = np.nan
    with pytest.raises(ParameterError, match="sample 7"):
        instantaneous(bad, 10.0)
    with pytest.raises(ParameterError, match="pad="):
        instantaneous(x, 10.0, pad=-2)
    dec = Decomposition(imfs=np.zeros((1, 50, 1)), trend=np.zeros((50, 1)), fps=20.0,
                        channel_names=("a",), method="emd")
    with pytest.raises(ParameterError, match="disagrees"):
        instantaneous(dec, 25.0)


# --------------------------------------------------------------------------------------------
# Hilbert spectrum


def _given(freq, amp):
    freq = np.asarray(freq, float)[None, :, None]
    return Instantaneous(amplitude=np.full_like(freq, amp), freq_hz=freq,
                         phase=np.zeros_like(freq), fps=100.0)


@pytest.mark.parametrize(
    "amp, mode, n_bins, expected",
    [
        (1.0, "energy", 2, [5, 5]),
        (1.0, "energy", 4, [3, 2, 3, 2]),
        (1.0, "amplitude", 4, [3, 2, 3, 2]),
        (2.0, "energy", 2, [20, 20]),  # power mode: IA^2 = 4 per sample
        (2.0, "amplitude", 2, [10, 10]),
    ],
)
def test_binning_test_vectors_from_emd(amp, mode, n_bins, expected):
    # IF = linspace(5, 15, 11): bins include the lower edge, exclude the upper (15 dropped)
    inst = _given(np.linspace(5, 15, 11), amp)
    hs = hilbert_spectrum(inst, freq_edges_hz=np.linspace(5, 15, n_bins + 1), mode=mode)
    assert hs.energy.shape == (11, n_bins, 1)
    np.testing.assert_allclose(marginal_spectrum(hs).energy[:, 0], expected)
    np.testing.assert_allclose(hs.marginal().energy[:, 0], expected)


def test_binning_edges_and_out_of_range():
    inst = _given([0.5, 1.0, 1.999, 2.0, 3.0, np.nan, -1.0, 4.0], 1.0)
    hs = hilbert_spectrum(inst, freq_edges_hz=[1.0, 2.0, 3.0])
    # 0.5, -1, 4 are out of range; 3.0 is the upper edge (dropped); NaN is masked
    np.testing.assert_array_equal(hs.marginal().energy[:, 0], [2, 1])
    np.testing.assert_array_equal(hs.energy[:, :, 0].sum(axis=1), [0, 1, 1, 1, 0, 0, 0, 0])


def test_log_bins():
    edges = frequency_edges(0.1, 10.0, 2, "log")
    np.testing.assert_allclose(edges, [0.1, 1.0, 10.0])
    inst = _given([0.1, 0.5, 0.99, 1.0, 9.9, 10.0], 1.0)
    hs = hilbert_spectrum(inst, fmin=0.1, fmax=10.0, n_freqs=2, scale="log")
    np.testing.assert_array_equal(hs.marginal().energy[:, 0], [3, 2])
    np.testing.assert_allclose(hs.freqs_hz, [np.sqrt(0.1), np.sqrt(10.0)])
    assert hs.scale == "log"


def test_spectrum_of_tones_time_bins_and_totals():
    fps = 50.0
    t = np.arange(500) / fps
    imfs = np.stack([2.0 * np.cos(2 * np.pi * 6.2 * t), np.cos(2 * np.pi * 1.7 * t)])
    hs = hilbert_spectrum(imfs, fps, fmin=0, fmax=10, n_freqs=20, time_bin_s=0.5)
    assert isinstance(hs, HilbertSpectrum)
    assert hs.energy.shape == (20, 20, 1)
    # 25 samples per bin: the mean sample time of bin 0 is 12 / 50 s
    np.testing.assert_allclose(hs.times_s[:2], [0.24, 0.74])
    np.testing.assert_allclose(hs.time_edges_s[[0, -1]], [-0.01, 9.99])
    marg = hs.marginal().energy[:, 0]
    # all energy in the two bins holding 1.7 Hz ([1.5, 2)) and 6.2 Hz ([6, 6.5))
    np.testing.assert_allclose(np.flatnonzero(marg > 1e-6 * marg.max()), [3, 12])
    # energy is sum of a^2 over samples: 500 * (4 + 1)
    np.testing.assert_allclose(marg.sum(), 500 * 5.0, rtol=0.01)
    # one IMF only
    hs0 = hilbert_spectrum(imfs, fps, fmax=10, n_freqs=20, imf_indices=[1])
    assert hs0.imf_indices == (1,)
    np.testing.assert_allclose(hs0.marginal().energy.sum(), 500.0, rtol=0.01)


def test_spectrum_channels_and_marginal_from_decomposition():
    fps = 40.0
    t = np.arange(400) / fps
    imfs = np.stack([np.cos(2 * np.pi * 4 * t)[:, None] * [1.0, 2.0]])
    dec = Decomposition(imfs=imfs, trend=np.zeros((400, 2)), fps=fps,
                        channel_names=("x", "y"), method="emd")
    hs = hilbert_spectrum(dec, channels=[1], n_freqs=40)
    assert hs.channel_names == ("y",) and hs.energy.shape[2] == 1
    m = marginal_spectrum(dec, n_freqs=40)
    assert m.energy.shape == (40, 2)
    np.testing.assert_allclose(m.total, m.energy.sum(1))
    np.testing.assert_allclose(m.energy[:, 1].sum() / m.energy[:, 0].sum(), 4.0, rtol=1e-3)
    np.testing.assert_allclose(m.duration_s, 10.0)


def test_spectrum_errors():
    inst = _given(np.linspace(5, 15, 11), 1.0)
    with pytest.raises(ParameterError, match="strictly increasing"):
        hilbert_spectrum(inst, freq_edges_hz=[1.0, 1.0, 2.0])
    with pytest.raises(ParameterError, match="fmin=0.0 must be > 0 for log"):
        hilbert_spectrum(inst, fmin=0.0, scale="log")
    with pytest.raises(ParameterError, match="scale='mel'"):
        hilbert_spectrum(inst, scale="mel")
    with pytest.raises(ParameterError, match="mode='power'"):
        hilbert_spectrum(inst, mode="power")
    with pytest.raises(ParameterError, match="n_bins=0"):
        hilbert_spectrum(inst, n_freqs=0)
    with pytest.raises(ParameterError, match="time_bin_s"):
        hilbert_spectrum(inst, time_bin_s=0)
    with pytest.raises(ParameterError, match="imf_indices"):
        hilbert_spectrum(inst, imf_indices=[3])
    with pytest.raises(ParameterError, match="not a HilbertSpectrum|only when"):
        marginal_spectrum(hilbert_spectrum(inst), n_freqs=3)


# --------------------------------------------------------------------------------------------
# STFT


def test_stft_tone_peak_and_parseval():
    fps = 40.0
    t = np.arange(400) / fps
    x = np.stack([2 * np.cos(2 * np.pi * 3 * t), np.sin(2 * np.pi * 1.5 * t)], axis=1)
    s = stft_spectrogram(x, fps, window_s=2.0)
    assert s.power.shape == (s.times_s.size, s.freqs_hz.size, 2)
    assert s.times_s[0] == 0 and s.times_s[-1] <= t[-1]
    np.testing.assert_allclose(s.freqs_hz[[0, -1]], [0, 20])
    mid = s.times_s.size // 2
    np.testing.assert_allclose(s.freqs_hz[s.power[mid].argmax(axis=0)], [3.0, 1.5])
    df = s.freqs_hz[1] - s.freqs_hz[0]
    # the PSD integrates to the mean square: A^2 / 2
    np.testing.assert_allclose(s.power[mid].sum(axis=0) * df, [2.0, 0.5], rtol=0.02)
    assert s.window_s == 2.0 and s.hop_s == 0.25


def test_stft_of_decomposition_uses_imfs():
    fps = 20.0
    t = np.arange(200) / fps
    imfs = np.cos(2 * np.pi * 2 * t)[None, :, None]
    dec = Decomposition(imfs=imfs, trend=np.full((200, 1), 50.0), fps=fps,
                        channel_names=("a",), method="emd")
    s = stft_spectrogram(dec, window_s=2.0, detrend=None)
    s_trend = stft_spectrogram(dec, window_s=2.0, detrend=None, include_trend=True)
    assert s.power[:, 0].max() < 1e-3 * s_trend.power[:, 0].max()
    assert s.channel_names == ("a",)


def test_stft_errors():
    x = np.zeros(100)
    with pytest.raises(ParameterError, match="fps is required"):
        stft_spectrogram(x)
    with pytest.raises(ParameterError, match="window_s <= 5"):
        stft_spectrogram(x, 20.0, window_s=10.0)
    with pytest.raises(ParameterError, match="need >= 4"):
        stft_spectrogram(x, 20.0, window_s=0.1)
    with pytest.raises(ParameterError, match="detrend"):
        stft_spectrogram(x, 20.0, detrend="quadratic")
    with pytest.raises(ParameterError, match="window='nope'"):
        stft_spectrogram(x, 20.0, window="nope")


@pytest.mark.parametrize("method", ["hilbert", "nht", "dq"])
def test_zero_imf_has_zero_amplitude_and_moves_no_wafa(method):
    """nht/dq gave an all-zero IMF amplitude 1 (energy at 0 Hz), moving the pooled WAFA."""
    fps = 100.0
    t = np.arange(1037) / fps
    tone = np.cos(2 * np.pi * 8 * t + 0.4)
    imfs = np.zeros((2, t.size, 2))
    imfs[0, :, 0] = tone
    imfs[1, :, 1] = tone          # channel 0 has a zero IMF 1, channel 1 a zero IMF 0
    inst = instantaneous(imfs, fps, method=method)
    assert np.all(inst.amplitude[1, :, 0] == 0) and np.all(inst.amplitude[0, :, 1] == 0)
    w = hhtsim.wafa(inst)
    assert w.pooled_hz == pytest.approx([8.0, 8.0], abs=0.05)


def test_direct_quadrature_is_local_without_mirror_edges():
    fps = 100.0
    t = np.arange(1037) / fps
    f = instantaneous(np.cos(2 * np.pi * 5 * t + 0.4)[None], fps, method="dq").freq_hz[0, :, 0]
    assert abs(f[0] - 5.0) < 0.02 and abs(f[-1] - 5.0) < 0.02
    mirrored = instantaneous(np.cos(2 * np.pi * 5 * t + 0.4)[None], fps, method="dq",
                             edge="mirror").freq_hz[0, :, 0]
    assert abs(mirrored[0] - 5.0) > 0.5  # what the default used to give
