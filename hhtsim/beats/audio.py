"""Beats from music: librosa's dynamic-programming beat tracker (Ellis 2007).

The paper tracks beats with Ellis's tracker and assumes one regular tempo (a fixed BPM). The
tracker has two stages: a global tempo from the autocorrelation of an onset envelope, weighted
by a prior around ``start_bpm``; then a dynamic programme that picks beat times on envelope
peaks, penalising intervals that stray from that tempo (``tightness``). ``bpm=`` skips the
first stage and runs the programme at a fixed tempo.

librosa is imported inside the functions (:mod:`hhtsim.beats._librosa`, which caches its
compiled code in a user folder): it takes seconds to import (and numba compiles the tracker on
first use, about 28 s with an empty cache), and ``import hhtsim`` must stay fast.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import HHTSimError, ParameterError
from .._validate import check_positive
from ._librosa import librosa_module
from .segment import Beats, check_beats_per_bar, strong_beats

__all__ = [
    "AudioError",
    "DEFAULT_SR",
    "DEFAULT_HOP_LENGTH",
    "load_audio",
    "beats_from_audio",
    "beats_from_envelope",
]

DEFAULT_SR = 22050
#: Hop 256 at 22050 Hz (11.6 ms frames), not librosa's 512: the estimated tempo is quantised
#: to 60 * sr / (hop * lag) and hop 512 turns 120 BPM clicks into 117.45 BPM (-2.1 %); hop 256
#: gives 120.19 (+0.2 %). Beat times are unaffected by the hop beyond one frame.
DEFAULT_HOP_LENGTH = 256
#: Upper edge of the band whose onsets guess the downbeats (kick drum and bass: the bar's
#: first beat is usually the loudest low note in popular and dance music).
LOW_BAND_FMAX_HZ = 250.0
#: Softness of ``tempo_range_bpm``: log-prior -0.5 * (octaves outside / this)^2, so a tempo
#: 0.1 octave outside loses 0.08 and one a full octave outside loses 8 (librosa's tempogram
#: score, log(1 + 1e6 * autocorrelation), changes by about 0.7 per halving of the autocorrelation).
RANGE_SOFTNESS_OCTAVES = 0.25
#: A tempo is estimated only from a clip holding at least this many beats at the slowest
#: tempo considered (the low edge of ``tempo_range_bpm``, else an octave below ``start_bpm``):
#: the autocorrelation of a shorter envelope has no second period to find, and a 30-frame
#: clip used to come out at any tempo at all.
MIN_BEATS_FOR_TEMPO = 4


def min_duration_for_tempo_s(start_bpm: float, tempo_range_bpm) -> tuple[float, float]:
    """(shortest clip, slowest tempo) for a tempo estimate, seconds and BPM."""
    slowest = float(tempo_range_bpm[0]) if tempo_range_bpm is not None else start_bpm / 2.0
    return MIN_BEATS_FOR_TEMPO * 60.0 / slowest, slowest


class AudioError(HHTSimError, ValueError):
    """An audio file cannot be used (missing, unreadable, empty); names the file.

    Parameters
    ----------
    message : str
    path : str or PathLike, optional
    """

    def __init__(self, message: str, path=None):
        self.path = None if path is None else str(path)
        self.reason = message
        super().__init__(f"{self.path or '<audio>'}: {message}")


def load_audio(path: str | os.PathLike, sr: int | None = DEFAULT_SR) -> tuple[np.ndarray, int]:
    """Read an audio file (ogg, wav, flac, ... via soundfile) as mono float32.

    Parameters
    ----------
    path : str or PathLike
    sr : int, optional
        Target sample rate in Hz (resampled with librosa/soxr if the file differs);
        None keeps the file's rate.

    Returns
    -------
    y : np.ndarray [shape=(n_samples,), dtype=float32]
        Mono signal (channels averaged), time first.
    sr : int
        Its sample rate, Hz.

    Raises
    ------
    AudioError
        Naming the file: missing, a directory, not audio / unreadable, or no samples.
    ParameterError
        ``sr`` not a positive number.
    """
    import soundfile as sf

    target = None if sr is None else int(check_positive("sr", sr))
    p = Path(path)
    if not p.exists():
        raise AudioError("no such file", p)
    if p.is_dir():
        raise AudioError("is a directory, not an audio file", p)
    try:
        data, file_sr = sf.read(str(p), dtype="float32", always_2d=True)
    except (sf.SoundFileError, RuntimeError, OSError) as exc:
        raise AudioError(f"cannot read as audio (ogg/wav/flac/...): {exc}", p) from None
    if data.shape[0] == 0:
        raise AudioError("contains no audio samples", p)
    y = data.mean(axis=1, dtype=np.float32)
    if target is not None and target != file_sr:
        librosa = librosa_module()
        y = librosa.resample(y, orig_sr=file_sr, target_sr=target).astype(np.float32, copy=False)
        file_sr = target
    return y, int(file_sr)


def _tempo_prior(start_bpm: float, tempo_range_bpm):
    """librosa's log-normal tempo prior (1 octave std around start_bpm) plus a soft range.

    Inside ``[low, high]`` only the log-normal applies; outside, the log-prior also drops as a
    half-normal in octaves beyond the edge (std ``RANGE_SOFTNESS_OCTAVES``). A hard cut-off
    would force a tempo just outside the range (75 BPM for (80, 160)) onto an unrelated one
    inside it; the soft edge keeps it while still beating the octave errors (which lie a
    whole octave from the true tempo, hence well outside an octave-wide range).
    """
    if tempo_range_bpm is None:
        return None
    try:
        lo, hi = (float(v) for v in tempo_range_bpm)
    except (TypeError, ValueError):
        raise ParameterError(f"tempo_range_bpm={tempo_range_bpm!r} must be (low, high) in BPM or None") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and 0 < lo < hi):
        raise ParameterError(f"tempo_range_bpm={tempo_range_bpm!r} must satisfy 0 < low < high")
    import scipy.stats

    class _RangePrior(scipy.stats.rv_continuous):
        # Unnormalised is fine: librosa only takes the argmax of score + logpdf.
        def _logpdf(self, x):
            with np.errstate(divide="ignore"):  # librosa's lag-0 bin is inf BPM -> -inf
                octaves_out = np.maximum(np.log2(lo / x), 0.0) + np.maximum(np.log2(x / hi), 0.0)
            return -0.5 * np.log2(x / start_bpm) ** 2 - 0.5 * (octaves_out / RANGE_SOFTNESS_OCTAVES) ** 2

        def _pdf(self, x):
            return np.exp(self._logpdf(x))

    return _RangePrior(a=0.0, name="tempo_range_prior")


def beats_from_envelope(
    envelope: np.ndarray,
    sr: float,
    hop_length: int = 1,
    *,
    start_bpm: float = 120.0,
    tightness: float = 100.0,
    bpm: float | None = None,
    beats_per_bar: int = 4,
    trim: bool = True,
    tempo_range_bpm: tuple[float, float] | None = None,
    strength: np.ndarray | None = None,
    source: str = "envelope",
    duration_s: float | None = None,
) -> Beats:
    """Run librosa's DP beat tracker on any onset envelope (audio or motion).

    Parameters
    ----------
    envelope : np.ndarray [shape=(N,)]
        Onset strength per frame (>= 0), time first; frame ``n`` is at ``n * hop_length / sr`` s.
    sr : float
        Sample rate in Hz such that ``sr / hop_length`` is the envelope's frame rate.
    hop_length : int
        Samples per envelope frame.
    start_bpm : float
        Centre of the tempo prior, BPM (> 0).
    tightness : float
        How strictly beat intervals follow the tempo (> 0; librosa's default 100).
    bpm : float, optional
        Fixed tempo, BPM (> 0): the DP runs at exactly this tempo (no tempo estimation).
    beats_per_bar : int
        Beats per bar (>= 1) for the downbeat guess.
    trim : bool
        Drop weak beats at the start and end (librosa's ``trim``).
    tempo_range_bpm : (float, float), optional
        Preferred tempi, BPM: outside ``[low, high]`` the prior falls off steeply (soft edge,
        ``RANGE_SOFTNESS_OCTAVES``), on top of librosa's log-normal around ``start_bpm``. An
        octave-wide range such as (80, 160) suppresses octave errors for music whose tempo is
        known to lie in it. None: librosa's prior only.
    strength : np.ndarray [shape=(N,)], optional
        Accent envelope used to guess the downbeats (default: ``envelope``).
    source : str
    duration_s : float, optional
        Clip length recorded in the result.

    Returns
    -------
    Beats
        No beats and ``tempo_bpm`` NaN, with the reason in ``note``, when the envelope is all
        zero (silence, no motion) or, without ``bpm``, when the clip is shorter than
        :data:`MIN_BEATS_FOR_TEMPO` beats at the slowest tempo considered.
    """
    librosa = librosa_module()
    env = np.asarray(envelope, dtype=np.float64)
    if env.ndim != 1 or env.size == 0:
        raise ParameterError(f"envelope must be 1-D (N,) and non-empty; got shape {env.shape}")
    if not np.all(np.isfinite(env)):
        raise ParameterError("envelope must be finite")
    sr = check_positive("sr", sr)
    if isinstance(hop_length, bool) or not isinstance(hop_length, (int, np.integer)) or hop_length < 1:
        raise ParameterError(f"hop_length={hop_length!r} must be an integer >= 1 (e.g. 256)")
    start_bpm = check_positive("start_bpm", start_bpm)
    tightness = check_positive("tightness", tightness)
    bpm = check_positive("bpm", bpm, optional=True)
    bpb = check_beats_per_bar(beats_per_bar)
    prior = _tempo_prior(start_bpm, tempo_range_bpm)
    settings = {
        "start_bpm": start_bpm, "tightness": tightness, "bpm": bpm, "sr": sr,
        "hop_length": int(hop_length), "frame_rate_hz": sr / hop_length, "trim": bool(trim),
        "tempo_range_bpm": None if tempo_range_bpm is None else tuple(float(v) for v in tempo_range_bpm),
    }
    duration = env.size * hop_length / sr if duration_s is None else float(duration_s)
    shortest, slowest = min_duration_for_tempo_s(start_bpm, tempo_range_bpm)
    none = np.zeros(0)
    if not env.any():
        return Beats(float("nan"), none, none.astype(bool), bpb, source, duration_s, settings,
                     note="no onsets: the envelope is all zero (silence or no motion)")
    if bpm is None and duration < shortest:
        return Beats(float("nan"), none, none.astype(bool), bpb, source, duration_s, settings,
                     note=f"{duration:.2f} s is too short to estimate a tempo: it needs "
                          f"{MIN_BEATS_FOR_TEMPO} beats at the slowest tempo considered "
                          f"({slowest:g} BPM), {shortest:.2f} s; give a fixed bpm instead")
    tempo, frames = librosa.beat.beat_track(
        onset_envelope=env, sr=sr, hop_length=int(hop_length), start_bpm=start_bpm,
        tightness=tightness, trim=bool(trim), bpm=bpm, prior=prior, units="frames",
    )
    tempo = float(np.atleast_1d(tempo)[0])
    frames = np.asarray(frames, dtype=np.int64)
    times = frames * (hop_length / sr)
    acc = env if strength is None else np.asarray(strength, dtype=np.float64)
    if frames.size:
        # Accent of a beat = the envelope's peak within +-1/8 beat: beats need not land on
        # the envelope's maximum frame exactly.
        half = max(1, int(round(sr / hop_length * 60.0 / max(tempo, 1e-9) / 8)))
        acc_at = np.array([acc[max(f - half, 0): f + half + 1].max() for f in frames])
        strong = strong_beats(acc_at, bpb)
    else:
        strong = np.zeros(0, dtype=bool)
    return Beats(tempo, times, strong, bpb, source, duration_s, settings)


def beats_from_audio(
    path_or_array,
    sr: int | None = None,
    *,
    start_bpm: float = 120.0,
    tightness: float = 100.0,
    bpm: float | None = None,
    hop_length: int = DEFAULT_HOP_LENGTH,
    beats_per_bar: int = 4,
    trim: bool = True,
    tempo_range_bpm: tuple[float, float] | None = None,
    max_duration_s: float | None = None,
) -> Beats:
    """Beats of music: tempo, beat times and a downbeat guess.

    Parameters
    ----------
    path_or_array : str, PathLike or np.ndarray [shape=(n_samples,) or (n_samples, n_channels)]
        An audio file (ogg, wav, flac via soundfile) or samples, time first.
    sr : int, optional
        For a file: the analysis rate (resampled to it; default 22050 Hz). For an array: its
        sample rate (required).
    start_bpm : float
        Centre of the tempo prior, BPM. librosa's prior is weak (1 octave std): it breaks ties
        between octaves rather than forcing a tempo; see ``tempo_range_bpm``.
    tightness : float
        DP tightness (> 0): larger keeps beat intervals closer to the tempo.
    bpm : float, optional
        Fixed tempo in BPM: the DP places beats at this tempo (librosa's ``bpm=``).
    hop_length : int
        Onset-envelope hop in samples; 256 (not librosa's 512) because the tempo estimate is
        quantised by the hop (see ``DEFAULT_HOP_LENGTH``).
    beats_per_bar : int
        Beats per bar (>= 1; 4 for most dance music, 3 for a waltz).
    trim : bool
        Drop weak leading/trailing beats.
    tempo_range_bpm : (float, float), optional
        Preferred tempo range (soft edges), against octave errors; None = librosa's prior.
    max_duration_s : float, optional
        Track only the first ``max_duration_s`` seconds (the part a dance of that length is
        set to), so tempo and beats describe the overlap. ``settings["audio_duration_s"]``
        keeps the full length.

    Returns
    -------
    Beats
        ``source="audio:<path>"`` (``"audio:<array>"`` for samples). Downbeats: the bar phase
        (0..beats_per_bar-1) whose beats carry the largest mean onset strength below 250 Hz
        (kick and bass); falls back to the full-band onset strength when that band is silent.
        Beat times sit 1-2 envelope frames (12-23 ms at hop 256) after the onsets they mark,
        the latency of librosa's spectral-flux onset strength (measured on click tracks).

    Raises
    ------
    AudioError
        The file is missing, not audio or empty.
    ParameterError
        Bad ``sr``, ``bpm``, ``beats_per_bar``, ``hop_length``, ... (named in the message).

    Examples
    --------
    >>> import librosa, numpy as np
    >>> y = librosa.clicks(times=np.arange(0, 20, 0.5), sr=22050, length=20 * 22050)
    >>> round(beats_from_audio(y, sr=22050).tempo_bpm, 2)
    120.19
    """
    librosa = librosa_module()
    check_beats_per_bar(beats_per_bar)
    check_positive("bpm", bpm, optional=True)
    if isinstance(hop_length, bool) or not isinstance(hop_length, (int, np.integer)) or hop_length < 1:
        raise ParameterError(f"hop_length={hop_length!r} must be an integer >= 1 (e.g. 256)")
    if isinstance(path_or_array, (str, os.PathLike)):
        y, sr = load_audio(path_or_array, DEFAULT_SR if sr is None else sr)
        source = f"audio:{os.fspath(path_or_array)}"
    else:
        if sr is None:
            raise ParameterError("sr (Hz) is required when passing samples instead of a file")
        sr = int(check_positive("sr", sr))
        y = np.asarray(path_or_array, dtype=np.float32)
        if y.ndim == 2 and y.shape[0] < y.shape[1]:
            raise ParameterError(
                f"audio samples have shape {y.shape}, which looks like (n_channels, n_samples) "
                "(librosa's layout); pass time first, (n_samples, n_channels): use y.T"
            )
        if y.ndim == 2:
            y = y.mean(axis=1)  # (n_samples, n_channels), time first like soundfile
        if y.ndim != 1 or y.size == 0:
            raise ParameterError(
                f"audio samples must be (n_samples,) or (n_samples, n_channels) and non-empty; got {np.shape(path_or_array)}"
            )
        if not np.all(np.isfinite(y)):
            raise ParameterError("audio samples must be finite")
        source = "audio:<array>"
    full_s = y.size / sr
    max_duration_s = check_positive("max_duration_s", max_duration_s, optional=True)
    if max_duration_s is not None:
        y = y[: max(1, int(round(max_duration_s * sr)))]
    # The same envelope librosa's beat_track computes from y (median over mel bands).
    env = librosa.onset.onset_strength(y=y, sr=sr, hop_length=hop_length, aggregate=np.median)
    low = librosa.onset.onset_strength(y=y, sr=sr, hop_length=hop_length, n_mels=8, fmax=min(LOW_BAND_FMAX_HZ, sr / 2))
    beats = beats_from_envelope(
        env, sr, hop_length, start_bpm=start_bpm, tightness=tightness, bpm=bpm,
        beats_per_bar=beats_per_bar, trim=trim, tempo_range_bpm=tempo_range_bpm,
        strength=low if low.any() else env, source=source, duration_s=y.size / sr,
    )
    from dataclasses import replace

    return replace(beats, settings={**beats.settings, "audio_duration_s": full_s})
