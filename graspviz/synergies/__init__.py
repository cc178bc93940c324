"""Grasp spaces from demonstrations: PCA synergies per grasp type and hand (seed 001, Sec. II-A).

Seed 001 reduces a hand's configurations to a low-dimensional grasp space fitted to
demonstrated grasps, ``q = m + K g`` (Eq. 6). :mod:`~graspviz.synergies.space` holds
:class:`GraspSpace` (the PCA fit and the maps between joints ``q`` and latent ``g``,
radians), :func:`fit_space` and the component checks; :mod:`~graspviz.synergies.mapping`
the human-to-robot mapping that solves the correspondence problem (:func:`map_to_robot`,
:func:`robot_joint_names`, :func:`mapped_hands`, :func:`map_demonstrations`; tables in
``graspviz/data/mapping_<hand>.json``); :mod:`~graspviz.synergies.library` the default
spaces per grasp type (:func:`grasp_space`, :data:`GRASP_TYPES`), fitted on the
**synthetic** demonstrations of :mod:`graspviz.demos` (:func:`default_demonstrations`,
generator seed 0 by default, so their ``notes`` say synthetic), and
:class:`GraspLibrary`, which records a student's own postures and grasp types;
:mod:`~graspviz.synergies.analysis` Santello's analysis per subject on final postures
(:func:`per_subject_variance`), the reconstruction error against the number of components
(:func:`reconstruction_error`) and the share of variance object size explains
(:func:`size_variance_share`, :func:`size_variance_shares`).
"""

from .analysis import (
    SubjectVariance,
    per_subject_variance,
    reconstruction_error,
    size_variance_share,
    size_variance_shares,
)
from .library import GRASP_TYPES, GraspLibrary, default_demonstrations, grasp_space
from .mapping import (
    DATA_DIR,
    hand_name,
    joint_limits,
    map_demonstrations,
    map_to_robot,
    mapped_hands,
    robot_joint_names,
)
from .space import DEFAULT_COMPONENTS, FITTED_ON, GraspSpace, check_components, fit_space

__all__ = [
    "DATA_DIR", "DEFAULT_COMPONENTS", "FITTED_ON", "GRASP_TYPES", "GraspLibrary", "GraspSpace",
    "SubjectVariance", "check_components", "default_demonstrations", "fit_space",
    "grasp_space", "hand_name", "joint_limits", "map_demonstrations", "map_to_robot",
    "mapped_hands", "per_subject_variance", "reconstruction_error", "robot_joint_names",
    "size_variance_share", "size_variance_shares",
]
