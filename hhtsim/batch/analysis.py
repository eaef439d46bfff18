"""The paper's dance analysis: NA-MEMD of chosen joints, WAFA, Fibonacci relation, beats, plots.

:func:`analyze_motions` decomposes one or several dances, either jointly (one NA-MEMD over all
dancers' channels, as Dong, Cai & Asai do for the Perfume trio, so IMF k is the same band in
every dancer) or separately, and summarises each dance: per-IMF WAFA, energy share and
frequency range, singular and over-decomposed IMFs, the Fibonacci relation and the tempo.
:func:`write_analysis` writes the figures and ``analysis.json``.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from .._validate import same_rate
from ..errors import ParameterError
from ..hht._repr import brief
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
#: What ``per_beat`` rows of analysis.json cover (one row per beat).
PER_BEAT_SEGMENT = ("from the beat to the next beat; the last beat one median beat interval "
                    "long, cut at the clip's end; the time before the first beat is no beat's")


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
    segment_wafa_hz : np.ndarray [shape=(B, K)]
        WAFA of each IMF in ``channel`` per beat (motion primitive), Hz: one row per beat.
    segment_wafa_pooled_hz : np.ndarray [shape=(B, K)]
        The same, pooled over the dance's channels.
    segment_bounds_s : np.ndarray [shape=(B, 2)]
        Start and end of each beat's segment, s: from the beat to the next one, the last beat
        one median beat interval long (cut at the clip's end); the stretch before the first
        beat belongs to no beat (:func:`hhtsim.beats.beat_spans_s`).
    notes : tuple of str
        Warnings about this dance's analysis (music shorter than the dance, no tempo, ...).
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
    segment_wafa_pooled_hz: np.ndarray
    segment_bounds_s: np.ndarray
    beats: object
    singular: object
    over_decomposed: object
    fibonacci: object
    fibonacci_pooled: object
    notes: tuple[str, ...] = ()

    @property
    def n_imfs(self) -> int:
        return self.decomposition.n_imfs

    def __repr__(self) -> str:
        b = self.beats
        return (f"DanceAnalysis(label={self.label!r}, channel={self.channel!r}, "
                f"imfs={self.n_imfs}, wafa_hz={brief(self.wafa_hz)}, "
                f"tempo_bpm={b.tempo_bpm:.1f}, beats={b.n_beats})")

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
                "n_beats": b.n_beats,
                "beat_times_s": list(b.beat_times_s),
                "strong": [bool(s) for s in b.strong],
                "note": b.note,
            },
            "per_beat": {
                "segment": PER_BEAT_SEGMENT,
                "rows": [
                    {
                        "beat": i + 1,
                        "start_s": float(self.segment_bounds_s[i, 0]),
                        "end_s": float(self.segment_bounds_s[i, 1]),
                        "strong": bool(b.strong[i]),
                        "wafa_hz": self.segment_wafa_hz[i],
                        "wafa_pooled_hz": self.segment_wafa_pooled_hz[i],
                    }
                    for i in range(self.segment_bounds_s.shape[0])
                ],
            },
            "notes": list(self.notes),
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

    def __repr__(self) -> str:
        return (f"AnalysisReport(mode={self.mode!r}, dances={[d.label for d in self.dances]}, "
                f"method={self.config.get('method')!r})")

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
            f" {r['fibonacci_score']:>9.2f} {_num(r['tempo_bpm'], 6, 1)}  {r['tempo_source']}"
        )
    return "\n".join(lines)


def _num(v, width: int, digits: int) -> str:
    return f"{v:>{width}.{digits}f}" if v is not None and np.isfinite(v) else f"{'-':>{width}}"


def _method_options(method: str, *, noise_ratio, seed, n_dirs, trials, standardize) -> dict:
    """The analysis options that apply to ``method`` (keywords of decompose_together)."""
    if method == "na-memd":
        return {"noise_ratio": noise_ratio, "seed": seed, "n_dirs": n_dirs,
                "standardize": standardize}
    if method == "memd":
        return {"n_dirs": n_dirs, "standardize": standardize}
    out = {"seed": seed}
    if trials is not None:
        out["trials"] = trials
    return out


def n_decomposed_channels(method: str, n_channels: int, noise_channels: int = 2) -> int:
    """Channels the directions of (NA-)MEMD must span: the signals plus NA-MEMD's noise."""
    return n_channels + (noise_channels if method == "na-memd" else 0)


def _pick_channel(names, want: str) -> int:
    hits = [i for i, n in enumerate(names) if want.lower() in n.lower()]
    if not hits:
        raise ParameterError(f"channel={want!r} matches none of {', '.join(names)}")
    return hits[0]


