"""Demonstrations of reach-and-grasp movements of the human-like hand (seed 001, Sec. II-A).

Seed 001 fits its grasp spaces to recorded human grasps. This package holds those
demonstrations: :mod:`~graspviz.demos.dataset` the :class:`Demonstrations` dataset
(trajectories of the human-like hand's joint angles, radians, with time stamps, wrist pose,
subject, object and grasp type; :meth:`Demonstrations.object` the grasped object;
:func:`concatenate`, :func:`human_joints`); :mod:`~graspviz.demos.io` the ``.npz`` and CSV
file formats behind :func:`load_npz`, :func:`load_csv`, :func:`load`,
:meth:`Demonstrations.load` and the ``save_*`` methods; :mod:`~graspviz.demos.synthetic`
the labelled generator of **synthetic** demonstrations (:func:`synthetic_demonstrations`:
subjects, trials, minimum-jerk time course, wrist transport), whose grasps are made on real
objects with graspviz's kinematics: :mod:`~graspviz.demos.postures` the grasp types
(:data:`SYNTHETIC_TYPES`, Feix's :data:`TAXONOMY` and :data:`GRASP_CLASS`,
:data:`CONTACT_FINGERS`, :data:`OBJECTS`), :mod:`~graspviz.demos.placements` where each
puts its object, :mod:`~graspviz.demos.props` the objects' shapes (:data:`PROPS`,
:func:`demo_object`),
:mod:`~graspviz.demos.power` the hand closed on the object until contact,
:mod:`~graspviz.demos.precision` pads placed on it by inverse kinematics,
:mod:`~graspviz.demos.candidates` the ordered search both use and
:mod:`~graspviz.demos.feasible` the checks every synthetic grasp passes; and
:mod:`~graspviz.demos.recording` the postures a student records (:func:`record_posture`,
:func:`structured_jitter`). Seed 001 recorded nine subjects; no public recordings can be
fetched at run time here, so the default data are synthetic, generated with a seed, and
every demonstration's ``source`` says ``"synthetic ..."`` or ``"recorded ..."``.
"""

from ..errors import DemoFileError
from ..humanlike import FINGERS
from .dataset import HUMAN_HAND, Demonstrations, concatenate, human_joints, load, load_csv, load_npz
from .io import CSV_COLUMNS, CSV_MAGIC, NPZ_KEYS
from .postures import (
    CONTACT_FINGERS,
    CONTACT_FINGERS_ON,
    GRASP_CLASS,
    OBJECTS,
    OPPOSING,
    SYNTHETIC_TYPES,
    TAXONOMY,
    THUMB,
    contact_fingers,
)
from .props import PROPS, demo_object
from .recording import record_posture, structured_jitter
from .synthetic import (
    MARKER_NOISE_DEG,
    PRESHAPE_FRACTION,
    REST_DEG,
    minimum_jerk,
    preshape_of,
    rest_posture,
    synthetic_demonstrations,
)

__all__ = [
    "CONTACT_FINGERS", "CONTACT_FINGERS_ON", "CSV_COLUMNS", "CSV_MAGIC", "FINGERS", "GRASP_CLASS",
    "HUMAN_HAND",
    "MARKER_NOISE_DEG", "NPZ_KEYS", "OBJECTS", "OPPOSING", "PRESHAPE_FRACTION", "PROPS",
    "REST_DEG", "SYNTHETIC_TYPES", "TAXONOMY", "THUMB", "DemoFileError", "Demonstrations",
    "concatenate", "contact_fingers", "demo_object", "human_joints", "load", "load_csv", "load_npz",
    "minimum_jerk", "preshape_of", "record_posture", "rest_posture", "structured_jitter",
    "synthetic_demonstrations",
]
