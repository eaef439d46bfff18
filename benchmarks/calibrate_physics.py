"""Calibrate the physics gate on the unedited real clips of ../shared/data.

Prints, for every BVH file (rest frame dropped; humanoid as ``hhtsim check FILE`` picks it: the
shipped ``models/`` humanoid of that skeleton, else one fitted to the clip),
the summary metrics normalised to a 1.70 m figure at 30 fps (lengths x 1.70 / height, PFC x
its square, skating per frame x fps / 30),
then the largest value of each over all clips and the limit that leaves a margin above it
(x 1.25, rounded up to two significant digits): the defaults of
``hhtsim.physics.thresholds.Thresholds``. Run: ``.venv/bin/python benchmarks/calibrate_physics.py``
(``--markdown`` for the README table).
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

import hhtsim
from hhtsim.physics import check_motion
from hhtsim.physics.check import humanoid_for
from hhtsim.physics.thresholds import FPS_SCALING, LIMIT_KEYS, SCALING, Thresholds

DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"
SHOW = {
    "skating_mm_per_contact_frame": "skate mm/fr", "skate_ratio": "skate ratio",
    "ground_penetration_max_mm": "pen max mm", "ground_penetration_mean_mm": "pen mean mm",
    "floating_mean_mm": "float mm", "self_penetration_max_mm": "self max mm",
    "self_penetration_frame_ratio": "self frames", "pfc": "PFC",
    "root_residual_bw_p95": "resid p95 BW", "support_violation_ratio": "cone viol.",
}


def _model_name(body) -> str:
    from hhtsim.physics.mjcf import find_model

    path = find_model(body.skeleton)
    return path.stem if path is not None else "fitted"


def round_up(x: float) -> float:
    if x <= 0:
        return 0.0
    e = math.floor(math.log10(x)) - 1
    return math.ceil(x / 10**e) * 10**e


def main(argv) -> int:
    data = Path(argv[argv.index("--data") + 1]) if "--data" in argv else DATA
    md = "--markdown" in argv
    files = sorted(data.rglob("*.bvh"))
    if not files:
        print(f"no BVH files under {data}")
        return 1
    th = Thresholds()
    rows = []
    for path in files:
        t0 = time.perf_counter()
        motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
        body = humanoid_for(motion)
        rep = check_motion(motion, body, th, progress=False)
        s = rep.summary
        k = 1.70 / body.height_m
        rate = motion.fps / th.reference_fps
        norm = {key: s[key] * k ** SCALING[key] * rate ** -FPS_SCALING.get(key, 0) for key in LIMIT_KEYS}
        rows.append((path.relative_to(data).as_posix(), body, s, norm, rep, time.perf_counter() - t0))
    keys = list(LIMIT_KEYS)
    head = ["clip", "fps", "s", "height m", "mass kg", "model"] + [SHOW[k] for k in keys] + ["penalty", "verdict"]
    sep = " | " if md else "  "
    if md:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
    else:
        print(sep.join(head))
    for name, body, s, norm, rep, dt in rows:
        cells = [name, f"{s['n_frames'] / s['duration_s']:.0f}", f"{s['duration_s']:.1f}",
                 f"{body.height_m:.2f}", f"{body.mass_kg:.0f}", _model_name(body)]
        cells += [f"{norm[k]:.3g}" for k in keys] + [f"{rep.penalty:.2f}", rep.verdict]
        print(("| " + " | ".join(cells) + " |") if md else sep.join(cells))
    maxima = {k: max(r[3][k] for r in rows) for k in keys}
    limits = {k: round_up(1.25 * v) for k, v in maxima.items()}
    cells = ["**max**" if md else "max", "", "", "", "", ""] + [f"{maxima[k]:.3g}" for k in keys] + ["", ""]
    print(("| " + " | ".join(cells) + " |") if md else sep.join(cells))
    cells = ["**limit**" if md else "limit", "", "", "", "", ""] + [f"{limits[k]:g}" for k in keys] + ["", ""]
    print(("| " + " | ".join(cells) + " |") if md else sep.join(cells))
    print()
    print("suggested defaults (1.70 m figure):")
    for k in keys:
        print(f"    {LIMIT_KEYS[k]}: float = {limits[k]:g}   # now {getattr(th, LIMIT_KEYS[k]):g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
