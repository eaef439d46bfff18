"""The decomposition cache: content keys, checksums, corruption, concurrent processes."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest

from hhtsim.errors import HHTSimError
from hhtsim.hht.cache import (
    CacheWarning,
    DecompositionCache,
    array_sha256,
    cache_key_digest,
)
from hhtsim.hht.decomposition import Decomposition

REPO = Path(__file__).resolve().parents[1]


def _decs(seed: int = 0) -> tuple[Decomposition, ...]:
    """Two small decompositions with numpy scalars and tuples in config (as real ones have)."""
    r = np.random.default_rng(seed)
    a = Decomposition(r.standard_normal((3, 50, 2)), r.standard_normal((50, 2)), 40.0, ("x", "y"), "na-memd",
                      {"seed": np.int64(seed), "thresholds": (0.075, 0.75, 0.075)}, {"n_iterations": 12},
                      {"input_sha256": "abc"})
    b = Decomposition(r.standard_normal((3, 50, 1)), r.standard_normal((50, 1)), 40.0, ("z",), "na-memd",
                      {"seed": seed}, {"n_iterations": 12}, {})
    return a, b


def _same(x, y) -> bool:
    return all(np.array_equal(p.imfs, q.imfs) and np.array_equal(p.trend, q.trend)
               and p.channel_names == q.channel_names and dict(p.config) == dict(q.config)
               for p, q in zip(x, y)) and len(x) == len(y)


def test_miss_then_hit_returns_what_was_stored(tmp_path):
    cache = DecompositionCache(tmp_path / "c")
    calls = []

    def compute():
        calls.append(1)
        return _decs()

    key = {"input": array_sha256(np.arange(5.0)), "method": "na-memd", "seed": 0}
    first = cache.get_or_compute(key, compute)
    second = cache.get_or_compute(dict(reversed(list(key.items()))), compute)  # key order is irrelevant
    assert len(calls) == 1
    assert cache.stats.as_dict() == {"hits": 1, "misses": 1, "recomputed_corrupt": 0}
    assert _same(first, second)
    # computed and read-back results look alike: plain JSON config (tuples -> lists)
    assert first[0].config["thresholds"] == [0.075, 0.75, 0.075] and first[0].config["seed"] == 0
    assert np.array_equal(first[0].imfs, _decs()[0].imfs)
    assert key in cache and {"other": 1} not in cache
    path = cache.path_for(key)
    assert path.parent.parent == cache.root and path.name == f"{cache_key_digest(key)}.npz"
    assert not list(cache.root.rglob("*.tmp"))  # temp files renamed away


def test_keys_differ_by_content():
    x = np.arange(10.0)
    k1 = {"x": array_sha256(x), "seed": 0}
    k2 = {"x": array_sha256(x + 1e-12), "seed": 0}
    k3 = {"x": array_sha256(x), "seed": 1}
    assert len({cache_key_digest(k) for k in (k1, k2, k3)}) == 3
    assert array_sha256(x) != array_sha256(x.astype(np.float32))
    assert array_sha256(x.reshape(2, 5)) != array_sha256(x)


def _flip_byte(path: Path, where: float) -> None:
    data = bytearray(path.read_bytes())
    i = int(len(data) * where)
    data[i] ^= 0xFF
    path.write_bytes(bytes(data))


def _rewrite_with_other_values(path: Path) -> None:
    """A well-formed entry whose arrays no longer match its stored checksum."""
    with np.load(path, allow_pickle=False) as z:
        items = {k: z[k] for k in z.files}
    items["imfs_0"] = items["imfs_0"] + 1.0
    with open(path, "wb") as fh:
        np.savez(fh, **items)


@pytest.mark.parametrize("damage", ["flip", "truncate", "checksum", "garbage"])
def test_corrupt_entry_is_detected_warned_and_recomputed(tmp_path, damage):
    cache = DecompositionCache(tmp_path)
    key = {"k": damage}
    good = cache.get_or_compute(key, _decs)
    path = cache.path_for(key)
    if damage == "flip":
        _flip_byte(path, 0.5)
    elif damage == "truncate":
        path.write_bytes(path.read_bytes()[: path.stat().st_size // 3])
    elif damage == "checksum":
        _rewrite_with_other_values(path)
    else:
        path.write_text("not an npz")
    assert key not in cache
    calls = []

    def compute():
        calls.append(1)
        return _decs()

    with pytest.warns(CacheWarning, match="corrupt"):
        again = cache.get_or_compute(key, compute)
    assert calls == [1]
    assert cache.stats.recomputed_corrupt == 1
    assert _same(again, good)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert _same(cache.get_or_compute(key, compute), good)  # repaired: a clean hit
    assert calls == [1]


def test_entry_of_another_key_is_not_used(tmp_path):
    cache = DecompositionCache(tmp_path)
    cache.get_or_compute({"k": 1}, _decs)
    a, b = cache.path_for({"k": 1}), cache.path_for({"k": 2})
    b.parent.mkdir(parents=True, exist_ok=True)
    b.write_bytes(a.read_bytes())  # e.g. a copied cache
    with pytest.warns(CacheWarning, match="another key"):
        cache.get_or_compute({"k": 2}, lambda: _decs(seed=5))
    assert np.array_equal(cache.get_or_compute({"k": 2}, _decs)[0].imfs, _decs(seed=5)[0].imfs)


def test_bad_compute_and_bad_folders(tmp_path):
    cache = DecompositionCache(tmp_path)
    with pytest.raises(HHTSimError, match="non-empty tuple of Decompositions"):
        cache.get_or_compute({"k": 0}, lambda: [_decs()[0]])
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(HHTSimError, match="is a file, not a folder"):
        DecompositionCache(f)
    with pytest.raises(HHTSimError, match="must be a mapping"):
        cache_key_digest(["not", "a", "mapping"])


_WORKER = textwrap.dedent(
    """
    import json, os, sys, time
    import numpy as np
    from hhtsim.hht.cache import DecompositionCache
    from hhtsim.hht.decomposition import Decomposition

    root, marker, go = sys.argv[1], sys.argv[2], float(sys.argv[3])
    while time.time() < go:  # all workers ask at the same moment
        time.sleep(0.001)

    def compute():
        with open(marker, "a") as fh:
            fh.write(f"{os.getpid()}\\n")
        time.sleep(0.8)  # a slow decomposition: the others must wait for it, not redo it
        r = np.random.default_rng(7)
        return (Decomposition(r.standard_normal((4, 64, 3)), r.standard_normal((64, 3)), 30.0,
                              ("a", "b", "c"), "na-memd", {"seed": 7}),)

    cache = DecompositionCache(root)
    (dec,) = cache.get_or_compute({"dance": "shared", "seed": 7}, compute)
    print(json.dumps({"sum": float(dec.imfs.sum()), **cache.stats.as_dict()}))
    """
)


def test_concurrent_processes_decompose_a_key_once(tmp_path):
    import time

    root, marker = tmp_path / "cache", tmp_path / "computed.txt"
    script = tmp_path / "worker.py"
    script.write_text(_WORKER)
    go = time.time() + 1.5
    procs = [subprocess.Popen([sys.executable, str(script), str(root), str(marker), str(go)],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=REPO)
             for _ in range(3)]
    outs = []
    for p in procs:
        out, err = p.communicate(timeout=60)
        assert p.returncode == 0, err
        outs.append(json.loads(out))
    assert len(marker.read_text().split()) == 1  # one process computed
    assert sorted(o["misses"] for o in outs) == [0, 0, 1]
    assert sorted(o["hits"] for o in outs) == [0, 1, 1]
    assert len({o["sum"] for o in outs}) == 1
    assert len(list(root.rglob("*.npz"))) == 1 and not list(root.rglob("*.tmp"))


def test_json_records_hit_and_survive_corruption(tmp_path):
    cache = DecompositionCache(tmp_path)
    calls = []

    def compute():
        calls.append(1)
        return {"tempo_bpm": np.float64(120.0), "beat_times_s": np.array([0.5, 1.0]), "note": None}

    key = {"what": "beats", "values": "abc"}
    first = cache.get_or_compute_record(key, compute)
    assert first == {"tempo_bpm": 120.0, "beat_times_s": [0.5, 1.0], "note": None}
    assert cache.get_or_compute_record(key, compute) == first and calls == [1]
    assert cache.record_stats.as_dict() == {"hits": 1, "misses": 1, "recomputed_corrupt": 0}
    assert cache.stats.as_dict() == {"hits": 0, "misses": 0, "recomputed_corrupt": 0}
    (path,) = list((tmp_path / "records").rglob("*.json"))
    path.write_text(path.read_text().replace("120.0", "121.0"))
    with pytest.warns(CacheWarning, match="checksum mismatch"):
        assert cache.get_or_compute_record(key, compute) == first
    assert calls == [1, 1]


def test_cache_keys_carry_the_code_that_made_the_entry():
    """A result cached by other code (an edited checkout, another release) is not reused: the
    keys hold a digest of the source of the layers that compute them."""
    from hhtsim._version import source_digest
    from hhtsim.edit.blend import decomposition_cache_key

    key = decomposition_cache_key("na-memd", {"seed": 0}, {})
    assert key["code"] == source_digest("hht") and len(key["code"]) == 16
    assert source_digest("hht") == source_digest("hht")  # stable within a process
    assert source_digest("hht") != source_digest("beats", "motion")
