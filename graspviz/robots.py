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
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin

from . import humanlike

HAND_NAMES: tuple[str, ...] = ("humanlike", "allegro")
ARM_NAMES: tuple[str, ...] = ("panda", "ur5", "alex_psyonic")
#: Model names accepted by :func:`load`.
MODEL_NAMES: tuple[str, ...] = ("humanlike", "allegro", "panda+allegro", "ur5+allegro",
                                "panda+humanlike", "ur5+humanlike", "alex_psyonic")

_DATA_DIR = Path(__file__).resolve().parent / "data"

# Where each arm's flange is and how a hand's palm frame sits on it: the hand's distal
# axis along the flange's +z, its palm normal along the flange's +x.
# ``home``: arm joint angles (rad) of ``Robot.q_home``, the hand pointing down in front of
# the base (Franka's "ready" pose; UR5's usual home).
_ARMS = {
    "panda": {"loader": "panda", "flange": "panda_link8",
              "remove_joints": ["panda_finger_joint1", "panda_finger_joint2"],
              "remove_geometry": ["panda_hand", "panda_leftfinger", "panda_rightfinger"],
              "home": [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]},
    "ur5": {"loader": "ur5", "flange": "tool0", "remove_joints": [], "remove_geometry": [],
            "home": [0.0, -1.571, 1.571, -1.571, -1.571, 0.0]},
}


@functools.cache
def _hand_tables() -> dict:
    return json.loads((_DATA_DIR / "hands.json").read_text())


def _check_name(kind: str, name: str, valid: tuple[str, ...]) -> str:
    if not isinstance(name, str) or name not in valid:
        raise ValueError(f"unknown {kind} {name!r}; valid names are {', '.join(valid)}")
    return name


@functools.cache
def _erd(loader: str):
    import example_robot_data  # imported lazily: it is slow to import

    return example_robot_data.load(loader)


