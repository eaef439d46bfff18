"""``hhtsim render FILE.bvh -o out.mp4|out.png``: headless previews of the checked humanoid.

An ``.mp4`` output is a video (H.264); a ``.png`` output a contact sheet of ``--shots`` time
shots (one shot: a still). ``--compare`` puts more motions side by side in one video.
Every path and option is checked before the replay and the rendering start.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from .._limits import MAX_DURATION_S, MAX_FPS, MAX_SHOTS, MAX_SIZE_PX, MIN_SIZE_PX
from ..errors import HHTSimError
from ._common import (
    InFile,
    add_quiet,
    check_input_file,
    check_output_file,
    load_for_decomposition,
    number,
)

__all__ = [
    "add_blend_render_arguments",
    "add_render_arguments",
    "blend_render_step",
    "check_blend_render",
    "parse_size",
    "register",
    "render_outputs",
]

_VIEWS = ("follow", "fixed", "front", "side", "top")  # hhtsim.render.camera.VIEWS (no GL import)
_BACKENDS = ("pyrender", "mujoco")


def parse_size(text: str) -> tuple[int, int]:
    """``640x480`` -> (640, 480); an argparse ``type=`` (errors name the value)."""
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise argparse.ArgumentTypeError(f"{text!r}: use WIDTHxHEIGHT in pixels, e.g. 640x480")
    w, h = int(m.group(1)), int(m.group(2))
    if not (MIN_SIZE_PX <= w <= MAX_SIZE_PX and MIN_SIZE_PX <= h <= MAX_SIZE_PX):
        raise argparse.ArgumentTypeError(
            f"{text}: width and height must be {MIN_SIZE_PX} to {MAX_SIZE_PX} pixels")
    return w, h


def add_render_arguments(p, *, sizes: str = "640x480 for videos, 240x320 per shot for sheets") -> None:
    """The look-and-range options shared by ``render`` and ``blend --render``."""
    p.add_argument("--size", type=parse_size, default=None, metavar="WxH",
                   help=f"picture size in pixels, each {MIN_SIZE_PX} to {MAX_SIZE_PX} "
                        f"(default {sizes})")
    p.add_argument("--view", choices=_VIEWS, default="follow",
                   help="camera: follow the dancer (default), fixed, front, side or top")
    p.add_argument("--backend", choices=_BACKENDS, default="pyrender",
                   help="pyrender (trimesh meshes, shadows; default, 1.5-1.7x as fast as mujoco in "
                        "the README's benchmark) or mujoco (mujoco.Renderer, no shadows)")


def register(sub) -> None:
    r = sub.add_parser(
        "render",
        help="render a motion on its MuJoCo humanoid: MP4 video or PNG contact sheet, with physics overlays",
        description="Replay FILE.bvh on its MuJoCo humanoid and render it offscreen (EGL or OSMesa; "
                    "no display needed): -o NAME.mp4 writes a video, -o NAME.png a contact sheet. "
                    "--report draws a quality report's findings (feet in contact green, sliding "
                    "red, self-penetration violet, floor penetration marked, caption).",
    )
    r.add_argument("file", metavar="FILE.bvh")
    r.add_argument("-o", "--output", required=True, metavar="OUT.mp4|OUT.png")
    r.add_argument("--report", metavar="REPORT.json", default=None,
                   help="quality report of FILE.bvh (hhtsim check) to draw")
    r.add_argument("--model", metavar="MODEL.xml", default=None,
                   help="humanoid to replay on (hhtsim model build; default: built for the file)")
    r.add_argument("--ghost", metavar="SOURCE.bvh", default=None,
                   help="draw this motion as a translucent ghost (e.g. the source of a blend)")
    r.add_argument("--ghost-start", type=number(float, lo=0), default=None, metavar="S",
                   help="second of SOURCE.bvh shown with FILE.bvh's first frame (default: where the "
                        "blend took its span of SOURCE.bvh when FILE.bvh sits beside that blend's "
                        "blend.json, else 0)")
    r.add_argument("--compare", nargs="+", metavar="B.bvh", default=None,
                   help="more motions side by side with FILE.bvh in one video (e.g. blend repaired)")
    add_render_arguments(r)
    r.add_argument("--fps", type=number(float, lo=0, lo_open=True, hi=MAX_FPS), default=None,
                   help=f"video frame rate, > 0 and <= {MAX_FPS:g} (default: the motion's)")
    r.add_argument("--start", type=number(float, lo=0, hi=MAX_DURATION_S), default=None, metavar="S",
                   help=f"first second to show, 0 to {MAX_DURATION_S:g} (default 0)")
    r.add_argument("--end", type=number(float, lo=0, lo_open=True, hi=MAX_DURATION_S), default=None,
                   metavar="S", help=f"last second to show, <= {MAX_DURATION_S:g} (default: the end)")
    r.add_argument("--shots", type=number(int, lo=1, hi=MAX_SHOTS), default=6,
                   help=f"time shots in a PNG contact sheet, 1 to {MAX_SHOTS} (default 6; 1 = a still)")
    r.add_argument("--no-caption", action="store_true", help="no time/findings caption on video frames")
    r.add_argument("--no-antialias", action="store_true",
                   help="no 4x multisampling (pyrender): about twice as fast in software GL")
    r.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    add_quiet(r)
    r.set_defaults(func=_cmd_render)


def _load(path, flag: str, keep_rest_frame: bool):
    check_input_file(path, flag)
    with InFile(path):
        return load_for_decomposition(path, keep_rest_frame=keep_rest_frame)


def _read_report(path, motion, flag: str = "--report"):
    from ..physics.report import read_report

    check_input_file(path, flag)
    with InFile(path):
        report = read_report(path)
    if not report.matches(motion):
        raise HHTSimError(f"{flag} {path}: this report is of another motion, not of the file "
                          f"rendered ({motion.n_frames} frames at {motion.fps:g} fps); "
                          "make one with `hhtsim check` on that file")
    return report


def _check_times(args, duration_s: float) -> None:
    if args.start is not None and args.start >= duration_s:
        raise HHTSimError(f"--start {args.start:g}: the clip is only {duration_s:.2f} s long")
    if args.start is not None and args.end is not None and args.end <= args.start:
        raise HHTSimError(f"--end {args.end:g} must be after --start {args.start:g}")


def _cmd_render(args) -> int:
    inputs = [args.file, args.ghost, *(args.compare or []), args.report, args.model]
    out = check_output_file(args.output, "-o", suffixes=(".mp4", ".png"), inputs=inputs)
    video = out.suffix.lower() == ".mp4"
    if args.compare and not video:
        raise HHTSimError(f"-o {args.output}: --compare makes a video; use a name ending in .mp4")
    if video and args.size is not None and (args.size[0] % 2 or args.size[1] % 2):
        raise HHTSimError(f"--size {args.size[0]}x{args.size[1]}: an MP4 needs an even width and height")
    if not video and args.fps is not None:
        raise HHTSimError("--fps applies to videos; -o names a PNG contact sheet")
    motion = _load(args.file, "FILE.bvh", args.keep_rest_frame)
    _check_times(args, motion.duration_s)
    report = _read_report(args.report, motion) if args.report is not None else None
    humanoid = None
    if args.model is not None:
        from ..physics.mjcf import load_model

        check_input_file(args.model, "--model")
        with InFile(args.model):
            humanoid = load_model(args.model)
            humanoid.check_motion(motion)
    if args.ghost_start is not None and args.ghost is None:
        raise HHTSimError("--ghost-start applies to --ghost; give the ghost's SOURCE.bvh too")
    ghost = _load(args.ghost, "--ghost", args.keep_rest_frame) if args.ghost is not None else None
    if ghost is not None:
        ghost = _ghost_in_step(ghost, args, motion)
    others = [_load(p, "--compare", args.keep_rest_frame) for p in (args.compare or [])]
    written = render_outputs(motion, out, args, report=report, humanoid=humanoid, ghost=ghost,
                             compare=others, labels=[Path(p).stem for p in [args.file, *(args.compare or [])]])
    print(f"wrote {written}")
    return 0


def blend_span_start(blend_bvh, source_bvh, motion) -> float | None:
    """Where the blend that wrote ``blend_bvh`` (a ``blend.json`` beside it describing
    ``motion``: same frames and fps) took its span of ``source_bvh``: the span's start in
    seconds of the source (after its dropped rest frame); None when nothing says so."""
    from ..io.jsonio import loads_strict

    js = Path(blend_bvh).with_name("blend.json")
    try:
        rep = loads_strict(js.read_text())
        out = rep["output"]
        if rep.get("format") != "hhtsim.blend" or int(out["n_frames"]) != motion.n_frames \
                or abs(float(out["fps"]) - motion.fps) > 1e-6:
            return None  # another motion's blend.json
        src = Path(source_bvh).resolve()
        for spec in rep["inputs"].values():
            if Path(spec["path"]).resolve() == src:
                return float(spec["clip_s"][0])
    except (OSError, ValueError, KeyError, TypeError, IndexError, HHTSimError):
        return None  # no blend.json, or not one hhtsim wrote: the ghost starts at 0
    return None


def _ghost_in_step(ghost, args, motion):
    """The ghost from ``--ghost-start`` (or the blend's span start) on, so that it moves in
    step with a blend of a later span of it."""
    start = args.ghost_start
    if start is None:
        start = blend_span_start(args.file, args.ghost, motion) or 0.0
        if start:
            js = Path(args.file).with_name("blend.json")
            print(f"ghost {args.ghost} from t = {start:g} s (the span {js} took; --ghost-start sets another)")
    if start >= ghost.duration_s:
        raise HHTSimError(f"--ghost-start {start:g}: {args.ghost} is only {ghost.duration_s:.2f} s long")
    first = int(round(start * ghost.fps))
    return ghost.with_values(ghost.values[first:]) if first else ghost


def render_outputs(motion, out: Path, args, *, report=None, humanoid=None, ghost=None,
                   compare=(), labels=None) -> Path:
    """Render ``motion`` to ``out`` (.mp4 video or .png contact sheet) as ``args`` says."""
    from ..render import video as v

    progress = not getattr(args, "quiet", False)
    common = {"view": args.view, "backend": args.backend,
                  "start_s": getattr(args, "start", None), "end_s": getattr(args, "end", None)}
    if out.suffix.lower() == ".png":
        return v.render_contact_sheet(motion, out, n_shots=getattr(args, "shots", 6), report=report,
                                      ghost=ghost, humanoid=humanoid, size=args.size or (240, 320),
                                      progress=progress, **common)
    captions = not getattr(args, "no_caption", False)
    common["antialias"] = not getattr(args, "no_antialias", False)
    if compare:
        n = 1 + len(compare)
        size = args.size or (min(640 * n, 1920), 480)
        return v.render_comparison([motion, *compare], labels, out, reports=[report] + [None] * len(compare),
                                   humanoids=[humanoid] + [None] * len(compare), size=size,
                                   fps=getattr(args, "fps", None), captions=captions, progress=progress,
                                   **common)
    return v.render_video(motion, out, report=report, ghost=ghost, humanoid=humanoid,
                          size=args.size or (640, 480), fps=getattr(args, "fps", None),
                          captions=captions, progress=progress, **common)


# --------------------------------------------------------------------------- blend --render

#: What ``hhtsim blend --render`` writes into the blend's output folder.
BLEND_PREVIEW = "preview.mp4"
BLEND_SHEET = "contact_sheet.png"
BLEND_SPECTRUM = "spectrum.png"  # the edited decomposition's Hilbert spectrum
BLEND_STACKED = "contact_sheet_stacked.png"  # the dances, the result and the base at the same times


def add_blend_render_arguments(b) -> None:
    """``hhtsim blend``'s ``--render`` flags."""
    b.add_argument("--render", action="store_true",
                   help=f"also write OUTDIR/{BLEND_PREVIEW} and OUTDIR/{BLEND_SHEET} of the result "
                        "(checked and repaired when those steps ran), the base dance as a ghost, "
                        f"OUTDIR/{BLEND_STACKED} (the dances, the result and the base at the same times), "
                        f"and OUTDIR/{BLEND_SPECTRUM}, the blend's Hilbert spectrum")
    b.add_argument("--render-size", type=parse_size, default=None, metavar="WxH",
                   help=f"preview video size, each {MIN_SIZE_PX} to {MAX_SIZE_PX} pixels (default "
                        "640x480; the sheet's shots are 240x320)")


def check_blend_render(args) -> None:
    """``blend --render``'s checks before the blend runs: a GL platform library is present,
    the size suits an MP4."""
    from ..render.offscreen import check_platform_libraries

    size = getattr(args, "render_size", None)
    if size is not None and (size[0] % 2 or size[1] % 2):
        raise HHTSimError(f"--render-size {size[0]}x{size[1]}: an MP4 needs an even width and height")
    check_platform_libraries()


def blend_render_step(args, result, written) -> None:
    """The ``blend --render`` post step: a preview video and contact sheet of the delivered
    motion, with the base dance as a ghost.

    The delivered motion is ``written["delivered_motion"]`` (a Motion) when an earlier step
    put it there, else the repaired BVH (``written["repaired_bvh"]``), else the blend;
    ``written["quality"]`` (its quality report) adds the overlays and ``written["model"]`` (an
    MJCF humanoid) is the model it was checked on. A report matches the BVH as read back (the
    fingerprint allows for the 10 digits the file holds); one that does not describe the
    delivered motion is replaced by a check of it on the same model, with a note. Adds
    ``written["preview"]``, ``written["contact_sheet"]`` and ``written["spectrum"]`` (the Hilbert
    spectrum of the edited decomposition).
    """
    from .._progress import note
    from ..io.bvh import read_bvh
    from ..physics.check import check_motion
    from ..physics.mjcf import load_model
    from ..physics.report import read_report
    from ..render import video as v

    progress = not getattr(args, "quiet", False)
    out_dir = Path(written["bvh"]).parent
    motion = written.get("delivered_motion")
    if motion is None:
        motion = read_bvh(written["repaired_bvh"]) if written.get("repaired_bvh") else result.motion
    humanoid = load_model(written["model"]) if written.get("model") else None
    report = None
    if written.get("quality"):
        report = read_report(written["quality"])
        if not report.matches(motion):
            note(f"{Path(written['quality']).name} does not describe the delivered motion: "
                 "overlays from a check of it (without inverse dynamics)")
            report = check_motion(motion, humanoid, report.thresholds, progress=False, dynamics=False)
    clip = v.prepare_clip(motion, humanoid=humanoid, report=report, progress=progress)
    base = result.sources.get(result.base) if getattr(result, "sources", None) else None
    ghost = v.prepare_clip(base, humanoid=clip.humanoid, progress=progress) if base is not None else None
    written["preview"] = v.render_video(clip, out_dir / BLEND_PREVIEW, ghost=ghost, progress=progress,
                                        size=getattr(args, "render_size", None) or (640, 480))
    written["contact_sheet"] = v.render_contact_sheet(clip, out_dir / BLEND_SHEET, progress=progress)
    if getattr(result, "sources", None):
        # the dances it is made of above, the base below: what went where, at the same instants
        others = [n for n in result.sources if n != result.base]
        rows = [result.sources[n] for n in others] + [clip]
        labels = others + ["result"]
        if result.base in result.sources:
            rows.append(result.sources[result.base])
            labels.append(f"{result.base} (base)")
        written["contact_sheet_stacked"] = v.render_stacked_sheet(
            rows, labels, out_dir / BLEND_STACKED, humanoid=clip.humanoid, progress=progress)
    from ..render.plots import plot_decomposition_spectrum

    written["spectrum"] = plot_decomposition_spectrum(result.result, out_dir / BLEND_SPECTRUM,
                                                      figsize=(9.0, 4.5), dpi=100)
    sheets = ", ".join(str(written[k]) for k in ("contact_sheet", "contact_sheet_stacked") if k in written)
    print(f"wrote {written['preview']}, {sheets} and {written['spectrum']}")
