"""PNG figures of Hilbert-Huang results: written atomically, right size, not blank."""

from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.image import imread

from hhtsim.errors import HHTSimError, ParameterError
from hhtsim.hht.decomposition import Decomposition
from hhtsim.hht.spectra import hilbert_spectrum, instantaneous, marginal_spectrum
from hhtsim.hht.stft import stft_spectrogram
from hhtsim.hht.wafa import wafa
from hhtsim.render.plots import (
    plot_hht_vs_stft,
    plot_hilbert_spectrum,
    plot_imf_stack,
    plot_marginal_spectra,
)

FPS = 40.0


@pytest.fixture(scope="module")
def dec():
    t = np.arange(0, 8, 1 / FPS)
    imfs = np.stack([
        np.sin(2 * np.pi * 4.8 * t) * (1 + 0.3 * np.sin(2 * np.pi * 0.5 * t)),
        1.5 * np.sin(2 * np.pi * (1.5 * t + 0.05 * t**2)),
        0.8 * np.sin(2 * np.pi * 0.5 * t),
    ])[:, :, None] * np.array([1.0, 0.5])
    trend = np.stack([0.2 * t, -0.1 * t], axis=1)
    return Decomposition(imfs=imfs, trend=trend, fps=FPS, channel_names=("hip_x", "hip_y"),
                         method="na-memd")


@pytest.fixture(scope="module")
def results(dec):
    inst = instantaneous(dec)
    return {
        "inst": inst,
        "wafa": wafa(inst),
        "hs": hilbert_spectrum(inst, fmax=8.0, n_freqs=64, time_bin_s=0.05),
        "stft": stft_spectrogram(dec, window_s=2.0),
    }


def check_png(path: Path, width_px: int, height_px: int):
    assert path.exists()
    img = imread(path)
    assert img.shape[:2] == (height_px, width_px)
    assert img[..., :3].std() > 0.05  # not blank
    # written atomically: nothing but the PNG in the folder
    leftovers = [p.name for p in path.parent.iterdir() if p != path]
    assert leftovers == []


def test_hilbert_spectrum_png(tmp_path, results):
    out = plot_hilbert_spectrum(
        results["hs"], tmp_path / "hs.png", wafa=results["wafa"],
        weak_beats_s=[0.9, 1.8, 2.7], strong_beats_s=[0.45, 2.25], signal_unit="rad",
        figsize=(8, 4), dpi=80,
    )
    assert out == tmp_path / "hs.png"
    check_png(out, 640, 320)


@pytest.mark.parametrize("channel", [None, 1, "hip_x"])
def test_hilbert_spectrum_channels_log_axis_and_no_extras(tmp_path, dec, channel):
    hs = hilbert_spectrum(dec, fmin=0.1, fmax=10.0, n_freqs=48, scale="log")
    out = plot_hilbert_spectrum(hs, tmp_path / "log.png", channel=channel, dpi=50)
    check_png(out, 450, 225)


def test_hht_vs_stft_png(tmp_path, results):
    out = plot_hht_vs_stft(results["hs"], results["stft"], tmp_path / "cmp.png", fmax=8.0,
                           title="HHT vs STFT", dpi=60)
    check_png(out, 540, 390)


def test_imf_stack_png(tmp_path, dec, results):
    out = plot_imf_stack(dec, tmp_path / "stack.png", channel="hip_y", wafa=results["wafa"],
                         dpi=50)
    rows = dec.n_imfs + 2  # signal, IMFs, trend
    check_png(out, 450, int((rows * 0.75 + 1.0) * 50))  # whole pixels, rounded down
    out2 = plot_imf_stack(dec, tmp_path / "stack.png", include_signal=False, dpi=50)
    check_png(out2, 450, int(((rows - 1) * 0.75 + 1.0) * 50))


def test_marginal_spectra_png(tmp_path, dec, results):
    other = hilbert_spectrum(dec.imfs[::-1] * [2.0, 1.0], FPS, fmax=8.0, n_freqs=64)
    spectra = {"Perfume": marginal_spectrum(results["hs"]), "Salsa": marginal_spectrum(other)}
    out = plot_marginal_spectra(spectra, tmp_path / "marg.png", dpi=60)
    check_png(out, 480, 270)
    out = plot_marginal_spectra(spectra, tmp_path / "marg.png", normalise=False,
                                log_freq=True, channel=0, dpi=60)
    check_png(out, 480, 270)


def test_overwrite_is_atomic_and_failure_keeps_old_file(tmp_path, results, monkeypatch):
    path = tmp_path / "hs.png"
    plot_hilbert_spectrum(results["hs"], path, dpi=40)
    before = path.read_bytes()

    def broken_savefig(self, fname, **kwargs):
        Path(fname).write_bytes(b"partial")
        raise RuntimeError("disk full")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    with pytest.raises(RuntimeError, match="disk full"):
        plot_hilbert_spectrum(results["hs"], path, dpi=40)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["hs.png"]


