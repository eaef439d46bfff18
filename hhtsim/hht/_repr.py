"""Short ``repr`` of result objects: a summary line, never pages of arrays."""

from __future__ import annotations

import numpy as np

__all__ = ["brief", "short_repr"]


def brief(values, unit: str = "", n: int = 4, digits: int = 3) -> str:
    """The first ``n`` numbers of a 1-D array and how many there are: ``[8.01, 3.97, ... 11] Hz``."""
    a = np.asarray(values, dtype=np.float64).ravel()
    head = ", ".join("nan" if not np.isfinite(v) else f"{v:.{digits}g}" for v in a[:n])
    more = f", ... ({a.size})" if a.size > n else ""
    return f"[{head}{more}]" + (f" {unit}" if unit else "")


def short_repr(obj, **parts) -> str:
    """``Name(key=value, ...)`` from already-formatted parts."""
    inner = ", ".join(f"{k}={v}" for k, v in parts.items())
    return f"{type(obj).__name__}({inner})"
