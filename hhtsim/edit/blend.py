"""Run a blend scenario: read, align, retarget, decompose (cached), edit, rebuild, measure.

This module holds the recipe (:func:`run_blend`), its outcome (:class:`BlendResult`) and
:func:`write_blend`; each step lives in a module of its own, named below (their public names
are importable from here too).

:func:`run_blend` is the whole recipe of a :class:`~hhtsim.io.scenario.Scenario`:

1. **Check** (:func:`prepare_blend`, before any heavy work): input files exist, BVH files
   parse, time ranges fit the clips, frame rates agree when alignment is off, every skeleton
   maps onto the output skeleton, the joint groups and IMF numbers of the operations make
   sense, the decomposition options belong to the method (:mod:`hhtsim.edit.checks`,
   :mod:`hhtsim.edit.clips`).
2. **Align**: each dance is cut to its part, beat-tracked if asked (the base on its part, the
   others on their whole take, all on like accents: :func:`like_accent_options`), time-mapped
   onto the base dance's clock (resample, uniform stretch or piecewise-linear beat warp, in one
   interpolation), looped if short, retargeted onto the base skeleton
   (:func:`hhtsim.edit.retarget.retarget`) and placed on the floor where the base dance starts
   (:func:`hhtsim.edit.align.place_root`): :mod:`hhtsim.edit.prepare`, the beats in
   :mod:`hhtsim.edit.blend_beats`.
3. **Signals**: every dance in the same signal layout with *one* rotation reference, the base
   dance's mean rotations (``to_signals(reference=...)``), so a joint of one dance means the
   same as in another and IMFs and trends can be exchanged. The root's heading and position are
   signals too (metres, heading unwrapped), so a trend swap carries the other dance's travel
   and facing. Channels that do not move in any dance are not decomposed.
4. **Decompose** all dances in one NA-MEMD (``mode = "joint"``: IMF k is the same band in every
   dance; :func:`hhtsim.hht.decompose_together`) or one by one, through the content-addressed
   :class:`hhtsim.hht.cache.DecompositionCache` (:mod:`hhtsim.edit.decompose`).
5. **Operations** in order on a copy of the base dance's decomposition
   (:mod:`hhtsim.edit.ops`; keyframed and per-joint-group gains and weights as arrays over
   frames and channels, windows faded in and out: :func:`_apply`), then **reconstruct** -> ``from_signals`` -> a Motion on the base
   skeleton with that file's channel layout and units (:mod:`hhtsim.edit.apply`); then the
   ``[output]`` floor, plant lock and root trend (:mod:`hhtsim.edit.floor`).
6. **Fidelity** (:mod:`hhtsim.edit.fidelity`): how much of each operation's target band comes
   from the intended source, posture distances for trend operations, the deviation of joints
   no operation touched, and the BVH round trip.
7. **Beat alignment** (:func:`beat_alignment_report`, with beat warping): how the accents of the
   joints the operations change fall on the base dance's beats (and any music), in the blend
   and in each aligned dance: Bailando's BAS and the circular phase lock against seeded nulls;
   it and the rest of ``blend.json`` are made in :mod:`hhtsim.edit.report`.
"""

from __future__ import annotations

import os
import time
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

from .._progress import progress
from ..errors import HHTSimError, ParameterError
from ..hht.decomposition import Decomposition
from ..io.scenario import Scenario
from ..motion.motion import Motion
from .apply import _apply, _motion_of
from .blend_beats import like_accent_options
from .checks import _err
from .decompose import decompose_prepared, decomposition_cache_key
from .floor import _keep_root_trend, _lock_plants, _onto_the_floor
from .prepare import PreparedBlend, PreparedDance, prepare_blend
from .report import _report, beat_alignment_report

__all__ = [
    "BlendResult",
    "PreparedBlend",
    "PreparedDance",
    "beat_alignment_report",
    "decompose_prepared",
    "decomposition_cache_key",
    "like_accent_options",
    "prepare_blend",
    "run_blend",
    "write_blend",
]


@dataclass(frozen=True, eq=False)
class BlendResult:
    """The outcome of :func:`run_blend`.

    Attributes
    ----------
    motion : Motion
        The blend, on the base dance's skeleton (that file's joints, channel layout and units:
        ``motion.skeleton.length_unit_m`` metres per unit), at the output fps.
    sources : Mapping[str, Motion]
        Each dance aligned onto the output skeleton and frames (ghosts, comparisons).
    performances : Mapping[str, Motion]
        Each whole dance as read, rest frame dropped, on its own skeleton and fps: the base's
        is the unedited clip the physics humanoid is fitted to (a part of it, say one spent
        kneeling, would give a wrong body).
    base : str
        The dance whose skeleton, clock and place the blend takes.
    decompositions : Mapping[str, Decomposition]
        Each dance's decomposition (decomposed channels only).
    result : Decomposition
        The edited decomposition the blend was rebuilt from.
    fidelity : Mapping
        The figures of :func:`hhtsim.edit.fidelity.measure_fidelity`.
    report : Mapping
        The content of ``blend.json``.
    timings_s : Mapping
    """

    motion: Motion
    sources: Mapping[str, Motion]
    performances: Mapping[str, Motion]
    base: str
    decompositions: Mapping[str, Decomposition]
    result: Decomposition
    fidelity: Mapping
    report: Mapping
    timings_s: Mapping = field(default_factory=dict)