@dataclass
class Hand:
    """A multi-fingered hand as a Pinocchio model.

    Attributes
    ----------
    name : str
        ``"humanlike"``, ``"allegro"``, ...
    model, data : pinocchio.Model, pinocchio.Data
    visual_model, collision_model : pinocchio.GeometryModel
    finger_names : list of str
        Thumb first if the hand has one.
    fingertip_frames : list of str
        Pinocchio frame names, one per finger, in ``finger_names`` order.
    finger_joints : dict of str to list of str
        Joint names per finger, proximal to distal.
    link_thickness : dict of str to list of float
        Thickness in metres of the link each finger joint moves.
    palm_frame : str
        Frame of the palm; hand-level positions are expressed in it.
    palm_normal, distal : ndarray, shape (3,)
        Unit vectors in the palm frame: out of the palm (where fingers close), and
        from the wrist towards the fingertips.
    palm_thickness : float
        Metres.
    q_open : ndarray, shape (nq,)
        An open-hand preshape.
    lower, upper : ndarray, shape (nq,)
        Joint limits in radians.
    """

    name: str
    model: pin.Model
    visual_model: pin.GeometryModel
    collision_model: pin.GeometryModel
    finger_names: list[str]
    fingertip_frames: list[str]
    finger_joints: dict[str, list[str]]
    link_thickness: dict[str, list[float]]
    palm_frame: str
    palm_normal: np.ndarray
    distal: np.ndarray
    palm_thickness: float
    q_open: np.ndarray
    data: pin.Data = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self._tip_ids = [self.model.getFrameId(f) for f in self.fingertip_frames]
        self._palm_id = self.model.getFrameId(self.palm_frame)
        for frame, fid in zip(self.fingertip_frames, self._tip_ids, strict=True):
            if fid >= self.model.nframes:
                raise ValueError(f"hand {self.name!r}: no frame {frame!r} in its model")

    def __repr__(self) -> str:
        return f"Hand({self.name!r}, nq={self.nq}, fingers={self.finger_names})"

    # -- sizes and limits -------------------------------------------------------------
    @property
    def nq(self) -> int:
        """Number of configuration variables."""
        return self.model.nq

    @property
    def lower(self) -> np.ndarray:
        """Lower joint limits, radians, shape ``(nq,)``."""
        return self.model.lowerPositionLimit.copy()

    @property
    def upper(self) -> np.ndarray:
        """Upper joint limits, radians, shape ``(nq,)``."""
        return self.model.upperPositionLimit.copy()

    @property
    def joint_names(self) -> list[str]:
        """Names of the ``nq`` one-DoF joints in configuration order."""
        return [self.model.names[j] for j in range(1, self.model.njoints)]

    def q_index(self, joint_name: str) -> int:
        """Index in ``q`` of a one-DoF joint (``ValueError`` listing the names if unknown)."""
        if not self.model.existJointName(joint_name):
            raise ValueError(f"hand {self.name!r} has no joint {joint_name!r}; "
                             f"joints are {self.joint_names}")
        return int(self.model.idx_qs[self.model.getJointId(joint_name)])

    def check_q(self, q: np.ndarray) -> np.ndarray:
        """``q`` as a float array of shape ``(nq,)``, or ``ValueError`` saying what is wrong."""
        q = np.asarray(q, dtype=float)
        if q.shape != (self.nq,):
            raise ValueError(f"hand {self.name!r}: q must have shape ({self.nq},), got {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"hand {self.name!r}: q contains non-finite values: {q}")
        return q

    def clip(self, q: np.ndarray) -> tuple[np.ndarray, list[str]]:
        """``q`` clipped into the joint limits, and the names of the joints that clipped."""
        q = self.check_q(q)
        clipped = np.clip(q, self.model.lowerPositionLimit, self.model.upperPositionLimit)
        names = [n for n, a, b in zip(self.joint_names, q, clipped, strict=True) if a != b]
        return clipped, names

    # -- kinematics -------------------------------------------------------------------
    def _forward(self, q: np.ndarray) -> pin.SE3:
        pin.framesForwardKinematics(self.model, self.data, self.check_q(q))
        return self.data.oMf[self._palm_id].inverse()

    @staticmethod
    def _to_world(points: np.ndarray, T_hand_to_world: np.ndarray | None) -> np.ndarray:
        if T_hand_to_world is None:
            return points
        T = np.asarray(T_hand_to_world, dtype=float)
        if T.shape != (4, 4):
            raise ValueError(f"T_hand_to_world must have shape (4, 4), got {T.shape}")
        return points @ T[:3, :3].T + T[:3, 3]

    def fingertips(self, q: np.ndarray, T_hand_to_world: np.ndarray | None = None) -> np.ndarray:
        """Fingertip positions, shape ``(F, 3)`` metres, in ``finger_names`` order.

        Expressed in the palm frame, or in the world if ``T_hand_to_world (4, 4)`` is given.
        """
        palm_inv = self._forward(q)
        tips = np.array([(palm_inv * self.data.oMf[i]).translation for i in self._tip_ids])
        return self._to_world(tips, T_hand_to_world)

    def frame_positions(
        self, q: np.ndarray, frames: list[str], T_hand_to_world: np.ndarray | None = None
    ) -> np.ndarray:
        """Positions ``(len(frames), 3)`` metres of named frames (palm frame or world)."""
        palm_inv = self._forward(q)
        ids = []
        for frame in frames:
            fid = self.model.getFrameId(frame)
            if fid >= self.model.nframes:
                raise ValueError(f"hand {self.name!r} has no frame {frame!r}")
            ids.append(fid)
        points = np.array([(palm_inv * self.data.oMf[i]).translation for i in ids])
        return self._to_world(points, T_hand_to_world)

    def joint_centres(
        self, q: np.ndarray, T_hand_to_world: np.ndarray | None = None
    ) -> dict[str, np.ndarray]:
        """Per finger, the centres of its joints then its tip: shape ``(k + 1, 3)`` metres.

        Joints sharing a centre (an abduction joint before the MCP flexion) appear once.
        """
        out = {}
        for finger, tip in zip(self.finger_names, self.fingertip_frames, strict=True):
            frames = self.finger_joints[finger] + [tip]
            points = self.frame_positions(q, frames, T_hand_to_world)
            keep = [0] + [k for k in range(1, len(points))
                          if np.linalg.norm(points[k] - points[k - 1]) > 1e-9]
            out[finger] = points[keep]
        return out

    def T_palm_to_root(self, q: np.ndarray | None = None) -> np.ndarray:
        """``(4, 4)``: the palm frame in the hand model's root frame at ``q`` (default
        ``q_open``). In the world, the palm frame is ``T_hand_to_world`` itself."""
        pin.framesForwardKinematics(self.model, self.data, self.check_q(
            self.q_open if q is None else q))
        return self.data.oMf[self._palm_id].homogeneous.copy()

    #: Old name of :meth:`T_palm_to_root`.
    palm_pose = T_palm_to_root


def _make_hand(name: str, model, visual, collision, table: dict, q_open: np.ndarray) -> Hand:
    fingers = table["fingers"]
    return Hand(
        name=name,
        model=model,
        visual_model=visual,
        collision_model=collision,
        finger_names=list(fingers),
        fingertip_frames=[f["tip"] for f in fingers.values()],
        finger_joints={k: list(f["joints"]) for k, f in fingers.items()},
        link_thickness={k: [float(t) for t in f["thickness"]] for k, f in fingers.items()},
        palm_frame=table["palm_frame"],
        palm_normal=np.asarray(table["palm_normal"], dtype=float),
        distal=np.asarray(table["distal"], dtype=float),
        palm_thickness=float(table["palm_thickness"]),
        q_open=q_open,
    )


def _q_open(model: pin.Model, overrides: dict[str, float]) -> np.ndarray:
    q = np.clip(np.zeros(model.nq), model.lowerPositionLimit, model.upperPositionLimit)
    for joint, value in overrides.items():
        q[model.idx_qs[model.getJointId(joint)]] = value
    return q


@functools.cache
def _humanlike_models():
    urdf = humanlike.urdf_from_params()
    model = pin.buildModelFromXML(urdf)
    visual = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.VISUAL)
    collision = pin.buildGeomFromUrdfString(model, urdf, pin.GeometryType.COLLISION)
    return model, visual, collision


