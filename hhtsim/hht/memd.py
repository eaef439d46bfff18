"""Multivariate EMD (Rehman & Mandic 2010) and noise-assisted MEMD (ur Rehman et al. 2013).

Algorithm (see ``MEMD.md`` in the project notes):

1. K direction vectors on the (C-1)-sphere from a Hammersley sequence
   (:func:`hhtsim.hht.directions.hammersley_directions`).
2. One sifting iteration on the current mode m (T, C): project m on every direction; at the
   maxima and minima of each projection fit not-a-knot cubic splines through the
   *multivariate* samples m[t_ext] (Rilling's boundary mirroring, 2 extrema per end); the mean
   envelope M(t) is the average over directions of (e_max + e_min)/2 and the amplitude A(t) the
   average of ||e_max - e_min||/2. Directions whose projection has fewer than 3 extrema are
   left out of both averages.
3. Sift (m <- m - M) until the stopping rule holds; the mode is an IMF; continue on the residue
   until every projection of the residue has fewer than 3 extrema (or ``max_imfs``).

Differences from the public reference code, on purpose (each makes the result depend only on
the shape of the signal, not on its units or offset):

- the channel means are removed before sifting and returned in the trend, so adding a constant
  changes only the trend;
- every threshold is relative (the reference zeroes projections with ``all(x < 1e-5)``, an
  absolute test without ``abs``, which drops IMFs of small-unit data and all-negative
  projections); the "mode too small" stop is ``max|m| < 1e-10 max|x - mean(x)|``;
- extrema are found from the signs of the differences (not from products of differences, which
  underflow for tiny values), and errors in the stopping test are not swallowed;
- the direction set uses proper primes and a first coordinate inside (0, 1).

This layer works on (T, C) arrays, time first, and knows nothing of skeletons.

This module holds :func:`memd`; the settings are in :mod:`hhtsim.hht.memd_config`, the mean
envelopes (step 2) in :mod:`hhtsim.hht.envelopes`, the sifting (step 3) in
:mod:`hhtsim.hht.memd_sifting`, channel standardisation in :mod:`hhtsim.hht.standardise` and
:func:`na_memd` in :mod:`hhtsim.hht.noise_assisted`; their names are importable from here too.
"""

from __future__ import annotations

from typing import Any, Mapping

from .._limits import check_memd_memory
from ..errors import ConvergenceWarning
from .decomposition import Decomposition, as_signal_array
from .directions import hammersley_directions
from .envelopes import mean_envelope
from .memd_config import STOP_RULES, MEMDConfig, NAMEMDConfig
from .memd_sifting import _decompose, _n_dirs, _provenance, _resolve_config
from .noise_assisted import na_memd
from .standardise import _resolve_standardize, _unstandardize, channel_scale

# names that moved and are importable from here, as before the split
from .envelopes import BATCH_BYTES, TIME_BLOCK_BYTES, Envelope  # noqa: F401
from .memd_sifting import SMALL_MODE  # noqa: F401
from .noise_assisted import noise_std  # noqa: F401
from .standardise import UNIT_SUFFIXES, channel_units  # noqa: F401

__all__ = [
    "MEMDConfig",
    "NAMEMDConfig",
    "ConvergenceWarning",
    "memd",
    "na_memd",
    "mean_envelope",
    "STOP_RULES",
]


