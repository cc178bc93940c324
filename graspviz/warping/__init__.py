"""Seed 001 B: contact warping between shapes of one category (Ben Amor et al., Sec. II-B).

Contacts that worked on one mug are transferred to another in three steps, one module
each, with the paper's words and graspviz's choices documented beside the code:

=========================  ===============================================================
module                     holds
=========================  ===============================================================
:mod:`.surflets`           surflet sets (points with unit normals), checked; a crude
                           single-view scan (:func:`facing`)
:mod:`.alignment`          step 1: rigid alignment by voting with surflet-pair features,
                           pose clusters checked by a short ICP, then ICP
:mod:`.assignment`         step 2: the optimal assignment with the normal constraint and
                           dummy points (the paper's Eqs. 1-6), dense or sparse and exact
:mod:`.interpolation`      step 3: the continuous map (modified Shepard interpolation)
:mod:`.warp`               the entry point :func:`warp` and its result :class:`Warp`
:mod:`.category`           families of mugs, cylinders and boxes
:mod:`.reference`          the reference grasps on the source mug, one per grasp type,
                           made by closing graspviz's human-like hand
=========================  ===============================================================

Quick use::

    from graspviz import warping
    grasp = warping.reference_grasps("surrounding")
    target = warping.mug_family()["wide"]
    w = warping.warp(grasp.object, target, n_points=1000)
    print(w.T_source_to_target, w.pairs.shape, w.map_contacts(grasp).points)

Metres and radians; bad inputs raise :class:`graspviz.errors.WarpError` naming the value.
"""

from graspviz.errors import WarpError

from .alignment import Alignment, align, pair_features
from .assignment import Assignment, assign, assignment_cost, default_dummy_cost
from .category import SOURCE_MUG, box_family, cylinder_family, family, mug_family
from .interpolation import ShepardMap
from .reference import MU, REFERENCE_DEMOS, TOUCH, ReferenceGrasp, reference_grasps
from .surflets import MAX_POINTS, MIN_SURFLETS, as_surflets, facing
from .warp import ASSIGNMENT_METHODS, Warp, WarpedContacts, coordinate_colors, warp

__all__ = [
    "ASSIGNMENT_METHODS", "MAX_POINTS", "MIN_SURFLETS", "MU", "REFERENCE_DEMOS", "SOURCE_MUG",
    "TOUCH",
    "Alignment",
    "Assignment", "ReferenceGrasp", "ShepardMap", "Warp", "WarpError", "WarpedContacts",
    "align", "as_surflets", "assign", "assignment_cost", "box_family", "coordinate_colors",
    "cylinder_family", "default_dummy_cost", "facing", "family", "mug_family",
    "pair_features", "reference_grasps", "warp",
]
