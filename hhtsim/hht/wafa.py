"""Weighted average frequency (WAFA) of each IMF, over a clip and per segment.

The Weighted Average Frequency Algorithm (Niu et al. 2012, used by Dong, Cai & Asai 2017 for
the IMF frequencies listed beside their Hilbert spectra) turns the noisy instantaneous
frequency of an IMF into one number per IMF and time span:

.. math::

    \\bar f_k = \\frac{\\sum_t w_k(t)\\, \\tilde f_k(t)}{\\sum_t w_k(t)}

with ``f_k(t)`` the instantaneous frequency (Hz), ``w_k(t)`` its weight, and the sums over the
samples ``t`` of the span that survive edge trimming and masking.

Weighting. The default weight is the instantaneous energy ``w = a^2``; ``weighting="amplitude"``
uses ``w = a``. Energy is the default because (1) the Hilbert spectrum plotted beside the WAFA
values is an energy distribution, and with ``w = a^2`` the WAFA is exactly the centroid of the
IMF's marginal Hilbert energy spectrum, so the listed number sits where the IMF's energy is;
(2) the instantaneous frequency is least reliable where the amplitude is small (near-zero
envelopes make the phase ill-defined, and mode-mixing riding waves show up there), and ``a^2``
discounts those samples more strongly than ``a``. Niu et al. weight by the amplitude; both
agree for a constant envelope.

Smoothing (Niu's window). ``smooth=n`` first replaces each ``f_k(t)`` by the mean of the valid
frequencies in a centred rectangular window of ``n`` samples (odd), giving ``\\tilde f_k``;
``smooth=None`` (default) uses ``f_k`` itself. The window only averages neighbouring
frequencies; it cannot make a masked sample valid.

Edge trimming. ``trim`` (default 0.05) is the fraction of the clip dropped at each end before
averaging, because the Hilbert transform's end effects concentrate there even after mirror
extension. The trimming applies to the clip's ends only: a segment inside the clip is used in
full, a segment overlapping the trimmed ends loses those samples.

Masking. Samples whose instantaneous frequency is NaN (negative or above Nyquist, see
:mod:`hhtsim.hht.spectra`) get zero weight. A span with zero total weight (no samples, a zero
IMF) has WAFA NaN.

Channels. ``freq_hz`` is per IMF and channel; ``pooled_hz`` sums numerator and weights over the
channels, so a channel with more energy counts more (the WAFA of the IMF as a multivariate
mode, which is what MEMD aligns across channels).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._arrays import readonly as _ro
from ..errors import ParameterError
from ._repr import brief, short_repr
from .analytic import _as_instantaneous

__all__ = ["WAFA", "wafa", "segment_bounds"]

_WEIGHTINGS = ("energy", "amplitude")


@dataclass(frozen=True, eq=False)
class WAFA:
    """WAFA frequencies of each IMF, for the whole clip and per segment.

    Parameters
    ----------
    freq_hz : np.ndarray [shape=(n_imf, n_channels)]
        Whole clip (after trimming), per IMF and channel, Hz.
    pooled_hz : np.ndarray [shape=(n_imf,)]
        Whole clip, weights summed over channels, Hz.
    weight : np.ndarray [shape=(n_imf, n_channels)]
        Total weight behind ``freq_hz`` (sum of ``a^2`` or ``a`` over the used samples).
    segment_freq_hz : np.ndarray [shape=(n_segments, n_imf, n_channels)]
        Per segment, Hz (``n_segments = 0`` when no segments were given).
    segment_pooled_hz : np.ndarray [shape=(n_segments, n_imf)]
    segment_weight : np.ndarray [shape=(n_segments, n_imf, n_channels)]
    segment_bounds_s : np.ndarray [shape=(n_segments, 2)]
        Start and end of each segment, s (samples with ``start <= t / fps < end``).
    weighting : str
        "energy" (``a^2``) or "amplitude" (``a``).
    trim : float
        Fraction of the clip trimmed at each end.
    smooth : int or None
        Rectangular smoothing window, samples.
    fps : float
    channel_names : tuple of str [length n_channels]
    """

    freq_hz: np.ndarray
    pooled_hz: np.ndarray
    weight: np.ndarray
    segment_freq_hz: np.ndarray
    segment_pooled_hz: np.ndarray
    segment_weight: np.ndarray
    segment_bounds_s: np.ndarray
    weighting: str
    trim: float
    smooth: int | None
    fps: float
    channel_names: tuple[str, ...]

    def __post_init__(self):
        for name in ("freq_hz", "pooled_hz", "weight", "segment_freq_hz", "segment_pooled_hz",
                     "segment_weight", "segment_bounds_s"):
            object.__setattr__(self, name, _ro(getattr(self, name)))

    @property
    def n_imfs(self) -> int:
        return self.freq_hz.shape[0]

    @property
    def n_segments(self) -> int:
        return self.segment_freq_hz.shape[0]

    def __repr__(self) -> str:
        return short_repr(self, pooled_hz=brief(self.pooled_hz), imfs=self.n_imfs,
                          channels=len(self.channel_names), segments=self.n_segments,
                          weighting=repr(self.weighting))


def segment_bounds(segments, fps: float, n_samples: int, units: str = "s") -> np.ndarray:
    """Segment start/end sample indices from boundaries in seconds or samples.

    Parameters
    ----------
    segments : np.ndarray [shape=(n_segments + 1,) or (n_segments, 2)]
        Increasing boundaries ``b_0 < b_1 < ...`` (segment ``i`` is ``[b_i, b_{i+1})``, e.g.
        beat times), or explicit ``[start, end)`` pairs.
    fps : float
        Sampling rate, Hz.
    n_samples : int
        Clip length; segments are clipped to ``[0, n_samples)``.
    units : {"s", "samples"}

    Returns
    -------
    np.ndarray [shape=(n_segments, 2)], int
        ``[start, end)`` sample indices; a segment outside the clip is empty (start == end).
    """
    if units not in ("s", "samples"):
        raise ParameterError(f"units={units!r} is not one of ('s', 'samples')")
    b = np.asarray(segments, dtype=np.float64)
    if b.ndim == 1:
        if b.size < 2:
            raise ParameterError(
                f"segments needs >= 2 boundaries (n_segments + 1); got {b.size}"
            )
        if np.any(np.diff(b) <= 0):
            raise ParameterError("segments boundaries must be strictly increasing")
        pairs = np.stack([b[:-1], b[1:]], axis=1)
    elif b.ndim == 2 and b.shape[1] == 2:
        pairs = b
        if np.any(pairs[:, 1] <= pairs[:, 0]):
            i = int(np.argmax(pairs[:, 1] <= pairs[:, 0]))
            raise ParameterError(f"segment {i} = {pairs[i].tolist()} must have start < end")
    else:
        raise ParameterError(
            f"segments must be boundaries (n + 1,) or [start, end) pairs (n, 2); got {b.shape}"
        )
    if not np.all(np.isfinite(pairs)):
        raise ParameterError("segments must be finite")
    if units == "s":
        # sample t belongs to [b0, b1) when b0 <= t / fps < b1; tolerance for float seconds
        idx = np.ceil(pairs * fps - 1e-9)
    else:
        idx = np.ceil(pairs)
    return np.clip(idx, 0, n_samples).astype(int)


def _smooth(freq: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average of the valid (non-NaN) values along axis 1; NaN stays NaN."""
    valid = np.isfinite(freq)
    half = n // 2

    def window_sum(a):  # cumulative sums: sum of a[t - half .. t + half], zero outside
        c = np.cumsum(np.pad(a, ((0, 0), (half + 1, half), (0, 0))), axis=1)
        return c[:, n:, :] - c[:, :-n, :]

    s = window_sum(np.where(valid, freq, 0.0))
    cnt = window_sum(valid.astype(np.float64))
    with np.errstate(invalid="ignore", divide="ignore"):
        out = s / cnt
    return np.where(valid, out, np.nan)