def memd(
    signals,
    *,
    n_dirs: int | None = None,
    stop: str = "rilling",
    thresholds: tuple[float, float, float] = (0.075, 0.75, 0.075),
    n_sifts: int | None = None,
    sd_threshold: float = 0.2,
    max_imfs: int | None = None,
    max_iterations: int = 1000,
    on_max_iterations: str = "warn",
    standardize: bool | None = None,
    config: MEMDConfig | Mapping[str, Any] | None = None,
    fps: float | None = None,
    channel_names=None,
    progress: bool = False,
) -> Decomposition:
    """Multivariate empirical mode decomposition (Rehman & Mandic 2010).

    Parameters
    ----------
    signals : np.ndarray [shape=(T, C) or (T,)] or Signals
        Time first. Anything with ``values`` (T, C), ``fps`` and ``channel_names`` is read
        through :func:`~hhtsim.hht.decomposition.as_signal_array`.
    n_dirs, stop, thresholds, n_sifts, sd_threshold, max_imfs, max_iterations, on_max_iterations, standardize
        See :class:`MEMDConfig` (same names and defaults). ``n_dirs`` must be at least the
        number of channels.
    config : MEMDConfig or Mapping, optional
        All of the above in one object (e.g. ``Decomposition.config`` of an earlier run);
        unknown keys are an error. Do not combine with the keyword parameters.
    fps : float, optional
        Sampling rate in Hz (taken from a Signals object; default 1.0 for arrays).
    channel_names : sequence of str, optional
    progress : bool
        Report progress per IMF (sifting iterations; a bar on a terminal, one line per IMF
        otherwise, see :mod:`hhtsim._progress`). Default False.

    Returns
    -------
    Decomposition
        ``imfs`` [shape=(K, T, C)] (IMF 0 = highest frequency), ``trend`` [shape=(T, C)] (the
        last residue plus the channel means), ``method="memd"``, ``config`` (the
        :class:`MEMDConfig` as a dict) and ``stats``: ``n_iterations`` (mean envelopes
        computed), ``iterations_per_imf``, ``n_dirs`` (directions used), ``max_iterations_hit``,
        ``converged``, ``end_reason``. ``imfs.sum(0) + trend`` equals the input to float64
        rounding.

    Raises
    ------
    ParameterError
        A parameter is out of range (the message names it and the valid range).
    ConvergenceError
        Only with ``on_max_iterations="raise"``.

    Notes
    -----
    Cost per sifting iteration is O(K T C) (K directions, T samples, C channels); memory
    O(T C + K T) plus at most ``BATCH_BYTES`` of spline slopes. The result does not depend on
    the number of threads.

    Examples
    --------
    >>> import numpy as np, hhtsim
    >>> t = np.arange(1200) / 120.0
    >>> x = np.stack([np.sin(2*np.pi*8*t) + np.sin(2*np.pi*0.5*t),
    ...               np.cos(2*np.pi*8*t) - np.sin(2*np.pi*0.5*t)], axis=1)
    >>> dec = hhtsim.memd(x, fps=120.0)
    >>> bool(np.allclose(dec.imfs.sum(0) + dec.trend, x))
    True
    """
    cfg = _resolve_config(MEMDConfig, config, dict(
        n_dirs=n_dirs, stop=stop, thresholds=thresholds, n_sifts=n_sifts,
        sd_threshold=sd_threshold, max_imfs=max_imfs, max_iterations=max_iterations,
        on_max_iterations=on_max_iterations, standardize=standardize))
    x, fps_, names = as_signal_array(signals, fps=fps, channel_names=channel_names)
    cfg = _resolve_standardize(cfg, names)
    C = x.shape[1]
    K = _n_dirs(cfg, C, C)
    if C == 1:
        K = 1  # +1 and -1 are the only directions and give the same envelopes
    check_memd_memory(x.shape[0], C, K, f"n_dirs={K}")  # before the directions are allocated
    V = hammersley_directions(K, C)
    scale = channel_scale(x) if cfg.standardize else None
    z = x if scale is None else x / scale
    imfs, trend, stats = _decompose(z, V, cfg, progress=progress, label="MEMD")
    if scale is not None:
        imfs, trend = _unstandardize(imfs, x, scale)
        stats["channel_scale"] = scale.tolist()
    return Decomposition(imfs=imfs, trend=trend, fps=fps_, channel_names=names, method="memd",
                         config=cfg.to_dict(), stats=stats, provenance=_provenance(x))
