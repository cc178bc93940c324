"""Joint sliders a student can read: named by finger and role, in anatomical order.

* :func:`hand_joint_order` puts a hand's joints thumb to little finger, proximal to distal
  (``Hand.finger_joints``), whatever their order in the model.
* :func:`joint_label` names a joint by finger and role: ``"index · MCP flexion"`` for the
  human-like hand's ``index_mcp`` or the Allegro hand's ``joint_1.0``; arm joints by
  their place in the arm (``"arm 2 · shoulder pitch"``). The model's own name stays in
  the slider's tooltip (it is what ``controller.set_joint`` takes).
* :class:`JointSlider` is one row: the slider in radians and, beside it, the angle in
  degrees.

Roles of the Allegro hand (right hand v4, example-robot-data): on each finger joint 0 turns
the finger about its own long axis (a sideways swing once it is bent, the hand's
abduction), joints 1-3 flex it at the base, middle and tip; on the thumb joint 12 turns it
towards the palm (opposition), joint 13 is its abduction and joints 14-15 flex it.
"""

from __future__ import annotations

import functools
import math
import re

import ipywidgets as W
import numpy as np

from .sections import RangeFirstSlider, Section, is_echo, show_value

#: Allegro: joint number -> (finger, role).
ALLEGRO_ROLES: dict[int, tuple[str, str]] = {
    **{base + k: (finger, role)
       for finger, base in (("index", 0), ("middle", 4), ("ring", 8))
       for k, role in enumerate(("abduction", "MCP flexion", "PIP flexion", "DIP flexion"))},
    12: ("thumb", "opposition"), 13: ("thumb", "abduction"), 14: ("thumb", "proximal flexion"),
    15: ("thumb", "distal flexion"),
}

#: Human-like hand: joint-name suffix -> role.
HUMAN_ROLES = {"mcp_abd": "MCP abduction", "mcp": "MCP flexion", "pip": "PIP flexion",
               "dip": "DIP flexion", "cmc_abd": "CMC abduction", "cmc_flex": "CMC flexion",
               "ip": "IP flexion"}

#: Psyonic Ability hand (Alex): joint-name suffix -> role, thumb apart.
PSYONIC_ROLES = {"q1": "MCP flexion", "q2": "PIP flexion"}
PSYONIC_THUMB_ROLES = {"q1": "rotation", "q2": "flexion"}

#: Franka Panda's seven joints, base to flange.
PANDA_ROLES = ("shoulder yaw", "shoulder pitch", "upper-arm roll", "elbow", "forearm roll",
               "wrist pitch", "flange roll")

_FINGERS = ("thumb", "index", "middle", "ring", "little", "pinky")


def hand_joint_order(hand) -> list[str]:
    """The hand's joint names thumb to little finger, proximal to distal (others last)."""
    order = [j for f in hand.finger_names for j in hand.finger_joints.get(f, [])]
    order = list(dict.fromkeys(j for j in order if j in hand.joint_names))
    return order + [j for j in hand.joint_names if j not in order]


def _words(name: str) -> str:
    """``"RightShoulderPitch"`` / ``"shoulder_pan_joint"`` -> ``"right shoulder pitch"``."""
    name = re.sub(r"_?joint$", "", name)
    name = re.sub(r"(?<=[a-z])(?=[A-Z])", " ", name).replace("_", " ")
    return " ".join(name.lower().split())


def joint_label(name: str, finger: str | None = None, arm_index: int | None = None) -> str:
    """A student-readable name for joint ``name``.

    ``finger`` is the finger the joint belongs to (``None`` if it is not a hand joint);
    ``arm_index`` its place in the arm (1 = nearest the base) for arm joints.
    """
    if arm_index is not None:
        m = re.fullmatch(r"panda_joint(\d)", name)
        if m and 1 <= int(m.group(1)) <= len(PANDA_ROLES):
            return f"arm {arm_index} · {PANDA_ROLES[int(m.group(1)) - 1]}"
        return f"arm {arm_index} · {_words(name)}"
    m = re.fullmatch(r"joint_(\d+)\.0", name)
    if m and int(m.group(1)) in ALLEGRO_ROLES:
        f, role = ALLEGRO_ROLES[int(m.group(1))]
        return f"{f} · {role}"
    m = re.fullmatch(r"Right_(\w+?)_(q\d)", name)
    if m:
        f = "little" if m.group(1) == "pinky" else m.group(1)
        roles = PSYONIC_THUMB_ROLES if f == "thumb" else PSYONIC_ROLES
        return f"{f} · {roles.get(m.group(2), m.group(2))}"
    for f in _FINGERS:
        if name.startswith(f + "_") and name[len(f) + 1:] in HUMAN_ROLES:
            shown = "little" if f == "pinky" else f
            return f"{shown} · {HUMAN_ROLES[name[len(f) + 1:]]}"
    return f"{finger} · {_words(name)}" if finger else _words(name)


#: Arm sliders stop here (rad) even if the joint turns further.
ARM_LIMIT = math.radians(175.0)
#: Slider step: half a degree, in radians (30° = 60 steps from a limit at 0).
STEP = math.radians(0.5)


