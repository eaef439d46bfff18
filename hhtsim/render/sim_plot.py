"""A simulation report as a figure: tracking error, residual, ground reaction, ZMP, per frame."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import ParameterError
from .plots import _check_png, _figure, _save

__all__ = ["plot_simulation"]


def _series(per_frame, key) -> np.ndarray:
    return np.array([np.nan if v is None else v for v in per_frame[key]], dtype=float)


def plot_simulation(report: dict, path: str | os.PathLike, *, figsize=(10.0, 8.0),
                    dpi: float = 100) -> Path:
    """Draw an ``"hhtsim.simulation"`` report (:func:`hhtsim.physics.simreport.simulation_report`)
    frame by frame: MPJPE (global, local), residual force (% body weight) and torque, ground
    reaction per foot, ZMP distance outside the support polygon; falls as red lines. Written
    atomically as PNG."""
    if not isinstance(report, dict) or report.get("format") != "hhtsim.simulation":
        raise ParameterError("plot_simulation needs an 'hhtsim.simulation' report")
    p = _check_png(path)
    pf = report["per_frame"]
    t = _series(pf, "time_s")
    fig = _figure(figsize, dpi)
    axes = fig.subplots(4, 1, sharex=True)
    axes[0].plot(t, _series(pf, "mpjpe_global_mm"), label="global")
    axes[0].plot(t, _series(pf, "mpjpe_local_mm"), label="local (root-relative)")
    axes[0].set_ylabel("MPJPE (mm)")
    axes[1].plot(t, _series(pf, "residual_force_pct_bw"), color="#d62728", label="force (% BW)")
    ax_t = axes[1].twinx()
    ax_t.plot(t, _series(pf, "residual_torque_nm"), color="#9467bd", linewidth=0.8, label="torque")
    ax_t.set_ylabel("N m")
    axes[1].set_ylabel("residual (% BW)")
    axes[2].plot(t, _series(pf, "grf_left_n"), color="#1f77b4", label="left foot")
    axes[2].plot(t, _series(pf, "grf_right_n"), color="#2ca02c", label="right foot")
    axes[2].set_ylabel("ground reaction (N)")
    axes[3].plot(t, _series(pf, "zmp_outside_mm"), color="#555555")
    axes[3].set_ylabel("ZMP outside (mm)")
    axes[3].set_xlabel("time (s)")
    for fall in report.get("falls", []):
        for ax in axes:
            ax.axvline(fall["time_s"], color="#d62728", linestyle="--", linewidth=1)
    for ax in axes[:3]:
        ax.legend(loc="upper right", fontsize=8)
    tr, rf = report["tracking_mm"]["global"], report["residual_force"]["pct_body_weight"]
    fmt = (lambda v: "n/a" if v is None else f"{v:.1f}")
    fig.suptitle(f"{report.get('source', '')}: MPJPE median {fmt(tr['median'])} mm, residual RMS "
                 f"{fmt(rf['rms'])} % BW, falls {len(report.get('falls', []))}", fontsize=10)
    fig.tight_layout()
    return _save(fig, p, dpi)
