"""Write notebooks/06_goal_estimation.ipynb (outputs stripped). Run: python tools/make_lesson06.py"""

import json
from pathlib import Path

from lesson_writer import code, md, write

#: The shipped `graspviz table1 --n 50` (tools/make_table1.py): the findings below are
#: formatted from it, never typed in.
TABLE = json.loads((Path(__file__).resolve().parents[1] / "graspviz" / "data"
                    / "table1.json").read_text())


def _findings(table: dict) -> str:
    controls = {name: {r["grasp_type"]: r for r in rows}
                for name, rows in table["controls"].items()}
    mm = 1000.0
    at = [r["grasp_type"].capitalize() for r in table["rows"] if r["at_or_below_paper"]]
    above = [r for r in table["rows"] if not r["at_or_below_paper"]]
    pen = mm * max(r["max_penetration_m"] for r in table["rows"])
    lines = [f"What the shipped table shows (n = {table['n_trials']}):", ""]
    lines.append(f"* **At or below the paper's value:** {', '.join(at) if at else 'none'}; "
                 f"the deepest penetration of any row is {pen:.2f} mm.")
    for r in table["rows"]:
        if r["max_penetration_m"] >= 2e-3:
            deep = sum(p >= 2e-3 for p in r["penetration_m"])
            lines.append(f"* **{r['grasp_type'].capitalize()}: not every grasp is valid.** In "
                         f"{deep} of {table['n_trials']} trials a link ends 2 mm or more inside "
                         f"the mug or another finger (at most "
                         f"{mm * r['max_penetration_m']:.1f} mm): the penalty is not a "
                         f"constraint, and those fits end in a local minimum.")
    for r in above:
        t = r["grasp_type"]
        own = mm * controls["no warp"][t]["mean_m"]
        free = mm * controls["all joints"][t]["mean_m"]
        ours, paper = mm * r["mean_m"], mm * r["paper_m"]
        text = f"* **{t.capitalize()} stays above the paper's** ({ours:.1f} mm against {paper:.1f}). "
        if own >= 0.8 * ours:
            text += (f"Without any warp, on the source mug's own contacts, its grasp space "
                     f"already leaves {own:.1f} mm: the error is not made by the warp. ")
        else:
            text += (f"On the source mug's own contacts its grasp space leaves {own:.1f} mm: "
                     f"most of the error comes with the warp. ")
        free_pen = mm * controls["all joints"][t]["max_penetration_m"]
        if free <= 0.5 * ours:
            text += (f"With every joint free the hand gets to {free:.1f} mm of the same "
                     f"contacts (its deepest penetration there {free_pen:.1f} mm): the hand's "
                     f"size is not the limit, the grasp space is (the next cell measures "
                     f"whether its latent range or its synergies).")
        else:
            text += (f"With every joint free the hand still leaves {free:.1f} mm: the hand "
                     f"itself (its size, its thickness) is part of the limit.")
        lines.append(text)
    return "\n".join(lines)


TABLE1_FINDINGS = _findings(TABLE)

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
fingertips after grasping. The reference grasps are **synthetic** demonstrations on the source
mug, made by the same generator as the grasp spaces' data (lesson 04).

**Choices to know about.** The fingertips after grasping are measured after the whole reach
and grasp of lesson 05 (`graspviz.dmp.reach_and_grasp`): a Panda arm with the Allegro hand,
the wrist's DMPs ending at the estimated palm pose, the latent DMPs at the estimated
$\\mathbf{g}$, the arm following by differential inverse kinematics, measured at the grasp
before the lift. Where the arm stands is graspviz's choice: its base 0.5 m from the wrist
goal, on the first of four sides from which it reaches it
(`graspviz.experiments.after_grasp_fingertips`)."""),
    md("""## Fingers have thickness: a collision penalty (graspviz's choice)

Eq. 8 knows only fingertip *points*. The Allegro hand's links are 19.6 mm thick, and its
fingertip frame lies on the link's axis, so a fingertip frame placed exactly on a contact puts
the pad half a link (9.8 mm) inside the mug, and nothing stops two fingertips from meeting
inside each other. graspviz therefore gives the estimation the target mug
(`estimate_goal(..., obstacle=mug)`, `graspviz.goal.collisions`):

* each link is a **capsule** (the segment between two joint centres, the link's thickness as
  its diameter), sampled at 5 points;
* a **penalty**, not a hard constraint: one extra residual row per sample point, its depth
  inside the mug (signed distance) or inside another finger's capsule, weighted by a
  precision of $(1\\,\\text{mm})^{-2}$, 100 times a fingertip's; the same damped least squares
  (Eq. 8) then trades a fingertip's distance against penetration;
