"""Calibrate the simulation group of the quality report (``check --simulate``) on clean capture.

Every clip of ../shared/data and ../shared/corpus (101 clean clips; the first ``--seconds``
after a detected rest frame) is performed as ``hhtsim check FILE --simulate`` performs it: on
the simulation model built from the clip on the check's body (``build_sim_model(motion,
humanoid=humanoid_for(motion), floor=GATE_FLOOR)``: the body's own floor, so that a clip lowered
or raised as a whole must be held up or down by the residual), residual on. Its gated figures
(:func:`hhtsim.physics.simgate.simulation_metrics`) are collected. A quarter of the corpus
clips are held out by the rule of ``benchmarks/calibrate_physics.py`` (sha256 of the file,
first 8 hex digits, modulo 4 == 0); on the rest each limit is the 99th percentile of the
values times 1.2, rounded up to two significant digits, pooled and per rig family where a
family needs a looser or allows a tighter one (``calibrate_physics.calibrate``: the kinematic
gate's rule). Printed:
the limits, the false alarms (a clip fails when any figure is over its limit) in sample and
held out, and the detection of artefacts (lowered 5 cm, root drift 8 mm/frame, 4-degree leg
jitter; ``hhtsim.physics.artefacts``) injected into ``--artefact-clips`` clips spread over
the list, each performed as the check would perform the artefacted file (its own model), by
the absolute limits and by the relative gate with the clean clip as the source
(``check --simulate --source``: twice the source's figure plus an allowance).

Run: ``PYTHONPATH=. .venv/bin/python benchmarks/calibrate_simulation.py [--quick] [--save FILE]``.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from hhtsim.errors import HHTSimError
from hhtsim.io.bvh import read_bvh
from hhtsim.motion.ops import drop_rest_frame
from hhtsim.physics.artefacts import drift_root, leg_jitter, shift_floor
from hhtsim.physics.check import humanoid_for
from hhtsim.motion.groups import detect_naming
from hhtsim.physics.simgate import (GATE_FLOOR, SIMULATION_FAMILY_LIMITS, SIMULATION_LIMITS,
                                    relative_limits, simulation_failures, simulation_metrics)
from hhtsim.physics.simmodel import build_sim_model
from hhtsim.physics.simreport import simulation_report, simulation_summary
from hhtsim.physics.simulate import simulate

sys.path.insert(0, str(Path(__file__).resolve().parent))
from calibrate_physics import calibrate, held_out  # noqa: E402

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
ARTEFACTS = {
    "lowered 5 cm": lambda m: shift_floor(m, -0.05),
    "drift 8 mm/frame": lambda m: drift_root(m, 8.0),
    "leg jitter 4 deg": lambda m: leg_jitter(m, 4.0),
}


def figures(motion, floor: str = GATE_FLOOR) -> dict:
    """The simulation group's gated figures of ``motion``, performed as ``check --simulate`` does."""
    body = humanoid_for(motion)
    sim = build_sim_model(motion, humanoid=body, floor=floor)
    rep = simulation_report(motion, simulate(motion, sim, progress=False))
    return simulation_metrics(simulation_summary(rep))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--quick", action="store_true", help="every 4th clip, 8 s each, 4 artefact clips")
    ap.add_argument("--artefact-clips", type=int, default=None, help="default 12 (quick 4)")
    ap.add_argument("--save", metavar="FILE.json", default=None, help="write the per-clip figures")
    ap.add_argument("--floor", choices=("model", "clip"), default=GATE_FLOOR,
                    help=f"the simulation's floor (build_sim_model; default the gate's, {GATE_FLOOR!r})")
    args = ap.parse_args()
    seconds = 8.0 if args.quick else args.seconds
    n_art = args.artefact_clips or (4 if args.quick else 12)
    files = sorted((SHARED / "data").rglob("*.bvh")) + sorted((SHARED / "corpus").rglob("*.bvh"))
    if args.quick:
        files = files[::4]
    if not files:
        raise SystemExit(f"no clips under {SHARED}")
    t0 = time.perf_counter()
    rows, clips = [], []
    for f in files:
        name = f.relative_to(SHARED).as_posix()
        m = drop_rest_frame(read_bvh(f))
        m = m.with_values(m.values[: int(seconds * m.fps)])
        out = name.startswith("corpus/") and held_out(f)
        try:
            v = figures(m, args.floor)
        except HHTSimError as exc:
            print(f"{name:58s} not simulated: {exc}")
            continue
        rows.append({"clip": name, "held_out": out, "values": v,
                     "family": detect_naming(m.skeleton) or "other"})
        clips.append(m)
        print(f"{name:58s} {'held out' if out else 'calib.  '} " +
              "  ".join(f"{k} {x:6.1f}" for k, x in v.items()), flush=True)
    keys = list(SIMULATION_LIMITS)
    calib = [r for r in rows if not r["held_out"]]
    pooled, families = calibrate(calib, keys)

    def limits_of(row):
        return {**pooled, **families.get(row["family"], {})}

    print("\nlimits (calibration clips: 99th percentile x 1.2, rounded up; the kinematic gate's "
          "family rule):")
    for k in keys:
        print(f"  {k:34s} {pooled[k]:8.4g}   (shipped: {SIMULATION_LIMITS[k]:.4g})")
    for fam, lim in families.items():
        shipped = SIMULATION_FAMILY_LIMITS.get(fam, {})
        print(f"  family {fam}: " + ", ".join(f"{k} {v:.4g} (shipped: {shipped.get(k, 'none')})"
                                              for k, v in lim.items()))
    for label, part in (("in sample", calib), ("held out", [r for r in rows if r["held_out"]])):
        fails = [r for r in part if simulation_failures(r["values"], limits_of(r))]
        print(f"false alarms {label}: {len(fails)} of {len(part)}" +
              (" (" + ", ".join(r["clip"] for r in fails) + ")" if fails else ""))
    picks = np.linspace(0, len(rows) - 1, min(n_art, len(rows))).astype(int)
    found = {k: [0, 0, 0] for k in ARTEFACTS}
    print("\nartefacts (each performed on its own model, as the check performs a file; absolute "
          "gate, and relative to the clean clip as its --source):")
    for i in picks:
        for label, make in ARTEFACTS.items():
            try:
                v = figures(make(clips[i]), args.floor)
            except HHTSimError as exc:
                print(f"  {rows[i]['clip']:52s} {label:18s} failed: {exc}")
                continue
            hit = bool(simulation_failures(v, limits_of(rows[i])))
            rel = bool(simulation_failures(v, relative_limits([rows[i]["values"]])))
            found[label][0] += hit
            found[label][1] += rel
            found[label][2] += 1
            print(f"  {rows[i]['clip']:52s} {label:18s} " +
                  "  ".join(f"{k} {x:6.1f}" for k, x in v.items()) +
                  f"  absolute {'detected' if hit else 'missed'}, relative {'detected' if rel else 'missed'}",
                  flush=True)
    for label, (hit, rel, n) in found.items():
        print(f"detected {label}: absolute {hit} of {n}, relative {rel} of {n}")
    print("relative gate false alarms (a clean clip as its own source; the simulation is "
          "deterministic, so each figure equals its source's): 0 of", len(rows))
    if args.save:
        Path(args.save).write_text(json.dumps({"limits": pooled, "family_limits": families, "rows": rows},
                                              indent=1, allow_nan=False))
    print(f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
