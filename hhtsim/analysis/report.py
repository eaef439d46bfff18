"""What the analysis of dances found: :class:`DanceAnalysis` per dance, :class:`AnalysisReport`
for a run, their JSON, and the comparison table ``hhtsim analyze`` prints."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from ..hht._repr import brief
from ..hht.decomposition import Decomposition

__all__ = ["METHODS", "PER_BEAT_SEGMENT", "AnalysisReport", "DanceAnalysis", "comparison_table",
           "format_comparison"]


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


