"""Instantaneous amplitude, frequency and phase of IMFs (:func:`instantaneous`).

Three ways to get the instantaneous attributes of an IMF ``x(t) = a(t) cos(theta(t))``
(Huang et al. 2009, "On instantaneous frequency", Adv. Adapt. Data Anal. 1(2)):

- ``"hilbert"``: the analytic signal ``z = x + i H[x]`` (``scipy.signal.hilbert``);
  amplitude ``|z|``, phase ``unwrap(angle(z))``. Exact only when the AM and FM spectra do not
  overlap (Bedrosian) and the FM part is nearly a quadrature pair (Nuttall).
- ``"nht"``: the normalised Hilbert transform. The IMF is divided by a cubic-spline envelope
  through the maxima of ``|x|`` repeatedly until ``|F| <= 1``; ``F`` is the FM part, the product
  of the envelopes the AM part (the amplitude). The Hilbert transform of ``F`` gives the phase,
  so Bedrosian's condition no longer matters.
- ``"dq"``: direct quadrature. Same normalisation; the quadrature of ``F = cos(theta)`` is
  ``sqrt(1 - F^2)`` with the sign of ``-dF/dt`` (the quadrant correction of
  ``phi = arctan(F / sqrt(1 - F^2))``), so ``theta = atan2(q, F)`` with no transform at all.

In every method the instantaneous frequency is ``d theta / dt / (2 pi)`` (central differences of
the unwrapped phase, in Hz).

End effects. The FFT-based Hilbert transform treats the signal as periodic, so a clip that does
not end where it started leaks a jump into both ends. With ``edge="mirror"`` (the default of
"hilbert" and "nht"; "dq" is local and uses no extension by default) each
IMF is extended at each end by its mirror image about the extremum nearest that end, the
boundary idea of EMD sifting (Rilling et al. 2003): an oscillation is locally symmetric about an
extremum, so the extension continues it with matching value and slope. The centre is the clip's
end itself when the parabola through the three end samples peaks within 3/4 sample of it (the
clip starts on a crest), otherwise the first (last) interior extremum; it is placed on the
whole or half sample nearest the parabolic vertex. The extension is ``pad`` samples long
(default: the clip length; the mirror repeats beyond the available samples); the transforms
and the phase derivative run on the extended signal and the result is cropped back to the clip.
A monotone IMF is reflected about its end sample. ``edge="none"`` transforms the clip as it is
(best only for clips holding whole periods). Measured: an FM tone 20 +- 5 Hz at 1 kHz over
3.73 s has median IF error 0.002 Hz with mirroring and 0.017 Hz without.

Masking. Negative frequencies (a phase running backwards, e.g. where a mode-mixed IMF is
dominated by a riding wave) and frequencies above the Nyquist rate ``fps / 2`` have no physical
meaning. They are replaced by NaN in ``freq_hz`` (a plain float array, so NumPy's ``nan*``
functions and the spectra here simply skip them; masked arrays are easy to lose in arithmetic).
Amplitude and phase stay unmasked. The spectra and WAFA give masked samples no weight.

:class:`Instantaneous` holds the result; the input checks shared by the spectra, WAFA and the
mode checks (:func:`_as_imfs`, :func:`_as_instantaneous`, :func:`_check_fps`) are here too.
The spectra built on it are in :mod:`hhtsim.hht.spectra`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import interpolate, signal

from .._arrays import readonly as _readonly
from .._validate import check_positive
from ..errors import ParameterError
from ._repr import short_repr
from .decomposition import Decomposition

__all__ = ["Instantaneous", "instantaneous"]


_METHODS = ("hilbert", "nht", "dq")
_EDGES = ("mirror", "none")
_TWO_PI = 2.0 * np.pi


@dataclass(frozen=True, eq=False)
class Instantaneous:
    """Instantaneous attributes of a set of IMFs, time on axis 1.

    Parameters
    ----------
    amplitude : np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Instantaneous amplitude ``a(t) >= 0``, in the signal's units.
    freq_hz : np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Instantaneous frequency in Hz; NaN where it was negative or above ``fps / 2``.
    phase : np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Unwrapped instantaneous phase in radians (``x = a cos(phase)``), the first sample of
        each series in ``(-pi, pi]``.
    fps : float
        Sampling rate, Hz.
    method : str
        ``"hilbert"``, ``"nht"`` or ``"dq"`` (``"given"`` when built by hand).
    channel_names : tuple of str [length n_channels]
    """

    amplitude: np.ndarray
    freq_hz: np.ndarray
    phase: np.ndarray
    fps: float
    method: str = "given"
    channel_names: tuple[str, ...] = ()

    def __post_init__(self):
        amp = _readonly(self.amplitude)
        freq = _readonly(self.freq_hz)
        phase = _readonly(self.phase)
        if amp.ndim != 3 or freq.shape != amp.shape or phase.shape != amp.shape:
            raise ParameterError(
                f"amplitude {amp.shape}, freq_hz {freq.shape} and phase {phase.shape} must all "
                "be (n_imf, n_frames, n_channels)"
            )
        fps = _check_fps(self.fps)
        names = tuple(str(n) for n in self.channel_names) or tuple(
            f"ch{c}" for c in range(amp.shape[2])
        )
        if len(names) != amp.shape[2]:
            raise ParameterError(f"{len(names)} channel_names for {amp.shape[2]} channels")
        object.__setattr__(self, "amplitude", amp)
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "phase", phase)
        object.__setattr__(self, "fps", fps)
        object.__setattr__(self, "channel_names", names)

    @property
    def n_imfs(self) -> int:
        return self.amplitude.shape[0]

    @property
    def n_samples(self) -> int:
        return self.amplitude.shape[1]

    @property
    def n_channels(self) -> int:
        return self.amplitude.shape[2]

    @property
    def energy(self) -> np.ndarray:
        """Instantaneous energy ``amplitude**2`` [shape=(n_imf, n_frames, n_channels)]."""
        return self.amplitude**2

    @property
    def times_s(self) -> np.ndarray:
        """Sample times ``t / fps`` in seconds [shape=(n_frames,)]."""
        return np.arange(self.n_samples) / self.fps

    def __repr__(self) -> str:
        return short_repr(self, method=repr(self.method), imfs=self.n_imfs,
                          samples=self.n_samples, channels=self.n_channels, fps=f"{self.fps:g}")


def _check_fps(fps) -> float:
    return check_positive("fps", fps, unit="Hz")


def _as_imfs(source, fps=None, *, name: str = "imfs"):
    """Normalise a Decomposition or an IMF array to ``(imfs (K, T, C), fps, channel_names)``.

    A Decomposition supplies its fps (an explicit ``fps`` must agree with it); arrays need
    ``fps``. ``(K, T)`` arrays are one channel and become ``(K, T, 1)``.
    """
    if isinstance(source, Decomposition):
        if fps is not None and not np.isclose(float(fps), source.fps):
            raise ParameterError(
                f"fps={fps} disagrees with the Decomposition's fps={source.fps}; "
                "leave fps out when passing a Decomposition"
            )
        return np.asarray(source.imfs, dtype=np.float64), source.fps, source.channel_names
    if fps is None:
        raise ParameterError(
            f"fps is required when {name} is an array; pass fps=<sampling rate in Hz> "
            "or a Decomposition"
        )
    fps = _check_fps(fps)
    try:
        imfs = np.asarray(source, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(
            f"{name} must be a Decomposition or an array (K, T, C); got {type(source).__name__}"
        ) from None
    if imfs.ndim == 2:
        imfs = imfs[:, :, None]
    if imfs.ndim != 3:
        raise ParameterError(
            f"{name} must be (n_imf, n_frames, n_channels) or (n_imf, n_frames); got shape "
            f"{imfs.shape} (a single 1-D IMF x is x[None])"
        )
    K, T, C = imfs.shape
    if K < 1 or C < 1:
        raise ParameterError(f"{name} has shape {imfs.shape}: need at least one IMF and channel")
    if T < 4:
        raise ParameterError(f"{name} need at least 4 samples in time (axis 1); got {T}")
    if not np.all(np.isfinite(imfs)):
        k, t, c = np.argwhere(~np.isfinite(imfs))[0]
        raise ParameterError(f"{name} must be finite; IMF {k}, sample {t}, channel {c} is "
                             f"{imfs[k, t, c]}")
    return imfs, fps, tuple(f"ch{c}" for c in range(C))


def _as_instantaneous(source, fps=None, method="hilbert", **kwargs) -> Instantaneous:
    """An Instantaneous as it is, or computed from a Decomposition / IMF array."""
    if isinstance(source, Instantaneous):
        if fps is not None and not np.isclose(float(fps), source.fps):
            raise ParameterError(
                f"fps={fps} disagrees with the Instantaneous' fps={source.fps}; leave fps out"
            )
        return source
    return instantaneous(source, fps, method=method, **kwargs)


def _first_extremum(y: np.ndarray) -> tuple[int, float] | None:
    """First strict interior extremum of a 1-D series and its parabolic vertex offset."""
    d = np.diff(y)
    hits = np.flatnonzero(d[:-1] * d[1:] < 0)
    if hits.size == 0:
        return None
    e = int(hits[0]) + 1
    curv = y[e - 1] - 2.0 * y[e] + y[e + 1]
    delta = 0.5 * (y[e - 1] - y[e + 1]) / curv if curv != 0 else 0.0
    return e, float(np.clip(delta, -0.5, 0.5))


def _left_extension_1d(y: np.ndarray, pad: int) -> np.ndarray:
    """``pad`` samples before y: y mirrored about the extremum nearest its start.

    A mirror about an extremum continues an oscillation smoothly (value and slope), so the
    centre is the clip start when the parabola through the first three samples has its vertex
    within three quarters of a sample of it (the clip begins on a peak or trough), and otherwise
    the first interior extremum (Rilling's boundary rule in spirit). The centre is placed on
    the nearest whole or half sample to the parabolic vertex: a mirror about sample ``c``
    ("reflect", position ``-j`` takes ``y[2c + j]``) or about ``c - 1/2`` ("symmetric",
    ``y[2c - 1 + j]``). Beyond the available samples the mirror repeats (``np.pad``).
    """
    T = y.shape[0]
    curv = y[0] - 2.0 * y[1] + y[2]
    v = 1.0 + 0.5 * (y[0] - y[2]) / curv if curv != 0 else np.inf  # vertex position
    if -0.75 <= v < -0.25:
        a, mode = 0, "symmetric"  # centre -1/2
    elif -0.25 <= v <= 0.25:
        a, mode = 0, "reflect"  # centre 0
    elif 0.25 < v <= 0.75:
        a, mode = 1, "symmetric"  # centre 1/2
    else:
        ext = _first_extremum(y)
        if ext is None:  # monotone: reflect about the end sample
            a, mode = 0, "reflect"
        else:
            e, delta = ext
            if delta > 0.25:
                a, mode = e + 1, "symmetric"  # centre e + 1/2
            elif delta < -0.25:
                a, mode = e, "symmetric"  # centre e - 1/2
            else:
                a, mode = e, "reflect"
    if T - a < 2:
        a, mode = 0, "reflect"
    # pad y[a:] by pad + a so that y[:a] coincides with the mirror's first part
    return np.pad(y[a:], (pad + a, 0), mode=mode)[:pad]


def _mirror_extend(x: np.ndarray, pad: int) -> np.ndarray:
    """x (T, N) with ``pad`` mirrored samples before and after each column."""
    T, N = x.shape
    out = np.empty((T + 2 * pad, N))
    out[pad:pad + T] = x
    for n in range(N):
        out[:pad, n] = _left_extension_1d(x[:, n], pad)
        out[pad + T:, n] = _left_extension_1d(x[::-1, n], pad)[::-1]
    return out


def _envelope(absx: np.ndarray) -> np.ndarray:
    """Cubic spline through the maxima of |x| (1-D), ends held at the nearest maximum.

    Each maximum is refined to its parabolic vertex through the three samples around it: a
    sampled peak lies below and beside the true one, and knots at the samples would make
    |F| = 1 exactly there, which direct quadrature turns into a phase error of up to half a
    sample step.
    """
    T = absx.shape[0]
    peaks = signal.find_peaks(absx)[0]  # interior; plateaus give their middle sample
    if peaks.size == 0:
        return np.full(T, max(absx.max(), np.finfo(float).tiny))
    y0, y1, y2 = absx[peaks - 1], absx[peaks], absx[peaks + 1]
    curv = y0 - 2.0 * y1 + y2
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(curv < 0, 0.5 * (y0 - y2) / curv, 0.0)
    delta = np.clip(delta, -0.5, 0.5)
    tp = peaks + delta
    vp = y1 - 0.25 * (y0 - y2) * delta
    t = np.concatenate([[0.0], tp, [T - 1.0]])
    v = np.concatenate([[vp[0]], vp, [vp[-1]]])
    t, first = np.unique(t, return_index=True)
    v = v[first]
    if t.size < 2:
        return np.full(T, v[0])
    kind = "not-a-knot" if t.size >= 4 else "natural"
    return interpolate.CubicSpline(t, v, bc_type=kind)(np.arange(T))


def _normalise_am(x: np.ndarray, max_iter: int = 10):
    """Split x (T, N) into FM part F (|F| <= 1) and AM envelope a (x = a F), Huang 2009 §3.1.

    Divides by the spline envelope of |x| at least once and repeats until |F| <= 1 (spline
    undershoot between maxima leaves values above 1); after ``max_iter`` rounds F is clipped.
    """
    F = np.array(x, copy=True)
    env = np.ones_like(F)
    for n in range(F.shape[1]):
        col = F[:, n]
        scale = np.max(np.abs(col))
        if scale == 0:  # a zero IMF (constant channel, EMD padding) has amplitude zero
            env[:, n] = 0.0
            continue
        for it in range(max_iter):
            absx = np.abs(col)
            if it > 0 and np.all(absx <= 1.0):
                break
            # a spline dipping to ~0 between maxima must not blow the FM part up
            e = np.maximum(_envelope(absx), 1e-6 * np.max(absx))
            col = col / e
            env[:, n] *= e
        F[:, n] = np.clip(col, -1.0, 1.0)
    return F, env


def _transform_block(x: np.ndarray, method: str):
    """Amplitude and (wrapped) phase of a (T, N) block of IMF series."""
    if method == "hilbert":
        z = signal.hilbert(x, axis=0)
        return np.abs(z), np.angle(z)
    F, env = _normalise_am(x)
    if method == "nht":
        return env, np.angle(signal.hilbert(F, axis=0))
    # direct quadrature: sin(theta) has the sign of -dF/dt for an increasing phase
    q = -np.sign(np.gradient(F, axis=0)) * np.sqrt(np.clip(1.0 - F**2, 0.0, None))
    return env, np.arctan2(q, F)


def instantaneous(imfs, fps: float | None = None, *, method: str = "hilbert",
                  edge: str | None = None, pad: int | None = None) -> Instantaneous:
    """Instantaneous amplitude, frequency and phase of each IMF.

    Parameters
    ----------
    imfs : Decomposition or np.ndarray [shape=(n_imf, n_frames, n_channels) or (n_imf, n_frames)]
        Time on axis 1. A ``(K, T)`` array is one channel. The trend of a Decomposition is not
        an IMF and is not transformed.
    fps : float, optional
        Sampling rate in Hz; required for arrays, taken from a Decomposition.
    method : {"hilbert", "nht", "dq"}
        Analytic signal, normalised Hilbert transform, or direct quadrature (module docstring).
    edge : {"mirror", "none"}, optional
        End-effect treatment: mirror extension about the end extrema, or none. Default
        "mirror" for "hilbert" and "nht" (the FFT-based transform sees the whole clip), "none"
        for "dq": direct quadrature is local, and a mirror only adds the error of the
        extension at the ends (a 5 Hz tone at 100 fps: 1.13 Hz off at the first and last
        sample with the mirror, 0.002 Hz without).
    pad : int, optional
        Length of the mirror extension at each end, samples (default: the clip length).

    Returns
    -------
    Instantaneous
        ``amplitude``, ``freq_hz`` (NaN where negative or above ``fps / 2``) and ``phase``
        (radians), each ``[shape=(n_imf, n_frames, n_channels)]``. An all-zero IMF has
        amplitude zero with every method, so it adds no energy anywhere.

    Examples
    --------
    >>> t = np.arange(1000) / 100.0
    >>> inst = instantaneous(np.cos(2 * np.pi * 5 * t)[None], fps=100.0)
    >>> inst.freq_hz.shape
    (1, 1000, 1)
    >>> round(float(np.nanmedian(inst.freq_hz)), 3)
    5.0
    """
    x, fps, names = _as_imfs(imfs, fps)
    if method not in _METHODS:
        raise ParameterError(f"method={method!r} is not one of {_METHODS}")
    if edge is None:
        edge = "none" if method == "dq" else "mirror"
    if edge not in _EDGES:
        raise ParameterError(f"edge={edge!r} is not one of {_EDGES}")
    K, T, C = x.shape
    if pad is None:
        pad = T
    elif isinstance(pad, bool) or not isinstance(pad, (int, np.integer)) or pad < 0:
        raise ParameterError(f"pad={pad!r} must be an int >= 0 (samples of mirror extension)")
    pad = int(pad) if edge == "mirror" else 0

    amp = np.empty_like(x)
    phase = np.empty_like(x)
    freq = np.empty_like(x)
    for k in range(K):  # one IMF at a time keeps the complex work array small
        block = x[k]
        if pad:
            block = _mirror_extend(block, pad)
        a, ph = _transform_block(block, method)
        ph = np.unwrap(ph, axis=0)
        # central differences on the extended series: no one-sided estimates at the clip ends
        f = np.gradient(ph, axis=0) * (fps / _TWO_PI)
        sl = slice(pad, pad + T)
        ph = ph[sl]
        ph = ph - _TWO_PI * np.round(ph[0] / _TWO_PI)
        amp[k], phase[k], freq[k] = a[sl], ph, f[sl]
    bad = (freq < 0) | (freq > fps / 2.0)
    freq[bad] = np.nan
    return Instantaneous(amplitude=amp, freq_hz=freq, phase=phase, fps=fps, method=method,
                         channel_names=names)
