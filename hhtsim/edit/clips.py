"""The part of each dance a blend uses: cut, rest frame, sampling, rotation reference.

The clip span of an ``[inputs.<name>]`` table checked against the dance's length
(:func:`_clip_span`), cutting (:func:`_cut`), dropping or keeping a rest frame, sampling a clip
on the output clock (:func:`_sample`), Euler columns shifted onto the base dance's turns, the
pelvis a loop or a placement holds, and the sha256 of an input file.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from ..io.scenario import Scenario
from ..motion.motion import Motion
from .checks import _EPS_S, _err
from .retarget import skeleton_roles


def _sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _clip_span(scenario: Scenario, spec, motion: Motion) -> tuple[float, float]:
    """(start_s, end_s) of the part of a dance to use, checked against its length."""
    dur = motion.duration_s
    t = f"inputs.{spec.name}"
    if spec.span is not None:
        start, end = spec.span[0] * dur, spec.span[1] * dur
    else:
        start = spec.start_s or 0.0
        if spec.end_s is not None:
            end = spec.end_s
        elif spec.duration_s is not None:
            end = start + spec.duration_s
        else:
            end = dur
    if start >= dur - 1.0 / motion.fps:
        raise _err(scenario, t, f"start {start:g} s is at or beyond the end of the {dur:.3f} s clip ({spec.file})")
    if end > dur + _EPS_S:
        raise _err(scenario, t, f"end {end:g} s is beyond the end of the {dur:.3f} s clip ({spec.file}); "
                   "use span = [a, b] to take a part of any length")
    if spec.max_duration_s is not None:
        end = min(end, start + spec.max_duration_s)
    if (end - start) * motion.fps < 8:
        raise _err(scenario, t, f"the part {start:g}-{end:g} s holds fewer than 8 frames")
    return float(start), float(end)


def _cut(motion: Motion, start_s: float, end_s: float) -> Motion:
    t = motion.times_s
    keep = (t >= start_s - _EPS_S) & (t < end_s - _EPS_S)
    return motion.with_values(motion.values[keep], clip_s=(start_s, end_s))


def _drop_rest(motion: Motion, mode: str) -> Motion:
    from ..motion.ops import drop_rest_frame

    if mode == "keep" or motion.n_frames < 2:
        return motion.with_values(motion.values, rest_frame_dropped=False)
    return drop_rest_frame(motion, force=(mode == "drop"))


def _pelvis(sk) -> str:
    roles = skeleton_roles(sk)
    return roles.get("pelvis") or sk.joint_names[sk.moving_roots[-1]]


def _sample(clip: Motion, times_s: np.ndarray, fps: float) -> Motion:
    """The clip at ``times_s``: its own frames when they fall on them (exact), else slerped."""
    from ..motion.ops import sample_at

    k = times_s * clip.fps
    if np.isclose(clip.fps, fps, rtol=1e-9) and np.allclose(k, np.round(k), atol=1e-6):
        return clip.with_values(clip.values[np.round(k).astype(np.int64)])
    return sample_at(clip, times_s, fps)


def _euler_to_reference(values: np.ndarray, base: np.ndarray, names) -> np.ndarray:
    """Shift Euler columns by whole turns so each dance's mean is nearest the base's."""
    out = np.array(values, copy=True)
    for c, n in enumerate(names):
        if n.endswith("rotation_deg"):
            out[:, c] -= 360.0 * np.round((out[:, c].mean() - base[:, c].mean()) / 360.0)
    return out
