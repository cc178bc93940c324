"""The controller's own inputs: their names, defaults, ranges and units.

The stages add theirs (:attr:`graspviz.pipeline.Stage.input_specs`); the structured
inputs (``object_size``, ``q``, ``arm_q``, ``options``) are checked by the functions of
:mod:`graspviz.inputs`, the others by their :class:`~graspviz.inputs.InputSpec`.
"""

from __future__ import annotations

import math

from .. import objects, robots
from ..inputs import InputSpec

#: The ``robot`` input's choices: ``None`` (the hand alone) and the catalogue's robots
#: (:data:`graspviz.robots.catalog.MODELS`).
ROBOT_CHOICES = (None, *robots.ROBOT_NAMES)

#: The controller's own inputs by name: the models, the object and its pose (metres,
#: radians), the hand's ``q (nq,)`` and the arm's ``arm_q (n_arm,)`` (radians), and the
#: per-stage ``options``.
INPUTS: dict[str, InputSpec] = {
    spec.name: spec
    for spec in (
        InputSpec("hand", "humanlike", choices=robots.HAND_NAMES, doc="hand model"),
        InputSpec("robot", None, choices=ROBOT_CHOICES, doc="arm carrying the hand, or None"),
        InputSpec("object", "cylinder", choices=objects.OBJECT_TYPES, doc="object type"),
        InputSpec("object_size", {}, doc="object sizes in metres, e.g. {'radius': 0.03}"),
        InputSpec("object_x", 0.0, -0.6, 0.6, unit="m", doc="object centre of mass, world x"),
        InputSpec("object_y", 0.0, -0.6, 0.6, unit="m", doc="object centre of mass, world y"),
        InputSpec("object_z", 0.06, 0.0, 0.8, unit="m", doc="object centre of mass, world z"),
        InputSpec("object_yaw", 0.0, -math.pi, math.pi, unit="rad", doc="rotation about z"),
        InputSpec("q", None, unit="rad", doc="hand joint configuration (nq,)"),
        InputSpec("arm_q", None, unit="rad",
                  doc="arm joints (n_arm,) in robot.arm_joint_names order, or None: home"),
        InputSpec("options", {}, doc="per-stage options {stage: {option: value}}"),
    )
}

__all__ = ["INPUTS", "ROBOT_CHOICES"]
