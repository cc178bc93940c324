"""Fingers on surfaces, from graspviz's own kinematics and any object's signed distance.

* :mod:`.closing`: :func:`close_hand` closes a hand's fingers joint by joint until they
  touch an object (used for synthetic power grasps, reference contacts and hypotheses).
* :mod:`.surface`: outward normals from the distance field and projection onto it.
"""

from .closing import ClosedHand, close_hand, rodrigues
from .surface import project_to_surface, surface_normals

__all__ = ["ClosedHand", "close_hand", "project_to_surface", "rodrigues", "surface_normals"]
