"""The paper's dance analysis on ../shared/data, with the measurements that explain where our
numbers differ from Dong, Cai & Asai (2017). Prints figures; asserts nothing.

    .venv/bin/python benchmarks/bench_paper_analysis.py [paper] [standardize]

Perfume aachan + kashiyuka (frame 0 dropped): the three hip Euler angles of both dancers in
one NA-MEMD at 10 % noise; CMU salsa 60_01 on its own. Then: the same Perfume analysis on the
paper's clip length (60.5 s), salsa resampled to the paper's 40 fps, the WAFA weighting
variants, and white noise of the same shape, whose Fibonacci score shows what a dyadic filter
bank gives by construction.

``standardize``: the measurement behind the ``standardize`` default of motion signals. Each
shared dance (frame 0 dropped, at most 30 s) as ``to_signals`` gives it, in two layouts that mix
units: the hip Euler angles (degrees) with the hip position (metres), and the lower body's
rotation vectors (radians) with the hip position; NA-MEMD (10 % noise, seed 0) with and without
``standardize``. Mode alignment: for every channel, the energy-weighted mean over IMFs of
``|log2(f_kc / median_c f_kc)|``, the distance in octaves of the channel's WAFA in IMF k from
the IMF's median WAFA over the channels that carry energy there (>= 1 % of the channel's IMF
energy); averaged over channels, each channel counted once whatever its unit. 0 means every
channel's IMF k sits in the same band.
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import hhtsim  # noqa: E402
from hhtsim.analysis import analyze_motions, format_comparison  # noqa: E402

DATA = Path(os.environ.get("HHTSIM_SHARED_DATA", ROOT.parent / "shared" / "data"))


def _load(rel: str) -> hhtsim.Motion:
    return hhtsim.drop_rest_frame(hhtsim.read_bvh(DATA / rel))


def _fmt(a) -> str:
    return "[" + ", ".join(f"{v:.3g}" for v in a) + "]"


def misalignment_octaves(dec) -> tuple[float, float]:
    """Mode alignment of a decomposition (module notes): mean over channels, and over the
    position channels only (NaN without any)."""
    w = hhtsim.wafa(dec)
    f, e = w.freq_hz, w.weight
    share = e / np.where(e.sum(0) > 0, e.sum(0), 1.0)
    used = (share >= 0.01) & np.isfinite(f) & (f > 0)
    ref = np.array([np.median(f[k, used[k]]) if used[k].any() else np.nan for k in range(len(f))])
    with np.errstate(invalid="ignore", divide="ignore"):
        dev = np.abs(np.log2(f / ref[:, None]))
    per_channel = np.nansum(np.where(used, share * dev, 0.0), axis=0) / np.maximum(
        np.sum(np.where(used, share, 0.0), axis=0), 1e-300)
    pos = np.array([n.endswith("_m") for n in dec.channel_names])
    return float(per_channel.mean()), float(per_channel[pos].mean()) if pos.any() else float("nan")


DANCES = ("perfume/aachan.bvh", "perfume/A_test.bvh", "cmu/60_01_scaled.bvh",
          "cmu/61_01_scaled.bvh", "bandai/dataset-1_dance-short_normal_001.bvh")
LAYOUTS = {
    "hip euler deg + hip position m": {"representation": "euler", "joints": "root"},
    "lower-body rotvec rad + hip position m": {"representation": "rotvec", "joints": "lower"},
    "full-body rotvec rad + hip position m": {"representation": "rotvec", "joints": None},
    "full-body euler deg + hip position m": {"representation": "euler", "joints": None},
}


def standardize_measurement() -> None:
    print("standardize: mode misalignment in octaves (0 = aligned), all channels / position "
          "channels only; NA-MEMD 10 % noise, seed 0")
    print(f"  {'dance':<42} {'layout':<40} {'C':>3} {'off':>13} {'on':>13}  IMFs off/on")
    totals = {False: [], True: []}
    by_layout = {name: {False: [], True: []} for name in LAYOUTS}
    for rel in DANCES:
        if not (DATA / rel).exists():
            print(f"  {rel}: absent, skipped")
            continue
        m = _load(rel)
        m = hhtsim.trim(m, 0, min(30.0, m.n_frames / m.fps))
        for name, kw in LAYOUTS.items():
            sig = hhtsim.to_signals(m, include_positions=True, **kw)
            res = {}
            for st in (False, True):
                d = hhtsim.na_memd(sig, noise_ratio=0.1, seed=0, standardize=st)
                res[st] = (*misalignment_octaves(d), d.n_imfs)
                totals[st].append(res[st][0])
                by_layout[name][st].append(res[st][0])
            print(f"  {rel:<42} {name:<40} {len(sig.channel_names):>3} "
                  f"{res[False][0]:>6.3f}/{res[False][1]:<6.3f} {res[True][0]:>6.3f}/{res[True][1]:<6.3f}"
                  f"  {res[False][2]}/{res[True][2]}", flush=True)
    for name, r in by_layout.items():
        if r[False]:
            better = sum(a > b for a, b in zip(r[False], r[True]))
            print(f"  {name:<40} mean off {np.mean(r[False]):.3f}, on {np.mean(r[True]):.3f} "
                  f"octaves; standardize better in {better}/{len(r[False])} dances")
    if totals[False]:
        print(f"  mean over dances and layouts: off {np.mean(totals[False]):.3f}, on "
              f"{np.mean(totals[True]):.3f} octaves")


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    which = argv or ["paper"]
    if not (DATA / "perfume" / "aachan.bvh").exists():
        print(f"skipped: {DATA} has no perfume/aachan.bvh (set HHTSIM_SHARED_DATA)")
        return 0
    if "standardize" in which:
        standardize_measurement()
    if "paper" in which:
        return paper()
    return 0


def paper() -> int:
    if not (DATA / "perfume" / "aachan.bvh").exists():
        print(f"skipped: {DATA} has no perfume/aachan.bvh (set HHTSIM_SHARED_DATA)")
        return 0
    t0 = time.perf_counter()
    a, k = _load("perfume/aachan.bvh"), _load("perfume/kashiyuka.bvh")
    salsa = _load("cmu/60_01_scaled.bvh")
    perfume = analyze_motions({"aachan": a, "kashiyuka": k}, channel="Xrotation")
    sal = analyze_motions({"salsa 60_01": salsa}, channel="Zrotation")
    print("Perfume (joint NA-MEMD of both dancers' hip Euler angles, 10 % noise, seed 0):")
    print(format_comparison(perfume))
    print("CMU salsa 60_01 (hip Euler angles, 120 fps):")
    print(format_comparison(sal))
    d = perfume.dances[0]
    print(f"\naachan {d.channel} WAFA per IMF (Hz): {_fmt(d.wafa_hz)}")
    print(f"aachan energy share per IMF (%):      {_fmt(100 * d.energy_share)}")
    print(f"aachan Fibonacci residuals:           {_fmt(d.fibonacci.residuals)}")
    s = sal.dances[0]
    print(f"salsa {s.channel} WAFA per IMF (Hz):    {_fmt(s.wafa_hz)}")
    print(f"salsa energy share per IMF (%):       {_fmt(100 * s.energy_share)}")

    print("\nWhy the numbers differ:")
    short = analyze_motions({"aachan": hhtsim.trim(a, 0, 60.5), "kashiyuka": hhtsim.trim(k, 0, 60.5)},
                            channel="Xrotation")
    ds = short.dances[0]
    print(f"  Perfume cut to the paper's 60.5 s: {ds.n_imfs} IMFs (log2 of {ds.decomposition.n_samples} "
          f"samples = {np.log2(ds.decomposition.n_samples):.1f}); WAFA {_fmt(ds.wafa_hz)}")
    alone = analyze_motions({"aachan": a}, channel="Xrotation").dances[0]
    print(f"  aachan decomposed alone: {alone.n_imfs} IMFs, Fibonacci {alone.fibonacci.score:.2f}")
    w_amp = hhtsim.wafa(d.decomposition, weighting="amplitude").freq_hz[:, d.decomposition.channel_names.index(d.channel)]
    print(f"  aachan WAFA weighted by amplitude instead of energy: {_fmt(w_amp)}")
    s40 = analyze_motions({"salsa 40 fps": hhtsim.resample(salsa, 40.0)}, channel="Zrotation").dances[0]
    print(f"  salsa resampled to the paper's 40 fps: {s40.n_imfs} IMFs, WAFA {_fmt(s40.wafa_hz)}, "
          f"Fibonacci {s40.fibonacci.score:.2f}")
    for rel in ("cmu/60_01_scaled.bvh", "cmu/61_01_scaled.bvh"):
        dance = salsa if rel.startswith("cmu/60") else _load(rel)
        for joints in ("feet", ["rShin", "rFoot", "lShin", "lFoot"]):
            b = hhtsim.beats_from_motion(dance, joints=joints, tempo_range_bpm=(120, 240))
            print(f"  {rel} tempo from joints={joints!r}, tracker range 120-240 BPM: "
                  f"{b.tempo_bpm:.1f} BPM (median beat interval: {b.median_tempo_bpm:.1f})")
    rng = np.random.default_rng(1)
    scores, ratios = [], []
    for seed in range(3):
        x = rng.standard_normal((d.decomposition.n_samples, 6))
        dn = hhtsim.na_memd(x, fps=40.0, noise_ratio=0.1, seed=seed)
        w = hhtsim.wafa(dn)
        scores.append(hhtsim.fibonacci_relation(w.freq_hz[:, 0]).score)
        ratios.append(np.median(w.pooled_hz[:-1] / w.pooled_hz[1:]))
    print(f"  white noise, same shape (3 seeds): Fibonacci scores {_fmt(scores)}, "
          f"median successive WAFA ratio {_fmt(ratios)}")
    r = np.array(ratios).mean()
    print(f"  with a constant ratio r = {r:.2f}: |1 - 1/r - 1/r^2| = {abs(1 - 1 / r - 1 / r**2):.3f} "
          "(holds at the 15 % tolerance when 1.47 < r < 1.86)")
    print(f"\ntotal {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
