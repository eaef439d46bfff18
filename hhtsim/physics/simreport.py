"""Figures of a simulated performance, measured on the output motion (strict-JSON ready).

Tracking error is MPJPE over the simulation's kept joints (forward kinematics of the simulated
BVH against the clip's): global (world positions) and local (root-relative). The residual is
reported in newtons and in % of body weight. Joint torques are compared with rough upper
bounds of adult joint strength (:data:`TORQUE_LIMITS_NM`).
"""

from __future__ import annotations

import numpy as np

from ..motion.kinematics import forward_kinematics
from ..motion.motion import Motion
from .simulate import Simulation

__all__ = ["PERFORMED_MM", "TORQUE_LIMITS_NM", "mpjpe_mm", "simulation_report", "simulation_summary"]

#: A clip counts as performed when its global MPJPE median stays under this (mm) and, without
#: the residual, the character never fell.
PERFORMED_MM = 100.0

#: Plausible peak joint torque (N m) for a 75 kg adult, by the segment the joint moves (scaled
#: by body mass): rounded-up peak isometric / dynamic strengths from the biomechanics
#: literature (e.g. Anderson, Madigan & Nussbaum 2007, J Biomech 40:3105, for hip, knee and
#: ankle; Winter 2009, "Biomechanics and Motor Control of Human Movement", for gait peaks).
#: Generous on purpose: a clip exceeding them asks for more than a strong human has.
TORQUE_LIMITS_NM = {
    "thigh": 300.0, "shank": 300.0, "foot": 250.0, "upper_arm": 150.0, "forearm": 100.0,
    "hand": 40.0, "head": 80.0, "trunk": 400.0,
}


def mpjpe_mm(reference: Motion, simulated: Motion, joints) -> tuple[np.ndarray, np.ndarray]:
    """(T,) global and (T,) root-relative mean per-joint position error (mm) over ``joints``."""
    joints = np.asarray(sorted(joints), dtype=int)
    a = forward_kinematics(reference)[:, joints]
    b = forward_kinematics(simulated)[:, joints]
    g = np.linalg.norm(a - b, axis=2).mean(axis=1) * 1000
    loc = np.linalg.norm((a - a[:, :1]) - (b - b[:, :1]), axis=2).mean(axis=1) * 1000
    return g, loc


def _stats(x: np.ndarray) -> dict:
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if not x.size:
        return {"rms": None, "mean": None, "median": None, "p95": None, "max": None}
    return {"rms": float(np.sqrt(np.mean(x * x))), "mean": float(x.mean()),
            "median": float(np.median(x)), "p95": float(np.percentile(x, 95)), "max": float(x.max())}


def _none_nan(x: np.ndarray) -> list:
    return [None if not np.isfinite(v) else round(float(v), 3) for v in x]


def simulation_report(reference: Motion, result: Simulation, *, source: str = "motion",
                      compute_s: float | None = None) -> dict:
    """The ``"hhtsim.simulation"`` report of a simulated clip (strict JSON: no NaN).

    Parameters
    ----------
    reference : Motion
        The clip that was performed.
    result : Simulation
    source : str
        Name of the clip for the report.
    compute_s : float, optional
        Seconds of compute the simulation took (reported per second of motion).
    """
    sim = result.sim
    # both on the clip's own skeleton (the simulated motion is written on it): a shipped model's
    # skeleton may place the hips elsewhere (Bandai's world-placement OFFSETs), which would
    # read as metres of tracking error
    g, loc = mpjpe_mm(reference, result.motion.replace(skeleton=reference.skeleton), sim.segments)
    bw = result.body_weight_n
    f = np.linalg.norm(result.residual_force_n, axis=1)
    tq = np.linalg.norm(result.residual_torque_nm, axis=1)
    names = sim.skeleton.joint_names
    scale = sim.mass_kg / 75.0
    peaks = {}
    for k, j in enumerate(sim.balls):
        seg = sim.segments[j].split("_", 1)[-1] if sim.segments[j] not in TORQUE_LIMITS_NM else sim.segments[j]
        peak = float(result.joint_torque_nm[:, k].max())
        limit = TORQUE_LIMITS_NM.get(seg, TORQUE_LIMITS_NM["trunk"]) * scale
        peaks[names[j]] = {"segment": sim.segments[j], "peak_nm": peak, "plausible_nm": limit,
                           "exceeds": bool(peak > limit)}
    grf = result.grf_n
    zmp_mm = result.zmp_outside_m * 1000
    stance = np.isfinite(zmp_mm)
    times = reference.times_s
    report = {
        "format": "hhtsim.simulation", "version": 1, "source": source,
        "frames": int(reference.n_frames), "fps": float(reference.fps),
        "duration_s": float(reference.duration_s), "residual": bool(result.residual),
        "model": {"bodies": int(sim.model().nbody - 1), "merged_joints": len(sim.merged),
                  "mass_kg": float(sim.mass_kg), "height_m": float(sim.height_m),
                  "timestep_s": float(sim.model().opt.timestep), "integrator": "implicitfast",
                  "floor_m": float(sim.floor_m), "floor": str(sim.build.get("floor", "model"))},
        "performed": bool(np.median(g) <= PERFORMED_MM and not result.falls),
        "falls": [{"time_s": t, "cause": c} for t, c in result.falls],
        "tracking_mm": {"global": _stats(g), "local": _stats(loc)},
        "residual_force": {"n": _stats(f), "pct_body_weight": _stats(f / bw * 100)},
        "residual_torque_nm": _stats(tq),
        "ground_reaction_n": {side: _stats(np.linalg.norm(grf[:, k], axis=1))
                              for k, side in enumerate(("left", "right"))},
        "zmp_outside_support_mm": {**_stats(zmp_mm),
                                   "share_outside": float((zmp_mm[stance] > 1.0).mean()) if stance.any() else None},
        "joint_torque_peaks": peaks,
        "joints_over_plausible": sorted(n for n, p in peaks.items() if p["exceeds"]),
        "compute_s_per_motion_s": None if compute_s is None else float(compute_s / reference.duration_s),
        "per_frame": {
            "time_s": [round(float(t), 4) for t in times],
            "mpjpe_global_mm": _none_nan(g), "mpjpe_local_mm": _none_nan(loc),
            "residual_force_pct_bw": _none_nan(f / bw * 100), "residual_torque_nm": _none_nan(tq),
            "grf_left_n": _none_nan(np.linalg.norm(grf[:, 0], axis=1)),
            "grf_right_n": _none_nan(np.linalg.norm(grf[:, 1], axis=1)),
            "zmp_outside_mm": _none_nan(zmp_mm),
        },
    }
    return report


def simulation_summary(report: dict) -> dict:
    """The figures of a simulation report without its per-frame series and torque table (the
    ``simulation`` group of a quality report)."""
    keep = ("residual", "performed", "falls", "tracking_mm", "residual_force", "residual_torque_nm",
            "ground_reaction_n", "zmp_outside_support_mm", "joints_over_plausible",
            "compute_s_per_motion_s", "model")
    return {k: report[k] for k in keep if k in report}
