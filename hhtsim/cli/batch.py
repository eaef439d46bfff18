"""``hhtsim batch``: many scenarios on dask.distributed; ``hhtsim sweep``: a parameter grid."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from .._limits import MAX_DURATION_S, MAX_RETRIES, MAX_SWEEP_POINTS, MAX_WORKERS
from ..errors import HHTSimError
from ._common import (UsageError, add_quiet, check_input_file, check_output_dir, made_output_dir, number,
                      raise_if_interrupted)

__all__ = ["register"]


def register(sub) -> None:
    b = sub.add_parser(
        "batch", help="decompose, blend, check, repair and render many scenarios on a dask cluster",
        description="Run every scenario through decompose -> blend -> check -> repair -> render on a "
                    "local dask cluster (or --scheduler), writing results.jsonl, summary.csv and "
                    "report.html. Exit 0: all pass; 1: some over thresholds; 2: some errored.")
    b.add_argument("scenarios", nargs="+", metavar="SCENARIO_OR_DIR",
                   help="scenario .toml files, or folders searched for them")
    b.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="output folder")
    b.add_argument("--data", metavar="DIR", help="data root for scenario inputs (default $HHTSIM_DATA); "
                   "every worker must see it at this path")
    b.add_argument("--cache", metavar="DIR", help="decomposition cache, the one `hhtsim blend` uses "
                   "(default $HHTSIM_CACHE or ~/.cache/hhtsim/decompositions); shared by all workers, "
                   "so a dance used by many scenarios is decomposed once")
    b.add_argument("--workers", type=number(int, lo=1, hi=MAX_WORKERS), metavar="N",
                   help=f"local worker processes, 1 to {MAX_WORKERS} (default: one per CPU core)")
    b.add_argument("--scheduler", metavar="tcp://HOST:8786",
                   help="run on this running dask scheduler instead of a local cluster (needs --cache; "
                        "the workers must see --data, the scenarios, --cache and OUTDIR at the same paths)")
    b.add_argument("--memory-per-worker", metavar="SIZE", default=None,
                   help="memory bound of each local worker, e.g. 4GB (default: 80%% of RAM shared, "
                        "at most 6GB); a worker over it is restarted and its task retried")
    b.add_argument("--render", choices=("thumbnails", "video", "none"), default="thumbnails",
                   help="previews to render (default thumbnails)")
    b.add_argument("--repair", choices=("auto", "always", "never"), default="auto",
                   help="repair blends: auto = only those that fail the check (default)")
    b.add_argument("--lock-sliding", action="store_true",
                   help="the repair also locks feet that slide on the floor too fast to count as contacts")
    b.add_argument("--resume", action="store_true",
                   help="continue a batch in OUTDIR: skip scenarios it already finished")
    b.add_argument("--retries", type=number(int, lo=0, hi=MAX_RETRIES), default=2, metavar="N",
                   help=f"extra tries of a stage that failed unexpectedly, 0 to {MAX_RETRIES} (default 2)")
    b.add_argument("--connect-timeout", type=number(float, lo=0, lo_open=True, hi=MAX_DURATION_S),
                   default=10.0, metavar="S",
                   help=f"seconds to reach --scheduler and its first worker, <= {MAX_DURATION_S:g} "
                        "(default 10)")
    add_quiet(b)
    b.set_defaults(func=_cmd_batch)

    s = sub.add_parser(
        "sweep", help="write the scenario files of a parameter grid",
        description="Write one scenario per point of the grid (the product of all --grid axes), "
                    "named by its values, plus sweep.json; then run them with `hhtsim batch DIR`. "
                    "File values on the grid (inputs.NAME.file, inputs.NAME.beats.audio) are looked "
                    "up like the base scenario's own: absolute as is, else under --data "
                    "($HHTSIM_DATA), else beside BASE.toml; not in the current folder or in -o.")
    s.add_argument("base", metavar="BASE.toml", help="the scenario to vary")
    s.add_argument("--grid", action="append", required=True, metavar="PATH=V1,V2,...",
                   help="an axis, e.g. 'operations[0].gain=0.5,1,1.5', 'decomposition.seed=1,2' or "
                        "'inputs.b.file=zup.bvh,yup.bvh' (file names relative to --data or to "
                        f"BASE.toml's folder); repeat for more axes (at most {MAX_SWEEP_POINTS} points in all)")
    s.add_argument("-o", "--output", required=True, metavar="DIR", help="folder for the scenario files")
    s.add_argument("--data", metavar="DIR", help="data root for scenario inputs (default $HHTSIM_DATA)")
    add_quiet(s)
    s.set_defaults(func=_cmd_sweep)


def _data_root(value) -> str | None:
    if value:
        if not Path(value).is_dir():
            raise HHTSimError(f"--data {value}: no such folder")
        return str(Path(value).resolve())
    env = os.environ.get("HHTSIM_DATA")
    if env and not Path(env).is_dir():
        raise HHTSimError(f"HHTSIM_DATA={env}: no such folder; fix it or give --data")
    return str(Path(env).resolve()) if env else None


def _cmd_batch(args) -> int:
    if args.lock_sliding and args.repair == "never":
        raise UsageError("hhtsim batch: --lock-sliding needs a repair (--repair auto or always)")
    from ..batch.cluster import check_scheduler_address, parse_memory
    from ..batch.jobs import find_scenarios, make_jobs
    from ..batch.results import RESULTS_NAME, SUMMARY_NAME
    from ..batch.runner import REPORT_NAME, check_results_folder, run_batch
    from ..batch.stages import BatchSettings
    from .blend import default_cache_dir

    files = find_scenarios(args.scenarios)
    data_root = _data_root(args.data)
    if args.scheduler is not None:
        check_scheduler_address(args.scheduler)
        if args.workers is not None:
            raise HHTSimError("--workers applies to the local cluster; with --scheduler the cluster's "
                              "own workers run the batch")
        if not (args.cache or os.environ.get("HHTSIM_CACHE")):
            raise HHTSimError("--scheduler needs --cache DIR (or $HHTSIM_CACHE), a folder every worker sees at "
                              "the same path: without it each machine would use its own ~/.cache and "
                              "decompose every dance again")
    memory = parse_memory(args.memory_per_worker) if args.memory_per_worker else None
    out = check_output_dir(args.output, "-o", create=False)
    check_results_folder(out, resume=args.resume)
    cache = Path(args.cache) if args.cache else default_cache_dir()
    check_output_dir(cache, "--cache" if args.cache else "cache folder", create=False)
    jobs = make_jobs(files, out)
    settings = BatchSettings(data_root=data_root, cache_dir=str(cache.resolve()), render=args.render,
                             repair=args.repair, lock_sliding=args.lock_sliding)
    raise_if_interrupted()  # a Ctrl-C lost while the modules above were imported
    outcome = run_batch(jobs, settings, out, workers=args.workers, scheduler=args.scheduler,
                        memory_per_worker=memory, retries=args.retries, resume=args.resume,
                        connect_timeout_s=args.connect_timeout, progress=not args.quiet)
    c = outcome.counts
    where = f" on {outcome.cluster.describe()}" if outcome.cluster else ""
    skipped = f", {outcome.n_skipped} finished earlier" if outcome.n_skipped else ""
    print(f"batch: {c['pass']} pass, {c['fail']} fail, {c['error']} error of {outcome.n_total} scenarios"
          f"{skipped} in {outcome.seconds:.1f} s{where}")
    for r in outcome.rows:
        if r["status"] == "error":
            err = r.get("error") or {}
            print(f"  {r['scenario']}: error in {err.get('stage')}: {err.get('message')}")
    print(f"wrote {out / RESULTS_NAME}, {out / SUMMARY_NAME}, {out / REPORT_NAME}")
    if outcome.interrupted:
        print(f"hhtsim: interrupted: {len(outcome.rows)} of {outcome.n_total} scenarios finished and kept; "
              f"rerun with --resume to finish the rest", file=sys.stderr)
        return 130
    return outcome.exit_status


def _cmd_sweep(args) -> int:
    from ..batch.sweep import check_grid_size, parse_grid, write_sweep

    base = check_input_file(args.base, "BASE.toml")
    axes = [parse_grid(g) for g in args.grid]
    check_grid_size(axes)
    data_root = _data_root(args.data)
    with made_output_dir(args.output, "-o", parents=True) as out:  # a refused grid leaves no empty folder
        paths = write_sweep(base, axes, out, data_root=data_root)
    for p in paths:
        print(p)
    print(f"wrote {len(paths)} scenarios and {out / 'sweep.json'}; run them with: hhtsim batch {out} -o RESULTS")
    return 0
