"""Power of the physics gate: how often it catches artefacts of known size, and how often it
fails clean capture.

For every clean clip of ../shared/corpus (and with ``--data`` also ../shared/data; rest frame
dropped; humanoid from ``hhtsim.physics.check.humanoid_for``), each artefact of
:mod:`hhtsim.physics.artefacts` is injected at each size (floor shift +-1, 2, 5 cm; root drift
1, 2, 3, 4, 8 mm/frame at 30 fps while a foot is down; 5 Hz leg jitter 0.5, 1, 2, 4 degrees; a
hand 20, 30, 40, 60 mm into the chest for 0.5 and 1 s; the right wrist 30 mm into the left forearm and
the right lower leg 30 mm into the left shin, 0.5 and 1 s) and judged by

(a) the absolute gate, ``check_motion(injected, humanoid)``, and
(b) the relative gate with the clean clip as the source (:func:`relative_verdict`).

Printed: the false-alarm rate on the clean clips (absolute; relative with the clip as its own
source), and the detection rate per artefact and size for both gates, over the clips whose clean
version passes that gate, overall and per rig family (corpus folder). Contact artefacts whose
measured depth missed the asked one by more than 15 % are counted apart ("off").

Run: ``.venv/bin/python benchmarks/gate_power.py [--corpus DIR] [--data [DIR]] [--limit N]
[--jobs 2] [--markdown]`` (``--limit`` takes N clips spread over the families).
"""

from __future__ import annotations

import sys
import time
from collections import defaultdict
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:  # run from any folder: this checkout's hhtsim
    sys.path.insert(0, str(ROOT))

SHARED = ROOT.parent / "shared"
DEPTH_TOL = 0.15       # a contact artefact counts when its measured depth is this close


def injections():
    """(kind, size label, function(motion, humanoid) -> Motion) of every artefact and size."""
    from hhtsim.physics import artefacts as A

    out = []
    for cm in (-5, -2, -1, 1, 2, 5):
        out.append(("floor shift", f"{cm:+d} cm", lambda m, b, cm=cm: A.shift_floor(m, cm / 100)))
    for mm in (1, 2, 3, 4, 8):  # 3: the acceptance size
        out.append(("root drift", f"{mm} mm/fr@30", lambda m, b, mm=mm: A.drift_root(m, mm, humanoid=b)))
    for deg in (0.5, 1, 2, 4):
        out.append(("leg jitter 5 Hz", f"{deg:g} deg", lambda m, b, deg=deg: A.leg_jitter(m, deg)))
    for mm in (20, 30, 40, 60):  # 30: the acceptance size
        for s in (0.5, 1.0):
            out.append(("hand into chest", f"{mm} mm {s:g} s",
                        lambda m, b, mm=mm, s=s: A.hand_into_chest(m, mm / 1000, s, humanoid=b)))
    for s in (0.5, 1.0):
        out.append(("forearm through forearm", f"30 mm {s:g} s",
                    lambda m, b, s=s: A.forearms_through_each_other(m, s, 0.03, humanoid=b)))
    for s in (0.5, 1.0):
        out.append(("shin through shin", f"30 mm {s:g} s",
                    lambda m, b, s=s: A.shin_through_shin(m, s, 0.03, humanoid=b)))
    return out


def relative_verdict(injected, clean, humanoid, thresholds=None) -> str:
    """Verdict of the relative gate on ``injected`` with ``clean`` as its only source."""
    from hhtsim.physics import check_motion

    return check_motion(injected, humanoid, thresholds, sources=[clean], progress=False).verdict


def judge_clip(path: str, family: str) -> list[dict]:
    """Rows (kind, size, abs, rel, depth_ok, error) of one clip: the clean one first."""
    import hhtsim
    from hhtsim.physics import check_motion
    from hhtsim.physics.check import humanoid_for

    t0 = time.perf_counter()
    clean = hhtsim.drop_rest_frame(hhtsim.read_bvh(path))
    body = humanoid_for(clean)
    base = {"clip": Path(path).name, "family": family}
    rows = [{**base, "kind": "clean", "size": "", "abs": check_motion(clean, body, progress=False).verdict,
             "rel": relative_verdict(clean, clean, body), "ok": True, "error": None}]
    for kind, size, make in injections():
        row = {**base, "kind": kind, "size": size, "abs": None, "rel": None, "ok": True, "error": None}
        try:
            bad = make(clean, body)
            info = bad.meta.get("artefact", {})
            if "measured_min_mm" in info:
                lo, hi = info["measured_min_mm"], info["measured_max_mm"]
                row["ok"] = bool(abs(lo - info["depth_mm"]) <= DEPTH_TOL * info["depth_mm"]
                                 and abs(hi - info["depth_mm"]) <= DEPTH_TOL * info["depth_mm"])
            row["abs"] = check_motion(bad, body, progress=False).verdict
            row["rel"] = relative_verdict(bad, clean, body)
        except Exception as exc:  # noqa: BLE001 - a clip an injection cannot take is reported, not fatal
            row["error"] = f"{type(exc).__name__}: {exc}"[:160]
        rows.append(row)
    rows[0]["seconds"] = time.perf_counter() - t0
    return rows


