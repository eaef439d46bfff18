"""Batch throughput on the shared dances (prints figures; not a test).

The sweep: ``scenarios/exaggerate_fast_primitives.toml`` (a gain on the arms' beat-band IMFs
of a 10 s clip) over 5 Perfume dances x 10 gains = 50 scenarios; the 10 scenarios of a dance
share its decomposition. Every scenario is loaded, decomposed (through the shared cache),
blended, checked on the MuJoCo humanoid, repaired when it fails (``repair = "auto"``) and
rendered to a thumbnail.

Figures:

(a) cold cache, 2 workers: the whole sweep, each dance decomposed once (scenarios per minute);
    it also fills the cache and the record of each scenario's seconds that orders the next
    batches longest first (hhtsim/batch/costs.py);
(b) warm cache, 1 worker, and (c) warm cache, 2 workers, on the same scenarios: scenarios per
    minute and their ratio (near-linear is 2.0 on this 2-core machine). The runs alternate
    1, 2, 2, 1 workers (``--rounds 2``, the default), so a drift of the machine's speed during
    the benchmark weighs on both alike; each run is a fresh cluster, started and warmed up (one
    whole scenario, repair and thumbnail included, on every worker) before its clock starts:
    the start is printed apart, the figures are of the work. Beside the wall time, each run
    prints the workers' CPU seconds per scenario, the client's (scheduler, nannies, rows,
    report), the workers' utilisation (CPU / (workers x wall)), the seconds from the last row
    to the end (summary.csv and report.html), the seconds the first worker to run out of
    scenarios waited for the last one, and the machine's load average and steal time. The
    ratio is given by wall time and by CPU time per scenario (2 x CPU(1) / CPU(2): what two
    cores of our own would give; it is the figure to read when other work shares the machine);
    and the per-scenario overhead of a cache hit (the decompose stage when every entry is read
    from the cache);
(d) no cache, 2 workers, on 6 of the scenarios (spread over the dances and gains): every
    scenario decomposes its dance itself; the cache's speed-up is the ratio of those scenarios'
    task seconds without a cache and in (c);
and the peak memory (max RSS) of the workers.

Usage: ``python benchmarks/bench_batch.py [--quick] [--dances N] [--gains G,G,...]
[--rounds K] [--no-nocache]`` (needs ../shared/data; about 12 minutes on 2 idle cores;
``--quick``: 2 dances x 2 gains, one round, to check the script itself).
"""

from __future__ import annotations

import argparse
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


def _cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _machine() -> dict:
    """/proc/stat's CPU counters (jiffies): busy, idle, steal."""
    with open("/proc/stat") as fh:
        f = [int(x) for x in fh.readline().split()[1:]]
    return {"total": sum(f[:8]), "idle": f[3] + f[4], "steal": f[7] if len(f) > 7 else 0}


def _load() -> str:
    return "/".join(f"{x:.2f}" for x in os.getloadavg())


def _run(client, jobs, settings, out: Path) -> dict:
    """One batch on ``client``'s cluster, with the figures of the module docstring."""
    from hhtsim.batch.runner import run_batch

    shutil.rmtree(out, ignore_errors=True)
    arrived = []
    load0, m0 = os.getloadavg()[0], _machine()
    w0, c0 = client.run(_cpu_s), _cpu_s()
    t0 = time.perf_counter()
    outcome = run_batch(jobs, settings, out, client=client, progress=False,
                        on_row=lambda row: arrived.append((time.perf_counter(), row["worker"])))
    seconds = time.perf_counter() - t0
    w1, c1, m1 = client.run(_cpu_s), _cpu_s(), _machine()
    rows = outcome.rows
    assert outcome.counts["error"] == 0, [r["error"] for r in rows if r["error"]]
    n = len(rows)
    last = {}
    for t, worker in arrived:
        last[worker] = t
    span = m1["total"] - m0["total"] or 1
    return {
        "n": n, "seconds": seconds, "rate": 60.0 * n / seconds, "counts": outcome.counts,
        "misses": sum((r.get("cache") or {}).get("misses") or 0 for r in rows),
        "hits": sum((r.get("cache") or {}).get("hits") or 0 for r in rows),
        "stages": {k: sum(r["timings_s"].get(k, 0.0) for r in rows) / n for k in rows[0]["timings_s"]},
        "between": sum(r["wall_s"] - sum(r["timings_s"].values()) for r in rows) / n,
        "workers_used": len({r["worker"] for r in rows}),
        "worker_cpu": sum(w1[a] - w0.get(a, 0.0) for a in w1) / n,
        "client_cpu": (c1 - c0) / n,
        "util": sum(w1[a] - w0.get(a, 0.0) for a in w1) / (len(w1) * seconds),
        "after_last_row": t0 + seconds - arrived[-1][0] if arrived else 0.0,
        "end_wait": max(last.values()) - min(last.values()) if len(last) > 1 else 0.0,
        "load": (load0, os.getloadavg()[0]),
        "steal": 100.0 * (m1["steal"] - m0["steal"]) / span,
        "idle": 100.0 * (m1["idle"] - m0["idle"]) / span,
        "verdicts": {r["scenario"]: (r["verdict"], r["penalty"], r["repaired"]) for r in rows},
        "walls": {r["scenario"]: r["wall_s"] for r in rows},
    }


