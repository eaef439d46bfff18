"""Speed and memory of MEMD / NA-MEMD (prints figures; not a test).

Cases
-----
(a) 64 channels x 7200 samples x 128 directions of tones plus noise: a full MEMD run, the
    median time of one sifting iteration (mean envelope) on that input, and the same for the
    straightforward port in ``tests/memd_reference.py`` (one Python loop over directions, one
    scipy CubicSpline per envelope), timed on a few iterations in the same run, with the ratio;
(b) /work/shared/data/perfume/aachan.bvh, full body (rotation-vector signals with the root,
    frame 0 dropped) by NA-MEMD with default parameters;
(c) a grid T in {1024, 4096, 16384} x C in {8, 32, 128} (directions max(64, 2C)): median time
    per sifting iteration and the time per T*C*K element (flat = linear cost).
(layers) numba's threading layers (``NUMBA_THREADING_LAYER`` = omp, workqueue, tbb; a layer
    that does not load is reported as unavailable): the median time of one sifting iteration on
    the input of case (a) and on a full-body dance shape (2819 x 76 channels x 152 directions),
    and a full MEMD run of case (a); each layer in its own process. For tbb outside the venv,
    point ``LD_LIBRARY_PATH`` at a folder holding ``libtbb.so.12``.

Each case runs in its own subprocess so that its peak memory (max RSS) is its own.
Usage: ``python benchmarks/bench_memd.py [a|b|c ...]`` (default: all).
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DATA = Path(os.environ.get("HHTSIM_SHARED_DATA", ROOT.parent / "shared" / "data"))
BVH = DATA / "perfume" / "aachan.bvh"


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _median_time(f, n: int, warmup: int = 1) -> float:
    for _ in range(warmup):  # JIT cache load; the allocator settling on reusable buffers
        f()
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        f()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def _tones(T: int, C: int, fs: float, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.arange(T) / fs
    x = np.zeros((T, C))
    for f in (8.0, 2.0, 0.5):
        x += rng.uniform(0.5, 1.5, C) * np.sin(2 * np.pi * f * t[:, None] + rng.uniform(0, 6.3, C))
    return x + 0.1 * rng.standard_normal((T, C))


# --------------------------------------------------------------------------- cases

def case_a() -> dict:
    import hhtsim
    from hhtsim.hht.directions import hammersley_directions
    from hhtsim.hht.memd import mean_envelope

    sys.path.insert(0, str(ROOT / "tests"))
    import memd_reference as ref

    T, C, K = 7200, 64, 128
    x = _tones(T, C, 120.0)
    V = hammersley_directions(K, C)
    m = x - x.mean(axis=0)
    t_iter = _median_time(lambda: mean_envelope(m, V), 7, warmup=3)
    t0 = time.perf_counter()
    d = hhtsim.memd(x, n_dirs=K, fps=120.0)
    wall = time.perf_counter() - t0
    n_ref = 2  # timed iterations after one warm-up: each takes seconds
    t_ref = _median_time(lambda: ref.envelope_mean(m, V), n_ref)
    # agreement of the two on this input (one iteration)
    e_fast = mean_envelope(m, V).mean
    e_ref = ref.envelope_mean(m, V)[0]
    return {
        "case": "a", "T": T, "C": C, "K": K, "wall_s": wall,
        "n_iterations": d.stats["n_iterations"], "n_imfs": d.n_imfs,
        "s_per_iteration_run": wall / max(d.stats["n_iterations"], 1),
        "s_per_iteration_median": t_iter, "ref_s_per_iteration": t_ref,
        "ref_iterations_timed": n_ref, "speedup": t_ref / t_iter,
        "max_diff_vs_ref": float(np.abs(e_fast - e_ref).max() / np.abs(m).max()),
        "peak_mb": _peak_mb(),
    }


def _signals_of_bvh(path: Path):
    import hhtsim

    note = None
    motion = hhtsim.read_bvh(path)
    to_signals = getattr(hhtsim, "to_signals", None)
    if to_signals is not None:
        drop = getattr(hhtsim, "drop_rest_frame", None)
        motion = drop(motion, force=True) if drop is not None else motion.with_values(
            motion.values[1:])
        sig = to_signals(motion, representation="rotvec")
        return sig.values, sig.fps, note
    # fallback while hhtsim.to_signals is being written: rotation vectors relative to each
    # joint's mean rotation (sign-continuous quaternions), plus the root position
    from hhtsim.motion import rotations as rot

    note = "hhtsim.to_signals not available: rotvec signals built in the benchmark"
    sk = motion.skeleton
    vals = np.asarray(motion.values)[1:]
    cols = []
    for j in np.flatnonzero(sk.has_position):
        cols.append(vals[:, sk.position_columns[j]] * 0.01)
    for j, order in enumerate(sk.rotation_orders):
        if order is None:
            continue
        q = rot.quat_continuous(rot.euler_to_quat(vals[:, sk.rotation_columns[j]], order))
        qm = rot.quat_mean(q)
        rel = rot.quat_multiply(rot.quat_conjugate(np.broadcast_to(qm, q.shape)), q)
        cols.append(rot.quat_log(rot.quat_continuous(rel)))
    return np.concatenate(cols, axis=1), motion.fps, note


def case_b() -> dict:
    import hhtsim

    if not BVH.exists():
        return {"case": "b", "skipped": f"{BVH} not found (shared data absent)"}
    x, fps, note = _signals_of_bvh(BVH)
    t0 = time.perf_counter()
    d = hhtsim.na_memd(x, seed=0, fps=fps)
    wall = time.perf_counter() - t0
    return {
        "case": "b", "T": x.shape[0], "C": x.shape[1], "q": d.config["noise_channels"],
        "K": d.stats["n_dirs"], "wall_s": wall, "n_iterations": d.stats["n_iterations"],
        "n_imfs": d.n_imfs, "s_per_iteration_run": wall / max(d.stats["n_iterations"], 1),
        "completeness": float(np.abs(x - d.reconstruct()).max() / np.abs(x).max()),
        "note": note, "peak_mb": _peak_mb(),
    }


def case_c() -> dict:
    from hhtsim.hht.directions import default_n_dirs, hammersley_directions
    from hhtsim.hht.memd import mean_envelope

    rows = []
    for T in (1024, 4096, 16384):
        for C in (8, 32, 128):
            K = default_n_dirs(C)
            x = _tones(T, C, 120.0, seed=T + C)
            m = x - x.mean(axis=0)
            V = hammersley_directions(K, C)
            n = 5 if T * C * K < 5e7 else 3
            t = _median_time(lambda: mean_envelope(m, V), n)
            rows.append({"T": T, "C": C, "K": K, "s_per_iteration": t,
                         "ns_per_TCK": t / (T * C * K) * 1e9})
    return {"case": "c", "rows": rows, "peak_mb": _peak_mb()}


LAYERS = ("omp", "workqueue", "tbb")


def case_layer() -> dict:
    """One threading layer (chosen by the parent through NUMBA_THREADING_LAYER)."""
    import numba

    import hhtsim
    from hhtsim.hht.directions import hammersley_directions
    from hhtsim.hht.memd import mean_envelope

    out = {"case": "layer", "requested": os.environ.get("NUMBA_THREADING_LAYER")}
    for name, (T, C, K) in {"a": (7200, 64, 128), "dance": (2819, 76, 152)}.items():
        x = _tones(T, C, 120.0, seed=C)
        m = x - x.mean(axis=0)
        V = hammersley_directions(K, C)
        out[f"s_per_iteration_{name}"] = _median_time(lambda: mean_envelope(m, V), 7, warmup=3)
    x = _tones(7200, 64, 120.0)
    t0 = time.perf_counter()
    d = hhtsim.memd(x, n_dirs=128, fps=120.0)
    out["wall_a_s"] = time.perf_counter() - t0
    out["n_iterations_a"] = d.stats["n_iterations"]
    out["layer"] = numba.threading_layer()
    out["peak_mb"] = _peak_mb()
    return out


def case_layers() -> dict:
    rows = []
    for layer in LAYERS:
        env = {**os.environ, "NUMBA_THREADING_LAYER": layer}
        p = subprocess.run([sys.executable, __file__, "--child", "layer"], capture_output=True,
                           text=True, env=env)
        if p.returncode != 0:
            rows.append({"requested": layer, "unavailable": p.stderr.strip().splitlines()[-1]})
        else:
            rows.append(json.loads(p.stdout.strip().splitlines()[-1]))
    return {"case": "layers", "rows": rows}


CASES = {"a": case_a, "b": case_b, "c": case_c, "layers": case_layers}
CHILD_ONLY = {"layer": case_layer}


# --------------------------------------------------------------------------- printing

def _print(res: dict) -> None:
    c = res["case"]
    if "skipped" in res:
        print(f"({c}) skipped: {res['skipped']}")
        return
    if c == "a":
        print(f"(a) MEMD {res['C']} channels x {res['T']} samples x {res['K']} directions "
              "(tones 8/2/0.5 Hz + noise)")
        print(f"    full run: wall {res['wall_s']:.2f} s, {res['n_iterations']} sifting iterations,"
              f" {res['n_imfs']} IMFs, {res['s_per_iteration_run']:.4f} s per iteration")
        print(f"    one iteration (median of 7 after 3 warm-ups): {res['s_per_iteration_median']:.4f} s")
        print(f"    reference port (loop + CubicSpline), median of {res['ref_iterations_timed']}"
              f" iterations after 1 warm-up: {res['ref_s_per_iteration']:.2f} s per iteration")
        print(f"    speed-up {res['speedup']:.1f}x; max |fast - reference| / max|x| = "
              f"{res['max_diff_vs_ref']:.1e}")
        print(f"    peak memory (max RSS of the process) {res['peak_mb']:.0f} MB")
    elif c == "b":
        print(f"(b) NA-MEMD aachan.bvh: {res['T']} frames x {res['C']} channels "
              f"(+{res['q']} noise) x {res['K']} directions")
        if res.get("note"):
            print(f"    note: {res['note']}")
        print(f"    wall {res['wall_s']:.2f} s, {res['n_iterations']} sifting iterations, "
              f"{res['n_imfs']} IMFs, {res['s_per_iteration_run']:.4f} s per iteration")
        print(f"    completeness max|x - sum - trend| / max|x| = {res['completeness']:.1e}; "
              f"peak memory {res['peak_mb']:.0f} MB")
    elif c == "layers":
        print("(layers) numba threading layers: median s per sifting iteration "
              "(a: 7200 x 64 x 128 dirs; dance: 2819 x 76 x 152) and a full MEMD run of (a)")
        for r in res["rows"]:
            if "unavailable" in r:
                print(f"    {r['requested']:>9}: unavailable ({r['unavailable'][:90]})")
                continue
            print(f"    {r['requested']:>9}: a {r['s_per_iteration_a']:.4f} s, dance "
                  f"{r['s_per_iteration_dance']:.4f} s, full run (a) {r['wall_a_s']:.2f} s "
                  f"({r['n_iterations_a']} iterations); layer loaded: {r['layer']}")
    else:
        print("(c) grid: median time of one sifting iteration (directions max(64, 2C))")
        print(f"    {'T':>6} {'C':>4} {'K':>4} {'s/iter':>9} {'ns per T*C*K':>13}")
        for r in res["rows"]:
            print(f"    {r['T']:>6} {r['C']:>4} {r['K']:>4} {r['s_per_iteration']:>9.4f} "
                  f"{r['ns_per_TCK']:>13.3f}")
        print(f"    peak memory {res['peak_mb']:.0f} MB")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "--child":
        print(json.dumps({**CASES, **CHILD_ONLY}[argv[1]]()))
        return 0
    which = argv or list(CASES)
    import numba

    print(f"bench_memd: {os.cpu_count()} CPUs, numba {numba.__version__} "
          f"({numba.config.NUMBA_NUM_THREADS} threads), load average "
          f"{', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    for c in which:
        if c not in CASES:
            print(f"unknown case {c!r}; choose from {list(CASES)}")
            return 2
        if c == "b" and not DATA.exists():
            print(f"(b) skipped: {DATA} is absent")
            continue
        p = subprocess.run([sys.executable, __file__, "--child", c], capture_output=True,
                           text=True)
        if p.returncode != 0:
            print(f"({c}) failed:\n{p.stderr[-2000:]}")
            continue
        _print(json.loads(p.stdout.strip().splitlines()[-1]))
        sys.stdout.flush()
    print(f"load average after: {', '.join(f'{v:.2f}' for v in os.getloadavg())}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
