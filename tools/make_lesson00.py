"""Write notebooks/00_tour.ipynb (outputs stripped). Run: python tools/make_lesson00.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 00 · A tour of graspviz

graspviz teaches human-inspired robot grasping by reproducing three papers step by step,
each step in a notebook of its own, on hands you can move in 3-D:

* **seed 000**, bio-inspired preshaping of a power grasp: where to put the hand on a
  cylinder so that the fingers wrap it best;
* **seed 001**, generalising human grasps to robot hands: grasp spaces (synergies) learnt
  from demonstrations, contact warping between objects, movement primitives in the
  grasp space;
* **seed 002**, human-inspired selection of grasp hypotheses.

This page shows the whole pipeline as it stands in one live scene, then links every
lesson."""),
    md("""## The lessons

| lesson | what it teaches |
|---|---|
| [01 · Meet the hands](01_meet_the_hands.ipynb) | how a computer describes a hand: Pinocchio's model and data, frames, forward kinematics; the human-like hand of seed 000's Table 1, the Allegro hand, the Allegro hand on a Panda or UR5 arm, the Alex humanoid; the app's panel |
| [02 · Preshaping a power grasp](02_preshaping.ipynb) | seed 000: the power-grasp objective (Eq. 1), its minimisation with Nelder-Mead, the landscape and the paper's Figures 3 and 4, the same objective on a 3-D hand |
| [03 · Synergies](03_synergies.ipynb) | seed 001 A: a PCA grasp space per grasp type, five synergy sliders on two hands, the paper's Figures 3 and 5, record your own grasp type |
| [04 · Contact warping](04_contact_warping.ipynb) | seed 001 B: a grasp carried from one mug to another: surflet-pair alignment, optimal assignment with the normal constraint and dummy points, interpolation to a continuous map |
| [05 · Movement primitives](05_dmps.ipynb) | seed 001 C: one dynamic movement primitive in the paper's printed form (goal, start, duration and basis sliders), latent-space DMPs on one phase and the paper's Figure 5, the reach and grasp of a Panda with the Allegro hand |
| [06 · Goal estimation](06_goal_estimation.ipynb) | seed 001 D: the hand's goal as over-constrained inverse kinematics in the grasp space (Eq. 8, damped least squares over six virtual wrist joints and the synergies), damping and precision sliders, the convergence plot, the paper's Table I beside ours |
| [07 · Medial spheres](07_medial_spheres.ipynb) | seed 002 A: a grid of medial spheres inside a known object, the grasp candidates it proposes, force closure |
| [08 · Human-like grasp selection](08_human_like_selection.ipynb) | seed 002 B-D: recorded human fingertips filtered and segmented, each hypothesis rated by its distance to them, the most human-like reachable grasp executed with a pre-pose |"""),
    md("""## The whole pipeline in one scene

The cell below builds the app's controller, runs every stage that applies to its inputs
(the human-like hand over a cylinder: the **preshape** of seed 000, then the **grasp
space** of seed 001 A, fitted on synthetic demonstrations) and shows the result. The hand
sits where seed 000's objective is smallest, its joint centres coloured as in the paper's
Figure 4 (CMC red, index green, middle blue, ring magenta, little black, thumb orange);
the labels give the objective and the grasp space's explained variance.

This is the full app, for free play: every lesson shows only the part of it that its idea
needs. Press **Reset** and then **Step** to run the stages one at a time (the first step
replays Nelder-Mead's search), pick another model or object, move the synergy sliders or
the joints. *Reset view* frames everything again."""),
    code("""from graspviz.controller import Controller
from graspviz.viz import App

controller = Controller()
controller.run()  # preshape (seed 000), then the grasp space (seed 001 A)
app = App(controller)
app"""),
    md("""The same run without any widget: the stages in order, and what each returned."""),
    code("""for name in controller.done:
    print(f"{name:12s} {controller.timings[name]:.2f} s  {type(controller.results[name]).__name__}")
print(controller)"""),
    md("""**Next:** [Lesson 01 · Meet the hands](01_meet_the_hands.ipynb)."""),
]
write(cells, "notebooks/00_tour.ipynb")
