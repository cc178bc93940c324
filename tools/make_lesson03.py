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
objects and ran **one principal component analysis per subject** on those static postures.
Their Table 2: the first component explained 63.9 % of the variance on average, the first
two 84.4 % (77.6 to 89.3 % per subject), three 90.8 %, four 94.9 %; no five-component figure
is published. Such coordinated patterns are called **postural synergies**. Seed 001 keeps
five components, citing later work for a plateau "at around five dimensions".

Seed 001 fits one such space **per grasp type** (tripod, surrounding, lateral, ...) on whole
reach-and-grasp trajectories of its nine subjects, pooled:

$$ \\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\,\\mathbf{g}, \\qquad
   \\mathbf{g} = \\mathbf{K}^\\top (\\mathbf{q} - \\mathbf{m}), $$

with $\\mathbf{m}$ the mean posture, $\\mathbf{K}$ the first five eigenvectors of the
postures' covariance and $\\mathbf{g} \\in \\mathbb{R}^5$ the **latent** (synergy)
coordinates. The robot's space is the PCA of the demonstrations mapped to its joints: index,
middle and ring joint angles copied directly, the thumb with an offset at its CMC joint
(the *correspondence problem*).

**The paper's robot and grasp types.** Seed 001 ran on DLR's *Rollin' Justin*, whose right
hand has four fingers and 12 degrees of freedom. graspviz has no model of that hand; the
**Allegro hand** (four fingers, 16 joints) stands in for it. The paper's taxonomy had
**twelve** grasp types (its Table I reports multi, tripod, surrounding and lateral);
graspviz has **seven** grasp spaces: six types of the GRASP taxonomy of Feix et al. (2016)
and `multi`, which pools them."""),
    md("""> **Synthetic data.** No human recordings can be downloaded here, so every grasp space in
