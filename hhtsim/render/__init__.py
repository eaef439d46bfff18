"""Rendering: offscreen previews of replayed motions (MP4, contact sheets) and matplotlib figures.

Names load on first use (PEP 562), so importing this package pulls in neither OpenGL nor
matplotlib. The OpenGL platform (EGL or OSMesa) is fixed when :mod:`.offscreen` is first
imported; see that module for the environment variables.
"""

from __future__ import annotations

from .._lazy import lazy_exports

_EXPORTS = {
    "plot_hht_vs_stft": "plots",
    "plot_hilbert_spectrum": "plots",
    "plot_imf_stack": "plots",
    "plot_marginal_spectra": "plots",
    "plot_quality": "quality_plot",
    "render_video": "video",
    "render_contact_sheet": "video",
    "render_comparison": "video",
    "render_stacked_sheet": "video",
    "render_thumbnail": "video",
    "prepare_clip": "video",
    "VIEWS": "camera",
    "BACKENDS": "offscreen",
}

__all__ = [  # the names of _EXPORTS
    "BACKENDS", "VIEWS", "plot_hht_vs_stft", "plot_hilbert_spectrum", "plot_imf_stack",
    "plot_marginal_spectra", "plot_quality", "prepare_clip", "render_comparison", "render_contact_sheet",
    "render_stacked_sheet", "render_thumbnail", "render_video",
]


__getattr__, __dir__ = lazy_exports(__name__, {k: f".{m}" for k, m in _EXPORTS.items()}, globals())