def clips(corpus: Path, data: Path | None, limit: int | None) -> list[tuple[str, str]]:
    """(path, family) of the clean clips; with ``limit`` a round robin over the families."""
    groups: dict[str, list[str]] = defaultdict(list)
    for p in sorted(corpus.rglob("*.bvh")):
        groups[p.relative_to(corpus).parts[0]].append(str(p))
    if data is not None:
        for p in sorted(data.rglob("*.bvh")):
            groups[f"data/{p.relative_to(data).parts[0]}"].append(str(p))
    out, fams = [], sorted(groups)
    while any(groups[f] for f in fams):
        for f in fams:
            if groups[f]:
                out.append((groups[f].pop(0), f))
    return out[:limit] if limit else out


def _table(head: list[str], rows: list[list[str]], md: bool) -> None:
    if md:
        print("| " + " | ".join(head) + " |")
        print("|" + "---|" * len(head))
        for r in rows:
            print("| " + " | ".join(r) + " |")
        return
    widths = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    for r in [head] + rows:
        print("  ".join(str(x).ljust(w) for x, w in zip(r, widths)))


def _rate(hits: int, n: int) -> str:
    return f"{100 * hits / n:.0f}% ({hits}/{n})" if n else "-"


def report(rows: list[dict], md: bool) -> None:
    fams = sorted({r["family"] for r in rows})
    clean = {(r["family"], r["clip"]): r for r in rows if r["kind"] == "clean"}
    print(f"clean clips: {len(clean)} ({', '.join(f'{f} {sum(k[0] == f for k in clean)}' for f in fams)})")
    print()
    print("False alarms on clean clips (verdict fail):")
    head = ["gate", "all"] + fams
    body = []
    for gate, label in (("abs", "absolute"), ("rel", "relative, itself as source")):
        cells = [label, _rate(sum(r[gate] == "fail" for r in clean.values()), len(clean))]
        for f in fams:
            sel = [r for k, r in clean.items() if k[0] == f]
            cells.append(_rate(sum(r[gate] == "fail" for r in sel), len(sel)))
        body.append(cells)
    _table(head, body, md)
    print()
    print("Detection rate (verdict fail) over clips whose clean version passes that gate; "
          "'off' = contact depth missed by > 15 %, 'err' = injection impossible:")
    order: list[tuple[str, str]] = []
    for r in rows:
        if r["kind"] != "clean" and (r["kind"], r["size"]) not in order:
            order.append((r["kind"], r["size"]))
    short = {f: f.replace("cmu_", "").replace("bandai", "b") for f in fams}
    head = ["artefact", "size", "absolute", "relative", "off", "err"]
    head += [f"abs {short[f]}" for f in fams] + [f"rel {short[f]}" for f in fams]
    body = []
    for kind, size in order:
        sel = [r for r in rows if (r["kind"], r["size"]) == (kind, size)]
        good = [r for r in sel if r["error"] is None and r["ok"]]

        def det(gate, fam=None):
            pool = [r for r in good if clean[(r["family"], r["clip"])][gate] == "pass"
                    and (fam is None or r["family"] == fam)]
            return _rate(sum(r[gate] == "fail" for r in pool), len(pool))

        cells = [kind, size, det("abs"), det("rel"), str(sum(not r["ok"] for r in sel if r["error"] is None)),
                 str(sum(r["error"] is not None for r in sel))]
        cells += [det("abs", f) for f in fams] + [det("rel", f) for f in fams]
        body.append(cells)
    _table(head, body, md)
    errors = sorted({(r["kind"], r["error"]) for r in rows if r["error"]})
    if errors:
        print()
        print("injection errors:")
        for kind, err in errors[:12]:
            print(f"  {kind}: {err}")


def main(argv: list[str]) -> int:
    def opt(name, default=None):
        return argv[argv.index(name) + 1] if name in argv and argv.index(name) + 1 < len(argv) else default

    corpus = Path(opt("--corpus", SHARED / "corpus"))
    data = None
    if "--data" in argv:
        nxt = opt("--data")
        data = Path(nxt) if nxt and not nxt.startswith("--") else SHARED / "data"
    limit = int(opt("--limit")) if opt("--limit") else None
    jobs = int(opt("--jobs", 2))
    md = "--markdown" in argv
    todo = clips(corpus, data, limit)
    if not todo:
        print(f"no BVH files under {corpus}: skipped (this needs ../shared/corpus)")
        return 0
    t0 = time.perf_counter()
    rows: list[dict] = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(judge_clip, p, f): (p, f) for p, f in todo}
        for k, fut in enumerate(as_completed(futures), 1):
            p, f = futures[fut]
            got = fut.result()
            rows.extend(got)
            print(f"[{k}/{len(todo)}] {f}/{Path(p).name}: clean {got[0]['abs']}/{got[0]['rel']}, "
                  f"{got[0]['seconds']:.1f} s ({time.perf_counter() - t0:.0f} s total)", file=sys.stderr)
    print(f"gate power: {len(todo)} clips, {len(injections())} artefacts each, "
          f"{time.perf_counter() - t0:.0f} s with {jobs} processes")
    report(rows, md)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
