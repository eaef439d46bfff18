"""How well a motion's accents fall on a beat grid: the beat alignment score and the phase lock.

Two measures of one question, both on times in seconds (any frame rate):

* :func:`beat_alignment_score` - Bailando's BAS (Li et al. 2022, code
  ``utils/beat_align_score.py``): for each reference beat (music, or the base dance's beats),
  ``exp(-d^2 / (2 sigma^2))`` with ``d`` the distance to the nearest motion beat, averaged over
  the reference beats. Bailando counts ``d`` in frames at 60 fps with ``sigma^2 = 9``
  (3 frames): :data:`BAS_SIGMA_S` = 0.05 s here. It rewards accents *on* the beat.
* :func:`resultant_length` of :func:`beat_phases` - the circular alignment: each accent's phase
  within its beat interval (0 on a beat, 2 pi on the next), and the length of the mean of
  ``exp(i phase)``: 1 when every accent sits at the same phase (on, before or after the beat),
  about ``1 / sqrt(n)`` for ``n`` accents unrelated to the beat. It rewards a lock at any phase
  (an arm that peaks half a beat after each step is locked too, though BAS misses it).

Both saturate or drift with the number of accents and beats, so neither means much alone:
:func:`beat_alignment` adds a seeded null (:func:`alignment_null`) of the same accents with
their phases randomised.

Null: every accent moved by its own uniform offset in +-half the median beat interval (wrapped
inside the measured window), so the count and coarse density of the accents stay and only their
relation to the beat goes. A circular shift of the whole accent train is no null for the phase
lock: on a regular grid it rotates every phase by the same angle and leaves the resultant
exactly as it was.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError

__all__ = [
    "BAS_SIGMA_S",
    "NULL_DRAWS",
    "alignment_null",
    "beat_alignment",
    "beat_alignment_score",
    "beat_phases",
    "resultant_length",
]

#: Bailando's sigma: 3 frames at 60 fps, seconds.
BAS_SIGMA_S = 3.0 / 60.0
#: Draws of the null distribution (its 95th percentile moves by about 0.01 between seeds).
NULL_DRAWS = 1000


def _times(name: str, x) -> np.ndarray:
    t = np.asarray(x, dtype=np.float64).reshape(-1)
    if not np.all(np.isfinite(t)):
        raise ParameterError(f"{name} must be finite times in seconds")
    return np.sort(t)


def _check_sigma(sigma_s: float) -> float:
    if not (np.isfinite(sigma_s) and sigma_s > 0):
        raise ParameterError(f"sigma_s={sigma_s} must be a positive number of seconds (Bailando: 0.05)")
    return float(sigma_s)


def beat_alignment_score(motion_beats_s, reference_beats_s, sigma_s: float = BAS_SIGMA_S) -> float:
    """Bailando's beat alignment score (BAS).

    Parameters
    ----------
    motion_beats_s : array-like [shape=(M,)]
        The motion's accents (kinematic beats), seconds.
    reference_beats_s : array-like [shape=(B,)]
        Music or base-dance beats on the same clock, seconds.
    sigma_s : float
        Tolerance, seconds (> 0); default Bailando's 3 frames at 60 fps.

    Returns
    -------
    float
        In [0, 1]: mean over reference beats of ``exp(-d^2 / (2 sigma^2))``; 0 without motion
        beats, NaN without reference beats.
    """
    m, r = _times("motion_beats_s", motion_beats_s), _times("reference_beats_s", reference_beats_s)
    sigma_s = _check_sigma(sigma_s)
    if r.size == 0:
        return float("nan")
    if m.size == 0:
        return 0.0
    d = np.abs(r[:, None] - m[None, :]).min(axis=1)
    return float(np.mean(np.exp(-(d**2) / (2.0 * sigma_s**2))))


def beat_phases(events_s, beats_s) -> np.ndarray:
    """Phase of each event within its beat interval, radians.

    Parameters
    ----------
    events_s : array-like [shape=(M,)]
        Accent times, seconds.
    beats_s : array-like [shape=(B,)]
        Beat grid, seconds, strictly increasing (B >= 2).

    Returns
    -------
    np.ndarray [shape=(M_in,)]
        ``2 pi (t - b_k) / (b_{k+1} - b_k)`` in [0, 2 pi) for the events with
        ``b_0 <= t < b_{B-1}``; events outside the grid have no interval and are left out.
    """
    t, b = _times("events_s", events_s), np.asarray(beats_s, dtype=np.float64).reshape(-1)
    if b.size < 2 or np.any(np.diff(b) <= 0) or not np.all(np.isfinite(b)):
        raise ParameterError(f"beats_s must hold at least 2 strictly increasing times; got {b.size}")
    t = t[(t >= b[0]) & (t < b[-1])]
    k = np.searchsorted(b, t, side="right") - 1
    return 2.0 * np.pi * (t - b[k]) / (b[k + 1] - b[k])


def resultant_length(phases) -> float:
    """Length of the mean resultant vector of angles (radians): 1 locked, ~0 uniform; NaN if
    there are none."""
    p = np.asarray(phases, dtype=np.float64).reshape(-1)
    return float(np.abs(np.mean(np.exp(1j * p)))) if p.size else float("nan")


def alignment_null(events_s, beats_s, window_s, *, sigma_s: float = BAS_SIGMA_S,
                   n_draws: int = NULL_DRAWS, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """BAS and resultant of the events with their phases randomised (module notes).

    Parameters
    ----------
    events_s : array-like [shape=(M,)]
        Accent times, seconds, inside ``window_s``.
    beats_s : array-like [shape=(B,)]
        Reference beats, seconds, B >= 2.
    window_s : (float, float)
        The measured span, seconds: displaced events wrap around inside it.
    sigma_s : float
        BAS tolerance, seconds.
    n_draws : int
        Number of null draws (>= 1).
    seed : int
        Seed of ``numpy.random.default_rng``: the same inputs give the same null.

    Returns
    -------
    bas : np.ndarray [shape=(n_draws,)]
    resultant : np.ndarray [shape=(n_draws,)]
        NaN in draws where no event falls inside the grid.
    """
    t, b = _times("events_s", events_s), _times("beats_s", beats_s)
    lo, hi = (float(x) for x in window_s)
    if not hi > lo:
        raise ParameterError(f"window_s={window_s} must be (start, end) with end > start")
    if b.size < 2:
        raise ParameterError(f"the null needs at least 2 reference beats; got {b.size}")
    if not (isinstance(n_draws, (int, np.integer)) and n_draws >= 1):
        raise ParameterError(f"n_draws={n_draws!r} must be an integer >= 1")
    period = float(np.median(np.diff(b)))
    rng = np.random.default_rng(seed)
    shift = rng.uniform(-0.5 * period, 0.5 * period, size=(int(n_draws), t.size))
    moved = lo + np.mod(t[None, :] + shift - lo, hi - lo)
    bas = np.array([beat_alignment_score(x, b, sigma_s) for x in moved])
    res = np.array([resultant_length(beat_phases(x, b)) for x in moved])
    return bas, res


def _f(x) -> float | None:
    """A float for strict JSON: None for NaN."""
    x = float(x)
    return x if np.isfinite(x) else None


def beat_alignment(events_s, reference_beats_s, window_s, *, sigma_s: float = BAS_SIGMA_S,
                   n_draws: int = NULL_DRAWS, seed: int = 0) -> dict:
    """BAS and phase lock of accents on a beat grid, each with its null (module notes).

    Parameters
    ----------
    events_s : array-like [shape=(M,)]
        The motion's accents, seconds.
    reference_beats_s : array-like [shape=(B,)]
        Music or base-dance beats, seconds.
    window_s : (float, float)
        The span measured, seconds: accents and beats outside it are left out.
    sigma_s, n_draws, seed
        See :func:`alignment_null`.

    Returns
    -------
    dict
        Strict-JSON ready (None for what cannot be measured): ``bas``, ``bas_null_mean``,
        ``bas_null_p95``, ``resultant``, ``mean_phase_deg`` (0 = on the beat),
        ``resultant_null_mean``, ``resultant_null_p95``, ``locked`` (resultant above the
        null's 95th percentile), ``n_accents``, ``n_beats``, ``n_phases`` (accents inside the
        grid), ``sigma_s``, ``null`` (how it was drawn).
    """
    lo, hi = (float(x) for x in window_s)
    t, b = _times("events_s", events_s), _times("reference_beats_s", reference_beats_s)
    t, b = t[(t >= lo) & (t <= hi)], b[(b >= lo) & (b <= hi)]
    sigma_s = _check_sigma(sigma_s)
    out = {"bas": _f(beat_alignment_score(t, b, sigma_s)) if b.size else None,
           "bas_null_mean": None, "bas_null_p95": None, "resultant": None, "mean_phase_deg": None,
           "resultant_null_mean": None, "resultant_null_p95": None, "locked": None,
           "n_accents": int(t.size), "n_beats": int(b.size), "n_phases": 0, "sigma_s": sigma_s,
           "null": (f"each accent displaced by its own uniform offset in +-half the median beat "
                    f"interval, wrapped in the window; {int(n_draws)} draws, seed {int(seed)}")}
    if b.size < 2 or t.size == 0:
        return out
    ph = beat_phases(t, b)
    out["n_phases"] = int(ph.size)
    if ph.size:
        out["resultant"] = _f(resultant_length(ph))
        out["mean_phase_deg"] = _f(np.degrees(np.angle(np.mean(np.exp(1j * ph)))))
    bas0, res0 = alignment_null(t, b, (lo, hi), sigma_s=sigma_s, n_draws=n_draws, seed=seed)
    out["bas_null_mean"], out["bas_null_p95"] = _f(bas0.mean()), _f(np.percentile(bas0, 95))
    res0 = res0[np.isfinite(res0)]
    if res0.size:
        out["resultant_null_mean"] = _f(res0.mean())
        out["resultant_null_p95"] = _f(np.percentile(res0, 95))
        if out["resultant"] is not None:
            out["locked"] = bool(out["resultant"] > out["resultant_null_p95"])
    return out
