"""The Decomposition: IMFs and trend of a multichannel signal."""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Mapping

import numpy as np

from .._arrays import readonly as _readonly
from ..errors import HHTSimError, ParameterError

__all__ = ["Decomposition", "as_signal_array"]


def as_signal_array(signals, fps: float | None = None, channel_names=None):
    """Normalise the inputs every decomposition accepts.

    Parameters
    ----------
    signals : np.ndarray [shape=(T,) or (T, C)] or Signals
        Time first. A ``hhtsim.motion.represent.Signals`` (anything with ``values``, ``fps``
        and ``channel_names``) supplies its own fps and channel names.
    fps : float, optional
        Sampling rate in Hz; required for plain arrays (default 1.0 there, with a note in
        ``Decomposition.fps``), ignored for Signals unless given explicitly.
    channel_names : sequence of str, optional

    Returns
    -------
    x : np.ndarray [shape=(T, C)], float64, a fresh C-ordered copy

    Raises
    ------
    ParameterError
        Complex or non-numeric values, fewer than 4 samples, non-finite values, fps <= 0.
        More channels than samples warns for a plain array (it is probably transposed; a
        Signals object carries its time axis, so a short clip of a large rig does not warn).
    fps : float
    channel_names : tuple of str [length C]
    """
    timed = hasattr(signals, "values") and hasattr(signals, "channel_names")
    if timed:
        x = _real_array(signals.values)
        fps = float(signals.fps) if fps is None else float(fps)
        channel_names = tuple(signals.channel_names) if channel_names is None else channel_names
    else:
        x = _real_array(signals)
        fps = 1.0 if fps is None else float(fps)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2:
        raise ParameterError(f"signals must be (T, C) with time first; got shape {x.shape}")
    if x.shape[0] < 4:
        raise ParameterError(f"signals need at least 4 samples in time; got {x.shape[0]}")
    if x.shape[1] < 1:
        raise ParameterError("signals need at least one channel")
    if x.shape[1] > x.shape[0] and not timed:
        warnings.warn(
            f"signals have more channels ({x.shape[1]}) than samples ({x.shape[0]}): time must "
            f"be the first axis; if this is (C, T), pass its transpose (.T)",
            UserWarning, stacklevel=3)
    if not np.all(np.isfinite(x)):
        t, c = np.argwhere(~np.isfinite(x))[0]
        raise ParameterError(f"signals must be finite; sample {t} of channel {c} is {x[t, c]}")
    if not (np.isfinite(fps) and fps > 0):
        raise ParameterError(f"fps={fps} must be > 0")
    if channel_names is None:
        channel_names = tuple(f"ch{c}" for c in range(x.shape[1]))
    channel_names = tuple(str(n) for n in channel_names)
    if len(channel_names) != x.shape[1]:
        raise ParameterError(
            f"{len(channel_names)} channel_names for {x.shape[1]} channels"
        )
    # C order whatever the caller's layout: the sums in the kernels run in memory order, so a
    # Fortran-ordered input would change the last bits of the result
    return np.array(x, dtype=np.float64, order="C", copy=True), fps, channel_names


def _real_array(values) -> np.ndarray:
    """``values`` as a float64 array; complex input is an error (a cast would drop the
    imaginary part with only a ComplexWarning)."""
    a = np.asarray(values)
    if a.dtype.kind == "c":
        raise ParameterError(
            "signals are complex; decompose the real and imaginary parts as separate channels "
            "(np.column_stack([x.real, x.imag])) or pass np.abs(x)")
    if a.dtype.kind not in "biuf":
        try:
            return np.asarray(a, dtype=np.float64)
        except (TypeError, ValueError):
            raise ParameterError(f"signals must be numbers; got dtype {a.dtype}") from None
    return a.astype(np.float64, copy=False)


