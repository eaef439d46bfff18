"""Calibrate the physics gate's limits on clean motion capture, and report its false alarms.

Every clip of ../shared/corpus (89 clean clips) and ../shared/data (12 unedited clips of other
rigs: Perfume, CMU 131, iClone walks; rest frame dropped) is checked on the body ``hhtsim check
FILE`` uses (a shipped model of its rig, else one built for its skeleton with the rig's own
feet). Each metric is normalised to a 1.70 m figure at 30 fps (lengths x 1.70 / height, PFC x
its square, per-frame figures x fps / 30). A quarter of the corpus clips, chosen by their
file's sha256 (first 8 hex digits, modulo 4 == 0), are held out; on the rest each limit
is set at a false-alarm rate of about 1 % per metric: the 99th percentile of the per-clip
values (linear interpolation) times ``MARGIN``, and at least that percentile plus the
metric's margin (``hhtsim.physics.thresholds.DEFAULT_MARGINS``), rounded up to two
significant digits. A limit
is set per rig family (``hhtsim.motion.groups.detect_naming``) where that family's own
limit is more than ``FAMILY_FACTOR`` times the pooled one (with at least ``FAMILY_MIN_CLIPS``
calibration clips) or less than the pooled one over ``FAMILY_FACTOR_TIGHTER`` (with at least ``FAMILY_MIN_CLIPS_TIGHTER``: a
tighter limit from a handful of clips would be their maximum, no 1 % quantile); the pooled
limit serves every other rig, including rigs hhtsim has never seen, and is set on the clips
of the families that have no looser limit of their own.

Then the false alarms: per metric and for the whole gate (a clip fails when any gated metric
is over its limit), on the held-out clips (which the calibration never saw) and, in sample, on
the calibration clips themselves, with the limits just set.

Run: ``.venv/bin/python benchmarks/calibrate_physics.py [--corpus DIR] [--data DIR]
[--markdown] [--save FILE.json]`` (2 worker processes; about 2 minutes).
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CORPUS = ROOT.parent / "shared" / "corpus"
DATA = ROOT.parent / "shared" / "data"
#: Quantile and margin of a limit (see the module docstring).
QUANTILE = 99.0
MARGIN = 1.2
FAMILY_FACTOR = 2.0
FAMILY_MIN_CLIPS = 5          # to loosen a limit for a family
FAMILY_MIN_CLIPS_TIGHTER = 20  # to tighten one: a few clips' maximum would be no 1 % quantile
FAMILY_FACTOR_TIGHTER = 1.5   # ...by this factor at least


def held_out(path: Path) -> bool:
    """The clip is kept out of the calibration (a quarter of the clips, by file hash)."""
    return int(hashlib.sha256(path.read_bytes()).hexdigest()[:8], 16) % 4 == 0


def round_up(x: float) -> float:
    if not x > 0:
        return 0.0
    e = math.floor(math.log10(x)) - 1
    return math.ceil(x / 10**e - 1e-9) * 10**e


def _measure(path: str) -> dict:
    import hhtsim
    from hhtsim.motion.groups import detect_naming
    from hhtsim.physics import check_motion
    from hhtsim.physics.check import humanoid_for
    from hhtsim.physics.mjcf import find_model
    from hhtsim.physics.thresholds import Thresholds, normalised

    t0 = time.perf_counter()
    motion = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
    body = humanoid_for(motion)
    rep = check_motion(motion, body, Thresholds(), progress=False)
    model = find_model(motion.skeleton)
    return {
        "path": path, "family": detect_naming(motion.skeleton) or "other",
        "fps": motion.fps, "duration_s": motion.duration_s, "height_m": body.height_m,
        "model": model.stem if model else "rig", "values": normalised(rep.summary, body.height_m, motion.fps),
        "seconds": time.perf_counter() - t0,
    }


def measure_all(paths: list[Path]) -> list[dict]:
    with ProcessPoolExecutor(2) as pool:
        rows = []
        for i, row in enumerate(pool.map(_measure, [str(p) for p in paths]), 1):
            rows.append(row)
            print(f"\r{i}/{len(paths)} clips", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
    return rows


def _limit(values: np.ndarray, key: str) -> float:
    """``MARGIN`` x the 99th percentile, at least that percentile plus the metric's margin
    (``DEFAULT_MARGINS``: a metric clean clips keep at 0 still gets a limit one resolution step
    above it, not 0)."""
    from hhtsim.physics.thresholds import DEFAULT_MARGINS

    q = float(np.percentile(values, QUANTILE))
    return round_up(max(MARGIN * q, q + DEFAULT_MARGINS.get(key, 0.0)))


def calibrate(rows: list[dict], keys) -> tuple[dict, dict]:
    """Pooled limits {key: value} and per-family limits {family: {key: value}}.

    A family whose own limit is more than ``FAMILY_FACTOR`` times the limit of all clips gets
    it, and the pooled limit is then set on the other clips only: it serves every other rig,
    so one loose family does not loosen it for all of them."""
    def values(sub, k):
        return np.array([r["values"][k] for r in sub if math.isfinite(r["values"][k])])

    by_family = {fam: [r for r in rows if r["family"] == fam] for fam in sorted({r["family"] for r in rows})}
    by_family = {f: sub for f, sub in by_family.items() if len(sub) >= FAMILY_MIN_CLIPS}
    pooled, families = {}, {}
    for k in keys:
        v = values(rows, k)
        everyone = _limit(v, k) if v.size else 0.0
        looser = {}
        for fam, sub in by_family.items():
            fv = values(sub, k)
            if fv.size and everyone > 0 and _limit(fv, k) > FAMILY_FACTOR * everyone:
                looser[fam] = _limit(fv, k)
        rest = values([r for r in rows if r["family"] not in looser], k)
        pooled[k] = _limit(rest, k) if rest.size else everyone
        for fam, lim in looser.items():
            families.setdefault(fam, {})[k] = lim
        for fam, sub in by_family.items():
            fv = values(sub, k)
            if fam in looser or len(fv) < FAMILY_MIN_CLIPS_TIGHTER or not pooled[k] > 0:
                continue
            lim = _limit(fv, k)
            if lim < pooled[k] / FAMILY_FACTOR_TIGHTER:
                families.setdefault(fam, {})[k] = lim
    return pooled, families


def false_alarms(rows, pooled, families, keys) -> tuple[dict, float, list]:
    """Per-metric share of clips over their limit, the share failing any, and who failed."""
    over = {k: 0 for k in keys}
    failed = []
    for r in rows:
        lim = {**pooled, **families.get(r["family"], {})}
        bad = [k for k in keys if math.isfinite(r["values"][k]) and r["values"][k] > lim[k]]
        for k in bad:
            over[k] += 1
        if bad:
            failed.append((r["path"], bad))
    n = max(len(rows), 1)
    return {k: v / n for k, v in over.items()}, len(failed) / n, failed


def main(argv) -> int:
    from hhtsim.physics.thresholds import LIMIT_KEYS

    corpus = Path(argv[argv.index("--corpus") + 1]) if "--corpus" in argv else CORPUS
    data = Path(argv[argv.index("--data") + 1]) if "--data" in argv else DATA
    md = "--markdown" in argv
    clips = sorted(corpus.rglob("*.bvh"))
    if not clips:
        print(f"no BVH files under {corpus}: skipped (this needs ../shared/corpus)")
        return 0
    t0 = time.perf_counter()
    shared = sorted(data.rglob("*.bvh")) if data.is_dir() else []
    rows = measure_all(clips + shared)
    corpus_rows, shared_rows = rows[: len(clips)], rows[len(clips):]
    out = set(p.as_posix() for p in clips if held_out(p))
    cal = [r for r in corpus_rows if Path(r["path"]).as_posix() not in out] + shared_rows
    hold = [r for r in corpus_rows if Path(r["path"]).as_posix() in out]
    keys = list(LIMIT_KEYS)
    pooled, families = calibrate(cal, keys)
    if "--save" in argv:
        Path(argv[argv.index("--save") + 1]).write_text(json.dumps(
            {"rows": rows, "held_out": sorted(out), "pooled": pooled, "families": families}, indent=1))

    sep = " | " if md else "  "

    def line(cells):
        print(("| " + " | ".join(cells) + " |") if md else sep.join(cells))

    print(f"{len(cal)} calibration clips ({len(cal) - len(shared_rows)} of {corpus.name}, "
          f"{len(shared_rows)} of {data.name}), {len(hold)} of {corpus.name} held out (by file hash); "
          f"{time.perf_counter() - t0:.0f} s")
    print()
    head = ["metric (1.70 m, 30 fps)", "p50", "p95", "p99", "max", "limit", "families",
            "false alarms held out", "false alarms in sample"]
    line(head)
    if md:
        print("|" + "---|" * len(head))
    fa_hold, any_hold, failed_hold = false_alarms(hold, pooled, families, keys)
    fa_shared, any_shared, failed_shared = false_alarms(cal, pooled, families, keys)
    for k in keys:
        v = np.array([r["values"][k] for r in cal if math.isfinite(r["values"][k])])
        p50, p95, p99, mx = (np.percentile(v, [50, 95, 99]).tolist() + [v.max()]) if v.size else [math.nan] * 4
        fam = ", ".join(f"{f} {lim[k]:g}" for f, lim in families.items() if k in lim) or "-"
        line([k, f"{p50:.3g}", f"{p95:.3g}", f"{p99:.3g}", f"{mx:.3g}", f"{pooled[k]:g}", fam,
              f"{100 * fa_hold[k]:.1f} %", f"{100 * fa_shared[k]:.1f} %"])
    print()
    print(f"whole gate: false alarms on held-out clips {100 * any_hold:.1f} % ({len(failed_hold)}/{len(hold)}), "
          f"in sample {100 * any_shared:.1f} % ({len(failed_shared)}/{len(cal)})")
    for p, bad in failed_hold + failed_shared:
        print(f"  fails: {p}: {', '.join(bad)}")
    print()
    print("limits (hhtsim.physics.thresholds, for a 1.70 m figure at 30 fps):")
    for k in keys:
        print(f"    {LIMIT_KEYS[k]}: float = {pooled[k]:g}")
    for fam, lim in families.items():
        print(f"    family {fam}: {lim}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
