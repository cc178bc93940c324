"""Write notebooks/02_preshaping.ipynb (outputs stripped). Run: python tools/make_lesson02.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 02 · Preshaping a power grasp (seed 000)

**The question.** A hand is about to close around a bottle. *Where* along the bottle should
it go, and how tilted should the bottle sit in the palm, so that the fingers wrap it well?
Seed 000 (*A bio-inspired optimal grasp*, IDMME 2010) answers with a rule borrowed from
studies of human grasping, and turns it into an optimisation a robot hand can run."""),
    md("""## The human-study idea

Studies of people grasping cylinders with a *diagonal volar power grasp* (palm against the
object, the object running diagonally across it) found that the posture people choose is
the one that brings the hand's joints closest to the object: the sum of the distances from
the finger joints to the object's centre of rotation, its axis, is minimal. Contact points
also follow the object's centre of mass, so the hand slides until its middle finger sits at
the object's mid-height.

The paper keeps the palm on the cylinder, puts the CMC (the root of the palm) at the height
of the object's centre of mass and lets only two numbers vary: `x`, how far the hand slides
along its own length, and `α`, the inclination of the object's axis in the palm. For each
`(x, α)` the fingers wrap the object joint by joint, MCP then PIP then DIP, each link
turning until it touches the surface or its joint reaches its 90° limit. MATLAB's
`fminsearch` (Nelder-Mead) then minimises

$$ f(x, \\alpha) = \\sum_{i=1}^{4} \\sum_{j=1}^{3} \\operatorname{dist}^i_j(x, \\alpha), $$

where $\\operatorname{dist}^i_j$ is the distance from joint $j$ (MCP, PIP, DIP) of finger $i$
(index to little) to the cylinder's axis."""),
    md("""## Two readings of garbled equations

The paper's Eqs. 2-7 came out of the PDF garbled, so graspviz offers two readings of them,
as a `model=` argument of the same functions (`graspviz.preshape.models` reads them
equation by equation):

| | `model="exact"` (graspviz's geometry) | `model="paper"` (the printed terms) |
|---|---|---|
| MCPs (Eq. 5) | where the hand file puts them: all at `x = a0` | each CMC-MCP link `a0` long (a fan) |
| palm, links (Eqs. 2-4) | joint centres `r + t/2` from the axis (capsules of diameter `t`) | `r_ogg + t_j`, as printed: `r + t` |
| per-finger shift (Eq. 5) | from the geometry | `(x_MCP,4 − x_MCP,i) + (y_MCP,4 − y_MCP,i) tan α`, as printed |
| tilted axis (Eqs. 6-7) | every finger plane crosses the axis obliquely: links foreshortened by `cos(α − inclination)` | fingers wrap in the plane perpendicular to the axis: only an inclined finger is projected |

Two choices graspviz makes of its own, whichever reading:

* Table 1 prints the distal phalanx as **25 mm** thick, as thick as the palm and three times
  the medial phalanx. We **assume** a typo and use **7 mm**, a value that continues the
  printed decrease 10 → 7.5 mm; no source gives it. Tick the box in the explorer below to
  see what the printed value gives.
* Nelder-Mead finds one minimum from one start, and Eq. 1 has two (below). graspviz starts
  it in each half of `α` from a coarse grid of seeds and returns the lower minimum, with
  every minimum in `result.minima`; `optimize_power_grasp(x0=...)` runs one `fminsearch`
  from `x0`, as the paper did."""),
    code("""%matplotlib inline
import math
import numpy as np
from graspviz import preshape
from graspviz.plots import preshape as plots
from graspviz.viz.lessons import PreshapeExplorer

def show(result):
    for k, m in enumerate(result.minima):
        loose = [f for f, ok in zip(preshape.FINGER_NAMES, m.wrapped) if not ok]
        print(f"{'lower' if k == 0 else 'other'} minimum: x = {1000 * m.x:6.2f} mm, "
              f"alpha = {math.degrees(m.alpha):6.2f} deg, f = {m.objective:.6f} m"
              f"{'  ON A BOUND/KINK' if m.on_bound else ''}"
              f"{'  not wrapped: ' + ', '.join(loose) if loose else ''}\\n    {m.grasp}")

result = preshape.optimize_power_grasp(radius=0.0255)   # Table 1's cylinder, exact reading
show(result)
print(f"{result.n_evaluations} evaluations")"""),
    md("""## Both minima, and which one is human

Eq. 1 has two basins, nearly mirror images: `α < 0` and `α > 0`. Look at the two lines
above: at Table 1's radius the **lower** minimum is the one with `α > 0`, about 0.05 %
below the other. An optimiser started once, as `fminsearch` was in the paper, finds
whichever basin its start lies in; graspviz used to start at `α = −22.5°` and return the
higher one.

Which one is the human grasp? In the diagonal volar grasp of a right hand the object runs
from the hypothenar (the heel of the palm on the little finger's side) to the base of the
index finger. In the paper's frame (`x` along the fingers, `y` towards the little finger)
the axis points along `(sin α, cos α)`: with `α < 0` its little-finger end lies towards the
heel. So **the human grasp is the `α < 0` minimum, the higher one**: Eq. 1 alone prefers its
mirror image by a hair (it has no thumb in it: the paper does not optimise the thumb).
`result.human_diagonal_minimum` picks the human one out."""),
    code("""human = result.human_diagonal_minimum
print(f"human diagonal: x = {1000 * human.x:.2f} mm, alpha = {math.degrees(human.alpha):.2f} deg, "
      f"{100 * (human.objective / result.objective - 1):.3f} % above the lower minimum")"""),
    md("""## No bound on `α`

graspviz used to keep `|α| ≤ 45°`, on the claim that Eq. 1 keeps falling as the fingers
turn along the axis. That claim is false: below, the best value over `x` at each `α`, in
both readings. In the exact reading it rises again towards ±90°, and at small radii the
minima lie beyond 45°, near ±55°, where the bound used to cut them off. So graspviz now
searches the whole range short of an axis along the fingers (`|α| ≤ 89.5°`). A bound can
still be asked for (`alpha_max=`); a minimum that lies on it, or on a *kink* (a corner of
the landscape, where a joint switches between touching the object and its flexion limit),
says so in `on_bound` and `bound_reason`, and is never a plain optimum."""),
    code("""from matplotlib.figure import Figure

fig = Figure(figsize=(12, 4), layout="constrained")
plots.alpha_profile(0.0255, ax=fig.add_subplot(1, 2, 1))
plots.alpha_profile(0.020, ax=fig.add_subplot(1, 2, 2))
fig"""),
    code("""bounded = preshape.optimize_power_grasp(0.020, alpha_max=preshape.ALPHA_MAX)
print("20 mm, bounded to 45 deg:")
show(bounded)
print("    reason:", bounded.bound_reason[:95], "...")
print("20 mm, no bound:")
show(preshape.optimize_power_grasp(0.020))"""),
    md("""## The two readings side by side

Both minima of each reading over a range of radii (the same numbers as the landscape below;
graspviz's tests check every minimum against a fine grid of its half of `α`, from 10 to
60 mm in both readings, within 0.01 %):"""),
    code("""for model in preshape.MODELS:
    print(f"--- {model} reading")
    for radius in (0.015, 0.020, 0.0255, 0.035, 0.045):
        print(f"r = {1000 * radius:.1f} mm")
        try:
            show(preshape.optimize_power_grasp(radius, model=model))
        except preshape.CannotWrapError as exc:  # the paper reading's fingers reach less far
            print("    CannotWrapError:", exc)"""),
    code("""paper = preshape.optimize_power_grasp(0.0255, model="paper")
fig = Figure(figsize=(13, 4.5), layout="constrained")
plots.landscape(result, ax=fig.add_subplot(1, 2, 1))
plots.landscape(paper, ax=fig.add_subplot(1, 2, 2))
fig"""),
    md("""### Where the diagonal `α` comes from in each reading

**Exact reading.** Tilting the axis does two things. Seen along the axis, every finger is
foreshortened (Eq. 6: its links project with `cos α`), so a finger whose MCP stays over the
axis curls closer round it and its joints come nearer. And the MCPs, side by side across the
palm, are staggered along the axis (Eq. 5), so the outer fingers meet it further from their
MCPs. The table below holds the hand at `x = 20 mm`, the middle finger's MCP over the axis:
the middle finger's share of Eq. 1 falls as `α` grows, the little finger's rises. The
optimum `α` is where the two balance."""),
    code("""for model in preshape.MODELS:
    print(f"--- {model} reading, x = 20 mm: each finger's MCP+PIP+DIP distances (mm)")
    for deg in (0, 15, 33.6, 55):
        w = preshape.wrap_hand(0.020, math.radians(deg), 0.0255, model=model)
        share = 1000 * w.distances[:, :3].sum(axis=1)
        print(f"alpha = {deg:5.1f} deg: index {share[0]:.1f}, middle {share[1]:.1f}, "
              f"ring {share[2]:.1f}, little {share[3]:.1f}; f = {share.sum():.1f}")"""),
    md("""**Paper reading.** There `α` only shifts the fingers along the axis (Eq. 5's `tan α`);
the fingers are not foreshortened, so the middle finger's share above does not change with
`α`. The best tilt is the one that makes the four fingers' offsets most nearly equal, which
for the fan of MCPs is **`α = +5.1°`, at every radius we tried**: the paper reading gives no
diagonal grasp, only a nearly transverse one, fingers across the axis, and no mirror basin.
It is Eq. 5's `x` term that moves it off `α = 0`: with every MCP at the same `x`, equal
offsets would need `(y_MCP,4 − y_MCP,i) tan α` equal for all fingers, i.e. `α = 0`. The
paper's Figure 3 (not preserved in our copy) cannot tell us which reading it drew."""),
    md("""## Play with it

Each slider reruns the search over both basins (a few hundred evaluations of Eq. 1;
`benchmarks/bench_preshape.py` times it). The radius is limited to 10-60 mm; a cylinder
the hand cannot wrap is reported as such, with the largest radius that wraps, and nothing
else is drawn then. The summary lists both minima and flags any that lies on a kink and
any finger that does not wrap. The view along the axis draws each link with its thickness
(shaded): a link that touches the cylinder touches the circle. At small radii joints
reach their 90° limit before their link touches (a hollow square marks each such joint), so
those links stay off the circle: try 10 mm, where the index finger's MCP and PIP both stop
at their limit and only its distal link touches.

Your browser draws the two panels from the result's numbers (joint positions in mm, the
cylinder, `x`, `α`: under 4 kB per move, not a rendered picture); the 3-D panel is a fixed
parallel projection (azimuth −60°, elevation 30°), so lengths along the line of sight look
shorter than they are. `graspviz.viz.lessons.preshaping.figure_png(result)` gives the same two panels as a
static matplotlib figure."""),
    code("""PreshapeExplorer()"""),
    md("""## Fingers that do not wrap

A finger *wraps* when its fingertip gets past the side of the cylinder: its sweep around the
axis from the palm's contact line exceeds 90°. Every result says it per finger
(`result.wrapped`), and the plots draw a finger that does not wrap dashed, its tip crossed.
With the printed `t3 = 25 mm`, or on a thin cylinder, some optima leave a finger short:"""),
    code("""printed = preshape.optimize_power_grasp(0.0255, preshape.HandParams.table1(printed=True))
print("printed t3 = 25 mm, r = 25.5 mm:")
show(printed)
thin = preshape.optimize_power_grasp(0.020)
fig = Figure(figsize=(12, 5), layout="constrained")
plots.side_view(printed, ax=fig.add_subplot(1, 2, 1))
plots.side_view(thin, ax=fig.add_subplot(1, 2, 2))
fig"""),
    md("""## The paper's Figures 3 and 4

Figure 3: fingers parallel; Figure 4: the index finger inclined by 20°, its links projected
into the plane perpendicular to the axis (Eqs. 6-7). Colours as in the paper: CMC red,
index green, middle blue, ring magenta, little black.

The paper gives the 20° no sign, and its Figure 4 shows the fingers wrapped. The paper also
inclines "the MCP joints ... with respect to the wrist CMC joint" as well as the fingers at
their MCPs, so graspviz has both: `inclination` turns a finger at its MCP, `mcp_inclination`
turns its CMC-MCP link at the CMC (the MCP and the finger with it); positive is towards the
thumb. In the exact reading, turning the index at its MCP by **+20°** gives an optimum whose
index reaches only about 79° round the cylinder and does not wrap; **−20°** wraps every
finger, so `FIGURE4_INCLINATION` is −20°. At the CMC the signs swap: **+20°**
(`FIGURE4_MCP_INCLINATION`) wraps every finger, −20° does not. In the paper reading the sign
makes no difference (an inclined finger is only projected by `cos 20°`)."""),
    code("""cases = [("Figure 3: fingers parallel", {}),
         ("index at its MCP, +20°", {"inclination": -preshape.FIGURE4_INCLINATION}),
         ("Figure 4: index at its MCP, −20°", {"inclination": preshape.FIGURE4_INCLINATION}),
         ("Figure 4: index's CMC-MCP link, +20°",
          {"mcp_inclination": preshape.FIGURE4_MCP_INCLINATION})]
fig = Figure(figsize=(13, 10), layout="constrained")
for k, (title, kwargs) in enumerate(cases):
    res = preshape.optimize_power_grasp(radius=0.0255, **kwargs)
    print(title); show(res)
    plots.joint_positions(res, title, ax=fig.add_subplot(2, 2, k + 1, projection="3d"))
fig"""),
    md("""## The same objective on a 3-D hand

Beyond the paper, graspviz evaluates Eq. 1 with Pinocchio's forward kinematics of a real
hand model placed with its palm on the cylinder. Press **Step** to run the *preshape*
stage: the hand jumps to the optimum, its joint centres show in the Figure 4 colours, a
finger that does not wrap is marked at its tip and labelled, and the meshcat *Animations*
panel (top right, *Open Controls*) replays the hand at every Nelder-Mead iteration. Try
the Allegro hand too, and other radii of the cylinder. This panel holds only what the
lesson needs: the model, the cylinder, the stage's buttons and the fingertips."""),
    code("""from graspviz.controller import Controller
from graspviz.stages.preshape import PreshapeStage
from graspviz.viz import LESSON_02, App

app = App(Controller(stages=[PreshapeStage()], object="cylinder",
                     object_size={"radius": 0.0255, "height": 0.12}), sections=LESSON_02)
app"""),
    code("""# the same, headless: this is what the Step button calls (the panel above shows it
# once the cell has run: the hand at the optimum, the stage done, the fingertips there)
ctrl = app.controller
res3d = ctrl.run_stage("preshape")
for k, m in enumerate(res3d.minima):
    loose = [f for f, ok in zip(m.wrap.finger_names, m.wrapped) if not ok]
    print(f"3-D human-like hand, {'lower' if k == 0 else 'other'} minimum: x = {1000 * m.x:.2f} mm, "
          f"alpha = {math.degrees(m.alpha):.2f} deg, objective = {1000 * m.objective:.1f} mm"
          f"{'; not wrapped: ' + ', '.join(loose) if loose else ''}")
print(f"{res3d.n_evaluations} evaluations")"""),
    md("""### Why the 3-D result is the flat model's, to the last digit

Compare the two printouts: the 3-D hand's minima, objective values and number of
evaluations are exactly those of the planar model in its exact reading. That is no
coincidence, and no copy either: for the human-like hand the 3-D objective *is* the
planar one, computed another way.

* The hand file's four fingers are Table 1's: the same link lengths and thicknesses, MCPs
  at `x = a0`, flexion limits of 90°, each finger a planar chain.
* The placement makes `(x, α)` mean what they mean in the paper (the palm's centre plane
  `r + t_palm/2` from the axis, the object's centre at the middle finger).
* Eq. 1 leaves the thumb out (the stage's `include_thumb` option is off, as in the paper),
  so the sum runs over the same twelve joints.
* Each planar finger is closed with the same closed-form contact as the planar model
  (`graspviz.preshape.contact.wrap_chain`, projected along the tilted axis).

So every evaluation of Eq. 1 gives the same number, Nelder-Mead takes the same steps and
stops after the same number of evaluations. The cell below measures it on a grid of
placements. The Allegro hand, whose fingers are not Table 1's, gives other numbers."""),
    code("""hand, cylinder = ctrl.hand, ctrl.object
gaps = []
for x in np.linspace(0.0, 0.04, 9):
    for alpha in np.radians(np.linspace(-60, 60, 13)):
        fingers = preshape.wrap_hand_3d(hand, cylinder, x, alpha).distances[1:, :3]  # no thumb
        planar = preshape.wrap_hand(x, alpha, 0.0255).distances[:, :3]
        gaps.append(abs(fingers.sum() - planar.sum()))
print(f"{len(gaps)} placements: largest |Eq. 1 in 3-D - Eq. 1 planar| = {1e9 * max(gaps):.1f} nm")
flat = preshape.optimize_power_grasp(0.0255)
print(f"planar optimum x = {1000 * flat.x:.2f} mm, alpha = {math.degrees(flat.alpha):.2f} deg, "
      f"{flat.n_evaluations} evaluations; 3-D: x = {1000 * res3d.x:.2f} mm, "
      f"alpha = {math.degrees(res3d.alpha):.2f} deg, {res3d.n_evaluations} evaluations")"""),
    md("""### What the thumb does

The thumb is closed by the same rule as the fingers (each joint turns until a link
touches the cylinder or the joint reaches its limit), but it is not in Eq. 1, and its
base sticks out of the palm. At the lower minimum (the one drawn, `α > 0`) the cylinder
passes through the thumb already, before any joint turns: a joint whose link starts inside
the object has no contact to turn towards, so the thumb's CMC and MCP stay at their open
values and only its last joint (IP) curls, to its limit. The thumb lies nearly straight,
cut by the cylinder, and the result flags it (`wrap.penetrating`, and a label in the view).
At the other minimum, the human diagonal grasp (`α < 0`), the thumb's base clears the
cylinder: its CMC flexes until the thumb touches the cylinder, and it stops there. The
cell below prints both. Seed 000 does not place the thumb: giving it a place of its own,
opposing the fingers, is beyond this lesson."""),
    code("""thumb = [n for n in hand.joint_names if n.startswith("thumb")]
for k, m in enumerate(res3d.minima):
    w = m.wrap
    closed = ", ".join(f"{n} {math.degrees(w.q[hand.q_index(n)] - hand.q_open[hand.q_index(n)]):.1f}"
                       for n in thumb)
    print(f"{'lower' if k == 0 else 'other'} minimum (alpha = {math.degrees(m.alpha):.1f} deg): "
          f"cylinder through the thumb at rest: {bool(w.penetrating[0])}; closed from open (deg): "
          f"{closed}")"""),
    md("""## Exercise

Predict: as the cylinder gets thicker (25 → 35 → 45 mm), does the optimal tilt `|α|`
**grow**, **shrink** or **stay**? Check your prediction with the explorer above, then pick
your answer in the menu and press **Check** (the checker names what is off). In
JupyterLab you can also answer in code in the cell after it. The worked solution stays
hidden until you press **Show solution**."""),
    code("""from graspviz.exercises import check_preshape_trend
from graspviz.exercises.preshaping import CHOICES, PRESHAPE_TREND_SOLUTION
from graspviz.viz.lessons import ChoiceBox

ChoiceBox(check_preshape_trend, CHOICES, solution=PRESHAPE_TREND_SOLUTION,
          explanation="Run the optimiser at each radius and compare the lower minimum's "
                      "<code>|α|</code>.")"""),
    code("""my_prediction = None   # "grows", "shrinks" or "stays"
print(check_preshape_trend(my_prediction))"""),
    md("""## What to notice

* Eq. 1 has **two** minima in the exact reading, `α < 0` (the human diagonal volar grasp)
  and `α > 0` (its mirror image); at Table 1's radius the mirror image is lower by about
  0.05 %. Eq. 1 alone does not choose the human grasp.
* The old `|α| ≤ 45°` bound had no basis: at small radii the minima lie near ±55°.
* At small radii the minima are **kinks**, where a joint meets its flexion limit: a corner of
  the landscape, reported as `on_bound`.
* The paper reading, which does not foreshorten the fingers along a tilted axis, gives a
  nearly transverse grasp (`α = +5.1°`) at every radius we tried, and no mirror basin.
* The printed 25 mm distal thickness leaves a finger short of the cylinder's side: another
  sign that it is a typo, though the 7 mm we use instead is an assumption.
* On the human-like hand the 3-D objective is the planar one (same fingers, same
  placement, same contacts, no thumb): same optimum, same evaluations.

**Next:** [Lesson 03 · Synergies](03_synergies.ipynb) (seed 001) · back to the
[tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/02_preshaping.ipynb")
