"""Fidelity figures of one IMF operation, on the output motion and on the arrays written.

:func:`_motion_imf_op` measures what an IMF operation (gain, drop, cut, add, subtract,
replace, paste) put into the blend's motion (band energy shares, end-effector correlations,
posture angles, achieved gains), :func:`_imf_warnings` words what falls short
(:data:`END_EFFECTOR_CORR_MIN`, :data:`BAND_SHARE_MIN`), and :func:`_arrays_imf_op` checks the
edited decomposition's arrays (``arrays_written``). The figures are described in the module
notes of :mod:`hhtsim.edit.fidelity`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ..hht.decomposition import Decomposition
from ..motion.groups import joint_groups
from ..motion.kinematics import local_rotations
from ..motion.motion import Motion
from ..motion.represent import to_signals
from ..motion.rotations import rotation_angles_deg
from .measures import (
    _pelvis,
    _rms,
    band_edges_hz,
    bandpass,
    cosine,
    effector_positions,
    energy_share,
    mean_pearson,
)
from .ops import imf_frequencies_hz, window_weights
from .retarget import skeleton_roles


#: A replace or paste whose operated end effectors (torso frame) correlate less than this with
#: the source's is warned about: the blend moves the hands (head, feet) otherwise than the
#: source although it carries its rotation bands (another dance's posture under them).
END_EFFECTOR_CORR_MIN = 0.9
#: An operation whose output band holds less than this share of its energy along the intended
#: content (:func:`energy_share`) is warned about.
BAND_SHARE_MIN = 0.8


def _joints_of(mask: np.ndarray, names: Sequence[str]) -> set[str]:
    return {names[c].split("/", 1)[0] for c in np.flatnonzero(mask)}


def _affected(motion: Motion, joints: set[str]) -> np.ndarray:
    """(J,) True for touched joints and everything below them."""
    sk = motion.skeleton
    out = np.zeros(sk.n_joints, dtype=bool)
    for j, n in enumerate(sk.joint_names):
        out[j] = n in joints or (sk.parents[j] >= 0 and out[sk.parents[j]])
    return out


def _window_frames(rec: Mapping, n_frames: int, fps: float) -> np.ndarray | None:
    """Frames an operation with a window (a paste, a cut, any operation given ``span`` or
    ``start_s``) is measured on (inside its fades; all of its window when the fades leave
    nothing at full weight); None for operations without a window (every frame)."""
    if rec.get("window_s") is None:
        return None
    w = window_weights(n_frames, fps, *rec["window_s"], rec["fade_s"])
    return np.flatnonzero(w > 0.999) if np.any(w > 0.999) else np.flatnonzero(w > 0)


def _on_frames(x, n_frames: int, n_channels: int) -> np.ndarray:
    """A record's gain or weight (a number, (T, 1) or (T, C_m)) as a (T, C_m) array."""
    return np.broadcast_to(np.asarray(x, dtype=np.float64), (n_frames, n_channels))


def _expected_gain(rec: Mapping, before_band: np.ndarray, frames: np.ndarray | None, n_frames: int) -> float | None:
    """The gain a gain, drop or cut should achieve on a band ``before_band`` (its ``frames`` of
    ``n_frames``; None: all): its effective gain (``_gain``: keyframed, faded by a window)
    weighted by the band's energy, ``sum(g b^2) / sum(b^2)``; the gain as written when the
    record has no ``_gain``."""
    if "_gain" not in rec:
        return {"gain": rec.get("gain"), "drop": 0.0, "cut": 0.0}.get(rec["op"])
    g = _on_frames(rec["_gain"], n_frames, before_band.shape[1])
    g = g if frames is None else g[frames]
    e = before_band * before_band
    return float(np.sum(g * e) / np.sum(e)) if np.sum(e) > 0 else float(np.mean(g))


def _paste_shift(rec: Mapping, fps: float) -> int:
    """Frames by which a paste reads its source ahead of the blend (``source_start_s``)."""
    if rec["op"] != "paste":
        return 0
    start = rec["window_s"][0]
    src_start = rec.get("source_start_s")
    return int(np.round(((start if src_start is None else src_start) - start) * fps))


