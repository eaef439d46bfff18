"""The real per-scenario pipeline: load -> decompose -> blend -> check -> repair -> render.

Each stage is a plain function ``(job, settings, *upstream values)``, all of a scenario's run in
one dask task on one worker (:func:`hhtsim.batch.task.run_scenario`, each stage through
:func:`hhtsim.batch.stages.run_stage`); files go into ``job.out_dir`` (the scenario's partial
folder, renamed to ``OUTDIR/scenarios/<name>`` when it finishes):

``load``
    Parse the scenario, find its input files under the data root and read its ``[check]``
    table, so a bad file, key or threshold is the scenario's error row before any work.
``decompose``
    Align the dances and decompose them through the shared content cache
    (:class:`hhtsim.hht.cache.DecompositionCache` in ``settings.cache_dir``): a dance (or a
    joint decomposition of several) used by many scenarios is computed once for the whole batch,
    and when two workers need the same one at the same moment, one computes while the other
    waits on the entry's lock and then reads it.
``blend``
    :func:`hhtsim.edit.blend.run_blend` on the decompositions handed over by ``decompose``
    (in the same process: the entry is read once per scenario): ``blend.bvh``,
    ``blend.json`` and ``spectrum.png``, the Hilbert spectrum of the edited decomposition in its
    most energetic channel.
``check``
    :func:`hhtsim.physics.check_motion` with the scenario's thresholds: ``quality.json``.
``repair``
    With ``repair = "auto"`` only a blend that fails its check is repaired
    (:func:`hhtsim.physics.repair.repair`) and checked again: ``repaired.bvh``,
    ``repaired_quality.json``. The delivered motion is the repaired one when there is one.
``render``
    ``thumbnail.png`` (and ``preview.mp4`` with ``render = "video"``) of the delivered motion
    with its quality overlays.
``summarise``
    The row: the delivered motion's verdict, penalty, metrics and failures, the blend's own
    verdict and penalty before repair, the cache's hits, misses and incidents (corrupt entries),
    and every output file.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .stages import BatchSettings, Job, Pipeline, Stage

__all__ = ["Blended", "Decomposed", "Delivered", "default_pipeline"]

#: Summary entries that describe the clip and body rather than judge the motion.
_NOT_METRICS = ("penalty", "n_frames", "duration_s", "height_m", "mass_kg")


@dataclass(frozen=True)
class Blended:
    """What the blend stage hands on: the motion and the files it wrote."""

    motion: Any
    outputs: dict
    fidelity: dict
    decomposition: dict
    humanoid: Any = None  # fitted to the base dance's whole clip (see humanoid_for_blend)
    sources: tuple = ()  # the dances aligned onto the blend's body (the relative gate)


@dataclass(frozen=True)
class Delivered:
    """The motion a scenario delivers (repaired or not), its report and humanoid."""

    motion: Any
    report: Any
    humanoid: Any
    repaired: bool
    outputs: dict
    repair_info: dict | None = None


def _thresholds(scenario):
    from ..physics.thresholds import Thresholds

    return Thresholds.from_dict(scenario.check, source=f"{scenario.source} [check]")


def load(job: Job, settings: BatchSettings):
    from ..io.scenario import load_scenario

    scenario = load_scenario(job.path)
    scenario.resolve_inputs(settings.data_root)
    _thresholds(scenario)
    return scenario


@dataclass(frozen=True)
class Decomposed:
    """What the decompose stage hands to the blend stage (same worker: never shipped)."""

    prepared: Any  # hhtsim.edit.blend.PreparedBlend
    decompositions: dict
    info: dict  # calls, keys, cache (hits, misses, recomputed_corrupt, incidents) or None


def decompose(job: Job, settings: BatchSettings, scenario) -> Decomposed:
    from ..edit.blend import decompose_prepared, prepare_blend

    prep = prepare_blend(scenario, data_root=settings.data_root, cache_dir=settings.cache_dir, progress_on=False)
    decs, info = decompose_prepared(prep, cache_dir=settings.cache_dir, progress_on=False)
    return Decomposed(prep, decs, info)


#: Humanoids built in this worker process, newest last: a batch's scenarios of one dance share
#: its body (built from the same skeleton and the same whole performance, so the same body).
_BODIES: dict = {}
_MAX_BODIES = 8


def _body_key(skeleton, reference, name: str) -> str:
    import hashlib

    import numpy as np

    h = hashlib.sha256()
    h.update(repr((name, skeleton.joint_names, skeleton.channels, skeleton.length_unit_m, skeleton.up_axis,
                   reference.fps, sorted((str(k), repr(v)) for k, v in reference.meta.items()))).encode())
    for a in (skeleton.parents, skeleton.offsets, skeleton.end_site_parents, skeleton.end_site_offsets,
              skeleton.position_replaces_offset, reference.values):
        a = np.ascontiguousarray(a)
        h.update(repr((a.dtype.str, a.shape)).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _humanoid(skeleton, reference, name: str):
    """``build_model(skeleton, reference=reference, name=name)``, built once per worker
    process for the same inputs (0.3 s a scenario otherwise; the arm pass built it again)."""
    from ..physics.mjcf import build_model

    key = _body_key(skeleton, reference, name)
    body = _BODIES.pop(key, None)
    if body is None:
        body = build_model(skeleton, reference=reference, name=name)
    _BODIES[key] = body
    while len(_BODIES) > _MAX_BODIES:
        _BODIES.pop(next(iter(_BODIES)))
    return body


def blend(job: Job, settings: BatchSettings, scenario, decomposed: Decomposed) -> Blended:
    from ..edit.blend import run_blend, write_blend
    from ..physics.check import require_judgeable
    from ..physics.contacts_pass import blend_arm_pass
    from ..render.plots import plot_decomposition_spectrum

    name = f"{decomposed.prepared.base}_humanoid"  # as humanoid_for_blend names it

    def arm_pass(motion, sources, reference, progress):  # on the body the blend is judged on
        return blend_arm_pass(motion, sources, reference, progress,
                              humanoid=_humanoid(motion.skeleton, reference, name))

    result = run_blend(scenario, data_root=settings.data_root, cache_dir=settings.cache_dir, progress=False,
                       prepared=decomposed.prepared, decomposed=(decomposed.decompositions, decomposed.info),
                       arm_pass=arm_pass)
    files = write_blend(result, job.out_dir)
    spectrum = plot_decomposition_spectrum(result.result, Path(job.out_dir) / "spectrum.png")
    require_judgeable(result.motion)  # as humanoid_for_blend: the body it would build
    body = _humanoid(result.motion.skeleton, result.performances[result.base], name)
    return Blended(result.motion, {"blend_bvh": str(files["bvh"]), "blend_json": str(files["json"]),
                                   "spectrum": str(spectrum)},
                   dict(result.fidelity), dict(decomposed.info), body, tuple(result.sources.values()))


def check(job: Job, settings: BatchSettings, scenario, blended: Blended):
    from ..physics.check import check_motion, humanoid_for

    body = humanoid_for(blended.motion, blended.humanoid)
    th = _thresholds(scenario)
    report = check_motion(blended.motion, body, th, progress=False,
                          sources=list(blended.sources) if th.relative else None)
    report.write(Path(job.out_dir) / "quality.json")
    return report, body


def repair(job: Job, settings: BatchSettings, scenario, blended: Blended, checked) -> Delivered:
    report, body = checked
    out = Path(job.out_dir)
    wanted = settings.repair == "always" or (settings.repair == "auto" and not report.passed)
    if not wanted:
        return Delivered(blended.motion, report, body, False, {"quality": str(out / "quality.json")})
    from ..io.bvh import write_bvh
    from ..io.jsonio import write_json
    from ..physics.repair import repair as repair_motion

    # as `hhtsim blend --repair`: against the aligned dances, so only what the blend adds is treated
    fixed, info = repair_motion(blended.motion, body, report.thresholds, lock_sliding=settings.lock_sliding,
                                progress=False, sources=list(blended.sources) or None)
    fixed_report = info["report"]  # the repaired motion's check, same humanoid and thresholds
    info = {k: v for k, v in info.items() if k != "report"}
    write_bvh(fixed, out / "repaired.bvh")
    fixed_report.write(out / "repaired_quality.json")
    write_json(out / "repair.json", info)
    return Delivered(fixed, fixed_report, body, True,
                     {"quality": str(out / "repaired_quality.json"), "repaired_bvh": str(out / "repaired.bvh"),
                      "blend_quality": str(out / "quality.json"), "repair": str(out / "repair.json")},
                     info)


def render(job: Job, settings: BatchSettings, delivered: Delivered) -> dict:
    if settings.render == "none":
        return {}
    from ..render.video import prepare_clip, render_thumbnail, render_video

    out = Path(job.out_dir)
    clip = prepare_clip(delivered.motion, humanoid=delivered.humanoid, report=delivered.report, progress=False)
    files = {"thumbnail": str(render_thumbnail(clip, out / "thumbnail.png"))}
    if settings.render == "video":  # the full preview: video and the findings frame by frame
        from ..render.quality_plot import plot_quality

        files["video"] = str(render_video(clip, out / "preview.mp4", report=delivered.report, progress=False))
        what = "repaired blend" if delivered.repaired else "blend"
        files["findings"] = str(plot_quality(delivered.report, out / "quality.png", title=f"{job.name}: {what}"))
    return files


def summarise(job: Job, settings: BatchSettings, decomposed: Decomposed, blended: Blended, checked,
              delivered: Delivered, rendered: dict) -> dict:
    blend_report, _ = checked
    rep = delivered.report
    cache = decomposed.info.get("cache") or {}
    return {
        "verdict": rep.verdict,
        "penalty": rep.penalty,
        "metrics": {k: v for k, v in rep.summary.items()
                    if isinstance(v, (int, float)) and k not in _NOT_METRICS},
        "failures": list(rep.failures),
        "repaired": delivered.repaired,
        "blend_verdict": blend_report.verdict,
        "blend_penalty": blend_report.penalty,
        "cache": {"hits": cache.get("hits"), "misses": cache.get("misses"),
                  "recomputed_corrupt": cache.get("recomputed_corrupt"), "keys": decomposed.info.get("keys")},
        "incidents": [{"kind": "cache", "message": m} for m in cache.get("incidents") or ()],
        "fidelity": blended.fidelity,
        "outputs": {**blended.outputs, **delivered.outputs, **rendered},
    }


def default_pipeline() -> Pipeline:
    """The stages above, in the order one scenario's task runs them."""
    return Pipeline((
        Stage("load", load),
        Stage("decompose", decompose, ("load",)),
        Stage("blend", blend, ("load", "decompose")),
        Stage("check", check, ("load", "blend")),
        Stage("repair", repair, ("load", "blend", "check")),
        Stage("render", render, ("repair",)),
        Stage("summarise", summarise, ("decompose", "blend", "check", "repair", "render")),
    ))
