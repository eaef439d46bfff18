"""Beats: tempo and beat times from music or from the motion alone, and beat-synchronous
segmentation into motion primitives (Dong, Cai & Asai 2017, "Beat Tracking", "Motion Primitives").

* :func:`beats_from_audio` - librosa's dynamic-programming tracker (Ellis 2007) on a music file
  or samples, with a strong/weak (downbeat) guess.
* :func:`beats_from_motion` - the same tracker on a motion onset envelope from joint speeds,
  when no music exists.
* :func:`fixed_beats` - a regular grid at a known BPM.
* :func:`segment` / :func:`segment_bounds_s` - one primitive per beat or per bar.

librosa is imported only when a tracker runs, so importing this package is cheap.
"""

from .audio import AudioError, beats_from_audio, beats_from_envelope, load_audio
from .kinematic import beats_from_motion, motion_onset_envelope
from .segment import (
    Beats,
    Segments,
    beat_spans_s,
    fixed_beats,
    segment,
    segment_bounds_s,
    strong_beats,
)

__all__ = [
    "AudioError",
    "Beats",
    "Segments",
    "beat_spans_s",
    "beats_from_audio",
    "beats_from_envelope",
    "beats_from_motion",
    "fixed_beats",
    "load_audio",
    "motion_onset_envelope",
    "segment",
    "segment_bounds_s",
    "strong_beats",
]
