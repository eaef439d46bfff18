"""Does a blend contain what its scenario asked for? Figures for ``blend.json``.

Per operation, on the final edited decomposition (so a later operation that undoes an earlier
one shows up; right after the operation when a later ``merge`` renumbers the IMFs):

* IMF operations with a source (``replace``, ``add``, ``subtract``, ``paste``): in the touched
  channels, the band content of the result ``out`` (the sum of the touched IMFs) against the
  intended content (the source's band for a replace or paste, base + gain x source for an add),
  the source's band and the band as it was before the operation: cosine similarities
  ``corr_intended``, ``corr_source``, ``corr_before``, the share of the result's band energy along the source
  (``source_energy_share = corr_source**2``) and, when IMFs pair one to one, the cosine of each
  result IMF with its source IMF. A paste is measured inside its window only.
* ``gain`` / ``drop`` / ``cut``: the achieved gain of the band against the band before the
  operation (``<out, before> / <before, before>``; 0 expected for drop and cut).
* ``trend``: the low-pass posture difference (metres) of the blend to the intended trend and to
  the base dance's trend, both as motions (the paper's Fig. 9), on pelvis-relative,
  heading-free joint positions of the touched joints, low-passed below the slowest IMF
  (:func:`trend_cutoff_hz`); the same for the pelvis path on the floor when the root is
  touched. A trend swap should be near the intended trend and far from the base's.

For the whole blend: the largest distance (m) by which a joint that no operation touched (nor
any joint above it) moved from the base dance, and the BVH round trip (write the text, parse it,
compare forward kinematics).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..hht.decomposition import Decomposition
from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion
from .align import heading_rad
from .ops import window_weights
from .retarget import skeleton_roles

__all__ = ["TREND_CUTOFF_HZ", "bvh_round_trip_m", "cosine", "lowpass", "measure_fidelity", "posture", "trend_cutoff_hz"]

#: Low-pass cutoff that keeps a dance's slow posture (the trend's band) for posture distances.
TREND_CUTOFF_HZ = 0.25


def cosine(a: np.ndarray, b: np.ndarray) -> float | None:
    """Uncentred cosine similarity of two arrays (None when either is all zeros)."""
    na, nb = float(np.sqrt(np.sum(a * a))), float(np.sqrt(np.sum(b * b)))
    if na == 0.0 or nb == 0.0:
        return None
    return float(np.sum(a * b) / (na * nb))


def lowpass(x: np.ndarray, fps: float, cutoff_hz: float = TREND_CUTOFF_HZ) -> np.ndarray:
    """Zero-phase 2nd-order Butterworth low-pass along axis 0."""
    from scipy.signal import butter, filtfilt

    wn = min(cutoff_hz / (fps / 2.0), 0.99)
    b, a = butter(2, wn)
    if x.shape[0] <= 3 * max(len(a), len(b)):
        return np.repeat(x.mean(axis=0, keepdims=True), x.shape[0], axis=0)
    return filtfilt(b, a, x, axis=0)


def _pelvis(motion: Motion) -> int:
    sk = motion.skeleton
    roles = skeleton_roles(sk)
    return sk.index(roles["pelvis"]) if "pelvis" in roles else sk.moving_roots[-1]


def posture(motion: Motion) -> np.ndarray:
    """(T, J, 3) joint positions relative to the pelvis, turned so the pelvis faces one way
    (metres): the posture without the place and the facing."""
    P = forward_kinematics(motion)
    p = _pelvis(motion)
    rel = P - P[:, p : p + 1]
    h = -heading_rad(motion, p)
    c, s = np.cos(h)[:, None], np.sin(h)[:, None]
    out = rel.copy()
    out[..., 0] = c * rel[..., 0] - s * rel[..., 1]
    out[..., 1] = s * rel[..., 0] + c * rel[..., 1]
    return out


def _rms(a: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.sum(a * a, axis=-1))))


def _joints_of(mask: np.ndarray, names: Sequence[str]) -> set[str]:
    return {names[c].split("/", 1)[0] for c in np.flatnonzero(mask)}


def _affected(motion: Motion, joints: set[str]) -> np.ndarray:
    """(J,) True for touched joints and everything below them."""
    sk = motion.skeleton
    out = np.zeros(sk.n_joints, dtype=bool)
    for j, n in enumerate(sk.joint_names):
        out[j] = n in joints or (sk.parents[j] >= 0 and out[sk.parents[j]])
    return out


def _band(dec: Decomposition, idx, mask, frames=None) -> np.ndarray:
    x = dec.imfs[np.asarray(idx, dtype=np.int64)][:, :, mask].sum(axis=0)
    return x if frames is None else x[frames]


def _imf_op(rec: Mapping, result: Decomposition, base: Decomposition, src: Decomposition | None) -> dict:
    """``base``: the decomposition the operation was applied to."""
    mask, idx, sidx = rec["_mask"], rec["_imfs"], rec["_src_imfs"]
    frames = None
    if rec["op"] in ("paste", "cut"):
        w = window_weights(result.n_samples, result.fps, *rec["window_s"], rec["fade_s"])
        frames = np.flatnonzero(w > 0.999) if np.any(w > 0.999) else np.flatnonzero(w > 0)
    out = _band(result, idx, mask, frames)
    own = _band(base, idx, mask, frames)
    fig: dict = {"corr_before": cosine(out, own)}
    if rec["op"] in ("gain", "drop", "cut"):
        e = float(np.sum(own * own))
        fig["achieved_gain"] = float(np.sum(out * own) / e) if e > 0 else None
        fig["expected_gain"] = {"gain": rec.get("gain"), "drop": 0.0, "cut": 0.0}[rec["op"]]
        return fig
    if src is None:
        return fig
    g = rec.get("gain") if rec.get("gain") is not None else 1.0
    shift = 0
    if rec["op"] == "paste":
        start = rec["window_s"][0]
        src_start = rec.get("source_start_s")
        shift = int(np.round(((start if src_start is None else src_start) - start) * result.fps))

    def source_band(ks) -> np.ndarray:
        """The source's band on the result's frames (shifted as a paste takes it)."""
        x = _band(src, ks, mask) * g
        y = np.zeros((result.n_samples, x.shape[1]))
        lo, hi = max(0, -shift), min(result.n_samples, src.n_samples - shift)
        y[lo:hi] = x[lo + shift : hi + shift]
        return y if frames is None else y[frames]

    source = source_band(sidx)
    intended = {"add": own + source, "subtract": own - source}.get(rec["op"], source)
    fig["corr_intended"] = cosine(out, intended)
    fig["corr_source"] = cosine(out, source)
    fig["source_energy_share"] = None if fig["corr_source"] is None else fig["corr_source"] ** 2
    if len(sidx) == len(idx):
        fig["per_imf_corr_source"] = [cosine(_band(result, [k], mask, frames), source_band([ks]))
                                      for k, ks in zip(idx, sidx)]
    return fig


def trend_cutoff_hz(decs: Sequence[Decomposition], mask) -> float:
    """Half the mean frequency of the slowest IMF (the lowest over ``decs``), at most
    :data:`TREND_CUTOFF_HZ`: a low-pass that keeps the trend's band, not the IMFs'."""
    from .ops import imf_frequencies_hz

    slow = [imf_frequencies_hz(d, mask)[-1] for d in decs if d.n_imfs]
    slow = [f for f in slow if f > 0]
    return float(min([TREND_CUTOFF_HZ] + [0.5 * f for f in slow]))


def _trend_op(rec: Mapping, motion: Motion, base: str, names: Sequence[str], result: Decomposition,
              decs: Mapping[str, Decomposition], motion_of) -> dict:
    mask = rec["_mask"]
    weight = rec.get("weight", 1.0)
    src = rec["from"]
    intended = (1.0 - weight) * decs[base].trend[:, mask] + weight * decs[src].trend[:, mask]
    fc = trend_cutoff_hz([decs[base], decs[src]], mask)
    fig: dict = {"weight": weight, "trend_max_abs_error": float(np.abs(result.trend[:, mask] - intended).max()),
                 "cutoff_hz": fc}
    if motion_of is None:
        return fig
    trends = {k: motion_of(decs[k].trend) for k in (src, base)}  # the trends as motions (Fig. 9)
    joints = _joints_of(mask, names)
    sel = _affected(motion, joints)
    pelvis = _pelvis(motion)
    sel[pelvis] = False
    fps = motion.fps
    if sel.any():
        lp = {k: lowpass(posture(m)[:, sel], fps, fc) for k, m in (("blend", motion), ("src", trends[src]),
                                                                    ("base", trends[base]))}
        fig["posture_rms_to_intended_trend_m"] = _rms(lp["blend"] - lp["src"])
        fig["posture_rms_to_base_trend_m"] = _rms(lp["blend"] - lp["base"])
    if motion.skeleton.joint_names[pelvis] in joints:
        path = {k: lowpass(forward_kinematics(m)[:, pelvis, :2], fps, fc)
                for k, m in (("blend", motion), ("src", trends[src]), ("base", trends[base]))}
        fig["root_path_rms_to_intended_trend_m"] = _rms(path["blend"] - path["src"])
        fig["root_path_rms_to_base_trend_m"] = _rms(path["blend"] - path["base"])
    return fig


def measure_fidelity(motion: Motion, sources: Mapping[str, Motion], base: str,
                     decs: Mapping[str, Decomposition], result: Decomposition, records: Sequence[Mapping],
                     channel_names: Sequence[str], touched: Sequence[np.ndarray], motion_of=None) -> dict:
    """The figures of the module notes.

    Parameters
    ----------
    motion : Motion
        The blend.
    sources : mapping name -> Motion
        Every dance aligned onto the blend's skeleton and frames.
    base : str
    decs : mapping name -> Decomposition
        Each dance's decomposition (decomposed channels).
    result : Decomposition
        The edited decomposition the blend was built from.
    records : sequence of dict
        Per operation: ``op``, ``from``, ``gain``, ``weight``, ``window_s``, ``fade_s`` and the
        private ``_mask`` (channels), ``_imfs`` and ``_src_imfs`` (0-based IMF indices).
    channel_names : sequence of str
        Names of the decomposed channels.
    touched : sequence of np.ndarray
        Channel masks of every operation (for the untouched joints).
    motion_of : callable, optional
        (T, C_decomposed) values -> Motion on the blend's skeleton (for the trends as motions).

    Returns
    -------
    dict
        ``operations`` (a dict per operation, keyed like the records' ``label``) and
        ``untouched_joints`` / ``untouched_joints_max_dev_m``.
    """
    per_op = []
    for rec in records:
        if rec["op"] == "merge":
            per_op.append({"label": rec["label"], "op": "merge"})
            continue
        if rec.get("skipped"):  # an empty frequency band: the operation changed nothing
            per_op.append({"label": rec["label"], "op": rec["op"], "skipped": rec["skipped"]})
            continue
        if rec["op"] == "trend":
            fig = _trend_op(rec, motion, base, channel_names, result, decs, motion_of)
        else:
            # the final result, unless a later merge renumbered its IMFs: then right after the op
            after = rec.get("_after", result)
            final = result if result.n_imfs == after.n_imfs else after
            fig = _imf_op(rec, final, rec.get("_before", decs[base]),
                          decs.get(rec.get("from")) if rec.get("from") else None)
        per_op.append({"label": rec["label"], "op": rec["op"], **fig})
    joints: set[str] = set()
    for m in touched:
        joints |= _joints_of(m, channel_names)
    untouched = ~_affected(motion, joints)
    out = {"operations": per_op, "untouched_joints": [n for n, u in zip(motion.skeleton.joint_names, untouched) if u]}
    if untouched.any():
        d = forward_kinematics(motion)[:, untouched] - forward_kinematics(sources[base])[:, untouched]
        out["untouched_joints_max_dev_m"] = float(np.linalg.norm(d, axis=-1).max())
    else:
        out["untouched_joints_max_dev_m"] = None
    return out


def bvh_round_trip_m(motion: Motion) -> float:
    """Largest joint distance (m) between the motion and its BVH text read back."""
    from ..io.bvh import bvh_text, parse_bvh_text

    sk = motion.skeleton
    back = parse_bvh_text(bvh_text(motion), "<blend.bvh>", length_unit_m=sk.length_unit_m, up_axis=sk.up_axis)
    if not back.skeleton.same_layout(sk):
        return float("inf")
    return float(np.abs(forward_kinematics(back) - forward_kinematics(motion)).max())