def test_plot_errors(tmp_path, dec, results):
    with pytest.raises(ParameterError, match="use a .png file name"):
        plot_hilbert_spectrum(results["hs"], tmp_path / "hs.jpg")
    with pytest.raises(HHTSimError, match="does not exist"):
        plot_hilbert_spectrum(results["hs"], tmp_path / "missing" / "hs.png")
    with pytest.raises(ParameterError, match="must be a HilbertSpectrum"):
        plot_hilbert_spectrum(results["inst"], tmp_path / "hs.png")
    with pytest.raises(ParameterError, match="channel='knee'"):
        plot_hilbert_spectrum(results["hs"], tmp_path / "hs.png", channel="knee")
    with pytest.raises(ParameterError, match="wafa has 2 IMFs"):
        plot_hilbert_spectrum(results["hs"], tmp_path / "hs.png", wafa=np.array([1.0, 2.0]))
    with pytest.raises(ParameterError, match="must be an STFTSpectrogram"):
        plot_hht_vs_stft(results["hs"], results["hs"], tmp_path / "c.png")
    with pytest.raises(ParameterError, match="must be a Decomposition"):
        plot_imf_stack(dec.imfs, tmp_path / "s.png")
    with pytest.raises(ParameterError, match="non-empty mapping"):
        plot_marginal_spectra({}, tmp_path / "m.png")
    with pytest.raises(ParameterError, match=r"spectra\['a'\] must be a MarginalSpectrum"):
        plot_marginal_spectra({"a": results["hs"]}, tmp_path / "m.png")
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def drawn(monkeypatch):
    """The figures the plot functions draw (captured at saving time), for their texts."""
    import hhtsim.render.plots as plots

    figs = []
    real = plots._save

    def keep(fig, path, dpi):
        figs.append(fig)
        return real(fig, path, dpi)

    monkeypatch.setattr(plots, "_save", keep)
    return figs


def _texts(fig) -> list[str]:
    out = [t.get_text() for t in fig.texts]
    for ax in fig.axes:
        out += [t.get_text() for t in ax.texts] + [ax.get_title()]
        leg = ax.get_legend()
        if leg is not None:
            out += [t.get_text() for t in leg.get_texts()]
    return out


def test_spectrum_says_when_the_axis_clips_listed_imfs(tmp_path, results, drawn):
    """IMF 1 (4.8 Hz) listed above a 3 Hz axis: marked, with the clip stated once."""
    plot_hilbert_spectrum(results["hs"], tmp_path / "a.png", wafa=results["wafa"], channel=0,
                          fmax=3.0, title="x: spectrum of hip_x")
    texts = _texts(drawn[-1])
    assert any(t.startswith("IMF 1: 4.80 Hz \u2191") for t in texts)
    assert any("clipped at 3 Hz" in t for t in texts)
    assert not any(t.startswith("IMF 2") and "\u2191" in t for t in texts)
    plot_hilbert_spectrum(results["hs"], tmp_path / "b.png", wafa=results["wafa"], channel=0)
    assert not any("clipped" in t for t in _texts(drawn[-1]))


def test_zoom_keeps_the_clip_clock_and_smoothing_keeps_energy(tmp_path, results, drawn):
    from hhtsim.render.plots import smooth_spectrum

    plot_hilbert_spectrum(results["hs"], tmp_path / "z.png", time_offset_s=31.0, smooth=1.0,
                          strong_beats_s=[32.0], title="a: hip_x, 31.00-39.00 s")
    ax = [a for a in drawn[-1].axes if a.get_xlabel() == "time (s)"][0]
    lo, hi = ax.get_xlim()
    assert lo == pytest.approx(31.0 - 0.5 / FPS) and hi == pytest.approx(39.0, abs=0.05)
    e = results["hs"].energy[:, :, 0]
    s = smooth_spectrum(e, 1.5)
    assert s.sum() == pytest.approx(e.sum()) and (s > 0).sum() > (e > 0).sum()
    with pytest.raises(ParameterError, match="smooth"):
        smooth_spectrum(e, -1)


def test_marginal_legend_names_each_channel(tmp_path, results, drawn):
    m = marginal_spectrum(results["hs"])
    plot_marginal_spectra({"a": m, "b": m}, tmp_path / "m.png", channel="hip_y", fmax=6.0)
    texts = _texts(drawn[-1])
    assert "a (hip_y)" in texts and "b (hip_y)" in texts
    plot_marginal_spectra({"a": m}, tmp_path / "n.png")
    assert "a (sum of 2 channels)" in _texts(drawn[-1])
