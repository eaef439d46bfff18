"""The analysis's files: per dance its Hilbert spectra (whole clip and a beat-aligned zoom),
HHT against STFT and the IMF stack, the marginal spectra of all dances, and ``analysis.json``
(:func:`write_analysis`)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..hht.decomposition import Decomposition
from ..hht.spectra import hilbert_spectrum, instantaneous
from ..hht.stft import stft_spectrogram
from ..io.jsonio import write_json
from .report import AnalysisReport

__all__ = ["AXIS_MIN_SHARE", "SMOOTH_BINS", "WHOLE_CLIP_TIME_BINS", "write_analysis"]


def _safe(label: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in label)


def _window(inst, t0_s: float, t1_s: float, channel: int):
    """The instantaneous attributes of one channel inside [t0, t1) seconds (computed on the
    whole clip first, so the window has no end effects of its own)."""
    from ..hht.spectra import Instantaneous

    a, b = int(round(t0_s * inst.fps)), int(round(t1_s * inst.fps))
    cut = lambda x: x[:, a:b, channel : channel + 1]  # noqa: E731
    return Instantaneous(cut(inst.amplitude), cut(inst.freq_hz), cut(inst.phase), inst.fps,
                         inst.method, (inst.channel_names[channel],))


def _zoom_span(dec: Decomposition, beats, zoom_s: float) -> tuple[float, float]:
    """A window of zoom_s seconds starting on the beat nearest the clip's middle."""
    dur = dec.n_samples / dec.fps
    if dur <= zoom_s:
        return 0.0, dur
    mid = 0.5 * (dur - zoom_s)
    t = beats.beat_times_s
    start = float(t[np.argmin(np.abs(t - mid))]) if t.size else mid
    start = min(max(start, 0.0), dur - zoom_s)
    return start, start + zoom_s


#: The frequency axis reaches 1.25 x the WAFA of the fastest IMF holding at least this share
#: of the plotted channel's IMF energy (the paper's Figs. 6-8 show 0.1-4.8 Hz; the 40 fps
#: Perfume capture has jitter IMFs up to 12 Hz with a few per mille of the energy). Faster
#: IMFs stay listed, marked "above the axis", and the title says the axis is clipped.
AXIS_MIN_SHARE = 0.01
#: The whole-clip spectrum is drawn on about this many time bins (a screen's width), the
#: energy smoothed by ``SMOOTH_BINS`` bins (Gaussian sigma) so IMF lines read at a glance.
WHOLE_CLIP_TIME_BINS = 600
SMOOTH_BINS = 1.0


def _top_hz(dec: Decomposition, ch: int, wafa_hz: np.ndarray, fmax_hz: float | None) -> float:
    """Frequency axis top (see ``AXIS_MIN_SHARE``), at most Nyquist."""
    if fmax_hz is not None:
        return float(fmax_hz)
    e = np.sum(dec.imfs[:, :, ch] ** 2, axis=1)
    share = e / e.sum() if e.sum() > 0 else np.ones_like(e)
    f = wafa_hz[(share >= AXIS_MIN_SHARE) & np.isfinite(wafa_hz)]
    top = 1.25 * float(f.max()) if f.size else dec.fps / 2.0
    return float(min(dec.fps / 2.0, max(top, 1.0)))


def _unit(channel: str) -> str:
    return channel.rsplit("_", 1)[-1] if "_" in channel else "a.u."


