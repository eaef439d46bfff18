"""Hilbert-Huang transform on arrays: (NA-)MEMD, per-channel EMD, spectra, WAFA, mode checks.

This layer works on (T, C) arrays (time first) and knows nothing of skeletons.
"""

from .decomposition import Decomposition

__all__ = ["Decomposition"]
