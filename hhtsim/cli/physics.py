"""``hhtsim check``, ``hhtsim repair`` and ``hhtsim model build``: the physics gate.

``check`` exits 0 when the motion passes, 1 when a metric is over its limit (a gate for
automated blend checks) and 2 on bad input, like every command.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import ParameterError
from ._common import (
    InFile,
    add_quiet,
    check_input_file,
    check_output_file,
    load_for_decomposition,
)

__all__ = ["register"]

#: The relative gate's factor when --source is given and the thresholds set none.


def register(sub) -> None:
    c = sub.add_parser(
        "check", help="replay a BVH on a MuJoCo humanoid: foot skating, penetration, PFC, root "
                      "wrench; exit 0 pass, 1 over thresholds, 2 bad input")
    c.add_argument("file", metavar="FILE.bvh")
    _common_flags(c)
    c.add_argument("--report", metavar="OUT.json", default=None, help="write the quality report (JSON)")
    c.add_argument("--plot", metavar="OUT.png", default=None,
                   help="draw the findings frame by frame (feet, skating, floor, self-penetration, "
                        "root force) with the limits")
    c.add_argument("--simulate", action="store_true",
                   help="also perform the clip on the simulated humanoid (hhtsim simulate, seconds "
                        "per second of motion) and gate its residual force and tracking error as "
                        "the report's 'simulation' group (in the verdict)")
    c.set_defaults(func=_cmd_check)

    r = sub.add_parser(
        "repair", help="footskate cleanup (plants locked, two-bone leg IK, root height), grounding "
                       "and self-penetration removal; writes the same skeleton and channels")
    r.add_argument("file", metavar="FILE.bvh")
    r.add_argument("-o", "--output", metavar="FIXED.bvh", required=True, help="the repaired BVH")
    _common_flags(r)
    r.add_argument("--report", metavar="OUT.json", default=None,
                   help="write the quality report of the repaired motion (JSON)")
    r.add_argument("--no-self", action="store_true", help="leave self-penetration alone")
    r.add_argument("--always", action="store_true",
                   help="clean up feet and self-contacts even where the gate passes them (by default "
                        "only what it fails is treated; without --source the clip's own sliding is "
                        "then walked back too)")
    r.add_argument("--lock-sliding", action="store_true",
                   help="also lock feet that stay on the floor while sliding too fast to count as contacts")
    r.add_argument("--method", choices=("kinematic", "simulate"), default="kinematic",
                   help="kinematic (default): plants locked, leg IK, grounding, limbs out of the "
                        "body; simulate: the physics-projected motion (the clip as the simulated "
                        "humanoid performs it, residual on), its deviation from the input reported")
    r.set_defaults(func=_cmd_repair)

    m = sub.add_parser("model", help="MuJoCo humanoids for BVH skeletons")
    msub = m.add_subparsers(dest="model_command", metavar="ACTION")
    msub.required = True
    b = msub.add_parser("build", help="build the MJCF humanoid of a BVH file's skeleton, fitted to its motion")
    b.add_argument("file", metavar="FILE.bvh")
    b.add_argument("-o", "--output", metavar="MODEL.xml", required=True)
    b.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    b.add_argument("--no-reference", action="store_true",
                   help="build from the skeleton alone (zero pose and proportions), not fitted to the motion")
    b.set_defaults(func=_cmd_model_build)


def _common_flags(p) -> None:
    p.add_argument("--model", metavar="MODEL.xml", default=None,
                   help="humanoid to replay on (default: a models/ humanoid of this skeleton, "
                        "else one fitted to this file)")
    p.add_argument("--thresholds", metavar="THRESHOLDS.toml", default=None,
                   help="detection settings and limits (keys of hhtsim.physics.Thresholds)")
    p.add_argument("--source", metavar="SOURCE.bvh", action="append", default=[],
                   help="an unedited clip on the same skeleton that the motion was made from "
                        "(repeatable): the relative gate, a metric fails where it exceeds the "
                        "worst source's by more than its margin (or breaks a limit the sources "
                        "keep), and where it adds self-penetration over them at matched frames")
    p.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    p.add_argument("--no-dynamics", action="store_true", help="skip the mj_inverse pass")
    add_quiet(p)


def _prepare(args):
    """Validate every path and option, then load: (motion, humanoid or None, thresholds)."""
    from ..physics.check import require_judgeable
    from ..physics.mjcf import load_model
    from ..physics.thresholds import Thresholds, read_thresholds

    check_input_file(args.file, "FILE.bvh")
    if args.model is not None:
        check_input_file(args.model, "--model")
    if args.thresholds is not None:
        check_input_file(args.thresholds, "--thresholds")
    for src in args.source:
        check_input_file(src, "--source")
    if getattr(args, "report", None) is not None:
        check_output_file(args.report, "--report", suffixes=(".json",), inputs=[args.file])
    if getattr(args, "plot", None) is not None:
        check_output_file(args.plot, "--plot", suffixes=(".png",), inputs=[args.file])
    if getattr(args, "output", None) is not None and args.func is _cmd_repair:
        check_output_file(args.output, "-o", suffixes=(".bvh",), inputs=[args.file])
    th = read_thresholds(args.thresholds) if args.thresholds is not None else Thresholds()
    body = load_model(args.model) if args.model is not None else None
    with InFile(args.file):
        motion = load_for_decomposition(args.file, keep_rest_frame=args.keep_rest_frame)
        require_judgeable(motion)  # no feet, or in place: refused before any body or replay
        if body is not None:
            body.check_motion(motion)
    sources = []
    for src in args.source:
        with InFile(src):
            m = load_for_decomposition(src, keep_rest_frame=args.keep_rest_frame)
            if not m.skeleton.same_layout(motion.skeleton):
                raise ParameterError(f"--source {src}: not the skeleton of {args.file} (the relative "
                                     "gate compares clips on one body); retarget it first")
            sources.append(m.replace(skeleton=motion.skeleton))
    if sources:
        th = th.replace(relative=True)
    return motion, body, th, sources


def _gate(args, motion, body, th, sources):
    """(humanoid, thresholds): the relative gate's source values when --source clips were
    given (each source checked on the motion's body, an error naming its file)."""
    from ..physics.check import humanoid_for, relative_thresholds

    body = humanoid_for(motion, body)
    reports = []
    for src, m in zip(args.source, sources):
        with InFile(src):
            reports.append(relative_thresholds(th.replace(sources={}), [m], body).sources)
    return body, (th.relative_to(reports) if reports else th)


def _cmd_check(args) -> int:
    from ..physics.check import check_motion

    from ..physics.check import humanoid_for

    motion, body, th, sources = _prepare(args)
    body = humanoid_for(motion, body)
    for src, m in zip(args.source, sources):
        with InFile(src):
            body.check_motion(m)
    with InFile(args.file):
        report = check_motion(motion, body, th, sources=sources or None, progress=not args.quiet,
                              dynamics=not args.no_dynamics)
    if getattr(args, "simulate", False):
        from .simulate import simulation_group

        with InFile(args.file):
            report, line = simulation_group(report, motion, body, source=str(args.file),
                                            sources=sources, source_names=args.source)
    print(_frames_line(args.file, motion))
    print(report.format_summary())
    if getattr(args, "simulate", False):
        print(f"simulation   {line}")
    if args.report:
        report.write(args.report)
        print(f"wrote {args.report}")
    if args.plot:
        from ..render.quality_plot import plot_quality

        print(f"wrote {plot_quality(report, args.plot, title=Path(args.file).name)}")
    return 0 if report.passed else 1


def _cmd_repair(args) -> int:
    from ..io.bvh import write_bvh
    from ..physics.repair import repair

    if args.method == "simulate":
        return _cmd_repair_simulate(args)
    motion, body, th, sources = _prepare(args)
    for src, m in zip(args.source, sources):
        if m.n_frames != motion.n_frames:
            raise ParameterError(f"--source {src}: {m.n_frames} frames, {args.file} {motion.n_frames}: "
                                 "repair with --source matches the contacts frame by frame; give "
                                 "the clip the file was made from, on its frames")
    body, th = _gate(args, motion, body, th, sources)
    with InFile(args.file):
        # with --source only what the file gets wrong over its sources is treated (their
        # contacts kept, their feet's own sliding left alone)
        fixed, info = repair(motion, body, th, self_penetration=not args.no_self,
                             lock_sliding=args.lock_sliding, dynamics=not args.no_dynamics,
                             progress=not args.quiet, sources=sources or None, only_failing=not args.always)
        write_bvh(fixed, args.output)
        print(_frames_line(args.file, motion, written=args.output))
        print(_format_repair(info))
        if not sources:
            print("note         without --source the gate alone tells an artefact from the dance: a "
                  "drift it passes is left, the clip's own sliding is walked back with one it fails; "
                  "--source CLEAN.bvh (the clip this file was made from) repairs only what it adds")
        print(f"wrote {args.output}")
        report = info["report"]
        print(report.format_summary())
        _hint_lock_sliding(report, args.lock_sliding)
        if args.report:
            _write_repaired_report(args.report, info)
            print(f"wrote {args.report}")
    return 0


def _cmd_repair_simulate(args) -> int:
    """``repair --method simulate``: the physics-projected motion, its deviation reported."""
    from ..io.bvh import write_bvh
    from ..physics.change import format_change
    from ..physics.simrepair import simulate_repair

    for flag, given in (("--source", bool(args.source)), ("--lock-sliding", args.lock_sliding),
                        ("--no-self", args.no_self), ("--always", args.always)):
        if given:
            raise ParameterError(f"{flag} applies to --method kinematic only (the simulation "
                                 "performs the whole clip)")
    motion, body, th, _ = _prepare(args)
    with InFile(args.file):
        fixed, info = simulate_repair(motion, body, th, dynamics=not args.no_dynamics,
                                      progress=not args.quiet)
        write_bvh(fixed, args.output)
    print(_frames_line(args.file, motion, written=args.output))
    dev, sim = info["deviation"], info["simulation"]
    print(f"repair       physics-projected (simulated, residual on): MPJPE against the input median "
          f"{dev['mpjpe_global_mm']['median']:.1f} mm, p95 {dev['mpjpe_global_mm']['p95']:.1f} mm, max "
          f"{dev['mpjpe_global_mm']['max']:.1f} mm (root-relative median "
          f"{dev['mpjpe_local_mm']['median']:.1f} mm); residual force RMS "
          f"{sim['residual_force']['pct_body_weight']['rms']:.1f} % of body weight")
    print(format_change(info))
    b, a = info["before"], info["after"]
    for k, label in (("skating_total_m", "skating total m"),
                     ("ground_penetration_max_mm", "floor penetration max mm"),
                     ("floating_mean_mm", "floating mm"), ("penalty", "penalty")):
        print(f"  {label:26s} {b[k]:10.4g} -> {a[k]:10.4g}")
    print(f"wrote {args.output}")
    print(info["report"].format_summary())
    if args.report:
        _write_repaired_report(args.report, info)
        print(f"wrote {args.report}")
    return 0


def _write_repaired_report(path, info: dict):
    """The repaired motion's quality report with the repair's ``displacement``, ``smoothness``
    and ``footlock`` (with ``--method simulate``: ``method``, ``deviation`` and ``simulation``)
    under ``"repair"`` (strict JSON: non-finite numbers as null)."""
    from ..io.jsonio import write_json

    extra = {k: info[k] for k in ("method", "displacement", "deviation", "smoothness", "footlock",
                                  "simulation") if k in info}
    return write_json(path, {**info["report"].to_json(), "repair": extra})


def _frames_line(path, motion, written=None) -> str:
    """``FILE: N frames at F fps``, saying so when the rest-pose frame 0 was dropped (it is
    judged as no pose of the dance, and a repaired file has one frame fewer than its input)."""
    line = f"{path}: {motion.n_frames} frames at {motion.fps:g} fps"
    if motion.meta.get("rest_frame_dropped"):
        into = f"; {written} has {motion.n_frames}" if written else ""
        line += (f"\nnote         frame 0 is a rest pose and was dropped ({motion.n_frames + 1} frames in "
                 f"the file{into}); --keep-rest-frame keeps it")
    return line


def _hint_lock_sliding(report, locked: bool) -> None:
    """After a repair that left the skate ratio over its limit: the option that treats it."""
    if not locked and any(f["metric"] == "skate_ratio" for f in report.failures):
        print("hint         feet on the floor still slide where they are low only by the world "
              "floor (off the clip's own floor level); --lock-sliding holds those runs too")


def _format_repair(info: dict) -> str:
    b, a = info["before"], info["after"]
    keys = [("skating_total_m", "skating total m"), ("skating_mm_per_contact_frame", "skating mm/frame"),
            ("slide_speed_median_m_s", "slide per plant m/s"),
            ("ground_penetration_max_mm", "floor penetration max mm"), ("floating_mean_mm", "floating mm"),
            ("self_penetration_max_mm", "self-penetration max mm"), ("penalty", "penalty")]
    lines = [(f"repair       {info['plants']} plants locked, {info['self_frames_fixed']} frames "
             f"of self-penetration treated; upper body changed {info['upper_body_rms_deg']:.2f} deg RMS")]
    if "displacement" in info:
        from ..physics.change import format_change

        lines.append(format_change(info))
    sep = info.get("separate")
    if sep is not None:
        lines.append(f"  arms out of the body: {len(sep['events'])} added contact(s) treated, "
                     f"{len(sep['left_alone'])} left alone; arms changed {sep['arm_change_rms_deg']:.2f} "
                     f"deg RMS, {sep['arm_change_max_deg']:.1f} max over {sep['frames_changed']} frames"
                     + ("" if sep["within_own_range"] else " (faster than the clip's own arm somewhere)"))
    if "footskate" in info:
        lines.append(f"  footskate cleanup: {info['footskate']}")
    if "self_penetration" in info:
        lines.append(f"  self-penetration: {info['self_penetration']}")
    fl = info.get("footlock") or {}
    if "drift_m" in fl and "release_halflife_s" not in fl:
        lines.append(f"  feet: drift walked back {fl['drift_m']:.3f} m by the last frame (root only)")
    elif "drift_m" in fl:
        lines.append(f"  feet: drift walked back {fl['drift_m']:.3f} m by the last frame; "
                     f"{100.0 * fl.get('locked_share', 0.0):.0f} % of plant steps locked in orientation "
                     f"(flat on the floor; the rest roll about heel or toes); released with a "
                     f"{fl['release_halflife_s']:.2f} s half-life")
    turns = info.get("plant_turns", {}).get("after")
    if turns and fl:
        n = sum(f["plant_steps"] for f in turns.values())
        over = sum(f["plant_steps_over_0_2_deg"] for f in turns.values())
        lines.append(f"  feet standing flat: {n} frame steps, {over} turning more than 0.2 deg (measured on the output)")
    for k, label in keys:
        lines.append(f"  {label:26s} {b[k]:10.4g} -> {a[k]:10.4g}")
    if "self_penetration_added_severity" in b:
        lines.append(f"  {'self-penetration added':26s} {b['self_penetration_added_severity']:10.4g} -> "
                     f"{a['self_penetration_added_severity']:10.4g} ratio-s over the sources")
    return "\n".join(lines)


def _cmd_model_build(args) -> int:
    from ..physics.anatomy import require_two_legs
    from ..physics.mjcf import build_model, save_model

    check_input_file(args.file, "FILE.bvh")
    out = check_output_file(args.output, "-o", suffixes=(".xml",), inputs=[args.file])
    with InFile(args.file):
        motion = load_for_decomposition(args.file, keep_rest_frame=args.keep_rest_frame)
        require_two_legs(motion.skeleton)  # a body without feet is of no use to the check
        body = build_model(motion.skeleton, reference=None if args.no_reference else motion,
                           name=Path(args.output).stem)
        save_model(body, out)
    m = body.model()
    fitted = "fitted to the clip" if any(body.build.get("feet_fitted", {}).values()) else "from the rig alone"
    print(f"{args.file}: {body.skeleton.n_joints} joints -> {m.nbody - 1} bodies, {m.njnt} joints "
          f"({m.nq} qpos), {m.ngeom - 1} geoms, {body.build['n_excludes']} excluded pairs")
    print(f"height {body.height_m:.3f} m, mass {body.mass_kg:.1f} kg (density "
          f"{body.build['density_kg_m3']:g} kg/m^3), feet {fitted}, rest pose: "
          f"{body.build['rest_pose']['pose']}")
    print(f"wrote {out}")
    return 0


# --- ``hhtsim blend --check --repair`` (hooked into cli/blend.py's post steps) ---------------

BLEND_MODEL = "humanoid.xml"
BLEND_QUALITY = "quality.json"
BLEND_REPAIRED = "repaired.bvh"
BLEND_REPAIRED_QUALITY = "repaired_quality.json"
BLEND_QUALITY_PLOT = "quality.png"  # the delivered motion's findings, frame by frame


def add_blend_arguments(b) -> None:
    """``--check`` and ``--repair`` for ``hhtsim blend``."""
    b.add_argument("--check", action="store_true",
                   help="replay the blend on a humanoid fitted to the base dance and judge it with "
                        "the scenario's [check] table: OUTDIR/quality.json, quality.png, "
                        "humanoid.xml; exit 1 when it fails")
    b.add_argument("--repair", action="store_true",
                   help="also repair it (implies --check): OUTDIR/repaired.bvh and "
                        "OUTDIR/repaired_quality.json; the gate is then the repaired motion's")
    b.add_argument("--lock-sliding", action="store_true",
                   help="with --repair: also lock feet that slide on the floor too fast to count as contacts")


def check_blend_arguments(args) -> None:
    """Before the blend runs: the scenario's [check] table must be valid thresholds (with or
    without --check: a typo there should not wait for the day --check is added), and with
    --check the base dance must be one the check can judge (two feet, root translation)."""
    if getattr(args, "lock_sliding", False) and not getattr(args, "repair", False):
        from ._common import UsageError

        raise UsageError("hhtsim blend: --lock-sliding needs --repair (see --help)")
    from ..io.bvh import read_bvh
    from ..io.scenario import load_scenario
    from ..physics.check import require_judgeable
    from ..physics.thresholds import Thresholds

    scenario = load_scenario(args.scenario)
    args.physics_thresholds = Thresholds.from_dict(scenario.check, source=f"{args.scenario} [check]")
    if not (getattr(args, "check", False) or getattr(args, "repair", False)):
        return
    # the blend takes the base dance's skeleton: refuse it now, not after the blend is made
    path = scenario.resolve_inputs(getattr(args, "data", None))[scenario.base]
    try:
        require_judgeable(read_bvh(path))
    except ParameterError as exc:
        raise ParameterError(f"--check: [inputs.{scenario.base}] {path}: {exc}") from None


def blend_check_step(args, result, written) -> None:
    """Check (and with --repair, repair) the blend; records the gate in ``written``.

    Writes OUTDIR/humanoid.xml (``written["model"]``, fitted to the base dance's unedited
    clip), OUTDIR/quality.json, and with --repair OUTDIR/repaired.bvh and
    OUTDIR/repaired_quality.json (``written["repaired_bvh"]``); ``written["quality"]`` is the
    report of the delivered motion, drawn in OUTDIR/quality.png (``written["quality_plot"]``),
    ``written["gate"]`` 0 (pass) or 1 (fail).
    """
    from ..io.bvh import write_bvh
    from ..physics.check import check_motion, humanoid_for_blend
    from ..physics.mjcf import save_model
    from ..physics.repair import repair
    from ..render.quality_plot import plot_quality

    progress = not getattr(args, "quiet", False)
    out = Path(written["bvh"]).parent
    body = humanoid_for_blend(result)
    written["model"] = save_model(body, out / BLEND_MODEL)
    th = args.physics_thresholds
    report = check_motion(result.motion, body, th, progress=progress,
                          sources=list(result.sources.values()) if th.relative else None)
    th = report.thresholds
    written["quality"] = report.write(out / BLEND_QUALITY)
    print(f"\ncheck of the blend on a {body.height_m:.2f} m, {body.mass_kg:.0f} kg humanoid fitted to "
          f"{result.base}:")
    print(report.format_summary())
    delivered = report
    if getattr(args, "repair", False):
        # relative to the aligned dances: only the contacts and sliding the blend adds
        fixed, info = repair(result.motion, body, th, lock_sliding=getattr(args, "lock_sliding", False),
                             progress=progress, sources=list(result.sources.values()))
        written["repaired_bvh"] = write_bvh(fixed, out / BLEND_REPAIRED)
        delivered = info["report"]
        written["quality"] = _write_repaired_report(out / BLEND_REPAIRED_QUALITY, info)
        print("\n" + _format_repair(info))
        print(delivered.format_summary())
        _hint_lock_sliding(delivered, getattr(args, "lock_sliding", False))
        print(f"wrote {written['repaired_bvh']} and {written['quality']}")
    else:
        print(f"wrote {written['quality']}")
    what = "repaired blend" if delivered is not report else "blend"
    written["quality_plot"] = plot_quality(delivered, out / BLEND_QUALITY_PLOT,
                                           title=f"{result.report['scenario']['name']}: {what}")
    print(f"wrote {written['quality_plot']}")
    written["gate"] = 0 if delivered.passed else 1


def blend_gate_step(args, result, written) -> int:
    """Last post step: the exit status of --check (1 when the delivered motion fails)."""
    return int(written.get("gate", 0))
