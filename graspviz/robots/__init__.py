"""Hands and arms as Pinocchio models.

* :func:`load_hand` gives a :class:`Hand`: ``"humanlike"`` (graspviz's own five-finger
  hand, :mod:`graspviz.humanlike`) or ``"allegro"`` (the right Allegro hand of
  example-robot-data).
* :func:`load_robot` gives a :class:`Robot`: an arm with a hand mounted on its flange
  (``"panda"`` without its gripper, ``"ur5"``; the hand joined with
  ``pinocchio.appendModel``) or the ``"alex_psyonic"`` humanoid of example-robot-data
  (a stand-in for seed 002's ARMAR-III), used as it is.
* :func:`load` resolves the model names that :class:`graspviz.scene.RobotItem` carries
  (``"humanlike"``, ``"allegro"``, ``"panda+allegro"``, ``"ur5+allegro"``,
  ``"alex_psyonic"``).

Models are built once per process and shared (treat ``model`` and the geometry models
as read-only); every :class:`Hand` or :class:`Robot` gets its own ``data``. Nothing is
downloaded: the URDFs and meshes come with the installed packages.

Positions are in metres, angles in radians. Hand-level positions are expressed in the
hand's palm frame (``palm_frame``) and mapped to the world by ``T_hand_to_world``.

The package: :mod:`.hand` (:class:`Hand`), :mod:`.hands` (:func:`load_hand`),
:mod:`.robot` (:class:`Robot`), :mod:`.arms` (:func:`load_robot`), :mod:`.catalog`
(the one model catalogue, tables, example-robot-data).
"""

from __future__ import annotations

from .arms import load_robot
from .catalog import ARM_NAMES, HAND_NAMES, MODEL_NAMES, MODELS, ROBOT_NAMES, check_name
from .hand import Hand
from .hands import load_hand
from .robot import Robot

__all__ = ["ARM_NAMES", "HAND_NAMES", "MODELS", "MODEL_NAMES", "ROBOT_NAMES", "Hand", "Robot",
           "load", "load_hand", "load_robot"]


def load(name: str) -> Hand | Robot:
    """Resolve a model name (:data:`MODEL_NAMES`) to a :class:`Hand` or :class:`Robot`."""
    check_name("model", name, MODEL_NAMES)
    if name in HAND_NAMES:
        return load_hand(name)
    if name == "alex_psyonic":
        return load_robot("alex_psyonic")
    arm, hand = name.split("+")
    return load_robot(arm, hand)