def _print_run(label: str, r: dict) -> None:
    c = r["counts"]
    print(f"{label}: {r['n']} scenarios in {r['seconds']:.1f} s = {r['rate']:.1f} scenarios/min "
          f"({c['pass']} pass, {c['fail']} fail; {r['misses']} decompositions); "
          f"load {r['load'][0]:.2f} -> {r['load'][1]:.2f}, machine idle {r['idle']:.0f} %, steal {r['steal']:.1f} %")
    print("    CPU per scenario: workers {:.2f} s, client {:.3f} s; worker utilisation {:.0f} %; "
          "after the last row {:.2f} s; the first worker out of scenarios waited {:.1f} s for the last"
          .format(r["worker_cpu"], r["client_cpu"], 100 * r["util"], r["after_last_row"], r["end_wait"]))
    print("    mean seconds per scenario by stage: " + ", ".join(f"{k} {v:.2f}" for k, v in r["stages"].items())
          + f"; in the task outside the stages {r['between']:.3f}; {r['workers_used']} worker(s) ran them")
    if r["misses"] == 0 and r["hits"]:
        print(f"    cache hit overhead per scenario: {r['stages'].get('decompose', 0.0):.2f} s "
              "(decompose stage: align the dances, read the entry)")


def _warm_up(client, pipeline, jobs, settings, out: Path) -> float:
    """One whole scenario on every worker (imports, the repair's first calls, GL contexts in the
    task thread), each pinned to its worker; seconds."""
    import dataclasses

    from hhtsim.batch.cluster import WorkerSetup
    from hhtsim.batch.stages import run_locally

    t0 = time.perf_counter()
    client.register_plugin(WorkerSetup())
    workers = sorted(client.scheduler_info()["workers"])
    futures = []
    for k, w in enumerate(workers):
        job = jobs[k % len(jobs)]
        job = dataclasses.replace(job, out_dir=str(out / f"{k}" / job.name))
        futures.append(client.submit(run_locally, pipeline, job, settings, workers=[w],
                                     allow_other_workers=False, pure=False))
    client.gather(futures)
    shutil.rmtree(out, ignore_errors=True)
    return time.perf_counter() - t0


