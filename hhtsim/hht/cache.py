"""A content-addressed cache of decompositions, safe for several processes at once.

An entry is keyed by what determines the result: the sha256 of every input array plus the full
resolved configuration (method, every option, seed, channel names, hhtsim version), written as
canonical JSON and hashed. One ``.npz`` file per key holds the decompositions of one call
(e.g. the per-dance results of one joint NA-MEMD) and a sha256 checksum of its own content.

Concurrency: writers write a temporary file in the cache folder and rename it onto the entry,
so a reader never sees half a file. A per-key lock file (``fcntl.flock``) serialises the
computation: when two processes (or threads) ask for the same missing key, the first computes
while the second waits on the lock, then finds the entry and reads it, so the dance is
decomposed once. A lock held by a process that dies is released by the kernel.

Corruption: an entry whose checksum, key or layout does not match (a truncated copy, a flipped
bit) is reported with a :class:`CacheWarning` (and in ``incidents``), never used, and
recomputed, once: every process re-reads the entry after taking its lock, so those that
waited while one recomputed it read the new entry.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import os
import warnings
import zipfile
from collections.abc import Callable, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import HHTSimError
from ..io.atomic import atomic_path, atomic_write_text
from ..io.jsonio import to_jsonable
from .decomposition import Decomposition

__all__ = ["CacheStats", "CacheWarning", "DecompositionCache", "array_sha256", "cache_key_digest"]

FORMAT = "hhtsim.decomposition-cache"
VERSION = 1


class CacheWarning(RuntimeWarning):
    """A cache entry was unreadable or failed its checksum; it is recomputed."""


@dataclass
class CacheStats:
    """Counters of one :class:`DecompositionCache` object (this process only)."""

    hits: int = 0
    misses: int = 0
    recomputed_corrupt: int = 0

    def as_dict(self) -> dict:
        return {"hits": self.hits, "misses": self.misses, "recomputed_corrupt": self.recomputed_corrupt}


def array_sha256(a: np.ndarray) -> str:
    """sha256 of an array's dtype, shape and C-order bytes (equal arrays, equal digests)."""
    a = np.ascontiguousarray(a)
    h = hashlib.sha256(f"{a.dtype.str}{a.shape}".encode())
    h.update(a.tobytes())
    return h.hexdigest()


def _canonical(key: Mapping) -> str:
    return json.dumps(to_jsonable(key), sort_keys=True, separators=(",", ":"), allow_nan=False)


def cache_key_digest(key: Mapping) -> str:
    """sha256 of the canonical JSON of ``key`` (sorted keys, plain types)."""
    if not isinstance(key, Mapping):
        raise HHTSimError(f"a cache key must be a mapping, got {type(key).__name__}")
    return hashlib.sha256(_canonical(key).encode()).hexdigest()


class _Corrupt(Exception):
    pass


def _meta_of(dec: Decomposition) -> dict:
    return to_jsonable({
        "fps": dec.fps, "channel_names": list(dec.channel_names), "method": dec.method,
        "config": dict(dec.config), "stats": dict(dec.stats), "provenance": dict(dec.provenance),
    })


def _checksum(meta_json: str, arrays: list[np.ndarray]) -> str:
    h = hashlib.sha256(meta_json.encode())
    for a in arrays:
        h.update(array_sha256(a).encode())
    return h.hexdigest()


def _normalised(dec: Decomposition) -> Decomposition:
    """The decomposition as it reads back from an entry (plain-JSON config, stats, provenance)."""
    m = _meta_of(dec)
    return Decomposition(dec.imfs, dec.trend, m["fps"], m["channel_names"], m["method"],
                         m["config"], m["stats"], m["provenance"])


