"""The grid of medial spheres and local symmetry (seed 002, Sec. III-A).

* :mod:`.spheres`: :func:`medial_spheres` (inscribed spheres of maximal radius on a grid,
  from the object's signed distance), object angles, :meth:`MedialSpheres.filter`.
* :mod:`.symmetry`: :func:`local_symmetry` (PCA of neighbouring centres: axes and planes).
* :mod:`.mesh`: :class:`TriangleMesh`, a closed triangle mesh with a signed distance, so
  meshes have medial spheres too.

Centres are in the object frame, metres; angles in radians.
"""

from .mesh import TriangleMesh, closest_points_on_triangles
from .spheres import MedialSpheres, medial_spheres, object_angles, probe_directions
from .symmetry import SYMMETRY_KINDS, LocalSymmetry, local_symmetry

__all__ = ["SYMMETRY_KINDS", "LocalSymmetry", "MedialSpheres", "TriangleMesh",
           "closest_points_on_triangles", "local_symmetry", "medial_spheres",
           "object_angles", "probe_directions"]