def _shifted(x: np.ndarray, shift: int) -> tuple[np.ndarray, np.ndarray]:
    """``x`` read ``shift`` frames ahead (``y[t] = x[t + shift]``) and the (T,) frames that exist."""
    T = x.shape[0]
    y = np.zeros_like(x)
    ok = np.zeros(T, dtype=bool)
    lo, hi = max(0, -shift), min(T, T - shift)
    if hi > lo:
        y[lo:hi] = x[lo + shift : hi + shift]
        ok[lo:hi] = True
    return y, ok


#: Joint groups band shares are reported for, in this order (a joint in none: "other").
_GROUPS = ("root", "spine", "head", "left_arm", "right_arm", "left_leg", "right_leg")
#: End effectors seen from the chest, and those seen from the pelvis.
_CHEST_EFFECTORS = ("left_hand", "right_hand", "left_forearm", "right_forearm", "head")
_PELVIS_EFFECTORS = ("left_foot", "right_foot")


def _joint_list(motion: Motion, joints: set[str]) -> list[str]:
    sk = motion.skeleton
    return [n for j, n in enumerate(sk.joint_names)
            if n in joints and (sk.rotation_orders[j] is not None or sk.has_position[j])]


def _output_signals(out: Motion, reference: Motion, joints: list[str], names: Sequence[str]) -> np.ndarray | None:
    """(T, C) the output's signals of the decomposed channels ``names``, in the pipeline's
    representation (rotation vectors about ``reference``'s mean rotations, or Euler angles);
    None when a channel is not found under its name."""
    rep = "euler" if any(n.endswith("rotation_deg") for n in names) else "rotvec"
    kw = {"joints": joints, "include_constant": True}
    ref = to_signals(reference, rep, **kw) if rep == "rotvec" else None
    sig = to_signals(out, rep, reference=ref, **kw)
    col = {n: i for i, n in enumerate(sig.channel_names)}
    if any(n not in col for n in names):
        return None
    return sig.values[:, [col[n] for n in names]]


def _centred(x: np.ndarray) -> np.ndarray:
    return x - x.mean(axis=0, keepdims=True)


def _channel_groups(motion: Motion, names: Sequence[str]) -> dict[str, np.ndarray]:
    """Channel masks per joint group (``<group>_position`` for metres), and ``all``: every
    rotation channel (radians; the position channels alone when there is no rotation channel)."""
    g = joint_groups(motion.skeleton)
    group_of = {}
    for grp in _GROUPS:
        for n in g[grp]:
            group_of.setdefault(n, grp)
    keys = []
    for n in names:
        joint = n.split("/", 1)[0]
        keys.append(group_of.get(joint, "other") + ("_position" if n.endswith("_m") else ""))
    out = {}
    for k in [*_GROUPS, "other"]:
        for suffix in ("", "_position"):
            m = np.array([key == k + suffix for key in keys])
            if m.any():
                out[k + suffix] = m
    rot = np.array([not n.endswith("_m") for n in names])
    out["all"] = rot if rot.any() else ~rot
    return out


def _moved_effectors(motion: Motion, joints: set[str]) -> list[tuple[int, list[int]]]:
    """(frame joint, effectors) pairs: the end effectors an operation on ``joints`` moves in
    the torso's frame, i.e. with an operated joint of the effector's own limb (its arm, the
    head, its leg) between the frame joint and the effector. (A spine joint some rigs hang the
    legs from would otherwise count the feet of an upper-body operation.)"""
    sk = motion.skeleton
    roles = skeleton_roles(sk)
    groups = joint_groups(sk)
    frame_pelvis = _pelvis(motion)
    frame_chest = sk.index(roles["chest"]) if "chest" in roles else frame_pelvis

    def limb(role: str) -> set[str]:
        side = role.split("_", 1)[0]
        return set(groups["head"] if role == "head" else groups[f"{side}_{'leg' if 'foot' in role else 'arm'}"])

    def moves(frame: int, e: int, role: str) -> bool:
        chain, j = [], int(sk.parents[e])
        while j >= 0 and j != frame:
            chain.append(sk.joint_names[j])
            j = int(sk.parents[j])
        return j == frame and bool(set(chain) & joints & limb(role))

    out = []
    for frame, names in ((frame_chest, _CHEST_EFFECTORS), (frame_pelvis, _PELVIS_EFFECTORS)):
        effs = [sk.index(roles[r]) for r in names if r in roles and sk.index(roles[r]) != frame
                and moves(frame, sk.index(roles[r]), r)]
        if effs:
            out.append((frame, effs))
    return out


