"""Beats from the motion alone, for dances whose music is not available (Perfume, CMU salsa).

A motion onset envelope is built from joint speeds and fed to the same dynamic-programming
tracker as music (:func:`hhtsim.beats.audio.beats_from_envelope`).

Joint speeds are measured relative to the body's root horizontally (``relative_to_root``,
default): travel across the floor is no accent, and a dancer who travels by stepping (the
built-in demo, the Perfume routine) otherwise adds the stepping root's speed to every joint.
Measured with the same tracker: demo 90 and 100 BPM at 60 fps read 92.3 and 103.4 BPM with
world speeds, 90.9 and 100.0 relative to the root; aachan and kashiyuka (the same song) 130.4
and 122.4 with world speeds, 127.7 and 125.0 relative to the root.

Envelope choice (measured with librosa 0.11, 100 Hz envelope, default settings, on
``demo_motion`` at 100/120/140 BPM and 30/60 fps, and on Perfume ``aachan.bvh`` without frame 0;
world speeds):

* ``"rise"`` (default): positive part of the time derivative of the summed joint speed, i.e.
  where the body *starts* to move (accents, hits). Demo: within 0.3 % at all six tempo/fps
  pairs; Perfume: 130.4 BPM (the paper reports about 130; 127.7 relative to the root).
* ``"fall"``: positive part of minus that derivative (decelerations into stops). Demo: within
  0.3 %; Perfume: 122.4 BPM.
* ``"stillness"``: ``max(speed) - speed``, peaks where the dancer stops. Demo: up to 3.4 % off
  (100 BPM at 30 fps); Perfume: 125.0 BPM.
* Raw speed is not offered: a joint oscillating at the beat has two speed peaks per cycle, so
  it locks to half beats or wanders (demo 120 BPM -> 122-145 BPM).

CMU salsa 60_01 (no music either; the paper estimates a slow salsa, ~150 BPM) is weakly
periodic in 18.7 s and gives 95.2 BPM by default (61_01: 117.6); a feet-only envelope
(``joints="feet", tempo_range_bpm=(120, 240)``; the group is each foot with everything below
it: rFoot and lFoot there) gives 157.9 BPM (median beat interval 171.4 BPM), 61_01 150.0
(162.2); shins and feet (``["rShin", "rFoot", "lShin", "lFoot"]``) give 146.3 (150.0) and
166.7 (166.7); ``benchmarks/bench_paper_analysis.py`` prints these. Treat salsa tempi from motion as uncertain. Perfume
``kashiyuka.bvh`` (same song as aachan) gives 122.4 BPM.

Octave errors: a dancer accents beats, half beats and bars, so the envelope's periodicity is
ambiguous by factors of 2. ``tempo_range_bpm=(80, 160)`` (default, one octave) adds a soft
preference for that range to librosa's log-normal prior around ``start_bpm``
(:func:`hhtsim.beats.audio._tempo_prior`): a tempo a whole octave outside it needs a far
stronger periodicity to win, one just outside (75, 170 BPM) is still found. Pass a different
range, None (librosa's prior only) or a fixed ``bpm`` when the tempo is known.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..errors import ParameterError
from .audio import beats_from_envelope
from .._validate import check_positive
from .segment import Beats

__all__ = ["ENVELOPE_RATE_HZ", "ENVELOPE_KINDS", "KINEMATIC_SMOOTH_S", "beats_from_motion", "kinematic_beats_s",
           "motion_onset_envelope"]

#: The motion envelope is resampled to this rate (tracker sr = 100, hop = 1): independent of the
#: capture fps, and fine enough that the estimated tempo (quantised to 6000 / lag BPM) is within
#: 0.7 % at 120 BPM and 1.3 % at 160 BPM, where 30 fps frames would give steps of 4-7 %.
ENVELOPE_RATE_HZ = 100.0
ENVELOPE_KINDS = ("rise", "fall", "stillness")
#: The envelope is divided by this percentile of itself and clipped at 1.
CLIP_PERCENTILE = 99.0


def _smooth(x: np.ndarray, sigma_frames: float) -> np.ndarray:
    from scipy.ndimage import gaussian_filter1d

    return gaussian_filter1d(x, sigma_frames, mode="nearest") if sigma_frames > 0 else x


def _joint_indices(skeleton, joints) -> list[int]:
    """Indices of a joint selection: a group ("feet", "hands", "lower", ...), comma-separated
    names, or a sequence of names, groups and indices (see ``hhtsim.motion.select_joints``)."""
    from ..motion.groups import select_joints

    items = [joints] if isinstance(joints, (str, int, np.integer)) else list(joints)
    if not items:
        raise ParameterError("joints must name at least one joint (or be None for all)")
    idx = {skeleton.index(j) for j in items if isinstance(j, (int, np.integer))}
    names = [str(j) for j in items if not isinstance(j, (int, np.integer))]
    if names:
        idx |= {skeleton.index(n) for n in select_joints(skeleton, names)}
    return sorted(idx)


def _joint_speed(motion, joints, relative_to_root: bool) -> np.ndarray:
    """(T, J_sel) speed of each selected joint, m/s, horizontally relative to the root if asked."""
    from ..motion.kinematics import forward_kinematics

    p = forward_kinematics(motion)  # (T, J, 3) metres
    if relative_to_root:
        # travel across the floor is no accent: horizontal positions relative to the body's root
        root = p[:, motion.skeleton.moving_roots[0], :2]
        p = np.concatenate([p[..., :2] - root[:, None], p[..., 2:]], axis=-1)
    if joints is not None:
        p = p[:, _joint_indices(motion.skeleton, joints)]
    # Central differences keep speed on the frame clock (no half-frame shift).
    return np.linalg.norm(np.gradient(p, axis=0), axis=-1) * motion.fps


def motion_onset_envelope(
    motion,
    *,
    joints=None,
    kind: str = "rise",
    smooth_s: float = 0.03,
    rate_hz: float = ENVELOPE_RATE_HZ,
    relative_to_root: bool = True,
) -> tuple[np.ndarray, float]:
    """A beat-tracking onset envelope from joint speeds.

    Parameters
    ----------
    motion : Motion
        Any frame rate; positions from forward kinematics in metres.
    joints : str or sequence of str or int, optional
        Joints whose speeds are summed (default: all): a joint group (``"feet"``,
        ``"hands"``, ``"lower"``, ... of :func:`hhtsim.motion.joint_groups`), comma-separated
        names, or a sequence of names, groups and indices. Hands or feet only, for example,
        ignore the slow trunk.
    kind : {"rise", "fall", "stillness"}
        ``"rise"``: positive part of d(speed)/dt (default, see module notes); ``"fall"``:
        positive part of -d(speed)/dt; ``"stillness"``: max(speed) - speed.
    smooth_s : float
        Standard deviation of the Gaussian smoothing of the summed speed, seconds (>= 0):
        removes capture jitter, which a derivative would amplify, and anti-aliases the
        resampling.
    rate_hz : float
        Output frame rate, Hz (> 0).
    relative_to_root : bool
        Measure horizontal positions relative to the body's root (the first of
        ``skeleton.moving_roots``), so travel across the floor adds no speed (default True).

    Returns
    -------
    envelope : np.ndarray [shape=(N,)]
        Onset strength in [0, 1]: divided by its 99th percentile and clipped at 1, so a single
        glitch cannot dominate (all zeros for a motionless clip);
        sample ``n`` at time ``n / rate_hz`` seconds from frame 0,
        ``N = floor((T - 1) / fps * rate_hz) + 1``.
    rate_hz : float
        Its frame rate, Hz.
    """
    from ..motion.motion import Motion

    if not isinstance(motion, Motion):
        raise ParameterError(f"motion must be a hhtsim Motion, got {type(motion).__name__}")
    if motion.n_frames < 3:
        raise ParameterError(f"motion has {motion.n_frames} frames; beat tracking needs at least 3")
    if kind not in ENVELOPE_KINDS:
        raise ParameterError(f"kind={kind!r} must be one of {ENVELOPE_KINDS}")
    if not (np.isfinite(smooth_s) and smooth_s >= 0):
        raise ParameterError(f"smooth_s={smooth_s} must be a finite number of seconds >= 0")
    rate_hz = check_positive("rate_hz", rate_hz)
    fps = motion.fps
    speed = _smooth(_joint_speed(motion, joints, relative_to_root).sum(axis=1), smooth_s * fps)
    if kind == "stillness":
        env = speed.max() - speed
    else:
        d = np.gradient(speed) * fps  # m/s^2
        env = np.maximum(d if kind == "rise" else -d, 0.0)
    t = np.arange(motion.n_frames) / fps
    t_new = np.arange(int(np.floor(t[-1] * rate_hz + 1e-9)) + 1) / rate_hz
    env = np.interp(t_new, t, env)
    # Robust scale: one glitch (a marker swap, the jump out of a rest pose) must not dwarf
    # every beat, since the tracker normalises by the envelope's std and trims weak beats.
    top = np.percentile(env, CLIP_PERCENTILE)
    if not top > 0:
        top = env.max()
    return (np.minimum(env / top, 1.0) if top > 0 else np.zeros_like(env)), rate_hz


def beats_from_motion(
    motion,
    *,
    start_bpm: float = 120.0,
    tightness: float = 100.0,
    bpm: float | None = None,
    beats_per_bar: int = 4,
    tempo_range_bpm: tuple[float, float] | None = (80.0, 160.0),
    trim: bool = True,
    joints=None,
    kind: str = "rise",
    smooth_s: float = 0.03,
    relative_to_root: bool = True,
) -> Beats:
    """Beats of a dance from its motion alone (no music).

    Parameters
    ----------
    motion : Motion
        Drop a T-pose rest frame first (``motion.with_values(motion.values[1:])``): its jump
        into the dance is a huge false onset.
    start_bpm : float
        Centre of the tempo prior, BPM (> 0).
    tightness : float
        DP tightness (> 0).
    bpm : float, optional
        Fixed tempo, BPM: the DP places beats at exactly this tempo.
    beats_per_bar : int
        Beats per bar (>= 1). Downbeats: the bar phase with the largest mean envelope at its
        beats (the dancer's strongest accents).
    tempo_range_bpm : (float, float) or None
        Preferred tempo range, BPM, with soft edges; default (80, 160), one octave, against
        octave errors (module notes). None: librosa's prior around ``start_bpm`` only.
    trim : bool
        Drop weak beats at the start and end.
    joints, kind, smooth_s, relative_to_root
        Passed to :func:`motion_onset_envelope`.

    Returns
    -------
    Beats
        ``source="motion"``, times in seconds from frame 0, ``duration_s = T / fps``.

    Examples
    --------
    >>> from hhtsim.motion.demo import demo_motion
    >>> b = beats_from_motion(demo_motion(20.0, bpm=120, fps=30))
    >>> round(b.tempo_bpm)
    120
    """
    env, rate = motion_onset_envelope(motion, joints=joints, kind=kind, smooth_s=smooth_s,
                                      relative_to_root=relative_to_root)
    beats = beats_from_envelope(
        env, rate, 1, start_bpm=start_bpm, tightness=tightness, bpm=bpm,
        beats_per_bar=beats_per_bar, trim=trim, tempo_range_bpm=tempo_range_bpm,
        source="motion", duration_s=motion.n_frames / motion.fps,
    )
    if joints is not None:
        joints = tuple(motion.skeleton.joint_names[j] for j in _joint_indices(motion.skeleton, joints))
    settings = {**beats.settings, "kind": kind, "smooth_s": float(smooth_s), "joints": joints,
                "relative_to_root": bool(relative_to_root)}
    return replace(beats, settings=settings)


#: Bailando's smoothing of the mean joint speed before its minima are taken: 5 frames at
#: 60 fps, seconds (so any capture rate finds the same minima).
KINEMATIC_SMOOTH_S = 5.0 / 60.0


def kinematic_beats_s(motion, *, joints=None, smooth_s: float = KINEMATIC_SMOOTH_S,
                      relative_to_root: bool = True) -> np.ndarray:
    """A motion's own accents: local minima of its mean joint speed (Bailando's motion beats).

    Where the selected joints come to a stop before changing direction - the hit of an arm,
    a foot set down. These are what :func:`hhtsim.beats.score.beat_alignment_score` compares
    with music or another dance's beats; unlike :func:`beats_from_motion` no tempo is assumed,
    so accents off the beat stay off it.

    Parameters
    ----------
    motion : Motion
        Any frame rate (>= 3 frames).
    joints : str or sequence of str or int, optional
        Joints whose speeds are averaged (default all), as in :func:`motion_onset_envelope`.
    smooth_s : float
        Standard deviation of the Gaussian smoothing of the mean speed, seconds (>= 0);
        default Bailando's 5 frames at 60 fps.
    relative_to_root : bool
        Horizontal positions relative to the body's root (default True): travel is no accent.

    Returns
    -------
    np.ndarray [shape=(M,)]
        Times of the strict local minima, seconds from frame 0 (on frames: ``k / fps``),
        increasing; the first and last frames are never minima.
    """
    from ..motion.motion import Motion

    if not isinstance(motion, Motion):
        raise ParameterError(f"motion must be a hhtsim Motion, got {type(motion).__name__}")
    if motion.n_frames < 3:
        raise ParameterError(f"motion has {motion.n_frames} frames; accents need at least 3")
    if not (np.isfinite(smooth_s) and smooth_s >= 0):
        raise ParameterError(f"smooth_s={smooth_s} must be a finite number of seconds >= 0")
    speed = _smooth(_joint_speed(motion, joints, relative_to_root).mean(axis=1), smooth_s * motion.fps)
    k = np.flatnonzero((speed[1:-1] < speed[:-2]) & (speed[1:-1] < speed[2:])) + 1
    return k / motion.fps
