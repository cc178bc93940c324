"""Write notebooks/08_human_like_selection.ipynb (outputs stripped). Run: python tools/make_lesson08.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 08 · Human-like grasp selection (seed 002)

**The question.** A grasp planner has found a hundred grasps in force closure for a cereal box
(lesson 07 showed where they come from). A robot should execute *one*. Which? Seed 002's
answer: the most **human-like** one it can reach, where human-like is measured against
recordings of people grasping the same object. This lesson follows the paper's pipeline:
processing the recordings (Sec. III-B), rating (Sec. III-C), selecting and executing
(Sec. III-D), and the paper's Figure 3."""),
    md("""> **Synthetic data.** The paper's recordings are not available here, so every human
> grasp in this lesson comes from `graspviz.human.synthetic_recordings(obj, n_participants=5,
> n_trials=10, seed=0)`: minimum-jerk reaches of 30 cm along `y` to the paper's cylinder
> (6.3 cm x 12.2 cm) and box (8.4 x 5.2 x 15.4 cm), grasped from the side, 240 Hz, 0.8 mm
> RMS of marker noise. Each participant holds the object at its own height, drawn
> **uniformly over every height at which the whole hand fits on the object's side** (the
> little finger's pad 1 cm above the bottom at the lowest, the index finger's 1 cm below
> the top at the highest): graspviz's choice, so that no height, and in particular not
> the paper's finding of section 4, is built into the data. Trials vary by a few
> millimetres around it. Participants 1 and 3 put the little finger on the box's short
> side, as one of the paper's participants did. The model is documented in
> `graspviz.human.synthetic`; every recording's `source` says so.
> Real recordings load with `graspviz.human.load_recording(path)` (CSV or `.npz`)."""),
    code("""%matplotlib inline
import numpy as np
from graspviz.human import (CRITERIA, human_reference, paper_object, process, rank,
                            synthetic_recordings)
from graspviz.plots import human as hplots
from graspviz.plots import hypotheses as yplots

recordings = {kind: synthetic_recordings(kind, seed=0) for kind in ("cylinder", "box")}
rec = recordings["box"][0]
print(rec)
print(rec.source)"""),
    md("""## 1. Processing a recording (Sec. III-B)

The paper: "We filter the obtained position coordinates with a second-order Butterworth
filter that employs a low-pass cut-off frequency of 15 Hz. Velocities of each finger are
determined from the data stream. We determine the start and end of the movement with a
velocity threshold criterion of 0.1 m/s for the wrist sensor. ... the sample at which the
velocity of the wrist marker is lower than 0.1 m/s is determined. We then define the minimum
velocity within the next 40 frames as the end of the transport phase ... Potential contact
times for individual fingers ... are determined by searching for the minimum velocity within
the next 40 frames, starting from the end of the transport phase ... If the distance between
the finger position and the object is smaller than 0.5 cm, we assume that the finger touches
the object."

Two readings are graspviz's own:

* **The filter runs zero-phase** (forward and backward, `scipy.signal.filtfilt`) so that
  speed minima are not delayed. That squares the response: 0.5 instead of 0.71 at 15 Hz
  (tested against `scipy.signal`). Winter's correction (`winter=True`) designs the filter at
  18.7 Hz so the pair is about -3 dB at 15 Hz. The paper does not say which it used.
* **Start and end** are the crossings of 0.1 m/s around the peak wrist speed: the literal
  "first sample above 0.1 m/s" is fooled by a single noisy sample at rest."""),
    code("""hplots.filter_response()"""),
    code("""grasp = process(rec)
print("movement start, end, end of transport (frames):", grasp.movement_start,
      grasp.movement_end, grasp.transport_end)
print("contact frames:", grasp.contact_frames, " generator's truth:", rec.truth.contact_frames)
print("touching:", grasp.touching)
hplots.speed_profile(grasp)"""),
    md("""This is the paper's procedure drawn out: the wrist (grey) crosses 0.1 m/s up and down;
its slowest sample in the next 40 frames (orange) is the end of transport; each finger's
slowest sample in the 40 frames after that (blue) is its contact time (dots; ringed when the
pad is within 0.5 cm of the object).

On the synthetic recordings of both objects (5 participants x 10 trials) the tests find every
contact frame within 2 frames of the generator's and every contact within 1 mm of the
generator's contact point, and the 0.5 cm test tells the hovering little fingers from the
touching ones. Careful: the generator's fingers stop on the object with a sharp speed
minimum; real fingers rest on it for about 100 ms while the grip builds, where the minimum is
flatter and the contact time less precise."""),
    md("""## 2. The paper's Figure 2: where people put their fingers

Final fingertip positions of two participants on the box, seen from its long side (`x`-`z`),
and the fingertips' paths until contact, from above. Participant 0 keeps all fingers on the
long side, participant 1 puts the little finger on the short side (`x = 42 mm`)."""),
    code("""box_grasps = [process(r) for r in recordings["box"]]
box = paper_object("box")
hplots.contact_positions([g for g in box_grasps if g.participant == 0], box)"""),
    code("""hplots.contact_positions([g for g in box_grasps if g.participant == 1], box, axes=("x", "y"))"""),
    code("""hplots.finger_trajectories(rec, grasp)"""),
    md("""## 3. Rating: Eq. 3

A planned grasp `g` is rated by the heights of its fingertips against the mean of one
participant's grasps:

$$ d_z = \\sqrt{\\sum_{i=1}^{5} \\left(p_{g_i,z} - p_{\\mathrm{avg}(h)_i,z}\\right)^2} $$

Only `z` (up, in the object frame) counts. The human data are scaled about the object's centre
of gravity "proportionally to the scaling of the object size"; graspviz scales each object axis
by the ratio of the sizes (`uniform=True` scales by the size ratio alone). The hypotheses
are those of lesson 07's planner (`graspviz.hypotheses.generate`) for the Psyonic hand of the
Alex humanoid; the controller computes them in its `hypotheses` stage."""),
    code("""from graspviz.controller import Controller

box_ctrl = Controller(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True)
box_ctrl.run_stage("rate")
hyps = box_ctrl.results["hypotheses"].hypotheses
print(f"{len(hyps)} hypotheses in force closure from {hyps.tried} approaches")
ranking = box_ctrl.ranking
for k in range(5):
    h = ranking.hypotheses[k]
    print(f"rank {k + 1}: d_z = {1000 * ranking.ratings[k]:5.1f} mm, mean fingertip height "
          f"{1000 * h.fingertips[:, 2].mean():5.1f} mm")"""),
    md("""## 4. The paper's Figure 3

Green and orange rays: approach directions (graspviz's colouring: green when the index finger
ends above the little finger, as the people held the objects; orange when the hand is turned
the other way round: the paper does not say what its two colours mean). Magenta: the hand
orientations, the axis the fingers wrap around. Black: the human fingertips. Purple: the
hand's position on each approach line, bigger for a smaller `d_z`."""),
    code("""human_box = box_ctrl.results["rate"].human
yplots.figure3_plot(ranking.hypotheses, box, ranking.ratings, human_box.mean, title="cereal box (synthetic human data)")"""),
    code("""cyl_ctrl = Controller(robot="alex_psyonic", object="cylinder", object_z=0.2, plan_grasps=True,
                      object_size={"radius": 0.0315, "height": 0.122})
cyl_ctrl.run_stage("rate")
cylinder = cyl_ctrl.object
yplots.figure3_plot(cyl_ctrl.ranking.hypotheses, cylinder, cyl_ctrl.ranking.ratings,
                    cyl_ctrl.results["rate"].human.mean, title="salt can (synthetic human data)")"""),
    md("""Each dot below is one hypothesis on the box, rated against participant 0:"""),
    code("""yplots.ratings_against_height(ranking, box)"""),
    md("""### Does the paper's finding emerge?

The paper: "for both objects the planned grasps most similar to the human grasps with
respect to the `d_z` rating are located somewhere between the top and the center of mass of
the objects, just as we would anticipate from the human grasping experiments."

Here the synthetic participants have no preferred height (see the box at the top), so the
question is open. `graspviz.experiments.figure3.figure3_finding` rates this lesson's
hypotheses against each participant in turn and says where the five best sit (five is
graspviz's reading of "the planned grasps most similar"; the paper gives no number): their mean
fingertip heights as a fraction of the span from the centre of mass (0) to the top (1),
beside the participant's own mean fingertip height. A case shows the finding when all five
lie strictly between 0 and 1."""),
    code("""from graspviz.experiments.figure3 import figure3_finding

planned = {"cylinder": (cylinder, cyl_ctrl.results["hypotheses"].hypotheses.hypotheses),
           "box": (box, box_ctrl.results["hypotheses"].hypotheses.hypotheses)}
finding = figure3_finding(planned, seeds=[0])      # this lesson's participants
print(finding.table())
print(finding.summary())"""),
    md("""One seed is ten cases. More synthetic participants (seeds 0-4 of the generator,
fifty cases), split by where each participant held the object:"""),
    code("""more = figure3_finding(planned, seeds=range(5))
print(more.summary())
above = [c for c in more.cases if c.human_height > 0]
below = [c for c in more.cases if c.human_height <= 0]
print(f"participant's mean fingertip height above the centre of mass: {sum(c.between for c in above)} "
      f"of {len(above)} cases show the finding; at or below it: {sum(c.between for c in below)} of {len(below)}")
print("correlation of the best five's mean height with the participant's: "
      f"{np.corrcoef([c.human_height for c in more.cases], [c.best_heights.mean() for c in more.cases])[0, 1]:.2f}")"""),
    md("""Read the numbers above as the answer: with participants who hold the objects at
any height where the hand fits, the paper's finding holds only in the cases where the
participant happened to hold the object above its centre of mass. The rating puts the best
grasps wherever the participant's fingers were (`d_z` compares heights and nothing else), so
the finding is a statement about where the paper's participants held the objects, not
something the planner and the rating produce by themselves. (Because the index finger is the
highest finger and the hand spans 5-6 cm of the 12.2 cm can, uniform heights already put a
little over half of the participants' mean fingertip heights above the centre of mass.)"""),
    md("""## 5. Selection: the first reachable grasp (Sec. III-D)

The hypotheses are ordered by `d_z`; for each, inverse kinematics of Alex's right arm and
spine (joint limits respected, damped least squares from up to four starts) checks whether the
palm can reach it; a hand that would go below the table is skipped too. The first that passes
is selected. In the view: the robot at the selected grasp, its ray and position in red, the
skipped ones' positions as red dots. **Move the object** with the sliders (away from the
robot, or turn it) until the best grasp becomes unreachable and the next one is chosen;
**Execute** plays the pre-pose, grasp, closing and lift."""),
    code("""from graspviz.viz.lessons import SelectionExplorer

explorer = SelectionExplorer(controller=box_ctrl)
explorer"""),
    md("""The same sliders from Python (what the widgets call): the selected rank as the box moves
away along `x`."""),
    code("""for x in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5):
    explorer.x.value = x
    s = explorer.selection
    print(f"object x = {x:.1f} m: " + (f"rank {s.rank + 1} selected, {len(s.skipped)} skipped"
          if s.found else s.summary))
explorer.x.value = 0.0"""),
    md("""## 6. The paper's criticism: a Euclidean criterion on a symmetric object

"One might argue that rather a criterion based on the complete euclidean distance should be
used ... in the case of our highly symmetrical test objects, especially the cylindrical salt
can, a euclidean distance criterion would be too restrictive ... If we turn the cylindrical
object around its symmetry axis ... the most human-like grasps with respect to a euclidean
distance criterion may be located at the back of the object, unreachable for the robot."

Try it: the salt can in front of the robot, turned about its axis, rated by `d_z` and by the
full Euclidean distance (and the nearest human grasp). First, how many hypotheses share the
best rating under each criterion (within 0.1 mm)?"""),
    code("""for criterion in CRITERIA:
    cyl_ctrl.set(criterion=criterion)
    cyl_ctrl.run_stage("rate")
    r = cyl_ctrl.ranking.ratings
    print(f"{criterion:9s}: {np.sum(r <= r[0] + 1e-4)} hypotheses within 0.1 mm of the best "
          f"({1000 * r[0]:.1f} mm)")"""),
    code("""rows = []
for criterion in CRITERIA:
    cyl_ctrl.set(criterion=criterion)
    for yaw in (0.0, 1.57, 3.14, -1.57):
        cyl_ctrl.set(object_x=0.3, object_yaw=yaw)
        cyl_ctrl.run_stage("select")
        s = cyl_ctrl.selection
        rating = 1000 * cyl_ctrl.ranking.ratings[s.rank] if s.found else float("nan")
        rows.append((criterion, yaw, s.rank + 1, rating))
        print(f"{criterion:9s} yaw {yaw:5.2f} rad: selected rank {s.rank + 1:2d}, its "
              f"{criterion} = {rating:6.1f} mm (best possible {1000 * cyl_ctrl.ranking.ratings[0]:.1f} mm)")"""),
    md("""Read the table: does the selected grasp's own rating stay at the best possible value
when the can turns, for each criterion? (`nearest` is the distance to the nearest single human
grasp instead of their mean, the paper's idea for scattered human data.)"""),
    md("""## Exercise: Eq. 3 yourself

Write `my_d_z(grasp_fingertips, human_mean)`, both arrays of shape `(5, 3)` in metres in the
object frame, returning `d_z` in metres. The checker compares it with hand-computed values
and with `graspviz.human.d_z` on random grasps."""),
    code("""from graspviz.exercises import check_d_z

my_d_z = None   # def my_d_z(grasp_fingertips, human_mean): ...
check_d_z(my_d_z)"""),
    md("""One answer:"""),
    code("""def my_d_z(grasp_fingertips, human_mean):
    return float(np.sqrt(np.sum((grasp_fingertips[:, 2] - human_mean[:, 2]) ** 2)))

check_d_z(my_d_z)"""),
    md("""## What to notice

* The human data enter only through the five mean fingertip heights: a planner's grasp from any
  side at the right height scores well. That is what lets the robot pick a reachable grasp
  when the object turns, and also what lets a grasp from an unusual side win.
* Selection is a simple loop: rank, then the first reachable. How often the best grasps are
  unreachable depends on where the object stands; the explorer shows it.
* Where the most human-like grasps sit is where the participant held the object: Figure 3's
  "between the top and the center of mass" follows the human data, and with synthetic
  participants who have no preferred height it holds only for those who held high.
* Everything human here is synthetic (`graspviz.human.synthetic_recordings`, seed 0); the
  processing and rating code runs unchanged on real recordings."""),
    md("""This is the last lesson for now: back to the [tour](00_tour.ipynb), or try the full
app there with another object."""),
]
write(cells, "notebooks/08_human_like_selection.ipynb")
