"""Built-in demo data: a procedurally generated rhythmic dance on hhtsim's own skeleton.

Nothing is downloaded: the skeleton and the dance are made here, so ``make demo`` runs on a
fresh clone. The dance is a sum of beat-locked oscillations (a bounce on every beat, a hip sway
and alternating steps every two beats, arm swings, head nods on half beats), a slow posture
drift and a little sensor-like noise - the structure NA-MEMD is meant to take apart. The root
is placed so that the standing foot stays where it is on the floor (the dancer travels by
stepping), so the demo passes the physics check like real motion capture does.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .motion import Motion
from .skeleton import Skeleton

__all__ = ["demo_skeleton", "demo_motion"]

_ROT = ("Zrotation", "Xrotation", "Yrotation")
_ROOT = ("Xposition", "Yposition", "Zposition") + _ROT

# name, parent, offset (cm, Y up, the performer faces +Z)
_JOINTS = [
    ("Hips", None, (0.0, 0.0, 0.0)),
    ("Spine", "Hips", (0.0, 10.0, 0.0)),
    ("Chest", "Spine", (0.0, 15.0, 0.0)),
    ("Neck", "Chest", (0.0, 22.0, 0.0)),
    ("Head", "Neck", (0.0, 9.0, 1.0)),
    ("LeftShoulder", "Chest", (4.0, 18.0, 0.0)),
    ("LeftArm", "LeftShoulder", (13.0, 0.0, 0.0)),
    ("LeftForeArm", "LeftArm", (28.0, 0.0, 0.0)),
    ("LeftHand", "LeftForeArm", (25.0, 0.0, 0.0)),
    ("RightShoulder", "Chest", (-4.0, 18.0, 0.0)),
    ("RightArm", "RightShoulder", (-13.0, 0.0, 0.0)),
    ("RightForeArm", "RightArm", (-28.0, 0.0, 0.0)),
    ("RightHand", "RightForeArm", (-25.0, 0.0, 0.0)),
    ("LeftUpLeg", "Hips", (9.0, -4.0, 0.0)),
    ("LeftLeg", "LeftUpLeg", (0.0, -42.0, 0.0)),
    ("LeftFoot", "LeftLeg", (0.0, -41.0, 0.0)),
    ("LeftToe", "LeftFoot", (0.0, -6.0, 12.0)),
    ("RightUpLeg", "Hips", (-9.0, -4.0, 0.0)),
    ("RightLeg", "RightUpLeg", (0.0, -42.0, 0.0)),
    ("RightFoot", "RightLeg", (0.0, -41.0, 0.0)),
    ("RightToe", "RightFoot", (0.0, -6.0, 12.0)),
]
_END_SITES = [
    ("Head", (0.0, 18.0, 0.0)),
    ("LeftHand", (15.0, 0.0, 0.0)),
    ("RightHand", (-15.0, 0.0, 0.0)),
    ("LeftToe", (0.0, 0.0, 6.0)),
    ("RightToe", (0.0, 0.0, 6.0)),
]
_STANDING_HIP_CM = 94.5  # leg length (4 + 42 + 41 + 6) plus the stance bend: soles on the floor


def demo_skeleton() -> Skeleton:
    """hhtsim's demo skeleton: 21 joints, centimetres, Y up, ZXY rotations, 6-channel root."""
    names = [j[0] for j in _JOINTS]
    return Skeleton(
        joint_names=tuple(names),
        parents=np.array([-1 if p is None else names.index(p) for _, p, _ in _JOINTS]),
        offsets=np.array([o for _, _, o in _JOINTS]),
        channels=tuple(_ROOT if p is None else _ROT for _, p, _ in _JOINTS),
        end_site_parents=np.array([names.index(p) for p, _ in _END_SITES]),
        end_site_offsets=np.array([o for _, o in _END_SITES]),
        length_unit_m=0.01,
        up_axis="Y",
    )


