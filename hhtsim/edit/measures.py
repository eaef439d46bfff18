"""The measures fidelity figures are made of: similarity, filters, bands, postures.

Cosine, Pearson and energy share of signals, zero-phase low- and band-pass filters and the band
edges of IMFs, end-effector positions in a joint's frame, angles between rotations and a
motion's posture (local joint rotations, moving roots left out).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import forward_kinematics, global_transforms
from ..motion.motion import Motion
from .align import heading_rad
from .retarget import skeleton_roles


#: Low-pass cutoff that keeps a dance's slow posture (the trend's band) for posture distances.
TREND_CUTOFF_HZ = 0.25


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
