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
object, thumb across it) found that the posture people choose is the one that brings the
hand's joints closest to the object: the sum of the distances from the finger joints to the
object's centre of rotation, its axis, is minimal. Contact points also follow the object's
centre of mass, so the hand slides until its middle finger sits at the object's mid-height.

The paper keeps the palm on the cylinder, puts the CMC (the root of the palm) at the height
of the object's centre of mass and lets only two numbers vary: `x`, how far the hand slides
along its own length, and `α`, the inclination of the object's axis in the palm. For each
`(x, α)` the fingers wrap the object joint by joint, MCP then PIP then DIP, each link
turning until it touches the surface or its joint reaches its 90° limit. MATLAB's
`fminsearch` (Nelder-Mead) then minimises

$$ f(x, \\alpha) = \\sum_{i=1}^{4} \\sum_{j=1}^{3} \\operatorname{dist}^i_j(x, \\alpha), $$

where $\\operatorname{dist}^i_j$ is the distance from joint $j$ (MCP, PIP, DIP) of finger $i$
(index to little) to the cylinder's axis."""),
    md("""**Our reading.** The paper's Eqs. 2-7 came out of the PDF garbled, so graspviz builds a
clean geometric model with the same ingredients (`graspviz.preshape`'s docstring maps them;
each choice is written beside its code in `graspviz/preshape/`). Two choices you should know
about:

* Table 1 prints the distal phalanx as **25 mm** thick, as thick as the palm and three times
  the medial phalanx: almost surely a typo. We use **7 mm** (a human distal phalanx is
  6-8 mm); tick the box below to see the printed value's effect.
* Eq. 1 alone keeps decreasing as the fingers turn along the axis (at 90° they lie on the
  cylinder and nothing wraps), so `|α|` is kept within 45°: a diagonal grasp."""),
    code("""%matplotlib inline
import math
import numpy as np
from graspviz import preshape
from graspviz.plots import preshape as plots
from graspviz.viz.lessons import PreshapeExplorer

result = preshape.optimize_power_grasp(radius=0.0255)   # Table 1's cylinder
print(f"optimum x = {1000 * result.x:.2f} mm, alpha = {math.degrees(result.alpha):.2f} deg, "
      f"objective = {1000 * result.objective:.1f} mm, {result.n_evaluations} evaluations, "
      f"converged: {result.converged}")"""),
    md("""## Play with it

Each slider reruns the optimisation (about 10 ms). The radius is limited to 10-60 mm; a
cylinder the hand cannot wrap is reported as such, with the largest radius that wraps."""),
    code("""PreshapeExplorer()"""),
    md("""## The landscape and the optimiser's path

The objective over a grid of `(x, α)` with every Nelder-Mead iteration's best vertex on it.
The grid is also graspviz's independent test of the optimiser: its minimum and the
Nelder-Mead optimum agree within 0.5 %."""),
    code("""plots.landscape(result)"""),
    md("""## The paper's Figures 3 and 4

Figure 3: fingers perpendicular to the palm's edge; Figure 4: the index finger inclined by
20°, its links projected into the plane perpendicular to the axis (Eqs. 6-7). Colours as in
the paper: CMC red, index green, middle blue, ring magenta, little black."""),
    code("""from matplotlib.figure import Figure

fig = Figure(figsize=(12, 5), layout="constrained")
plots.joint_positions(result, "Figure 3: no inclination",
                      ax=fig.add_subplot(1, 2, 1, projection="3d"))
inclined = preshape.optimize_power_grasp(radius=0.0255, inclination=preshape.FIGURE4_INCLINATION)
plots.joint_positions(inclined, "Figure 4: index inclined 20°",
                      ax=fig.add_subplot(1, 2, 2, projection="3d"))
fig"""),
    md("""## The same objective on a 3-D hand

Beyond the paper, graspviz evaluates Eq. 1 with Pinocchio's forward kinematics of a real
hand model placed with its palm on the cylinder; the thumb closes too (the paper's future
work). Press **Step** to run the *preshape* stage: the hand jumps to the optimum, its joint
centres show in the Figure 4 colours, and the meshcat *Animations* panel (top right, *Open
Controls*) replays the hand at every Nelder-Mead iteration. Try the Allegro hand too."""),
    code("""from graspviz.controller import Controller
from graspviz.viz import App

app = App(Controller(object="cylinder", object_size={"radius": 0.0255, "height": 0.12}),
          joints=False)
app"""),
    code("""# the same, headless: this is what the Step button calls
ctrl = app.controller
res3d = ctrl.run_stage("preshape")
print(f"3-D human-like hand: x = {1000 * res3d.x:.2f} mm, alpha = {math.degrees(res3d.alpha):.2f} deg,"
      f" objective = {1000 * res3d.objective:.1f} mm ({res3d.n_evaluations} evaluations)")
app.redraw()"""),
    md("""## Exercise

Predict: as the cylinder gets thicker (25 → 35 → 45 mm), does the optimal tilt `|α|`
**grow**, **shrink** or **stay**? Write your prediction, then check it with the explorer
above and with the checker."""),
    code("""from graspviz.exercises import check_preshape_trend

my_prediction = None   # "grows", "shrinks" or "stays"
print(check_preshape_trend(my_prediction))"""),
    md("""## What to notice

* The optimum is a **diagonal** grasp (α about -33° for Table 1): the axis runs from the heel
  of the palm towards the index base, as in the human diagonal volar grasp.
* The landscape has **two** nearly mirror-image minima, `α < 0` (the human diagonal) and
  `α > 0`, within 0.1 % of each other: Eq. 1 alone does not choose the human one; the start
  of the search (and, in a real hand, the thumb) does. Their `x` trends differ, which is why
  the exercise asks about `|α|`.
* With `α` fixed at 0 (`fix_alpha=0.0`) the best `x` puts the MCP joints right over the axis.
* The printed 25 mm distal thickness keeps the index fingertip from getting round the side of
  the cylinder: another sign it is a typo."""),
]
write(cells, "notebooks/02_preshaping.ipynb")
