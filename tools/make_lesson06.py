"""Write notebooks/06_goal_estimation.ipynb (outputs stripped). Run: python tools/make_lesson06.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 06 · Goal estimation: where the wrist and the fingers must end (seed 001, Sec. II-D)

**The question.** Lesson 04 carried a human grasp's contacts from a known mug onto a new
one. The robot must now *reach* them: at the end of the reach-and-grasp movement every
fingertip should sit on its warped contact. Seed 001 (Ben Amor et al.) turns that into the
**goal** of its latent-space DMPs (lesson 05): the wrist pose and the posture in the grasp
space, estimated by an inverse kinematics with **more task variables than unknowns**, and it
reports in its Table I how close the fingertips get."""),
    md("""## The model

The unknowns are $\\mathbf{y} = [\\mathbf{v}, \\mathbf{g}]$: six *virtual joints*
$\\mathbf{v}$ (three translations, three rotations) that place the wrist, $\\mathbf{T}(\\mathbf{v})$,
and the latent coordinates $\\mathbf{g}$ of a grasp space (lesson 03), $\\mathbf{q} =
\\mathbf{m} + \\mathbf{K}\\mathbf{g}$. The fingertips in the world are

$$\\phi_W(\\mathbf{y}) = \\mathbf{T}(\\mathbf{v})\\,\\phi_H(\\mathbf{m} + \\mathbf{K}\\mathbf{g}).$$

With four fingers (the Allegro hand: thumb, index, middle, ring) that is $4 \\times 3 = 12$
task variables for $6 + 5 = 11$ unknowns: **over-constrained**. In general no $\\mathbf{y}$
puts every fingertip exactly on its contact, so the estimation minimises a weighted squared
distance instead of solving equations.

The code is `graspviz.goal`: `kinematics` ($\\phi_W$, its Jacobian, the step on SE(3)),
`fingers` (which fingertip goes to which contact), `start` (the hand pointing downwards) and
`estimate` (`estimate_goal`, Eq. 8)."""),
    code("""%matplotlib inline
import time
import numpy as np
from graspviz.robots import load_hand
from graspviz.synergies import grasp_space
from graspviz.goal import LatentHand, estimate_goal, downward_start, contacts_for_hand
from graspviz.plots import goal as gplots

hand = load_hand("allegro")
space = grasp_space("multi", "allegro")
lh = LatentHand(hand, space, range(4))
print(hand.finger_names, "->", lh.n_tasks, "task variables,", lh.n_unknowns, "unknowns")"""),
    md("""## The Jacobian from Pinocchio

For the wrist, graspviz stores $\\mathbf{v}$ as the palm origin and a rotation vector and
applies a step $\\Delta\\mathbf{v} = (\\boldsymbol{\\nu}, \\boldsymbol{\\omega})$ **on the
manifold**, $\\mathbf{T} \\leftarrow \\mathbf{T}\\exp(\\boldsymbol{\\nu}, \\boldsymbol{\\omega})$
(`pin.exp6`): no Euler angles, no wrapping. For a fingertip at $\\mathbf{p}$ (palm frame)

$$\\frac{\\partial \\phi}{\\partial(\\boldsymbol{\\nu}, \\boldsymbol{\\omega})} =
[\\mathbf{R},\\; -\\mathbf{R}[\\mathbf{p}]_\\times], \\qquad
\\frac{\\partial \\phi}{\\partial \\mathbf{g}} = \\mathbf{R}\\,\\mathbf{J}_q\\,\\mathbf{K},$$

the paper's $\\mathbf{J}_l = \\mathbf{J}_q\\mathbf{K}$ with $\\mathbf{J}_q$ Pinocchio's frame
Jacobian of the fingertip. The tests check it against central differences to $10^{-6}$; here
once more:"""),
    code("""rng = np.random.default_rng(0)
y = np.concatenate([[0.4, 0.0, 0.2], [2.0, 0.5, -0.3], rng.uniform(space.latent_lower, space.latent_upper)])
_, J = lh.fingertips_and_jacobian(y)
J_fd = np.zeros_like(J)
for i in range(lh.n_unknowns):
    e = np.zeros(lh.n_unknowns); e[i] = 1e-6
    J_fd[:, i] = (lh.fingertips(lh.integrate(y, e)) - lh.fingertips(lh.integrate(y, -e))).ravel() / 2e-6
print(f"J {J.shape}, largest difference to finite differences: {np.abs(J - J_fd).max():.1e}")"""),
    md("""## Eq. 8, and how graspviz reads it

Starting from a hand pointing downwards, the paper repeats

$$\\Delta \\mathbf{y}_k = (\\mathbf{J}^T \\mathbf{C} \\mathbf{J} + \\mathbf{W})^{-1}
\\mathbf{J}^T \\mathbf{C}\\,(\\mathbf{x}_C - \\phi_W(\\mathbf{y}_k)) \\qquad (8)$$

until convergence: a *left* pseudo-inverse, because there are more rows than columns. The
paper leaves several things open; **each of the following is graspviz's choice**:

* **C is a precision.** Eq. 7 weights the squared error with $\\mathbf{C}^{-1}$ and calls $\\mathbf{C}$
  an inverse precision, but Eq. 8 weights with $\\mathbf{C}$. For Eq. 8 to be the Gauss-Newton
  step of Eq. 7 the two must be inverses; graspviz weights Eq. 8 by **precisions** (1/m²,
  default $10^4$, a 1 cm standard deviation). The exercise below shows what $\\mathbf{C}^{-1}$
  would give.
* **W damps the step** (Levenberg-Marquardt). Eq. 7's $+\\mathbf{y}^T\\mathbf{W}\\mathbf{y}$ (a pull
  towards $\\mathbf{y} = 0$, with the wrong sign for a maximisation) is not used. Default
  $\\mathbf{W} = \\mathbf{I}$.
* **Adaptive damping.** With a fixed $\\mathbf{W}$, the first steps from a start 10-20 cm away
  often overshoot. graspviz scales $\\mathbf{W}$ by a factor that grows when a step does not
  lower $\\mathbf{r}^T\\mathbf{C}\\mathbf{r}$ (the step is retried) and shrinks when it does
  (`adaptive=False` gives the paper's fixed $\\mathbf{W}$; compared below).
* **The start**: the grasp space's mean posture, the palm's distal axis along $-z$, the palm
  turned so that the thumb starts on its contact's side, the fingertips' centroid at the
  contacts' centroid (the palm above them). If the mean error stays above 1 mm, up to three
  more downward starts turned by 180°, 90° and -90° about the vertical; the best is kept.
* **Limits.** Latent coordinates stay inside the grasp space's range (the fitted data's range
  widened by 10 %): each iterate is projected into it, and a coordinate at a bound that the
  step pushes further out is held there. Joint limits: $\\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\mathbf{g}$
  is **clipped** into them (what the hand can do) and a clipped joint has no column in the
  Jacobian; the result lists the clipped joints.
* **Which fingertip goes to which contact**: by finger name. The warped contacts come from the
  *human-like* hand's reference grasps (five fingers, four for the tripod); the thumb's contact
  goes to the Allegro thumb, the index's to the index, and so on; the little finger's contact
  is dropped (the Allegro hand has none).
* **Convergence** means the step became small ($10^{-7}$), not that the contacts were reached:
  read `mean_error`."""),
    md("""## A known goal, recovered

A **synthetic** test (seeded): pick a wrist pose (the downward hand turned by a random yaw
and tilted up to horizontal) and a latent vector of the grasp space (normal with the space's
variances, inside its range), put the contacts where that hand's fingertips are, and
estimate the goal from the contacts alone. The unit tests ask for a mean error below 0.5 mm
in at least 95 of 100 such cases; here 50 per grasp space, with graspviz's adaptive damping
and restarts, and with the paper's fixed $\\mathbf{W} = \\mathbf{I}$ from the one downward
start."""),
    code("""from scipy.spatial.transform import Rotation

def known_goal(space, seed):
    rng = np.random.default_rng(seed)
    g = np.clip(rng.normal(size=space.n_components) * np.sqrt(space.explained_variance),
                space.latent_lower, space.latent_upper)
    lh = LatentHand(hand, space, range(4))
    R0 = Rotation.from_rotvec(downward_start(lh, np.zeros((4, 3)))[3:6])
    yaw = Rotation.from_rotvec([0, 0, rng.uniform(-np.pi, np.pi)])
    axis = rng.normal(size=3); axis[2] = 0
    tilt = Rotation.from_rotvec(axis / np.linalg.norm(axis) * rng.uniform(0, np.pi / 2))
    y = np.concatenate([rng.uniform(-0.3, 0.3, 3), (tilt * yaw * R0).as_rotvec(), g])
    return lh.fingertips(y)

print(f"{'grasp space':12s} {'adaptive W':>22s} {'fixed W (paper), 1 start':>26s}")
for t in ("multi", "tripod", "surrounding", "lateral"):
    s = grasp_space(t, "allegro")
    ours, fixed, ms = [], [], []
    for seed in range(50):
        c = known_goal(s, seed)
        t0 = time.process_time()
        ours.append(estimate_goal(hand, s, c).mean_error)
        ms.append(1000 * (time.process_time() - t0))
        fixed.append(estimate_goal(hand, s, c, adaptive=False, restarts=0).mean_error)
    print(f"{t:12s} {np.mean(np.array(ours) < 5e-4):8.0%} below 0.5 mm ({np.median(ms):.1f} ms CPU)"
          f" {np.mean(np.array(fixed) < 5e-4):12.0%} below 0.5 mm")"""),
    md("""## Convergence: what W does

One synthetic case, the paper's fixed damping at three values of $\\mathbf{W}$, and graspviz's
adaptive damping. A small $\\mathbf{W}$ takes full Gauss-Newton steps (fast near the goal, but
far from it a step can overshoot); a large one takes short, safe steps and needs many of them."""),
    code("""contacts = known_goal(space, 3)
runs = {f"fixed W = {w:g}": estimate_goal(hand, space, contacts, weights=w, adaptive=False,
                                          restarts=0)
        for w in (0.01, 1.0, 100.0)}
runs["adaptive, W = 1"] = estimate_goal(hand, space, contacts, restarts=0)
for label, r in runs.items():
    print(f"{label:18s} {r!r}")
gplots.convergence(runs)"""),
    md("""## Exercise: one step of Eq. 8

`eq8_case()` gives the Jacobian `J` (12 × 11), the precisions `c` (12,), the damping `w`
(11,) and the error `e` $= \\mathbf{x}_C - \\phi_W(\\mathbf{y}_0)$ (12,) at the downward start of
a synthetic case. Compute the step $\\Delta\\mathbf{y} = (\\mathbf{J}^T\\mathbf{C}\\mathbf{J} +
\\mathbf{W})^{-1}\\mathbf{J}^T\\mathbf{C}\\,\\mathbf{e}$ with $\\mathbf{C} = \\mathrm{diag}(c)$,
$\\mathbf{W} = \\mathrm{diag}(w)$, and check it. (The checker also recognises the step with
$\\mathbf{C}^{-1}$ instead of $\\mathbf{C}$, without $\\mathbf{W}$, and with the wrong sign.)"""),
    code("""from graspviz.exercises import check_eq8_step, eq8_case

case = eq8_case()
J, c, w, e = case["J"], case["c"], case["w"], case["e"]
my_step = None   # your (11,) step
check_eq8_step(my_step)"""),
    md("""## The damping and the precisions, live

The panel warps a reference grasp onto the default mug (lesson 04's stage), then runs the
`goal` stage. Sliders: the damping $\\mathbf{W}$ (one value for every unknown) and one
precision per finger's contact; a switch between graspviz's adaptive damping and the paper's
fixed $\\mathbf{W}$; the grasp type. The 3-D view shows the contacts, the hand at the goal, each
fingertip's path over the iterations, the distance of each fingertip to its contact in red,
and plays the iterations as an animation. The plot keeps the last four runs, so you can
compare. Try a precision of $10^2$ on the thumb: its contact counts less and its error grows."""),
    code("""from graspviz.viz.lessons import GoalExplorer

explorer = GoalExplorer(grasp_type="multi")
explorer"""),
    md("""## Table I on our robot

The paper moved the target and measured, after the reach-and-grasp, the mean distance between
the warped contacts and the fingertips, per grasp space: Multi 7 mm, Tripod 13, Surrounding
15.7, Lateral 14. `graspviz.experiments.fingertip_error_table` repeats it with **synthetic
targets** (`graspviz.experiments.random_target_mugs`, seeded: sizes across the mug family,
upright on the table at random positions and yaws): one warp per target from the reference
grasps' mug, then per grasp type the contacts, the goal in that type's grasp space, and the
fingertips after grasping.

**Choices to know about.** The fingertips after grasping are measured after the whole reach
and grasp of lesson 05 (`graspviz.dmp.reach_and_grasp`): a Panda arm with the Allegro hand,
the wrist's DMPs ending at the estimated palm pose, the latent DMPs at the estimated
$\\mathbf{g}$, the arm following by differential inverse kinematics, measured at the grasp
before the lift. Where the arm stands is graspviz's choice: its base 0.5 m from the wrist
goal, on the first of four sides from which it reaches it
(`graspviz.experiments.after_grasp_fingertips`). `rollout=False` measures the goal posture
instead; the two differ only by the arm's tracking error.

Here 20 targets (about half a minute); `graspviz table1` runs 50:"""),
    code("""from graspviz.experiments import fingertip_error_table, PAPER_TABLE1

table = fingertip_error_table(n=20, seed=0)
print(table.format())"""),
    md("""With 50 targets (`graspviz table1`, seed 0) we measured: Multi **8.5 mm** (std 1.4),
Tripod **27.8** (2.1), Surrounding **13.3** (1.8), Lateral **25.2** (2.8), beside the paper's
7, 13, 15.7 and 14. **Only Surrounding is at or below the paper's value.** Why the others are
above it is measurable: estimate the same goals in less constrained spaces,
`variant="unbounded"` (the same $\\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\mathbf{g}$ without the
latent range) and `variant="joints"` (every joint free within its limits):"""),
    code("""unbounded = fingertip_error_table(n=10, seed=0, variant="unbounded")
joints = fingertip_error_table(n=10, seed=0, variant="joints")
print(f"{'grasp space':12s} {'paper':>7s} {'ours':>7s} {'no range':>9s} {'all joints':>11s}   (mm)")
for t, row in table.rows.items():
    print(f"{t:12s} {1000 * row.paper:7.1f} {1000 * row.mean:7.1f} "
          f"{1000 * unbounded.rows[t].mean:9.1f} {1000 * joints.rows[t].mean:11.2f}")
gplots.table1(table, {"no latent range (n=10)": unbounded})"""),
    md("""What this shows (the tests in `tests/experiments/test_experiments_table1.py` check it on a smaller
sample):

* **The Allegro hand can reach every warped contact**: with every joint free the error is
  essentially zero. So neither the solver nor the hand's size is the limit.
* **The grasp space's latent range is.** Our grasp spaces are fitted on **synthetic**
  demonstrations (`graspviz.demos`, lesson 03) mapped to the Allegro hand, and their range is
  what those demonstrations did, plus 10 %. The contacts come from the *human-like* hand's
  reference grasps, whose spacing the Allegro hand matches only with postures outside that
  range. Without the range (10 targets) Lateral drops below the paper's value (4.2 mm) and
  Tripod comes close to it (14.0 mm); Surrounding is below it either way (1.0 mm).
* **Multi is different**: 1.2 times the paper's value, and without the range it gains
  little (7.4 mm against 8.5), so its latent range is not what holds it back. Our guess,
  not measured: five synergies pooled over every type cannot match each type's contacts
  exactly.
* Keeping $\\mathbf{g}$ in the range is the point of a grasp space (a posture of that grasp
  type, not any posture): the paper says as much, "we constrained the space of possible
  solutions to a specific grasp type". With human demonstrations and a hand closer to the
  human one, the range would cover more of the contacts: the human-like hand itself gets a
  few millimetres in the Surrounding space (`Controller(object="mug", estimate_goal=True)`
  with its default hand).

Per finger, the error is not shared evenly:"""),
    code("""gplots.finger_errors(table)"""),
    md("""## How long it takes

The paper: "about one to five seconds" per estimation. Below: the median CPU time per
estimation in the table above, and the ratio. On contacts a hand can reach exactly (the
synthetic cases above) an estimation takes a few milliseconds; on the warped contacts it runs
up to 100 iterations from up to four starts, because the error never falls below the 1 mm that
stops the restarts. `python benchmarks/bench_goal.py` prints both, wall-clock and CPU time
(the machine may be shared)."""),
    code("""for t, row in table.rows.items():
    cpu = np.median(row.cpu_seconds)
    print(f"{t:12s} {1000 * cpu:7.1f} ms CPU per estimation: {1 / cpu:5.0f} to {5 / cpu:5.0f} "
          f"times faster than the paper's 1-5 s")"""),
    md("""## What to notice

* Eq. 8 is damped least squares with weights: $\\mathbf{C}$ says how much each contact matters,
  $\\mathbf{W}$ how far one step may go. With 12 task variables and 11 unknowns the best
  $\\mathbf{y}$ generally leaves an error; when the contacts come from the same hand and space,
  it is zero and Eq. 8 finds it from a downward start in a dozen iterations.
* The grasp space is a constraint as much as a simplification: it makes the goal a posture
  of the grasp type, and it is what keeps our Tripod and Lateral errors above the paper's.
* Next: the goal's wrist pose and latent coordinates are the goals of the latent-space DMPs
  (lesson 05) that move arm and hand together. Then seed 002 plans grasps from an object's
  shape: [Lesson 07 · Medial spheres](07_medial_spheres.ipynb)."""),
    md("""Back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/06_goal_estimation.ipynb")
