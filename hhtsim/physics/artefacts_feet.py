"""Artefacts of the floor and the feet: the floor shifted, the body drifting while a foot is
planted, the legs jittering (:mod:`hhtsim.physics.artefacts` gives their sizes)."""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion
from .anatomy import anatomy

from .artefacts_base import (
    PLANT_HEIGHT_M,
    PLANT_SPEED_M_S,
    _body,
    _check_motion,
    _meta,
    _number,
    _translate,
    limb_chains,
)

__all__ = ["drift_root", "feet_down", "foot_plants", "leg_jitter", "shift_floor"]

# --------------------------------------------------------------------------------------------
# floor, drift, jitter


def shift_floor(motion: Motion, offset_m: float) -> Motion:
    """The whole body raised (``offset_m`` > 0) or lowered (< 0) relative to the floor.

    Parameters
    ----------
    motion : Motion
    offset_m : float
        Metres along the file's up axis (``skeleton.up_axis``), converted to file units with
        ``skeleton.length_unit_m``.

    Returns
    -------
    Motion
        Only the roots' position channels change (see :func:`_translate`): every joint and
        End Site of :func:`hhtsim.forward_kinematics` moves by exactly ``(0, 0, offset_m)``.
    """
    _check_motion(motion)
    off = _number("offset_m", offset_m)
    d = np.zeros((motion.n_frames, 3))
    d[:, 2] = off
    return _meta(motion, _translate(motion, d), kind="shift_floor", offset_m=off)


def foot_plants(motion: Motion, *, height_m: float = PLANT_HEIGHT_M,
                speed_m_s: float = PLANT_SPEED_M_S) -> dict:
    """Frames in which each foot is planted, from forward kinematics.

    A foot point (ankle, toe) is planted when its height is within ``height_m`` of its 5th
    percentile over the clip and its horizontal speed (central differences) is below
    ``speed_m_s``; a foot is planted when its ankle or its toe is.

    Returns
    -------
    dict side -> np.ndarray [shape=(T,), dtype=bool]
    """
    _check_motion(motion)
    h = _number("height_m", height_m, positive=True)
    v = _number("speed_m_s", speed_m_s, positive=True)
    p = forward_kinematics(motion)
    out = {}
    for side, leg in anatomy(motion.skeleton).legs.items():
        down = np.zeros(motion.n_frames, dtype=bool)
        for j in (leg.ankle, leg.toe):
            if j is None:
                continue
            z = p[:, j, 2]
            speed = (np.linalg.norm(np.gradient(p[:, j, :2], axis=0), axis=1) * motion.fps
                     if motion.n_frames > 1 else np.zeros(1))
            down |= (z <= np.percentile(z, 5) + h) & (speed < v)
        out[side] = down
    return out


def feet_down(motion: Motion, humanoid=None) -> np.ndarray:
    """(T,) bool: a foot is down, as the gate labels it (its sole within the contact height of
    the clip's floor level, with hysteresis; :mod:`hhtsim.physics.footwork`), on ``humanoid``
    (default: one built for the skeleton)."""
    from .contacts import foot_spheres
    from .metrics import foot_labels
    from .replay import replay
    from .thresholds import Thresholds

    body = _body(motion, humanoid)
    rep = replay(motion, body, collisions=False, progress=False)
    feet = foot_spheres(body, rep.geom_xpos, rep.geom_xmat)
    down = np.zeros(motion.n_frames, dtype=bool)
    for contact in foot_labels(body, feet, Thresholds(), motion.fps).contacts.values():
        down |= contact
    return down