def _humanlike_table() -> dict:
    params = humanlike.load_params()
    fingers = {"thumb": {
        "joints": ["thumb_cmc_abd", "thumb_cmc_flex", "thumb_mcp", "thumb_ip"],
        "tip": "thumb_tip",
        "thickness": [params["thumb"]["thickness"][0], *params["thumb"]["thickness"]],
    }}
    for finger in humanlike.FINGERS:
        t = params["fingers"][finger]["thickness"]
        fingers[finger] = {
            "joints": [f"{finger}_mcp_abd", f"{finger}_mcp", f"{finger}_pip", f"{finger}_dip"],
            "tip": f"{finger}_tip",
            "thickness": [t[0], *t],
        }
    return {"palm_frame": "palm", "palm_normal": [0.0, 0.0, -1.0], "distal": [1.0, 0.0, 0.0],
            "palm_thickness": params["palm_thickness"], "fingers": fingers}


def load_hand(name: str = "humanlike") -> Hand:
    """Load a hand by name: ``"humanlike"`` or ``"allegro"``.

    Raises
    ------
    ValueError
        For an unknown name; the message lists the valid names.
    """
    _check_name("hand", name, HAND_NAMES)
    if name == "humanlike":
        model, visual, collision = _humanlike_models()
        q_open = _q_open(model, {"thumb_cmc_abd": np.radians(30.0)})
        return _make_hand(name, model, visual, collision, _humanlike_table(), q_open)
    table = _hand_tables()[name]
    robot = _erd(table["loader"])
    q_open = _q_open(robot.model, table["q_open"])
    return _make_hand(name, robot.model, robot.visual_model, robot.collision_model, table, q_open)


