"""What ``blend.json`` says: the report of a blend and its beat alignment.

:func:`_report` (scenario as written and resolved, inputs, decomposition, operations,
fidelity, output, provenance, timings) and :func:`beat_alignment_report` (how the accents of the
blend and of each aligned dance fall on the reference beat grids).
"""

from __future__ import annotations

import datetime
import platform
from dataclasses import asdict, fields

import numpy as np

from .._version import __version__
from ..motion.groups import select_joints
from ..motion.motion import Motion
from . import ops as _ops
from .decompose import _sifted_of
from .prepare import PreparedBlend

__all__ = ["beat_alignment_report"]


def _accent_joints(prep: PreparedBlend) -> tuple[str, ...] | None:
    """Joints whose accents are measured: those the operations change (all: None)."""
    target = prep.dances[prep.base].aligned.skeleton
    joints: set[str] = set()
    for op in prep.scenario.operations:
        if op.op == "merge" or op.get("joints") is None:
            return None
        joints |= set(select_joints(target, op.get("joints")))
    return tuple(j for j in target.joint_names if j in joints) or None


def _grids_on_output_clock(prep: PreparedBlend) -> dict[str, dict]:
    """The reference beat grids on the output clock (``beats.output_beat_times_s`` of the dances).

    ``"base"``: the base dance's beats (the grid the others are warped onto). ``"music:<name>"``:
    the beats of a dance's music, carried along that dance's time map.
    """
    grids = {}
    for n, d in prep.dances.items():
        b = d.info.get("beats")
        if b is None:
            continue
        grid = {"source": b["source"], "of": n, "beat_times_s": np.asarray(b["output_beat_times_s"], dtype=np.float64)}
        if n == prep.base:
            grids["base"] = grid
        if b["source"].startswith("audio"):
            grids[f"music:{n}"] = grid
    return grids


def beat_alignment_report(prep: PreparedBlend, motion: Motion, *, seed: int = 0) -> dict:
    """How the blend's accents, and each aligned dance's, fall on the reference beat grids.

    Accents: :func:`hhtsim.beats.kinematic_beats_s` of the joints the operations change (the
    arms of Fig. 2), in the blend and in every dance aligned onto the output frames, so the
    blend's score reads against the base dance's own on the same grid (a dance scored against
    beats tracked from its own feet is not trivially 1: its arms have accents of their own).
    Per grid: Bailando's BAS and the circular phase lock, each with its seeded null
    (:func:`hhtsim.beats.beat_alignment`); ``bas_blend_minus_base``.

    Returns
    -------
    dict
        Strict-JSON ready; ``{"enabled": False}`` without beat alignment.
    """
    from ..beats import BAS_SIGMA_S, beat_alignment, kinematic_beats_s
    from ..beats.kinematic import KINEMATIC_SMOOTH_S

    if not (prep.scenario.align.enabled and prep.scenario.align.beats):
        return {"enabled": False}
    joints = _accent_joints(prep)
    window = (0.0, (motion.n_frames - 1) / motion.fps)
    motions = {"blend": motion, **{n: d.aligned for n, d in prep.dances.items()}}
    accents = {k: kinematic_beats_s(m, joints=joints) for k, m in motions.items()}
    against = {}
    for g, grid in _grids_on_output_clock(prep).items():
        t = grid["beat_times_s"]
        scores = {k: beat_alignment(a, t, window, seed=seed) for k, a in accents.items()}
        iv = np.diff(t)
        d_bas = (None if scores["blend"]["bas"] is None or scores[prep.base]["bas"] is None
                 else scores["blend"]["bas"] - scores[prep.base]["bas"])
        against[g] = {"grid": {"source": grid["source"], "of": grid["of"], "n_beats": int(t.size),
                               "median_tempo_bpm": float(60.0 / np.median(iv)) if iv.size else None},
                      "scores": scores, "bas_blend_minus_base": d_bas}
    warn = [d.info["time_map"]["warning"] for d in prep.dances.values() if "warning" in d.info["time_map"]]
    warn += [d.info["beats"]["warning"] for d in prep.dances.values() if "warning" in d.info.get("beats", {})]
    return {"enabled": True, "accent_joints": None if joints is None else list(joints),
            "accents": (f"local minima of the mean joint speed (horizontal relative to the root), "
                        f"Gaussian-smoothed with sigma {KINEMATIC_SMOOTH_S:.4f} s"),
            "bas_sigma_s": BAS_SIGMA_S, "window_s": list(window),
            "music_given": any(k.startswith("music:") for k in against),
            "against": against, "warnings": warn}


def _report(prep, decs, dec_info, result, records, motion, fid, timings) -> dict:
    sc = prep.scenario
    d = sc.decomposition
    base_dec = decs[prep.base]
    sk = motion.skeleton
    return {
        "format": "hhtsim.blend",
        "version": 1,
        "scenario": {
            "name": sc.name,
            "path": None if sc.path is None else str(sc.path),
            "description": sc.description,
            "as_written": sc.to_dict(),
            "resolved": {
                "base": prep.base, "fps": prep.fps,
                "align": asdict(sc.align),
                "decomposition": {**{f.name: getattr(d, f.name) for f in fields(d) if f.name != "options"},
                                  "method_options": d.method_options()},
            },
            "check": dict(sc.check),
        },
        "inputs": {n: {"file": sc.inputs[n].file, "path": str(p.path), "sha256": p.file_sha256,
                       "fps": p.raw.fps, "n_frames": p.raw.n_frames, "skeleton_joints": p.raw.skeleton.n_joints,
                       "length_unit_m": p.raw.skeleton.length_unit_m, **dict(p.info)}
                   for n, p in prep.dances.items()},
        "decomposition": {
            "method": d.method, "mode": d.mode, "representation": d.representation,
            "seed": base_dec.config.get("seed"),
            "config": dict(base_dec.config),
            "n_imfs": {n: dec.n_imfs for n, dec in decs.items()},
            "n_frames": prep.n_frames,
            "channels": list(prep.channel_names),
            "trend_only_channels": [n for n, k in zip(prep.channel_names, _sifted_of(prep)) if not k],
            "imf_freq_hz": {n: _ops.imf_frequencies_hz(dec).tolist() for n, dec in decs.items()},
            "input_sha256": {n: dec.provenance.get("input_sha256") for n, dec in decs.items()},
            **dec_info,
        },
        "operations": [{k: v for k, v in r.items() if not k.startswith("_")} for r in records],
        "fidelity": fid,
        "output": {
            "skeleton": prep.base, "n_frames": motion.n_frames, "fps": motion.fps,
            "duration_s": motion.duration_s, "joints": sk.n_joints, "channels": sk.n_channels,
            "length_unit_m": sk.length_unit_m, "up_axis": sk.up_axis,
            "channel_layout_of": str(prep.dances[prep.base].path),
        },
        "provenance": {
            "hhtsim": __version__, "python": platform.python_version(), "numpy": np.__version__,
            "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        },
        "timings_s": timings,
    }
