"""Numba's threading layer for the sifting kernels: fork-safe, and safe under Python threads.

Numba picks its threading layer when the first parallel kernel runs. Its default order is
tbb, omp, workqueue; with no TBB installed that is GNU OpenMP here, and a process that forks
after an OpenMP region (``multiprocessing.Pool`` with the Linux default ``fork``, dask's
process workers) prints "Terminating: fork() called from a process already using GNU
OpenMP" in the child and the pool hangs. So hhtsim asks for numba's ``"forksafe"`` layer:
TBB where it is installed (``pip install tbb``), otherwise the built-in ``workqueue``.
Measured here (``benchmarks/bench_memd.py layers``), the three run a sifting iteration equally
fast within the machine's noise, so nothing is lost.

``workqueue`` is not thread-safe: two Python threads inside parallel kernels at once make numba
abort the process. :func:`serialised` holds a lock around each sifting iteration when that
layer is in use, so decompositions started from several threads (a thread pool, a dask worker
with several threads) take turns instead of crashing. With TBB or OpenMP it does nothing.

A user who sets ``NUMBA_THREADING_LAYER`` (or ``numba.config.THREADING_LAYER``) before hhtsim's
kernels first run keeps that choice; with ``omp`` on Linux, process pools must then use the
``spawn`` or ``forkserver`` start method.
"""

from __future__ import annotations

import contextlib
import os
import threading

import numba

__all__ = ["serialised", "threading_layer", "LAYER_REQUEST"]

#: What hhtsim asks numba for, unless the user chose a layer.
LAYER_REQUEST = "forksafe"

if "NUMBA_THREADING_LAYER" not in os.environ and str(numba.config.THREADING_LAYER) == "default":
    numba.config.THREADING_LAYER = LAYER_REQUEST

_LOCK = threading.RLock()
_NULL = contextlib.nullcontext()


def threading_layer() -> str | None:
    """The layer numba loaded ("tbb", "omp", "workqueue"), or None before the first kernel."""
    try:
        return numba.threading_layer()
    except ValueError:
        return None


def serialised():
    """A context manager around parallel kernel calls: a process-wide lock with workqueue
    (and before the layer is known, so the first launch is never concurrent), else nothing."""
    layer = threading_layer()
    return _LOCK if layer in (None, "workqueue") else _NULL