def degrees_text(value: float) -> str:
    """``"28.6°"`` for ``0.5`` rad."""
    deg = round(math.degrees(float(value)), 1)
    return f"{deg + 0.0:.1f}°"  # + 0.0: no "-0.0°"


class JointSlider:
    """One joint: a slider in radians (``.slider``) and its angle in degrees beside it.

    ``.widget`` is the row; ``.name`` the model's joint name; ``.label`` the readable name.
    """

    def __init__(self, name: str, label: str, value: float, low: float, high: float,
                 description_width: str = "170px") -> None:
        self.name, self.label = name, label
        low, high = float(low), float(high)
        self.slider = RangeFirstSlider(
            value=float(np.clip(value, low, high)), min=low, max=high,
            step=STEP, description=label, readout_format=".3f",
            continuous_update=True, tooltip=f"{name} (radians)",
            style={"description_width": description_width},
            layout=W.Layout(width="100%", flex="1 1 auto"))
        self.degrees = W.HTML(degrees_text(value),
                              layout=W.Layout(width="56px", min_width="56px"))
        self.widget = W.HBox([self.slider, self.degrees],
                             layout=W.Layout(width="100%", align_items="center"))

    def show(self, value: float) -> None:
        """Move the slider to ``value`` (rad, clipped to its range) and show it in degrees."""
        show_value(self.slider, value)
        self.update_degrees(value)

    def update_degrees(self, value: float) -> None:
        """Write ``value`` (rad: the joint's, not the slider's step-rounded one) in degrees."""
        text = degrees_text(value)
        if self.degrees.value != text:
            self.degrees.value = text


class JointsSection(Section):
    """Sliders for the arm's joints (if any) and the hand's, in anatomical order."""

    name = "joints"
    title = "Joints"

    def __init__(self, app) -> None:
        super().__init__(app)
        self.box_widget = W.VBox(layout=W.Layout(width="100%"))
        self.hand_rows: dict[str, JointSlider] = {}
        self.arm_rows: dict[str, JointSlider] = {}
        self._model_key: tuple | None = None
        self.build()
        self.widget = self.box(self.box_widget)

    def build(self) -> None:
        """Make the sliders for the current hand (and arm)."""
        c = self.c
        hand = c.hand
        self.hand_rows, self.arm_rows = {}, {}
        children: list[W.Widget] = []
        robot = c.robot_model
        if robot is not None:
            q = c.robot_q
            lo, hi = robot.model.lowerPositionLimit, robot.model.upperPositionLimit
            children.append(W.HTML("<i>arm: moves the palm and every finger</i>"))
            for k, (name, i) in enumerate(zip(robot.arm_joint_names, robot.arm_q_indices,
                                              strict=True)):
                # at most 175 degrees each way: a UR5 joint's +-360 degrees end where they
                # begin, and so would +-180
                low, high = max(lo[i], -ARM_LIMIT), min(hi[i], ARM_LIMIT)
                row = JointSlider(name, joint_label(name, arm_index=k + 1), q[i], low, high)
                self.bind(row.slider, functools.partial(self._on_arm, name))
                self.arm_rows[name] = row
                children.append(row.widget)
            children.append(W.HTML("<i>hand: thumb to little finger, base to tip</i>"))
        finger_of = {j: f for f, joints in hand.finger_joints.items() for j in joints}
        q = c.hand_q
        for name in hand_joint_order(hand):
            i = hand.q_index(name)
            row = JointSlider(name, joint_label(name, finger_of.get(name)), q[i],
                              hand.lower[i], hand.upper[i])
            self.bind(row.slider, functools.partial(self._on_hand, name))
            self.hand_rows[name] = row
            children.append(row.widget)
        self.box_widget.children = children
        self._model_key = (hand.name, c.inputs["robot"], id(hand))

    @property
    def sliders(self) -> dict[str, W.FloatSlider]:
        """The hand's joint sliders by the model's joint names."""
        return {n: r.slider for n, r in self.hand_rows.items()}

    def _on_hand(self, name: str, change: dict) -> None:
        row = self.hand_rows[name]
        if is_echo(row.slider, change["new"], self.c.hand_q[self.c.hand.q_index(name)]):
            return
        self.c.set_joint(name, change["new"])
        self.app.redraw()
        row.update_degrees(change["new"])
        self.app.refresh_later("grasp")  # the synergy sliders follow the hand

    def _on_arm(self, name: str, change: dict) -> None:
        row, robot = self.arm_rows[name], self.c.robot_model
        if is_echo(row.slider, change["new"],
                   self.c.arm_q[robot.arm_joint_names.index(name)]):
            return
        self.c.set_arm_joint(name, change["new"])
        self.app.redraw()
        row.update_degrees(change["new"])
        self.app.frame_if_needed()

    def sync(self) -> None:
        c = self.c
        if self._model_key != (c.hand.name, c.inputs["robot"], id(c.hand)):
            with self.app.quiet():
                self.build()
            return
        with self.app.quiet():
            q = c.hand_q
            for name, row in self.hand_rows.items():
                row.show(q[c.hand.q_index(name)])
            if self.arm_rows:
                robot, rq = c.robot_model, c.robot_q
                for name, i in zip(robot.arm_joint_names, robot.arm_q_indices, strict=True):
                    if name in self.arm_rows:
                        self.arm_rows[name].show(rq[i])