def main(argv) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="2 dances x 2 gains, one round")
    ap.add_argument("--dances", type=int, help=f"the first N of the {len(DANCES)} dances")
    ap.add_argument("--gains", help="comma-separated gains (default: " + ",".join(map(str, GAINS)) + ")")
    ap.add_argument("--rounds", type=int, help="1-worker and 2-worker runs each (alternating; default 2)")
    ap.add_argument("--no-nocache", action="store_true", help="skip (d)")
    args = ap.parse_args(argv)
    dances, gains = (DANCES[:2], GAINS[-2:]) if args.quick else (DANCES, GAINS)
    dances = DANCES[:args.dances] if args.dances else dances
    gains = [float(g) for g in args.gains.split(",")] if args.gains else gains
    rounds = args.rounds or (1 if args.quick else 2)
    n_nocache = 0 if args.no_nocache else (2 if args.quick else 6)
    if not DATA.is_dir():
        print(f"skipped: {DATA} not found (set HHTSIM_SHARED_DATA)")
        return 0
    from hhtsim.batch.cluster import open_client
    from hhtsim.batch.jobs import find_scenarios, make_jobs
    from hhtsim.batch.pipeline import default_pipeline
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
              f"load average {_load()} (1/5/15 min) at start")
        cache = tmp / "cache"
        warm_cache = BatchSettings(data_root=str(DATA), cache_dir=str(cache))
        no_cache = BatchSettings(data_root=str(DATA), cache_dir=None)
        pipeline = default_pipeline()
        # the warm-up scenarios: the largest gain of each dance (they fail and are repaired)
        heavy = [j for j in jobs if j.params.get("operations[0].gain") == max(gains)] or jobs

        t0 = time.perf_counter()
        with open_client(workers=2) as (client, _info):
            start_s = time.perf_counter() - t0
            warm_s = _warm_up(client, pipeline, heavy, BatchSettings(data_root=str(DATA),
                              cache_dir=str(tmp / "warmcache")), tmp / "warm")
            print(f"2 workers: cluster start {start_s:.1f} s, warm-up {warm_s:.1f} s (not in the figures)")
            cold = _run(client, jobs, warm_cache, tmp / "cold")
            _print_run("(a) cold cache, 2 workers", cold)
            if n_nocache:  # spread over the dances and gains
                some = [jobs[k * len(jobs) // n_nocache] for k in range(n_nocache)]
                nocache = _run(client, some, no_cache, tmp / "nocache")
                _print_run("(d) no cache, 2 workers", nocache)
        runs = {1: [], 2: []}
        order = [1, 2, 2, 1] * (rounds // 2) + ([1, 2] if rounds % 2 else [])
        rss = {}
        for k, n in enumerate(order):
            t0 = time.perf_counter()
            with open_client(workers=n) as (client, _info):
                start_s = time.perf_counter() - t0
                warm_s = _warm_up(client, pipeline, heavy, warm_cache, tmp / "warm")
                r = _run(client, jobs, warm_cache, tmp / f"warm{k}")
                rss[n] = client.run(_peak_rss_mb)
            label = f"({'b' if n == 1 else 'c'}) warm cache, {n} worker(s), run {len(runs[n]) + 1}"
            print(f"{n} worker(s): cluster start {start_s:.1f} s, warm-up {warm_s:.1f} s (not in the figures)")
            _print_run(label, r)
            assert r["verdicts"] == cold["verdicts"], "a warm run's verdicts differ from the cold run's"
            runs[n].append(r)
        print("worker peak RSS: " + "; ".join(f"{n} worker(s) " + ", ".join(f"{v:.0f} MB" for v in rss[n].values())
                                             for n in sorted(rss)))

        def mean(n, key):
            return sum(r[key] for r in runs[n]) / len(runs[n])

        rate1, rate2 = mean(1, "rate"), mean(2, "rate")
        cpu1, cpu2 = mean(1, "worker_cpu"), mean(2, "worker_cpu")
        print(f"scenarios/min (warm cache, mean of {rounds} run(s) each): 1 worker {rate1:.1f}, 2 workers {rate2:.1f}")
        print(f"2 workers / 1 worker (warm cache): {rate2 / rate1:.2f}x by wall time; "
              f"{2 * cpu1 / cpu2:.2f}x by CPU time per scenario ({cpu1:.2f} s with 1 worker, {cpu2:.2f} s with 2)")
        hit1 = sum(r["stages"].get("decompose", 0.0) for r in runs[1]) / len(runs[1])
        hit2 = sum(r["stages"].get("decompose", 0.0) for r in runs[2]) / len(runs[2])
        print(f"cache-hit overhead per scenario: {hit1:.2f} s (1 worker), {hit2:.2f} s (2 workers)")
        if n_nocache:  # the task seconds of the same scenarios, warm (2 workers) and without a cache
            warm = sum(r["walls"][name] for r in runs[2] for name in nocache["walls"]) / len(runs[2])
            print(f"cache speed-up on the {n_nocache} scenarios of (d) (their task seconds without a cache / "
                  f"warm, 2 workers): {sum(nocache['walls'].values()) / warm:.1f}x")
        print(f"load average {_load()} (1/5/15 min) at the end")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
