"""Per-IMF summary figures: mean frequency from zero crossings and energy share."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._repr import brief, short_repr

__all__ = ["IMFSummary", "imf_summary", "zero_crossing_freq_hz"]


def zero_crossing_freq_hz(x: np.ndarray, fps: float) -> np.ndarray:
    """Mean frequency of oscillations from the zero-crossing count.

    Parameters
    ----------
    x : np.ndarray [shape=(T, ...)]
        Time first.
    fps : float
        Sampling rate, Hz.

    Returns
    -------
    np.ndarray [shape=(...)]
        crossings / (2 * duration) in Hz: one cycle crosses zero twice.
    """
    x = np.asarray(x, dtype=np.float64)
    s = np.signbit(x)
    crossings = np.count_nonzero(s[1:] != s[:-1], axis=0)
    duration_s = (x.shape[0] - 1) / fps
    return crossings / (2.0 * duration_s)


@dataclass(frozen=True)
class IMFSummary:
    """Summary of a decomposition, one entry per IMF.

    Attributes
    ----------
    mean_freq_hz : np.ndarray [shape=(K,)]
        Energy-weighted mean over channels of each channel's zero-crossing frequency.
    energy_share : np.ndarray [shape=(K,)]
        Each IMF's share of the summed energy (squares) of all IMFs; the trend is excluded
        because it holds the signal's mean and posture.
    trend_energy_ratio : float
        Energy of the trend's variation (mean removed) over the summed IMF energy.
    """

    mean_freq_hz: np.ndarray
    energy_share: np.ndarray
    trend_energy_ratio: float

    def __repr__(self) -> str:
        return short_repr(self, imfs=self.energy_share.size,
                          mean_freq_hz=brief(self.mean_freq_hz),
                          energy_share=brief(self.energy_share),
                          trend_energy_ratio=f"{self.trend_energy_ratio:.3g}")


def imf_summary(imfs: np.ndarray, trend: np.ndarray, fps: float) -> IMFSummary:
    """Mean frequency and energy share of each IMF of a (K, T, C) stack."""
    imfs = np.asarray(imfs, dtype=np.float64)
    energy_kc = np.sum(imfs**2, axis=1)  # (K, C)
    freq_kc = np.stack([zero_crossing_freq_hz(imf, fps) for imf in imfs]) if len(imfs) else np.zeros((0, imfs.shape[-1]))
    weight = energy_kc.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_freq = np.where(weight > 0, np.sum(freq_kc * energy_kc, axis=1) / np.where(weight > 0, weight, 1), 0.0)
    total = weight.sum()
    share = weight / total if total > 0 else np.zeros_like(weight)
    trend = np.asarray(trend, dtype=np.float64)
    trend_var = float(np.sum((trend - trend.mean(axis=0)) ** 2))
    return IMFSummary(mean_freq, share, trend_var / total if total > 0 else float("inf"))
