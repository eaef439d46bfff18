"""``hhtsim simulate FILE.bvh -o OUTDIR``: perform a clip on a simulated MuJoCo humanoid.

Writes ``simulated.bvh`` (the physics-projected motion, same skeleton and channels),
``simulation.json`` (``"format": "hhtsim.simulation"``, strict JSON), ``simulation.png``
(the figures frame by frame) and ``simhumanoid.xml`` (the simulation model's MJCF).
"""

from __future__ import annotations

import time

from ._common import InFile, add_quiet, check_input_file, load_for_decomposition, made_output_dir, number

__all__ = ["add_blend_simulate_argument", "blend_simulate_step", "register", "simulation_group"]


def register(sub) -> None:
    s = sub.add_parser(
        "simulate", help="perform a BVH on a simulated humanoid (inverse-dynamics + PD tracking, "
                         "a residual root wrench as the measure): simulated BVH, report, plot")
    s.add_argument("file", metavar="FILE.bvh")
    s.add_argument("-o", "--output", metavar="OUTDIR", required=True,
                   help="folder for simulated.bvh, simulation.json, simulation.png and simhumanoid.xml")
    s.add_argument("--no-residual", action="store_true",
                   help="no root residual: the character balances on its own; falls are reported")
    s.add_argument("--mass", metavar="KG", type=number(float, lo=20, hi=300), default=None,
                   help="body mass in kg (default: BMI 22 x height^2)")
    s.add_argument("--model", metavar="MODEL.xml", default=None,
                   help="replay humanoid to start from (default: a models/ humanoid of this "
                        "skeleton, else one built for it)")
    s.add_argument("--floor", choices=("clip", "model"), default="clip",
                   help="the floor: the clip's own level, where its planted soles stand (default), "
                        "or the body's calibrated z = 0 (a clip lowered as a whole needs the residual)")
    s.add_argument("--seconds", metavar="S", type=number(float, lo=0, lo_open=True), default=None,
                   help="simulate only the first S seconds")
    s.add_argument("--keep-rest-frame", action="store_true", help="do not drop a detected rest-pose frame 0")
    s.add_argument("--no-plot", action="store_true", help="do not draw simulation.png")
    add_quiet(s)
    s.set_defaults(func=_cmd_simulate)


def add_blend_simulate_argument(b) -> None:
    """``--simulate`` for ``hhtsim blend``."""
    b.add_argument("--simulate", action="store_true",
                   help="perform the blend on a simulated humanoid fitted to the base dance "
                        "(residual on): OUTDIR/simulated.bvh, simulation.json, simulation.png")


def blend_simulate_step(args, result, written) -> None:
    """Simulate the blend (``written["simulated_bvh"]``, ``["simulation"]``, ``["simulation_plot"]``)."""
    from pathlib import Path

    from ..physics.check import humanoid_for_blend
    from ..physics.simmodel import build_sim_model

    out = Path(written["bvh"]).parent
    sim = build_sim_model(result.motion, humanoid=humanoid_for_blend(result))
    paths = _simulate_and_write(result.motion, sim, out, source=str(written["bvh"]),
                                residual=True, plot=True, progress=not getattr(args, "quiet", False))
    written.update(paths)
    print(f"\nsimulation of the blend: {paths['line']}")


