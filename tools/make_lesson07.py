"""Write notebooks/07_medial_spheres.ipynb (outputs stripped). Run: python tools/make_lesson07.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 07 · Medial spheres: where can a hand hold a known object? (seed 002, Sec. III-A)

**The question.** A robot knows the shape of a salt can and a cereal box. Before it thinks
about *human-like* grasps (lesson 08), it needs candidates: grasps in which its hand wraps
round the object, or its thumb opposes its fingers across it. Seed 002 (*Human-Inspired
Selection of Grasp Hypotheses for Execution on a Humanoid Robot*) finds them in the object's
**medial axis**."""),
    md("""## The idea: inscribed spheres of maximal diameter

The **medial axis transform** describes a solid by the spheres inscribed in it that cannot
grow: each touches the surface in at least two distinct points. Their centres form the
medial axis (a curve inside a cylinder, a sheet inside a box); their diameters `d` say how
thick the object is there. The **object angle** `α_o` of a sphere is the largest angle
between two vectors from its centre to the surface points it touches: 180° on a cylinder's
axis (it touches a whole circle) or a box's mid-plane (it touches two opposite faces), less
on the sheets that run out to edges and corners.

"By discarding spheres with small object angles `α_oi` and small diameters `d_i` we can
eliminate edges and corners of the object." What is left shows the object's **local
symmetry**: principal component analysis of neighbouring centres finds *symmetry axes*
(centres on a line) and *symmetry planes* (centres on a sheet). Lesson 08 turns them into
approach directions.

**graspviz's method.** The paper does not say how it computes the medial axis (it refers
to its reference [28] for the representation). graspviz's own way uses the object's signed
distance (a distance-field variant, documented in `graspviz.medial.spheres`): on a grid of cell `h`, a point inside
the object is the centre of a sphere of radius `-signed_distance`; it is *medial* when the
medial surface passes within `h/2` of it; its object angle comes from the nearest surface
points of 26 probes around it. So the grid of medial spheres is a band one cell thick."""),
    code("""%matplotlib inline
import numpy as np
from graspviz import objects
from graspviz.human import paper_object
from graspviz.medial import TriangleMesh, local_symmetry, medial_spheres
from graspviz.plots import medial as mplots

cylinder, box = paper_object("cylinder"), paper_object("box")   # the paper's objects
print(cylinder)
print(box)
spheres = {"cylinder": medial_spheres(cylinder, resolution=0.004),
           "box": medial_spheres(box, resolution=0.004)}
for name, m in spheres.items():
    print(name, m)
print("largest cylinder sphere:", 1000 * spheres["cylinder"].radii.max(), "mm; its radius:",
      1000 * cylinder.radius, "mm")"""),
    md("""What the tests (`tests/medial/`) check on these shapes: the cylinder's largest spheres
have its radius (within one grid cell) and their centres lie on its axis (within half a cell's diagonal);
every box centre is equidistant from its two nearest faces to within half a cell (it lies on
the box's medial surface, in the band); the medial sphere of a sphere is the sphere itself. Seen from the front (`x`-`z`), coloured by object
angle, each with a grey circle of its radius:"""),
    code("""mplots.medial_projection(spheres["cylinder"], cylinder)"""),
    code("""mplots.medial_projection(spheres["box"], box)"""),
    md("""## Filtering edges and corners

Each sphere's object angle against its radius. On the cylinder the axis spheres (180°, the
full radius) stand apart from the sheets towards the rims of the caps, whose angle is about
90° (widened by up to `2 atan(h / 2r)` by the probes' spread: tested). The dashed lines are
graspviz's default thresholds for the planner: 40 % of the largest radius and 120°. These
numbers are graspviz's choice; the paper gives none."""),
    code("""for name, m in spheres.items():
    r_min, a_min = 0.4 * m.radii.max(), np.radians(120)
    kept = m.filter(min_radius=r_min, min_angle=a_min)
    print(f"{name}: {len(m)} spheres, the filter keeps {len(kept)}")
mplots.angle_radius_scatter(spheres["cylinder"], 0.4 * spheres["cylinder"].radii.max(),
                            np.radians(120))"""),
    code("""mplots.angle_radius_scatter(spheres["box"], 0.4 * spheres["box"].radii.max(), np.radians(120))"""),
    md("""## Try it: resolution and thresholds

Move the sliders: the grid resolution, the minimum radius and the minimum object angle. Kept
spheres are drawn bigger (colour: object angle, blue 0° to red 180°), the six largest as
translucent balls, and the local symmetry as black segments: along the axis for an axis,
along the normal for a plane. Lower the angle to 60° on the cylinder and watch the cone
sheets come back."""),
    code("""from graspviz.viz.lessons import MedialExplorer

MedialExplorer("cylinder")"""),
    md("""## Local symmetry by PCA

For every kept sphere, the centres within three grid cells are analysed: eigenvalues
`l1 >= l2 >= l3` of their covariance. `l2 < 0.1 l1`: they lie on a line, a **symmetry
axis**; otherwise `l3 < 0.1 l2`: on a sheet, a **symmetry plane** (its normal is the
direction of `l3`). The ratio 0.1 and the three cells are graspviz's choices."""),
    code("""for name, obj in (("cylinder", cylinder), ("box", box)):
    m = spheres[name]
    kept = m.filter(min_radius=0.4 * m.radii.max(), min_angle=np.radians(120))
    sym = local_symmetry(kept)
    kinds = {k: sym.count(k) for k in ("axis", "plane", "volume", "point") if sym.count(k)}
    print(f"{name}: {kinds}; directions {np.unique(np.round(sym.directions, 3), axis=0)}")"""),
    md("""The cylinder has one symmetry axis (along `z`), the box one symmetry plane, with normal
`y`: half-way between its two widest faces, its *biggest symmetry plane*, in which the paper's
planner put the box's approach directions. With a lower angle threshold the sheets towards
the edges stay and confuse the analysis:"""),
    code("""m = spheres["cylinder"]
for degrees in (60, 90, 120, 150):
    kept = m.filter(min_radius=0.4 * m.radii.max(), min_angle=np.radians(degrees))
    sym = local_symmetry(kept)
    print(f"min angle {degrees:3d} deg: {len(kept):3d} spheres;",
          {k: sym.count(k) for k in ("axis", "plane", "volume", "point") if sym.count(k)})"""),
    md("""## Triangle meshes too

Any object with a signed distance works, and `graspviz.medial.TriangleMesh` gives a closed
triangle mesh one (exact distance to the nearest triangle, found with a k-d tree and tested
equal to the brute-force minimum over every triangle; the sign from the nearest feature's
pseudonormal). It checks that the mesh is closed and consistently oriented, refuses an open
one (whose spheres would be wrong) and turns an inside-out one. For the box's own mesh the spheres are those of the analytic box (a test checks
centres and radii; object angles agree for 95 % of the spheres and otherwise within the
probes' spread)."""),
    code("""mesh_spheres = medial_spheres(TriangleMesh.from_shape(box), resolution=0.004)
print(mesh_spheres)
print("same centres as the analytic box:",
      np.allclose(np.sort(mesh_spheres.centres, axis=0), np.sort(spheres["box"].centres, axis=0)))"""),
    md("""## Exercise: thresholds that keep the symmetry

Choose `min_radius` (metres) and `min_angle` (radians) so that the filter leaves only
spheres on the cylinder's axis and on the box's mid-plane, at least five of each, and the
symmetry analysis finds the axis and the plane. The checker tells you what is wrong."""),
    code("""from graspviz.exercises import check_medial_filter

my_min_radius = None   # metres, e.g. 0.005
my_min_angle = None    # radians: use np.radians(degrees)
check_medial_filter(my_min_radius, my_min_angle)"""),
    md("""One answer, and what a too small angle gives:"""),
    code("""print(check_medial_filter(0.012, np.radians(120)))
print(check_medial_filter(0.012, np.radians(60)))"""),
    md("""## What to notice

* The medial axis is a skeleton with thickness: the radius tells how wide a hand must open.
* The object angle separates the object's body (180°) from its edges and corners (90° for a
  box's or a cylinder's right-angled edges), so one threshold removes them all.
* What remains is symmetric in a way a hand can use: round an axis the fingers can wrap;
  across a plane a thumb can oppose the fingers. Lesson 08 builds grasps on exactly that."""),
    md("""**Next:** [Lesson 08 · Human-like grasp selection](08_human_like_selection.ipynb) (seed 002) · back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/07_medial_spheres.ipynb")
