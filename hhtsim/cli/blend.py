"""``hhtsim blend SCENARIO.toml``: run a blend scenario -> ``blend.bvh`` and ``blend.json``.

``_cmd_blend`` is: validate (paths and options, before any heavy work) -> ``run_blend`` ->
``write_blend`` -> the post steps. Other commands' features hook in here with small local
edits: :func:`_add_post_step_arguments` (their flags), :func:`_validate_post_steps` (checks
before heavy work) and :func:`post_steps` (what runs after the blend is written).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

from ..errors import HHTSimError
from ._common import add_quiet, check_output_dir, check_output_file, made_output_dir

__all__ = ["default_cache_dir", "post_steps", "register"]

#: A post step: ``step(args, result, written) -> exit status or None`` where ``result`` is the
#: :class:`~hhtsim.edit.blend.BlendResult` and ``written`` maps "bvh"/"json" to the files.
PostStep = Callable[..., "int | None"]


def default_cache_dir() -> Path:
    """$HHTSIM_CACHE, else $XDG_CACHE_HOME/hhtsim/decompositions, else ~/.cache/hhtsim/decompositions."""
    env = os.environ.get("HHTSIM_CACHE")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "hhtsim" / "decompositions"


def register(sub) -> None:
    b = sub.add_parser(
        "blend",
        help="blend dances by a scenario file (IMF and trend operations): blend.bvh + blend.json",
        description="Blend dances as a scenario file says: align, retarget, decompose (NA-MEMD, "
                    "cached), apply the operations, rebuild; writes OUTDIR/blend.bvh and OUTDIR/blend.json.",
    )
    b.add_argument("scenario", metavar="SCENARIO.toml")
    b.add_argument("--data", metavar="DIR", default=None,
                   help="data root that input file names are relative to (default $HHTSIM_DATA)")
    b.add_argument("-o", "--output", metavar="OUTDIR", default=None,
                   help="output folder (default blend_<scenario name>)")
    b.add_argument("--cache", metavar="DIR", default=None,
                   help=f"decomposition cache folder (default $HHTSIM_CACHE or {default_cache_dir()})")
    b.add_argument("--no-cache", action="store_true", help="decompose without the cache")
    add_quiet(b)
    _add_post_step_arguments(b)
    b.set_defaults(func=_cmd_blend)


def _add_post_step_arguments(b) -> None:
    """Flags of the steps that run after the blend (``--check --repair``, ``--render``)."""
    from .physics import add_blend_arguments

    add_blend_arguments(b)
    from .render import add_blend_render_arguments

    add_blend_render_arguments(b)
    from .simulate import add_blend_simulate_argument

    add_blend_simulate_argument(b)


def _validate_post_steps(args) -> None:
    """Checks of the post steps' flags, run before any heavy work."""
    from .physics import check_blend_arguments

    check_blend_arguments(args)
    if getattr(args, "render", False):
        from .render import check_blend_render

        check_blend_render(args)


def post_steps(args) -> list[PostStep]:
    """The steps to run after ``blend.bvh`` and ``blend.json`` are written, in order."""
    steps: list[PostStep] = []
    if getattr(args, "check", False) or getattr(args, "repair", False):
        from .physics import blend_check_step

        steps.append(blend_check_step)
    if getattr(args, "simulate", False):
        from .simulate import blend_simulate_step

        steps.append(blend_simulate_step)
    if getattr(args, "render", False):  # last: it shows what the steps before delivered
        from .render import blend_render_step

        steps.append(blend_render_step)
    if getattr(args, "check", False) or getattr(args, "repair", False):
        # the exit status, after the preview is written
        from .physics import blend_gate_step

        steps.append(blend_gate_step)
    return steps


def _validate(args):
    from ..io.scenario import load_scenario

    scenario = load_scenario(args.scenario)
    data = args.data
    if data is not None and not Path(data).is_dir():
        raise HHTSimError(f"--data {data}: no such folder")
    paths = scenario.resolve_inputs(data)
    out = check_output_dir(args.output or f"blend_{scenario.name}", "-o", create=False)
    if out.is_dir():  # a new folder is made by _cmd_blend, and removed again if the blend fails
        check_output_file(out / "blend.bvh", "-o", inputs=list(paths.values()))
    cache = None
    if not args.no_cache:
        cache = Path(args.cache) if args.cache is not None else default_cache_dir()
        flag = "--cache" if args.cache is not None else "cache folder"
        if cache.exists() and not cache.is_dir():
            raise HHTSimError(f"{flag} {cache}: is a file, not a folder")
        check_output_dir(cache, flag)
    _validate_post_steps(args)
    return scenario, data, out, cache


def _cmd_blend(args) -> int:
    from ..edit.blend import run_blend, write_blend
    from ..physics.contacts_pass import blend_arm_pass

    scenario, data, out, cache = _validate(args)
    with made_output_dir(out, "-o", parents=True) as out:
        result = run_blend(scenario, data_root=data, cache_dir=cache, progress=not args.quiet,
                           arm_pass=blend_arm_pass)
        written = write_blend(result, out)
    _summary(result, written)
    for step in post_steps(args):
        rc = step(args, result, written)
        if rc:
            return int(rc)
    return 0


def _summary(result, written) -> None:
    rep = result.report
    m = result.motion
    dec = rep["decomposition"]
    cache = dec.get("cache")
    cached = "" if cache is None else f", cache: {cache['hits']} hit(s), {cache['misses'] + cache['recomputed_corrupt']} computed"
    print(f"{rep['scenario']['name']}: {m.n_frames} frames at {m.fps:g} fps ({m.duration_s:.2f} s) "
          f"on the skeleton of {result.base}; {dec['method']} ({dec['mode']}), "
          f"IMFs {', '.join(f'{k} {v}' for k, v in dec['n_imfs'].items())}{cached}")
    for op in rep["fidelity"]["operations"]:
        # figures on the output motion (blend.json keeps those on the edited arrays apart)
        figs = {k: v for k, v in op.items() if k in ("end_effector_corr_source", "end_effector_corr_base",
                                                     "band_energy_share_source", "band_gain_achieved",
                                                     "posture_rms_to_intended_trend_m", "posture_rms_to_base_trend_m")}
        shown = ", ".join(f"{k} {v:.3g}" for k, v in figs.items() if isinstance(v, (int, float)))
        print(f"  {op['label']}: {shown or '-'}")
    arms = rep["output"].get("arm_pass")
    if arms:
        print(f"  arms out of the body: {arms['events_treated']} added contact(s) treated; added "
              f"self-penetration {arms.get('added_severity_before', 0):.3g} -> "
              f"{arms.get('added_severity_after', 0):.3g} ratio-s, arms changed "
              f"{arms['arm_change_rms_deg']:.2f} deg RMS")
    dev = rep["fidelity"].get("untouched_joints_max_dev_m")
    if dev is not None:
        print(f"  joints no operation touched: within {dev:.2g} m of {result.base}")
    print(f"wrote {written['bvh']} and {written['json']} ({rep['timings_s']['total_s']:.1f} s)")
