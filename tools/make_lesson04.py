"""Write notebooks/04_contact_warping.ipynb (outputs stripped). Run: python tools/make_lesson04.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 04 · Contact warping: a grasp from one mug to another (seed 001, Sec. II-B)

**The question.** A person showed the robot how to hold *this* mug: where each fingertip goes.
Now there is a different mug on the table: wider, taller, with another handle. Where should
the fingertips go on it? Seed 001 (Ben Amor et al., *Generalization of Human Grasping for
Multi-Fingered Robot Hands*) answers with **contact warping**: compute a map from the known
mug's surface onto the new one and carry the contact points along (the paper's Fig. 2, left).
The warped contacts then drive the hand's optimisation (Sec. II-D, a later lesson)."""),
    md("""## The three steps

The paper breaks the warp of a *source* shape onto a *target* shape of the same category,
both given as dense sets of surface points with normals (**surflets**), into

1. **rigid alignment**, so that corresponding parts get close: many pairs of surflets are
   sampled on both shapes and matched by a pose-invariant description, each match votes for
   a rigid transform, and the densest cluster of votes is the pose;
2. **assignment of correspondences**: one-to-one pairs of source and target points that
   minimise the sum of distances, never pairing points whose normals differ by more than
   90°, with imaginary *dummy* points for points without a partner;
3. **interpolation** of the correspondences into a continuous (but possibly non-smooth)
   map, applied to the contact points.

The code is `graspviz.warping`: one module per step (`alignment`, `assignment`,
`interpolation`) and the entry point `warp`. Each module's docstring quotes the paper and
says what graspviz chose where the paper gives no detail."""),
    md("""> **Where the contacts come from.** The paper's contacts are human ones; no recordings can
> be fetched here. graspviz's **reference grasps** are **synthetic** demonstrations: one
> trial per grasp type of the same generator the grasp spaces are fitted on
> (`graspviz.demos.synthetic_demonstrations`, seed 0), made on a part of the source mug
> (its body or its handle; which part and which synthetic subject is graspviz's choice,
> stored in `graspviz.warping.REFERENCE_DEMOS`); the hook's is not a trial but the hand
> closed on the handle from a pose of graspviz's choice (`graspviz.warping.reference.HOOK_POSE`: the
> generator's hooks do not touch the handle). The mugs are
> graspviz's parametric family (`graspviz.warping.mug_family()`); every point set is
> sampled with a seed."""),
    code("""%matplotlib inline
import numpy as np
from scipy.spatial.transform import Rotation
from graspviz import objects, warping
from graspviz.plots import warping as wplots

grasps = warping.reference_grasps()
source = warping.SOURCE_MUG
print(f"{'grasp type':12s} {'fingers':36s} {'tip gap (mm)':>12s}  on the handle")
for name, g in grasps.items():
    print(f"{name:12s} {', '.join(g.fingers):36s} {1000 * g.tip_clearance.max():12.3f}  "
          f"{int(g.on_handle.sum())} of {len(g.fingers)}")"""),
    md("""## Step 1: rigid alignment from surflet pairs

A pair of surflets $(\\mathbf{p}_i, \\mathbf{n}_i), (\\mathbf{p}_j, \\mathbf{n}_j)$ is
described by what no rigid motion changes: the distance $|\\mathbf{p}_j - \\mathbf{p}_i|$
and the directions of both normals relative to the connecting line (the angles between each
normal and the line, and the twist between them). graspviz samples 2000 pairs per shape,
matches each source pair to the target pairs with a similar description, and lets every
match vote for the transform that carries one pair onto the other. Votes are points in pose
space; their clusters are candidate poses.

**graspviz's choice.** The paper takes the densest cluster. A mug's body is symmetric about
its axis, so it votes for *every* rotation about the axis, and only the handle tells them
apart. graspviz therefore refines the ten densest clusters (and the best one turned about
the axis of near symmetry) with a few steps of ICP and keeps the one whose points lie
closest to the target. Below: two independent samplings of the same mug, the second under a
random rotation, aligned both ways (the alternative is `align(..., densest_only=True)`)."""),
    code("""def rotation_error(T, R):
    return np.degrees(np.arccos(np.clip((np.trace(T[:3, :3].T @ R) - 1) / 2, -1, 1)))

print("trial  graspviz's check  densest cluster only   (rotation error, degrees)")
for trial in range(6):
    R = Rotation.random(random_state=trial).as_matrix()
    t = np.random.default_rng(trial).uniform(-0.2, 0.2, 3)
    x, n = source.sample_surface(1000, seed=100 + trial)
    y, m = source.sample_surface(1000, seed=200 + trial)
    target_surflets = (y @ R.T + t, m @ R.T)
    ours = warping.align((x, n), target_surflets, seed=trial)
    paper = warping.align((x, n), target_surflets, seed=trial, densest_only=True)
    print(f"{trial:5d}  {rotation_error(ours.T_source_to_target, R):16.2f}  "
          f"{rotation_error(paper.T_source_to_target, R):20.2f}")"""),
    md("""## Step 2: correspondences by optimal assignment

With the source points $\\mathbf{x}_i$ aligned, target points $\\mathbf{y}_j$, distances
$d_{ij} = \\|\\mathbf{x}_i - \\mathbf{y}_j\\|$ and normal cosines
$c_{ij} = \\mathbf{n}_i \\cdot \\mathbf{m}_j$, the paper's Eqs. 1-6 are a linear program over
the assignment matrix $a_{ij}$, including the imaginary source $\\mathbf{x}_0$ and target
$\\mathbf{y}_0$ with a cost $d_{i0} = d_{0j} = L$ larger than every real distance:

$$
\\begin{aligned}
\\min_{a}\\quad & \\sum_{i=1}^{N}\\sum_{j=1}^{N} d_{ij}\\,a_{ij}
  \\;+\\; \\sum_{i=1}^{N} d_{i0}\\,a_{i0} \\;+\\; \\sum_{j=1}^{N} d_{0j}\\,a_{0j} \\\\
\\text{s.t.}\\quad & \\sum_{i=0}^{N} a_{ij} = 1 \\quad \\forall j \\in \\{1,\\dots,N\\}
  \\qquad \\text{(every target point assigned once)} \\\\
& \\sum_{j=0}^{N} a_{ij} = 1 \\quad \\forall i \\in \\{1,\\dots,N\\}
  \\qquad \\text{(every source point assigned once)} \\\\
& c_{ij}\\,a_{ij} \\ge 0 \\quad \\text{(normals at most } 90^\\circ \\text{ apart)}, \\qquad
  a_{ij} \\ge 0 .
\\end{aligned}
$$

The constraint matrix is totally unimodular, so the optimum is a 0/1 assignment: a linear
assignment problem. The paper solved it with an interior-point method; graspviz solves it
exactly with `scipy.optimize.linear_sum_assignment` (`"dense"`), or on nearest-neighbour
candidates with `scipy.sparse.csgraph.min_weight_full_bipartite_matching` followed by a
*dual certificate* that checks every other pair and adds those that would lower the cost
(`"sparse"`). Both give the same assignment; without the certificate, the nearest
neighbours alone do not:"""),
    code("""wide = warping.mug_family()["wide"]
dense = warping.warp(source, wide, n_points=500, assignment="dense")
sparse = warping.warp(source, wide, n_points=500, assignment="sparse")
T = dense.T_source_to_target
aligned = (dense.source_points @ T[:3, :3].T + T[:3, 3], dense.source_normals @ T[:3, :3].T)
first_round = warping.assign(aligned, (dense.target_points, dense.target_normals),
                             method="sparse", certify=False)
print(f"dense:  cost {dense.assignment.cost:.4f} m, {len(dense.pairs)} pairs")
print(f"sparse: cost {sparse.assignment.cost:.4f} m, {len(sparse.pairs)} pairs, "
      f"{sparse.assignment.rounds} rounds, same pairs as dense: "
      f"{np.array_equal(dense.pairs, sparse.pairs)}")
print(f"nearest neighbours only (no certificate): cost {first_round.cost:.4f} m, "
      f"{len(first_round.unassigned_source)} source point(s) left to the dummy")"""),
    md("""### What the dummy points do

Every point left unassigned costs $L$, so a pair is always cheaper than two dummies: a point
goes to the dummy only when no compatible partner is left for it. One way that happens is
a **single-view scan** of the target, as a range camera sees it: only the surflets facing
the camera exist (here those whose normals point towards $+y$, `warping.facing`). The
source points facing away have no compatible partner, and the excess goes to the dummies
(grey below)."""),
    code("""points, normals = wide.sample_surface(800, seed=2)
seen = warping.facing(points, normals, [0.0, 1.0, 0.0], min_cos=0.2)
scan = warping.warp(source.sample_surface(800, seed=1), seen, n_points=800)
print(f"target scan: {len(seen[0])} of 800 surflets; {len(scan.pairs)} pairs, "
      f"{len(scan.unassigned_source)} source points unassigned")
wplots.correspondences(scan, max_lines=80)"""),
    md("""**An alternative (graspviz's, not the paper's).** With a *small* dummy cost, the dummy
also takes points whose partner would be far: every pair is then shorter than $2L$."""),
    code("""for L in (None, 0.01, 0.004):
    w = warping.warp(source, wide, n_points=500, dummy_cost=L)
    longest = np.linalg.norm(w.aligned(w.source_points[w.pairs[:, 0]])
                             - w.target_points[w.pairs[:, 1]], axis=1).max()
    label = "paper (L > every distance)" if L is None else f"L = {1000 * L:.0f} mm"
    print(f"{label:28s} {len(w.unassigned_source):4d} unassigned, longest pair "
          f"{1000 * longest:5.1f} mm")"""),
    md("""## Step 3: a continuous map

The paper interpolates the correspondences "to obtain a continuous (but possibly
non-smooth) mapping" and says no more. **graspviz's choice**: a *modified Shepard*
interpolation of the displacements over the 8 nearest correspondences (weights
$((R - d)/(R\\,d))^2$, $R$ the distance to the 9th): it passes through every
correspondence and does not jump where the nearest ones change. Before it, the displacements
are **smoothed** with a Gaussian 6.5 % of the target's size wide (11 mm for the source mug),
because the assignment's partners scatter:
with a cost that is the sum of *distances*, one long jump costs as much as many short shifts,
so the optimum is full of them. The test: a mug scaled by 1.1 about its centre of mass,
where the right answer for each contact is known (the scaled contact)."""),
    code("""scaled = objects.Mug(radius=0.044, height=0.1045, handle_radius=0.033,
                     handle_thickness=0.0132, wall=0.0055)
contacts = np.vstack([g.contacts for g in grasps.values()])
for smoothing in (None, 0.0):
    errors = []
    for seed in range(3):
        w = warping.warp(source, scaled, n_points=1000, seed=seed, smoothing=smoothing)
        errors.append(np.linalg.norm(w.map_contacts(contacts).points - 1.1 * contacts, axis=1))
    errors = 1000 * np.concatenate(errors)
    label = "smoothed (graspviz)" if smoothing is None else "raw correspondences"
    print(f"{label:20s} contact error: mean {errors.mean():4.1f} mm, max {errors.max():4.1f} mm")"""),
    md("""## The paper's Figure 4

Every source point coloured by one of its three coordinates (columns), on the source mug (top
row) and where the warp takes it on the target (bottom row): equal colours, corresponding
parts."""),
    code("""w = warping.warp(source, wide, n_points=1500)
wplots.figure4(w)"""),
    md("""## Play with it

The target mug's radius, height and handle size, and the number of points per shape, are
sliders (they act on release; a warp of 500 + 500 points takes a few tenths of a second),
and the handle can be round or square.
The source mug is on the left with the human-like hand at its reference grasp; each point is
in its Figure 4 colour and its partner on the target in the same colour, unassigned points
are grey, grey lines join a subset of the pairs, and the large spheres are the contacts (one
colour per finger). Switch the grasp type, or turn the normal constraint off and watch the
pairs cross the wall."""),
    code("""from graspviz.viz.lessons import WarpExplorer

explorer = WarpExplorer(grasp_type="hook")
explorer"""),
    md("""## Across the family

Every reference grasp warped onto every mug of the family (1000 points each): how far the
warped contacts are from the target's surface, and how many contacts that were on the
source's handle are on the target's handle (within 2 mm)."""),
    code("""print(f"{'target':14s} {'max gap (mm)':>12s}  handle contacts kept")
for name, mug in warping.mug_family().items():
    w = warping.warp(source, mug, n_points=1000)
    gap, kept, total = 0.0, 0, 0
    for g in grasps.values():
        c = w.map_contacts(g)
        gap = max(gap, np.abs(mug.signed_distance(c.points)).max())
        on = np.abs(mug.part_distances(c.points)[1]) < 0.002
        kept += int(np.sum(on & g.on_handle))
        total += int(g.on_handle.sum())
    print(f"{name:14s} {1000 * gap:12.4f}  {kept} of {total}")"""),
    md("""## Exercise: what the normal constraint does

The paper forbids pairs whose normals differ by more than 90°. Warp the source mug onto the
`"wide"` mug **without** it (`normal_constraint=False`, `n_points=500`, `seed=0`), and count
the correspondences whose normals differ by more than 90° (`w.pair_angles` holds the angle of
every pair, in radians). Which parts of the mug do they join? Then run the checker."""),
    code("""from graspviz.exercises import check_normal_constraint_exercise

my_count = None   # your number of pairs more than 90 degrees apart, without the constraint
check_normal_constraint_exercise(my_count)"""),
    md("""Once you have your answer: the angles of all pairs, with and without the constraint. The
mug's wall is 5 mm thick, so without normals the cheapest partner of a point on the outside
is often on the inside."""),
    code("""free = warping.warp(source, wide, n_points=500, seed=0, normal_constraint=False)
kept = warping.warp(source, wide, n_points=500, seed=0)
wplots.pair_angles({"with the constraint": kept, "without": free})"""),
    md("""## What to notice

* The alignment needs the handle: with the body alone every rotation about the axis fits,
  which is why the densest cluster of votes can be far off (see the table of step 1).
* The assignment is *one-to-one*: a bigger handle on the target must get partners from
  somewhere, and the sum of distances lets some points jump far. Smoothing the displacements
  keeps the contacts where they belong.
* Warped contacts are on the target's surface by construction (projected onto it, with its
  normals), and they are ready for the next step: the hand's goal estimation (Sec. II-D).
* Timings: `python benchmarks/bench_warping.py` measures the warp for 250 to 2000 points per
  shape, the dense and sparse assignments, and coherent point drift (`pycpd`) for
  comparison."""),
    md("""**Next:** [Lesson 05 · Movement primitives](05_dmps.ipynb) (seed 001 C) · back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/04_contact_warping.ipynb")