def demo_motion(
    seconds: float = 20.0,
    *,
    bpm: float = 120.0,
    fps: float = 60.0,
    noise_deg: float = 0.3,
    seed: int = 0,
) -> Motion:
    """A rhythmic dance at a known tempo, on :func:`demo_skeleton`.

    Parameters
    ----------
    seconds : float
        Length in seconds (> 0).
    bpm : float
        Tempo in beats per minute (30-240): the body bounces on every beat, steps and sways
        every two beats and nods the head on half beats. Each foot carries the body while the
        other is lifted, and does not slide.
    fps : float
        Frame rate in Hz.
    noise_deg : float
        Standard deviation of white noise added to every rotation channel, degrees (a fifth of
        it on the hips and legs).
    seed : int
        Seed of the noise and of the small random phase offsets; same seed, same motion.

    Returns
    -------
    Motion
        ``int(seconds * fps) + 1`` frames; values in centimetres and degrees.
    """
    if not (np.isfinite(seconds) and seconds > 0):
        raise ParameterError(f"seconds={seconds} must be > 0")
    if not (30.0 <= bpm <= 240.0):
        raise ParameterError(f"bpm={bpm} must be within 30..240")
    if not (np.isfinite(fps) and fps > 0):
        raise ParameterError(f"fps={fps} must be > 0")
    if noise_deg < 0:
        raise ParameterError(f"noise_deg={noise_deg} must be >= 0")
    rng = np.random.default_rng(seed)
    sk = demo_skeleton()
    t = np.arange(int(round(seconds * fps)) + 1) / fps
    beat_hz = bpm / 60.0
    w = 2.0 * np.pi * beat_hz
    ph = rng.uniform(-0.2, 0.2, size=8)
    sway = np.sin(0.5 * w * t + ph[0])  # one side per two beats
    bounce = 0.5 * (1.0 - np.cos(w * t))  # 0..1, down on every beat
    step_l = np.clip(np.sin(0.5 * w * t + ph[1]), 0.0, None) ** 2  # left lifts, then right
    step_r = np.clip(-np.sin(0.5 * w * t + ph[1]), 0.0, None) ** 2
    drift = np.sin(2.0 * np.pi * 0.04 * t)  # slow posture change (the trend)
    # Euler angles in ZXY channel order for each joint: (Z, X, Y) degrees.
    rot = {name: np.zeros((t.size, 3)) for name, _, _ in _JOINTS}
    rot["Hips"][:, 0] = 6.0 * sway
    rot["Hips"][:, 1] = 4.0 * bounce + 3.0 * drift
    rot["Hips"][:, 2] = 10.0 * np.sin(0.25 * w * t + ph[2]) + 15.0 * drift
    rot["Spine"][:, 0] = -4.0 * sway
    rot["Chest"][:, 2] = -8.0 * np.sin(0.5 * w * t + ph[3])
    rot["Neck"][:, 1] = 6.0 * np.sin(2.0 * w * t + ph[4])  # nods on half beats
    for side, sgn, step in (("Left", 1.0, step_l), ("Right", -1.0, step_r)):
        swing = np.sin(w * t + ph[5] + (0.0 if sgn > 0 else np.pi))
        rot[f"{side}Arm"][:, 0] = sgn * (-65.0 + 20.0 * bounce + 10.0 * drift)
        rot[f"{side}Arm"][:, 2] = 25.0 * swing
        rot[f"{side}ForeArm"][:, 2] = sgn * (30.0 + 25.0 * np.clip(swing, 0.0, None))
        # The pelvis tilts and turns over the legs: each thigh undoes the pelvis's rotation
        # (small angles), so a bounce bends the knees under a pelvis that stays above the feet.
        rot[f"{side}UpLeg"][:, 0] = -rot["Hips"][:, 0]
        rot[f"{side}UpLeg"][:, 1] = -32.0 * step - 15.0 * bounce - rot["Hips"][:, 1]
        rot[f"{side}UpLeg"][:, 2] = -rot["Hips"][:, 2]
        rot[f"{side}Leg"][:, 1] = 55.0 * step + 30.0 * bounce
        rot[f"{side}Foot"][:, 1] = -23.0 * step - 15.0 * bounce
    clean = [rot[name] for name, _, _ in _JOINTS]
    # Stance weights: a foot carries the body alone once the other is lifted (smoothstep over
    # the last 10 % of lift, where both feet change over). The root follows the clean pose:
    # sensor noise jitters the joints, it does not shake the whole body.
    x = np.clip(0.5 + (step_r - step_l) / 0.2, 0.0, 1.0)
    w_left = x * x * (3.0 - 2.0 * x)
    root = _planted_root(sk, clean, fps, np.stack([w_left, 1.0 - w_left], axis=1))
    # A capture solve pins the pelvis and feet to their markers: the angle noise of the hips
    # and legs is a fifth of the rest's (the same noise on the whole chain from pelvis to toe
    # would shake a planted foot by about 1 cm per frame).
    scale = [0.2 if name == "Hips" or "Leg" in name or "Foot" in name or "Toe" in name else 1.0
             for name, _, _ in _JOINTS]
    rotations = [r + k * noise_deg * rng.standard_normal((t.size, 3)) for r, k in zip(clean, scale)]
    values = [root, rotations[0]] + rotations[1:]
    meta = {"source": "hhtsim demo", "bpm": float(bpm), "seed": int(seed)}
    return Motion(sk, np.concatenate(values, axis=1), fps, meta)


def _planted_root(sk: Skeleton, rotations: list[np.ndarray], fps: float,
                  stance: np.ndarray) -> np.ndarray:
    """Root positions (T, 3), cm, file axes, that keep the standing foot where it is.

    The dance is first posed with the root fixed; then the root moves opposite to the
    stance-weighted motion of the balls of the feet (horizontally) and so that the lower foot's
    lowest point stays on the floor (vertically). A dancer travels by stepping, and
    a foot on the floor does not slide.
    """
    from .kinematics import forward_kinematics

    T = rotations[0].shape[0]
    fixed = np.tile([0.0, _STANDING_HIP_CM, 0.0], (T, 1))
    posed = Motion(sk, np.concatenate([fixed] + rotations, axis=1), fps)
    p = forward_kinematics(posed, end_sites=True)  # (T, J + E, 3) metres, Z up
    names = list(sk.joint_names) + list(sk.end_site_names)
    balls = p[:, [names.index("LeftToe"), names.index("RightToe")]]  # (T, 2, 3)
    feet = [[names.index(n) for n in (f"{side}Foot", f"{side}Toe", f"{side}Toe_End")]
            for side in ("Left", "Right")]
    lowest = np.stack([p[:, f, 2].min(axis=1) for f in feet], axis=1)  # (T, 2)
    step = np.diff(balls[:, :, :2], axis=0)  # (T - 1, 2, 2)
    w = 0.5 * (stance[1:] + stance[:-1])
    shift = np.zeros((T, 2))
    shift[1:] = -np.cumsum(np.einsum("tf,tfa->ta", w, step), axis=0)
    # the lower foot on the floor: a soft minimum (0.5 cm) keeps the hips' path smooth where
    # the feet change over
    tau = 0.005
    lift = tau * np.log(np.exp(-(lowest - lowest.min(axis=1, keepdims=True)) / tau).sum(axis=1)) \
        - lowest.min(axis=1)
    # world (x, y, z) Z up -> file (x, z_up, -y) Y up, metres -> cm
    return fixed + np.stack([shift[:, 0], lift, -shift[:, 1]], axis=1) / 0.01
