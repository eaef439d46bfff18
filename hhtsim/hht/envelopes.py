"""Multivariate mean envelopes: one sifting iteration of MEMD over a set of directions.

:func:`mean_envelope` (and the batched, compiled :func:`_envelope` the sifting calls)
projects a (T, C) mode on every direction, fits cubic splines through the multivariate samples
at each projection's extrema and averages the envelopes: :class:`Envelope` holds the mean
envelope M(t), the amplitude A(t) and the extrema counts. The spline-slope storage of a batch of
directions is bounded by :data:`BATCH_BYTES`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from . import _sift_kernels as _k
from . import _threads


#: Upper bound of the spline-slope storage of one batch of directions (bytes). Fewer, larger
#: batches parallelise better; the storage is kept between the iterations of one
#: decomposition (a fresh 100 MB array per iteration costs ~1600 page faults each time).
BATCH_BYTES = 64 * 2**20
# Samples per parallel block of the envelope sum: the block's rows of M (block x C doubles)
# should stay in L1 while every direction adds to them (about 32 KiB; measured best here).
TIME_BLOCK_BYTES = 32 * 1024


def _time_block(C: int) -> int:
    return int(max(16, min(512, TIME_BLOCK_BYTES // (8 * max(C, 1)))))


@dataclass(frozen=True)
class Envelope:
    """Result of one envelope computation (internal; also returned by :func:`mean_envelope`).

    mean : (T, C) mean envelope M; amplitude : (T,) A (zeros unless requested);
    n_used : directions with >= 3 extrema; n_extrema, n_zero : (K,) counts per direction.
    """

    mean: np.ndarray
    amplitude: np.ndarray
    n_used: int
    n_extrema: np.ndarray
    n_zero: np.ndarray


def _batches(sizes: np.ndarray, budget: int) -> list[np.ndarray]:
    out, cur, acc = [], [], 0
    for j, s in enumerate(sizes):
        if cur and acc + s > budget:
            out.append(np.array(cur, dtype=np.int64))
            cur, acc = [], 0
        cur.append(j)
        acc += int(s)
    if cur:
        out.append(np.array(cur, dtype=np.int64))
    return out


def _buffer(workspace: dict | None, name: str, rows: int, C: int) -> np.ndarray:
    """A (rows, C) scratch array, reused from ``workspace`` when it is large enough."""
    if workspace is None:
        return np.empty((rows, C))
    buf = workspace.get(name)
    if buf is None or buf.shape[0] < rows or buf.shape[1] != C:
        buf = workspace[name] = np.empty((max(rows, int(1.25 * rows)), C))
    return buf[:rows]


def _envelope(m: np.ndarray, Vt: np.ndarray, need_amp: bool,
              batch_bytes: int = BATCH_BYTES, workspace: dict | None = None) -> Envelope:
    with _threads.serialised():  # workqueue: one thread in the kernels at a time
        return _envelope_kernels(m, Vt, need_amp, batch_bytes, workspace)


def _envelope_kernels(m, Vt, need_amp, batch_bytes, workspace) -> Envelope:
    T, C = m.shape
    PT = _k.project(m, Vt)
    next_, nz, tkx, skx, nkx, tkn, skn, nkn = _k.knots(PT, _k.NBSYM)
    used = next_ >= 3
    n_used = int(used.sum())
    M = np.zeros((T, C))
    A = np.zeros(T)
    if n_used == 0:
        return Envelope(M, A, 0, next_, nz)
    dirs_all = np.flatnonzero(used).astype(np.int64)
    sizes = (nkx[dirs_all] + nkn[dirs_all]) * C * 8
    for sel in _batches(sizes, batch_bytes):
        dirs = dirs_all[sel]
        cx, cn = nkx[dirs], nkn[dirs]
        offx = np.concatenate([[0], np.cumsum(cx)[:-1]]).astype(np.int64)
        offn = np.concatenate([[0], np.cumsum(cn)[:-1]]).astype(np.int64)
        Sx = _buffer(workspace, "Sx", int(cx.sum()), C)
        Sn = _buffer(workspace, "Sn", int(cn.sum()), C)
        _k.solve_batch(m, dirs, tkx, skx, nkx, offx, Sx, tkn, skn, nkn, offn, Sn)
        _k.accumulate(m, dirs, tkx, skx, nkx, offx, Sx, tkn, skn, nkn, offn, Sn, M, A,
                      need_amp, _time_block(C))
    M /= n_used
    A /= n_used
    return Envelope(M, A, n_used, next_, nz)


def mean_envelope(mode, directions, *, amplitude: bool = True) -> Envelope:
    """Mean envelope of a (T, C) mode over the given directions (one sifting iteration).

    Parameters
    ----------
    mode : np.ndarray [shape=(T, C)]
    directions : np.ndarray [shape=(K, C)]
        Unit vectors (e.g. :func:`hammersley_directions`).
    amplitude : bool
        Also compute A(t) = mean_k ||e_max,k(t) - e_min,k(t)|| / 2.

    Returns
    -------
    Envelope
        ``mean`` (T, C), ``amplitude`` (T,), ``n_used``, ``n_extrema`` (K,), ``n_zero`` (K,).
    """
    m = np.ascontiguousarray(np.asarray(mode, dtype=np.float64))
    V = np.asarray(directions, dtype=np.float64)
    if m.ndim != 2 or V.ndim != 2 or V.shape[1] != m.shape[1]:
        raise ParameterError(
            f"mode {m.shape} must be (T, C) and directions {V.shape} (K, C)"
        )
    return _envelope(m, np.ascontiguousarray(V.T), amplitude)


def _count_extrema(r: np.ndarray, Vt: np.ndarray) -> np.ndarray:
    with _threads.serialised():
        return _k.count_extrema(_k.project(r, Vt))
