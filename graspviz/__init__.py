"""graspviz: an interactive, notebook-based teaching app for human-inspired robot grasping.

The headless engine (this package minus :mod:`graspviz.viz`) models hands, arms and
objects with Pinocchio and numpy, runs the grasping algorithms of the seed papers and
describes what to draw as plain data (:mod:`graspviz.scene`). The notebook layer
(:mod:`graspviz.viz`) binds widgets to the engine and draws scenes in Meshcat.
"""

from . import objects, robots, scene
from .controller import Controller

__version__ = "0.1.0"

__all__ = ["Controller", "objects", "robots", "scene", "__version__"]