* a penalty can settle in a minimum with a link deep in the mug: when every start ends with a
  link more than 1 mm inside (`penetration`, 25 points per link), graspviz runs the starts
  again with the penalty 10, then 100 times more precise, and keeps the first fit within
  1 mm (graspviz's choice, `graspviz.goal.collisions.DEFAULT_PENETRATION_LIMIT`);
* each fingertip is aimed **half a link out** along the mug's normal at its contact, where its
  pad touches the contact; Table I's distance is measured to that point.

Below, one target, the tripod, with and without the mug as an obstacle:"""),
    code("""from graspviz.experiments import random_target_mugs
from graspviz.goal.collisions import penetration
from graspviz.warping import SOURCE_MUG, reference_grasps, warp

target = random_target_mugs(1, seed=0)[0]
w = warp(SOURCE_MUG, target, n_points=500, seed=0)
tri_contacts, tri_fingers = contacts_for_hand(hand, w.map_contacts(reference_grasps("tripod")))
tri_space = grasp_space("tripod", "allegro")
for obstacle in (None, target):
    goal = estimate_goal(hand, tri_space, tri_contacts, fingers=tri_fingers, obstacle=obstacle)
    pen = penetration(hand, goal.q, goal.T_hand_to_world, target)
    print(f"obstacle {'the mug' if obstacle is not None else 'none':8s}: mean distance "
          f"{1000 * goal.mean_error:5.1f} mm, deepest link in the mug {1000 * pen['object']:5.1f} mm, "
          f"between fingers {1000 * pen['fingers']:5.1f} mm")"""),
    md("""## The measured table, with two controls

`graspviz table1 --n 50 --no-rollout` (seed 0) takes many minutes, so its output is shipped
(`graspviz.experiments.shipped_table1()`, written by `tools/make_table1.py`; a test checks its
first trial and its controls against a fresh run of the same command). It measures the **goal
postures' fingertips** (`--no-rollout`: where the DMPs end if the arm tracks the wrist
exactly); `graspviz table1` without the flag runs the Panda's reach and grasp for every goal
as well, which takes over an hour for 50 targets. Beside each row, two **controls**, also
goal postures: **no warp**, the fit to the source mug's own
reference contacts (what the grasp space and the hand cost without any transfer), and **all
joints**, the same warped contacts with every joint free within its limits (what the hand's
reach costs without a grasp space), with the same collision penalty and started from the
grasp space's goal: it can only lower the objective it shares with that fit, so in every
trial it ends at or below it (a test checks it). And the deepest **penetration** of any link
into the mug or another finger."""),
    code("""from graspviz.experiments import shipped_table1, PAPER_TABLE1

data = shipped_table1()
controls = {name: {r["grasp_type"]: r for r in rows} for name, rows in data["controls"].items()}
print(f"n = {data['n_trials']} targets, seed {data['seed']}; {data['end_posture']}; mm")
print(f"{'grasp space':12s} {'paper':>6s} {'ours':>6s} {'std':>5s} {'no warp':>8s} "
      f"{'all joints':>10s} {'penetration':>11s}")
for r in data["rows"]:
    t = r["grasp_type"]
    print(f"{t:12s} {1000 * r['paper_m']:6.1f} {1000 * r['mean_m']:6.1f} {1000 * r['std_m']:5.1f} "
          f"{1000 * controls['no warp'][t]['mean_m']:8.1f} "
          f"{1000 * controls['all joints'][t]['mean_m']:10.1f} "
          f"{1000 * r['max_penetration_m']:11.2f}")
for note in data["notes"]:
    print("note:", note)"""),
    md(TABLE1_FINDINGS),
    code("""# the latent range or the synergies? the rows above the paper in their space without the
# latent range (variant "unbounded"), goal postures, 3 targets (about a minute)
above = [r["grasp_type"] for r in data["rows"] if not r["at_or_below_paper"]]
if above:
    from graspviz.experiments import fingertip_error_table
    small = {v: fingertip_error_table(n=3, seed=0, grasp_types=above, variant=v, rollout=False,
                                      controls=False) for v in ("grasp", "unbounded")}
    for t in above:
        print(f"{t:12s} in its space {1000 * small['grasp'].rows[t].mean:5.1f} mm, without the "
              f"latent range {1000 * small['unbounded'].rows[t].mean:5.1f} mm (goal postures, n = 3)")
else:
    print("every row is at or below the paper's value")"""),
    md("""Per finger, the error is not shared evenly:"""),
    code("""for r in data["rows"]:
    per = ", ".join(f"{f} {1000 * v:.1f}" for f, v in r["per_finger_mean_m"].items())
    print(f"{r['grasp_type']:12s} {per} (mm)")"""),
    md("""## How long it takes

The paper: "about one to five seconds" per estimation. Below: the median CPU time per
estimation in the shipped table (the machine that made it may have been shared), and the
ratio. With the mug as an obstacle every iteration also evaluates the penalty rows, and
on warped contacts the estimation runs up to 100 iterations from up to four starts, because
the error rarely falls below the 1 mm that stops the restarts.
`python benchmarks/bench_goal.py` prints timings of the estimation alone."""),
    code("""for r in data["rows"]:
    cpu = r["median_cpu_seconds"]
    print(f"{r['grasp_type']:12s} {cpu:6.2f} s CPU per estimation: {1 / cpu:5.1f} to {5 / cpu:5.1f} "
          f"times faster than the paper's 1-5 s")"""),
    md("""## What to notice

* Eq. 8 is damped least squares with weights: $\\mathbf{C}$ says how much each contact matters,
  $\\mathbf{W}$ how far one step may go. With 12 task variables and 11 unknowns the best
  $\\mathbf{y}$ generally leaves an error; when the contacts come from the same hand and space,
  it is zero and Eq. 8 finds it from a downward start in a dozen iterations.
* The grasp space is a constraint as much as a simplification: it makes the goal a posture
  of the grasp type. The controls of Table I separate what it costs from what the warp and
  the hand cost.
* Fingers have thickness: a fingertip point on a contact is a pad inside the object. The
  collision penalty keeps the links out at the price of a few millimetres of distance.
* Next: the goal's wrist pose and latent coordinates are the goals of the latent-space DMPs
  (lesson 05) that move arm and hand together. Then seed 002 plans grasps from an object's
  shape: [Lesson 07 · Medial spheres](07_medial_spheres.ipynb)."""),
    md("""Back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/06_goal_estimation.ipynb")
