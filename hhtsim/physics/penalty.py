"""The penalty: one number for how far a motion is from physically plausible.

``penalty = sum_k w_k * m_k / L_k`` over the gated summary metrics k (skating per contact
frame, skate ratio, ground penetration max and mean, floating, self-penetration depth and
frame ratio, PFC, the 95th percentile of the residual root force, the support-violation
ratio), where ``m_k`` is the metric, ``L_k`` its limit for the figure's height (and, for skating per
frame, the frame rate) and ``w_k`` its
weight (:data:`hhtsim.physics.thresholds.DEFAULT_WEIGHTS`, summing to 1). A motion with every
metric at its limit scores 1, a perfect one 0; each term is linear, so the penalty says which
metric costs what. A metric that could not be computed (NaN) adds nothing and is named in
``missing``.
"""

from __future__ import annotations

import math

from .thresholds import LIMIT_KEYS, Thresholds

__all__ = ["judge", "penalty"]


def penalty(summary: dict, thresholds: Thresholds, height_m: float,
            fps: float | None = None) -> tuple[float, dict]:
    """The weighted sum and its terms (summary key -> w_k * m_k / L_k); limits for a figure
    of ``height_m`` at ``fps``."""
    terms = {}
    for key in LIMIT_KEYS:
        value = summary.get(key, float("nan"))
        w = thresholds.weights.get(key, 0.0)
        limit = thresholds.limit(key, height_m, fps)
        if value is None or not math.isfinite(value) or w == 0:
            continue
        terms[key] = w * value / limit if limit > 0 else (0.0 if value <= 0 else math.inf)
    return float(sum(terms.values())), terms


def judge(summary: dict, thresholds: Thresholds, height_m: float,
          fps: float | None = None) -> tuple[str, list[dict], list[str]]:
    """Verdict ("pass"/"fail"), the exceeded gate limits (``max(limit, allow)``, see
    :meth:`Thresholds.gate_limit`), and metrics that could not be computed."""
    failures, missing = [], []
    for key in LIMIT_KEYS:
        value = summary.get(key)
        if value is None or not math.isfinite(value):
            missing.append(key)
            continue
        limit = thresholds.gate_limit(key, height_m, fps)
        if value > limit:
            failures.append({"metric": key, "value": value, "limit": limit})
    return ("fail" if failures else "pass"), failures, missing
