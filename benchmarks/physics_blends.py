"""Where the blends of the shipped scenarios sit against their source clips, and what repair
does to them (issue 8's acceptance on the paper blends).

For each ``scenarios/*.toml``: the blend (``run_blend``, decompositions cached) and each
aligned source clip are checked on one humanoid fitted to the base dance's unedited clip, with
the scenario's ``[check]`` thresholds; the blend is repaired. Printed per scenario: the gated
metrics of the sources, the blend and the repaired blend; skating (total) and self-penetration
depth (max) reduction; the upper-body change (RMS of the joint-angle changes, degrees). The
paper blends must reach skating -80 %, self-penetration -50 %, upper body <= 5 deg.

Run: ``.venv/bin/python benchmarks/physics_blends.py [--markdown] [--data DIR] [--cache DIR]``.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = ("perfume_upper_on_salsa_steps", "perfume_with_salsa_trend", "salsa_with_perfume_trend")
KEYS = (("slide_speed_long_plants_m_s", "slide m/s"), ("skating_total_m", "skate m"),
        ("skate_ratio", "skate ratio"), ("floor_offset_mm", "floor mm"),
        ("ground_penetration_mean_mm", "pen mean mm"), ("floating_mean_mm", "float mm"),
        ("self_penetration_severity_arm_chest_head", "arm-chest/head ratio-s"),
        ("self_penetration_severity_limbs", "limbs ratio-s"), ("self_penetration_added_severity", "added ratio-s"),
        ("pfc", "PFC"), ("root_residual_bw_p95", "resid BW"), ("penalty", "penalty"))


def main(argv) -> int:
    from hhtsim.edit.blend import run_blend
    from hhtsim.io.scenario import load_scenario
    from hhtsim.physics import check_motion
    from hhtsim.physics.check import humanoid_for_blend
    from hhtsim.physics.contacts_pass import blend_arm_pass
    from hhtsim.physics.repair import repair
    from hhtsim.physics.thresholds import Thresholds

    data = Path(argv[argv.index("--data") + 1]) if "--data" in argv else ROOT.parent / "shared" / "data"
    cache = Path(argv[argv.index("--cache") + 1]) if "--cache" in argv else Path.home() / ".cache" / "hhtsim" / "decompositions"
    md = "--markdown" in argv
    if not data.is_dir():
        print(f"{data} not found: this needs the shared data")
        return 0
    head = ["scenario", "motion"] + [label for _, label in KEYS] + ["verdict"]
    print(("| " + " | ".join(head) + " |\n|" + "---|" * len(head)) if md else "  ".join(head))
    accept = []
    for path in sorted((ROOT / "scenarios").glob("*.toml")):
        sc = load_scenario(path)
        t0 = time.perf_counter()
        res = run_blend(sc, data_root=data, cache_dir=cache, progress=False, arm_pass=blend_arm_pass)
        th = Thresholds.from_dict(sc.check, source=f"{path.name} [check]")
        body = humanoid_for_blend(res)  # as hhtsim blend --check: fitted to the whole base clip
        rows = [(f"source {k}", check_motion(m, body, th, progress=False)) for k, m in res.sources.items()]
        # as blend --check: the scenario's relative gate against its dances, if it sets one
        blend = check_motion(res.motion, body, th, progress=False,
                             sources=list(res.sources.values()) if th.relative else None)
        _, info = repair(res.motion, body, blend.thresholds, progress=False)
        rows += [("blend", blend), ("repaired", info["report"])]
        for label, rep in rows:
            s = rep.summary
            why = "; ".join(f"{f['metric']} {f['value']:.3g} > {f['limit']:.3g} ({f.get('gate', 'absolute')})"
                            for f in rep.failures)
            cells = [sc.name, label] + [f"{s[k]:.3g}" if k in s else "-" for k, _ in KEYS] + [
                rep.verdict + (f": {why}" if why else "")]
            print(("| " + " | ".join(cells) + " |") if md else "  ".join(cells))
        b, a = info["before"], info["after"]
        skate = 1 - a["skating_total_m"] / b["skating_total_m"] if b["skating_total_m"] > 0 else float("nan")
        selfp = (1 - a["self_penetration_max_mm"] / b["self_penetration_max_mm"]
                 if b["self_penetration_max_mm"] > 0 else float("nan"))
        accept.append((sc.name, skate, selfp, info["upper_body_rms_deg"], time.perf_counter() - t0))
    print()
    head = ["scenario", "skating reduced", "self-penetration depth reduced", "upper body RMS deg", "paper blend", "meets -80 % / -50 % / 5 deg", "s"]
    print(("| " + " | ".join(head) + " |\n|" + "---|" * len(head)) if md else "  ".join(head))
    ok_all = True
    for name, skate, selfp, upper, dt in accept:
        paper = name in PAPER
        ok = skate >= 0.8 and (selfp >= 0.5 or math.isnan(selfp)) and upper <= 5.0
        ok_all &= ok or not paper
        cells = [name, f"{100 * skate:.0f} %", f"{100 * selfp:.0f} %", f"{upper:.2f}", "yes" if paper else "no",
                 "yes" if ok else "no", f"{dt:.0f}"]
        print(("| " + " | ".join(cells) + " |") if md else "  ".join(cells))
    print(f"\npaper blends meet the acceptance: {'yes' if ok_all else 'NO'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
