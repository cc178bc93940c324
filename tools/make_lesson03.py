"""Write notebooks/03_synergies.ipynb (outputs stripped). Run: python tools/make_lesson03.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 03 · Synergies: grasp spaces from demonstrations (seed 001, Sec. II-A)

**The question.** A human hand has about twenty joints, the Allegro hand sixteen. Must a
robot choose twenty numbers to shape a grasp? Seed 001 (Ben Amor et al., *Generalization of
Human Grasping for Multi-Fingered Robot Hands*) says no: learn a small **grasp space** from
demonstrations and move the hand with five numbers."""),
    md("""## Why synergies

When people grasp, their fingers do not move independently. Santello, Flanders and Soechting
(1998) recorded fifteen joint angles while five subjects shaped their hands for 57 imagined
objects: the first principal component alone explained 64 % of the variance, the first two
84 % (77.6 to 89.3 % per subject). Such coordinated patterns are called **postural
synergies**: the first opens and closes the whole hand, the second shapes it (a flatter or a
rounder grasp). Later work found the accuracy of reconstructed grasps plateaus around five
components, which is why seed 001 keeps five.

Seed 001 fits one such space **per grasp type** (tripod, surrounding, lateral, ...) by
principal component analysis of whole reach-and-grasp trajectories:

$$ \\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\,\\mathbf{g}, \\qquad
   \\mathbf{g} = \\mathbf{K}^\\top (\\mathbf{q} - \\mathbf{m}), $$

with $\\mathbf{m}$ the mean posture, $\\mathbf{K}$ the first five eigenvectors of the
postures' covariance and $\\mathbf{g} \\in \\mathbb{R}^5$ the **latent** (synergy)
coordinates. The robot's space is the PCA of the demonstrations mapped to its joints: index,
middle and ring joint angles copied directly, the thumb with an offset at its CMC joint
(the *correspondence problem*)."""),
    md("""> **Synthetic data.** No human recordings can be downloaded here, so every grasp space in
> this lesson is fitted on **synthetic** demonstrations from
> `graspviz.demos.synthetic_demonstrations(grasp_type, n_subjects=9, seed=0)`: a documented
> model with type- and size-dependent final postures, PIP-DIP and neighbouring-finger
> couplings, subject-to-subject variation, minimum-jerk closing with the preshape at 75 % of
> the movement and a bell-shaped wrist speed. Real recordings load with
> `graspviz.demos.Demonstrations.load(path)` (`.npz` or CSV)."""),
    code("""%matplotlib inline
import numpy as np
import matplotlib.pyplot as plt
from graspviz import demos, robots, synergies
from graspviz.plots import synergies as splots

print("grasp types:", synergies.GRASP_TYPES)
space = synergies.grasp_space("surrounding", hand="allegro")
print(space)
print("source of the data:", demos.synthetic_demonstrations("surrounding").source[0])"""),
    md("""## Five sliders, two hands

The same five synergy sliders drive the human-like hand (left) and the Allegro hand (right),
each through its own grasp space. Move *synergy 1*: both hands open and close. Move
*synergy 2*: the grasp changes shape. Switch the grasp type and compare."""),
    code("""from graspviz.viz.lessons import SynergyComparison

SynergyComparison("surrounding")"""),
    md("""## The paper's Figure 3: hands along the first two components

Each panel is the Allegro hand at $\\mathbf{m} + \\mathbf{K}\\mathbf{g}$ with $g_1$ stepping
from left to right and $g_2$ from bottom to top (the other coordinates at 0)."""),
    code("""splots.synergy_grid(space, robots.load_hand("allegro"))"""),
    md("""## How much do five components explain?

Cumulative explained variance per grasp type (Allegro spaces, synthetic demonstrations).
The star marks Santello et al.'s 84.4 % for two components."""),
    code("""fig = splots.explained_variance(hand="allegro")
for grasp_type in synergies.GRASP_TYPES:
    r = synergies.grasp_space(grasp_type, "allegro").explained_variance_ratio
    print(f"{grasp_type:12s} PC1 {100 * r[0]:5.1f} %   PC1+2 {100 * r[:2].sum():5.1f} %   "
          f"PC1-5 {100 * r.sum():5.1f} %")
fig"""),
    md("""## The paper's Figure 5: latent trajectories

Projected into the grasp space, every demonstration's closing movement is a smooth, sigmoid
curve with a bell-shaped velocity. Shifted and scaled to run from 0 to 1, they look alike,
which is why one dynamic movement primitive per latent dimension can learn them (lesson 05)."""),
    code("""surrounding = synergies.default_demonstrations("surrounding")
splots.latent_trajectories(surrounding, space, components=(0, 1, 2))"""),
    md("""## Exercise: record your own grasp type

Seed 001 claims that *new grasp types can be trained within minutes*. Try it: in the app
below (the human-like hand), pose the hand with the joint sliders, for instance a **hook**
grasp (fingers curled at PIP and DIP, thumb relaxed), type a new grasp-type name, press
**Record**, change the pose a little and record again, three times or more. Each recording
refits the grasp space on the spot, and the synergy sliders then move the hand inside *your*
grasp space. Then run the checker."""),
    code("""from graspviz.controller import Controller
from graspviz.viz import App

app = App(Controller(hand="humanlike", object="box"))
app"""),
    code("""from graspviz.exercises import check_record_exercise

my_grasp_type = app.record_name.value   # the name you typed in the app
result = check_record_exercise(app.controller.grasp_library, my_grasp_type, hand="allegro")
print(result)"""),
    md("""The same exercise, headless (what the buttons call): three hook-like postures recorded
with small variations make a valid new grasp space."""),
    code("""ctrl = Controller(hand="humanlike", object="box")
hand = ctrl.hand
rng = np.random.default_rng(1)
for k in range(4):
    q = hand.q_open.copy()
    for f in ("index", "middle", "ring", "little"):
        q[hand.q_index(f + "_mcp")] = 0.3 + rng.normal(0, 0.05)
        q[hand.q_index(f + "_pip")] = 1.3 + rng.normal(0, 0.05)
        q[hand.q_index(f + "_dip")] = 0.9 + rng.normal(0, 0.05)
    ctrl.set(q=hand.clip(q)[0])
    ctrl.record("my_hook")
print(check_record_exercise(ctrl.grasp_library, "my_hook", hand="allegro"))"""),
    md("""## What to notice

* The first synergy's loadings have one sign on every finger's flexion joints: it closes the
  whole hand at once.
* Spaces fitted on whole trajectories explain more variance with two components than spaces
  fitted on final postures only, because opening and closing dominate a reach.
* A robot hand inherits the human's synergies only through the joint mapping: look at the
  Allegro thumb, whose mapping needed an offset (and here a gain) at its base."""),
]
write(cells, "notebooks/03_synergies.ipynb")
