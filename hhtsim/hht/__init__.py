"""Hilbert-Huang transform on arrays: (NA-)MEMD, per-channel EMD, spectra, WAFA, mode checks.

This layer works on (T, C) arrays (time first) and knows nothing of skeletons.
"""

from .decomposition import Decomposition, as_signal_array
from .directions import hammersley_directions
from .emd import EMDConfig, emd
from .joint import decompose_together
from .memd import ConvergenceWarning, MEMDConfig, NAMEMDConfig, mean_envelope, memd, na_memd
from .modes import (
    FibonacciReport,
    OverDecompositionReport,
    SingularIMFReport,
    detect_over_decomposition,
    fibonacci_relation,
    merge_imfs,
    merge_over_decomposed,
    singular_imfs,
)
from .spectra import (
    HilbertSpectrum,
    Instantaneous,
    MarginalSpectrum,
    frequency_edges,
    hilbert_spectrum,
    instantaneous,
    marginal_spectrum,
)
from .stft import STFTSpectrogram, stft_spectrogram
from .summary import IMFSummary, imf_summary, zero_crossing_freq_hz
from .wafa import WAFA, segment_bounds, wafa

__all__ = [
    "FibonacciReport",
    "HilbertSpectrum",
    "IMFSummary",
    "Instantaneous",
    "MarginalSpectrum",
    "OverDecompositionReport",
    "STFTSpectrogram",
    "SingularIMFReport",
    "WAFA",
    "decompose_together",
    "detect_over_decomposition",
    "fibonacci_relation",
    "frequency_edges",
    "hilbert_spectrum",
    "imf_summary",
    "instantaneous",
    "marginal_spectrum",
    "merge_imfs",
    "merge_over_decomposed",
    "segment_bounds",
    "singular_imfs",
    "stft_spectrogram",
    "wafa",
    "zero_crossing_freq_hz",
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
