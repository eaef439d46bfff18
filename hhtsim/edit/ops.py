"""Decomposition algebra: every function returns a new Decomposition, inputs are never changed.

The paper's editing operations on IMFs and trends (Dong, Cai & Asai 2017, "Dance Motion
Editing"): scale, drop, add and subtract IMFs (of another dance), exchange IMF ranges, replace or
mix the trend, cut and paste IMFs inside a time window with raised-cosine cross-fades, merge
IMFs. Gains and weights are numbers or arrays over frames and channels (keyframed curves,
:func:`keyframe_weights`; per joint group; windows with fades, :func:`window_weights`), so a
blend can fade in and out and take the trend of some joints and not others. Arguments are 0-based IMF indices (0 = the fastest IMF) and channel selections (indices,
names or a boolean mask over ``channel_names``); :func:`resolve_imfs` turns a scenario's
:class:`~hhtsim.io.scenario.ImfSpec` (1-based, bands by frequency, counts from either end) into
indices for one decomposition.

Two decompositions combined must have the same samples and channel names (the same signal
layout, as :func:`hhtsim.edit.blend.run_blend` makes them). When IMF counts differ (separate
decompositions), a band of the source goes in as a whole: the sum of its IMFs lands in the
first IMF of the destination band, the rest of the band is emptied, so the reconstruction is
what was asked for and ``imfs.sum(0) + trend`` stays the signal of the edited dance.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from .._limits import MAX_GAIN
from .._validate import same_rate
from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from ..hht.modes import merge_imfs
from ..hht.summary import zero_crossing_freq_hz
from ..io.scenario import ImfSpec

__all__ = [
    "add_imfs",
    "channel_mask",
    "cut_imfs",
    "drop_imfs",
    "exchange_imfs",
    "imf_frequencies_hz",
    "imf_indices",
    "keyframe_weights",
    "merge",
    "mix_trend",
    "paste_imfs",
    "replace_imfs",
    "replace_trend",
    "resolve_imfs",
    "scale_imfs",
    "subtract_imfs",
    "window_weights",
]


# ----------------------------------------------------------------------------- selections

def channel_mask(dec: Decomposition, channels=None) -> np.ndarray:
    """(C,) boolean mask: None = all; a mask; indices; or channel names."""
    C = dec.n_channels
    if channels is None:
        return np.ones(C, dtype=bool)
    arr = np.asarray(channels)
    if arr.dtype == bool:
        if arr.shape != (C,):
            raise ParameterError(f"channel mask has shape {arr.shape}; expected ({C},)")
        return arr.copy()
    mask = np.zeros(C, dtype=bool)
    for c in np.atleast_1d(arr).tolist():
        if isinstance(c, str):
            if c not in dec.channel_names:
                raise ParameterError(f"no channel {c!r} in this decomposition")
            mask[dec.channel_names.index(c)] = True
        else:
            if not (-C <= int(c) < C):
                raise ParameterError(f"channel index {c} out of range for {C} channels")
            mask[int(c)] = True
    return mask


def imf_indices(dec: Decomposition, imfs=None) -> np.ndarray:
    """0-based IMF indices: None = all; an int; a sequence; or a slice."""
    K = dec.n_imfs
    if imfs is None:
        return np.arange(K)
    if isinstance(imfs, slice):
        return np.arange(K)[imfs]
    idx = np.atleast_1d(np.asarray(imfs))
    if idx.dtype.kind not in "iu":
        raise ParameterError(f"IMF indices must be integers, got {imfs!r}")
    bad = idx[(idx < 0) | (idx >= K)]
    if bad.size:
        raise ParameterError(f"IMF index {int(bad[0])} out of range: this decomposition has {K} IMFs (0..{K - 1})")
    return idx.astype(np.int64)


def imf_frequencies_hz(dec: Decomposition, channels=None) -> np.ndarray:
    """(K,) mean frequency of each IMF over the chosen channels: the energy-weighted
    zero-crossing rate (:func:`hhtsim.hht.summary.zero_crossing_freq_hz`)."""
    m = channel_mask(dec, channels)
    imfs = dec.imfs[:, :, m]
    out = np.zeros(dec.n_imfs)
    for k in range(dec.n_imfs):
        e = np.sum(imfs[k] ** 2, axis=0)
        f = zero_crossing_freq_hz(imfs[k], dec.fps)
        out[k] = float(np.sum(e * f) / e.sum()) if e.sum() > 0 else 0.0
    return out


def resolve_imfs(spec: ImfSpec | None, dec: Decomposition, channels=None, *, what: str = "imfs",
                 empty_band: str = "error") -> np.ndarray:
    """0-based indices of the IMFs an :class:`ImfSpec` names in ``dec``.

    Raises a ParameterError naming ``what`` when an index is out of range, or when a band
    holds no IMF (listing the IMFs' frequencies) unless ``empty_band="empty"``: then a band no
    IMF of this dance falls in gives no indices (a dance may simply not move in that band).
    """
    K = dec.n_imfs
    if spec is None or spec.kind == "all":
        return np.arange(K)

    def zero_based(i: int) -> int:
        k = i - 1 if i > 0 else K + i
        if not 0 <= k < K:
            raise ParameterError(
                f"{what}: IMF {i} is out of range; this decomposition has {K} IMFs "
                f"(1..{K}, or -1..-{K} from the slowest)"
            )
        return k

    if spec.kind == "index":
        idx = sorted({zero_based(i) for i in spec.indices})
    elif spec.kind == "range":
        a, b = zero_based(spec.first), zero_based(spec.last)
        if a > b:
            raise ParameterError(f"{what}: first = {spec.first} comes after last = {spec.last} among {K} IMFs")
        idx = list(range(a, b + 1))
    elif spec.kind in ("fastest", "slowest"):
        if spec.count > K:
            raise ParameterError(f"{what}: {spec.kind} = {spec.count} but this decomposition has {K} IMFs")
        idx = list(range(spec.count)) if spec.kind == "fastest" else list(range(K - spec.count, K))
    elif spec.kind == "band":
        f = imf_frequencies_hz(dec, channels)
        lo = -np.inf if spec.min_hz is None else spec.min_hz
        hi = np.inf if spec.max_hz is None else spec.max_hz
        idx = [k for k in range(K) if lo <= f[k] < hi]
        if not idx and empty_band != "empty":
            listed = ", ".join(f"{k + 1}: {v:.2f}" for k, v in enumerate(f))
            raise ParameterError(f"{what}: no IMF has its mean frequency in [{lo}, {hi}) Hz (IMF: Hz {listed})")
    else:  # pragma: no cover - ImfSpec validates its kind
        raise ParameterError(f"unknown IMF selection {spec.kind!r}")
    return np.array(idx, dtype=np.int64)


def window_weights(n_frames: int, fps: float, start_s: float, end_s: float, fade_s: float) -> np.ndarray:
    """(T,) weights: 1 inside [start_s, end_s), 0 outside, raised-cosine ramps of ``fade_s``
    seconds centred on each edge (clipped at the clip's ends)."""
    if not end_s > start_s:
        raise ParameterError(f"window end {end_s} s must be after its start {start_s} s")
    if fade_s < 0:
        raise ParameterError(f"fade_s={fade_s} must be >= 0")
    t = np.arange(n_frames) / fps
    if fade_s == 0:
        return ((t >= start_s) & (t < end_s)).astype(np.float64)

    def ramp(x):  # 0 -> 1 across [-fade/2, fade/2]
        u = np.clip(x / fade_s + 0.5, 0.0, 1.0)
        return 0.5 - 0.5 * np.cos(np.pi * u)

    return np.minimum(ramp(t - start_s), ramp(end_s - t))


def _pchip_slopes(t: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(K,) Fritsch-Carlson slopes at the keys: zero at a local extremum and at the first and
    last key (the curve then joins the held values outside the keys without a kink), elsewhere
    the weighted harmonic mean of the neighbouring secants, which keeps every piece monotone."""
    h = np.diff(t)
    delta = np.diff(v) / h
    d = np.zeros_like(v)
    for k in range(1, len(v) - 1):
        a, b = delta[k - 1], delta[k]
        if a * b > 0:
            w1, w2 = 2 * h[k] + h[k - 1], h[k] + 2 * h[k - 1]
            d[k] = (w1 + w2) / (w1 / a + w2 / b)
    return d


def keyframe_weights(times_s: Sequence[float], values: Sequence[float], n_frames: int, fps: float) -> np.ndarray:
    """(T,) a keyframed curve at the frames ``t = k / fps``: monotone cubic interpolation.

    Between two keys the curve is a cubic Hermite piece with Fritsch-Carlson slopes
    (:func:`_pchip_slopes`): it passes through every key, never overshoots them (a weight
    keyed within 0..1 stays within 0..1), is monotone between keys and has a continuous first
    derivative. The slopes are zero at the first and last key, so a curve of two keys is a
    smoothstep ``v0 + (v1 - v0) (3u^2 - 2u^3)`` and its steepest slope is 1.5 times the
    secant's. Before the first key and after the last the curve holds their values.

    Parameters
    ----------
    times_s : sequence of float [shape=(K,)]
        Key times, seconds of the output (0 = its first frame), strictly increasing, K >= 2.
    values : sequence of float [shape=(K,)]
    n_frames : int
    fps : float
        Frames per second of the output.

    Returns
    -------
    np.ndarray [shape=(n_frames,)]
    """
    t = np.asarray(times_s, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    if t.ndim != 1 or t.shape != v.shape or t.size < 2:
        raise ParameterError(f"keyframes need at least two times and as many values; got {t.shape} and {v.shape}")
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(v))):
        raise ParameterError("keyframe times and values must be finite")
    if np.any(np.diff(t) <= 0):
        raise ParameterError(f"keyframe times must increase; got {t.tolist()}")
    x = np.arange(n_frames) / fps
    d = _pchip_slopes(t, v)
    k = np.clip(np.searchsorted(t, x, side="right") - 1, 0, t.size - 2)
    h = t[k + 1] - t[k]
    u = np.clip((x - t[k]) / h, 0.0, 1.0)  # held outside the keys
    h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
    h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
    return h00 * v[k] + h10 * h * d[k] + h01 * v[k + 1] + h11 * h * d[k + 1]


# ------------------------------------------------------------------------------ helpers

def _same_layout(a: Decomposition, b: Decomposition) -> None:
    if not isinstance(b, Decomposition):
        raise ParameterError(f"expected a Decomposition, got {type(b).__name__}")
    if a.n_samples != b.n_samples or a.channel_names != b.channel_names:
        raise ParameterError(
            f"decompositions must share samples and channels; got {a.n_samples} x {a.n_channels} "
            f"and {b.n_samples} x {b.n_channels} (align the dances and use one signal layout)"
        )


def _new(dec: Decomposition, imfs: np.ndarray, trend: np.ndarray, edit: str) -> Decomposition:
    edits = list(dec.provenance.get("edits", ())) + [edit]
    return replace(dec, imfs=imfs, trend=trend, provenance={**dict(dec.provenance), "edits": edits})


def _slots(src: np.ndarray, idx: np.ndarray, sidx: np.ndarray) -> list[np.ndarray]:
    """What goes into each destination IMF ``idx`` from source IMFs ``src[sidx]`` (K', T, C):
    pairwise when the counts match, else the whole band into the first (module notes)."""
    if len(sidx) == len(idx):
        return [src[ks] for ks in sidx]
    band = src[sidx].sum(axis=0)
    return [band] + [np.zeros_like(band)] * (len(idx) - 1)


def _per_frame(x, n_frames: int, n_channels: int, what: str, lo=None, hi=None) -> np.ndarray | float:
    """A number as a float, or an array over frames ((T,) or (T, 1)) or frames and channels
    (T, C_m) as a (T, 1) or (T, C_m) float array (broadcasting over the chosen channels), checked finite and
    within [lo, hi]."""
    a = np.asarray(x, dtype=np.float64)
    if a.ndim == 0:
        out = float(a)
    elif a.shape == (n_frames,):
        out = a[:, None]
    elif a.shape in ((n_frames, n_channels), (n_frames, 1)):
        out = a
    else:
        raise ParameterError(f"{what} has shape {a.shape}; expected a number, ({n_frames},) over frames or "
                             f"({n_frames}, {n_channels}) over frames and the chosen channels")
    if not np.all(np.isfinite(out)):
        raise ParameterError(f"{what} must be finite")
    if (lo is not None and np.min(out) < lo) or (hi is not None and np.max(out) > hi):
        raise ParameterError(f"{what} must be within {lo:g}..{hi:g}")
    return out


def _describe(x) -> str:
    """A number as written; an array as its range (provenance strings)."""
    if np.ndim(x) == 0:
        return str(float(x))
    return f"{float(np.min(x)):g}..{float(np.max(x)):g} (varying)"


def _blend_into(imfs: np.ndarray, idx: np.ndarray, mask: np.ndarray, slots, weight) -> None:
    """imfs[k, :, mask] <- (1 - w) imfs[k, :, mask] + w slot, in place on a fresh copy; ``w`` a
    number, (T,) or (T, C_m)."""
    w = np.asarray(weight, dtype=np.float64)
    w = w[:, None] if w.ndim == 1 else w
    for k, v in zip(idx, slots):
        imfs[k][:, mask] = (1.0 - w) * imfs[k][:, mask] + w * v


# -------------------------------------------------------------------------- operations

def _check_gain(gain, n_frames: int | None = None, n_channels: int = 1):
    """``gain`` as a float, or (with ``n_frames``) an array over frames (T,) or frames and the
    chosen channels (T, C_m) as (T, 1) / (T, C_m), with |gain| <= MAX_GAIN: larger gains
    overflow the rebuilt rotations."""
    if n_frames is not None and np.ndim(gain) > 0:
        g = _per_frame(gain, n_frames, n_channels, "gain")
        if np.max(np.abs(g)) > MAX_GAIN:
            raise ParameterError(f"gain reaches {float(np.max(np.abs(g))):g}: |gain| must be <= {MAX_GAIN:g} "
                                 "(larger gains overflow the joint rotations)")
        return g
    try:
        g = float(gain)
    except (TypeError, ValueError):
        raise ParameterError(f"gain={gain!r} must be a number") from None
    if not (math.isfinite(g) and abs(g) <= MAX_GAIN):
        raise ParameterError(f"gain={gain!r}: |gain| must be <= {MAX_GAIN:g} (larger gains "
                             "overflow the joint rotations)")
    return g


def scale_imfs(dec: Decomposition, gain, imfs=None, channels=None) -> Decomposition:
    """Multiply IMFs (all, or ``imfs``) by ``gain`` in the chosen channels.

    ``gain``: a number, or an array over frames (T,) or frames and the chosen channels (T, C_m)
    (a keyframed gain, a gain faded in over a window)."""
    idx, m = imf_indices(dec, imfs), channel_mask(dec, channels)
    gain = _check_gain(gain, dec.n_samples, int(m.sum()))
    out = np.array(dec.imfs, copy=True)
    for k in idx:
        out[k][:, m] = out[k][:, m] * gain
    return _new(dec, out, dec.trend, f"scale IMFs {idx.tolist()} by {_describe(gain)}")


def drop_imfs(dec: Decomposition, imfs=None, channels=None) -> Decomposition:
    """Remove IMFs (set them to zero) in the chosen channels."""
    return scale_imfs(dec, 0.0, imfs, channels)


def add_imfs(dec: Decomposition, other: Decomposition, imfs=None, channels=None, *,
             gain=1.0, other_imfs=None) -> Decomposition:
    """Add ``gain`` x the IMFs ``other_imfs`` of ``other`` to the IMFs ``imfs`` of ``dec``.

    ``other_imfs`` defaults to ``imfs`` (which defaults to all); with different counts the
    source band is added into the first destination IMF (module notes). ``gain``: a number,
    (T,) or (T, C_m) (:func:`scale_imfs`).
    """
    _same_layout(dec, other)
    idx, m = imf_indices(dec, imfs), channel_mask(dec, channels)
    sidx = imf_indices(other, idx if other_imfs is None else other_imfs)
    out = np.array(dec.imfs, copy=True)
    gain = _check_gain(gain, dec.n_samples, int(m.sum()))
    for k, v in zip(idx, _slots(other.imfs[:, :, m] * gain, idx, sidx)):
        out[k][:, m] += v
    return _new(dec, out, dec.trend, f"add {_describe(gain)} x IMFs {sidx.tolist()} into {idx.tolist()}")


def subtract_imfs(dec: Decomposition, other: Decomposition, imfs=None, channels=None, *,
                  gain=1.0, other_imfs=None) -> Decomposition:
    """:func:`add_imfs` with ``-gain``."""
    return add_imfs(dec, other, imfs, channels, gain=-np.asarray(gain, dtype=np.float64), other_imfs=other_imfs)


def _trend_weight(trend, weight, n_frames: int, n_channels: int):
    """The weight of the source's trend: ``trend`` (bool, a number 0..1, (T,) or (T, C_m)) times
    the operation's ``weight`` (a fade of the operation fades its trend with its IMFs)."""
    tw = float(trend) if isinstance(trend, (bool, np.bool_)) else trend
    tw = _per_frame(tw, n_frames, n_channels, "trend weight", 0.0, 1.0)
    return tw * weight


def replace_imfs(dec: Decomposition, other: Decomposition, imfs=None, channels=None, *,
                 gain=1.0, other_imfs=None, trend=False, weight=1.0) -> Decomposition:
    """The IMFs ``imfs`` of ``dec`` become ``gain`` x those of ``other`` in the chosen channels
    (``other_imfs`` to take another band of ``other``).

    Parameters
    ----------
    gain : float or np.ndarray [shape=(T,) or (T, C_m)]
        On the source's IMFs.
    trend : bool, float or np.ndarray [shape=(T,) or (T, C_m)]
        How much of ``other``'s trend the chosen channels take, 0..1: True = 1 (the trend too),
        False = 0; an array per frame and channel (per joint group: the arms' trend from
        ``other``, the spine's kept). The mix is linear in the decomposed channels (rotation
        vectors about the base dance's mean pose: a weighted mean of two postures in its
        tangent space).
    weight : float or np.ndarray [shape=(T,) or (T, C_m)]
        0..1: ``(1 - weight) dec + weight * gain * other`` in the IMFs, and the trend weight is
        multiplied by it (a fade in or out of the operation fades its trend too).
    """
    _same_layout(dec, other)
    idx, m = imf_indices(dec, imfs), channel_mask(dec, channels)
    sidx = imf_indices(other, idx if other_imfs is None else other_imfs)
    T, Cm = dec.n_samples, int(m.sum())
    w = _per_frame(weight, T, Cm, "weight", 0.0, 1.0)
    out = np.array(dec.imfs, copy=True)
    _blend_into(out, idx, m, _slots(other.imfs[:, :, m] * _check_gain(gain, T, Cm), idx, sidx), w)
    tr = dec.trend
    tw = _trend_weight(trend, w, T, Cm)
    if np.any(tw != 0):
        tr = np.array(dec.trend, copy=True)
        tr[:, m] = (1.0 - tw) * dec.trend[:, m] + tw * other.trend[:, m]
    what = "" if np.ndim(w) == 0 and w == 1.0 else f", weight {_describe(w)}"
    return _new(dec, out, tr, f"replace IMFs {idx.tolist()} by {_describe(gain)} x IMFs {sidx.tolist()}{what}"
                + (f" and the trend (weight {_describe(tw)})" if np.any(tw != 0) else ""))


def exchange_imfs(a: Decomposition, b: Decomposition, imfs=None, channels=None) -> tuple[Decomposition, Decomposition]:
    """Swap the IMFs ``imfs`` between two decompositions in the chosen channels."""
    return replace_imfs(a, b, imfs, channels), replace_imfs(b, a, imfs, channels)


def mix_trend(dec: Decomposition, other: Decomposition, weight, channels=None) -> Decomposition:
    """Trend ``(1 - weight) dec.trend + weight other.trend`` in the chosen channels.

    ``weight``: 0..1, a number or an array over frames (T,) or frames and the chosen channels
    (T, C_m) (keyframes, per joint group, a faded window). The mix is linear in the decomposed
    channels: with rotation vectors about the base dance's mean pose (``representation =
    "rotvec"``) a weighted mean of two postures in its tangent space; with Euler angles only
    near each other (unwrapped to the base's turn).
    """
    _same_layout(dec, other)
    m = channel_mask(dec, channels)
    w = _per_frame(weight, dec.n_samples, int(m.sum()), f"weight={weight!r}" if np.ndim(weight) == 0 else "weight",
                   0.0, 1.0)
    tr = np.array(dec.trend, copy=True)
    tr[:, m] = (1.0 - w) * dec.trend[:, m] + w * other.trend[:, m]
    return _new(dec, dec.imfs, tr, f"mix trend, weight {_describe(w)}")


def replace_trend(dec: Decomposition, other: Decomposition, channels=None) -> Decomposition:
    """The trend of ``other`` in the chosen channels (:func:`mix_trend` with weight 1)."""
    return mix_trend(dec, other, 1.0, channels)


def paste_imfs(dec: Decomposition, other: Decomposition, start_s: float, end_s: float, imfs=None,
               channels=None, *, fade_s: float = 0.25, source_start_s: float | None = None,
               other_imfs=None, trend=False, weight=1.0) -> Decomposition:
    """Paste IMFs of ``other`` into ``[start_s, end_s)`` of ``dec``, cross-faded.

    The pasted part is taken from ``other`` starting at ``source_start_s`` (default
    ``start_s``); raised-cosine ramps of ``fade_s`` seconds blend it in and out
    (:func:`window_weights`). ``trend``: how much of the trend is pasted too (True = 1, a
    number 0..1, (T,) or (T, C_m) per frame and channel: :func:`replace_imfs`). ``weight``
    (0..1, a number, (T,) or (T, C_m)) multiplies the window's weights.
    """
    if not same_rate(dec.fps, other.fps) or dec.channel_names != other.channel_names:
        raise ParameterError("paste needs decompositions with one fps and the same channels")
    T = dec.n_samples
    shift = int(np.round(((start_s if source_start_s is None else source_start_s) - start_s) * dec.fps))
    win = window_weights(T, dec.fps, start_s, end_s, fade_s)
    inside = np.flatnonzero(win > 0)
    if inside.size == 0:
        raise ParameterError(f"paste window [{start_s}, {end_s}) s lies outside the {T / dec.fps:.2f} s clip")
    src_frames = inside + shift
    if src_frames.min() < 0 or src_frames.max() >= other.n_samples:
        raise ParameterError(
            f"paste source [{(inside[0] + shift) / dec.fps:.2f}, {(inside[-1] + shift + 1) / dec.fps:.2f}) s "
            f"lies outside the source's {other.n_samples / other.fps:.2f} s"
        )
    idx, m = imf_indices(dec, imfs), channel_mask(dec, channels)
    sidx = imf_indices(other, idx if other_imfs is None else other_imfs)
    Cm = int(m.sum())
    w = win[:, None] * _per_frame(weight, T, Cm, "weight", 0.0, 1.0)
    shifted = np.zeros((other.n_imfs, T, Cm))
    shifted[:, inside] = other.imfs[:, src_frames][:, :, m]
    out = np.array(dec.imfs, copy=True)
    _blend_into(out, idx, m, _slots(shifted, idx, sidx), w)
    tr = dec.trend
    tw = _trend_weight(trend, w, T, Cm)
    if np.any(tw != 0):
        tr = np.array(dec.trend, copy=True)
        pasted = np.array(dec.trend[:, m], copy=True)
        pasted[inside] = other.trend[src_frames][:, m]
        tr[:, m] = (1.0 - tw) * dec.trend[:, m] + tw * pasted
    return _new(dec, out, tr, f"paste IMFs {sidx.tolist()} into {idx.tolist()} at {start_s}-{end_s} s")


def cut_imfs(dec: Decomposition, start_s: float, end_s: float, imfs=None, channels=None, *,
             fade_s: float = 0.25) -> Decomposition:
    """Remove IMFs inside ``[start_s, end_s)`` with raised-cosine fades (the trend stays)."""
    idx, m = imf_indices(dec, imfs), channel_mask(dec, channels)
    w = window_weights(dec.n_samples, dec.fps, start_s, end_s, fade_s)
    out = np.array(dec.imfs, copy=True)
    for k in idx:
        out[k][:, m] *= (1.0 - w)[:, None]
    return _new(dec, out, dec.trend, f"cut IMFs {idx.tolist()} at {start_s}-{end_s} s")


def merge(dec: Decomposition, groups: Sequence[Sequence[int]]) -> Decomposition:
    """Sum runs of adjacent IMFs into one (0-based groups; :func:`hhtsim.hht.merge_imfs`)."""
    out = merge_imfs(dec, groups)
    return _new(out, out.imfs, out.trend, f"merge IMFs {[list(g) for g in groups]}")
