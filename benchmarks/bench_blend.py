"""Speed of ``hhtsim blend`` on the paper's Fig. 2 scenario (prints figures; not a test).

``scenarios/perfume_upper_on_salsa_steps.toml`` on the shared data (Perfume upper-body IMFs on
the CMU salsa steps: 10 s at 40 fps, retargeted, beat-aligned, one joint NA-MEMD of both
dances):

1. uncached: ``hhtsim blend`` in a fresh process with an empty cache folder (everything:
   start-up, reading, beat tracking, retargeting, decomposition, operations, fidelity, writing);
2. cached: the same command again in a fresh process, the decomposition now read from the
   cache;
3. the stage times of each run, as ``blend.json`` records them.

With ``--other-rigs`` the data root is a temporary folder that saves other real rigs under
the scenario's names (Bandai's dance as ``perfume/aachan.bvh``, iClone CC_Base's 100-joint
``005_02`` as ``cmu/60_01_scaled.bvh``, symlinks into the shared data): the speed on a large rig,
whose barely moving joints are carried in the trend instead of being sifted.

Wall times include the Python start-up and imports of each process. Usage:
``python benchmarks/bench_blend.py [SCENARIO.toml] [--other-rigs]``.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(os.environ.get("HHTSIM_SHARED_DATA", ROOT.parent / "shared" / "data"))
SCENARIO = ROOT / "scenarios" / "perfume_upper_on_salsa_steps.toml"
#: --other-rigs: name in the data root -> the shared file saved under it
OTHER_RIGS = {"perfume/aachan.bvh": "bandai/dataset-1_dance-short_normal_001.bvh",
              "cmu/60_01_scaled.bvh": "cmu/005_02.bvh"}


def _other_rigs_root(folder: Path) -> Path:
    for name, src in OTHER_RIGS.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).symlink_to(DATA / src)
    return folder


def _run(scenario: Path, out: Path, cache: Path, data: Path) -> tuple[float, dict]:
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "hhtsim", "blend", str(scenario), "--data", str(data), "-o", str(out),
         "--cache", str(cache), "-q"],
        capture_output=True, text=True, cwd=ROOT, check=False,
    )
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.exit(f"hhtsim blend failed ({proc.returncode}): {proc.stderr.strip()}")
    return wall, json.loads((out / "blend.json").read_text())


def main() -> None:
    args = [a for a in sys.argv[1:] if a != "--other-rigs"]
    other = "--other-rigs" in sys.argv[1:]
    scenario = Path(args[0]) if args else SCENARIO
    if not DATA.is_dir():
        sys.exit(f"shared data not found at {DATA} (set HHTSIM_SHARED_DATA)")
    print(f"scenario: {scenario.relative_to(ROOT) if scenario.is_relative_to(ROOT) else scenario}")
    print(f"machine: {os.cpu_count()} cores, python {sys.version.split()[0]}")
    with tempfile.TemporaryDirectory() as tmp:
        cache = Path(tmp) / "cache"
        data = _other_rigs_root(Path(tmp) / "data") if other else DATA
        if other:
            print("data: " + ", ".join(f"{src} as {name}" for name, src in OTHER_RIGS.items()))
        rows = []
        for label in ("uncached", "cached"):
            wall, rep = _run(scenario, Path(tmp) / label, cache, data)
            rows.append((label, wall, rep))
        out = rows[0][2]["output"]
        dec = rows[0][2]["decomposition"]
        n_ch = len(dec["channels"]) * len(dec["n_imfs"])
        sifted = (len(dec["channels"]) - len(dec.get("trend_only_channels", []))) * len(dec["n_imfs"])
        print(f"blend: {out['n_frames']} frames at {out['fps']:g} fps on the {out['skeleton']} skeleton "
              f"({out['joints']} joints); {dec['method']} ({dec['mode']}) of {n_ch} channels ({sifted} sifted, "
              f"the rest still: trend only), IMFs {dec['n_imfs']}")
        for label, wall, rep in rows:
            c = rep["decomposition"]["cache"]
            t = rep["timings_s"]
            stages = ", ".join(f"{k[:-2]} {v:.2f}" for k, v in t.items() if k != "total_s")
            print(f"{label:>9}: {wall:6.2f} s wall (process)  run_blend {t['total_s']:.2f} s  "
                  f"[cache hits {c['hits']}, misses {c['misses']}]  stages (s): {stages}")
        print(f"speed-up of the cached run: {rows[0][1] / rows[1][1]:.2f}x "
              f"(decomposition {rows[0][2]['timings_s']['decompose_s']:.2f} s -> "
              f"{rows[1][2]['timings_s']['decompose_s']:.3f} s)")


if __name__ == "__main__":
    main()
