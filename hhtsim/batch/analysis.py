"""The paper's dance analysis: NA-MEMD of chosen joints, WAFA, Fibonacci relation, beats, plots.

:func:`analyze_motions` decomposes one or several dances, either jointly (one NA-MEMD over all
dancers' channels, as Dong, Cai & Asai do for the Perfume trio, so IMF k is the same band in
every dancer) or separately, and summarises each dance: per-IMF WAFA, energy share and
frequency range, singular and over-decomposed IMFs, the Fibonacci relation and the tempo.
:func:`write_analysis` writes the figures and ``analysis.json``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from ..hht.joint import decompose_together
from ..hht.modes import detect_over_decomposition, fibonacci_relation, singular_imfs
from ..hht.spectra import hilbert_spectrum, instantaneous
from ..hht.stft import stft_spectrogram
from ..hht.summary import imf_summary
from ..hht.wafa import wafa
from ..io.jsonio import write_json
from ..motion.motion import Motion
from ..motion.represent import to_signals

__all__ = ["DanceAnalysis", "AnalysisReport", "analyze_motions", "write_analysis", "comparison_table"]

METHODS = ("na-memd", "memd", "emd", "eemd", "ceemdan")


@dataclass(frozen=True, eq=False)
class DanceAnalysis:
    """The analysis of one dance.

    Attributes
    ----------
    label : str
    decomposition : Decomposition
        This dance's channels only (IMFs (K, T, C_dance), trend (T, C_dance)).
    channel : str
        The channel plotted and used for the per-channel WAFA / Fibonacci figures (the paper
        plots one hip angle per dance).
    wafa_hz : np.ndarray [shape=(K,)]
        WAFA of each IMF in ``channel``, Hz.
    wafa_pooled_hz : np.ndarray [shape=(K,)]
        WAFA pooled over the dance's channels (energy-weighted), Hz.
    energy_share : np.ndarray [shape=(K,)]
        Share of the IMF energy, over the dance's channels.
    freq_range_hz : np.ndarray [shape=(K, 2)]
        Energy-weighted 5th and 95th percentiles of the instantaneous frequency in ``channel``.
    segment_wafa_hz : np.ndarray [shape=(S, K)]
        WAFA of each IMF in ``channel`` per beat (motion primitive), Hz.
    beats : hhtsim.beats.Beats
    singular, over_decomposed, fibonacci, fibonacci_pooled : reports from hhtsim.hht.modes
    """

    label: str
    source: str | None
    decomposition: Decomposition
    channel: str
    wafa_hz: np.ndarray
    wafa_pooled_hz: np.ndarray
    energy_share: np.ndarray
    freq_range_hz: np.ndarray
    segment_wafa_hz: np.ndarray
    beats: object
    singular: object
    over_decomposed: object
    fibonacci: object
    fibonacci_pooled: object

    @property
    def n_imfs(self) -> int:
        return self.decomposition.n_imfs

    def to_json(self) -> dict:
        b = self.beats
        return {
            "label": self.label,
            "source": self.source,
            "fps": self.decomposition.fps,
            "n_frames": self.decomposition.n_samples,
            "duration_s": self.decomposition.n_samples / self.decomposition.fps,
            "channels": list(self.decomposition.channel_names),
            "channel": self.channel,
            "n_imfs": self.n_imfs,
            "imfs": [
                {
                    "imf": k + 1,
                    "wafa_hz": self.wafa_hz[k],
                    "wafa_pooled_hz": self.wafa_pooled_hz[k],
                    "energy_share": self.energy_share[k],
                    "freq_range_hz": list(self.freq_range_hz[k]),
                    "singular": bool(self.singular.singular[k]),
                }
                for k in range(self.n_imfs)
            ],
            "wafa_range_hz": [float(np.nanmin(self.wafa_hz)), float(np.nanmax(self.wafa_hz))],
            "singular_imfs": [i + 1 for i in self.singular.indices],
            "over_decomposed_pairs": [[a + 1, b + 1] for a, b in self.over_decomposed.pairs],
            "fibonacci": _fib_json(self.fibonacci),
            "fibonacci_pooled": _fib_json(self.fibonacci_pooled),
            "beats": {
                "source": b.source,
                "tempo_bpm": b.tempo_bpm,
                "median_tempo_bpm": b.median_tempo_bpm,
                "beats_per_bar": b.beats_per_bar,
                "beat_times_s": list(b.beat_times_s),
                "strong": [bool(s) for s in b.strong],
            },
            "segment_wafa_hz": self.segment_wafa_hz.tolist(),
        }


def _fib_json(rep) -> dict:
    return {
        "score": rep.score,
        "tolerance": rep.tolerance,
        "triples": [
            {"imfs": [i + 1 for i in t], "residual": r, "holds": bool(h)}
            for t, r, h in zip(rep.triples, rep.residuals, rep.holds)
        ],
    }


@dataclass(frozen=True, eq=False)
class AnalysisReport:
    """The analysis of one or several dances (``mode`` "joint" or "separate")."""

    dances: tuple[DanceAnalysis, ...]
    mode: str
    config: Mapping = field(default_factory=dict)

    def to_json(self) -> dict:
        return {
            "format": "hhtsim.analysis",
            "version": 1,
            "mode": self.mode,
            "config": dict(self.config),
            "comparison": comparison_table(self),
            "dances": [d.to_json() for d in self.dances],
        }


def comparison_table(report: AnalysisReport) -> list[dict]:
    """One row per dance: IMF count, WAFA range, Fibonacci score, tempo."""
    rows = []
    for d in report.dances:
        valid = d.wafa_hz[np.isfinite(d.wafa_hz)]
        rows.append({
            "dance": d.label,
            "n_imfs": d.n_imfs,
            "wafa_min_hz": float(valid.min()) if valid.size else float("nan"),
            "wafa_max_hz": float(valid.max()) if valid.size else float("nan"),
            "fibonacci_score": d.fibonacci.score,
            "fibonacci_score_pooled": d.fibonacci_pooled.score,
            "tempo_bpm": d.beats.tempo_bpm,
            "tempo_source": d.beats.source,
        })
    return rows


def format_comparison(report: AnalysisReport) -> str:
    """The comparison table as aligned text."""
    head = f"{'dance':<24} {'IMFs':>4} {'WAFA range (Hz)':>17} {'Fibonacci':>9} {'BPM':>6}  beats from"
    lines = [head]
    for r in comparison_table(report):
        lines.append(
            f"{r['dance'][:24]:<24} {r['n_imfs']:>4} {r['wafa_min_hz']:>7.2f} - {r['wafa_max_hz']:<7.2f}"
            f" {r['fibonacci_score']:>9.2f} {r['tempo_bpm']:>6.1f}  {r['tempo_source']}"
        )
    return "\n".join(lines)


def _method_options(method: str, *, noise_ratio, seed, n_dirs) -> dict:
    """The analysis options that apply to ``method`` (keywords of decompose_together)."""
    if method == "na-memd":
        return dict(noise_ratio=noise_ratio, seed=seed, n_dirs=n_dirs)
    if method == "memd":
        return dict(n_dirs=n_dirs)
    return dict(seed=seed)


def _pick_channel(names, want: str | None, imfs: np.ndarray) -> int:
    if want:
        hits = [i for i, n in enumerate(names) if want.lower() in n.lower()]
        if not hits:
            raise ParameterError(f"channel={want!r} matches none of {', '.join(names)}")
        return hits[0]
    # the paper plots "the most significant angle": the channel whose IMFs carry most energy
    return int(np.argmax(np.sum(imfs**2, axis=(0, 1))))


def _freq_ranges(inst, channel: int, trim: float = 0.05, q=(0.05, 0.95)) -> np.ndarray:
    f = inst.freq_hz[:, :, channel]
    w = inst.amplitude[:, :, channel] ** 2
    T = f.shape[1]
    cut = int(round(trim * T))
    f, w = f[:, cut : T - cut], w[:, cut : T - cut]
    out = np.full((f.shape[0], 2), np.nan)
    for k in range(f.shape[0]):
        ok = np.isfinite(f[k]) & (w[k] > 0)
        if ok.sum() < 2:
            continue
        order = np.argsort(f[k][ok])
        cw = np.cumsum(w[k][ok][order])
        cw /= cw[-1]
        out[k] = np.interp(q, cw, f[k][ok][order])
    return out


def _beats_for(motion: Motion | None, *, audio, bpm, beats_per_bar):
    from ..beats import beats_from_audio, beats_from_motion

    if audio is not None:
        return beats_from_audio(audio, bpm=bpm, beats_per_bar=beats_per_bar)
    return beats_from_motion(motion, bpm=bpm, beats_per_bar=beats_per_bar)


def _analyse_dance(label, motion, dec, *, channel, beats) -> DanceAnalysis:
    from ..beats import segment_bounds_s

    ch = _pick_channel(dec.channel_names, channel, dec.imfs)
    inst = instantaneous(dec)
    w = wafa(inst)
    bounds = segment_bounds_s(beats, "beat", duration_s=dec.n_samples / dec.fps)
    segs = np.column_stack([bounds[:-1], bounds[1:]]) if bounds.size > 1 else np.zeros((0, 2))
    w_seg = wafa(inst, segments=segs) if len(segs) else None
    seg_wafa = w_seg.segment_freq_hz[:, :, ch] if w_seg is not None else np.zeros((0, dec.n_imfs))
    summary = imf_summary(dec.imfs, dec.trend, dec.fps)
    wafa_ch = w.freq_hz[:, ch]
    return DanceAnalysis(
        label=label,
        source=motion.meta.get("source"),
        decomposition=dec,
        channel=dec.channel_names[ch],
        wafa_hz=wafa_ch,
        wafa_pooled_hz=w.pooled_hz,
        energy_share=summary.energy_share,
        freq_range_hz=_freq_ranges(inst, ch),
        segment_wafa_hz=seg_wafa,
        beats=beats,
        singular=singular_imfs(wafa_ch),
        over_decomposed=detect_over_decomposition(dec, wafa_result=w),
        fibonacci=fibonacci_relation(wafa_ch),
        fibonacci_pooled=fibonacci_relation(w.pooled_hz),
    )


def analyze_motions(
    motions: Mapping[str, Motion],
    *,
    joints="root",
    representation: str = "euler",
    include_positions: bool = False,
    method: str = "na-memd",
    noise_ratio: float = 0.1,
    seed: int | None = 0,
    n_dirs: int | None = None,
    mode: str = "joint",
    channel: str | None = None,
    audio=None,
    bpm: float | None = None,
    beats_per_bar: int = 4,
    progress: bool = False,
) -> AnalysisReport:
    """Decompose dances and analyse their IMFs as in Dong, Cai & Asai (2017).

    Parameters
    ----------
    motions : mapping label -> Motion
        Rest frames should already be dropped. In ``mode="joint"`` all must share the fps;
        longer ones are cut to the shortest (synchronised takes, like the Perfume trio).
    joints : str or sequence
        Joints to decompose (a group or names); default ``"root"``, the hips, as in the paper.
    representation : {"euler", "rotvec"}
        Default "euler": the paper decomposes the three hip Euler angles (degrees).
    include_positions : bool
        Also decompose the varying position channels of those joints (metres).
    method : {"na-memd", "memd", "emd", "eemd", "ceemdan"}
    noise_ratio : float
        NA-MEMD noise std relative to the signal's (the paper: 8-10 %).
    seed : int or None
    n_dirs : int, optional
        MEMD projection directions.
    mode : {"joint", "separate"}
        One decomposition over every dance's channels, or one per dance.
    channel : str, optional
        Substring of the channel to plot and to test for the Fibonacci relation (e.g.
        "Xrotation"); default the channel whose IMFs carry the most energy.
    audio : path or None
        Music for the beat tracker (used for every dance); without it beats come from motion.
    bpm : float, optional
        Fixed tempo for the tracker.
    beats_per_bar : int
    progress : bool
        Progress bars while sifting.

    Returns
    -------
    AnalysisReport
    """
    if not motions:
        raise ParameterError("analyze_motions needs at least one motion")
    if method not in METHODS:
        raise ParameterError(f"method={method!r} must be one of {', '.join(METHODS)}")
    if mode not in ("joint", "separate"):
        raise ParameterError(f"mode={mode!r} must be 'joint' or 'separate'")
    labels = list(motions)
    sigs = {k: to_signals(m, representation, joints=joints, include_positions=include_positions)
            for k, m in motions.items()}
    cfg = dict(joints=joints, representation=representation, include_positions=include_positions,
               method=method, noise_ratio=noise_ratio, seed=seed, n_dirs=n_dirs, mode=mode,
               channel=channel, audio=None if audio is None else str(audio), bpm=bpm,
               beats_per_bar=beats_per_bar)
    kw = dict(method=method, progress=progress,
              **_method_options(method, noise_ratio=noise_ratio, seed=seed, n_dirs=n_dirs))
    if mode == "joint":
        fps = {round(s.fps, 6) for s in sigs.values()}
        if len(fps) > 1:
            raise ParameterError(
                f"joint analysis needs one frame rate, got {sorted(fps)} fps; "
                "use mode='separate' (--separate) or resample the motions"
            )
    # beats first: a bad music file fails before minutes of sifting
    if audio is not None:
        shared = _beats_for(None, audio=audio, bpm=bpm, beats_per_bar=beats_per_bar)
        beats = {k: shared for k in labels}
    else:
        beats = {k: _beats_for(m, audio=None, bpm=bpm, beats_per_bar=beats_per_bar)
                 for k, m in motions.items()}
    if channel:
        for k in labels:
            _pick_channel(sigs[k].channel_names, channel, None)
    if mode == "joint":
        # synchronised takes (the Perfume trio): one NA-MEMD, IMF k the same band in every dance
        joint = decompose_together([sigs[k] for k in labels], labels=labels, on_length="crop", **kw)
        decs = dict(zip(labels, joint))
        cfg["n_frames_used"] = joint[0].n_samples
    else:
        decs = {k: decompose_together([sigs[k]], labels=[k], **kw)[0] for k in labels}
    dances = [_analyse_dance(k, motions[k], decs[k], channel=channel, beats=beats[k]) for k in labels]
    return AnalysisReport(tuple(dances), mode, cfg)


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


def write_analysis(report: AnalysisReport, out_dir: str | os.PathLike, *,
                   fmax_hz: float | None = None, zoom_s: float = 8.0) -> dict:
    """Write the figures and ``analysis.json`` of a report into ``out_dir``.

    Per dance: ``<label>_hilbert_spectrum.png`` (the whole clip with each IMF's WAFA, as the
    paper's Figs. 6-8, beats left out as there), ``<label>_hilbert_spectrum_zoom.png`` (``zoom_s``
    seconds from the beat nearest the middle, weak beats white and strong beats red, as Fig. 1b),
    ``<label>_hht_vs_stft.png`` (the same window, Fig. 4), ``<label>_imfs.png``; for all dances
    ``marginal_spectra.png``. Every file is written atomically.

    Returns
    -------
    dict
        Name -> Path of everything written.
    """
    from ..render.plots import (
        plot_hht_vs_stft,
        plot_hilbert_spectrum,
        plot_imf_stack,
        plot_marginal_spectra,
    )

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written: dict[str, Path] = {}
    marginals = {}
    for d in report.dances:
        dec = d.decomposition
        top = fmax_hz or min(dec.fps / 2.0, 8.0)
        ch = dec.channel_names.index(d.channel)
        unit = d.channel.rsplit("_", 1)[-1] if "_" in d.channel else "a.u."
        name = _safe(d.label)
        inst = instantaneous(dec)
        spec = hilbert_spectrum(_window(inst, 0.0, dec.n_samples / dec.fps, ch), fmax=top, n_freqs=160)
        written[f"{name}_hilbert_spectrum"] = plot_hilbert_spectrum(
            spec, out / f"{name}_hilbert_spectrum.png", wafa=d.wafa_hz, signal_unit=unit,
            title=f"{d.label}: {dec.method.upper()} Hilbert spectrum of {d.channel}",
        )
        t0, t1 = _zoom_span(dec, d.beats, zoom_s)
        zoom = hilbert_spectrum(_window(inst, t0, t1, ch), fmax=top, n_freqs=160)
        b = d.beats
        inside = (b.beat_times_s >= t0) & (b.beat_times_s < t1)
        written[f"{name}_hilbert_spectrum_zoom"] = plot_hilbert_spectrum(
            zoom, out / f"{name}_hilbert_spectrum_zoom.png", wafa=d.wafa_hz, signal_unit=unit,
            weak_beats_s=b.beat_times_s[inside & ~b.strong] - t0,
            strong_beats_s=b.beat_times_s[inside & b.strong] - t0,
            title=f"{d.label}: {d.channel}, t = {t0:.2f}-{t1:.2f} s (time axis from {t0:.2f} s)",
        )
        a, z = int(round(t0 * dec.fps)), int(round(t1 * dec.fps))
        stft = stft_spectrogram(dec.imfs[:, a:z, ch : ch + 1].sum(axis=0), dec.fps, window_s=min(2.0, (t1 - t0) / 4))
        written[f"{name}_hht_vs_stft"] = plot_hht_vs_stft(
            zoom, stft, out / f"{name}_hht_vs_stft.png", signal_unit=unit, fmax=top,
            title=f"{d.label}: HHT vs STFT, {d.channel}, t = {t0:.2f}-{t1:.2f} s",
        )
        written[f"{name}_imfs"] = plot_imf_stack(
            dec, out / f"{name}_imfs.png", channel=d.channel, wafa=d.wafa_hz, signal_unit=unit,
        )
        marginals[d.label] = spec.marginal()
    written["marginal_spectra"] = plot_marginal_spectra(marginals, out / "marginal_spectra.png")
    payload = report.to_json()
    payload["figures"] = {k: p.name for k, p in written.items()}
    path = out / "analysis.json"
    write_json(path, payload)
    written["analysis.json"] = path
    return written
