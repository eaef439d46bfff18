"""The sifting driver MEMD and NA-MEMD share: modes sifted into IMFs until the residue is done.

:func:`_decompose` sifts a (T, C) array along a direction set (stopping rule
:func:`_rilling_stop` or a fixed count; the "mode too small" stop :data:`SMALL_MODE`), and the
helpers both entry points use: a config from arguments (:func:`_resolve_config`), the number of
directions (:func:`_n_dirs`) and the input's provenance (:func:`_provenance`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import warnings

import numpy as np

from .. import _progress
from ..errors import ConvergenceError, ConvergenceWarning, ParameterError
from .directions import default_n_dirs
from .envelopes import Envelope, _count_extrema, _envelope
from .memd_config import MEMDConfig


#: A mode whose largest absolute value is below this fraction of the (mean-removed) input's is not sifted.
SMALL_MODE = 1e-10


def _rilling_stop(env: Envelope, thresholds) -> bool:
    t1, t2, alpha = thresholds
    norm_m = np.sqrt(np.sum(env.mean * env.mean, axis=1))
    A = env.amplitude
    tiny = 1e-12 * float(A.max()) if A.size else 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        sigma = np.where(A > tiny, norm_m / np.where(A > tiny, A, 1.0),
                         np.where(norm_m > tiny, np.inf, 0.0))
    return bool(np.mean(sigma > t1) <= alpha and np.all(sigma <= t2))


def _decompose(x: np.ndarray, V: np.ndarray, cfg: MEMDConfig, *, progress: bool = False,
               label: str = "MEMD") -> tuple[np.ndarray, np.ndarray, dict]:
    """Core MEMD on a (T, C) float64 array; returns imfs (K, T, C), trend (T, C), stats."""
    T, C = x.shape
    mu = x.mean(axis=0)
    r = x - mu
    scale = float(np.max(np.abs(r))) if r.size else 0.0
    Vt = np.ascontiguousarray(V.T)
    need_amp = cfg.stop == "rilling"
    S = cfg.resolved_n_sifts
    workspace: dict = {}  # spline-slope storage shared by all iterations
    imfs: list[np.ndarray] = []
    per_imf: list[int] = []
    hit: list[int] = []
    end_reason = "max_imfs"
    while cfg.max_imfs is None or len(imfs) < cfg.max_imfs:
        if scale == 0.0 or float(np.max(np.abs(r))) < SMALL_MODE * scale:
            end_reason = "small residue"
            break
        if np.all(_count_extrema(r, Vt) < 3):
            end_reason = "residue has < 3 extrema in every direction"
            break
        m = r.copy()
        it = 0
        counter = 0
        # one finished line per IMF (a bar on a terminal, a line in logs)
        bar = _progress.progress(f"{label} IMF {len(imfs) + 1}", unit="sift", show=progress)
        converged = True
        try:
            while True:
                if cfg.stop == "fixed" and it == S:
                    break
                if it == cfg.max_iterations:
                    converged = False
                    break
                env = _envelope(m, Vt, need_amp, workspace=workspace)
                it += 1
                bar.update(1)
                if env.n_used == 0:
                    break
                if cfg.stop == "rilling":
                    if _rilling_stop(env, cfg.thresholds):
                        break
                elif cfg.stop == "s-number":
                    # memd.m: restart the count only when every direction fails
                    if np.any(np.abs(env.n_extrema - env.n_zero) <= 1):
                        counter += 1
                        if counter >= S:
                            break
                    else:
                        counter = 0
                if cfg.stop == "sd":
                    den = float(np.sum(m * m))
                    sd = float(np.sum(env.mean * env.mean)) / den if den > 0 else 0.0
                    m = m - env.mean
                    if sd < cfg.sd_threshold:
                        break
                else:
                    m = m - env.mean
        finally:
            bar.close()
        if not converged:
            k = len(imfs)
            hit.append(k)
            msg = (f"{label}: IMF {k} did not meet stop={cfg.stop!r} within "
                   f"max_iterations={cfg.max_iterations}; raise max_iterations or use "
                   f"stop='fixed'")
            if cfg.on_max_iterations == "raise":
                raise ConvergenceError(msg)
            if cfg.on_max_iterations == "warn":
                warnings.warn(msg, ConvergenceWarning, stacklevel=3)
        imfs.append(m)
        per_imf.append(it)
        r = r - m
    trend = r + mu
    out = np.stack(imfs) if imfs else np.zeros((0, T, C))
    stats = {
        "n_iterations": int(sum(per_imf)),
        "iterations_per_imf": [int(i) for i in per_imf],
        "n_dirs": int(V.shape[0]),
        "max_iterations_hit": hit,
        "converged": not hit,
        "end_reason": end_reason,
    }
    return out, trend, stats


def _resolve_config(cls, config, kwargs: dict):
    defaults = {f.name: f.default for f in dataclasses.fields(cls)}
    if config is None:
        return cls(**kwargs)
    changed = [k for k, v in kwargs.items() if not _same(v, defaults[k])]
    if changed:
        raise ParameterError(
            f"pass either config or keyword parameters, not both (got config and {changed})"
        )
    return cls.from_dict(config)


def _same(a, b) -> bool:
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return tuple(a) == tuple(b)
    return a is b or a == b


def _provenance(x: np.ndarray) -> dict:
    import numba
    import scipy

    from .._version import __version__

    return {
        "hhtsim": __version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "numba": numba.__version__,
        "input_sha256": hashlib.sha256(np.ascontiguousarray(x).tobytes()).hexdigest(),
        "input_shape": list(x.shape),
    }


def _n_dirs(cfg: MEMDConfig, n_total: int, n_signal: int) -> int:
    """The direction count: the configured one (checked) or the default for n_total channels."""
    default = default_n_dirs(n_total)
    if cfg.n_dirs is None:
        return default
    if n_total > 1 and cfg.n_dirs < n_total:
        what = (f"{n_total} channels" if n_total == n_signal else
                f"{n_total} channels ({n_signal} signal + {n_total - n_signal} noise)")
        raise ParameterError(
            f"n_dirs={cfg.n_dirs} is fewer than the {what}: the projections would not span "
            f"every channel; use n_dirs >= {n_total} (default None = max(64, 2 x {n_total}) "
            f"= {default})")
    return cfg.n_dirs
