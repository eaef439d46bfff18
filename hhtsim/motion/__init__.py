"""Motion model: skeletons, motions, rotations, kinematics and signal representations."""

from .kinematics import forward_kinematics
from .motion import Motion
from .skeleton import Skeleton

__all__ = ["Motion", "Skeleton", "forward_kinematics"]
