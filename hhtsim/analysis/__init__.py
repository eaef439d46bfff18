"""The paper's analysis of one or several dances (``hhtsim analyze``).

A layer above ``render`` (its figures) and below ``batch``: :func:`analyze_motions` decomposes
dances (jointly: IMF k is the same band in every dancer) and summarises each one
(:mod:`.analyze`), :mod:`.rhythm` picks the channel that carries the rhythm, :mod:`.report`
holds what was found and the comparison table, and :func:`write_analysis` writes the figures
and ``analysis.json`` (:mod:`.figures`).
"""

from .analyze import analyze_motions, n_decomposed_channels
from .figures import write_analysis
from .report import METHODS, AnalysisReport, DanceAnalysis, comparison_table, format_comparison
from .rhythm import rhythm_channel, rhythm_scores

__all__ = ["METHODS", "AnalysisReport", "DanceAnalysis", "analyze_motions", "comparison_table",
           "format_comparison", "n_decomposed_channels", "rhythm_channel", "rhythm_scores",
           "write_analysis"]