def _posture_joints(motion: Motion, joints: set[str]) -> list[int]:
    """Operated joints with rotation channels, moving roots left out (their rotation holds the
    facing, which is where a dance goes, not its posture)."""
    sk = motion.skeleton
    roots = set(sk.moving_roots)
    return [j for j, n in enumerate(sk.joint_names)
            if n in joints and sk.rotation_orders[j] is not None and j not in roots]


def _motion_imf_op(rec: Mapping, out: Motion, src: Motion | None, base: Motion, final: Decomposition,
                   before: Decomposition, src_dec: Decomposition | None, names: Sequence[str],
                   base_name: str) -> dict:
    """The figures on the output motion of one IMF operation (module notes).

    Parameters
    ----------
    rec : mapping
        The operation's record (``_mask``, ``_imfs``, ``_src_imfs``, ``gain``, window).
    out : Motion
        The blend as ``blend.bvh`` holds it.
    src, base : Motion or None, Motion
        The source and the base dance aligned onto the blend's skeleton and frames.
    final : Decomposition
        The edited decomposition (the operated IMFs' frequencies, for the band-pass).
    before, src_dec : Decomposition, Decomposition or None
        What the operation was applied to, and the source's decomposition: the references.
    names : sequence of str
        The decomposed channels' names (``final.channel_names``).
    base_name : str
    """
    mask, idx, op = rec["_mask"], rec["_imfs"], rec["op"]
    joints = _joints_of(mask, names)
    jl = _joint_list(out, joints)
    fps, T = out.fps, out.n_frames
    frames = _window_frames(rec, T, fps)
    frames = np.arange(T) if frames is None else frames
    low, high = band_edges_hz(imf_frequencies_hz(final, mask), idx)
    fig: dict = {"measured_on": "output motion (blend.bvh read back)", "band_hz": [low, high]}
    op_names = [names[c] for c in np.flatnonzero(mask)]
    y = _output_signals(out, base, jl, op_names) if jl else None
    # what the operation put into the operated band of the output: the output less the content
    # outside the operated IMFs of what the operation was applied to (its trend, other IMFs)
    before_band = _band(before, idx, mask)
    # the trend as the operation left it (a replace or paste may take the source's, or part of it)
    trend = rec.get("_after", before).trend[:, mask]
    z = None if y is None else y - (trend + before.imfs[:, :, mask].sum(axis=0) - before_band)
    if src is None:  # gain, drop, cut: the band against the band before the operation
        fig["expected_gain"] = _expected_gain(rec, before_band[frames], frames, T)
        if z is not None:  # rotation channels: a floor lift moves the root's position
            rot = _channel_groups(out, op_names)["all"]
            zb, bb = z[frames][:, rot], before_band[frames][:, rot]
            e = float(np.sum(bb * bb))
            fig["band_gain_achieved"] = float(np.sum(zb * bb) / e) if e > 0 else None
        return fig

    shift = _paste_shift(rec, fps)
    Cm = int(mask.sum())
    g = _on_frames(rec.get("_gain", rec.get("gain") if rec.get("gain") is not None else 1.0), T, Cm)
    w = _on_frames(rec.get("_weight", 1.0), T, Cm)  # a replace's or paste's mix (keyframed, faded)
    if z is not None and src_dec is not None:
        # a paste reads its source ahead, its gain and weight are on the blend's frames
        s, ok = _shifted(_band(src_dec, rec["_src_imfs"], mask), shift)
        s = g * s
        fr = frames[ok[frames]]
        fig["weight_full"] = bool(np.all(w[fr] >= 0.999))
        zc, sc, bc = (_centred(v[fr]) for v in (z, s, before_band))
        sub = -1.0 if op == "subtract" else 1.0
        intended = (bc + sub * sc if op in ("add", "subtract")
                    else _centred(((1.0 - w) * before_band + w * s)[fr]))
        groups = {}
        for k, m in _channel_groups(out, op_names).items():
            groups[k] = {"n_channels": int(m.sum()), "source": energy_share(zc[:, m], sc[:, m]),
                         "base": energy_share(zc[:, m], bc[:, m]),
                         "intended": energy_share(zc[:, m], intended[:, m])}
        fig["band_energy_share_source"] = groups["all"]["source"]
        fig["band_energy_share_base"] = groups["all"]["base"]
        fig["band_energy_share_intended"] = groups["all"]["intended"]
        fig["band_energy_share_by_group"] = {k: v for k, v in groups.items() if k != "all"}

    # end effectors in the torso's frame, band-passed to the operated band
    pairs = _moved_effectors(out, joints)
    fig["end_effector_corr_source"] = fig["end_effector_corr_base"] = None
    if pairs:
        per: dict = {}
        traj: dict = {"out": [], "src": [], "base": []}
        raw: dict = {"out": [], "src": [], "base": []}
        for frame, effs in pairs:
            X = {k: effector_positions(m, effs, frame) for k, m in (("out", out), ("src", src), ("base", base))}
            P = {k: bandpass(v, fps, low, high) for k, v in X.items()}
            P["src"], ok = _shifted(P["src"], shift)
            X["src"] = _shifted(X["src"], shift)[0]
            fr = frames[ok[frames]]
            for k in traj:
                traj[k].append(P[k][fr])
                raw[k].append(X[k][fr])
            for i, e in enumerate(effs):
                per[out.skeleton.joint_names[e]] = {
                    "frame": out.skeleton.joint_names[frame],
                    "source": mean_pearson(P["out"][fr, i], P["src"][fr, i]),
                    "base": mean_pearson(P["out"][fr, i], P["base"][fr, i])}
        cat = {k: np.concatenate(v, axis=1) for k, v in traj.items()}
        fig["end_effector_frame"] = out.skeleton.joint_names[pairs[0][0]]
        fig["end_effector_corr_source"] = mean_pearson(cat["out"], cat["src"])
        fig["end_effector_corr_base"] = mean_pearson(cat["out"], cat["base"])
        fig["end_effector_corr_source_vs_base"] = mean_pearson(cat["src"], cat["base"])
        fig["end_effector_corr_by_joint"] = per
        # the same unfiltered (the trend's band too: the base's slow posture shows here) and the
        # distances, metres
        X = {k: np.concatenate(v, axis=1) for k, v in raw.items()}
        fig["end_effector_corr_source_unfiltered"] = mean_pearson(X["out"], X["src"])
        fig["end_effector_corr_base_unfiltered"] = mean_pearson(X["out"], X["base"])
        fig["end_effector_rms_to_source_m"] = _rms(X["out"] - X["src"])
        fig["end_effector_rms_to_base_m"] = _rms(X["out"] - X["base"])
        # a band-pass cannot part neighbouring IMFs: in a part of the bands the base's next IMF
        # leaks into the figure, so only an operation on every IMF is held to it
        fig["end_effector_all_bands"] = bool(len(idx) == final.n_imfs and (
            src_dec is None or len(rec["_src_imfs"]) == src_dec.n_imfs))

    # posture: mean angle between the operated joints' rotations
    pj = _posture_joints(out, joints)
    if pj:
        R = {k: local_rotations(m)[:, pj] for k, m in (("out", out), ("src", src), ("base", base))}
        R["src"], ok = _shifted(R["src"], shift)
        fr = frames[ok[frames]]
        fig["posture_angle_to_source_deg"] = float(rotation_angles_deg(R["out"][fr], R["src"][fr]).mean())
        fig["posture_angle_to_base_deg"] = float(rotation_angles_deg(R["out"][fr], R["base"][fr]).mean())
    fig["warnings"] = _imf_warnings(rec, fig, base_name)
    return fig


