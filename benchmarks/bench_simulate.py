"""Speed of the physics simulation (``hhtsim.physics.simulate``) on every rig of ../shared/data.

For each rig, the first 20 s of a clip (after a detected rest frame): the seconds to build the
simulation model, and the seconds of compute per second of motion of ``simulate`` (reference
states, contact-distributed inverse dynamics, 2 ms implicitfast steps with the PD + residual
controller in Python, the per-frame figures). One core (MuJoCo runs single-threaded): the
figure is the process's CPU time (``time.process_time``), which other work on a shared machine
does not inflate the way it inflates the wall time (printed beside it). Best of 2 runs after a
warm-up. Target: <= 0.1 s per s (10x real time) on the Perfume rig.
Run: ``PYTHONPATH=. .venv/bin/python benchmarks/bench_simulate.py [--seconds S]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from hhtsim.io.bvh import read_bvh
from hhtsim.motion.demo import demo_motion
from hhtsim.motion.ops import drop_rest_frame
from hhtsim.physics.simmodel import build_sim_model
from hhtsim.physics.simulate import simulate

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
RIGS = {
    "Perfume (23 joints)": "perfume/aachan.bvh",
    "CMU salsa (43 joints)": "cmu/60_01_scaled.bvh",
    "iClone (100 joints)": "cmu/005_02.bvh",
    "Bandai (22 joints)": "bandai/dataset-1_dance-short_normal_001.bvh",
    "CMU 131 (31 joints)": "cmu/131_01.bvh",
    "demo (21 joints)": None,
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    args = ap.parse_args()
    print(f"{'rig':24s} {'motion s':>8s} {'build s':>8s} {'CPU s / motion s':>17s} {'x real time':>12s} "
          f"{'wall s / motion s':>18s}")
    for label, rel in RIGS.items():
        if rel is None:
            m = demo_motion(args.seconds)
        else:
            if not (DATA / rel).is_file():
                print(f"{label:24s} skipped: {DATA / rel} not found")
                continue
            m = drop_rest_frame(read_bvh(DATA / rel))
        m = m.with_values(m.values[: int(args.seconds * m.fps)])
        t0 = time.perf_counter()
        sim = build_sim_model(m)
        build_s = time.perf_counter() - t0
        short = m.with_values(m.values[: min(m.n_frames, int(m.fps))])
        simulate(short, sim, progress=False)  # warm-up (imports, first compile)
        cpu, wall = min(_timed(m, sim) for _ in range(2))
        per = cpu / m.duration_s
        print(f"{label:24s} {m.duration_s:8.1f} {build_s:8.2f} {per:17.3f} {1 / per:12.1f} "
              f"{wall / m.duration_s:18.3f}")


def _timed(m, sim) -> tuple[float, float]:
    t0, w0 = time.process_time(), time.perf_counter()
    simulate(m, sim, progress=False)
    return time.process_time() - t0, time.perf_counter() - w0


if __name__ == "__main__":
    main()