@dataclass(frozen=True, eq=False)
class Decomposition:
    """Intrinsic mode functions and trend of a (T, C) signal.

    ``imfs.sum(axis=0) + trend`` equals the decomposed signal (float64 rounding only).
    The trend is never stacked into ``imfs``, so ``n_imfs`` does not depend on whether a
    method returns a residue.

    Parameters
    ----------
    imfs : np.ndarray [shape=(K, T, C)]
        IMF k, time, channel; IMF 0 has the highest frequency.
    trend : np.ndarray [shape=(T, C)]
        The final residue (posture, slow drift).
    fps : float
        Sampling rate, Hz.
    channel_names : tuple of str [length C]
    method : str
        "memd", "na-memd", "emd", "eemd" or "ceemdan".
    config : Mapping
        Every parameter the method ran with (JSON-serialisable), so the run can be repeated.
    stats : Mapping
        At least ``n_iterations`` (total sifting iterations = mean envelopes computed) and
        ``iterations_per_imf`` (list of K ints).
    provenance : Mapping
        Where the result came from (library versions, input hash and shape); JSON-serialisable.
        :meth:`save` adds the hhtsim version and the time of writing.
    """

    imfs: np.ndarray
    trend: np.ndarray
    fps: float
    channel_names: tuple[str, ...]
    method: str
    config: Mapping = field(default_factory=dict)
    stats: Mapping = field(default_factory=dict)
    provenance: Mapping = field(default_factory=dict)

    def __post_init__(self):
        imfs = _readonly(self.imfs)
        trend = _readonly(self.trend)
        if imfs.ndim != 3 or trend.ndim != 2 or imfs.shape[1:] != trend.shape:
            raise ParameterError(
                f"imfs {imfs.shape} must be (K, T, C) and trend {trend.shape} (T, C)"
            )
        names = tuple(str(n) for n in self.channel_names)
        if len(names) != trend.shape[1]:
            raise ParameterError(f"{len(names)} channel_names for {trend.shape[1]} channels")
        object.__setattr__(self, "imfs", imfs)
        object.__setattr__(self, "trend", trend)
        object.__setattr__(self, "fps", float(self.fps))
        object.__setattr__(self, "channel_names", names)
        object.__setattr__(self, "config", MappingProxyType(dict(self.config)))
        object.__setattr__(self, "stats", MappingProxyType(dict(self.stats)))
        object.__setattr__(self, "provenance", MappingProxyType(dict(self.provenance)))

    @property
    def n_imfs(self) -> int:
        return self.imfs.shape[0]

    @property
    def n_samples(self) -> int:
        return self.trend.shape[0]

    @property
    def n_channels(self) -> int:
        return self.trend.shape[1]

    def reconstruct(self, gains=None, trend_gain: float = 1.0) -> np.ndarray:
        """Sum of gain-weighted IMFs plus the (weighted) trend.

        Parameters
        ----------
        gains : None, float, or array-like [shape=(K,) or (K, C)]
            Per-IMF (or per-IMF-and-channel) factors; None means all ones.
        trend_gain : float or array-like [shape=(C,)]

        Returns
        -------
        np.ndarray [shape=(T, C)]
        """
        K, T, C = self.imfs.shape
        g = np.ones((K, C)) if gains is None else np.asarray(gains, dtype=np.float64)
        if g.ndim == 0:
            g = np.full((K, C), float(g))
        elif g.ndim == 1:
            if g.shape[0] != K:
                raise ParameterError(f"gains has {g.shape[0]} entries for {K} IMFs")
            g = np.repeat(g[:, None], C, axis=1)
        if g.shape != (K, C):
            raise ParameterError(f"gains must be (K,)=({K},) or (K, C)=({K}, {C}); got {g.shape}")
        out = np.einsum("ktc,kc->tc", self.imfs, g)
        return out + self.trend * np.asarray(trend_gain, dtype=np.float64)

    def save(self, path: str | os.PathLike) -> Path:
        """Write to ``.npz`` atomically, with config, stats and provenance as JSON."""
        from ..io.atomic import atomic_path
        from ..io.jsonio import dumps

        p = Path(path)
        if p.suffix != ".npz":
            raise ParameterError(f"{p}: a Decomposition is saved as .npz; use a .npz file name")
        header = {
            "format": "hhtsim.Decomposition",
            "version": 1,
            "fps": self.fps,
            "channel_names": list(self.channel_names),
            "method": self.method,
            "config": dict(self.config),
            "stats": dict(self.stats),
            "provenance": {**dict(self.provenance), **_save_provenance()},
        }
        with atomic_path(p, suffix=".npz") as tmp:
            np.savez_compressed(
                tmp, imfs=self.imfs, trend=self.trend,
                header=np.array(dumps(header, indent=None)),
            )
        return p

    @classmethod
    def load(cls, path: str | os.PathLike) -> "Decomposition":
        """Read a file written by :meth:`save`."""
        p = Path(path)
        try:
            with np.load(p, allow_pickle=False) as z:
                header = json.loads(str(z["header"]))
                imfs, trend = z["imfs"], z["trend"]
        except FileNotFoundError:
            raise HHTSimError(f"{p}: no such file") from None
        except (OSError, KeyError, ValueError) as exc:
            raise HHTSimError(f"{p}: not a saved hhtsim Decomposition ({exc})") from None
        if header.get("format") != "hhtsim.Decomposition":
            raise HHTSimError(f"{p}: not a saved hhtsim Decomposition")
        return cls(
            imfs=imfs, trend=trend, fps=header["fps"], channel_names=header["channel_names"],
            method=header["method"], config=header["config"], stats=header["stats"],
            provenance=header.get("provenance", {}),
        )

    def __repr__(self) -> str:
        return (
            f"Decomposition(method={self.method!r}, imfs={self.n_imfs}, "
            f"samples={self.n_samples}, channels={self.n_channels}, fps={self.fps:g})"
        )


def _save_provenance() -> dict:
    import datetime

    from .._version import __version__

    return {
        "saved_by": f"hhtsim {__version__}",
        "saved_at": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
