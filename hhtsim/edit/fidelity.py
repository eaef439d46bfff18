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
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import numpy as np

from ..errors import ParameterError
from ..hht.decomposition import Decomposition
from ..motion.groups import joint_groups
from ..motion.kinematics import forward_kinematics, global_transforms, local_rotations
from ..motion.motion import Motion
from ..motion.represent import to_signals
from .align import heading_rad
from .ops import imf_frequencies_hz, window_weights
from .retarget import skeleton_roles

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

#: Low-pass cutoff that keeps a dance's slow posture (the trend's band) for posture distances.
TREND_CUTOFF_HZ = 0.25
#: A replace or paste whose operated end effectors (torso frame) correlate less than this with
#: the source's is warned about: the blend moves the hands (head, feet) otherwise than the
#: source although it carries its rotation bands (another dance's posture under them).
END_EFFECTOR_CORR_MIN = 0.9
#: An operation whose output band holds less than this share of its energy along the intended
#: content (:func:`energy_share`) is warned about.
BAND_SHARE_MIN = 0.8
#: Order of the Butterworth band-pass (applied forwards and backwards: zero phase).
_BAND_ORDER = 4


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


def bandpass(x: np.ndarray, fps: float, low_hz: float | None, high_hz: float | None) -> np.ndarray:
    """Zero-phase Butterworth band-pass along axis 0.

    Parameters
    ----------
    x : np.ndarray [shape=(T, ...)]
    fps : float
        Sampling rate, Hz.
    low_hz, high_hz : float or None
        Pass band edges, Hz; None leaves that side open (``high_hz`` at or above 0.95 x Nyquist
        counts as open). Both None: ``x`` less its mean.

    Returns
    -------
    np.ndarray [shape=(T, ...)]
        A new array; ``x`` is not changed.
    """
    from scipy.signal import butter, sosfiltfilt

    x = np.asarray(x, dtype=np.float64)
    nyq = fps / 2.0
    lo = None if low_hz is None or low_hz <= 0 else min(low_hz / nyq, 0.95)
    hi = None if high_hz is None or high_hz >= 0.95 * nyq else max(high_hz / nyq, 1e-6)
    if lo is not None and hi is not None and hi <= lo:
        raise ParameterError(f"band-pass edges {low_hz} Hz >= {high_hz} Hz")
    centred = x - x.mean(axis=0, keepdims=True)
    if lo is None and hi is None:
        return centred
    if lo is not None and hi is not None:
        sos = butter(_BAND_ORDER, [lo, hi], btype="bandpass", output="sos")
    elif lo is not None:
        sos = butter(_BAND_ORDER, lo, btype="highpass", output="sos")
    else:
        sos = butter(_BAND_ORDER, hi, btype="lowpass", output="sos")
    pad = 3 * (2 * len(sos) + 1)
    if x.shape[0] <= pad:  # too short to filter: only the mean goes
        return centred
    return sosfiltfilt(sos, centred, axis=0)


def band_edges_hz(freqs_hz: np.ndarray, imfs) -> tuple[float | None, float | None]:
    """The frequency band (Hz) the chosen IMFs span, for a band-pass of a motion.

    Parameters
    ----------
    freqs_hz : np.ndarray [shape=(K,)]
        Mean frequency of each IMF, fastest first (:func:`hhtsim.edit.ops.imf_frequencies_hz`).
    imfs : sequence of int
        0-based indices of the chosen IMFs.

    Returns
    -------
    (low_hz, high_hz) : float or None each
        The geometric mean of the slowest chosen IMF's frequency and the next slower IMF's (half
        its frequency when it is the slowest IMF: the trend lies below), and of the fastest
        chosen IMF's and the next faster's (None, open, when it is the fastest IMF). A set with
        gaps spans its gaps too.
    """
    f = np.asarray(freqs_hz, dtype=np.float64)
    idx = np.asarray(imfs, dtype=np.int64)
    if idx.size == 0 or f.size == 0:
        return None, None
    fast, slow = int(idx.min()), int(idx.max())
    pos = lambda v: v if v > 0 else None
    if slow + 1 < f.size and f[slow + 1] > 0 and f[slow] > 0:
        low = float(np.sqrt(f[slow] * f[slow + 1]))
    else:
        low = pos(0.5 * float(f[slow]))
    high = float(np.sqrt(f[fast] * f[fast - 1])) if fast > 0 and f[fast] > 0 and f[fast - 1] > 0 else None
    return low, high


