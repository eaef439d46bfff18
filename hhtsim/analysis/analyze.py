"""The paper's dance analysis: NA-MEMD of chosen joints, WAFA, Fibonacci relation, beats.

:func:`analyze_motions` decomposes one or several dances, either jointly (one NA-MEMD over all
dancers' channels, as Dong, Cai & Asai do for the Perfume trio, so IMF k is the same band in
every dancer) or separately, and summarises each dance: per-IMF WAFA, energy share and
frequency range, singular and over-decomposed IMFs, the Fibonacci relation and the tempo.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Mapping

import numpy as np

from .._validate import same_rate
from ..errors import ParameterError
from ..hht.joint import decompose_together
from ..hht.modes import detect_over_decomposition, fibonacci_relation, singular_imfs
from ..hht.spectra import instantaneous
from ..hht.summary import imf_summary
from ..hht.wafa import wafa
from ..motion.motion import Motion
from ..motion.represent import to_signals
from .report import METHODS, AnalysisReport, DanceAnalysis
from .rhythm import _freq_ranges, _pick_channel, _rhythm_channels

__all__ = ["analyze_motions", "n_decomposed_channels"]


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


