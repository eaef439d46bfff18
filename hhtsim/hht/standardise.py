"""Channel units and standardisation of the channels MEMD and NA-MEMD sift together.

The unit of a channel from its name's suffix (:data:`UNIT_SUFFIXES`, :func:`channel_units`),
whether to standardise (:func:`_resolve_standardize`: channels of different units), the scale
of every channel (:func:`channel_scale`) and the IMFs scaled back (:func:`_unstandardize`).
"""

from __future__ import annotations

import numpy as np


#: Unit suffixes of channel names (``"Hips/Xrotation_deg"``, ``"Hips/Xposition_m"``).
UNIT_SUFFIXES = ("deg", "rad", "m", "cm", "mm", "in", "ft", "mps", "radps", "degps")


def channel_units(channel_names) -> tuple[str | None, ...]:
    """The unit suffix of each channel name (after the last ``_``), None where there is none."""
    out = []
    for n in channel_names:
        tail = str(n).rsplit("_", 1)[-1] if "_" in str(n) else ""
        out.append(tail if tail in UNIT_SUFFIXES else None)
    return tuple(out)


def _resolve_standardize(cfg, names):
    """``standardize=None`` -> True when the channels carry more than one unit."""
    if cfg.standardize is not None:
        return cfg
    units = {u for u in channel_units(names) if u is not None}
    return cfg.replace(standardize=len(units) > 1)


def channel_scale(x: np.ndarray) -> np.ndarray:
    """Per-channel standard deviation [shape=(C,)], 1.0 for constant channels."""
    sd = np.std(np.asarray(x, dtype=np.float64), axis=0)
    return np.where(sd > 0, sd, 1.0)


def _unstandardize(imfs: np.ndarray, x: np.ndarray, scale: np.ndarray):
    """IMFs back in the channels' units; the trend is the rest, so the sum stays exact."""
    imfs = imfs * scale
    return imfs, x - imfs.sum(axis=0)
