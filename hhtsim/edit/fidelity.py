"""Does a blend contain what its scenario asked for? Figures for ``blend.json``.

Everything a warning is raised on is measured **on the output motion**: the blend written as
BVH text and read back (what ``blend.bvh`` holds), then forward kinematics or the rotation
signals of its joints. Figures on the edited decomposition's arrays only check that an
operation's code copied what it should (a replace copies the source's IMFs, so their cosine
with the source is 1.0 by construction); they are kept under ``arrays_written``.

Per operation (on the final edited decomposition, or right after the operation when a later
``merge`` renumbers the IMFs; a paste inside its window, the source shifted as the paste took it):

* IMF operations with a source (``replace``, ``add``, ``subtract``, ``paste``), on the output motion:

  - ``band_energy_share_source`` / ``_base`` / ``_intended`` (fractions 0..1): the output's
    signals of the operated channels (rotation vectors about the base dance's mean rotations,
    radians, or Euler angles: the representation the pipeline decomposed), less the content
    outside the operated IMFs of what the operation was applied to (the base dance's trend and
    other IMFs for a first operation), is what the operation put into the band. It is compared
    with the source's operated IMFs (x gain), the operated IMFs before the operation ("base")
    and the intended content (the source's for a replace or paste, base + or - gain x source
    for an add or subtract). The share of a reference is the fraction of the band's energy its
    least-squares projection onto that reference explains, ``<y, x>**2 / (<y, y> <x, x>)``
    (:func:`energy_share`, centred over the measured frames); the source's and the base's
    shares overlap when the two dances move alike, so they need not sum to 1; a later operation
    on the same channels and band lowers them. (The references come from the dances'
    decompositions, not a band-pass: a filter cannot part neighbouring IMFs, whose spectra
    overlap.) ``band_energy_share_by_group``: the same per joint group (spine, head, left_arm,
    ...; ``*_position`` for position channels in metres).
  - ``end_effector_corr_source`` / ``_base`` (Pearson, -1..1): trajectories of the end effectors
    the operation moves (hands, forearms, head; feet) in the torso's frame (positions relative
    to the chest joint, turned into the chest's local frame; the feet in the pelvis's frame),
    band-passed to the operated IMFs' band (``band_hz``, :func:`band_edges_hz`, zero phase),
    against the source's and the base's (both as aligned onto the blend's frames), Pearson over
    time per coordinate, averaged over xyz and effectors. ``end_effector_corr_source_vs_base``:
    the same between the two dances (how far apart the two figures can be at all);
    ``end_effector_corr_by_joint``; ``*_unfiltered`` at every frequency (the trend's too) and
    ``end_effector_rms_to_source_m`` / ``_base_m`` (metres). ``end_effector_all_bands`` is
    false for an operation on a part of the IMFs: the band-pass lets the base's neighbouring
    IMF into the figure, so it is reported but not warned on.
  - ``posture_angle_to_source_deg`` / ``_base_deg``: mean angle (degrees) between the output's
    and each dance's local joint rotations of the operated joints (moving roots left out: their
    rotation holds the facing, which is where a dance goes, not its posture).

  A warning (``warnings`` of the operation and of the whole ``fidelity`` entry, and a Python
  ``UserWarning``) when a replace or paste of every IMF has ``end_effector_corr_source`` below
  :data:`END_EFFECTOR_CORR_MIN`, a replace or paste has ``band_energy_share_source`` below
  :data:`BAND_SHARE_MIN`, or an add or subtract ``band_energy_share_intended`` below it.
* ``gain`` / ``drop`` / ``cut``: ``band_gain_achieved``, the output's band (as above, rotation
  channels) against the band before the operation, ``<out, before> / <before, before>``, next
  to ``expected_gain``.
* ``trend``: the low-pass posture difference (metres) of the blend to the intended trend and to
  the base dance's trend, both as motions (the paper's Fig. 9), on pelvis-relative,
  heading-free joint positions of the touched joints, low-passed below the slowest IMF
  (:func:`trend_cutoff_hz`); the same for the pelvis path on the floor when the root is
  touched. A trend swap should be near the intended trend and far from the base's.

``arrays_written`` (the edited decomposition's arrays, not the motion): cosines of the touched
band with the intended content, the source's band and the band before the operation
(``corr_intended``, ``corr_source``, ``corr_before``), ``source_energy_share = corr_source**2``,
per-IMF cosines; the achieved gain of gain/drop/cut; a trend's largest error.

For the whole blend: the largest distance (m) by which a joint that no operation touched (nor
any joint above it) moved from the base dance, and the BVH round trip (write the text, parse it,
compare forward kinematics).

This module holds :func:`measure_fidelity`, the trend operations' figures and the BVH round
trip; the measures they are made of are in :mod:`hhtsim.edit.measures` and the figures of
IMF operations in :mod:`hhtsim.edit.imf_fidelity` (their public names importable from here).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import numpy as np

from ..hht.decomposition import Decomposition
from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion
from ..motion.rotations import rotation_angles_deg
from .imf_fidelity import (
    BAND_SHARE_MIN,
    END_EFFECTOR_CORR_MIN,
    _affected,
    _arrays_imf_op,
    _joints_of,
    _motion_imf_op,
    _on_frames,
)
from .measures import (
    TREND_CUTOFF_HZ,
    _pelvis,
    _rms,
    band_edges_hz,
    bandpass,
    cosine,
    effector_positions,
    energy_share,
    lowpass,
    mean_pearson,
    posture,
)
from .ops import imf_frequencies_hz

# the measures (measures.py) and the IMF operations' figures (imf_fidelity.py) stay importable from here
__all__ = [
    "BAND_SHARE_MIN",
    "END_EFFECTOR_CORR_MIN",
    "TREND_CUTOFF_HZ",
    "band_edges_hz",
    "bandpass",
    "bvh_round_trip_m",
    "cosine",
    "effector_positions",
    "energy_share",
    "lowpass",
    "measure_fidelity",
    "mean_pearson",
    "posture",
    "rotation_angles_deg",
    "trend_cutoff_hz",
]


def _read_back(motion: Motion) -> Motion:
    """The motion as ``blend.bvh`` holds it: written as BVH text and parsed again (the motion
    itself when the text does not give the same layout back; the round trip figure says so)."""
    from ..io.bvh import bvh_text, parse_bvh_text

    sk = motion.skeleton
    back = parse_bvh_text(bvh_text(motion), "<blend.bvh>", length_unit_m=sk.length_unit_m, up_axis=sk.up_axis)
    return back if back.skeleton.same_layout(sk) else motion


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
    # the effective weight (keyframed, per joint group, faded by a window) when the record has it
    w = _on_frames(rec.get("_weight", weight), result.n_samples, int(mask.sum()))
    intended = (1.0 - w) * decs[base].trend[:, mask] + w * decs[src].trend[:, mask]
    fc = trend_cutoff_hz([decs[base], decs[src]], mask)
    fig: dict = {"weight": weight, "cutoff_hz": fc,
                 "arrays_written": {"trend_max_abs_error": float(np.abs(result.trend[:, mask] - intended).max())}}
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
        ``operations`` (a dict per operation, keyed like the records' ``label``; the figures on
        the output motion at the top, those on the edited arrays under ``arrays_written``),
        ``warnings`` (every operation's, also raised as ``UserWarning``) and
        ``untouched_joints`` / ``untouched_joints_max_dev_m``.
    """
    read = _read_back(motion)  # measured on what blend.bvh holds
    per_op = []
    all_warnings: list[str] = []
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
            before_dec = rec.get("_before", decs[base])
            arrays = _arrays_imf_op(rec, final, before_dec, decs.get(rec.get("from")) if rec.get("from") else None)
            src = sources.get(rec.get("from")) if rec.get("from") else None
            fig = {**_motion_imf_op(rec, read, src, sources[base], final, before_dec,
                                    decs.get(rec.get("from")) if rec.get("from") else None, channel_names, base),
                   "arrays_written": arrays}
        for w in fig.get("warnings", ()):
            warnings.warn(w, UserWarning, stacklevel=2)
            all_warnings.append(w)
        per_op.append({"label": rec["label"], "op": rec["op"], **fig})
    joints: set[str] = set()
    for m in touched:
        joints |= _joints_of(m, channel_names)
    untouched = ~_affected(motion, joints)
    out = {"operations": per_op, "warnings": all_warnings,
           "untouched_joints": [n for n, u in zip(motion.skeleton.joint_names, untouched) if u]}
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