def wafa(source, fps: float | None = None, *, method: str = "hilbert",
         weighting: str = "energy", trim: float = 0.05, smooth: int | None = None,
         segments=None, units: str = "s") -> WAFA:
    """Weighted average frequency of each IMF (formula and choices: module docstring).

    Parameters
    ----------
    source : Instantaneous, Decomposition or np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Instantaneous attributes, or IMFs (time on axis 1; ``(K, T)`` is one channel) to
        transform with ``method``.
    fps : float, optional
        Sampling rate, Hz; required for arrays only.
    method : {"hilbert", "nht", "dq"}
        Instantaneous-frequency method when ``source`` is not an Instantaneous.
    weighting : {"energy", "amplitude"}
        ``w = a^2`` (default) or ``w = a``.
    trim : float
        Fraction of the clip dropped at each end, ``0 <= trim < 0.5``.
    smooth : int, optional
        Odd length (samples) of Niu's rectangular smoothing window; None for no smoothing.
    segments : np.ndarray [shape=(n_segments + 1,) or (n_segments, 2)], optional
        Segment boundaries (e.g. beat times), see :func:`segment_bounds`.
    units : {"s", "samples"}
        Units of ``segments``.

    Returns
    -------
    WAFA
        ``freq_hz [shape=(n_imf, n_channels)]``, ``pooled_hz [shape=(n_imf,)]`` and the
        per-segment ``segment_freq_hz [shape=(n_segments, n_imf, n_channels)]``.

    Examples
    --------
    >>> t = np.arange(2000) / 100.0
    >>> w = wafa(np.sin(2 * np.pi * 3.0 * t)[None], fps=100.0)
    >>> round(float(w.pooled_hz[0]), 3)
    3.0
    """
    inst = _as_instantaneous(source, fps, method)
    fps = inst.fps
    if weighting not in _WEIGHTINGS:
        raise ParameterError(f"weighting={weighting!r} is not one of {_WEIGHTINGS}")
    trim = float(trim)
    if not (0.0 <= trim < 0.5):
        raise ParameterError(f"trim={trim} must be in [0, 0.5): the fraction cut at each end")
    if smooth is not None:
        if isinstance(smooth, bool) or not isinstance(smooth, (int, np.integer)) \
                or smooth < 1 or smooth % 2 == 0:
            raise ParameterError(f"smooth={smooth!r} must be an odd int >= 1 (samples) or None")
        smooth = int(smooth)
    K, T, C = inst.amplitude.shape

    freq = inst.freq_hz
    if smooth is not None and smooth > 1:
        freq = _smooth(freq, smooth)
    w = inst.amplitude**2 if weighting == "energy" else np.array(inst.amplitude)
    valid = np.isfinite(freq)
    n_trim = int(np.floor(trim * T))
    keep = np.zeros(T, dtype=bool)
    keep[n_trim:T - n_trim] = True
    w = np.where(valid & keep[None, :, None], w, 0.0)
    wf = w * np.where(valid, freq, 0.0)

    # cumulative sums make any number of segments cost one pass
    cw = np.concatenate([np.zeros((K, 1, C)), np.cumsum(w, axis=1)], axis=1)
    cwf = np.concatenate([np.zeros((K, 1, C)), np.cumsum(wf, axis=1)], axis=1)

    def spans(bounds):
        s, e = bounds[:, 0], bounds[:, 1]
        W = np.moveaxis(cw[:, e, :] - cw[:, s, :], 1, 0)  # (S, K, C)
        WF = np.moveaxis(cwf[:, e, :] - cwf[:, s, :], 1, 0)
        with np.errstate(invalid="ignore", divide="ignore"):
            per = np.where(W > 0, WF / W, np.nan)
            pooled = np.where(W.sum(2) > 0, WF.sum(2) / W.sum(2), np.nan)
        return per, pooled, W

    whole, whole_pooled, whole_w = spans(np.array([[0, T]]))
    if segments is None:
        bounds = np.zeros((0, 2), dtype=int)
        seg, seg_pooled, seg_w = np.zeros((0, K, C)), np.zeros((0, K)), np.zeros((0, K, C))
        bounds_s = np.zeros((0, 2))
    else:
        bounds = segment_bounds(segments, fps, T, units)
        seg, seg_pooled, seg_w = spans(bounds)
        b = np.asarray(segments, dtype=np.float64)
        pairs = np.stack([b[:-1], b[1:]], axis=1) if b.ndim == 1 else b
        bounds_s = pairs / fps if units == "samples" else pairs
    return WAFA(
        freq_hz=whole[0], pooled_hz=whole_pooled[0], weight=whole_w[0], segment_freq_hz=seg,
        segment_pooled_hz=seg_pooled, segment_weight=seg_w, segment_bounds_s=bounds_s,
        weighting=weighting, trim=trim, smooth=smooth, fps=fps,
        channel_names=inst.channel_names,
    )