def energy_share(y: np.ndarray, x: np.ndarray) -> float | None:
    """The share (0..1) of ``y``'s energy that its least-squares projection onto ``x`` explains.

    ``<y, x>**2 / (<y, y> <x, x>)``, the squared uncentred cosine over all elements (``y`` and
    ``x`` of one shape, e.g. (T, C) band-passed signals); None when either is all zeros.
    """
    c = cosine(np.asarray(y, dtype=np.float64), np.asarray(x, dtype=np.float64))
    return None if c is None else min(c * c, 1.0)  # rounding can pass 1


def mean_pearson(a: np.ndarray, b: np.ndarray) -> float | None:
    """Pearson correlation over axis 0 per column, averaged over the columns.

    Parameters
    ----------
    a, b : np.ndarray [shape=(T, ...)]
        E.g. (T, E, 3) effector trajectories; columns are the trailing axes flattened.

    Returns
    -------
    float or None
        Mean over the columns in which neither series is constant; None when there is none.
    """
    a = np.asarray(a, dtype=np.float64).reshape(len(a), -1)
    b = np.asarray(b, dtype=np.float64).reshape(len(b), -1)
    if a.shape != b.shape:
        raise ParameterError(f"mean_pearson: shapes {a.shape} and {b.shape} differ")
    if a.shape[0] < 3:
        return None
    da, db = a - a.mean(axis=0), b - b.mean(axis=0)
    na, nb = np.sqrt(np.sum(da * da, axis=0)), np.sqrt(np.sum(db * db, axis=0))
    # a column that does not move (1e-12 of the larger one's spread) has no correlation
    scale = max(float(na.max(initial=0.0)), float(nb.max(initial=0.0)), 1e-300)
    ok = (na > 1e-12 * scale) & (nb > 1e-12 * scale)
    if not ok.any():
        return None
    return float(np.mean(np.sum(da[:, ok] * db[:, ok], axis=0) / (na[ok] * nb[ok])))


def effector_positions(motion: Motion, effectors: Sequence[int], frame_joint: int) -> np.ndarray:
    """(T, E, 3) positions of joints in the local frame of another joint, metres.

    ``R_frame^T (p_effector - p_frame)`` per frame, from the file's forward kinematics: where a
    hand is as seen from the chest, whatever the pelvis and the facing do.
    """
    R, p = global_transforms(motion)
    rel = p[:, list(effectors)] - p[:, [frame_joint]]
    return np.einsum("tba,teb->tea", R[:, frame_joint], rel) * motion.skeleton.length_unit_m


def rotation_angles_deg(Ra: np.ndarray, Rb: np.ndarray) -> np.ndarray:
    """Angles (degrees) of the rotations between matching rotation matrices.

    Parameters
    ----------
    Ra, Rb : np.ndarray [shape=(..., 3, 3)]

    Returns
    -------
    np.ndarray [shape=(...)]
        ``arccos((trace(Ra^T Rb) - 1) / 2)`` in degrees, 0..180.
    """
    tr = np.einsum("...ji,...ji->...", Ra, Rb)
    return np.degrees(np.arccos(np.clip((tr - 1.0) / 2.0, -1.0, 1.0)))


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


def _read_back(motion: Motion) -> Motion:
    """The motion as ``blend.bvh`` holds it: written as BVH text and parsed again (the motion
    itself when the text does not give the same layout back; the round trip figure says so)."""
    from ..io.bvh import bvh_text, parse_bvh_text

    sk = motion.skeleton
    back = parse_bvh_text(bvh_text(motion), "<blend.bvh>", length_unit_m=sk.length_unit_m, up_axis=sk.up_axis)
    return back if back.skeleton.same_layout(sk) else motion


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
