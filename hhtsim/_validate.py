"""Parameter validators shared by every layer (imports only hhtsim.errors)."""

from __future__ import annotations

import math

from .errors import ParameterError

__all__ = ["FPS_RTOL", "check_positive", "same_rate"]

#: Frame rates that agree to this relative tolerance are one rate. BVH files write the frame
#: time with 6-7 digits, so two "30 fps" files read as 30.00003 (0.0333333 s) and 30.0003 fps
#: (0.033333 s); 1e-4 is 36 ms over an hour.
FPS_RTOL = 1e-4


def same_rate(*fps: float) -> bool:
    """True when all frame rates ``fps`` (Hz) are one rate within :data:`FPS_RTOL`."""
    ref = float(fps[0])
    return all(abs(float(f) - ref) <= FPS_RTOL * ref for f in fps[1:])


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
