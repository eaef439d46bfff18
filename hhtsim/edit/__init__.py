"""Motion editing and blending from IMFs: retargeting, alignment, decomposition algebra, scenarios.

* :mod:`hhtsim.edit.retarget` - rest-pose-corrected transfer of world rotations between rigs;
  with :mod:`~hhtsim.edit.roles`, :mod:`~hhtsim.edit.rest_poses`, :mod:`~hhtsim.edit.rig_geometry`,
  :mod:`~hhtsim.edit.twist` and :mod:`~hhtsim.edit.agreement`.
* :mod:`hhtsim.edit.align` - time maps (resample, stretch, beat warp), loops, root placement.
* :mod:`hhtsim.edit.ops` - gain, drop, add, subtract, replace, exchange, trend, paste, cut, merge.
* :mod:`hhtsim.edit.blend` - :func:`run_blend` of a scenario, :func:`write_blend`; its steps in
  :mod:`~hhtsim.edit.checks`, :mod:`~hhtsim.edit.clips`, :mod:`~hhtsim.edit.blend_beats`,
  :mod:`~hhtsim.edit.prepare`, :mod:`~hhtsim.edit.decompose`, :mod:`~hhtsim.edit.apply`,
  :mod:`~hhtsim.edit.floor` and :mod:`~hhtsim.edit.report`.
* :mod:`hhtsim.edit.fidelity` - what a blend holds of what its scenario asked for; with
  :mod:`~hhtsim.edit.measures` and :mod:`~hhtsim.edit.imf_fidelity`.
"""

from .blend import BlendResult, prepare_blend, run_blend, write_blend
from .retarget import (
    RestPose,
    bone_agreement,
    joint_map,
    rest_pose,
    retarget,
    skeleton_roles,
)

__all__ = [
    "BlendResult",
    "RestPose",
    "bone_agreement",
    "joint_map",
    "prepare_blend",
    "rest_pose",
    "retarget",
    "run_blend",
    "skeleton_roles",
    "write_blend",
]
