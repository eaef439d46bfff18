"""Array helpers shared by every layer (imports nothing from hhtsim)."""

from __future__ import annotations

import numpy as np

__all__ = ["readonly"]


def readonly(a, dtype=np.float64) -> np.ndarray:
    """A read-only copy of ``a`` (so frozen objects really are immutable)."""
    out = np.array(a, dtype=dtype, copy=True)
    out.setflags(write=False)
    return out
