"""Beats: tempo and beat times from music or from the motion alone, and beat-synchronous
segmentation into motion primitives (Dong, Cai & Asai 2017, "Beat Tracking", "Motion Primitives").

* :func:`beats_from_audio` - librosa's dynamic-programming tracker (Ellis 2007) on a music file
  or samples, with a strong/weak (downbeat) guess.
* :func:`beats_from_motion` - the same tracker on a motion onset envelope from joint speeds,
  when no music exists.
* :func:`fixed_beats` - a regular grid at a known BPM.
* :func:`kinematic_beats_s` - a motion's own accents (minima of its joint speed, no tempo
  assumed), and :func:`beat_alignment` - how they fall on a beat grid: Bailando's beat
  alignment score and the circular phase lock, each against a seeded null.
* :func:`segment` / :func:`segment_bounds_s` - one primitive per beat or per bar.

librosa is imported only when a tracker runs, so importing this package is cheap.
"""

from .audio import AudioError, beats_from_audio, beats_from_envelope, load_audio
from .kinematic import beats_from_motion, kinematic_beats_s, motion_onset_envelope
from .score import BAS_SIGMA_S, beat_alignment, beat_alignment_score, beat_phases, resultant_length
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
    "BAS_SIGMA_S",
    "Beats",
    "Segments",
    "beat_alignment",
    "beat_alignment_score",
    "beat_phases",
    "beat_spans_s",
    "beats_from_audio",
    "beats_from_envelope",
    "beats_from_motion",
    "fixed_beats",
    "kinematic_beats_s",
    "load_audio",
    "motion_onset_envelope",
    "resultant_length",
    "segment",
    "segment_bounds_s",
    "strong_beats",
]
