"""Beat grids and motion primitives: the :class:`Beats` model and per-beat / per-bar segments.

The paper (Dong, Cai & Asai 2017, "Motion Primitives") cuts a dance into primitives that are
synchronised with the beats, so each primitive is one beat or one bar of motion. This module
holds the beat grid every tracker returns (:class:`Beats`, also built directly by
:func:`fixed_beats` for a known regular tempo) and turns it into frame ranges
(:func:`segment`, :class:`Segments`) or boundary times (:func:`segment_bounds_s`).

Time runs from 0 at the first audio sample / first motion frame; frames are half-open
``[start, end)`` so consecutive segments share no frame and together cover the clip.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Iterator, Mapping

import numpy as np

from .._arrays import readonly as _readonly
from .._validate import check_positive
from ..errors import ParameterError

__all__ = ["Beats", "Segments", "beat_spans_s", "fixed_beats", "segment", "segment_bounds_s",
           "strong_beats"]

_PER = ("beat", "bar")


def check_beats_per_bar(beats_per_bar) -> int:
    """``beats_per_bar`` as an int >= 1, or a ParameterError naming it."""
    if isinstance(beats_per_bar, (bool, np.bool_)) or not isinstance(beats_per_bar, (int, np.integer)):
        raise ParameterError(f"beats_per_bar={beats_per_bar!r} must be an integer >= 1 (e.g. 4, or 3 for a waltz)")
    if beats_per_bar < 1:
        raise ParameterError(f"beats_per_bar={beats_per_bar} must be >= 1 (e.g. 4, or 3 for a waltz)")
    return int(beats_per_bar)


def strong_beats(strength: np.ndarray, beats_per_bar: int) -> np.ndarray:
    """Guess the downbeats: the bar phase whose beats are strongest on average.

    Parameters
    ----------
    strength : np.ndarray [shape=(B,)]
        Accent strength at each beat (onset strength, low-frequency energy, motion onset).
    beats_per_bar : int
        Beats in one bar (>= 1).

    Returns
    -------
    strong : np.ndarray [shape=(B,), dtype=bool]
        True on beats ``p, p + beats_per_bar, ...`` where phase ``p`` in ``0..beats_per_bar-1``
        has the largest mean strength (ties: the earliest phase). A regular meter is assumed:
        one downbeat every ``beats_per_bar`` beats, no changes of meter.
    """
    strength = np.asarray(strength, dtype=np.float64)
    bpb = check_beats_per_bar(beats_per_bar)
    n = strength.size
    if n == 0:
        return np.zeros(0, dtype=bool)
    scores = [strength[p::bpb].mean() for p in range(min(bpb, n))]
    phase = int(np.argmax(scores))
    return (np.arange(n) - phase) % bpb == 0


@dataclass(frozen=True, eq=False)
class Beats:
    """A beat grid: tempo, beat times and the downbeat (strong beat) guess.

    Parameters
    ----------
    tempo_bpm : float
        Global tempo in beats per minute: the tempo the dynamic-programming tracker ran at
        (estimated, hence quantised by the envelope frame rate, or the fixed ``bpm``);
        NaN when there is none (no onsets, or a clip too short to estimate one), with the
        reason in ``note``. See :attr:`median_tempo_bpm` for the tempo of the beats.
    beat_times_s : np.ndarray [shape=(B,)]
        Beat times in seconds from the start of the clip, strictly increasing. Read-only.
    strong : np.ndarray [shape=(B,), dtype=bool]
        True on downbeats (the first beat of each bar). Read-only.
    beats_per_bar : int
        Beats in one bar (>= 1).
    source : str
        ``"audio:<file>"``, ``"motion"`` or ``"fixed"``.
    duration_s : float, optional
        Length of the analysed clip in seconds (audio samples / sr, motion frames / fps).
    settings : Mapping
        Tracker settings used (start_bpm, tightness, bpm, hop_length, sr, trim, ...). Read-only.
    note : str, optional
        Why there is no tempo, or what limited the beats (e.g. music shorter than the dance).
    """

    tempo_bpm: float
    beat_times_s: np.ndarray
    strong: np.ndarray
    beats_per_bar: int = 4
    source: str = "fixed"
    duration_s: float | None = None
    settings: Mapping = field(default_factory=dict)
    note: str | None = None

    def __post_init__(self):
        times = _readonly(self.beat_times_s, np.float64)
        strong = _readonly(self.strong, bool)
        if times.ndim != 1:
            raise ParameterError(f"beat_times_s must be 1-D (B,); got shape {times.shape}")
        if strong.shape != times.shape:
            raise ParameterError(f"strong has shape {strong.shape}; expected {times.shape} like beat_times_s")
        if not np.all(np.isfinite(times)) or (times.size and times[0] < 0):
            raise ParameterError("beat_times_s must be finite seconds >= 0")
        if np.any(np.diff(times) <= 0):
            raise ParameterError("beat_times_s must be strictly increasing")
        tempo = float(self.tempo_bpm)
        if not (np.isnan(tempo) or (np.isfinite(tempo) and tempo >= 0)):
            raise ParameterError(f"tempo_bpm={self.tempo_bpm} must be a finite number >= 0 "
                                 "(or NaN for no tempo)")
        duration = None if self.duration_s is None else float(self.duration_s)
        if duration is not None and not (np.isfinite(duration) and duration >= 0):
            raise ParameterError(f"duration_s={self.duration_s} must be a finite number >= 0")
        object.__setattr__(self, "beat_times_s", times)
        object.__setattr__(self, "strong", strong)
        object.__setattr__(self, "beats_per_bar", check_beats_per_bar(self.beats_per_bar))
        object.__setattr__(self, "tempo_bpm", tempo)
        object.__setattr__(self, "duration_s", duration)
        object.__setattr__(self, "source", str(self.source))
        object.__setattr__(self, "settings", MappingProxyType(dict(self.settings)))
        object.__setattr__(self, "note", None if self.note is None else str(self.note))

    @property
    def n_beats(self) -> int:
        return int(self.beat_times_s.size)

    def intervals_s(self) -> np.ndarray:
        """(B - 1,) seconds between consecutive beats."""
        return np.diff(self.beat_times_s)

    @property
    def median_tempo_bpm(self) -> float:
        """60 / median beat interval: the tempo of the beats themselves (nan with < 2 beats).

        Not quantised like :attr:`tempo_bpm`, but beat times sit on envelope frames
        (11.6 ms at 22050 Hz / hop 256; 10 ms for motion).
        """
        iv = self.intervals_s()
        return float(60.0 / np.median(iv)) if iv.size else float("nan")

    @property
    def downbeat_times_s(self) -> np.ndarray:
        """(N_bars,) times of the strong beats, seconds."""
        return self.beat_times_s[self.strong]

    @property
    def bar_position(self) -> np.ndarray:
        """(B,) int position of each beat in its bar: 0 on downbeats, 1 on the next beat, ...

        Beats before the first downbeat (a pickup) count back from ``beats_per_bar``.
        """
        idx = np.flatnonzero(self.strong)
        if idx.size == 0:
            return np.arange(self.n_beats) % self.beats_per_bar
        return (np.arange(self.n_beats) - idx[0]) % self.beats_per_bar

    @property
    def has_tempo(self) -> bool:
        return bool(np.isfinite(self.tempo_bpm))

    def __repr__(self) -> str:
        note = f", note={self.note!r}" if self.note else ""
        return (
            f"Beats(tempo_bpm={self.tempo_bpm:.2f}, n_beats={self.n_beats}, "
            f"beats_per_bar={self.beats_per_bar}, source={self.source!r}{note})"
        )


def fixed_beats(
    bpm: float,
    duration_s: float,
    *,
    offset_s: float = 0.0,
    beats_per_bar: int = 4,
    downbeat: int = 0,
) -> Beats:
    """A regular beat grid at a known tempo (no tracking): the paper's "fixed BPM" assumption.

    Parameters
    ----------
    bpm : float
        Tempo in beats per minute (> 0).
    duration_s : float
        Clip length in seconds (> 0); beats at ``offset_s + k * 60 / bpm`` below it.
    offset_s : float
        Time of the first beat, seconds (>= 0).
    beats_per_bar : int
        Beats per bar (>= 1).
    downbeat : int
        Index of the first strong beat (0..beats_per_bar-1).

    Returns
    -------
    Beats
        ``source="fixed"``, ``tempo_bpm=bpm``.

    Examples
    --------
    >>> b = fixed_beats(120, 4.0, beats_per_bar=4)
    >>> b.beat_times_s.tolist(), b.strong.tolist()
    ([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5], [True, False, False, False, True, False, False, False])
    """
    bpm = check_positive("bpm", bpm)
    duration_s = check_positive("duration_s", duration_s)
    bpb = check_beats_per_bar(beats_per_bar)
    if not (np.isfinite(offset_s) and offset_s >= 0):
        raise ParameterError(f"offset_s={offset_s} must be a finite number >= 0")
    if not (isinstance(downbeat, (int, np.integer)) and 0 <= downbeat < bpb):
        raise ParameterError(f"downbeat={downbeat!r} must be an integer in 0..{bpb - 1}")
    period = 60.0 / bpm
    # Integer multiples (not cumulative sums) so long grids do not drift.
    times = offset_s + period * np.arange(int(np.ceil((duration_s - offset_s) / period)) + 1)
    times = times[times < duration_s]
    strong = (np.arange(times.size) - downbeat) % bpb == 0
    return Beats(
        bpm, times, strong, bpb, "fixed", duration_s,
        {"bpm": bpm, "offset_s": float(offset_s), "downbeat": int(downbeat)},
    )


def _check_per(per: str) -> str:
    if per not in _PER:
        raise ParameterError(f"per={per!r} must be one of {_PER}")
    return per


def _boundary_times(beats: Beats, per: str) -> np.ndarray:
    if not isinstance(beats, Beats):
        raise ParameterError(f"beats must be a hhtsim.beats.Beats, got {type(beats).__name__}")
    return beats.beat_times_s if _check_per(per) == "beat" else beats.downbeat_times_s


def _clip_duration_s(beats: Beats, duration_s) -> float:
    """The clip length: ``duration_s`` if given, else the one the Beats carry."""
    if duration_s is None:
        duration_s = beats.duration_s
    if duration_s is None:
        raise ParameterError("duration_s is needed: these Beats do not know the clip length")
    return check_positive("duration_s", duration_s)


def segment_bounds_s(beats: Beats, per: str = "beat", *, duration_s: float | None = None) -> np.ndarray:
    """Segment boundaries in seconds: 0, the beats (or downbeats) inside the clip, the end.

    Parameters
    ----------
    beats : Beats
    per : {"beat", "bar"}
        Cut on every beat, or on every downbeat (one segment per bar).
    duration_s : float, optional
        Clip length in seconds; defaults to ``beats.duration_s``.

    Returns
    -------
    np.ndarray [shape=(S + 1,)]
        Strictly increasing seconds, first 0.0, last ``duration_s``; segment ``i`` is
        ``[bounds[i], bounds[i + 1])``. The first segment (before the first beat) and the last
        (after the last beat) are usually partial.
    """
    inner = _boundary_times(beats, per)
    duration_s = _clip_duration_s(beats, duration_s)
    inner = inner[(inner > 0.0) & (inner < duration_s)]
    return np.concatenate([[0.0], inner, [duration_s]])


def beat_spans_s(beats: Beats, per: str = "beat", *, duration_s: float | None = None) -> np.ndarray:
    """One ``[start, end)`` span per beat (or per bar), in seconds.

    The span of a beat runs from that beat to the next one; the last beat's span is one
    median beat interval long (one median bar for ``per="bar"``), cut at the clip's end. The
    stretch before the first beat belongs to no beat and is left out, so there are exactly as
    many spans as beats (or downbeats) inside the clip. A single beat with no interval to go by
    spans to the clip's end.

    Parameters
    ----------
    beats : Beats
    per : {"beat", "bar"}
    duration_s : float, optional
        Clip length in seconds; defaults to ``beats.duration_s``.

    Returns
    -------
    np.ndarray [shape=(n, 2)]
        Start and end times, s; ``n`` beats (downbeats) with ``0 <= t < duration_s``.
    """
    marks = _boundary_times(beats, per)
    duration_s = _clip_duration_s(beats, duration_s)
    marks = marks[(marks >= 0.0) & (marks < duration_s)]
    if marks.size == 0:
        return np.zeros((0, 2))
    step = np.diff(marks)
    last = marks[-1] + (float(np.median(step)) if step.size else duration_s)
    ends = np.concatenate([marks[1:], [min(last, duration_s)]])
    return np.column_stack([marks, ends])


@dataclass(frozen=True, eq=False)
class Segments:
    """Consecutive frame ranges that cover a clip: one motion primitive per beat or bar.

    Parameters
    ----------
    bounds_frames : np.ndarray [shape=(S + 1,), dtype=int]
        Strictly increasing; first 0, last ``n_frames``. Segment ``i`` is frames
        ``bounds_frames[i] .. bounds_frames[i + 1] - 1`` (half-open). Read-only.
    fps : float
        Frame rate, Hz.
    per : {"beat", "bar"}
    complete : np.ndarray [shape=(S,), dtype=bool]
        True for segments that run from one beat (or downbeat) to the next; False for the
        partial head before the first boundary and tail after the last one. Read-only.
    """

    bounds_frames: np.ndarray
    fps: float
    per: str
    complete: np.ndarray

    def __post_init__(self):
        b = _readonly(self.bounds_frames, np.int64)
        c = _readonly(self.complete, bool)
        if b.ndim != 1 or b.size < 2 or b[0] != 0 or np.any(np.diff(b) <= 0):
            raise ParameterError("bounds_frames must be strictly increasing from 0, with >= 2 entries")
        if c.shape != (b.size - 1,):
            raise ParameterError(f"complete has shape {c.shape}; expected ({b.size - 1},)")
        object.__setattr__(self, "bounds_frames", b)
        object.__setattr__(self, "complete", c)
        object.__setattr__(self, "fps", check_positive("fps", self.fps))
        object.__setattr__(self, "per", _check_per(self.per))

    @property
    def n_frames(self) -> int:
        return int(self.bounds_frames[-1])

    @property
    def starts(self) -> np.ndarray:
        """(S,) first frame of each segment."""
        return self.bounds_frames[:-1]

    @property
    def ends(self) -> np.ndarray:
        """(S,) one past the last frame of each segment (exclusive)."""
        return self.bounds_frames[1:]

    @property
    def bounds_s(self) -> np.ndarray:
        """(S + 1,) boundary times, seconds: ``bounds_frames / fps`` (frame-rounded)."""
        return self.bounds_frames / self.fps

    @property
    def durations_s(self) -> np.ndarray:
        """(S,) segment lengths, seconds."""
        return np.diff(self.bounds_frames) / self.fps

    def as_list(self) -> list[tuple[int, int]]:
        """``[(start_frame, end_frame), ...]``, ends exclusive."""
        return [(int(a), int(b)) for a, b in zip(self.starts, self.ends)]

    def slices(self) -> list[slice]:
        """One ``slice(start, end)`` per segment, for ``motion.values[s]``."""
        return [slice(a, b) for a, b in self.as_list()]

    def __len__(self) -> int:
        return self.bounds_frames.size - 1

    def __iter__(self) -> Iterator[tuple[int, int]]:
        return iter(self.as_list())

    def __getitem__(self, i: int) -> tuple[int, int]:
        return self.as_list()[i]

    def __repr__(self) -> str:
        return (
            f"Segments(n={len(self)}, per={self.per!r}, n_frames={self.n_frames}, "
            f"fps={self.fps:g}, complete={int(self.complete.sum())})"
        )


def segment(motion_or_n_frames, fps: float | None = None, beats: Beats | None = None, per: str = "beat") -> Segments:
    """Cut a clip into motion primitives, one per beat or per bar.

    Parameters
    ----------
    motion_or_n_frames : Motion or int
        The motion (its ``n_frames`` and ``fps`` are used) or a frame count T.
    fps : float, optional
        Frame rate in Hz; required with a frame count, and must match ``motion.fps`` if given
        with a Motion.
    beats : Beats
        Beat times on the same clock as the motion (0 = frame 0).
    per : {"beat", "bar"}
        Cut on every beat, or on every downbeat (``beats.strong``).

    Returns
    -------
    Segments
        Boundaries at ``round(t * fps)`` of each beat (or downbeat) strictly inside the clip,
        plus 0 and T, so the segments cover frames ``0..T-1`` without gaps or overlaps. Beats
        that round to the same frame (very low fps) give one boundary.

    Examples
    --------
    >>> segs = segment(100, 50.0, fixed_beats(120, 2.0, offset_s=0.1), per="beat")
    >>> segs.as_list()
    [(0, 5), (5, 30), (30, 55), (55, 80), (80, 100)]
    """
    from ..motion.motion import Motion

    if isinstance(motion_or_n_frames, Motion):
        m = motion_or_n_frames
        if fps is not None and not np.isclose(float(fps), m.fps, rtol=1e-9):
            raise ParameterError(f"fps={fps} differs from motion.fps={m.fps:g}; omit fps for a Motion")
        n_frames, fps = m.n_frames, m.fps
    elif isinstance(motion_or_n_frames, (int, np.integer)) and not isinstance(motion_or_n_frames, bool):
        n_frames = int(motion_or_n_frames)
        if fps is None:
            raise ParameterError("fps is required when segmenting a frame count")
    else:
        raise ParameterError(
            f"motion_or_n_frames must be a Motion or an int frame count, got {type(motion_or_n_frames).__name__}"
        )
    if n_frames < 1:
        raise ParameterError(f"n_frames={n_frames} must be >= 1")
    fps = check_positive("fps", fps)
    if beats is None:
        raise ParameterError("beats is required (from beats_from_audio, beats_from_motion or fixed_beats)")
    times = _boundary_times(beats, per)
    frames = np.unique(np.rint(times * fps).astype(np.int64))
    inner = frames[(frames > 0) & (frames < n_frames)]
    bounds = np.concatenate([[0], inner, [n_frames]])
    # Complete = starts and ends on a boundary that came from a beat (not a clip edge).
    on_beat = np.isin(bounds, frames)
    complete = on_beat[:-1] & on_beat[1:]
    return Segments(bounds, fps, per, complete)
