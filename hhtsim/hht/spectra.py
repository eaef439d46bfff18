"""Hilbert and marginal spectra of IMFs: amplitude (or energy) over time and frequency.

:func:`hilbert_spectrum` bins the instantaneous amplitude of chosen IMFs and channels over
time and frequency (:func:`frequency_edges`: linear or logarithmic bins) into a
:class:`HilbertSpectrum`; :func:`marginal_spectrum` sums it over time
(:class:`MarginalSpectrum`). The instantaneous attributes they read (Hilbert, normalised
Hilbert or direct quadrature; end effects; masking) are computed in
:mod:`hhtsim.hht.analytic`, whose names are importable from here too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._arrays import readonly as _readonly
from ..errors import ParameterError
from ._repr import short_repr
from .analytic import _as_imfs, _check_fps  # noqa: F401  (importable from here, as before the split)
from .analytic import Instantaneous, _as_instantaneous, instantaneous

__all__ = [
    "Instantaneous",
    "HilbertSpectrum",
    "MarginalSpectrum",
    "instantaneous",
    "hilbert_spectrum",
    "marginal_spectrum",
    "frequency_edges",
]


@dataclass(frozen=True, eq=False)
class HilbertSpectrum:
    """Energy (or amplitude) of the IMFs on a time x frequency grid.

    ``energy[i, j, c]`` is the sum, over the samples of time bin ``i`` and over the selected
    IMFs, of ``a^2`` (``mode="energy"``) or ``a`` (``mode="amplitude"``) wherever the
    instantaneous frequency of channel ``c`` falls in ``[freq_edges_hz[j], freq_edges_hz[j+1])``.
    Frequencies outside the edges, and masked (NaN) ones, are dropped.

    Parameters
    ----------
    times_s : np.ndarray [shape=(n_times,)]
        Mean sample time of each time bin, s.
    time_edges_s : np.ndarray [shape=(n_times + 1,)]
        Bin edges half a sample outside the first and last sample of each bin, s.
    freqs_hz : np.ndarray [shape=(n_freqs,)]
        Bin centres, Hz (geometric centres for log bins).
    freq_edges_hz : np.ndarray [shape=(n_freqs + 1,)]
        Increasing bin edges, Hz; each bin includes its lower edge and excludes its upper one.
    energy : np.ndarray [shape=(n_times, n_freqs, n_channels)]
        Summed ``a^2`` (signal units squared) or ``a`` per bin, see ``mode``.
    mode : str
        ``"energy"`` or ``"amplitude"``.
    scale : str
        ``"linear"``, ``"log"`` or ``"given"`` (explicit edges).
    imf_indices : tuple of int
        The IMFs summed into the spectrum.
    channel_names : tuple of str [length n_channels]
    fps : float
    """

    times_s: np.ndarray
    time_edges_s: np.ndarray
    freqs_hz: np.ndarray
    freq_edges_hz: np.ndarray
    energy: np.ndarray
    mode: str
    scale: str
    imf_indices: tuple[int, ...]
    channel_names: tuple[str, ...]
    fps: float

    def __post_init__(self):
        for name in ("times_s", "time_edges_s", "freqs_hz", "freq_edges_hz", "energy"):
            object.__setattr__(self, name, _readonly(getattr(self, name)))

    def marginal(self) -> "MarginalSpectrum":
        """The marginal spectrum (energy summed over time); see :func:`marginal_spectrum`."""
        return marginal_spectrum(self)

    def __repr__(self) -> str:
        f = self.freq_edges_hz
        return short_repr(self, times=self.times_s.size, freqs=f"{self.freqs_hz.size} "
                          f"({f[0]:.3g}-{f[-1]:.3g} Hz, {self.scale})", mode=repr(self.mode),
                          imfs=len(self.imf_indices), channels=len(self.channel_names))


@dataclass(frozen=True, eq=False)
class MarginalSpectrum:
    """Hilbert spectrum summed over time: how much energy each frequency carries.

    Parameters
    ----------
    freqs_hz : np.ndarray [shape=(n_freqs,)]
        Bin centres, Hz.
    freq_edges_hz : np.ndarray [shape=(n_freqs + 1,)]
    energy : np.ndarray [shape=(n_freqs, n_channels)]
        Summed ``a^2`` (or ``a``, see ``mode``) over all samples and selected IMFs per bin.
    mode : str
    channel_names : tuple of str [length n_channels]
    duration_s : float
        Length of the analysed clip, s (to compare clips of different lengths).
    """

    freqs_hz: np.ndarray
    freq_edges_hz: np.ndarray
    energy: np.ndarray
    mode: str
    channel_names: tuple[str, ...]
    duration_s: float

    def __post_init__(self):
        for name in ("freqs_hz", "freq_edges_hz", "energy"):
            object.__setattr__(self, name, _readonly(getattr(self, name)))

    @property
    def total(self) -> np.ndarray:
        """Energy summed over channels [shape=(n_freqs,)]."""
        return self.energy.sum(axis=1)

    def __repr__(self) -> str:
        f = self.freq_edges_hz
        peak = self.freqs_hz[int(np.argmax(self.total))] if self.total.size else float("nan")
        return short_repr(self, freqs=f"{self.freqs_hz.size} ({f[0]:.3g}-{f[-1]:.3g} Hz)",
                          peak_hz=f"{peak:.3g}", channels=len(self.channel_names),
                          duration_s=f"{self.duration_s:.3g}")


def frequency_edges(fmin: float, fmax: float, n_bins: int, scale: str = "linear") -> np.ndarray:
    """Bin edges for a spectrum.

    Parameters
    ----------
    fmin, fmax : float
        Lowest and highest edge, Hz (``0 <= fmin < fmax``; ``fmin > 0`` for log bins).
    n_bins : int
        Number of bins (>= 1).
    scale : {"linear", "log"}
        Equal widths in Hz, or equal ratios.

    Returns
    -------
    np.ndarray [shape=(n_bins + 1,)]
        Increasing edges, Hz.
    """
    if isinstance(n_bins, bool) or not isinstance(n_bins, (int, np.integer)) or n_bins < 1:
        raise ParameterError(f"n_bins={n_bins!r} must be an int >= 1")
    fmin, fmax = float(fmin), float(fmax)
    if not (np.isfinite(fmin) and np.isfinite(fmax) and 0 <= fmin < fmax):
        raise ParameterError(f"fmin={fmin}, fmax={fmax}: need 0 <= fmin < fmax (Hz)")
    if scale == "linear":
        return np.linspace(fmin, fmax, int(n_bins) + 1)
    if scale == "log":
        if fmin <= 0:
            raise ParameterError(f"fmin={fmin} must be > 0 for log bins; pass e.g. fmin=0.05")
        return np.geomspace(fmin, fmax, int(n_bins) + 1)
    raise ParameterError(f"scale={scale!r} is not one of ('linear', 'log')")


def _select(n: int, which, what: str) -> np.ndarray:
    if which is None:
        return np.arange(n)
    idx = np.atleast_1d(np.asarray(which))
    if idx.dtype.kind not in "iu" or idx.ndim != 1 or idx.size == 0:
        raise ParameterError(f"{what} must be an int or a sequence of ints; got {which!r}")
    if idx.min() < -n or idx.max() >= n:
        raise ParameterError(f"{what}={which!r} out of range for {n}")
    return np.mod(idx, n)


def hilbert_spectrum(source, fps: float | None = None, *, method: str = "hilbert",
                     freq_edges_hz=None, fmin: float | None = None, fmax: float | None = None,
                     n_freqs: int = 128, scale: str = "linear", time_bin_s: float | None = None,
                     mode: str = "energy", imf_indices=None, channels=None) -> HilbertSpectrum:
    """Hilbert spectrum: IMF energy ``a^2`` on a time x frequency grid.

    Each sample of each IMF puts its energy (``mode="energy"``, ``a^2``) or amplitude
    (``mode="amplitude"``) into the frequency bin its instantaneous frequency falls in. Bins
    include the lower edge and exclude the upper one; frequencies outside the edges and
    masked ones (NaN) are dropped. Samples are summed within each time bin and over IMFs.

    Parameters
    ----------
    source : Instantaneous, Decomposition or np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Instantaneous attributes, or IMFs to transform with ``method``.
    fps : float, optional
        Sampling rate, Hz; required for arrays only.
    method : {"hilbert", "nht", "dq"}
        Used when ``source`` is not an Instantaneous.
    freq_edges_hz : np.ndarray [shape=(n_freqs + 1,)], optional
        Explicit increasing bin edges, Hz; overrides fmin, fmax, n_freqs and scale.
    fmin, fmax : float, optional
        Range, Hz. Defaults: fmax = fps / 2; fmin = 0 (linear) or fps / n_frames, one cycle per
        clip (log).
    n_freqs : int
        Number of frequency bins.
    scale : {"linear", "log"}
    time_bin_s : float, optional
        Width of a time bin, s, rounded to whole samples (default: one bin per sample).
    mode : {"energy", "amplitude"}
    imf_indices : int or sequence of int, optional
        IMFs to include (default all).
    channels : int or sequence of int, optional
        Channels to keep (default all).

    Returns
    -------
    HilbertSpectrum
        ``energy [shape=(n_times, n_freqs, n_channels)]`` with ``times_s``, ``freqs_hz`` and
        their edges.
    """
    inst = _as_instantaneous(source, fps, method)
    fps = inst.fps
    if mode not in ("energy", "amplitude"):
        raise ParameterError(f"mode={mode!r} is not one of ('energy', 'amplitude')")
    K, T, C = inst.amplitude.shape
    kk = _select(K, imf_indices, "imf_indices")
    cc = _select(C, channels, "channels")

    if freq_edges_hz is not None:
        edges = np.asarray(freq_edges_hz, dtype=np.float64)
        if edges.ndim != 1 or edges.size < 2 or not np.all(np.isfinite(edges)) \
                or np.any(np.diff(edges) <= 0):
            raise ParameterError(
                "freq_edges_hz must be a 1-D strictly increasing array of >= 2 finite edges (Hz)"
            )
        scale_used = "given"
    else:
        hi = fps / 2.0 if fmax is None else fmax
        lo = (0.0 if scale == "linear" else fps / T) if fmin is None else fmin
        edges = frequency_edges(lo, hi, n_freqs, scale)
        scale_used = scale
    nf = edges.size - 1

    if time_bin_s is None:
        step = 1
    else:
        tb = float(time_bin_s)
        if not (np.isfinite(tb) and tb > 0):
            raise ParameterError(f"time_bin_s={time_bin_s} must be > 0 (seconds)")
        step = max(1, int(round(tb * fps)))
    starts = np.arange(0, T, step)
    nt = starts.size
    ends = np.minimum(starts + step, T)  # exclusive

    freq = inst.freq_hz[kk][:, :, cc]  # (k, T, c)
    w = inst.amplitude[kk][:, :, cc]
    if mode == "energy":
        w = w**2
    fbin = np.searchsorted(edges, np.nan_to_num(freq, nan=np.inf), side="right") - 1
    ok = np.isfinite(freq) & (fbin >= 0) & (fbin < nf)
    tbin = np.broadcast_to((np.arange(T) // step)[None, :, None], freq.shape)
    cidx = np.broadcast_to(np.arange(cc.size)[None, None, :], freq.shape)
    energy = np.zeros((nt, nf, cc.size))
    np.add.at(energy, (tbin[ok], fbin[ok], cidx[ok]), w[ok])

    centres = np.sqrt(edges[:-1] * edges[1:]) if scale_used == "log" else \
        0.5 * (edges[:-1] + edges[1:])
    times = 0.5 * (starts + ends - 1) / fps
    tedges = (np.concatenate([starts, [T]]) - 0.5) / fps
    return HilbertSpectrum(
        times_s=times, time_edges_s=tedges, freqs_hz=centres, freq_edges_hz=edges,
        energy=energy, mode=mode, scale=scale_used, imf_indices=tuple(int(k) for k in kk),
        channel_names=tuple(inst.channel_names[c] for c in cc), fps=fps,
    )


def marginal_spectrum(spectrum, fps: float | None = None, **kwargs) -> MarginalSpectrum:
    """Marginal Hilbert spectrum: the Hilbert spectrum summed over time.

    Parameters
    ----------
    spectrum : HilbertSpectrum, Instantaneous, Decomposition or np.ndarray
        A computed spectrum, or anything :func:`hilbert_spectrum` accepts (then ``fps`` and
        ``kwargs`` go to it).
    fps : float, optional
        Sampling rate, Hz, for arrays.
    **kwargs
        Passed to :func:`hilbert_spectrum` when ``spectrum`` is not one.

    Returns
    -------
    MarginalSpectrum
        ``energy [shape=(n_freqs, n_channels)]``: summed ``a^2`` (or ``a``) per frequency bin.
    """
    if not isinstance(spectrum, HilbertSpectrum):
        spectrum = hilbert_spectrum(spectrum, fps, **kwargs)
    elif kwargs or fps is not None:
        raise ParameterError("fps and spectrum options apply only when spectrum is not a "
                             "HilbertSpectrum; recompute it with hilbert_spectrum(...)")
    duration = float(spectrum.time_edges_s[-1] - spectrum.time_edges_s[0])
    return MarginalSpectrum(
        freqs_hz=spectrum.freqs_hz, freq_edges_hz=spectrum.freq_edges_hz,
        energy=spectrum.energy.sum(axis=0), mode=spectrum.mode,
        channel_names=spectrum.channel_names, duration_s=duration,
    )