# ---------------------------------------------------------------------------------------
# Arms with hands
# ---------------------------------------------------------------------------------------
@dataclass
class Robot:
    """An arm (or humanoid) with a hand, as one Pinocchio model.

    Attributes
    ----------
    name : str
        e.g. ``"panda+allegro"``.
    model, data, visual_model, collision_model
        The whole robot.
    arm_joint_names, hand_joint_names : list of str
        One-DoF joints of the arm (and torso) and of the hand.
    hand : Hand
        The fingers on their own (a separate model with the hand's joints only), so
        hand-level code (grasp spaces, preshaping) works the same with or without the
        arm. Use :meth:`hand_q` / :meth:`with_hand_q` to move between the two ``q``.
    palm_frame : str
        The hand's palm frame in ``model``.
    q_home : ndarray, shape (nq,)
        A neutral configuration with the hand open.
    """

    name: str
    model: pin.Model
    visual_model: pin.GeometryModel
    collision_model: pin.GeometryModel
    arm_joint_names: list[str]
    hand_joint_names: list[str]
    hand: Hand
    palm_frame: str
    q_home: np.ndarray
    data: pin.Data = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        idx = self.model.idx_qs
        self._hand_idx = np.array([idx[self.model.getJointId(j)] for j in self.hand_joint_names])
        self._arm_idx = np.array([idx[self.model.getJointId(j)] for j in self.arm_joint_names])
        self._palm_id = self.model.getFrameId(self.palm_frame)
        self._tip_ids = [self.model.getFrameId(f) for f in self.hand.fingertip_frames]

    def __repr__(self) -> str:
        return f"Robot({self.name!r}, nq={self.model.nq}, arm={len(self.arm_joint_names)} joints)"

    @property
    def nq(self) -> int:
        """Number of configuration variables of the whole robot."""
        return self.model.nq

    @property
    def arm_q_indices(self) -> np.ndarray:
        """Indices in ``q`` of the arm joints."""
        return self._arm_idx.copy()

    @property
    def hand_q_indices(self) -> np.ndarray:
        """Indices in ``q`` of the hand joints, in ``hand.joint_names`` order."""
        return self._hand_idx.copy()

    def _check_q(self, q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape != (self.nq,) or not np.all(np.isfinite(q)):
            raise ValueError(f"robot {self.name!r}: q must be finite with shape ({self.nq},), "
                             f"got shape {q.shape}")
        return q

    def hand_q(self, q: np.ndarray) -> np.ndarray:
        """The hand's part of a robot configuration, shape ``(hand.nq,)``."""
        return self._check_q(q)[self._hand_idx].copy()

    def with_hand_q(self, q: np.ndarray, q_hand: np.ndarray) -> np.ndarray:
        """A copy of robot configuration ``q`` with its hand joints set to ``q_hand``."""
        out = self._check_q(q).copy()
        out[self._hand_idx] = self.hand.check_q(q_hand)
        return out

    def T_palm_to_root(self, q: np.ndarray) -> np.ndarray:
        """``(4, 4)``: the hand's palm frame in the robot's root (base) frame at ``q``.

        In the world: ``T_root_to_world @ T_palm_to_root(q)`` (the controller's
        ``T_hand_to_world`` for a robot).
        """
        pin.framesForwardKinematics(self.model, self.data, self._check_q(q))
        return self.data.oMf[self._palm_id].homogeneous.copy()

    #: Old name of :meth:`T_palm_to_root`.
    palm_pose = T_palm_to_root

    def fingertips(self, q: np.ndarray) -> np.ndarray:
        """Fingertip positions ``(F, 3)`` metres in the world, ``hand.finger_names`` order."""
        pin.framesForwardKinematics(self.model, self.data, self._check_q(q))
        return np.array([self.data.oMf[i].translation for i in self._tip_ids])


def _mount_placement(hand: Hand) -> pin.SE3:
    """Place the hand's palm frame on a flange: distal along flange +z, palm normal +x."""
    z = hand.distal / np.linalg.norm(hand.distal)
    x = hand.palm_normal - z * (hand.palm_normal @ z)
    x /= np.linalg.norm(x)
    R_palm_to_flange = np.column_stack([x, np.cross(z, x), z]).T
    palm_in_root = pin.SE3(hand.T_palm_to_root())
    # root in flange = (palm in flange) * (root in palm)
    return pin.SE3(R_palm_to_flange, np.zeros(3)) * palm_in_root.inverse()


def _strip_geometry(geom: pin.GeometryModel, link_prefixes: list[str]) -> pin.GeometryModel:
    # collect names first: removing invalidates references into geometryObjects
    names = [obj.name for obj in geom.geometryObjects]
    for name in names:
        if any(name.startswith(p) for p in link_prefixes):
            geom.removeGeometryObject(name)
    return geom


@functools.cache
def _arm_with_hand_models(arm: str, hand_name: str):
    spec = _ARMS[arm]
    robot = _erd(spec["loader"])
    model, visual, collision = robot.model, robot.visual_model.copy(), robot.collision_model.copy()
    if spec["remove_joints"]:
        lock = [model.getJointId(j) for j in spec["remove_joints"]]
        q0 = pin.neutral(model)
        model, (visual, collision) = pin.buildReducedModel(model, [visual, collision], lock, q0)
    visual = _strip_geometry(visual, spec["remove_geometry"])
    collision = _strip_geometry(collision, spec["remove_geometry"])
    hand = load_hand(hand_name)
    placement = _mount_placement(hand)
    flange = model.getFrameId(spec["flange"])
    full, full_visual = pin.appendModel(model, hand.model, visual, hand.visual_model, flange,
                                        placement)
    _, full_collision = pin.appendModel(model, hand.model, collision, hand.collision_model,
                                        flange, placement)
    arm_joints = [model.names[j] for j in range(1, model.njoints)]
    return full, full_visual, full_collision, arm_joints


@functools.cache
def _alex_hand_models():
    """The humanoid's right hand alone: all other joints locked, other geometry removed."""
    table = _hand_tables()["alex_psyonic"]
    robot = _erd(table["loader"])
    hand_joints = [j for f in table["fingers"].values() for j in f["joints"]]
    lock = [j for j in range(1, robot.model.njoints) if robot.model.names[j] not in hand_joints]
    model, (visual, collision) = pin.buildReducedModel(
        robot.model, [robot.visual_model, robot.collision_model], lock, pin.neutral(robot.model))
    prefixes = table["geometry_prefixes"]
    for geom in (visual, collision):
        drop = [obj.name for obj in geom.geometryObjects
                if not model.frames[obj.parentFrame].name.startswith(tuple(prefixes))]
        for name in drop:
            geom.removeGeometryObject(name)
    return model, visual, collision


def _alex_robot() -> Robot:
    table = _hand_tables()["alex_psyonic"]
    robot = _erd(table["loader"])
    hand_model, hand_visual, hand_collision = _alex_hand_models()
    hand = _make_hand("psyonic", hand_model, hand_visual, hand_collision, table,
                      _q_open(hand_model, table["q_open"]))
    model = robot.model
    hand_joints = [j for f in table["fingers"].values() for j in f["joints"]]
    arm_joints = [model.names[j] for j in range(1, model.njoints)
                  if model.names[j].startswith(("Right", "Spine"))
                  and model.names[j] not in hand_joints]
    return Robot("alex_psyonic", model, robot.visual_model, robot.collision_model, arm_joints,
                 hand_joints, hand, table["palm_frame"], pin.neutral(model))


def load_robot(arm: str, hand: str | None = None) -> Robot:
    """Load an arm with a hand: ``("panda", "allegro")``, ``("ur5", "allegro")``,
    ``("panda", "humanlike")``, ... or ``("alex_psyonic",)`` (its own Psyonic hands).

    ``hand`` defaults to ``"allegro"`` for the arms; the humanoid takes no ``hand``.
    """
    _check_name("arm", arm, ARM_NAMES)
    if arm == "alex_psyonic":
        if hand not in (None, "psyonic"):
            raise ValueError(f"alex_psyonic comes with its own Psyonic hands; got hand={hand!r}")
        return _alex_robot()
    hand_name = "allegro" if hand is None else _check_name("hand", hand, HAND_NAMES)
    model, visual, collision, arm_joints = _arm_with_hand_models(arm, hand_name)
    the_hand = load_hand(hand_name)
    q_home = pin.neutral(model)
    q_home[[model.idx_qs[model.getJointId(j)] for j in arm_joints]] = _ARMS[arm]["home"]
    hand_joints = the_hand.joint_names
    idx = [model.idx_qs[model.getJointId(j)] for j in hand_joints]
    q_home[idx] = the_hand.q_open
    return Robot(f"{arm}+{hand_name}", model, visual, collision, arm_joints, hand_joints,
                 the_hand, the_hand.palm_frame, q_home)


def load(name: str) -> Hand | Robot:
    """Resolve a model name (:data:`MODEL_NAMES`) to a :class:`Hand` or :class:`Robot`."""
    _check_name("model", name, MODEL_NAMES)
    if name in HAND_NAMES:
        return load_hand(name)
    if name == "alex_psyonic":
        return load_robot("alex_psyonic")
    arm, hand = name.split("+")
    return load_robot(arm, hand)
