"""The Motion: channel values over time on a Skeleton."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Mapping

import numpy as np

from ..errors import ParameterError
from .skeleton import Skeleton, readonly

__all__ = ["Motion"]


@dataclass(frozen=True, eq=False)
class Motion:
    """Motion data exactly as a BVH file holds it.

    Parameters
    ----------
    skeleton : Skeleton
    values : np.ndarray [shape=(T, C)]
        Channel values, time first, columns in the skeleton's channel order
        (``skeleton.channel_names``); positions in file units, rotations in degrees.
        Stored read-only.
    fps : float
        Frames per second (1 / BVH ``Frame Time``).
    meta : Mapping
        Free-form provenance (source path, ...). Stored read-only.
    """

    skeleton: Skeleton
    values: np.ndarray
    fps: float
    meta: Mapping = field(default_factory=dict)

    def __post_init__(self):
        values = readonly(self.values)
        if values.ndim != 2 or values.shape[1] != self.skeleton.n_channels:
            raise ParameterError(
                f"values has shape {values.shape}; expected (T, {self.skeleton.n_channels}) "
                "for this skeleton"
            )
        if not np.all(np.isfinite(values)):
            t, c = np.argwhere(~np.isfinite(values))[0]
            raise ParameterError(
                f"values must be finite; frame {t} channel {self.skeleton.channel_names[c]!r} "
                f"is {values[t, c]}"
            )
        fps = float(self.fps)
        if not (np.isfinite(fps) and fps > 0):
            raise ParameterError(f"fps={self.fps} must be > 0")
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "fps", fps)
        object.__setattr__(self, "meta", MappingProxyType(dict(self.meta)))

    @property
    def n_frames(self) -> int:
        return self.values.shape[0]

    @property
    def duration_s(self) -> float:
        """Length in seconds, T / fps (each frame lasts one frame period)."""
        return self.n_frames / self.fps

    @property
    def times_s(self) -> np.ndarray:
        """(T,) frame times in seconds from the first frame."""
        return np.arange(self.n_frames) / self.fps

    def channel(self, joint: int | str, channel: str) -> np.ndarray:
        """(T,) values of one channel, e.g. ``motion.channel("Hips", "Xrotation")``."""
        j = self.skeleton.index(joint)
        chs = self.skeleton.channels[j]
        if channel not in chs:
            raise ParameterError(
                f"joint {self.skeleton.joint_names[j]!r} has channels {chs}, not {channel!r}"
            )
        return self.values[:, self.skeleton.channel_offsets[j] + chs.index(channel)]

    def with_values(self, values: np.ndarray, **meta) -> "Motion":
        """A new Motion on the same skeleton and fps with other values (and extra meta)."""
        return Motion(self.skeleton, values, self.fps, {**self.meta, **meta})

    def replace(self, **changes) -> "Motion":
        """``dataclasses.replace`` for a Motion (validates again)."""
        return replace(self, **changes)

    def __repr__(self) -> str:
        src = self.meta.get("source")
        tail = f", source={src!r}" if src else ""
        return (
            f"Motion(joints={self.skeleton.n_joints}, frames={self.n_frames}, "
            f"fps={self.fps:g}, channels={self.skeleton.n_channels}{tail})"
        )