#: The rhythm band of :func:`rhythm_channel`, in multiples of the beat frequency: from one bar
#: of four beats to half a beat.
RHYTHM_BAND = (0.25, 2.0)


def rhythm_scores(w, beat_hz: float | None = None) -> np.ndarray:
    """Per channel, the share of its IMF energy in IMFs whose WAFA lies in the rhythm band
    (``RHYTHM_BAND`` x the beat frequency, 2 Hz when the tempo is unknown); -1 for channels
    whose band energy is below 1 % of the largest among channels of the same unit (so a tiny
    but regular channel does not win). [shape=(C,)]

    The paper plots "the most significant angle"; the channel with the most IMF energy is
    usually the slow heading of a turning dancer (Perfume aachan: 0.5 % of the heading's IMF
    energy is in the rhythm band, 56 % of the sideways tilt's), whose spectrum shows little
    but drift.

    Parameters
    ----------
    w : WAFA
        Of the decomposition (``freq_hz`` and ``weight`` [shape=(K, C)]).
    beat_hz : float, optional
        Beat frequency, Hz (tempo / 60).
    """
    from ..hht.memd import channel_units

    f_beat = beat_hz if beat_hz is not None and np.isfinite(beat_hz) and beat_hz > 0 else 2.0
    lo, hi = RHYTHM_BAND[0] * f_beat, RHYTHM_BAND[1] * f_beat
    e = np.asarray(w.weight, dtype=np.float64)
    f = np.asarray(w.freq_hz, dtype=np.float64)
    inside = np.isfinite(f) & (f >= lo) & (f <= hi)
    band = np.where(inside, e, 0.0).sum(axis=0)
    total = e.sum(axis=0)
    share = np.where(total > 0, band / np.where(total > 0, total, 1.0), 0.0)
    units = channel_units(w.channel_names)
    ok = np.zeros(band.size, dtype=bool)
    for u in set(units):
        same = np.array([x == u for x in units])
        ok |= same & (band >= 0.01 * band[same].max()) & (band > 0)
    return np.where(ok, share, -1.0)


def rhythm_channel(w, beat_hz: float | None = None) -> int:
    """The channel that carries the dance's rhythm: the best :func:`rhythm_scores`, or the
    channel with the most IMF energy when no channel has energy in the band."""
    scores = rhythm_scores(w, beat_hz)
    if np.all(scores < 0):
        return int(np.argmax(np.asarray(w.weight).sum(axis=0)))
    return int(np.argmax(scores))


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


def _rhythm_channels(decs: dict, ws: dict, beats: dict) -> dict:
    """The rhythm channel of each dance; dances with the same channels (a joint analysis of
    one rig) get the same one, chosen by their summed scores, so their figures compare."""
    names = {d.channel_names for d in decs.values()}
    if len(names) == 1 and len(decs) > 1:
        total = sum(np.maximum(rhythm_scores(ws[k], beats[k].tempo_bpm / 60.0), 0.0)
                    for k in decs)
        if np.any(total > 0):
            c = int(np.argmax(total))
            return {k: c for k in decs}
    return {k: rhythm_channel(ws[k], beats[k].tempo_bpm / 60.0) for k in decs}


def _music_beats(audio, durations_s: dict, *, bpm, beats_per_bar) -> tuple[dict, dict]:
    """Beats of the music for each dance, tracked over the part the dance covers.

    Returns (label -> Beats, label -> notes). The music is decoded once; music shorter than a
    dance warns (both durations) and leaves the rest of the dance without beats.
    """
    from dataclasses import replace

    from ..beats import beats_from_audio, load_audio

    y, sr = load_audio(audio)
    music_s = y.size / sr
    out, notes, by_length = {}, {}, {}
    for label, dur in durations_s.items():
        key = round(min(dur, music_s), 6)
        if key not in by_length:
            b = beats_from_audio(y, sr=sr, bpm=bpm, beats_per_bar=beats_per_bar,
                                 max_duration_s=key)
            by_length[key] = replace(b, source=f"audio:{audio}")
        b = by_length[key]
        notes[label] = []
        if music_s < dur - 0.5 / sr:
            msg = (f"{label}: the music ({Path(str(audio)).name}, {music_s:.2f} s) is shorter "
                   f"than the dance ({dur:.2f} s): beats, tempo and per-beat WAFA cover only "
                   f"its first {music_s:.2f} s")
            warnings.warn(msg, UserWarning, stacklevel=3)
            notes[label].append(msg)
            b = replace(b, note=msg if b.note is None else f"{b.note}; {msg}")
        out[label] = b
    return out, notes


