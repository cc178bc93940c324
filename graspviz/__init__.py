"""graspviz: an interactive, notebook-based teaching app for human-inspired robot grasping.

The headless engine (this package minus :mod:`graspviz.viz`, :mod:`graspviz.exercises`
and :mod:`graspviz.plots`) models hands, arms and objects with Pinocchio and numpy, runs
the grasping algorithms of the seed papers and describes what to draw as plain data
(:mod:`graspviz.scene`). The notebook layer (:mod:`graspviz.viz`) binds widgets to the
engine and draws scenes in Meshcat. One package per algorithmic step, one idea per file,
so a paper's algorithm is in the file named after it:

=========================  ================================================  ============
package / module           holds                                             paper
=========================  ================================================  ============
``errors``, ``_checks``,   one error hierarchy; shared number and array
``inputs``                 checks; the controller's ``InputSpec``
``robots``                 Pinocchio hands (``hand``, ``hands``) and arms    000 Table 1
                           (``robot``, ``arms``), model ``catalog``;
                           ``humanlike`` writes the human-like hand's URDF
``objects``                ``shape`` base class, ``primitives`` (cylinder,
                           sphere, box), parametric ``mug``, ``geometry``
``optim``                  ``nelder_mead`` (MATLAB's ``fminsearch``),        000, 002
                           ``damped_least_squares``
``preshape``               ``params`` (Table 1), ``contact`` (planar         000 Sec. 2-3
                           contact, Eqs. 2-4, 6-7), ``models`` (the exact
                           and paper readings of Eqs. 2-5), ``planar``
                           (Eq. 1), ``search`` (both basins),
                           ``minimize``/``optimize``, ``wrappable``,
                           ``result``; 3-D hands in ``chains``,
                           ``closing``, ``placement3d``, ``wrappable3d``,
                           ``hand3d``
``demos``                  ``dataset``, ``io`` (.npz/CSV), the labelled      001 Sec. II-A
                           **synthetic** generator (``synthetic``,
                           ``postures``), ``shipped`` (its seed-0 output),
                           ``recording``
``synergies``              ``space`` (PCA, q = m + K g), ``mapping``         001 Sec. II-A
                           (human to robot), ``library`` (per grasp type,
                           record your own)
``contact``                closing a hand on any object by its signed
                           distance (``close_hand``), surface projection
``warping``                surflet alignment, constrained assignment,        001 Sec. II-B
                           interpolation, ``warp``, the mug family
``dmp``                    ``canonical`` phase, ``basis``, ``dmp`` (the      001 Sec. II-C
                           printed form), ``orientation`` (log map),
                           ``shapes`` (Fig. 5), ``latent`` (``LatentDMP``),
                           ``demonstrations``, ``reach`` (arm + hand)
``goal``                   the goal from contacts: ``kinematics``,          001 Sec. II-D
                           ``fingers``, ``start``, ``estimate`` (Eq. 8)
``experiments``            ``table1`` (seed 001's Table I), ``targets``,     001 Sec. III-A
                           ``variants``
``medial``                 medial spheres, object angle, local symmetry      002 Sec. III-A
``quality``                force closure and epsilon                         002
``human``                  recordings, filtering, segmentation, ``d_z``      002 Sec. III-B/C
``hypotheses``             hypotheses, reachability, pre-pose, execution     002 Sec. III-D
``pipeline``, ``stages``   the ``Stage`` base class; one file per stage
``controller``             inputs, ``step()``/``run()``, ``scene()``; names
                           no stage
``scene``                  plain-data scenes and the shared colours
``plots``                  matplotlib figures, one module per topic
``exercises``              lesson checkers, one module per lesson
``viz``                    viewer, widget, panel, ``lessons/`` panels (the
                           only code importing meshcat / ipywidgets)
``cli``                    ``graspviz ...`` headless commands
=========================  ================================================  ============
"""

# before the subpackages: data files shipped by a version are named by it
__version__ = "0.1.0"

from . import objects, robots, scene  # noqa: E402
from .controller import Controller  # noqa: E402

__all__ = ["Controller", "objects", "robots", "scene", "__version__"]
