"""The physics-projected motion as a repair: the clip as the simulated humanoid performs it.

An alternative to the kinematic repair (:func:`hhtsim.physics.repair.repair`): instead of
locking plants and moving limbs by inverse kinematics, the clip is performed on its
simulation-ready humanoid (:func:`hhtsim.physics.simulate.simulate`, residual on), and the
simulated motion, on the same skeleton and channels, is the repaired one. What the simulation
cannot do (feet through the floor, a body that floats, slides or drifts without a push) it
does not do, at the price of moving the whole body: how far the result is from the input is
reported beside the before and after checks (per-joint maximum displacement and smoothness,
:func:`hhtsim.physics.change.motion_change`; the tracking error, MPJPE, over the simulated
joints).
"""

from __future__ import annotations

from ..errors import ParameterError
from ..motion.motion import Motion

__all__ = ["simulate_repair"]


def simulate_repair(motion: Motion, humanoid=None, thresholds=None, *, mass_kg: float | None = None,
                    dynamics: bool = True, progress: bool = True) -> tuple[Motion, dict]:
    """Repair ``motion`` by performing it on the simulated humanoid.

    Parameters
    ----------
    motion : Motion
        Any clip the physics check can judge (>= 3 frames).
    humanoid : Humanoid, optional
        The replay body to judge and simulate on (default :func:`hhtsim.physics.check.humanoid_for`).
    thresholds : Thresholds, optional
        The gate's, for the before and after checks.
    mass_kg : float, optional
        Body mass of the simulation (default BMI 22 x height^2).
    dynamics : bool
        Run the inverse-dynamics metrics in the checks.
    progress : bool

    Returns
    -------
    fixed : Motion
        The simulated motion: same skeleton, channel layout and fps (``meta["simulated"]``).
    info : dict
        ``method`` ("simulate"), ``before`` and ``after`` summaries, ``report`` (the
        QualityReport of the result) and ``before_report``, ``displacement`` and ``smoothness``
        (:func:`hhtsim.physics.change.motion_change`: per-joint maximum displacement in mm and
        more), ``deviation`` (``mpjpe_global_mm`` and ``mpjpe_local_mm``: median, p95 and max
        over frames of the mean per-joint position error against the input, mm, over the
        simulation's kept joints) and ``simulation`` (the simulation's figures,
        :func:`hhtsim.physics.simreport.simulation_summary`).
    """
    from .change import motion_change
    from .check import check_motion, humanoid_for
    from .simmodel import build_sim_model
    from .simreport import simulation_report, simulation_summary
    from .simulate import simulate
    from .thresholds import Thresholds

    if not isinstance(motion, Motion):
        raise ParameterError(f"simulate_repair needs a Motion, got {type(motion).__name__}")
    th = thresholds if thresholds is not None else Thresholds()
    body = humanoid_for(motion, humanoid)
    motion = motion.replace(skeleton=body.skeleton)
    before = check_motion(motion, body, th, progress=progress, dynamics=dynamics)
    sim = build_sim_model(motion, mass_kg=mass_kg, humanoid=body)
    result = simulate(motion, sim, progress=progress)
    fixed = result.motion.with_values(result.motion.values, repaired=True)
    after = check_motion(fixed, body, th, progress=progress, dynamics=dynamics)
    rep = simulation_report(motion, result, source="input")
    track = rep["tracking_mm"]
    info = {
        "method": "simulate",
        "before": dict(before.summary), "after": dict(after.summary),
        "report": after, "before_report": before,
        "deviation": {"mpjpe_global_mm": {k: track["global"][k] for k in ("median", "p95", "max")},
                      "mpjpe_local_mm": {k: track["local"][k] for k in ("median", "p95", "max")}},
        "simulation": simulation_summary(rep),
    }
    info.update(motion_change(motion, fixed))  # displacement, smoothness
    return fixed, info
