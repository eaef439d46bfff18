"""Step 5 of a blend: the scenario's operations on the decompositions, and the rebuild.

:func:`_apply` runs the operations in order on the base dance's decomposition (gains and weights
as keyframed or per-group arrays: :func:`_weights_of`; windows faded in and out:
:func:`_op_window`) and keeps a record of each; :func:`_motion_of` rebuilds a Motion from the
decomposed channels.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import numpy as np

from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from ..io.scenario import DEFAULT_FADE_S, Scenario, WeightSpec
from ..motion.motion import Motion
from ..motion.represent import from_signals
from . import ops as _ops
from .checks import _err, _group_masks
from .prepare import PreparedBlend


def _weights_of(scenario: Scenario, op, key: str, default: float, names: tuple[str, ...], skeleton,
                op_mask: np.ndarray, n_frames: int, fps: float):
    """An operation's ``gain`` / ``weight`` / ``trend`` as the ops take it.

    Returns
    -------
    float or np.ndarray [shape=(T,) or (T, C_m)]
        A plain number (a boolean ``trend`` as 0 or 1) as a float; keyframes as (T,) over the
        output's frames (:func:`hhtsim.edit.ops.keyframe_weights`); a per-group table as
        (T, C_m) over the operation's channels, a joint in two groups taking the last one's
        value and a joint no group names 0 (the base dance kept).
    """
    v = op.get(key, default)
    if not isinstance(v, WeightSpec):
        return float(v)

    def curve(c):
        return c.value if c.is_constant else _ops.keyframe_weights(c.times_s, c.values, n_frames, fps)

    if not v.per_group:
        return curve(v.parts[0][1])
    out = np.zeros((n_frames, int(op_mask.sum())))
    for (_, c), m in zip(v.parts, _group_masks(scenario, op, key, v, names, skeleton, op_mask)):
        out[:, m] = np.asarray(curve(c))[..., None] if not c.is_constant else c.value
    return out


def _as_written(v):
    """An operation's value for blend.json: numbers as they are, keyframes and tables as in TOML."""
    return v.to_toml() if isinstance(v, WeightSpec) else v


def _op_window(op, dec: Decomposition) -> tuple[tuple[float, float], float, np.ndarray] | None:
    """``(window_s, fade_s, (T,) weights)`` of an operation with a window (``span`` or
    ``start_s`` / ``end_s``; raised-cosine fades of ``fade_s``: :func:`hhtsim.edit.ops.window_weights`),
    else None."""
    if not any(op.get(k) is not None for k in ("span", "start_s", "end_s")):
        return None
    start, end = _window(op, dec)
    fade = op.get("fade_s", DEFAULT_FADE_S)
    return (start, end), fade, _ops.window_weights(dec.n_samples, dec.fps, start, end, fade)


