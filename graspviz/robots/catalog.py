"""What models exist and where they come from: the one model catalogue (:data:`MODELS`:
every hand and robot, its menu label and the controller inputs that choose it), the
per-hand tables of ``graspviz/data/hands.json``, the arms' flanges and home poses, and
example-robot-data's loader (imported lazily, cached).

Every other list of models is derived from :data:`MODELS`: the names :func:`load`
accepts (:data:`MODEL_NAMES`), the hands (:data:`HAND_NAMES`), the controller's ``robot``
choices (:data:`ROBOT_NAMES`, ``graspviz.controller.ROBOT_CHOICES``) and the panel's model
menu (``graspviz.viz.sections.MODELS`` and ``MORE_MODELS``). A new model is one line here
(and its loader).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from .._files import read_json
from ..errors import DataFileError, InputError


@dataclass(frozen=True)
class Model:
    """One entry of the model catalogue.

    Attributes
    ----------
    name : str
        The model name (:func:`graspviz.robots.load`, ``graspviz.scene.RobotItem.model``).
    label : str
        What the panel's model menu shows.
    hand : str
        The controller's ``hand`` input that selects it (a robot's hand, for a robot).
    robot : str or None
        The controller's ``robot`` input (``None``: the hand on its own).
    in_menu : bool
        Whether the panel's model menu lists it (the others are shown only when a cell
        selects them).
    """

    name: str
    label: str
    hand: str
    robot: str | None
    in_menu: bool = True


#: The model catalogue, in the order menus and error messages list them.
MODELS: tuple[Model, ...] = (
    Model("humanlike", "human-like hand", "humanlike", None),
    Model("allegro", "Allegro hand", "allegro", None),
    Model("panda+allegro", "Panda + Allegro", "allegro", "panda+allegro"),
    Model("ur5+allegro", "UR5 + Allegro", "allegro", "ur5+allegro"),
    Model("panda+humanlike", "Panda + human-like hand", "humanlike", "panda+humanlike",
          in_menu=False),
    Model("ur5+humanlike", "UR5 + human-like hand", "humanlike", "ur5+humanlike",
          in_menu=False),
    Model("alex_psyonic", "Alex (Psyonic hands)", "humanlike", "alex_psyonic"),
)

#: Hands on their own (``load_hand``), robots (an arm with a hand, or a humanoid).
HAND_NAMES: tuple[str, ...] = tuple(m.name for m in MODELS if m.robot is None)
ROBOT_NAMES: tuple[str, ...] = tuple(m.robot for m in MODELS if m.robot is not None)
ARM_NAMES: tuple[str, ...] = ("panda", "ur5", "alex_psyonic")
#: Model names accepted by :func:`load`.
MODEL_NAMES: tuple[str, ...] = tuple(m.name for m in MODELS)


def menu(in_menu: bool = True) -> dict[str, tuple[str, str | None]]:
    """The model menu: ``{label: (hand, robot)}`` of the models listed (``in_menu=True``)
    or of the others (``False``), in catalogue order."""
    return {m.label: (m.hand, m.robot) for m in MODELS if m.in_menu == in_menu}

DATA_DIR = Path(__file__).resolve().parent.parent / "data"

# Where each arm's flange is and how a hand's palm frame sits on it: the hand's distal
# axis along the flange's +z, its palm normal along the flange's +x.
# ``home``: arm joint angles (rad) of ``Robot.q_home``, the hand pointing down in front of
# the base (Franka's "ready" pose; UR5's usual home).
ARMS = {
    "panda": {"loader": "panda", "flange": "panda_link8",
              "remove_joints": ["panda_finger_joint1", "panda_finger_joint2"],
              "remove_geometry": ["panda_hand", "panda_leftfinger", "panda_rightfinger"],
              "home": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]},
    "ur5": {"loader": "ur5", "flange": "tool0", "remove_joints": [], "remove_geometry": [],
            "home": [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]},
}


@functools.cache
def hand_tables() -> dict:
    return read_json(DATA_DIR / "hands.json", DataFileError)


def check_name(kind: str, name: str, valid: tuple[str, ...]) -> str:
    if not isinstance(name, str) or name not in valid:
        raise InputError(f"unknown {kind} {name!r}; valid names are {', '.join(valid)}",
                         kind, name)
    return name


@functools.cache
def erd_robot(loader: str):
    import example_robot_data  # imported lazily: it is slow to import

    return example_robot_data.load(loader)
