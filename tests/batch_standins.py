"""Helpers of the batch tests: small stand-in stages for the runner (fast, and able to fail on
purpose), and a tiny real blend scenario on two built-in demo dances.

A job's name says what its stages do: ``bad*`` fails in ``load`` with a ScenarioError (a
scenario's own fault), ``crash*`` raises an unexpected error in ``work`` every time,
``flaky*`` raises one the first time only, ``kill*`` kills its worker process with SIGKILL
the first time (``killall*`` every time), anything else sleeps ``STANDIN_SLEEP`` seconds
(default 0.2), then writes ``work.txt`` in its output folder. Every run of ``work`` appends
``name pid`` to ``OUT/executions.log``. The jobs' scenario files (empty) are in ``OUT/inputs``,
beside the markers of what happened the first time (``NAME.killed``, ``NAME.flaked``).

Run as a script (``python batch_standins.py OUT N``) it runs N jobs on a local cluster of two
workers, as ``hhtsim batch`` would; the Ctrl-C test sends it SIGINT.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

from hhtsim.batch.stages import Job, Pipeline, Stage
from hhtsim.errors import ScenarioError


def _marker(job: Job, what: str) -> Path:
    return Path(job.path).with_suffix(f".{what}")  # not in the output folder: a retry starts afresh


def load(job, settings):
    if job.name.startswith("bad"):
        raise ScenarioError(f"{job.path}: unknown key 'gian' in [[operations]] 1\n"
                            f"(valid keys: gain, imfs, group)")
    return {"size": len(job.name)}


def work(job, settings, loaded):
    with open(Path(job.path).parents[1] / "executions.log", "a") as log:
        log.write(f"{job.name} {os.getpid()}\n")
    if job.name.startswith("crash"):
        raise RuntimeError("disk on fire")
    if job.name.startswith("flaky") and not _marker(job, "flaked").exists():
        _marker(job, "flaked").write_text("")
        raise OSError("transient failure")
    if job.name.startswith("killall") or (job.name.startswith("kill") and not _marker(job, "killed").exists()):
        _marker(job, "killed").write_text(str(os.getpid()))
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(float(os.environ.get("STANDIN_SLEEP", "0.2")))
    (Path(job.out_dir) / "work.txt").write_text(f"{job.name}\n")
    return {"pid": os.getpid(), "size": loaded["size"], "outputs": {"work": str(Path(job.out_dir) / "work.txt")}}


def summarise(job, settings, loaded, worked):
    size = worked["size"]
    return {"verdict": "pass" if size % 2 == 0 else "fail", "penalty": size / 10.0,
            "metrics": {"size": size, "skate_ratio": 1.0 / size}, "pid": worked["pid"],
            "outputs": worked["outputs"]}


PIPELINE = Pipeline((Stage("load", load), Stage("work", work, ("load",)),
                     Stage("summarise", summarise, ("load", "work"))))


def jobs(out, names) -> list[Job]:
    out = Path(out).resolve()
    (out / "inputs").mkdir(parents=True, exist_ok=True)
    for n in names:
        (out / "inputs" / f"{n}.toml").touch()
    return [Job(n, str(out / "inputs" / f"{n}.toml"), f"sha-{n}", str(out / "scenarios" / n), {"index": i})
            for i, n in enumerate(names)]


def executions(out) -> list[str]:
    log = Path(out) / "executions.log"
    return [line.split()[0] for line in log.read_text().splitlines()] if log.exists() else []


DEMO_BASE = """\
description = "demo: the upper body of one dance on the other's steps"

[inputs.steps]
file = "dances/steps.bvh"

[inputs.arms]
file = "dances/arms.bvh"

[decomposition]
seed = 0

[[operations]]
op = "replace"
from = "arms"
joints = "upper"
imfs = "all"

[[operations]]
op = "gain"
gain = 1.0
imfs = [1, 2]

[output]
skeleton = "steps"

[check]
relative = true
"""
DEMO_SECONDS, DEMO_FPS = 3.0, 30.0


def write_demo_scenario(root) -> Path:
    """``root/base.toml`` (:data:`DEMO_BASE`) and its two 3 s demo dances in ``root/dances``."""
    from hhtsim.io.bvh import write_bvh
    from hhtsim.motion.demo import demo_motion

    root = Path(root)
    (root / "dances").mkdir(parents=True, exist_ok=True)
    write_bvh(demo_motion(DEMO_SECONDS, seed=1, fps=DEMO_FPS), root / "dances" / "steps.bvh")
    write_bvh(demo_motion(DEMO_SECONDS, seed=2, bpm=100.0, fps=DEMO_FPS), root / "dances" / "arms.bvh")
    (root / "base.toml").write_text(DEMO_BASE)
    return root / "base.toml"


if __name__ == "__main__":
    from hhtsim.batch.runner import run_batch
    from hhtsim.batch.stages import BatchSettings

    out, n = sys.argv[1], int(sys.argv[2])
    outcome = run_batch(jobs(out, [f"s{i:02d}" for i in range(n)]), BatchSettings(), out,
                        pipeline=PIPELINE, workers=2, write_report=False)
    print(f"rows={len(outcome.rows)} interrupted={outcome.interrupted}", flush=True)
    sys.exit(130 if outcome.interrupted else outcome.exit_status)