def _imf_warnings(rec: Mapping, fig: Mapping, base_name: str) -> list[str]:
    """Sentences for an operation that carries less than asked (:data:`END_EFFECTOR_CORR_MIN`,
    :data:`BAND_SHARE_MIN`)."""
    out = []
    who = f"fidelity: {rec['label']} ({rec['op']} from {rec['from']})"
    # a replace or paste at a weight below 1 mixes the two dances: held to the intended mix
    if rec["op"] in ("replace", "paste") and fig.get("weight_full", True):
        r, rb = fig.get("end_effector_corr_source"), fig.get("end_effector_corr_base")
        if r is not None and r < END_EFFECTOR_CORR_MIN and fig.get("end_effector_all_bands"):
            joints = ", ".join(fig.get("end_effector_corr_by_joint", {}))
            out.append(f"{who}: the output's end effectors ({joints}) in the {fig.get('end_effector_frame')} "
                       f"frame correlate {r:.2f} with {rec['from']}'s (asked for: >= {END_EFFECTOR_CORR_MIN}) "
                       f"and {'-' if rb is None else f'{rb:.2f}'} with {base_name}'s: the blend moves them "
                       f"otherwise than {rec['from']} (another posture under its bands, or another dance's bands)")
        s = fig.get("band_energy_share_source")
        if s is not None and s < BAND_SHARE_MIN:
            out.append(f"{who}: {s:.2f} of the output's band energy in the operated joints lies along "
                       f"{rec['from']}'s band (asked for: >= {BAND_SHARE_MIN})")
    else:
        s = fig.get("band_energy_share_intended")
        if s is not None and s < BAND_SHARE_MIN:
            out.append(f"{who}: {s:.2f} of the output's band energy in the operated joints lies along the "
                       f"intended band (asked for: >= {BAND_SHARE_MIN})")
    return out


