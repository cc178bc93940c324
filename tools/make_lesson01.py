"""Write notebooks/01_meet_the_hands.ipynb (outputs stripped). Run: python tools/make_lesson01.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 01 · Meet the hands

**The question.** Before a robot can grasp like a human, we need to *describe* a hand to a
computer: where its joints are, how they move, and where its fingertips end up for a given
posture. This lesson introduces the hands used throughout graspviz: a **human-like hand**
built from the measurements of seed 000 (Table 1), the four-fingered **Allegro hand**, the
Allegro hand mounted on a **Panda** or **UR5** arm, and the **Alex** humanoid with its
five-fingered Psyonic hands (a stand-in for the ARMAR-III humanoid of seed 002)."""),
    md("""## Model, data, frames

graspviz describes every hand and arm with [Pinocchio](https://github.com/stack-of-tasks/pinocchio).
Pinocchio separates two things:

* the **model** (`pin.Model`) is what never changes: the tree of joints, where each joint
  sits on its parent link, joint limits, and named **frames** (a fingertip, the palm);
* the **data** (`pin.Data`) is the scratch space for one computation: the pose of every
  joint and frame for the configuration `q` you just asked about.

A configuration `q` holds one angle (radians) per joint. **Forward kinematics** walks the
tree from the root, composing each joint's fixed placement with its rotation by `q[i]`:

$$ {}^{0}T_{\\text{tip}}(q) = \\prod_{k \\in \\text{chain}} T_{\\text{placement},k}\\; R_{\\text{axis}_k}(q_k)\\; T_{\\text{tip}} $$

so that a fingertip's position is the translation part of that product. For one planar
finger with link lengths $a_1, a_2, a_3$ and flexion angles $\\theta_1, \\theta_2, \\theta_3$
this is the familiar sum $x = a_0 + \\sum_i a_i \\cos(\\theta_1 + \\dots + \\theta_i)$.

**Frames in graspviz.** The human-like hand's palm frame has its origin at the CMC (the
root of the palm), `+x` towards the fingertips, `+y` towards the thumb and `+z` out of the
back of the hand, so the palm faces `-z` and flexing a finger curls it towards `-z`.
Positions are always in metres."""),
    md("## Play with the hands\n\nPick a model, move each joint (the *joints* panel), "
       "move the object, and read the fingertip positions under the controls."),
    code("""import numpy as np
import graspviz as gv
from graspviz.controller import Controller
from graspviz.viz import App

app = App(Controller())
app"""),
    md("""The same engine runs without any widget. Every slider above is one call like
`controller.set_joint("index_mcp", 0.5)`; here is the human-like hand straight from Python:"""),
    code("""hand = gv.robots.load_hand("humanlike")
print(hand)
print("joints:", hand.joint_names[:4], "...")
q = np.zeros(hand.nq)
print("straight fingers, fingertips (m):")
print(np.round(hand.fingertips(q), 4))"""),
    md("""Notice: with every joint at zero the four fingertips lie at
$x = a_0 + a_1 + a_2 + a_3 = 75 + 45 + 25 + 23 = 168$ mm, exactly Table 1's sum.

Other hands load the same way; a robot is an arm whose flange carries a hand
(joined with `pinocchio.appendModel`):"""),
    code("""allegro = gv.robots.load_hand("allegro")
robot = gv.robots.load_robot("panda", "allegro")
print(allegro, "fingertips (m):\\n", np.round(allegro.fingertips(allegro.q_open), 3))
print(robot, "arm joints:", robot.arm_joint_names)"""),
    md("""## Exercise

Flex the human-like hand's **index** finger: MCP 30°, PIP 45°, DIP 20° (every other joint
at zero). Without calling `fingertips`, compute the index fingertip's position in the palm
frame, in metres, from Table 1 (the index MCP sits at $(0.075, 0.025, 0)$; phalanges
45, 25 and 23 mm). Replace `None` by your `(x, y, z)` and run the check."""),
    code("""from graspviz.exercises import check_meet_the_hands

my_answer = None  # e.g. np.array([x, y, z])
print(check_meet_the_hands(my_answer))"""),
    md("""<details><summary>Solution (open after trying)</summary>

The angles add up along the chain; the palm faces `-z`, so `z` is negative.
</details>"""),
    code("""angles = np.cumsum(np.radians([30, 45, 20]))
a = np.array([0.045, 0.025, 0.023])
solution = np.array([0.075 + a @ np.cos(angles), 0.025, -(a @ np.sin(angles))])
print(check_meet_the_hands(solution))"""),
    md("""## What to notice

* The model is shared, the data is per computation: `hand.fingertips(q)` fills `hand.data`.
* Moving a finger never moves the palm; moving an arm joint moves the palm and every finger
  (try *Panda + Allegro* above).
* Joint limits matter: the sliders stop at each joint's limits from its URDF."""),
]
write(cells, "notebooks/01_meet_the_hands.ipynb")
