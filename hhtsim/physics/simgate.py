"""The physics simulation's figures as a gated metric group of the quality report.

Off by default (a simulation costs seconds per second of motion); ``hhtsim check --simulate``
performs the clip on its simulation-ready humanoid (:func:`hhtsim.physics.simulate.simulate`,
residual on) and judges two of its figures against limits calibrated on clean capture
(``benchmarks/calibrate_simulation.py``: the 99th percentile of the calibration clips times
1.2, rounded up; its false alarms on held-out clean clips and its detection of injected
artefacts are printed there and in the physics guide):

* ``sim_residual_force_rms_pct_bw``: RMS of the root's residual force, % of body weight (the
  non-physical help the performance needs);
* ``sim_mpjpe_global_median_mm``: median global tracking error, mm, normalised to a 1.70 m
  figure (x 1.70 / height).

Rig families whose clean clips need other limits have their own
(:data:`SIMULATION_FAMILY_LIMITS`, by the kinematic gate's rule).

A figure over its limit adds a failure with ``"gate": "simulation"`` and fails the verdict;
the penalty (the kinematic gate's weighted score) is unchanged. With the clips the motion was
made from (``--source``), the limits are relative: twice the worst source's figure plus a small
allowance (:func:`relative_limits`), which is what detects an artefact an edit adds to a
dance whose own performance already needs help (absolute limits must let the hardest clean
clips pass: the salsa and modern-dance takes need 100-270 % of body weight).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from types import MappingProxyType

from ..errors import ParameterError

__all__ = ["GATE_FLOOR", "RELATIVE_ALLOW", "RELATIVE_FACTOR", "SIMULATION_FAMILY_LIMITS", "SIMULATION_LIMITS",
           "relative_limits", "simulation_failures", "simulation_limits", "simulation_metrics",
           "with_simulation"]

#: Limits of the simulation group (calibrated by ``benchmarks/calibrate_simulation.py`` on the
#: clean clips of ../shared/data and ../shared/corpus, 2026-12-21; lengths for a 1.70 m figure).
SIMULATION_LIMITS = MappingProxyType({
    "sim_residual_force_rms_pct_bw": 180.0,
    "sim_mpjpe_global_median_mm": 280.0,
})
#: Limits of rig families (:func:`hhtsim.motion.groups.detect_naming`) whose clean clips need a
#: looser limit than the pooled one (more than 2x, from at least 5 clips) or allow a tighter
#: one (1.5x or more, from at least 20 clips): the rule of the kinematic gate's calibration.
SIMULATION_FAMILY_LIMITS = MappingProxyType({
    "bandai": MappingProxyType({"sim_residual_force_rms_pct_bw": 64.0, "sim_mpjpe_global_median_mm": 160.0}),
})
REFERENCE_HEIGHT_M = 1.70
#: The floor of the gate's simulation model (``build_sim_model(floor=...)``): the body's own
#: (its rig's calibration), as the kinematic gate reads floor offsets, so that a clip lowered
#: into the floor needs the residual to stand in it.
GATE_FLOOR = "model"


#: The relative gate (``check --simulate --source ORIG.bvh``): a figure fails over
#: RELATIVE_FACTOR x its worst source's value plus RELATIVE_ALLOW (what an edit adds to the
#: help its dances needed; the acceptance's "twice the clean clip's").
RELATIVE_FACTOR = 2.0
RELATIVE_ALLOW = MappingProxyType({"sim_residual_force_rms_pct_bw": 2.0, "sim_mpjpe_global_median_mm": 10.0})


def relative_limits(source_metrics) -> dict:
    """The relative gate's limits from the gated figures of the sources (a list of
    :func:`simulation_metrics` dicts): ``RELATIVE_FACTOR`` x the worst source's value plus
    ``RELATIVE_ALLOW``, per figure every source has."""
    source_metrics = list(source_metrics)
    if not source_metrics:
        raise ParameterError("relative_limits needs the figures of at least one source")
    keys = [k for k in SIMULATION_LIMITS if all(k in m for m in source_metrics)]
    return {k: RELATIVE_FACTOR * max(float(m[k]) for m in source_metrics) + RELATIVE_ALLOW[k] for k in keys}


def simulation_limits(family: str | None = None) -> dict:
    """The simulation group's limits for rig ``family`` (the pooled ones where it has none)."""
    return {**SIMULATION_LIMITS, **SIMULATION_FAMILY_LIMITS.get(family or "", {})}


def simulation_metrics(summary: Mapping) -> dict:
    """The gated figures of a simulation summary (:func:`hhtsim.physics.simreport.simulation_summary`).

    Returns
    -------
    dict
        ``sim_residual_force_rms_pct_bw`` (% of body weight) and ``sim_mpjpe_global_median_mm``
        (mm for a 1.70 m figure); a figure the summary lacks is left out.
    """
    out = {}
    try:
        rms = summary["residual_force"]["pct_body_weight"]["rms"]
        if rms is not None:
            out["sim_residual_force_rms_pct_bw"] = float(rms)
        med = summary["tracking_mm"]["global"]["median"]
        height = float(summary["model"]["height_m"])
        if med is not None and height > 0:
            out["sim_mpjpe_global_median_mm"] = float(med) * REFERENCE_HEIGHT_M / height
    except (KeyError, TypeError, ValueError) as exc:
        raise ParameterError(f"not a simulation summary ({type(exc).__name__}: {exc})") from None
    return out


def simulation_failures(metrics: Mapping, limits: Mapping | None = None) -> list[dict]:
    """``{"metric", "value", "limit", "gate": "simulation"}`` for each figure over its limit
    (default: the pooled limits)."""
    limits = SIMULATION_LIMITS if limits is None else limits
    return [{"metric": k, "value": float(v), "limit": float(limits[k]), "gate": "simulation"}
            for k, v in metrics.items() if k in limits and v > limits[k]]


def with_simulation(report, summary: Mapping, limits: Mapping | None = None, *,
                    sources=None, family: str | None = None):
    """``report`` (a :class:`hhtsim.physics.report.QualityReport`) with its ``simulation`` group:
    the summary, the gated figures with their limits and the group's verdict; the figures over
    their limits added to the failures, the verdict failed by any of them (a new report: the
    input is not changed).

    Parameters
    ----------
    report : QualityReport
    summary : Mapping
        :func:`hhtsim.physics.simreport.simulation_summary` of the clip.
    limits : Mapping, optional
        Default: with ``sources`` the relative gate's (:func:`relative_limits`), else those of
        the rig ``family``, else the pooled ones.
    sources : list of Mapping, optional
        Simulation summaries of the clips the motion was made from (the relative gate); their
        gated figures are recorded as ``source_metrics``.
    family : str, optional
        The rig family (:func:`hhtsim.motion.groups.detect_naming` of the body's skeleton);
        default ``report.thresholds.family``.
    """
    metrics = simulation_metrics(summary)
    src = [simulation_metrics(s) for s in sources] if sources else []
    if limits is None:
        limits = relative_limits(src) if src else simulation_limits(family or report.thresholds.family)
    limits = dict(limits)
    failures = simulation_failures(metrics, limits)
    if src:
        for f in failures:
            f["gate"] = "simulation relative"
            f["source"] = max(float(m[f["metric"]]) for m in src)
    group = {**dict(summary), "metrics": metrics, "limits": limits,
             "verdict": "fail" if failures else "pass",
             **({"source_metrics": src} if src else {})}
    return dataclasses.replace(report, simulation=group, failures=tuple(report.failures) + tuple(failures),
                               verdict="fail" if failures or not report.passed else "pass")
