"""Short-time Fourier spectrogram of a signal, for comparison with its Hilbert spectrum.

The STFT's time and frequency resolutions are tied by the window (``df = 1 / window_s``), which
is why it blurs the few-Hz, beat-length motions the Hilbert spectrum resolves (the paper's
Fig. 4). Built on ``scipy.signal.ShortTimeFFT``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal

from ..errors import ParameterError
from ._repr import short_repr
from .analytic import _check_fps
from .decomposition import Decomposition

__all__ = ["STFTSpectrogram", "stft_spectrogram"]


@dataclass(frozen=True, eq=False)
class STFTSpectrogram:
    """One-sided power spectral density over time.

    Parameters
    ----------
    times_s : np.ndarray [shape=(n_times,)]
        Window centres, s (0 is the first sample).
    freqs_hz : np.ndarray [shape=(n_freqs,)]
        0 to fps / 2 in steps of ``fps / n_fft``, Hz.
    power : np.ndarray [shape=(n_times, n_freqs, n_channels)]
        One-sided PSD, signal units squared per Hz: ``power.sum(1) * df`` is the mean square of
        the (windowed, detrended) signal in each window.
    window_s : float
        Window length, s.
    hop_s : float
        Step between windows, s.
    window : str
        Window name (scipy.signal.get_window).
    channel_names : tuple of str [length n_channels]
    fps : float
    """

    times_s: np.ndarray
    freqs_hz: np.ndarray
    power: np.ndarray
    window_s: float
    hop_s: float
    window: str
    channel_names: tuple[str, ...]
    fps: float

    def __post_init__(self):
        for name in ("times_s", "freqs_hz", "power"):
            a = np.array(getattr(self, name), dtype=np.float64, copy=True)
            a.setflags(write=False)
            object.__setattr__(self, name, a)

    def __repr__(self) -> str:
        return short_repr(self, times=self.times_s.size, freqs=self.freqs_hz.size,
                          window_s=f"{self.window_s:.3g}", channels=len(self.channel_names),
                          fps=f"{self.fps:g}")


def stft_spectrogram(x, fps: float | None = None, *, window_s: float = 1.0,
                     hop_s: float | None = None, window: str = "hann",
                     detrend: str | None = "constant", include_trend: bool = False,
                     channels=None) -> STFTSpectrogram:
    """STFT power spectrogram of a (T, C) signal.

    Parameters
    ----------
    x : Decomposition or np.ndarray [shape=(n_frames,) or (n_frames, n_channels)]
        Time first. For a Decomposition the signal is the sum of its IMFs (the part its Hilbert
        spectrum shows), plus the trend when ``include_trend``.
    fps : float, optional
        Sampling rate, Hz; required for arrays, taken from a Decomposition.
    window_s : float
        Window length, s (rounded to whole samples, at least 4 and at most the clip). The
        frequency resolution is about ``1 / window_s`` Hz.
    hop_s : float, optional
        Step between window centres, s (default ``window_s / 8``, at least one sample).
    window : str
        Any window name ``scipy.signal.get_window`` knows.
    detrend : {"constant", "linear", None}
        Removed from each segment before the FFT; "constant" keeps a posture offset from
        leaking into the lowest bins.
    include_trend : bool
        Add the Decomposition's trend to the signal.
    channels : int or sequence of int, optional
        Channels to keep (default all).

    Returns
    -------
    STFTSpectrogram
        ``power [shape=(n_times, n_freqs, n_channels)]``; windows are centred on samples
        ``0, hop, 2 hop, ...`` up to the last sample, zero-padded beyond the clip.
    """
    if isinstance(x, Decomposition):
        if fps is not None and not np.isclose(float(fps), x.fps):
            raise ParameterError(f"fps={fps} disagrees with the Decomposition's fps={x.fps}; "
                                 "leave fps out")
        fps = x.fps
        sig = x.imfs.sum(axis=0) + (x.trend if include_trend else 0.0)
        names = x.channel_names
    else:
        if fps is None:
            raise ParameterError("fps is required when x is an array; pass fps=<Hz>")
        fps = _check_fps(fps)
        sig = np.asarray(x, dtype=np.float64)
        if sig.ndim == 1:
            sig = sig[:, None]
        if sig.ndim != 2:
            raise ParameterError(f"x must be (T,) or (T, C) with time first; got {sig.shape}")
        if not np.all(np.isfinite(sig)):
            raise ParameterError("x must be finite (no NaN or inf samples)")
        names = tuple(f"ch{c}" for c in range(sig.shape[1]))
    T, C = sig.shape
    if channels is not None:
        cc = np.atleast_1d(np.asarray(channels))
        if cc.dtype.kind not in "iu" or cc.ndim != 1 or cc.size == 0 \
                or cc.min() < -C or cc.max() >= C:
            raise ParameterError(f"channels={channels!r} must be ints in range for {C} channels")
        sig = sig[:, cc]
        names = tuple(names[c] for c in np.mod(cc, C))
    if detrend not in ("constant", "linear", None):
        raise ParameterError(f"detrend={detrend!r} is not one of ('constant', 'linear', None)")

    ws = float(window_s)
    if not (np.isfinite(ws) and ws > 0):
        raise ParameterError(f"window_s={window_s} must be > 0 (seconds)")
    nperseg = int(round(ws * fps))
    if nperseg < 4:
        raise ParameterError(
            f"window_s={window_s} is {nperseg} samples at fps={fps}; need >= 4: use "
            f"window_s >= {4 / fps:g}"
        )
    if nperseg > T:
        raise ParameterError(
            f"window_s={window_s} is {nperseg} samples but the clip has {T}; use "
            f"window_s <= {T / fps:g}"
        )
    if hop_s is None:
        hop = max(1, nperseg // 8)
    else:
        hs = float(hop_s)
        if not (np.isfinite(hs) and hs > 0):
            raise ParameterError(f"hop_s={hop_s} must be > 0 (seconds)")
        hop = max(1, int(round(hs * fps)))
    try:
        win = signal.get_window(window, nperseg, fftbins=True)
    except ValueError as exc:
        raise ParameterError(f"window={window!r}: {exc}") from None

    # 'onesided2X' doubles the non-DC bins, so the PSD integrates to the mean square
    sft = signal.ShortTimeFFT(win, hop, fps, fft_mode="onesided2X", scale_to="psd")
    p1 = (T - 1) // hop + 1  # windows centred on samples 0 .. T-1
    power = sft.spectrogram(sig, detr=detrend, p0=0, p1=p1, axis=0)  # (F, C, n_times)
    power = np.moveaxis(power, -1, 0)  # time first: (n_times, F, C)
    return STFTSpectrogram(
        times_s=sft.t(T, p0=0, p1=p1), freqs_hz=sft.f, power=power,
        window_s=nperseg / fps, hop_s=hop / fps, window=str(window), channel_names=names,
        fps=fps,
    )
