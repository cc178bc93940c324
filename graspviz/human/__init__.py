"""Human grasping data (seed 002, Sec. III-B/C): recordings, filtering, segmentation,
contacts, the human reference and the ``d_z`` rating.

* :mod:`.recording`: :class:`Recording` (240 Hz wrist and five nail markers, the object).
* :mod:`.io`: CSV and ``.npz`` files (:func:`load_recording`, :func:`save_recording`).
* :mod:`.filtering`: the paper's Butterworth low-pass (zero phase; Winter's correction as
  an option) and speeds.
* :mod:`.processing`: :func:`process` (movement start/end, end of transport, per-finger
  contact times, the 0.5 cm contact test) into a :class:`HumanGrasp`.
* :mod:`.synthetic`: labelled **synthetic** recordings of the paper's two objects.
* :mod:`.reference`: one participant's mean grasp, scaled to another object.
* :mod:`.rating`: Eq. 3's ``d_z``, the Euclidean and nearest-grasp alternatives,
  :func:`rate`, :func:`rank`.

Selecting the first reachable grasp is :func:`graspviz.hypotheses.select` (it needs the
robot's inverse kinematics), also importable from here as ``graspviz.human.select``.
"""

from ..hypotheses.selection import Selection, select
from .filtering import CUTOFF, butterworth, group_delay, lowpass, speeds, winter_cutoff
from .io import load_recording, save_recording
from .processing import CONTACT_DISTANCE, SPEED_THRESHOLD, WINDOW, HumanGrasp, process
from .rating import (
                     CRITERIA,
                     Ranking,
                     d_z,
                     euclidean_distance,
                     nearest_distance,
                     rank,
                     rank_order,
                     rate,
)
from .recording import FINGERS, RATE, ContactTruth, Recording
from .reference import HumanReference, human_reference
from .synthetic import PAPER_OBJECTS, SHORT_SIDE_PARTICIPANTS, paper_object, synthetic_recordings

__all__ = ["CONTACT_DISTANCE", "CRITERIA", "CUTOFF", "FINGERS", "PAPER_OBJECTS", "RATE",
           "SHORT_SIDE_PARTICIPANTS", "SPEED_THRESHOLD", "WINDOW", "ContactTruth",
           "HumanGrasp", "HumanReference", "Ranking", "Recording", "butterworth", "d_z",
           "euclidean_distance", "group_delay", "human_reference", "load_recording", "lowpass",
           "nearest_distance", "paper_object", "process", "rank", "rank_order", "rate",
           "save_recording", "speeds", "synthetic_recordings", "winter_cutoff"]
__all__ += ["Selection", "select"]
