"""Acceptance figures of the physics simulation on clean capture and injected artefacts.

Clean clips: every BVH of ../shared/data and a sample of ../shared/corpus (all 89 without
``--quick``), the first ``--seconds`` of each after a detected rest frame. Each is performed
on its simulation model (built by ``build_sim_model`` from the clip: the body the physics
check judges it on) with the root residual. Printed: the share performed (the simulation
completes and the global MPJPE median stays under :data:`PERFORMED_MM`), the median of the
clips' global MPJPE medians, and the residual force RMS in % of body weight (median and
share of clips at most 10 %). Artefacts (``hhtsim.physics.artefacts``: lowered 5 cm, a root
drift of 8 mm per frame at 30 fps, 4-degree leg jitter) are injected into ``--artefact-clips``
clips and simulated on the clean clip's model; printed: the ratio of the residual RMS and of
the MPJPE median to the clean clip's, and whether the larger ratio is >= 2. Figures are
printed for all clips, for the calibration set (the data clips and the quick corpus sample,
on which the controller's constants were chosen) and for the held-out rest of the corpus.

Run: ``PYTHONPATH=. .venv/bin/python benchmarks/simulate_acceptance.py [--quick]``.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from hhtsim.errors import HHTSimError
from hhtsim.io.bvh import read_bvh
from hhtsim.motion.ops import drop_rest_frame
from hhtsim.physics.artefacts import drift_root, leg_jitter, shift_floor
from hhtsim.physics.simmodel import build_sim_model
from hhtsim.physics.simreport import PERFORMED_MM, mpjpe_mm
from hhtsim.physics.simulate import simulate

SHARED = Path(__file__).resolve().parents[1].parent / "shared"
ARTEFACTS = {
    "lowered 5 cm": lambda m: shift_floor(m, -0.05),
    "drift 8 mm/frame": lambda m: drift_root(m, 8.0),
    "leg jitter 4 deg": lambda m: leg_jitter(m, 4.0),
}


def _figures(m, sim):
    r = simulate(m, sim, progress=False)
    g, _ = mpjpe_mm(m, r.motion, sim.segments)
    res = np.linalg.norm(r.residual_force_n, axis=1) / r.body_weight_n * 100
    tq = np.linalg.norm(r.residual_torque_nm, axis=1) / (r.body_weight_n * sim.height_m) * 100
    return float(np.median(g)), float(np.sqrt(np.mean(res ** 2))), float(np.sqrt(np.mean(tq ** 2)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="12 corpus clips, 8 s each, 4 artefact clips")
    ap.add_argument("--seconds", type=float, default=None, help="seconds of each clip (default 20, quick 8)")
    ap.add_argument("--artefact-clips", type=int, default=None, help="clips to inject into (default 8, quick 4)")
    args = ap.parse_args()
    seconds = args.seconds or (8.0 if args.quick else 20.0)
    n_art = args.artefact_clips or (4 if args.quick else 8)
    files = sorted((SHARED / "data").rglob("*.bvh"))
    corpus = sorted((SHARED / "corpus").rglob("*.bvh"))
    # the calibration set (the clips the controller's constants were tuned on): the data clips
    # and the quick corpus sample; the other corpus clips are held out
    calibration = set(files + corpus[:: max(1, len(corpus) // 12)][:12])
    if args.quick:
        corpus = corpus[:: max(1, len(corpus) // 12)][:12]
    files += [c for c in corpus if c not in files]
    if not files:
        raise SystemExit(f"no clips under {SHARED}")
    rows = []
    t0 = time.perf_counter()
    for f in files:
        name = f.relative_to(SHARED).as_posix()
        try:
            m = drop_rest_frame(read_bvh(f))
            m = m.with_values(m.values[: int(seconds * m.fps)])
            sim = build_sim_model(m)
            mp, res, tq = _figures(m, sim)
            ok = mp <= PERFORMED_MM
        except HHTSimError as exc:
            print(f"{name:60s} not performed: {exc}")
            rows.append((name, None, None, False, None, None, f in calibration, None))
            continue
        print(f"{name:60s} MPJPE {mp:6.1f} mm  residual RMS {res:6.1f} % BW  torque {tq:5.1f} % BW x H  "
              f"{'ok' if ok else 'NOT performed'}", flush=True)
        rows.append((name, mp, res, ok, m, sim, f in calibration, tq))
    done = [r for r in rows if r[1] is not None]
    for label, part in (("all", rows), ("calibration", [r for r in rows if r[6]]),
                        ("held out", [r for r in rows if not r[6]])):
        ok = [r for r in part if r[1] is not None]
        if not ok:
            continue
        mps = np.array([r[1] for r in ok])
        ress = np.array([r[2] for r in ok])
        tqs = np.array([r[7] for r in ok])
        print(f"\n{label}: clean clips {len(part)}; performed with the residual: {sum(r[3] for r in part)} "
              f"({100 * sum(r[3] for r in part) / len(part):.1f} %)")
        print(f"  global MPJPE: median of clip medians {np.median(mps):.1f} mm (target <= 40)")
        print(f"  residual force RMS: median {np.median(ress):.1f} % BW (target <= 10), clips <= 10 %: "
              f"{int((ress <= 10).sum())} of {len(ress)}; residual torque RMS median "
              f"{np.median(tqs):.1f} % BW x H")
    picks = [done[i] for i in np.linspace(0, len(done) - 1, min(n_art, len(done))).astype(int)]
    detected = total = 0
    print("\nartefacts (ratio to the clean clip: residual RMS, MPJPE median)")
    for name, mp, res, _, m, sim, _, _ in picks:
        for label, make in ARTEFACTS.items():
            try:
                mp_a, res_a, _ = _figures(make(m), sim)
            except HHTSimError as exc:
                print(f"  {name:52s} {label:18s} failed: {exc}")
                continue
            ratio = max(res_a / res, mp_a / mp)
            total += 1
            detected += ratio >= 2
            print(f"  {name:52s} {label:18s} residual x{res_a / res:5.2f}  MPJPE x{mp_a / mp:5.2f}  "
                  f"{'detected' if ratio >= 2 else 'missed'}", flush=True)
    print(f"artefacts raising the residual or the tracking error >= 2x: {detected} of {total}")
    print(f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
