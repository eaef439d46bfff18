"""Parameter validators shared by every layer (imports only hhtsim.errors)."""

from __future__ import annotations

import math

from .errors import ParameterError

__all__ = ["check_positive"]


def check_positive(name: str, value, *, optional: bool = False, unit: str = "") -> float | None:
    """``value`` as a finite float > 0 (None passes when ``optional``), else a ParameterError
    naming the parameter, e.g. ``fps=0 must be a finite number > 0 (Hz)``."""
    if value is None and optional:
        return None
    suffix = f" ({unit})" if unit else ""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}={value!r} must be a number > 0{suffix}") from None
    if not (math.isfinite(v) and v > 0):
        raise ParameterError(f"{name}={value} must be a finite number > 0{suffix}")
    return v