class DecompositionCache:
    """Decompositions on disk, keyed by content.

    Parameters
    ----------
    root : str or PathLike
        Cache folder (made if missing). Entries live in ``root/<2 hex>/<sha256>.npz``.

    Attributes
    ----------
    stats : CacheStats
        ``hits``, ``misses`` and ``recomputed_corrupt`` of decompositions, by this object.
    record_stats : CacheStats
        The same for small JSON records (:meth:`get_or_compute_record`).
    incidents : list of str
        One line per corrupt entry this object met (also warned as :class:`CacheWarning`):
        a batch worker's warnings stay on its stderr, its rows carry these.

    Examples
    --------
    >>> import numpy as np, tempfile
    >>> from hhtsim.hht import na_memd
    >>> x = np.sin(np.linspace(0, 20, 200))[:, None] * [1.0, 0.5]
    >>> cache = DecompositionCache(tempfile.mkdtemp())
    >>> key = {"x": array_sha256(x), "method": "na-memd", "seed": 0}
    >>> a = cache.get_or_compute(key, lambda: (na_memd(x, seed=0),))
    >>> b = cache.get_or_compute(key, lambda: (na_memd(x, seed=0),))
    >>> cache.stats.misses, cache.stats.hits, np.array_equal(a[0].imfs, b[0].imfs)
    (1, 1, True)
    """

    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)
        if self.root.exists() and not self.root.is_dir():
            raise HHTSimError(f"cache {self.root}: is a file, not a folder")
        try:
            self.root.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise HHTSimError(f"cache {self.root}: cannot create it ({exc.strerror})") from None
        if not os.access(self.root, os.W_OK | os.X_OK):
            raise HHTSimError(f"cache {self.root}: not a writable folder")
        self.stats = CacheStats()
        self.record_stats = CacheStats()
        self.incidents: list[str] = []

    def path_for(self, key: Mapping) -> Path:
        """The entry file of ``key`` (it may not exist)."""
        digest = cache_key_digest(key)
        return self.root / digest[:2] / f"{digest}.npz"

    def __contains__(self, key: Mapping) -> bool:
        try:
            return self._read(self.path_for(key), _canonical(key)) is not None
        except _Corrupt:
            return False

    def get_or_compute(
        self, key: Mapping, compute: Callable[[], tuple[Decomposition, ...]]
    ) -> tuple[Decomposition, ...]:
        """The cached decompositions of ``key``, or ``compute()``'s, stored for next time.

        Parameters
        ----------
        key : Mapping
            Everything that determines the result (JSON-serialisable): input sha256s and the
            full resolved configuration.
        compute : callable
            Returns a tuple of Decompositions; called at most once per key across processes
            sharing the folder (others wait on the key's lock, then read).

        Returns
        -------
        tuple of Decomposition
            Config, stats and provenance in plain JSON types (as they read back from disk),
            whether computed now or read.
        """
        path = self.path_for(key)
        canon = _canonical(key)
        corrupt = False
        try:
            found = self._read(path, canon)
        except _Corrupt as exc:
            found, corrupt = None, True
            self._report_corrupt(path, exc)
        if found is not None:
            self.stats.hits += 1
            return found
        path.parent.mkdir(parents=True, exist_ok=True)
        with self._lock(path):
            # read again under the lock: another process may have written the entry (or
            # replaced the corrupt one) while this one waited, so it is computed once
            try:
                found = self._read(path, canon)
            except _Corrupt as exc:
                if not corrupt:
                    self._report_corrupt(path, exc)
                corrupt, found = True, None
            if found is not None:
                self.stats.hits += 1
                return found
            result = compute()
            if not (isinstance(result, tuple) and result and all(isinstance(d, Decomposition) for d in result)):
                raise HHTSimError("the cache's compute() must return a non-empty tuple of Decompositions")
            result = tuple(_normalised(d) for d in result)
            self._write(path, canon, result)
        if corrupt:
            self.stats.recomputed_corrupt += 1
        else:
            self.stats.misses += 1
        return result

    def _report_corrupt(self, path: Path, exc: Exception) -> None:
        message = f"cache entry {path} is corrupt ({exc}); recomputing it"
        self.incidents.append(message)
        warnings.warn(message, CacheWarning, stacklevel=3)

    def get_or_compute_record(self, key: Mapping, compute: Callable[[], Mapping]) -> dict:
        """Like :meth:`get_or_compute` for a small JSON-serialisable result (e.g. a beat
        grid): stored as checksummed JSON in ``root/records/``, counted in ``record_stats``."""
        digest = cache_key_digest(key)
        path = self.root / "records" / digest[:2] / f"{digest}.json"
        canon = _canonical(key)
        try:
            found = self._read_record(path, canon)
        except _Corrupt as exc:
            found = None
            self._report_corrupt(path, exc)
        if found is None:
            path.parent.mkdir(parents=True, exist_ok=True)
            with self._lock(path):
                try:
                    found = self._read_record(path, canon)
                except _Corrupt:
                    found = None
                if found is None:
                    record = to_jsonable(dict(compute()))
                    body = json.dumps({"key": canon, "record": record}, sort_keys=True, allow_nan=False)
                    atomic_write_text(path, json.dumps({"format": FORMAT, "version": VERSION, "body": body,
                                                        "checksum": hashlib.sha256(body.encode()).hexdigest()}))
                    self.record_stats.misses += 1
                    return json.loads(body)["record"]
        self.record_stats.hits += 1
        return found

    @staticmethod
    def _read_record(path: Path, canon: str) -> dict | None:
        if not path.is_file():
            return None
        try:
            outer = json.loads(path.read_text(encoding="utf-8"))
            body = outer["body"]
            ok = outer.get("format") == FORMAT and hashlib.sha256(body.encode()).hexdigest() == outer["checksum"]
            inner = json.loads(body)
        except (OSError, ValueError, KeyError, TypeError, UnicodeDecodeError):
            raise _Corrupt("unreadable") from None
        if not ok:
            raise _Corrupt("checksum mismatch")
        if inner.get("key") != canon:
            raise _Corrupt("entry belongs to another key")
        return inner["record"]

    # ----------------------------------------------------------------------------- storage
    @contextmanager
    def _lock(self, path: Path):
        with open(path.with_suffix(".lock"), "a+b") as fh:
            fcntl.flock(fh.fileno(), fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(fh.fileno(), fcntl.LOCK_UN)

    @staticmethod
    def _write(path: Path, canon: str, decs: tuple[Decomposition, ...]) -> None:
        arrays: dict[str, np.ndarray] = {}
        for i, d in enumerate(decs):
            arrays[f"imfs_{i}"] = np.ascontiguousarray(d.imfs)
            arrays[f"trend_{i}"] = np.ascontiguousarray(d.trend)
        meta = json.dumps({"format": FORMAT, "version": VERSION, "key": canon,
                           "decompositions": [_meta_of(d) for d in decs]},
                          sort_keys=True, allow_nan=False)
        checksum = _checksum(meta, list(arrays.values()))
        with atomic_path(path, suffix=".npz.tmp") as tmp, open(tmp, "wb") as fh:
            np.savez(fh, meta=np.array(meta), checksum=np.array(checksum), **arrays)
            fh.flush()
            os.fsync(fh.fileno())

    @staticmethod
    def _read(path: Path, canon: str) -> tuple[Decomposition, ...] | None:
        if not path.is_file():
            return None
        try:
            with np.load(path, allow_pickle=False) as z:
                meta_json = str(z["meta"])
                checksum = str(z["checksum"])
                meta = json.loads(meta_json)
                n = len(meta["decompositions"])
                arrays = []
                for i in range(n):
                    arrays += [z[f"imfs_{i}"], z[f"trend_{i}"]]
        except (OSError, ValueError, KeyError, TypeError, EOFError, zipfile.BadZipFile) as exc:
            raise _Corrupt(f"unreadable: {type(exc).__name__}") from None
        if meta.get("format") != FORMAT or meta.get("version") != VERSION:
            raise _Corrupt("not a cache entry of this version")
        if _checksum(meta_json, arrays) != checksum:
            raise _Corrupt("checksum mismatch")
        if meta.get("key") != canon:
            raise _Corrupt("entry belongs to another key")
        out = []
        for i, m in enumerate(meta["decompositions"]):
            try:
                out.append(Decomposition(arrays[2 * i], arrays[2 * i + 1], m["fps"], m["channel_names"],
                                         m["method"], m["config"], m["stats"], m["provenance"]))
            except (HHTSimError, KeyError) as exc:
                raise _Corrupt(f"bad layout: {exc}") from None
        return tuple(out)