def simulation_group(report, motion, body, *, source: str, sources=(), source_names=()):
    """(the quality report with its gated ``simulation`` group, a summary line) for
    ``check --simulate`` (:func:`hhtsim.physics.simgate.with_simulation`; with ``sources``,
    Motions on the body's skeleton, the relative gate)."""
    from ..motion.groups import detect_naming
    from ..physics.simgate import GATE_FLOOR, with_simulation
    from ..physics.simmodel import build_sim_model
    from ..physics.simreport import simulation_report, simulation_summary
    from ..physics.simulate import simulate

    def perform(m, name):
        sim = build_sim_model(m, humanoid=body, floor=GATE_FLOOR)
        t0 = time.perf_counter()
        result = simulate(m, sim)
        return simulation_report(m, result, source=name, compute_s=time.perf_counter() - t0)

    rep = perform(motion, source)
    srcs = []
    for m, name in zip(sources, source_names):
        with InFile(name):
            srcs.append(simulation_summary(perform(m, name)))
    gated = with_simulation(report, simulation_summary(rep), sources=srcs or None,
                            family=detect_naming(body.skeleton))
    g = gated.simulation
    kind = "relative to the sources" if srcs else "for 1.70 m"
    line = (f"{g['verdict'].upper()}  MPJPE median {rep['tracking_mm']['global']['median']:.1f} mm, "
            f"residual force RMS {rep['residual_force']['pct_body_weight']['rms']:.1f} % of body weight "
            f"(p95 {rep['residual_force']['pct_body_weight']['p95']:.1f} %; limits "
            f"{g['limits']['sim_residual_force_rms_pct_bw']:.3g} %, "
            f"{g['limits']['sim_mpjpe_global_median_mm']:.3g} mm {kind})")
    return gated, line


def _simulate_and_write(motion, sim, out, *, source: str, residual: bool, plot: bool,
                        progress: bool) -> dict:
    """Simulate, write simulated.bvh, simulation.json (and .png); the paths and a summary line."""
    from ..io.bvh import write_bvh
    from ..io.jsonio import write_json
    from ..physics.simreport import simulation_report
    from ..physics.simulate import simulate

    t0 = time.perf_counter()
    result = simulate(motion, sim, residual=residual, progress=progress)
    compute_s = time.perf_counter() - t0
    report = simulation_report(motion, result, source=source, compute_s=compute_s)
    from ..io.atomic import atomic_write_text

    paths = {"simulated_bvh": write_bvh(result.motion, out / "simulated.bvh"),
             "simulation": write_json(out / "simulation.json", report),
             "sim_model": atomic_write_text(out / "simhumanoid.xml", sim.xml)}
    if plot:
        from ..render.sim_plot import plot_simulation

        paths["simulation_plot"] = plot_simulation(report, out / "simulation.png")
    tr = report["tracking_mm"]["global"]["median"]
    rf = report["residual_force"]["pct_body_weight"]["rms"]
    falls = report["falls"]
    when = (" at " + ", ".join(f"{f['time_s']:.2f} s" for f in falls[:5])) if falls else ""
    paths["line"] = (f"{motion.n_frames} frames simulated; MPJPE median {tr:.1f} mm, residual "
                     f"force RMS {rf:.1f} % of body weight, {len(falls)} fall(s){when}; "
                     f"{report['compute_s_per_motion_s']:.3f} s of compute per s of motion -> {out}")
    return paths


def _cmd_simulate(args) -> int:
    from ..errors import ParameterError
    from ..physics.check import require_judgeable
    from ..physics.mjcf import load_model
    from ..physics.simmodel import build_sim_model

    check_input_file(args.file, "FILE.bvh")
    if args.model is not None:
        check_input_file(args.model, "--model")
    body = load_model(args.model) if args.model is not None else None
    with InFile(args.file):
        motion = load_for_decomposition(args.file, keep_rest_frame=args.keep_rest_frame)
        require_judgeable(motion)
        if args.seconds is not None:
            motion = motion.with_values(motion.values[: max(3, int(round(args.seconds * motion.fps)))])
        if motion.n_frames < 3:
            raise ParameterError(f"{args.file}: {motion.n_frames} frames; a simulation needs >= 3")
        if body is not None:
            body.check_motion(motion)
    with made_output_dir(args.output) as out:
        with InFile(args.file):
            sim = build_sim_model(motion, mass_kg=args.mass, humanoid=body, floor=args.floor)
            paths = _simulate_and_write(motion, sim, out, source=str(args.file),
                                        residual=not args.no_residual, plot=not args.no_plot,
                                        progress=not args.quiet)
    print(f"{args.file}: {paths['line']}")
    return 0
