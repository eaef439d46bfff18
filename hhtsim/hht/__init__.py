"""Hilbert-Huang transform on arrays: (NA-)MEMD, per-channel EMD, spectra, WAFA, mode checks.

This layer works on (T, C) arrays (time first) and knows nothing of skeletons.
"""

from .decomposition import Decomposition, as_signal_array
from .directions import hammersley_directions
from .emd import EMDConfig, emd
from .memd import ConvergenceWarning, MEMDConfig, NAMEMDConfig, mean_envelope, memd, na_memd

__all__ = [
    "ConvergenceWarning",
    "Decomposition",
    "EMDConfig",
    "MEMDConfig",
    "NAMEMDConfig",
    "as_signal_array",
    "emd",
    "hammersley_directions",
    "mean_envelope",
    "memd",
    "na_memd",
]
