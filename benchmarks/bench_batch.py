"""Batch throughput on the shared dances (prints figures; not a test).

The sweep: ``scenarios/exaggerate_fast_primitives.toml`` (a gain on the arms' beat-band IMFs
of a 10 s clip) over 5 Perfume dances x 10 gains = 50 scenarios; the 10 scenarios of a dance
share its decomposition. Every scenario is loaded, decomposed (through the shared cache),
blended, checked on the MuJoCo humanoid, repaired when it fails (``repair = "auto"``) and
rendered to a thumbnail.

Figures (the cluster is started, and warmed up on 2 scenarios, before the clock starts):

(a) cold cache, 2 workers: the whole sweep, each dance decomposed once (scenarios per minute);
(b) warm cache, 1 worker, and (c) warm cache, 2 workers: scenarios per minute, and their ratio
    (near-linear is 2.0 on this 2-core machine), with the per-scenario overhead of a cache hit
    (the decompose stage when every entry is read from the cache);
(d) no cache, 2 workers, on 6 of the scenarios: every scenario decomposes its dance itself;
    the cache's speed-up is (c) / (d) in scenarios per minute;
and the peak memory (max RSS) of the workers.

Usage: ``python benchmarks/bench_batch.py [--quick]`` (needs ../shared/data; ~10 minutes on 2
cores; ``--quick``: 2 dances x 2 gains, to check the script itself).
"""

from __future__ import annotations

import os
import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DATA = Path(os.environ.get("HHTSIM_SHARED_DATA", ROOT.parent / "shared" / "data"))
BASE = ROOT / "scenarios" / "exaggerate_fast_primitives.toml"
DANCES = ["perfume/aachan.bvh", "perfume/kashiyuka.bvh", "perfume/A_test.bvh", "perfume/B_test.bvh",
          "perfume/C_test.bvh"]
GAINS = [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0]


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _run(client, jobs, settings, out: Path):
    from hhtsim.batch.runner import run_batch

    shutil.rmtree(out, ignore_errors=True)
    t0 = time.perf_counter()
    outcome = run_batch(jobs, settings, out, client=client, progress=False)
    seconds = time.perf_counter() - t0
    c = outcome.counts
    assert c["error"] == 0, [r["error"] for r in outcome.rows if r["error"]]
    misses = sum((r.get("cache") or {}).get("misses") or 0 for r in outcome.rows)
    n = len(outcome.rows)
    stages = {k: sum(r["timings_s"].get(k, 0.0) for r in outcome.rows) / n for k in outcome.rows[0]["timings_s"]}
    between = sum(r["wall_s"] - sum(r["timings_s"].values()) for r in outcome.rows) / n
    per_stage = ("    mean seconds per scenario by stage: " + ", ".join(f"{k} {v:.2f}" for k, v in stages.items())
                 + f"; in the task outside the stages {between:.3f}")
    hits = sum((r.get("cache") or {}).get("hits") or 0 for r in outcome.rows)
    if misses == 0 and hits:  # every decomposition read from the cache
        per_stage += (f"\n    cache hit overhead per scenario: {stages.get('decompose', 0.0):.2f} s "
                      "(decompose stage: align the dances, read the entry)")
    workers = {r["worker"] for r in outcome.rows}
    per_stage += f"\n    {len(workers)} worker(s) ran the scenarios (each scenario on one worker)"
    return seconds, 60.0 * n / seconds, c, misses, per_stage


def main(argv) -> int:
    quick = "--quick" in argv
    dances, gains, n_nocache = (DANCES[:2], GAINS[:2], 2) if quick else (DANCES, GAINS, 6)
    if not DATA.is_dir():
        print(f"skipped: {DATA} not found (set HHTSIM_SHARED_DATA)")
        return 0
    from hhtsim.batch.cluster import open_client
    from hhtsim.batch.jobs import find_scenarios, make_jobs
    from hhtsim.batch.stages import BatchSettings
    from hhtsim.batch.sweep import parse_grid, write_sweep

    tmp = Path(tempfile.mkdtemp(prefix="hhtsim-bench-batch-"))
    try:
        sweep = tmp / "sweep"
        sweep.mkdir()
        axes = [parse_grid("inputs.dance.file=" + ",".join(dances)),
                parse_grid("operations[0].gain=" + ",".join(map(str, gains)))]
        write_sweep(BASE, axes, sweep, data_root=DATA)
        files = find_scenarios([sweep])
        jobs = make_jobs(files, tmp / "out")
        print(f"sweep: {len(jobs)} scenarios ({len(dances)} dances x {len(gains)} gains) of {BASE.name}; "
              f"load average {os.getloadavg()[0]:.2f} at start")
        cache = tmp / "cache"
        warm_cache = BatchSettings(data_root=str(DATA), cache_dir=str(cache))
        no_cache = BatchSettings(data_root=str(DATA), cache_dir=None)
        figures = {}
        for n in (2, 1):
            t0 = time.perf_counter()
            with open_client(workers=n) as (client, _info):
                start_s = time.perf_counter() - t0
                warm = make_jobs(files[:2], tmp / "warm")
                # warm-up on a throwaway cache: imports, JIT, GL contexts in every worker
                _run(client, warm, BatchSettings(data_root=str(DATA), cache_dir=str(tmp / "warmcache")), tmp / "warm")
                if n == 2:
                    s, rate, c, misses, per_stage = _run(client, jobs, warm_cache, tmp / "cold")
                    print(f"(a) cold cache, 2 workers: {len(jobs)} scenarios in {s:.1f} s = {rate:.1f} "
                          f"scenarios/min ({c['pass']} pass, {c['fail']} fail; {misses} decompositions)")
                    print(per_stage)
                    s, rate, c, misses, per_stage = _run(client, jobs[:n_nocache], no_cache, tmp / "nocache")
                    figures["nocache"] = rate
                    print(f"(d) no cache, 2 workers: {n_nocache} scenarios in {s:.1f} s = {rate:.1f} scenarios/min")
                    print(per_stage)
                s, rate, c, misses, per_stage = _run(client, jobs, warm_cache, tmp / f"warm{n}")
                figures[n] = rate
                label = "(c)" if n == 2 else "(b)"
                print(f"{label} warm cache, {n} worker(s): {len(jobs)} scenarios in {s:.1f} s = {rate:.1f} "
                      f"scenarios/min ({misses} decompositions)")
                print(per_stage)
                rss = client.run(_peak_rss_mb)
                print(f"    cluster start {start_s:.1f} s; worker peak RSS "
                      + ", ".join(f"{v:.0f} MB" for v in rss.values()))
        print(f"2 workers / 1 worker (warm cache): {figures[2] / figures[1]:.2f}x")
        print(f"cache speed-up (warm cache vs no cache, 2 workers): {figures[2] / figures['nocache']:.1f}x")
        print(f"load average {os.getloadavg()[0]:.2f} at the end")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
