"""``hhtsim info``, ``decompose`` and ``analyze``: the analysis half of the command line.

Every path and number is checked before any file is read or any sifting starts, and the
messages name the flag the user typed (``-o results: not a writable folder``,
``argument --noise: -0.5: must be > 0``). ``--dirs`` depends on the channel count, so it is
checked right after the signals are built, still before sifting.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from .._limits import MAX_DIRS, MAX_TRIALS, check_memd_memory
from ..errors import HHTSimError
from ._common import (
    InFile,
    add_quiet,
    check_input_file,
    check_output_file,
    load_for_decomposition,
    made_output_dir,
    number,
)

__all__ = ["register"]

METHODS = ("na-memd", "memd", "emd", "eemd", "ceemdan")
#: A plausible musical tempo for ``--bpm``.
BPM_RANGE = (30.0, 300.0)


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
        check_input_file(path, "input")
    for path in args.files:
        info = motion_summary(read_bvh(path))
        if args.json:
            from ..io.jsonio import dumps

            print(dumps(info))
        else:
            print(format_summary(info))
            if len(args.files) > 1:
                print()
    return 0


def _add_method_flags(p, *, default_seed: int = 0) -> None:
    """--method, --dirs, --noise, --seed, --trials, --standardize, --quiet (both commands)."""
    p.add_argument("--method", choices=METHODS, default="na-memd")
    p.add_argument("--dirs", type=number(int, lo=1, hi=MAX_DIRS), default=None, metavar="K",
                   help="projection directions of (NA-)MEMD, at least the number of channels "
                        f"(NA-MEMD: signals + 2 noise) and at most {MAX_DIRS} (and what fits in "
                        "memory); default max(64, 2 x channels)")
    p.add_argument("--noise", type=number(float, lo=0.0, lo_open=True), default=0.1,
                   help="NA-MEMD noise std / signal std, > 0 (default 0.1; the paper: 0.08-0.1)")
    p.add_argument("--seed", type=number(int, lo=0), default=default_seed,
                   help=f"random seed, >= 0 (NA-MEMD noise, EEMD/CEEMDAN; default {default_seed})")
    p.add_argument("--trials", type=number(int, lo=1, hi=MAX_TRIALS), default=None,
                   help=f"ensemble size of eemd/ceemdan, 1 to {MAX_TRIALS} (default 100)")
    p.add_argument("--standardize", action=argparse.BooleanOptionalAction,
                   default=None, help="(NA-)MEMD: scale every channel to unit std before sifting "
                                      "(default: on when the channels mix units, e.g. degrees "
                                      "and metres)")
    add_quiet(p)


def _check_method_flags(args) -> None:
    """Flags that apply to one method only, before anything is read."""
    if args.dirs is not None and args.method not in ("na-memd", "memd"):
        raise HHTSimError(f"--dirs applies to memd and na-memd, not to --method {args.method}")
    if args.trials is not None and args.method not in ("eemd", "ceemdan"):
        raise HHTSimError(f"--trials applies to eemd and ceemdan, not to --method {args.method}")
    if args.standardize is not None and args.method not in ("na-memd", "memd"):
        raise HHTSimError(f"--standardize applies to memd and na-memd (EMD methods standardise "
                          f"each channel anyway), not to --method {args.method}")


def _check_dirs(args, n_channels: int, n_frames: int) -> None:
    """--dirs against the channel count, with the default explained, and the directions'
    memory against this machine's (before sifting)."""
    from ..analysis import n_decomposed_channels
    from ..hht.directions import default_n_dirs

    if args.method not in ("na-memd", "memd"):
        return
    total = n_decomposed_channels(args.method, n_channels)
    if args.dirs is not None and total > 1 and args.dirs < total:
        what = f"{total}" if total == n_channels else f"{total} ({n_channels} signal + {total - n_channels} noise for na-memd)"
        raise HHTSimError(
            f"--dirs {args.dirs}: must be at least the number of channels, {what}; leave it "
            f"out for the default max(64, 2 x channels) = {default_n_dirs(total)}")
    k = args.dirs if args.dirs is not None else default_n_dirs(total)
    flag = f"--dirs {k}" if args.dirs is not None else f"--dirs (default {k})"
    check_memd_memory(n_frames, total, k, flag)


def _method_kwargs(args) -> dict:
    if args.method == "na-memd":
        return {"noise_ratio": args.noise, "seed": args.seed, "n_dirs": args.dirs,
                "standardize": args.standardize}
    if args.method == "memd":
        return {"n_dirs": args.dirs, "standardize": args.standardize}
    out = {"seed": args.seed}
    if args.trials is not None:
        out["trials"] = args.trials
    return out