def _band(dec: Decomposition, idx, mask, frames=None) -> np.ndarray:
    x = dec.imfs[np.asarray(idx, dtype=np.int64)][:, :, mask].sum(axis=0)
    return x if frames is None else x[frames]


def _arrays_imf_op(rec: Mapping, result: Decomposition, base: Decomposition, src: Decomposition | None) -> dict:
    """The figures of one IMF operation on the edited decomposition's arrays (what the
    operation wrote, not the motion). ``base``: the decomposition the operation was applied to."""
    mask, idx, sidx = rec["_mask"], rec["_imfs"], rec["_src_imfs"]
    frames = _window_frames(rec, result.n_samples, result.fps)
    out = _band(result, idx, mask, frames)
    own = _band(base, idx, mask, frames)
    fig: dict = {"corr_before": cosine(out, own)}
    if rec["op"] in ("gain", "drop", "cut"):
        e = float(np.sum(own * own))
        fig["achieved_gain"] = float(np.sum(out * own) / e) if e > 0 else None
        fig["expected_gain"] = _expected_gain(rec, own, frames, result.n_samples)
        return fig
    if src is None:
        return fig
    T, Cm = result.n_samples, int(mask.sum())
    g = _on_frames(rec.get("_gain", rec.get("gain") if rec.get("gain") is not None else 1.0), T, Cm)
    w = _on_frames(rec.get("_weight", 1.0), T, Cm)
    g, w = (x if frames is None else x[frames] for x in (g, w))
    shift = _paste_shift(rec, result.fps)

    def source_band(ks) -> np.ndarray:
        """The source's band on the result's frames (shifted as a paste takes it), x gain."""
        x = _band(src, ks, mask)
        y = np.zeros((result.n_samples, x.shape[1]))
        lo, hi = max(0, -shift), min(result.n_samples, src.n_samples - shift)
        y[lo:hi] = x[lo + shift : hi + shift]
        return g * (y if frames is None else y[frames])

    source = source_band(sidx)
    intended = {"add": own + source, "subtract": own - source}.get(rec["op"], (1.0 - w) * own + w * source)
    fig["corr_intended"] = cosine(out, intended)
    fig["corr_source"] = cosine(out, source)
    fig["source_energy_share"] = None if fig["corr_source"] is None else fig["corr_source"] ** 2
    if len(sidx) == len(idx):
        fig["per_imf_corr_source"] = [cosine(_band(result, [k], mask, frames), source_band([ks]))
                                      for k, ks in zip(idx, sidx)]
    return fig
