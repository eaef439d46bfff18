"""Step 4 of a blend: the decompositions of every dance, through the cache.

:func:`decompose_prepared` decomposes the sifted channels of a :class:`PreparedBlend` (jointly
or dance by dance) through the content-addressed cache (:func:`decomposition_cache_key`) and
gives back every decomposed channel, the still ones all trend (:func:`_with_still_channels`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, replace

import numpy as np

from .._progress import note
from .._version import __version__, source_digest
from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from .checks import _err
from .prepare import PreparedBlend

__all__ = ["decompose_prepared", "decomposition_cache_key"]


@dataclass(frozen=True)
class _Channels:
    """The decomposed part of a dance's signals (what decompose_together reads)."""

    values: np.ndarray
    fps: float
    channel_names: tuple[str, ...]


def _sifted_of(prep: PreparedBlend) -> np.ndarray:
    return np.ones(int(prep.mask.sum()), dtype=bool) if prep.sifted is None else np.asarray(prep.sifted)


def _inputs(prep: PreparedBlend) -> dict[str, _Channels]:
    """The sifted channels of every dance (what the decomposition reads)."""
    keep = _sifted_of(prep)
    names = tuple(n for n, k in zip(prep.channel_names, keep) if k)
    return {n: _Channels(np.ascontiguousarray(s.values[:, prep.mask][:, keep]), prep.fps, names)
            for n, s in prep.signals.items()}


def _with_still_channels(prep: PreparedBlend, name: str, dec: Decomposition) -> Decomposition:
    """``dec`` (sifted channels) over every decomposed channel: the still ones are all trend."""
    keep = _sifted_of(prep)
    if keep.all():
        return dec
    values = prep.signals[name].values[:, prep.mask]
    imfs = np.zeros((dec.n_imfs, values.shape[0], values.shape[1]))
    imfs[:, :, keep] = dec.imfs
    trend = np.array(values, copy=True)
    trend[:, keep] = dec.trend
    config = {**dict(dec.config), "trend_only_channels": [n for n, k in zip(prep.channel_names, keep) if not k]}
    return replace(dec, imfs=imfs, trend=trend, channel_names=prep.channel_names, config=config)


def decomposition_cache_key(method: str, options: Mapping, inputs: Mapping[str, _Channels]) -> dict:
    """The content key of one decomposition call: input sha256s + the full resolved config."""
    from ..hht.cache import array_sha256

    return {
        "what": "hhtsim decompose_together",
        "hhtsim": __version__,
        "code": source_digest("hht"),
        "method": method,
        "options": dict(options),
        "inputs": [{"label": n, "sha256": array_sha256(c.values), "fps": c.fps,
                    "channels": list(c.channel_names)} for n, c in inputs.items()],
    }


def _decompose(inputs: Mapping[str, _Channels], method: str, options: Mapping,
               progress_on: bool) -> tuple[Decomposition, ...]:
    from ..hht.joint import decompose_together

    return decompose_together(list(inputs.values()), method=method, labels=list(inputs),
                              progress=progress_on, **options)


def decompose_prepared(prep: PreparedBlend, *, cache_dir=None, progress_on: bool = True
                       ) -> tuple[dict[str, Decomposition], dict]:
    """Step 4: the decompositions of every dance (joint or separate), through the cache.

    Returns
    -------
    decompositions : dict name -> Decomposition
    info : dict
        ``cache`` (null without a cache dir, else folder, hits, misses, keys) and ``calls``.
    """
    from ..hht.cache import DecompositionCache, cache_key_digest

    d = prep.scenario.decomposition
    opts = d.method_options()
    inputs = _inputs(prep)
    groups = [list(inputs)] if d.mode == "joint" else [[n] for n in inputs]
    cache = DecompositionCache(cache_dir) if cache_dir is not None else None
    out: dict[str, Decomposition] = {}
    keys = []
    for group in groups:
        part = {n: inputs[n] for n in group}
        key = decomposition_cache_key(d.method, opts, part)
        keys.append(cache_key_digest(key))
        if progress_on:  # "cached" reads the entry: not for a silent caller (the batch), which reads it below
            hit = cache is not None and key in cache
            label = f"blend: decompose {', '.join(group)} ({d.method}, {sum(c.values.shape[1] for c in part.values())} channels)"
            note(label + (": cached" if hit else ""))

        def compute(part=part):
            return _decompose(part, d.method, opts, progress_on)

        try:
            decs = cache.get_or_compute(key, compute) if cache is not None else compute()
        except ParameterError as exc:
            raise _err(prep.scenario, "decomposition", str(exc)) from None
        out.update({n: _with_still_channels(prep, n, dec) for n, dec in zip(group, decs)})
    info = {"calls": len(groups), "keys": keys,
            "cache": None if cache is None else {"dir": str(cache.root), **cache.stats.as_dict(),
                                                 "incidents": list(cache.incidents)}}
    return out, info
