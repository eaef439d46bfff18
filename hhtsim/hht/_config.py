"""Config objects for the decompositions: frozen, validated, JSON round trip, strict keys."""

from __future__ import annotations

import dataclasses
from typing import Any, Mapping

from ..errors import ParameterError

__all__ = ["ConfigMixin"]


class ConfigMixin:
    """Shared behaviour of the frozen config dataclasses.

    ``from_dict`` rejects unknown keys and names the valid ones (PyEMD silently accepts any
    keyword; a typo there changes nothing and says nothing). ``to_dict`` gives plain JSON types
    so a config written into a ``Decomposition`` file reads back equal.
    """

    _tuple_fields: tuple[str, ...] = ()

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in dataclasses.fields(cls))

    @classmethod
    def check_keys(cls, keys) -> None:
        valid = cls.field_names()
        unknown = sorted(set(keys) - set(valid))
        if unknown:
            raise ParameterError(
                f"unknown {cls.__name__} key(s) {unknown}; valid keys are {list(valid)}"
            )

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]):
        """Build from a mapping (e.g. ``Decomposition.config``); unknown keys are an error."""
        if type(d) is cls:
            return d
        if isinstance(d, ConfigMixin):
            d = d.to_dict()
        if not isinstance(d, Mapping):
            raise ParameterError(f"config must be a {cls.__name__} or a mapping; got {type(d)}")
        cls.check_keys(d.keys())
        kw = dict(d)
        for name in cls._tuple_fields:
            if name in kw and kw[name] is not None:
                kw[name] = tuple(kw[name])
        return cls(**kw)

    def to_dict(self) -> dict:
        """Plain-JSON dict of every field (tuples as lists)."""
        out = {}
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            out[f.name] = list(v) if isinstance(v, tuple) else v
        return out

    def replace(self, **changes):
        """A copy with some fields changed (unknown names are an error)."""
        self.check_keys(changes.keys())
        return dataclasses.replace(self, **changes)


def check_int(name: str, value, lo: int, allow_none: bool = False, hi: int | None = None):
    """Validate an integer parameter; returns it as int (or None)."""
    if value is None and allow_none:
        return None
    ok = isinstance(value, (int,)) and not isinstance(value, bool)
    if not ok:
        try:
            import numpy as np

            ok = isinstance(value, np.integer)
        except ImportError:  # pragma: no cover
            ok = False
    rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
    if not ok or value < lo or (hi is not None and value > hi):
        none = " or None" if allow_none else ""
        raise ParameterError(f"{name}={value!r} must be an integer {rng}{none}")
    return int(value)


def check_float(name: str, value, lo: float | None = None, hi: float | None = None,
                lo_open: bool = True) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}={value!r} must be a number") from None
    import math

    bad = not math.isfinite(v)
    if lo is not None:
        bad |= (v <= lo) if lo_open else (v < lo)
    if hi is not None:
        bad |= v > hi
    if bad:
        lo_s = "" if lo is None else (f"> {lo}" if lo_open else f">= {lo}")
        hi_s = "" if hi is None else f"<= {hi}"
        rng = " and ".join(s for s in (lo_s, hi_s) if s) or "finite"
        raise ParameterError(f"{name}={value!r} must be {rng}")
    return v
