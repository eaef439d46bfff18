"""Physics speed on aachan.bvh (2819 frames after the rest frame, 40 fps, 23 joints).

Prints frames per second of: the replay (qpos, mj_kinematics + mj_collision every frame) plus
every metric; the mj_inverse pass (ball-joint twin, filtered finite differences, contacts
disabled); the whole check_motion; and the repair. The humanoid is built once beforehand (its
build time is printed too). Best of 3 runs after a warm-up. Target: >= 5,000 frames/s for
replay + metrics. Run: ``.venv/bin/python benchmarks/bench_physics.py``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import hhtsim
from hhtsim.physics import build_model, check_motion
from hhtsim.physics.dynamics import root_wrench
from hhtsim.physics.metrics import measure
from hhtsim.physics.repair import repair
from hhtsim.physics.replay import replay
from hhtsim.physics.thresholds import Thresholds

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


def best(fn, n=3):
    fn()  # warm-up
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> int:
    path = DATA / "perfume" / "aachan.bvh"
    if not path.is_file():
        print(f"{path} not found: the benchmark needs the shared data")
        return 0
    motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
    T = motion.n_frames
    t0 = time.perf_counter()
    body = build_model(motion.skeleton, reference=motion)
    body.model()
    print(f"aachan.bvh: {T} frames, {motion.skeleton.n_joints} joints; humanoid built in "
          f"{time.perf_counter() - t0:.2f} s ({body.model().ngeom - 1} geoms, {body.mass_kg:.1f} kg)")
    th = Thresholds()

    def replay_metrics():
        measure(replay(motion, body, progress=False), body, th)

    t_rm = best(replay_metrics)
    t_rep = best(lambda: replay(motion, body, progress=False))
    t_inv = best(lambda: root_wrench(motion, body, progress=False))
    t_all = best(lambda: check_motion(motion, body, th, progress=False))
    print(f"replay + all metrics       {T / t_rm:8.0f} frames/s  ({t_rm * 1000:.0f} ms; replay alone "
          f"{T / t_rep:.0f} frames/s)")
    print(f"mj_inverse pass            {T / t_inv:8.0f} frames/s  ({t_inv * 1000:.0f} ms)")
    print(f"check_motion (all of it)   {T / t_all:8.0f} frames/s  ({t_all * 1000:.0f} ms)")
    t0 = time.perf_counter()
    _, info = repair(motion, body, th, progress=False)
    t_fix = time.perf_counter() - t0
    print(f"repair                     {T / t_fix:8.0f} frames/s  ({t_fix:.1f} s; {info['plants']} plants, "
          f"{info['self_frames_fixed']} frames of self-penetration)")
    print(f"target >= 5000 frames/s for replay + metrics: {'met' if T / t_rm >= 5000 else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