def write_analysis(report: AnalysisReport, out_dir: str | os.PathLike, *,
                   fmax_hz: float | None = None, zoom_s: float = 8.0,
                   smooth_bins: float = SMOOTH_BINS, progress: bool = False) -> dict:
    """Write the figures and ``analysis.json`` of a report into ``out_dir``.

    Per dance: ``<label>_hilbert_spectrum.png`` (the whole clip with each IMF's WAFA, as the
    paper's Figs. 6-8, beats left out as there), the
    ``<label>_hilbert_spectrum_zoom.png`` (``zoom_s`` seconds from the beat nearest the middle,
    on the clip's clock, weak beats white and strong beats red, as Fig. 1b),
    ``<label>_hht_vs_stft.png`` (the same window, Fig. 4), ``<label>_imfs.png``; for all dances
    ``marginal_spectra.png`` (legend: dance and channel). The frequency axis reaches 1.25 x the
    fastest IMF with ``AXIS_MIN_SHARE`` of the energy (at most Nyquist); IMFs above it stay
    listed, marked, and the title says the axis is clipped. Every file is written atomically; ``analysis.json`` is strict JSON
    (missing numbers are ``null``).

    Parameters
    ----------
    report : AnalysisReport
    out_dir : str or os.PathLike
        Created when missing.
    fmax_hz : float, optional
        Top of the frequency axes, Hz (default: see above).
    zoom_s : float
        Length of the zoomed window, s.
    smooth_bins : float
        Gaussian smoothing of the Hilbert spectra's energy, sigma in bins (0: none).
    progress : bool
        One progress line (or bar) over the figures.

    Returns
    -------
    dict
        Name -> Path of everything written.
    """
    from .. import _progress
    from ..render.plots import (
        plot_hht_vs_stft,
        plot_hilbert_spectrum,
        plot_imf_stack,
        plot_marginal_spectra,
    )

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: dict[str, Path] = {}
    marginals, tops = {}, []
    n_figures = 4 * len(report.dances) + 1
    with _progress.progress("drawing figures", total=n_figures, unit="figure",
                            show=progress) as bar:
        for d in report.dances:
            dec = d.decomposition
            ch = dec.channel_names.index(d.channel)
            unit = _unit(d.channel)
            name = _safe(d.label)
            dur = dec.n_samples / dec.fps
            top = _top_hz(dec, ch, d.wafa_hz, fmax_hz)
            inst = instantaneous(dec)
            bin_s = max(1.0 / dec.fps, dur / WHOLE_CLIP_TIME_BINS)
            whole = _window(inst, 0.0, dur, ch)
            spec = hilbert_spectrum(whole, fmax=top, n_freqs=160, time_bin_s=bin_s)
            method = dec.method.upper()
            bar.set_postfix_str(d.label)
            written[f"{name}_hilbert_spectrum"] = plot_hilbert_spectrum(
                spec, out / f"{name}_hilbert_spectrum.png", wafa=d.wafa_hz, signal_unit=unit,
                fmax=top, smooth=smooth_bins,
                title=f"{d.label}: {method} Hilbert spectrum of {d.channel} "
                      f"({dec.fps:.4g} fps, {dur:.1f} s)",
            )
            bar.update(1)
            t0, t1 = _zoom_span(dec, d.beats, zoom_s)
            zoom = hilbert_spectrum(_window(inst, t0, t1, ch), fmax=top, n_freqs=160)
            b = d.beats
            inside = (b.beat_times_s >= t0) & (b.beat_times_s < t1)
            written[f"{name}_hilbert_spectrum_zoom"] = plot_hilbert_spectrum(
                zoom, out / f"{name}_hilbert_spectrum_zoom.png", wafa=d.wafa_hz,
                signal_unit=unit, fmax=top, smooth=smooth_bins, time_offset_s=t0,
                weak_beats_s=b.beat_times_s[inside & ~b.strong],
                strong_beats_s=b.beat_times_s[inside & b.strong],
                title=f"{d.label}: {d.channel}, {t0:.2f}-{t1:.2f} s",
            )
            bar.update(1)
            a, z = int(round(t0 * dec.fps)), int(round(t1 * dec.fps))
            stft = stft_spectrogram(dec.imfs[:, a:z, ch : ch + 1].sum(axis=0), dec.fps,
                                    window_s=min(2.0, (t1 - t0) / 4))
            written[f"{name}_hht_vs_stft"] = plot_hht_vs_stft(
                zoom, stft, out / f"{name}_hht_vs_stft.png", signal_unit=unit, fmax=top,
                smooth=smooth_bins, time_offset_s=t0,
                title=f"{d.label}: HHT vs STFT, {d.channel}, {t0:.2f}-{t1:.2f} s",
            )
            bar.update(1)
            written[f"{name}_imfs"] = plot_imf_stack(
                dec, out / f"{name}_imfs.png", channel=d.channel, wafa=d.wafa_hz,
                signal_unit=unit, title=f"{d.label}: {method} IMFs of {d.channel} "
                f"({dec.n_imfs} IMFs + trend, {dec.fps:.4g} fps; values in {unit})",
            )
            bar.update(1)
            marginals[d.label] = hilbert_spectrum(whole, fmax=dec.fps / 2.0, n_freqs=320).marginal()
            tops.append(top)
        written["marginal_spectra"] = plot_marginal_spectra(
            marginals, out / "marginal_spectra.png", fmax=max(tops))
        bar.update(1)
    payload = report.to_json()
    payload["figures"] = {k: p.name for k, p in written.items()}
    path = out / "analysis.json"
    write_json(path, payload)
    written["analysis.json"] = path
    return written
