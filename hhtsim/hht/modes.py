"""Mode diagnostics: over-decomposed IMF pairs, singular IMFs, the Fibonacci relation.

Dong, Cai & Asai (2017) name two limitations of EMD on dance motion and one finding:

- An over-decomposed motion primitive is split over adjacent IMFs, which should be merged.
  :func:`detect_over_decomposition` flags adjacent pairs by one of two documented criteria and
  :func:`merge_imfs` / :func:`merge_over_decomposed` merge them.
- A singular IMF has an outlier WAFA frequency against the otherwise decreasing sequence
  (:func:`singular_imfs`).
- WAFA frequencies ``f_1 > f_2 > ...`` often satisfy ``f_n = f_{n+1} + f_{n+2}``
  (:func:`fibonacci_relation`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .._arrays import readonly as _ro
from ..errors import ParameterError
from ._repr import brief, short_repr
from .analytic import _as_imfs
from .decomposition import Decomposition
from .wafa import WAFA, wafa

__all__ = [
    "OverDecompositionReport",
    "SingularIMFReport",
    "FibonacciReport",
    "detect_over_decomposition",
    "merge_imfs",
    "merge_over_decomposed",
    "singular_imfs",
    "fibonacci_relation",
]

_CRITERIA = ("wafa_ratio", "correlation")


@dataclass(frozen=True, eq=False)
class OverDecompositionReport:
    """Adjacent IMF pairs ``(k, k + 1)`` that look like one mode split in two.

    Parameters
    ----------
    wafa_hz : np.ndarray [shape=(n_imf,)]
        Pooled WAFA of each IMF, Hz.
    ratios : np.ndarray [shape=(n_imf - 1,)]
        ``wafa_hz[k] / wafa_hz[k + 1]`` (NaN where undefined).
    correlations : np.ndarray [shape=(n_imf - 1,)]
        Pearson correlation of IMF k and k + 1 over time and channels (edges trimmed).
    flagged : np.ndarray [shape=(n_imf - 1,)], bool
        Pairs meeting the criterion.
    pairs : tuple of (int, int)
        The flagged pairs.
    groups : tuple of tuple of int
        Chains of flagged pairs as runs of adjacent IMFs to merge, e.g. ((2, 3, 4),).
    criterion : str
    threshold : float
    """

    wafa_hz: np.ndarray
    ratios: np.ndarray
    correlations: np.ndarray
    flagged: np.ndarray
    pairs: tuple[tuple[int, int], ...]
    groups: tuple[tuple[int, ...], ...]
    criterion: str
    threshold: float

    def __post_init__(self):
        for name in ("wafa_hz", "ratios", "correlations"):
            object.__setattr__(self, name, _ro(getattr(self, name)))
        object.__setattr__(self, "flagged", _ro(self.flagged, dtype=bool))

    def __repr__(self) -> str:
        return short_repr(self, pairs=[[a + 1, b + 1] for a, b in self.pairs],
                          criterion=repr(self.criterion), imfs=self.wafa_hz.size)


@dataclass(frozen=True, eq=False)
class SingularIMFReport:
    """IMFs whose WAFA is an outlier against the expected decreasing (geometric) sequence.

    Parameters
    ----------
    wafa_hz : np.ndarray [shape=(n_imf,)]
        The WAFA frequencies tested, Hz.
    expected_hz : np.ndarray [shape=(n_imf,)]
        Robust geometric fit ``exp(a + b k)`` (NaN with fewer than 3 valid values).
    log_residuals : np.ndarray [shape=(n_imf,)]
        ``log(wafa_hz / expected_hz)``.
    singular : np.ndarray [shape=(n_imf,)], bool
    indices : tuple of int
        Indices of the singular IMFs.
    increasing : np.ndarray [shape=(n_imf - 1,)], bool
        Where ``wafa_hz[k + 1] >= wafa_hz[k]``: the decreasing order is broken.
    factor : float
        An IMF is singular when its WAFA differs from the fit by more than this factor.
    """

    wafa_hz: np.ndarray
    expected_hz: np.ndarray
    log_residuals: np.ndarray
    singular: np.ndarray
    indices: tuple[int, ...]
    increasing: np.ndarray
    factor: float

    def __post_init__(self):
        for name in ("wafa_hz", "expected_hz", "log_residuals"):
            object.__setattr__(self, name, _ro(getattr(self, name)))
        object.__setattr__(self, "singular", _ro(self.singular, dtype=bool))
        object.__setattr__(self, "increasing", _ro(self.increasing, dtype=bool))

    def __repr__(self) -> str:
        return short_repr(self, singular_imfs=[i + 1 for i in self.indices],
                          wafa_hz=brief(self.wafa_hz), factor=f"{self.factor:g}")


@dataclass(frozen=True, eq=False)
class FibonacciReport:
    """How well frequencies ``f_1 > f_2 > ...`` follow ``f_n = f_{n+1} + f_{n+2}``.

    Parameters
    ----------
    freqs_hz : np.ndarray [shape=(n,)]
        The frequencies in the order tested (decreasing when sorted), Hz.
    order : np.ndarray [shape=(n,)], int
        Index into the input of each tested frequency (e.g. the IMF index).
    residuals : np.ndarray [shape=(n - 2,)]
        ``|f_n - (f_{n+1} + f_{n+2})| / f_n`` per triple (NaN where undefined).
    holds : np.ndarray [shape=(n - 2,)], bool
        ``residuals <= tolerance``.
    triples : tuple of (int, int, int)
        Input indices ``(n, n + 1, n + 2)`` of each triple.
    score : float
        Fraction of triples that hold (NaN with fewer than 3 frequencies).
    tolerance : float
    """

    freqs_hz: np.ndarray
    order: np.ndarray
    residuals: np.ndarray
    holds: np.ndarray
    triples: tuple[tuple[int, int, int], ...]
    score: float
    tolerance: float

    def __post_init__(self):
        object.__setattr__(self, "freqs_hz", _ro(self.freqs_hz))
        object.__setattr__(self, "residuals", _ro(self.residuals))
        object.__setattr__(self, "order", _ro(self.order, dtype=int))
        object.__setattr__(self, "holds", _ro(self.holds, dtype=bool))

    def __repr__(self) -> str:
        return short_repr(self, score=f"{self.score:.2f}", holding=f"{int(self.holds.sum())}/"
                          f"{self.holds.size}", tolerance=f"{self.tolerance:g}")


# --------------------------------------------------------------------------------------------


def _wafa_vector(source, fps=None, w: WAFA | None = None, **wafa_kwargs) -> np.ndarray:
    if w is None:
        w = wafa(source, fps, **wafa_kwargs)
    return np.asarray(w.pooled_hz, dtype=np.float64)


def _runs(flagged: np.ndarray) -> tuple[tuple[int, ...], ...]:
    """Chains of flagged adjacent pairs as runs of IMF indices."""
    groups, cur = [], []
    for k, f in enumerate(flagged):
        if f:
            cur = cur or [k]
            cur.append(k + 1)
        elif cur:
            groups.append(tuple(cur))
            cur = []
    if cur:
        groups.append(tuple(cur))
    return tuple(groups)


def detect_over_decomposition(source, fps: float | None = None, *,
                              criterion: str = "wafa_ratio", threshold: float | None = None,
                              trim: float = 0.05, wafa_result: WAFA | None = None,
                              **wafa_kwargs) -> OverDecompositionReport:
    """Flag adjacent IMFs that look like one over-decomposed mode.

    Criteria (both values are always reported; ``criterion`` chooses the flag):

    - ``"wafa_ratio"`` (default): flag ``(k, k + 1)`` when ``f_k / f_{k+1} < threshold``
      (default 1.3). Separated modes step down in frequency: about 2 per IMF for the dyadic
      filter bank EMD/NA-MEMD forms on noise (MEMD.md: 1.77-1.82), the golden ratio 1.62 in a
      Fibonacci sequence. A ratio near 1 means two IMFs oscillate at nearly the same
      frequency, i.e. one mode split in two.
    - ``"correlation"``: flag when the Pearson correlation of IMF k and k + 1 (over time and
      channels, edges trimmed) exceeds ``threshold`` (default 0.3). Well-separated IMFs are
      nearly orthogonal (``|r|`` of a few hundredths); pieces of one split mode move together.

    Parameters
    ----------
    source : Decomposition or np.ndarray [shape=(n_imf, n_frames, n_channels)]
        Time on axis 1.
    fps : float, optional
        Sampling rate, Hz; required for arrays only.
    criterion : {"wafa_ratio", "correlation"}
    threshold : float, optional
        1.3 for "wafa_ratio", 0.3 for "correlation".
    trim : float
        Fraction of the clip ignored at each end (WAFA and correlation).
    wafa_result : WAFA, optional
        Precomputed WAFA of the same IMFs (its ``pooled_hz`` is used).
    **wafa_kwargs
        Passed to :func:`hhtsim.hht.wafa.wafa` (method, weighting, smooth).

    Returns
    -------
    OverDecompositionReport
    """
    imfs, fps, _ = _as_imfs(source, fps)
    if criterion not in _CRITERIA:
        raise ParameterError(f"criterion={criterion!r} is not one of {_CRITERIA}")
    if threshold is None:
        threshold = 1.3 if criterion == "wafa_ratio" else 0.3
    threshold = float(threshold)
    if criterion == "wafa_ratio" and not threshold > 1.0:
        raise ParameterError(f"threshold={threshold} must be > 1 for the WAFA-ratio criterion")
    if criterion == "correlation" and not 0.0 < threshold < 1.0:
        raise ParameterError(f"threshold={threshold} must be in (0, 1) for the correlation "
                             "criterion")
    K, T, C = imfs.shape
    f = _wafa_vector(imfs, fps, wafa_result, trim=trim, **wafa_kwargs)
    if f.shape != (K,):
        raise ParameterError(f"wafa_result has {f.shape[0]} IMFs, the source {K}")
    with np.errstate(invalid="ignore", divide="ignore"):
        ratios = f[:-1] / f[1:]
    n_trim = int(np.floor(float(trim) * T))
    seg = imfs[:, n_trim:T - n_trim, :]
    seg = seg - seg.mean(axis=1, keepdims=True)
    flat = seg.reshape(K, -1)
    norms = np.sqrt(np.einsum("ij,ij->i", flat, flat))
    dots = np.einsum("ij,ij->i", flat[:-1], flat[1:])
    with np.errstate(invalid="ignore", divide="ignore"):
        corr = dots / (norms[:-1] * norms[1:])
    if criterion == "wafa_ratio":
        flagged = np.isfinite(ratios) & (ratios < threshold)
    else:
        flagged = np.isfinite(corr) & (corr > threshold)
    pairs = tuple((int(k), int(k + 1)) for k in np.flatnonzero(flagged))
    return OverDecompositionReport(
        wafa_hz=f, ratios=ratios, correlations=corr, flagged=flagged, pairs=pairs,
        groups=_runs(flagged), criterion=criterion, threshold=threshold,
    )


def merge_imfs(decomposition: Decomposition, groups) -> Decomposition:
    """A new Decomposition with each group of adjacent IMFs summed into one.

    The trend is unchanged and every sample of every IMF goes into exactly one output IMF, so
    ``imfs.sum(0) + trend`` still equals the signal (float rounding only).

    Parameters
    ----------
    decomposition : Decomposition
    groups : sequence of sequence of int
        Runs of consecutive IMF indices, e.g. ``[(2, 3)]`` or ``[[4, 5, 6], [8, 9]]``;
        disjoint, each of length >= 2.

    Returns
    -------
    Decomposition
        ``n_imfs`` reduced by ``sum(len(g) - 1)``; config gains ``merged_imfs`` (the groups, in
        the input's numbering) and stats' ``iterations_per_imf`` is summed per group.
    """
    if not isinstance(decomposition, Decomposition):
        raise ParameterError(
            f"decomposition must be a Decomposition; got {type(decomposition).__name__}"
        )
    K = decomposition.n_imfs
    try:
        gs = [tuple(int(i) for i in g) for g in groups]
    except (TypeError, ValueError):
        raise ParameterError(
            f"groups must be a sequence of index sequences like [(2, 3)]; got {groups!r}"
        ) from None
    owner = np.arange(K)
    seen = set()
    for g in gs:
        if len(g) < 2:
            raise ParameterError(f"group {g} must hold >= 2 IMF indices")
        if any(i < 0 or i >= K for i in g):
            raise ParameterError(f"group {g} has indices outside 0..{K - 1}")
        if list(g) != list(range(g[0], g[0] + len(g))):
            raise ParameterError(f"group {g} must be consecutive increasing IMF indices")
        if seen & set(g):
            raise ParameterError(f"group {g} overlaps another group")
        seen |= set(g)
        owner[list(g)] = g[0]
    heads = np.unique(owner)  # each output IMF, named by its first input IMF
    new = np.stack([decomposition.imfs[owner == h].sum(axis=0) for h in heads])
    stats_ = dict(decomposition.stats)
    ipi = stats_.get("iterations_per_imf")
    if ipi is not None and len(ipi) == K:
        ipi = np.asarray(ipi)
        stats_["iterations_per_imf"] = [int(ipi[owner == h].sum()) for h in heads]
    config = dict(decomposition.config)
    config["merged_imfs"] = list(config.get("merged_imfs", [])) + [list(g) for g in gs]
    return replace(decomposition, imfs=new, config=config, stats=stats_)


def merge_over_decomposed(decomposition: Decomposition, **kwargs) -> Decomposition:
    """Detect over-decomposed IMF pairs and merge their chains (keywords as
    :func:`detect_over_decomposition`); the Decomposition itself when nothing is flagged."""
    report = detect_over_decomposition(decomposition, **kwargs)
    if not report.groups:
        return decomposition
    return merge_imfs(decomposition, report.groups)


def singular_imfs(wafa_hz, *, factor: float = 1.5) -> SingularIMFReport:
    """Flag IMFs whose WAFA is an outlier against the expected decreasing sequence.

    EMD IMFs step down in frequency roughly geometrically (a dyadic filter bank; a Fibonacci
    sequence is geometric too, ratio 1.62), so ``log f_k`` is close to a line in ``k``. The
    line is fitted robustly (Theil-Sen, which tolerates about 29 % outliers) to the valid
    frequencies, and an IMF is singular when ``|log(f_k / fit_k)| > log(factor)``.
    ``increasing`` additionally reports where the order is broken.

    Parameters
    ----------
    wafa_hz : WAFA, Decomposition or np.ndarray [shape=(n_imf,)]
        WAFA frequencies in IMF order (highest first), Hz; a WAFA gives its ``pooled_hz``, a
        Decomposition the pooled WAFA of its IMFs (default :func:`~hhtsim.hht.wafa.wafa`).
    factor : float
        Allowed ratio to the fit, > 1 (default 1.5).

    Returns
    -------
    SingularIMFReport
        Nothing is flagged with fewer than 3 valid (finite, > 0) frequencies.
    """
    if isinstance(wafa_hz, Decomposition):
        wafa_hz = wafa(wafa_hz)
    f = np.asarray(wafa_hz.pooled_hz if isinstance(wafa_hz, WAFA) else wafa_hz,
                   dtype=np.float64)
    if f.ndim != 1:
        raise ParameterError(f"wafa_hz must be 1-D (n_imf,) WAFA frequencies; got shape "
                             f"{f.shape} (pass a Decomposition or wafa(...) result for IMFs)")
    factor = float(factor)
    if not (np.isfinite(factor) and factor > 1):
        raise ParameterError(f"factor={factor} must be > 1 (allowed ratio to the fit)")
    K = f.size
    k = np.arange(K, dtype=np.float64)
    ok = np.isfinite(f) & (f > 0)
    expected = np.full(K, np.nan)
    if ok.sum() >= 3:
        y = np.log(f[ok])
        from scipy import stats  # scipy.stats costs ~0.7 s to import: only when needed

        slope = stats.theilslopes(y, k[ok])[0]
        # intercept as the median of the residual offsets, robust like the slope
        expected = np.exp(np.median(y - slope * k[ok]) + slope * k)
    with np.errstate(invalid="ignore", divide="ignore"):
        resid = np.where(ok, np.log(f / expected), np.nan)
    singular = np.isfinite(resid) & (np.abs(resid) > np.log(factor))
    increasing = np.isfinite(f[:-1]) & np.isfinite(f[1:]) & (f[1:] >= f[:-1])
    return SingularIMFReport(
        wafa_hz=f, expected_hz=expected, log_residuals=resid, singular=singular,
        indices=tuple(int(i) for i in np.flatnonzero(singular)), increasing=increasing,
        factor=factor,
    )


def fibonacci_relation(freqs_hz, *, tolerance: float = 0.15,
                       sort: bool = True) -> FibonacciReport:
    """The Fibonacci relation of the paper: ``f_n = f_{n+1} + f_{n+2}`` for ``f_1 > f_2 > ...``.

    For each consecutive triple the relative residual ``|f_n - (f_{n+1} + f_{n+2})| / f_n``
    is computed; the triple holds when it is ``<= tolerance``; the score is the fraction of
    triples that hold. Triples with a missing (NaN) or non-positive ``f_n`` have residual NaN,
    do not hold, and count in the score's denominator.

    Parameters
    ----------
    freqs_hz : WAFA or np.ndarray [shape=(n,)]
        Frequencies, Hz (a WAFA gives its ``pooled_hz``).
    tolerance : float
        Relative tolerance, default 0.15 (15 %).
    sort : bool
        True (default): sort into decreasing order first, so the paper's bottom-to-top
        listing (0.1, 0.1, 0.2, ...) works as given; NaNs go last. False: use the given order
        as ``f_1, f_2, ...`` (IMF order, highest first), so a singular IMF breaks its triples.

    Returns
    -------
    FibonacciReport

    Examples
    --------
    >>> r = fibonacci_relation([0.1, 0.1, 0.2, 0.3, 0.5, 0.8, 1.3])
    >>> r.score
    1.0
    """
    f = np.asarray(freqs_hz.pooled_hz if isinstance(freqs_hz, WAFA) else freqs_hz,
                   dtype=np.float64)
    if f.ndim != 1:
        raise ParameterError(f"freqs_hz must be 1-D; got shape {f.shape}")
    tolerance = float(tolerance)
    if not (np.isfinite(tolerance) and tolerance >= 0):
        raise ParameterError(f"tolerance={tolerance} must be >= 0 (relative, e.g. 0.15)")
    if sort:
        key = np.where(np.isnan(f), -np.inf, f)
        order = np.argsort(-key, kind="stable")
    else:
        order = np.arange(f.size)
    g = f[order]
    n = max(g.size - 2, 0)
    with np.errstate(invalid="ignore", divide="ignore"):
        resid = np.abs(g[:n] - (g[1:n + 1] + g[2:n + 2])) / g[:n]
    resid = np.where(g[:n] > 0, resid, np.nan)
    holds = np.isfinite(resid) & (resid <= tolerance)
    score = float(holds.mean()) if n else float("nan")
    triples = tuple((int(order[i]), int(order[i + 1]), int(order[i + 2])) for i in range(n))
    return FibonacciReport(freqs_hz=g, order=order, residuals=resid, holds=holds,
                           triples=triples, score=score, tolerance=tolerance)
