"""Rendering: matplotlib figures now; offscreen previews of motions in later releases."""

from .plots import plot_hht_vs_stft, plot_hilbert_spectrum, plot_imf_stack, plot_marginal_spectra

__all__ = ["plot_hht_vs_stft", "plot_hilbert_spectrum", "plot_imf_stack", "plot_marginal_spectra"]