def _signals(to_signals, motion, args, **kw):
    """``to_signals`` of ``motion`` for --joints / --representation, its refusals in CLI words
    (the flag, not the Python API's ``joints=None``); run inside ``InFile`` for the file name."""
    if motion.n_frames and not np.ptp(motion.values, axis=0).any():
        raise HHTSimError(f"the clip does not move: all {motion.n_frames} frames hold the same pose "
                          "(a T-pose or rest pose only), so there is nothing to decompose; "
                          "`hhtsim info` describes it")
    try:
        return to_signals(motion, args.representation, joints=args.joints, **kw)
    except HHTSimError as exc:
        if "changes over time" not in str(exc):
            raise
        which = "all joints" if args.joints is None else f"--joints {args.joints}"
        raise HHTSimError(f"{which}: no rotation or position channel of these joints changes over "
                          "time in this clip; choose joints that move (e.g. --joints all)") from None


# ----------------------------------------------------------------------------------- analyze

def _add_analyze(sub) -> None:
    a = sub.add_parser(
        "analyze",
        help="Hilbert spectral analysis of one or more dances: spectra, WAFA, Fibonacci relation, beats",
    )
    a.add_argument("files", nargs="+", metavar="FILE.bvh")
    a.add_argument("--joints", default="root", help="joints to decompose (group or names; default root = the hips)")
    a.add_argument("--channel", default=None,
                   help="channel to plot, e.g. Xrotation (default: the one carrying the rhythm)")
    a.add_argument("--representation", choices=("euler", "rotvec"), default="euler",
                   help="euler (the paper's, default) or rotvec")
    a.add_argument("--positions", action="store_true", help="also decompose the joints' varying positions")
    _add_method_flags(a)
    a.add_argument("--separate", action="store_true",
                   help="decompose each file on its own (default: one joint decomposition, same fps needed)")
    a.add_argument("--audio", default=None, metavar="MUSIC", help="music file (ogg/wav/flac) for beat tracking")
    a.add_argument("--bpm", type=number(float, lo=BPM_RANGE[0], hi=BPM_RANGE[1]), default=None,
                   help=f"fixed tempo for the beat tracker, {BPM_RANGE[0]:g}-{BPM_RANGE[1]:g} BPM")
    a.add_argument("--beats-per-bar", type=number(int, lo=1, hi=32), default=4)
    a.add_argument("--beat-joints", default=None, metavar="JOINTS",
                   help="joints whose motion gives the beats without music (group or names, "
                        "e.g. feet; default all)")
    a.add_argument("--tempo-range", default=None, metavar="LO,HI",
                   help="preferred tempo range of motion beats, BPM (default 80,160)")
    a.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    a.add_argument("-o", "--output", required=True, metavar="OUTDIR")
    a.set_defaults(func=_cmd_analyze)


def _tempo_range(text):
    if text is None:
        return None
    try:
        lo, hi = (float(v) for v in text.split(","))
    except ValueError:
        raise HHTSimError(f"--tempo-range {text}: give two numbers LO,HI in BPM, e.g. 120,240") from None
    if not (BPM_RANGE[0] <= lo < hi <= BPM_RANGE[1] * 2):
        raise HHTSimError(f"--tempo-range {text}: need {BPM_RANGE[0]:g} <= LO < HI <= {2 * BPM_RANGE[1]:g}")
    return (lo, hi)


def _cmd_analyze(args) -> int:
    _check_method_flags(args)
    for path in args.files:
        check_input_file(path, "input")
    if args.audio is not None:
        check_input_file(args.audio, "--audio")
    tempo_range = _tempo_range(args.tempo_range)
    # a missing parent is refused as decompose -o refuses it; a failed run leaves no empty folder
    with made_output_dir(args.output, "-o") as out:
        return _analyze_into(args, out, tempo_range)