def _apply(prep: PreparedBlend, decs: Mapping[str, Decomposition]) -> tuple[Decomposition, list[dict]]:
    """Step 5: the operations in order on the base dance's decomposition, and their records.

    Gains and weights are the keyframed or per-group arrays of :func:`_weights_of`; an
    operation with a window is faded in and out (:func:`_op_window`): a gain goes from 1 to
    ``gain`` and back, a drop is a cut, an add or a subtract scales what it adds, a replace, a
    paste or a trend mix scales its weight (and, for a replace or paste, its trend's weight).
    Records keep the values as written (``gain``, ``weight``, ``trend``) and, privately, the
    effective arrays (``_gain``, ``_weight``, ``_trend_weight``) the fidelity is measured with.
    """
    sc = prep.scenario
    result = decs[prep.base]
    sk = prep.dances[prep.base].aligned.skeleton
    names = prep.channel_names
    records = []
    for op, mask in zip(sc.operations, prep.op_channels):
        t = f"operations[{op.index}]"
        rec = {"index": op.index, "op": op.op, "label": op.label, "_before": result}
        try:
            if op.op == "merge":
                groups = [[i - 1 for i in g] for g in op.get("groups")]
                result = _ops.merge(result, groups)
                rec["groups"] = [list(g) for g in op.get("groups")]
                records.append(rec)
                continue
            T, fps = result.n_samples, result.fps

            def values(key, default):
                return _weights_of(sc, op, key, default, names, sk, mask, T, fps)

            window = _op_window(op, result)
            win = 1.0 if window is None else window[2][:, None]  # (T, 1): over every chosen channel
            if window is not None:
                rec["window_s"], rec["fade_s"] = list(window[0]), window[1]
            src = decs[op.source] if op.source else None
            rec.update({"from": op.source, "joints": op.get("joints"), "channels": int(mask.sum())})
            if op.op == "trend":
                w = _frames_first(values("weight", 1.0)) * win
                result = _ops.mix_trend(result, src, w, mask)
                rec["weight"] = _as_written(op.get("weight", 1.0))
                records.append({**rec, "_mask": mask, "_imfs": np.zeros(0, int), "_src_imfs": np.zeros(0, int),
                                "_weight": w, "_after": result})
                continue
            idx = _ops.resolve_imfs(op.get("imfs"), result, mask, what=f"{t} imfs", empty_band="empty")
            sidx = None
            if src is not None:
                sidx = _ops.resolve_imfs(op.get("from_imfs") or op.get("imfs"), src, mask, empty_band="empty",
                                         what=f"{t} {'from_imfs' if op.get('from_imfs') else 'imfs'} (in {op.source})")
            gain = _frames_first(values("gain", 1.0))
            weight = _frames_first(values("weight", 1.0))
            if idx.size == 0 or (sidx is not None and sidx.size == 0):
                rec["skipped"] = _empty_band(t, op, prep.base if idx.size == 0 else op.source,
                                             result if idx.size == 0 else src, mask)
                warnings.warn(rec["skipped"], UserWarning, stacklevel=2)
            elif op.op == "gain":
                gain = 1.0 + win * (gain - 1.0)  # a window fades from the dance to the gain and back
                result = _ops.scale_imfs(result, gain, idx, mask)
            elif op.op in ("drop", "cut"):
                gain = 1.0 - win  # a windowed drop is a cut (cut: the window is required)
                result = _ops.scale_imfs(result, gain, idx, mask)
            elif op.op in ("add", "subtract"):
                gain = gain * win
                f = _ops.add_imfs if op.op == "add" else _ops.subtract_imfs
                result = f(result, src, idx, mask, gain=gain, other_imfs=sidx)
            elif op.op == "replace":
                weight = weight * win
                trend = _frames_first(values("trend", 0.0))
                result = _ops.replace_imfs(result, src, idx, mask, gain=gain, other_imfs=sidx, trend=trend,
                                           weight=weight)
                rec["_trend_weight"] = trend * weight
            elif op.op == "paste":
                start, end = window[0]
                trend = _frames_first(values("trend", 0.0))
                result = _ops.paste_imfs(result, src, start, end, idx, mask, fade_s=window[1],
                                         source_start_s=op.get("source_start_s"), other_imfs=sidx,
                                         trend=trend, weight=weight)
                weight = weight * win
                rec["_trend_weight"] = trend * weight
        except ParameterError as exc:
            raise _err(sc, t, str(exc)) from None
        rec.update({"imfs": [int(i) + 1 for i in idx],
                    "gain": _as_written(op.get("gain", 1.0)) if op.op not in ("cut", "drop") else None,
                    "_gain": gain})
        if op.op in ("replace", "paste"):
            rec["weight"] = _as_written(op.get("weight", 1.0))
            rec["trend"] = _as_written(op.get("trend", False))
            rec["_weight"] = weight
        if sidx is not None:
            rec["from_imfs"] = [int(i) + 1 for i in sidx]
        records.append({**rec, "_mask": mask, "_imfs": idx, "_src_imfs": sidx, "_after": result})
    return result, records


def _frames_first(x):
    """A (T,) curve as (T, 1), so it broadcasts over the chosen channels; numbers and (T, C_m)
    arrays as they are."""
    return x[:, None] if np.ndim(x) == 1 else x


def _empty_band(table: str, op, dance: str, dec: Decomposition, mask) -> str:
    """Why an operation on a frequency band no IMF of ``dance`` falls in changes nothing."""
    spec = op.get("from_imfs") if dance == op.source and op.get("from_imfs") is not None else op.get("imfs")
    f = ", ".join(f"{k + 1}: {v:.2f}" for k, v in enumerate(_ops.imf_frequencies_hz(dec, mask)))
    return (f"{table} ({op.label}): no IMF of {dance} has its mean frequency in {spec.describe()} Hz "
            f"in the chosen channels (IMF: Hz {f}); the operation changes nothing")


def _window(op, dec: Decomposition) -> tuple[float, float]:
    dur = dec.n_samples / dec.fps
    if op.get("span") is not None:
        a, b = op.get("span")
        return a * dur, b * dur
    start = op.get("start_s", 0.0)
    return start, op.get("end_s", dur)


def _motion_of(prep: PreparedBlend, decomposed: np.ndarray) -> Motion:
    """The Motion (output skeleton) of values (T, C_decomposed) of the decomposed channels;
    the other channels are the base dance's (they are still and equal in every dance)."""
    base_sig = prep.signals[prep.base]
    values = np.array(base_sig.values, copy=True)
    values[:, prep.mask] = decomposed
    return from_signals(base_sig.with_values(values))
