"""Noise-assisted MEMD (ur Rehman et al. 2013): :func:`na_memd`.

White-noise channels (:func:`noise_std`) are sifted with the signal, so every IMF is a dyadic
band; the settings are :class:`hhtsim.hht.memd_config.NAMEMDConfig`.
"""

from __future__ import annotations

from typing import Any, Mapping

import numpy as np

from .._limits import check_memd_memory
from .decomposition import Decomposition, as_signal_array
from .directions import hammersley_directions
from .memd_config import NAMEMDConfig
from .memd_sifting import _decompose, _n_dirs, _provenance, _resolve_config
from .standardise import _resolve_standardize, _unstandardize, channel_scale


def noise_std(x: np.ndarray, noise_ratio: float) -> float:
    """Std of the NA-MEMD noise channels: ``noise_ratio * sqrt(mean_c var(x[:, c]))``.

    The RMS of the per-channel standard deviations: constant channels lower it but cannot make
    it zero unless every channel is constant.
    """
    x = np.asarray(x, dtype=np.float64)
    return float(noise_ratio) * float(np.sqrt(np.mean(np.var(x, axis=0))))


def na_memd(
    signals,
    *,
    noise_channels: int = 2,
    noise_ratio: float = 0.1,
    seed: int | None = None,
    n_dirs: int | None = None,
    stop: str = "rilling",
    thresholds: tuple[float, float, float] = (0.075, 0.75, 0.075),
    n_sifts: int | None = None,
    sd_threshold: float = 0.2,
    max_imfs: int | None = None,
    max_iterations: int = 1000,
    on_max_iterations: str = "warn",
    standardize: bool | None = None,
    config: NAMEMDConfig | Mapping[str, Any] | None = None,
    fps: float | None = None,
    channel_names=None,
    progress: bool = False,
) -> Decomposition:
    """Noise-assisted MEMD (ur Rehman, Park, Huang & Mandic 2013).

    Appends ``noise_channels`` independent Gaussian white-noise channels of std
    ``noise_ratio * sqrt(mean_c var(x[:, c]))`` (see :func:`noise_std`) to the C signal
    channels, runs :func:`memd` on all C + q channels (``n_dirs`` default ``max(64, 2(C+q))``)
    and returns the IMFs and trend of the signal channels only. The noise channels make MEMD act
    as a dyadic filter bank, which aligns the modes and reduces mode mixing.

    Parameters
    ----------
    signals : np.ndarray [shape=(T, C) or (T,)] or Signals
    noise_channels, noise_ratio, seed
        See :class:`NAMEMDConfig`. The same seed and input give identical output, bit for bit
        (independent of the number of threads).
    n_dirs, stop, thresholds, n_sifts, sd_threshold, max_imfs, max_iterations, on_max_iterations, standardize
        As in :func:`memd`; ``n_dirs`` must be at least C + q (signal and noise channels).
        With ``standardize`` the noise is added to the standardised channels.
    config : NAMEMDConfig or Mapping, optional
    fps, channel_names, progress
        As in :func:`memd`.

    Returns
    -------
    Decomposition
        ``imfs`` [shape=(K, T, C)], ``trend`` [shape=(T, C)] of the signal channels,
        ``method="na-memd"``; ``config["seed"]`` is the seed actually used;
        ``stats`` as in :func:`memd` plus ``noise_std``.
    """
    cfg = _resolve_config(NAMEMDConfig, config, dict(
        noise_channels=noise_channels, noise_ratio=noise_ratio, seed=seed, n_dirs=n_dirs,
        stop=stop, thresholds=thresholds, n_sifts=n_sifts, sd_threshold=sd_threshold,
        max_imfs=max_imfs, max_iterations=max_iterations, on_max_iterations=on_max_iterations,
        standardize=standardize))
    x, fps_, names = as_signal_array(signals, fps=fps, channel_names=channel_names)
    cfg = _resolve_standardize(cfg, names)
    T, C = x.shape
    q = cfg.noise_channels
    K = _n_dirs(cfg, C + q, C)
    check_memd_memory(T, C + q, K, f"n_dirs={K}")  # before the directions are allocated
    if cfg.seed is None:
        cfg = cfg.replace(seed=int(np.random.SeedSequence().entropy % (2**63)))
    scale = channel_scale(x) if cfg.standardize else None
    z = x if scale is None else x / scale
    sd = noise_std(z, cfg.noise_ratio)
    rng = np.random.default_rng(cfg.seed)
    noise = rng.standard_normal((T, q)) * sd
    xa = np.concatenate([z, noise], axis=1)
    V = hammersley_directions(K, C + q)
    imfs, trend, stats = _decompose(xa, V, cfg, progress=progress, label="NA-MEMD")
    imfs, trend = imfs[:, :, :C], trend[:, :C]
    if scale is not None:
        imfs, trend = _unstandardize(imfs, x, scale)
        stats["channel_scale"] = scale.tolist()
    stats["noise_std"] = sd
    return Decomposition(imfs=imfs, trend=trend, fps=fps_, channel_names=names,
                         method="na-memd", config=cfg.to_dict(), stats=stats,
                         provenance=_provenance(x))
