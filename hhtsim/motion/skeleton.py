"""The Skeleton: a joint hierarchy with the channel layout of its motion file."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from .._arrays import readonly
from ..errors import ParameterError

__all__ = ["Skeleton", "POSITION_CHANNELS", "ROTATION_CHANNELS", "readonly"]

POSITION_CHANNELS = ("Xposition", "Yposition", "Zposition")
ROTATION_CHANNELS = ("Xrotation", "Yrotation", "Zrotation")


@dataclass(frozen=True, eq=False)
class Skeleton:
    """A joint hierarchy.

    Parameters
    ----------
    joint_names : tuple of str [length J]
        Every ROOT/JOINT name, in file order (parents precede children).
    parents : np.ndarray [shape=(J,), dtype=int]
        Index of each joint's parent, -1 for a root.
    offsets : np.ndarray [shape=(J, 3)]
        OFFSET of each joint in its parent's frame, in file units (see ``length_unit_m``).
    channels : tuple of tuple of str [length J]
        Each joint's channels in file order, e.g. ``("Xposition", ..., "Zrotation", ...)``.
    end_site_parents : np.ndarray [shape=(E,), dtype=int]
        Joint index each End Site hangs from.
    end_site_offsets : np.ndarray [shape=(E, 3)]
        End Site OFFSETs in file units.
    position_replaces_offset : np.ndarray [shape=(J,), dtype=bool]
        For joints with position channels: True when the channels are the joint's absolute local
        translation (they replace OFFSET, as in the Bandai files), False when they are added to
        OFFSET (as in the iClone CMU files). Meaningless for joints without position channels.
    length_unit_m : float
        Metres per file length unit (0.01 for centimetres).
    up_axis : str
        "Y" or "Z": the file's vertical axis. World coordinates from hhtsim are always Z up.
    """

    joint_names: tuple[str, ...]
    parents: np.ndarray
    offsets: np.ndarray
    channels: tuple[tuple[str, ...], ...]
    end_site_parents: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    end_site_offsets: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    position_replaces_offset: np.ndarray | None = None
    length_unit_m: float = 1.0
    up_axis: str = "Y"

    def __post_init__(self):
        names = tuple(str(n) for n in self.joint_names)
        J = len(names)
        if J == 0:
            raise ParameterError("a Skeleton needs at least one joint")
        if len(set(names)) != J:
            dup = sorted({n for n in names if names.count(n) > 1})
            raise ParameterError(f"joint names must be unique; repeated: {dup}")
        parents = readonly(self.parents, np.int64)
        offsets = readonly(self.offsets)
        if parents.shape != (J,) or offsets.shape != (J, 3):
            raise ParameterError(
                f"parents {parents.shape} and offsets {offsets.shape} must be ({J},) and ({J}, 3)"
            )
        for j, p in enumerate(parents):
            if not (-1 <= p < j):
                raise ParameterError(
                    f"joint {names[j]!r} has parent index {p}; parents must precede children"
                )
        channels = tuple(tuple(str(c) for c in ch) for ch in self.channels)
        if len(channels) != J:
            raise ParameterError(f"channels has {len(channels)} entries for {J} joints")
        for name, ch in zip(names, channels):
            bad = [c for c in ch if c not in POSITION_CHANNELS + ROTATION_CHANNELS]
            if bad or len(set(ch)) != len(ch):
                raise ParameterError(f"joint {name!r} has invalid channels {ch}")
            nrot = sum(c in ROTATION_CHANNELS for c in ch)
            if nrot not in (0, 3):
                raise ParameterError(
                    f"joint {name!r} has {nrot} rotation channels; hhtsim needs 0 or 3"
                )
        esp = readonly(self.end_site_parents, np.int64)
        eso = readonly(self.end_site_offsets).reshape(-1, 3)
        if esp.shape != (eso.shape[0],) or np.any((esp < 0) | (esp >= J)):
            raise ParameterError("end_site_parents must index joints, one per end_site_offsets row")
        pro = self.position_replaces_offset
        pro = np.zeros(J, dtype=bool) if pro is None else np.array(pro, dtype=bool)
        if pro.shape != (J,):
            raise ParameterError(f"position_replaces_offset must have shape ({J},)")
        pro.setflags(write=False)
        if not (np.isfinite(self.length_unit_m) and self.length_unit_m > 0):
            raise ParameterError(f"length_unit_m={self.length_unit_m} must be a positive number")
        if self.up_axis not in ("Y", "Z"):
            raise ParameterError(f"up_axis={self.up_axis!r} must be 'Y' or 'Z'")
        for k, v in dict(
            joint_names=names, parents=parents, offsets=offsets, channels=channels,
            end_site_parents=esp, end_site_offsets=eso, position_replaces_offset=pro,
            length_unit_m=float(self.length_unit_m),
        ).items():
            object.__setattr__(self, k, v)

    # --- derived layout -------------------------------------------------------------------
    @property
    def n_joints(self) -> int:
        return len(self.joint_names)

    @cached_property
    def n_channels(self) -> int:
        return sum(len(c) for c in self.channels)

    @cached_property
    def channel_offsets(self) -> np.ndarray:
        """(J + 1,) start column of each joint's channels in ``Motion.values``."""
        return np.concatenate([[0], np.cumsum([len(c) for c in self.channels])]).astype(np.int64)

    @cached_property
    def channel_names(self) -> tuple[str, ...]:
        """``"Joint/Channel"`` for every column of ``Motion.values``."""
        return tuple(f"{j}/{c}" for j, chs in zip(self.joint_names, self.channels) for c in chs)

    def rotation_order(self, joint: int | str) -> str | None:
        """The joint's rotation order as written ("ZXY"), or None without rotation channels."""
        ch = self.channels[self.index(joint)]
        order = "".join(c[0] for c in ch if c in ROTATION_CHANNELS)
        return order or None

    @cached_property
    def rotation_orders(self) -> tuple[str | None, ...]:
        return tuple(self.rotation_order(j) for j in range(self.n_joints))

    @cached_property
    def rotation_columns(self) -> np.ndarray:
        """(J, 3) column of each rotation channel in channel order; -1 rows for no rotation."""
        out = -np.ones((self.n_joints, 3), dtype=np.int64)
        for j, ch in enumerate(self.channels):
            cols = [self.channel_offsets[j] + k for k, c in enumerate(ch) if c in ROTATION_CHANNELS]
            if cols:
                out[j] = cols
        return out

    @cached_property
    def position_columns(self) -> np.ndarray:
        """(J, 3) columns of X/Y/Z position channels (axis order, not file order); -1 if absent."""
        out = -np.ones((self.n_joints, 3), dtype=np.int64)
        for j, ch in enumerate(self.channels):
            for k, c in enumerate(ch):
                if c in POSITION_CHANNELS:
                    out[j, POSITION_CHANNELS.index(c)] = self.channel_offsets[j] + k
        return out

    @cached_property
    def has_position(self) -> np.ndarray:
        return np.all(self.position_columns >= 0, axis=1)

    @cached_property
    def has_rotation(self) -> np.ndarray:
        return np.all(self.rotation_columns >= 0, axis=1)

    @cached_property
    def children(self) -> tuple[tuple[int, ...], ...]:
        kids: list[list[int]] = [[] for _ in range(self.n_joints)]
        for j, p in enumerate(self.parents):
            if p >= 0:
                kids[p].append(j)
        return tuple(tuple(k) for k in kids)

    @cached_property
    def roots(self) -> tuple[int, ...]:
        return tuple(int(j) for j in np.flatnonzero(self.parents < 0))

    @cached_property
    def placeholder_roots(self) -> tuple[int, ...]:
        """Roots that are placeholders: a child carries its own position channels, so the
        root stays at the origin or on the floor (Bandai's ``joint_Root``, iClone's
        ``RL_BoneRoot``) while that child is the body's real root."""
        return tuple(r for r in self.roots if any(self.has_position[c] for c in self.children[r]))

    @cached_property
    def moving_roots(self) -> tuple[int, ...]:
        """Joints that move the whole body: the roots, and each child of a placeholder root
        that carries position channels."""
        out = set(self.roots)
        for r in self.placeholder_roots:
            out.update(c for c in self.children[r] if self.has_position[c])
        return tuple(sorted(out))

    @cached_property
    def end_site_names(self) -> tuple[str, ...]:
        """A name per End Site: ``"<parent>_End"`` (numbered when a joint has several)."""
        names = []
        for e, p in enumerate(self.end_site_parents):
            base = f"{self.joint_names[p]}_End"
            same = [k for k, q in enumerate(self.end_site_parents) if q == p]
            names.append(base if len(same) == 1 else f"{base}{same.index(e) + 1}")
        return tuple(names)

    def index(self, joint: int | str) -> int:
        """Index of a joint given by name or index; error lists close names."""
        if isinstance(joint, (int, np.integer)):
            if not 0 <= joint < self.n_joints:
                raise ParameterError(f"joint index {joint} out of range 0..{self.n_joints - 1}")
            return int(joint)
        try:
            return self.joint_names.index(joint)
        except ValueError:
            import difflib

            close = difflib.get_close_matches(str(joint), self.joint_names, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise ParameterError(f"no joint named {joint!r} in this skeleton{hint}") from None

    def descendants(self, joint: int | str) -> tuple[int, ...]:
        """The joint and every joint below it, in file order."""
        root = self.index(joint)
        inside = np.zeros(self.n_joints, dtype=bool)
        inside[root] = True
        for j in range(root + 1, self.n_joints):
            if self.parents[j] >= 0 and inside[self.parents[j]]:
                inside[j] = True
        return tuple(int(j) for j in np.flatnonzero(inside))

    def bone_lengths(self) -> np.ndarray:
        """(J,) length of each joint's OFFSET in file units."""
        return np.linalg.norm(self.offsets, axis=1)

    def with_units(self, length_unit_m: float) -> "Skeleton":
        """A copy with another metres-per-unit factor (values are not rescaled)."""
        return replace(self, length_unit_m=length_unit_m)

    def same_layout(self, other: "Skeleton") -> bool:
        """True when ``other`` has the same joints, parents and channels (offsets may differ)."""
        return (
            self.joint_names == other.joint_names
            and self.channels == other.channels
            and np.array_equal(self.parents, other.parents)
        )

    def __eq__(self, other) -> bool:
        if not isinstance(other, Skeleton):
            return NotImplemented
        return (
            self.same_layout(other)
            and np.array_equal(self.offsets, other.offsets)
            and np.array_equal(self.end_site_parents, other.end_site_parents)
            and np.array_equal(self.end_site_offsets, other.end_site_offsets)
            and np.array_equal(self.position_replaces_offset, other.position_replaces_offset)
            and self.length_unit_m == other.length_unit_m
            and self.up_axis == other.up_axis
        )

    __hash__ = object.__hash__