def run_blend(scenario: Scenario | str | os.PathLike, *, data_root=None, cache_dir=None,
              progress: bool = True, arm_pass=None, prepared: PreparedBlend | None = None,
              decomposed: tuple[Mapping[str, Decomposition], dict] | None = None) -> BlendResult:
    """Run a blend scenario (module notes).

    Parameters
    ----------
    scenario : Scenario or path of a scenario TOML file
    data_root : str or PathLike, optional
        Folder of the input names (default $HHTSIM_DATA; then the scenario's folder).
    cache_dir : str or PathLike, optional
        Decomposition cache folder (:class:`hhtsim.hht.cache.DecompositionCache`); None
        decomposes without caching.
    progress : bool
        Progress lines per stage (and per IMF while sifting).
    prepared, decomposed : optional
        :func:`prepare_blend`'s and :func:`decompose_prepared`'s results for this scenario,
        when the caller already has them (the batch hands them from stage to stage): not
        computed, or read from the cache, again.
    arm_pass : callable, optional
        ``arm_pass(motion, sources, reference, progress) -> (motion, info)``, run on the blend
        after the plants are locked when the scenario's ``[output] separate_arms`` is true:
        ``sources`` the aligned dances (sequence of Motion), ``reference`` the base dance's
        whole performance; ``info`` (JSON-able) goes to ``blend.json["output"]["arm_pass"]``
        and the fidelity is measured on what it returns. The collision-aware pass is physics,
        a layer above this one: :func:`hhtsim.physics.contacts_pass.blend_arm_pass` (what the
        ``blend`` command and the batch pass). Without it such a scenario warns and the arms
        are left as blended.

    Returns
    -------
    BlendResult
    """
    from .fidelity import bvh_round_trip_m, measure_fidelity

    t_all = time.perf_counter()
    prep = prepared or prepare_blend(scenario, data_root=data_root, cache_dir=cache_dir, progress_on=progress)
    sc = prep.scenario
    t0 = time.perf_counter()
    decs, dec_info = decomposed or decompose_prepared(prep, cache_dir=cache_dir, progress_on=progress)
    decs = dict(decs)
    t_dec = time.perf_counter() - t0
    t0 = time.perf_counter()
    result, records = _apply(prep, decs)
    if sc.output.keep_root_trend:
        result = _keep_root_trend(prep, decs, result)
    motion = _motion_of(prep, result.reconstruct())
    floor_info = None
    if sc.output.floor != "keep":
        try:
            motion, floor_info = _onto_the_floor(prep, motion, records, sc.output.floor)
        except ParameterError as exc:
            raise _err(sc, "output", f"floor = {sc.output.floor!r} on {prep.base} "
                       f"({prep.dances[prep.base].path.name}): {exc}; set floor = \"keep\"") from None
    motion, plants_info = _lock_plants(prep, motion, records)
    arm_info = None
    if sc.output.separate_arms:
        if arm_pass is None:
            warnings.warn(f"{sc.source}: [output] separate_arms = true needs the physics arm pass: "
                          "run_blend(..., arm_pass=hhtsim.physics.contacts_pass.blend_arm_pass) "
                          "(the blend command and the batch pass it); the arms are left as blended",
                          UserWarning, stacklevel=2)
        else:
            motion, arm_info = arm_pass(motion, [d.aligned for d in prep.dances.values()],
                                        prep.dances[prep.base].performance, progress)
    motion = Motion(motion.skeleton, motion.values, motion.fps, {
        "source": None, "blend": sc.name, "base": prep.base,
        "length_unit_m": motion.skeleton.length_unit_m,
    })
    t_ops = time.perf_counter() - t0
    t0 = time.perf_counter()
    sources = {n: d.aligned for n, d in prep.dances.items()}
    with _stage("blend: fidelity", progress):
        fid = measure_fidelity(motion, sources, prep.base, decs, result, records, prep.channel_names,
                               touched=[r["_mask"] for r in records if "_mask" in r],
                               motion_of=lambda x: _motion_of(prep, x))
        fid["bvh_round_trip_max_m"] = bvh_round_trip_m(motion)
    t_fid = time.perf_counter() - t0
    timings = {**dict(prep.timings_s), "decompose_s": t_dec, "operations_s": t_ops, "fidelity_s": t_fid,
               "total_s": time.perf_counter() - t_all}
    report = _report(prep, decs, dec_info, result, records, motion, fid, timings)
    report["output"]["floor"] = floor_info
    report["output"]["plants"] = plants_info
    report["output"]["arm_pass"] = arm_info
    report["beat_alignment"] = beat_alignment_report(prep, motion)
    performances = {n: d.performance for n, d in prep.dances.items()}
    return BlendResult(motion, MappingProxyType(sources), MappingProxyType(performances), prep.base, MappingProxyType(dict(decs)), result,
                       MappingProxyType(fid), MappingProxyType(report), MappingProxyType(timings))


class _stage:
    """One progress line for a stage without steps."""

    def __init__(self, desc: str, show: bool):
        self.bar = progress(desc, total=1, unit="stage", show=show)

    def __enter__(self):
        return self.bar

    def __exit__(self, *exc):
        self.bar.update(1)
        self.bar.close()
        return False


def write_blend(result: BlendResult, out_dir: str | os.PathLike) -> dict[str, Path]:
    """Write ``blend.bvh`` and ``blend.json`` into ``out_dir`` (made if missing), atomically.

    Returns ``{"bvh": path, "json": path}``.
    """
    from ..io.bvh import write_bvh
    from ..io.jsonio import write_json

    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise HHTSimError(f"{out}: cannot create the output folder ({exc.strerror})") from None
    inputs = [Path(v["path"]) for v in result.report["inputs"].values()]
    bvh = out / "blend.bvh"
    if any(bvh.exists() and p.exists() and os.path.samefile(p, bvh) for p in inputs):
        raise HHTSimError(f"{bvh} is an input of the scenario; choose another output folder")
    write_bvh(result.motion, bvh)
    js = write_json(out / "blend.json", dict(result.report))
    return {"bvh": bvh, "json": js}