def drift_root(motion: Motion, mm_per_frame_at_30fps: float, *, direction=None, seed: int = 0,
               humanoid=None, height_m: float = PLANT_HEIGHT_M,
               speed_m_s: float = PLANT_SPEED_M_S) -> Motion:
    """The body drifts horizontally while a foot is down, so feet on the floor slide.

    Parameters
    ----------
    motion : Motion
    mm_per_frame_at_30fps : float
        Drift per frame at 30 fps in millimetres: a speed of 30 x this mm/s, applied as
        ``mm_per_frame_at_30fps * 30 / fps`` mm per frame at the clip's rate.
    direction : array-like [shape=(2,)], optional
        World horizontal direction (X, Y; normalised). Default: a direction drawn from ``seed``.
    seed : int
    humanoid : Humanoid, optional
        With it, a foot is down as the gate labels it (:func:`feet_down`: by the height of its
        sole, whatever its speed); without it, by :func:`foot_plants` on the joints.
    height_m, speed_m_s : float
        Plant detection on the original clip without ``humanoid`` (see :func:`foot_plants`).

    Returns
    -------
    Motion
        The roots' position channels carry the accumulated offset: from frame t - 1 to t the
        body moves by the drift step when a foot is down at frame t (any side), else stays.
        ``meta["artefact"]["frames"]`` lists those drifted frames.
    """
    _check_motion(motion)
    rate = _number("mm_per_frame_at_30fps", mm_per_frame_at_30fps, nonneg=True)
    if direction is None:
        ang = np.random.default_rng(seed).uniform(0.0, 2 * np.pi)
        u = np.array([np.cos(ang), np.sin(ang)])
    else:
        u = np.asarray(direction, dtype=float).reshape(-1)
        if u.shape != (2,) or not np.all(np.isfinite(u)) or np.linalg.norm(u) < 1e-12:
            raise ParameterError(f"direction={direction!r} must be a non-zero (x, y) pair (world "
                                 "horizontal axes), or None for a seeded direction")
        u = u / np.linalg.norm(u)
    if humanoid is not None:
        planted = feet_down(motion, humanoid)
    else:
        planted = np.zeros(motion.n_frames, dtype=bool)
        for down in foot_plants(motion, height_m=height_m, speed_m_s=speed_m_s).values():
            planted |= down
    step_m = rate / 1000.0 * 30.0 / motion.fps
    inc = np.zeros(motion.n_frames)
    inc[1:] = np.where(planted[1:], step_m, 0.0)
    dist = np.cumsum(inc)
    d = np.zeros((motion.n_frames, 3))
    d[:, :2] = dist[:, None] * u
    frames = np.flatnonzero(inc > 0)
    return _meta(motion, _translate(motion, d), kind="drift_root",
                 mm_per_frame_at_30fps=rate, step_mm=step_m * 1000.0, direction=u.tolist(),
                 frames=frames.tolist(), total_m=float(dist[-1]))


def leg_jitter(motion: Motion, amplitude_deg: float, freq_hz: float = 5.0, *, seed: int = 0) -> Motion:
    """Sinusoidal jitter on the leg joints.

    Parameters
    ----------
    motion : Motion
    amplitude_deg : float
        Added to each rotation channel (degrees) of the hip, knee and ankle of both legs
        (:func:`limb_chains`) as ``amplitude_deg * sin(2 pi freq_hz t + phase)``, t = frame / fps
        and a phase per channel drawn from ``seed`` (``meta["artefact"]["phases"]``, radians,
        per column of ``meta["artefact"]["columns"]``).
    freq_hz : float

    Returns
    -------
    Motion
        Only those channels change.
    """
    _check_motion(motion)
    amp = _number("amplitude_deg", amplitude_deg, nonneg=True)
    f = _number("freq_hz", freq_hz, positive=True)
    sk = motion.skeleton
    chains = limb_chains(motion)
    joints = sorted({j for k, c in chains.items() if k.endswith("_leg") for j in c})
    cols = [int(c) for j in joints if sk.has_rotation[j] for c in sk.rotation_columns[j]]
    if not cols:
        raise ParameterError("motion: no leg joints with rotation channels were found for leg_jitter")
    phases = np.random.default_rng(seed).uniform(0.0, 2 * np.pi, len(cols))
    values = motion.values.copy()
    t = motion.times_s[:, None]
    values[:, cols] += amp * np.sin(2 * np.pi * f * t + phases)
    return _meta(motion, values, kind="leg_jitter", amplitude_deg=amp, freq_hz=f,
                 joints=[sk.joint_names[j] for j in joints], columns=cols, phases=phases.tolist())


