"""``hhtsim info``, ``decompose`` and ``analyze``: the analysis half of the command line."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import HHTSimError
from ._common import InFile, load_for_decomposition

__all__ = ["register"]


def register(sub) -> None:
    info = sub.add_parser("info", help="describe BVH files: joints, channels, fps, units, rest frame, Euler flips")
    info.add_argument("files", nargs="+", metavar="FILE.bvh")
    info.add_argument("--json", action="store_true", help="print JSON instead of text")
    info.set_defaults(func=_cmd_info)
    _add_decompose(sub)
    _add_analyze(sub)


def _cmd_info(args) -> int:
    from ..io.bvh import read_bvh
    from ..motion.summary import format_summary, motion_summary

    for path in args.files:
        info = motion_summary(read_bvh(path))
        if args.json:
            print(json.dumps(info, indent=2))
        else:
            print(format_summary(info))
            if len(args.files) > 1:
                print()
    return 0


def _add_analyze(sub) -> None:
    a = sub.add_parser(
        "analyze",
        help="Hilbert spectral analysis of one or more dances: spectra, WAFA, Fibonacci relation, beats",
    )
    a.add_argument("files", nargs="+", metavar="FILE.bvh")
    a.add_argument("--joints", default="root", help="joints to decompose (group or names; default root = the hips)")
    a.add_argument("--channel", default=None, help="channel to plot, e.g. Xrotation (default: most energetic)")
    a.add_argument("--representation", choices=("euler", "rotvec"), default="euler",
                   help="euler (the paper's, default) or rotvec")
    a.add_argument("--positions", action="store_true", help="also decompose the joints' varying positions")
    a.add_argument("--method", choices=("na-memd", "memd", "emd", "eemd", "ceemdan"), default="na-memd")
    a.add_argument("--dirs", type=int, default=None, help="projection directions (MEMD)")
    a.add_argument("--noise", type=float, default=0.1, help="NA-MEMD noise std / signal std (default 0.1)")
    a.add_argument("--seed", type=int, default=0)
    a.add_argument("--separate", action="store_true",
                   help="decompose each file on its own (default: one joint decomposition, same fps needed)")
    a.add_argument("--audio", default=None, metavar="MUSIC", help="music file (ogg/wav/flac) for beat tracking")
    a.add_argument("--bpm", type=float, default=None, help="fixed tempo for the beat tracker")
    a.add_argument("--beats-per-bar", type=int, default=4)
    a.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    a.add_argument("-o", "--output", required=True, metavar="OUTDIR")
    a.set_defaults(func=_cmd_analyze)


def _cmd_analyze(args) -> int:
    from ..batch.analysis import analyze_motions, format_comparison, write_analysis
    from ..motion.represent import to_signals

    motions = {}
    for path in args.files:
        label = Path(path).stem
        if label in motions:
            label = f"{label}_{len(motions) + 1}"
        with InFile(path):
            motions[label] = load_for_decomposition(path, keep_rest_frame=args.keep_rest_frame)
            to_signals(motions[label], args.representation, joints=args.joints)  # fail early, per file
    if args.audio is not None and not Path(args.audio).is_file():
        raise HHTSimError(f"--audio {args.audio}: no such file")
    report = analyze_motions(
        motions, joints=args.joints, representation=args.representation,
        include_positions=args.positions, method=args.method, noise_ratio=args.noise,
        seed=args.seed, n_dirs=args.dirs, mode="separate" if args.separate else "joint",
        channel=args.channel, audio=args.audio, bpm=args.bpm, beats_per_bar=args.beats_per_bar,
        progress=True,
    )
    written = write_analysis(report, args.output)
    print(format_comparison(report))
    for d in report.dances:
        print(f"\n{d.label} ({d.channel}): WAFA per IMF (Hz) " + " ".join(f"{f:.3g}" for f in d.wafa_hz))
        print(f"  Fibonacci triples holding: {int(np.sum(d.fibonacci.holds))}/{len(d.fibonacci.holds)}"
              + (f"; singular IMFs {[i + 1 for i in d.singular.indices]}" if d.singular.indices else ""))
    print(f"\nwrote {len(written)} files to {args.output}: " + ", ".join(p.name for p in written.values()))
    return 0


def _add_decompose(sub) -> None:
    """Registered here so `hhtsim --help` lists it; its body lives in _cmd_decompose."""
    d = sub.add_parser("decompose", help="NA-MEMD / MEMD / EMD decomposition of a BVH file to .npz")
    d.add_argument("file", metavar="FILE.bvh")
    d.add_argument("--joints", default=None, help="a group (upper, lower, left_leg, ...) or comma-separated joint names")
    d.add_argument("--representation", choices=("rotvec", "euler"), default="rotvec")
    d.add_argument("--method", choices=("na-memd", "memd", "emd", "eemd", "ceemdan"), default="na-memd")
    d.add_argument("--dirs", type=int, default=None, help="number of projection directions (MEMD)")
    d.add_argument("--noise", type=float, default=0.1, help="NA-MEMD noise std as a fraction of the signal std")
    d.add_argument("--seed", type=int, default=0, help="random seed (NA-MEMD noise, EEMD/CEEMDAN)")
    d.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    d.add_argument("-o", "--output", required=True, metavar="OUT.npz")
    d.set_defaults(func=_cmd_decompose)


def _decompose_signals(signals, args):
    from .. import hht

    if args.method in ("na-memd", "memd"):
        kwargs = dict(n_dirs=args.dirs, progress=True)
        if args.method == "na-memd":
            return hht.na_memd(signals, noise_ratio=args.noise, seed=args.seed, **kwargs)
        return hht.memd(signals, **kwargs)
    if args.dirs is not None:
        raise HHTSimError(f"--dirs applies to memd and na-memd, not to --method {args.method}")
    return hht.emd(signals, method=args.method, seed=args.seed)


def _cmd_decompose(args) -> int:
    from ..hht.summary import imf_summary
    from ..motion.represent import to_signals

    out = Path(args.output)
    if out.suffix != ".npz":
        raise HHTSimError(f"-o {out}: the decomposition is written as .npz; use a name ending in .npz")
    if out.resolve() == Path(args.file).resolve():
        raise HHTSimError(f"-o {out} is the input file; choose another output")
    with InFile(args.file):
        motion = load_for_decomposition(args.file, keep_rest_frame=args.keep_rest_frame)
        signals = to_signals(motion, args.representation, joints=args.joints)
    print(
        f"{args.file}: {signals.values.shape[0]} frames x {signals.values.shape[1]} channels "
        f"({args.representation}), {args.method}"
        + (" (rest frame 0 dropped)" if motion.meta.get("rest_frame_dropped") else "")
    )
    with InFile(args.file):
        dec = _decompose_signals(signals, args)
    from dataclasses import replace as dc_replace

    provenance = {
        "source": str(args.file), "joints": args.joints, "representation": args.representation,
        "rest_frame_dropped": bool(motion.meta.get("rest_frame_dropped")),
    }
    dec = dc_replace(dec, config={**dict(dec.config), "provenance": provenance})
    dec.save(out)
    summ = imf_summary(dec.imfs, dec.trend, dec.fps)
    print(f"\n{'IMF':>4} {'mean freq (Hz)':>15} {'energy share':>13}")
    for k, (f, e) in enumerate(zip(summ.mean_freq_hz, summ.energy_share), start=1):
        print(f"{k:>4} {f:>15.3f} {100 * e:>12.1f}%")
    print(f"{'trend':>5} {'':>14} {'(variation ' + format(summ.trend_energy_ratio, '.2f') + ' x IMF energy)':>13}")
    iters = dec.stats.get("n_iterations")
    print(f"\n{dec.n_imfs} IMFs + trend" + (f", {iters} sifting iterations" if iters is not None else "") + f"; wrote {out}")
    return 0
