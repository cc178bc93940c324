"""Fingers on surfaces, from graspviz's own kinematics and any object's signed distance.

* :mod:`.closing`: :func:`close_hand` closes a hand's fingers joint by joint until they
  touch an object (reference contacts, grasp hypotheses); :func:`close_hands` closes it at
  many poses in one batch.
* :mod:`.surface`: outward normals from the distance field and projection onto it.
* :mod:`.chains`: many configurations at once: finger chains by the product of
  exponentials (:func:`finger_chains`, :func:`chain_state`, :func:`chain_points`), links
  against objects (:func:`link_clearance`) and against each other (:func:`finger_overlap`).
* :mod:`.coupled`: :func:`close_coupled` closes many hands at once, each finger's joints
  together until its links touch the object (the synthetic power grasps).
* :mod:`.reach`: :func:`reach`, batched damped least-squares inverse kinematics of one
  fingertip onto target points (the synthetic precision grasps).
"""

from .chains import (
    FingerChains,
    chain_points,
    chain_state,
    finger_chains,
    finger_overlap,
    link_clearance,
)
from .closing import ClosedHand, close_hand, close_hands
from .coupled import BatchClosed, close_coupled
from .reach import Reached, reach
from .surface import project_to_surface, surface_normals

__all__ = ["BatchClosed", "ClosedHand", "FingerChains", "Reached", "chain_points",
           "chain_state", "close_coupled", "close_hand", "close_hands", "finger_chains",
           "finger_overlap", "link_clearance", "project_to_surface", "reach", "surface_normals"]