def _analyse_dance(label, motion, dec, inst, w, ch, *, beats, notes=()) -> DanceAnalysis:
    from ..beats import beat_spans_s

    spans = beat_spans_s(beats, "beat", duration_s=dec.n_samples / dec.fps)
    K = dec.n_imfs
    if len(spans):
        w_seg = wafa(inst, segments=spans)
        seg_wafa, seg_pooled = w_seg.segment_freq_hz[:, :, ch], w_seg.segment_pooled_hz
    else:
        seg_wafa, seg_pooled = np.zeros((0, K)), np.zeros((0, K))
    summary = imf_summary(dec.imfs, dec.trend, dec.fps)
    wafa_ch = w.freq_hz[:, ch]
    notes = tuple(notes)
    if beats.note and not any(beats.note in n for n in notes):
        notes += (f"{label}: {beats.note}",)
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
        segment_wafa_pooled_hz=seg_pooled,
        segment_bounds_s=spans,
        beats=beats,
        singular=singular_imfs(wafa_ch),
        over_decomposed=detect_over_decomposition(dec, wafa_result=w),
        fibonacci=fibonacci_relation(wafa_ch),
        fibonacci_pooled=fibonacci_relation(w.pooled_hz),
        notes=notes,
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
    trials: int | None = None,
    standardize: bool | None = None,
    beat_options: Mapping | None = None,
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
        "Xrotation"); default the channel that carries the rhythm (:func:`rhythm_channel`).
    audio : path or None
        Music for the beat tracker (used for every dance), tracked over the part each dance
        covers; music shorter than a dance warns. Without it beats come from the motion.
    bpm : float, optional
        Fixed tempo for the tracker.
    beats_per_bar : int
    trials : int, optional
        Ensemble size of "eemd" and "ceemdan" (default 100).
    standardize : bool or None
        (NA-)MEMD channel standardisation; None: on when the channels mix units (see
        :class:`hhtsim.hht.MEMDConfig`).
    beat_options : mapping, optional
        Keywords of :func:`hhtsim.beats.beats_from_motion` for motion beats, e.g.
        ``{"joints": "feet", "tempo_range_bpm": (120, 240)}`` for salsa.
    progress : bool
        Progress while sifting.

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
    cfg = {"joints": joints, "representation": representation,
           "include_positions": include_positions, "method": method, "noise_ratio": noise_ratio,
           "seed": seed, "n_dirs": n_dirs, "mode": mode, "channel": channel,
           "audio": None if audio is None else str(audio), "bpm": bpm,
           "beats_per_bar": beats_per_bar, "trials": trials, "standardize": standardize,
           "beat_options": dict(beat_options or {})}
    kw = {"method": method, "progress": progress,
          **_method_options(method, noise_ratio=noise_ratio, seed=seed, n_dirs=n_dirs,
                            trials=trials, standardize=standardize)}
    if mode == "joint":
        fps = {round(s.fps, 6) for s in sigs.values()}
        if not same_rate(*fps):
            raise ParameterError(
                f"joint analysis needs one frame rate, got {sorted(fps)} fps; "
                "use mode='separate' (--separate) or resample the motions"
            )
    # the frames each dance keeps: a joint analysis crops to the shortest dance
    n_used = {k: (min(s.n_frames for s in sigs.values()) if mode == "joint" else s.n_frames)
              for k, s in sigs.items()}
    if channel:
        for k in labels:
            _pick_channel(sigs[k].channel_names, channel)  # fails before the sifting
    # beats first: a bad music file fails before minutes of sifting
    notes: dict = {k: [] for k in labels}
    if audio is not None:
        beats, notes = _music_beats(audio, {k: n_used[k] / sigs[k].fps for k in labels},
                                    bpm=bpm, beats_per_bar=beats_per_bar)
    else:
        from ..beats import beats_from_motion

        beats = {k: beats_from_motion(m.with_values(m.values[: n_used[k]]), bpm=bpm,
                                      beats_per_bar=beats_per_bar, **dict(beat_options or {}))
                 for k, m in motions.items()}
    if mode == "joint":
        # synchronised takes (the Perfume trio): one NA-MEMD, IMF k the same band in every dance
        joint = decompose_together([sigs[k] for k in labels], labels=labels, on_length="crop", **kw)
        decs = dict(zip(labels, joint))
        cfg["n_frames_used"] = joint[0].n_samples
    else:
        decs = {k: decompose_together([sigs[k]], labels=[k], **kw)[0] for k in labels}
    insts = {k: instantaneous(decs[k]) for k in labels}
    ws = {k: wafa(insts[k]) for k in labels}
    if channel:
        chs = {k: _pick_channel(decs[k].channel_names, channel) for k in labels}
    else:
        chs = _rhythm_channels(decs, ws, beats)
    dances = [_analyse_dance(k, motions[k], decs[k], insts[k], ws[k], chs[k], beats=beats[k],
                             notes=notes[k]) for k in labels]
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