> this lesson is fitted on **synthetic** demonstrations from
> `graspviz.demos.synthetic_demonstrations(grasp_type, n_subjects=9, n_per_subject=8,
> seed=0)` (model 4; every demonstration's `source` says so). They are not human data:
> they are grasps graspviz's human-like hand can perform on real objects, among them the
> parts of a mug (its body, its handle) at the sizes of the mugs lesson 06 grasps. **Power** grasps
> (surrounding, sphere, hook) place the object against the palm or under the fingers and
> **close the hand until its fingers touch it** (`graspviz.contact.close_coupled`: each
> finger's joints turn together until its links touch the object's signed distance).
> **Precision** grasps (tripod, pinch) put the thumb's pad and the opposing pads on the
> object by inverse kinematics (`graspviz.contact.reach`), the object between them;
> **lateral** (Feix: intermediate) presses the object between the thumb's pad and the side
> of the index finger. Subjects differ (their coupling of the DIP to the PIP, their spread,
> their thumb, where they hold the object), trials differ a little, and the joint angles
> carry marker noise of 0.3 degree. A trial whose grasp the hand could not perform (a pad
> off the object, a link inside it, two fingers overlapping, a joint at its limit) is drawn
> again. Choices of this model, not measurements: the fingers that do not touch the object
> open with the grip (0.6 degree per mm of its width), and the time course (minimum jerk,
> preshape at about 75 % of the movement). Real recordings load with
> `graspviz.demos.Demonstrations.load(path)` (`.npz` or CSV)."""),
    code("""%matplotlib inline
import numpy as np
import matplotlib.pyplot as plt
from graspviz import demos, robots, synergies
from graspviz.plots import synergies as splots

print("grasp spaces:", synergies.GRASP_TYPES)
for grasp_type in demos.SYNTHETIC_TYPES:
    print(f"  {grasp_type:12s} {demos.GRASP_CLASS[grasp_type]:12s} {demos.TAXONOMY[grasp_type]}")
multi = synergies.default_demonstrations("multi")
print("source of the data:", multi.source[0])"""),
    md("""## Demonstrations a hand could really perform

Every demonstration knows its object: `multi.object(i)` is a `graspviz.objects` shape in
the frame the wrist poses are given in. So you can check any grasp yourself with the hand's
forward kinematics and the object's signed distance. The tip frame lies on the distal
link's centre line, so a fingertip's *pad* is half the link's thickness nearer the surface.
Two demonstrations, drawn in their object's frame:"""),
    code("""from matplotlib.figure import Figure

fig = Figure(figsize=(10, 5), layout="constrained")
first = {g: multi.grasp_type.index(g) for g in ("surrounding", "pinch")}
for k, i in enumerate(first.values()):
    splots.grasp_on_object(multi, i, ax=fig.add_subplot(1, 2, k + 1, projection="3d"))
fig"""),
    md("""Now all of them. For power grasps: how far is every fingertip's pad from the surface, and
how many joint values sit within half a degree of a limit? For precision grasps: the
**aperture** between the thumb's pad and the opposing pads (the index; for the tripod the
centre of the index and middle pads) against the object's width along that line, measured
through the object's centre with its signed distance."""),
    code("""hand = robots.load_hand("humanlike")
pad = 0.5 * np.array([hand.link_thickness[f][-1] for f in hand.finger_names])

def chord(obj, direction):
    \"\"\"The object's width along `direction` through its centre (bisection on the distance).\"\"\"
    width = 0.0
    for sign in (1.0, -1.0):
        lo, hi = 0.0, 0.3
        for _ in range(50):
            mid = 0.5 * (lo + hi)
            inside = obj.signed_distance((obj.centre_of_mass + sign * mid * direction)[None])[0] <= 0
            lo, hi = (mid, hi) if inside else (lo, mid)
        width += lo
    return width

for grasp_type in demos.SYNTHETIC_TYPES:
    d = multi.select(grasp_type=grasp_type)
    fingers = [hand.finger_names.index(f) for f in demos.CONTACT_FINGERS[grasp_type]]
    gaps, misfit = [], []
    for i in range(d.n_demos):
        obj, T = d.object(i), splots.wrist_pose(d, i)
        tips = hand.fingertips(d.q[i, -1], T)
        gaps.append((obj.signed_distance(tips) - pad)[fingers])
        if grasp_type in demos.OPPOSING:
            opp = [hand.finger_names.index(f) for f in demos.OPPOSING[grasp_type]]
            centre = tips[opp].mean(axis=0)
            u = (centre - tips[0]) / np.linalg.norm(centre - tips[0])
            aperture = np.linalg.norm(centre - tips[0]) - pad[0] - pad[opp].mean()
            misfit.append(aperture - chord(obj, u))
    q = d.final_postures()
    at_limit = np.mean((q - hand.lower < np.radians(0.5)) | (hand.upper - q < np.radians(0.5)))
    line = (f"{grasp_type:12s} pads within {1e3 * np.max(np.abs(gaps)):.1f} mm of the surface, "
            f"{100 * at_limit:.1f} % of joint values at a limit")
    if misfit:
        line += f", aperture - width within {1e3 * np.max(np.abs(misfit)):.1f} mm"
    print(line)"""),
    md("""## Five sliders, two hands

The same five synergy sliders drive the human-like hand (left) and the Allegro hand (right),
each through its own grasp space. Move *synergy 1*: both hands open and close. Move
*synergy 2*: the grasp changes shape. Switch the grasp type and compare."""),
    code("""from graspviz.viz.lessons import SynergyComparison

SynergyComparison("surrounding")"""),
    md("""## The paper's Figure 3: hands along the first two components

Each panel is the Allegro hand at $\\mathbf{m} + \\mathbf{K}\\mathbf{g}$ with $g_1$ stepping
from left to right and $g_2$ from bottom to top (the other coordinates at 0)."""),
    code("""space = synergies.grasp_space("surrounding", hand="allegro")
print(space)
splots.synergy_grid(space, robots.load_hand("allegro"))"""),
    md("""## How much do five components explain?

Cumulative explained variance per grasp type, as seed 001 fits them: Allegro spaces, whole
trajectories of all subjects pooled (synthetic demonstrations). The star marks Santello et
al.'s 84.4 % for two components, measured another way (per subject, static postures)."""),
    code("""fig = splots.explained_variance(hand="allegro")
for grasp_type in synergies.GRASP_TYPES:
    r = synergies.grasp_space(grasp_type, "allegro").explained_variance_ratio
    print(f"{grasp_type:12s} PC1 {100 * r[0]:5.1f} %   PC1+2 {100 * r[:2].sum():5.1f} %   "
          f"PC1-5 {100 * r.sum():5.1f} %")
fig"""),
    md("""## Santello's analysis, done as he did it

One PCA **per subject**, on the **final postures** only, **across all the objects** that
subject grasped (here: the six types pooled, human-like hand). Each thin line is a subject;
the red stars are Santello et al.'s Table 2."""),
    code("""result = synergies.per_subject_variance(multi)
for s, n, c in zip(result.subjects, result.n_postures, 100 * result.cumulative):
    print(f"subject {s}: {n} postures   PC1 {c[0]:5.1f} %   PC1+2 {c[1]:5.1f} %   "
          f"PC1-3 {c[2]:5.1f} %   PC1-4 {c[3]:5.1f} %   PC1-5 {c[4]:5.1f} %")
mean = 100 * result.mean_cumulative
print(f"mean:      PC1 {mean[0]:5.1f} %   PC1+2 {mean[1]:5.1f} %   PC1-3 {mean[2]:5.1f} %   "
      f"PC1-4 {mean[3]:5.1f} %   (Santello: 63.9, 84.4, 90.8, 94.9)")
splots.subject_variance(result)"""),
    md("""## Why five components? Reconstruction error against their number

Explained variance says little about how *well* a posture is rebuilt. Here every final
posture is rebuilt from $k$ components and compared joint by joint (RMS over joints,
degrees). The blue curve rebuilds each subject from a space fitted on the *other* subjects
(leave one subject out), so a component only helps if it holds something the subjects share;
the grey curve fits everyone at once and must reach zero at twenty components. Look at how
much each added component still buys after five; the printout gives the numbers."""),
    code("""k, rms = synergies.reconstruction_error(multi)
for kk, e in zip(k[:10], rms[:10]):
    print(f"{kk:2d} components: {e:5.2f} deg RMS" + ("   <- seed 001's choice" if kk == 5 else ""))
print(f"going from 5 to 10 components lowers the error by {rms[4] - rms[9]:.2f} deg, "
      f"from 1 to 5 by {rms[0] - rms[4]:.2f} deg")
splots.reconstruction_error(multi)"""),
    md("""## Object size: a main source of variance

In human grasping the object's size shapes the hand most: a larger object, a wider grasp.
For each grasp type, the share of the final postures' variance that a straight line in the
object's size explains (least squares on the joint angles, summed over joints):"""),
    code("""shares = synergies.size_variance_shares(multi, degree=1)
for grasp_type, share in shares.items():
    print(f"{grasp_type:12s} {100 * share:5.1f} % of the final-posture variance")
splots.size_variance(shares)"""),
    md("""What the figures show, and why: in a power grasp the hand closes *on* the object, so
the object's radius sets how far every finger flexes. In a precision grasp only the opening
between the thumb and the opposing pads must follow the size; how each subject holds the
object (the grip point, the thumb's spare joint, the curl of the fingers off the object)
varies as well, so size explains less. The tripod's objects are also the smallest (radius
5 to 14 mm, a choice of the model), so its opening varies least: size explains least
there."""),
    md("""## The paper's Figure 5: latent trajectories

Projected into the grasp space, every demonstration's closing movement is a smooth, sigmoid
curve with a bell-shaped velocity. Shifted and scaled to run from 0 to 1, they look alike,
which is why one dynamic movement primitive per latent dimension can learn them
([lesson 05](05_dmps.ipynb))."""),
    code("""surrounding = synergies.default_demonstrations("surrounding")
splots.latent_trajectories(surrounding, space, components=(0, 1, 2))"""),
    md("""## Exercise: record your own grasp type

Seed 001 claims that *new grasp types can be trained within minutes*. Try it: in the app
below (the human-like hand), pose the hand with the joint sliders, for instance a **hook**
grasp (fingers curled at PIP and DIP, thumb relaxed), type a new grasp-type name, press
**Record**, change the pose a little and record again, three times or more. The count
shows at the button; each recording refits the grasp space on the spot, your type joins the
grasp-type menu, and the synergy sliders then move the hand inside *your* grasp space.
Press **Step** first to fit a built-in grasp space and try its sliders. Then press
**Check** below the app (or, in JupyterLab, run the cell after it). The worked solution,
done in code, stays hidden until you press **Show solution**."""),
    code("""from graspviz.controller import Controller
from graspviz.stages.grasp_space import GraspSpaceStage
from graspviz.viz import LESSON_03, App

app = App(Controller(stages=[GraspSpaceStage()], hand="humanlike", object="box"),
          sections=LESSON_03)
app"""),
    code("""from graspviz.exercises import check_record_exercise
from graspviz.exercises.synergies import RECORD_SOLUTION
from graspviz.viz.lessons import CheckButton

CheckButton(lambda: check_record_exercise(app, app.sections["record"].name_box.value, hand="allegro"),
            solution=RECORD_SOLUTION,
            explanation="What the joint sliders and the Record button call, from Python:")"""),
    code("""# in JupyterLab: run this cell after recording (the app brings its Record errors)
print(check_record_exercise(app, app.sections["record"].name_box.value, hand="allegro"))"""),
    md("""## What to notice

* On whole trajectories (seed 001's fit, the default) the first synergy's loadings have one
  sign on every finger's flexion joints: it closes the whole hand at once (a test checks
  this for every grasp type). On final postures that holds for the power grasps only: in a
  pinch, a larger object extends the index's PIP while its MCP flexes further, so the first
  component has both signs there (a test checks that too).
* Seed 001's spaces (per type, trajectories pooled over subjects) and Santello's (per
  subject, final postures across objects) answer different questions; compare their
  printouts above before comparing their percentages.
* A robot hand inherits the human's synergies only through the joint mapping: look at the
  Allegro thumb, whose mapping needed an offset (and here a gain) at its base.

**Next:** [Lesson 04 · Contact warping](04_contact_warping.ipynb) (seed 001, Sec. II-B) ·
back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/03_synergies.ipynb")
