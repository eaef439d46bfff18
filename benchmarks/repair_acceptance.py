"""Issue 18's acceptance figures of ``hhtsim repair`` on clean shared clips with injected artefacts.

For each clip (rest frame dropped; humanoid built with the clip as reference) and each artefact
(root drift of 2, 4 and 8 mm per frame at 30 fps while a foot is down, :func:`drift_root`; the
body lowered by 2 and 5 cm, :func:`shift_floor`; with ``--jitter`` also the legs jittered by 2
and 4 degrees at 5 Hz, :func:`leg_jitter`, which only holding the plants could undo), the damaged motion is repaired with the clean
clip as its source (``repair(..., sources=[clean])``: only what the damaged motion gets wrong
over the dance is treated) and the output motion (forward kinematics of its BVH values) is
measured:

* ``gate``: the repaired motion passes the gate's foot metrics (no failure among
  :data:`~hhtsim.physics.repair.FOOT_METRIC_PREFIXES` of the after-check, relative to the
  source); ``before`` says whether the damaged one failed them;
* ``acc x`` and ``knee x``: peak (99.9th percentile) joint acceleration and knee angular speed,
  repaired over damaged (:func:`~hhtsim.physics.change.motion_change`); target <= 1.2;
* ``bone mm``: the largest change of any bone's length over the frames;
* ``turn deg/f``: the largest change of a foot's world orientation between two consecutive
  frames in which it stands flat in contact (a plant), measured on the output's own check
  (:func:`hhtsim.physics.cleanup.plant_turns`: heel and toes level within the contact height,
  not the repair's labels); target <= 0.2; ``plant %``: the share of the contact steps that are
  plants (the rest roll about heel or toes: heel strike, toe-off), ``contact p95 deg/f``: the
  95th percentile of the change per frame over all contact steps, the rolls included;
* ``root cm``: the distance of the repaired root's last-frame position from the clean clip's;
  target <= 5.

Last, the clean clip repaired with itself as source: its largest joint displacement (mm; target
<= 1). Run: ``PYTHONPATH=. .venv/bin/python benchmarks/repair_acceptance.py [--quick]
[--markdown] [--without-sources]``; ``--quick`` runs one walk, drift 4 mm and lowering 5 cm (and jitter 4 degrees);
``--markdown`` prints each clip's worst figures over its artefacts; ``--without-sources``
repairs as ``hhtsim repair`` does without ``--source`` (the absolute gate; the clip's own foot
sliding is then cleaned up too, which moves the body off the clean clip's path).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

import hhtsim
from hhtsim.physics import build_model
from hhtsim.physics.artefacts import drift_root, leg_jitter, shift_floor
from hhtsim.physics.change import joint_world_positions
from hhtsim.physics.repair import FOOT_METRIC_PREFIXES, repair

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
CLIPS = ("data/bandai/dataset-1_walk_normal_001.bvh", "corpus/bandai1/walk_sad.bvh",
         "corpus/cmu_salsa/60_02_scaled.bvh", "corpus/cmu_modern/005_01.bvh")
MAX_S = 20.0  # long clips are cut to this many seconds (the figures are per frame)
DRIFTS_MM = (2.0, 4.0, 8.0)
LOWER_CM = (2.0, 5.0)
JITTER_DEG = (2.0, 4.0)  # leg rotations at 5 Hz: feet that slide and turn, which only the plant holds fix


def foot_failures(report) -> list[str]:
    return [f["metric"] for f in report.failures if f["metric"].startswith(FOOT_METRIC_PREFIXES)]


def bone_error_mm(a, b) -> float:
    """Largest change of a bone length (joint to parent, world metres; not the moving roots,
    whose translation is the body's) between motions a and b, mm."""
    sk = a.skeleton
    pa, pb = joint_world_positions(a)[1], joint_world_positions(b)[1]
    kids = [j for j in range(sk.n_joints) if sk.parents[j] >= 0 and j not in sk.moving_roots]
    par = [int(sk.parents[j]) for j in kids]
    la = np.linalg.norm(pa[:, kids] - pa[:, par], axis=2)
    lb = np.linalg.norm(pb[:, kids] - pb[:, par], axis=2)
    return float(np.abs(la - lb).max() * 1000.0)


def plant_turns(info) -> tuple[float, float, float]:
    """Of the repaired motion, measured on its own check (``info["plant_turns"]["after"]``,
    :func:`hhtsim.physics.cleanup.plant_turns`): the largest turn (deg) of a foot between two
    frames in which it stands flat on the floor in contact (a plant), the share of the contact
    steps that are plants (the rest roll: heel strike, toe-off), the 95th percentile of the
    turn per step over all contact steps (the rolls included) and the share (%) of the plant
    steps that turn more than 0.2 degrees."""
    after = info["plant_turns"]["after"].values()
    worst = max((f["plant_turn_max_deg"] or 0.0) for f in after) if after else 0.0
    plants = sum(f["plant_steps"] for f in after)
    contacts = sum(f["contact_steps"] for f in after)
    p95 = max((f["contact_turn_p95_deg"] or 0.0) for f in after) if after else 0.0
    over = sum(f["plant_steps_over_0_2_deg"] for f in after)
    return worst, 100.0 * plants / max(contacts, 1), p95, 100.0 * over / max(plants, 1)


def root_error_cm(fixed, clean) -> float:
    root = clean.skeleton.moving_roots[-1]
    pf, pc = joint_world_positions(fixed)[1], joint_world_positions(clean)[1]
    return float(np.linalg.norm(pf[-1, root] - pc[-1, root]) * 100.0)


def run(clean, body, damaged, label: str, with_source: bool = True) -> dict:
    t0 = time.perf_counter()
    fixed, info = repair(damaged, body, sources=[clean] if with_source else None, progress=False,
                         dynamics=False)
    s = info["smoothness"]
    failed = foot_failures(info["before_report"])
    return {
        "artefact": label, "before": f"fail {len(failed)}" if failed else "pass",
        "gate": "fail: " + ",".join(foot_failures(info["report"])) if foot_failures(info["report"]) else "pass",
        "acc": s["acceleration_m_s2"]["ratio"], "knee": s["knee_speed_deg_s"]["ratio"],
        "bone": bone_error_mm(damaged, fixed),
        **dict(zip(("turn", "locked", "turn95", "over"), plant_turns(info))),
        "root": root_error_cm(fixed, clean), "s": time.perf_counter() - t0,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one walk, drift 4 mm, lowering 5 cm (with --jitter: 4 degrees)")
    ap.add_argument("--markdown", action="store_true",
                    help="print a Markdown table of each clip's worst figures (for the README)")
    ap.add_argument("--without-sources", action="store_true",
                    help="repair without the clean clip as source (the gate then is the absolute one)")
    ap.add_argument("--jitter", action="store_true",
                    help="also the legs jittered by 2 and 4 degrees (beyond issue 18's artefacts: "
                         "only the plant holds can undo it)")
    ap.add_argument("--clips", nargs="+", metavar="REL.bvh", default=None,
                    help="other clips (paths under ../shared, or absolute) instead of the four "
                         "developed on, e.g. a held-out set")
    args = ap.parse_args(argv)
    clips = args.clips or (CLIPS[:1] if args.quick else CLIPS)
    drifts, lowers, jitters = ((4.0,), (5.0,), (4.0,)) if args.quick else (DRIFTS_MM, LOWER_CM, JITTER_DEG)
    jitters = jitters if args.jitter else ()
    rows, clean_rows = [], []
    for rel in clips:
        path = SHARED / rel
        if not path.is_file():
            print(f"{path} not found: the benchmark needs the shared data; skipped")
            continue
        clean = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
        n = min(clean.n_frames, int(MAX_S * clean.fps))
        clean = clean.with_values(clean.values[:n])
        body = build_model(clean.skeleton, reference=clean)
        clean = clean.replace(skeleton=body.skeleton)
        name = Path(rel).stem
        src = not args.without_sources
        for mm in drifts:
            rows.append({"clip": name, **run(clean, body, drift_root(clean, mm, humanoid=body),
                                             f"drift {mm:g} mm/f", src)})
        for cm in lowers:
            rows.append({"clip": name, **run(clean, body, shift_floor(clean, -cm / 100.0),
                                             f"lowered {cm:g} cm", src)})
        for deg in jitters:
            rows.append({"clip": name, **run(clean, body, leg_jitter(clean, deg), f"jitter {deg:g} deg", src)})
        fixed, _info = repair(clean, body, sources=[clean] if src else None, progress=False, dynamics=False)
        moved = np.linalg.norm(joint_world_positions(fixed)[1] - joint_world_positions(clean)[1], axis=2)
        clean_rows.append((name, n, float(moved.max() * 1000.0)))
    if not rows:
        return 0
    head = ("clip", "artefact", "before", "gate", "acc x", "knee x", "bone mm", "turn deg/f", "> 0.2 %", "plant %",
            "contact p95 deg/f", "root cm", "s")
    table = [(r["clip"], r["artefact"], r["before"], r["gate"], f"{r['acc']:.2f}", f"{r['knee']:.2f}",
              f"{r['bone']:.1e}", f"{r['turn']:.3f}", f"{r['over']:.1f}", f"{r['locked']:.0f}", f"{r['turn95']:.2f}",
              f"{r['root']:.1f}", f"{r['s']:.0f}") for r in rows]
    if args.markdown:  # per clip the worst over its artefacts
        print("| clip | gate passes | acc x | knee x | bone mm | turn deg/f (> 0.2: % of plant steps) | plant % | root cm | clean mm |")
        print("|---|---|---|---|---|---|---|---|---|")
        for name, n, mm in clean_rows:
            rs = [r for r in rows if r["clip"] == name]
            fails = sorted({m for r in rs if r["gate"] != "pass" for m in r["gate"][6:].split(",")})
            gate = f"{sum(r['gate'] == 'pass' for r in rs)}/{len(rs)}" + (f" ({', '.join(fails)})" if fails else "")
            print(f"| {name} | {gate} | {max(r['acc'] for r in rs):.2f} | {max(r['knee'] for r in rs):.2f} | "
                  f"{max(r['bone'] for r in rs):.0e} | {max(r['turn'] for r in rs):.3f} "
                  f"({max(r['over'] for r in rs):.1f}) | "
                  f"{min(r['locked'] for r in rs):.0f} | {max(r['root'] for r in rs):.1f} | {mm:.2g} |")
    else:
        widths = [max(len(h), *(len(t[i]) for t in table)) for i, h in enumerate(head)]
        print("  ".join(h.ljust(w) for h, w in zip(head, widths)))
        for t in table:
            print("  ".join(c.ljust(w) for c, w in zip(t, widths)))
    print()
    for name, n, mm in clean_rows:
        how = "without sources" if args.without_sources else "with itself as source"
        print(f"clean {name} ({n} frames) repaired {how}: joints moved {mm:.3g} mm at most")
    return 0


if __name__ == "__main__":
    sys.exit(main())
