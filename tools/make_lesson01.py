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
    md("""## Play with the hands

This lesson's panel holds what its idea needs: the **model** (a hand, or an arm carrying
one), the **object** and its pose, the **joints** and where the **fingertips** are. The
toolbar above the view is the same in every lesson: *Reset view* frames the hand, robot
and object again (drag to orbit, scroll to zoom, right-drag to pan), *Save HTML* writes
the scene as a page that opens without Python.

The joint sliders are listed thumb first, then index to little finger, each from the
base of the finger to its tip, and named by finger and role (*index · MCP flexion*);
hover a slider to see the model's own joint name, the one `controller.set_joint` takes.
Angles are in radians, with degrees beside them. Pick *Panda + Allegro* and move an arm
joint: the palm and every finger move with it."""),
    code("""import numpy as np
import graspviz as gv
from graspviz.controller import Controller
from graspviz.viz import LESSON_01, App

app = App(Controller(), sections=LESSON_01)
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
45, 25 and 23 mm).

Type your answer in the boxes and press **Check**, or, in JupyterLab, replace `None` in
the cell below by your `(x, y, z)` and run it. Either way the checker names the mistake
it sees. The solution stays hidden until you press **Show solution**."""),
    code("""from graspviz.exercises import check_meet_the_hands
from graspviz.exercises.meet_the_hands import MEET_THE_HANDS_SOLUTION
from graspviz.viz.lessons import AnswerBox

AnswerBox(check_meet_the_hands, ["x (m)", "y (m)", "z (m)"], solution=MEET_THE_HANDS_SOLUTION,
          explanation="The angles add up along the chain; the palm faces <code>-z</code>, "
                      "so <code>z</code> is negative.")"""),
    code("""my_answer = None  # e.g. np.array([x, y, z]) in metres
check_meet_the_hands(my_answer)"""),
    md("""## What to notice

* The model is shared, the data is per computation: `hand.fingertips(q)` fills `hand.data`.
* Moving a finger never moves the palm; moving an arm joint moves the palm and every finger
  (try *Panda + Allegro* above).
* Joint limits matter: the sliders stop at each joint's limits from its URDF.

**Next:** [Lesson 02 · Preshaping a power grasp](02_preshaping.ipynb) (seed 000) ·
back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/01_meet_the_hands.ipynb")