def _analyze_into(args, out: Path, tempo_range) -> int:
    from ..analysis import analyze_motions, format_comparison, write_analysis
    from ..motion.represent import to_signals

    motions, n_channels, n_frames = {}, {}, {}
    for path in args.files:
        label = Path(path).stem
        if label in motions:
            label = f"{label}_{len(motions) + 1}"
        with InFile(path):
            motions[label] = load_for_decomposition(path, keep_rest_frame=args.keep_rest_frame)
            # fail early, per file
            sig = _signals(to_signals, motions[label], args, include_positions=args.positions)
            n_channels[label], n_frames[label] = len(sig.channel_names), sig.n_frames
            if args.beat_joints is not None:
                from ..motion.groups import select_joints

                try:
                    select_joints(motions[label].skeleton, args.beat_joints)
                except HHTSimError as exc:
                    raise HHTSimError(f"--beat-joints {args.beat_joints}: {exc}") from None
    total = sum(n_channels.values()) if not args.separate else max(n_channels.values())
    _check_dirs(args, total, max(n_frames.values()))
    out.mkdir(parents=True, exist_ok=True)
    beat_options = {}
    if args.beat_joints is not None:
        beat_options["joints"] = args.beat_joints
    if tempo_range is not None:
        beat_options["tempo_range_bpm"] = tempo_range
    report = analyze_motions(
        motions, joints=args.joints, representation=args.representation,
        include_positions=args.positions, method=args.method, noise_ratio=args.noise,
        seed=args.seed, n_dirs=args.dirs, mode="separate" if args.separate else "joint",
        channel=args.channel, audio=args.audio, bpm=args.bpm, beats_per_bar=args.beats_per_bar,
        trials=args.trials, standardize=args.standardize, beat_options=beat_options or None,
        progress=True,
    )
    written = write_analysis(report, out, progress=True)
    print(format_comparison(report))
    for d in report.dances:
        print(f"\n{d.label} ({d.channel}): WAFA per IMF (Hz) " + " ".join(f"{f:.3g}" for f in d.wafa_hz))
        print(f"  Fibonacci triples holding: {int(np.sum(d.fibonacci.holds))}/{len(d.fibonacci.holds)}"
              + (f"; singular IMFs {[i + 1 for i in d.singular.indices]}" if d.singular.indices else ""))
        if d.beats.note:
            print(f"  beats: {d.beats.note}")
    print(f"\nwrote {len(written)} files to {args.output}: " + ", ".join(p.name for p in written.values()))
    return 0


# --------------------------------------------------------------------------------- decompose

def _add_decompose(sub) -> None:
    d = sub.add_parser("decompose", help="NA-MEMD / MEMD / EMD decomposition of a BVH file to .npz")
    d.add_argument("file", metavar="FILE.bvh")
    d.add_argument("--joints", default=None, help="a group (upper, lower, left_leg, ...) or comma-separated joint names")
    d.add_argument("--representation", choices=("rotvec", "euler"), default="rotvec")
    _add_method_flags(d)
    d.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    d.add_argument("-o", "--output", required=True, metavar="OUT.npz")
    d.set_defaults(func=_cmd_decompose)


def format_share(share: float) -> str:
    """An energy share as a percentage with three significant digits (0.00123 %, 45.9 %)."""
    pct = 100.0 * float(share)
    if pct == 0:
        return "0 %"
    return f"{pct:.3g} %" if pct >= 1e-4 else f"{pct:.2e} %"


def format_imf_table(summ, iters=None) -> str:
    """The IMF table of ``decompose``: frequency and energy share per IMF, then the trend."""
    lines = [f"{'IMF':>5} {'mean freq (Hz)':>15} {'energy share':>14}"]
    for k, (f, e) in enumerate(zip(summ.mean_freq_hz, summ.energy_share), start=1):
        lines.append(f"{k:>5} {f:>15.3g} {format_share(e):>14}")
    ratio = summ.trend_energy_ratio
    lines.append(f"{'trend':>5}  the slow rest after the last IMF (posture, drift): its variation "
                 f"around its mean holds {ratio:.3g} x the IMFs' energy")
    return "\n".join(lines)


def _cmd_decompose(args) -> int:
    from dataclasses import replace as dc_replace

    from ..hht.joint import decompose_together
    from ..hht.summary import imf_summary
    from ..motion.represent import to_signals

    _check_method_flags(args)
    check_input_file(args.file, "input")
    out = check_output_file(args.output, "-o", suffixes=(".npz",), inputs=(args.file,))
    with InFile(args.file):
        motion = load_for_decomposition(args.file, keep_rest_frame=args.keep_rest_frame)
        signals = _signals(to_signals, motion, args)
    _check_dirs(args, len(signals.channel_names), signals.n_frames)
    print(
        f"{args.file}: {signals.values.shape[0]} frames x {signals.values.shape[1]} channels "
        f"({args.representation}), {args.method}"
        + (" (rest frame 0 dropped)" if motion.meta.get("rest_frame_dropped") else "")
    )
    with InFile(args.file):
        (dec,) = decompose_together([signals], method=args.method, labels=[Path(args.file).stem],
                                    progress=True, **_method_kwargs(args))
    provenance = {
        "source": str(args.file), "joints": args.joints, "representation": args.representation,
        "rest_frame_dropped": bool(motion.meta.get("rest_frame_dropped")),
    }
    dec = dc_replace(dec, config={**dict(dec.config), "provenance": provenance})
    dec.save(out)
    summ = imf_summary(dec.imfs, dec.trend, dec.fps)
    print()
    print(format_imf_table(summ))
    iters = dec.stats.get("n_iterations")
    print(f"\n{dec.n_imfs} IMFs + trend" + (f", {iters} sifting iterations" if iters is not None else "") + f"; wrote {out}")
    return 0
