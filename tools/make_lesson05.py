"""Write notebooks/05_dmps.ipynb (outputs stripped). Run: python tools/make_lesson05.py"""

from lesson_writer import code, md, write

cells = [
    md("""# Lesson 05 · Movement primitives: the reach and grasp in a latent space (seed 001, Sec. II-C)

**The question.** Lesson 03 gave the robot a low-dimensional *grasp space*: five numbers
$\\mathbf{g}$ set all the hand's joints, $\\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\mathbf{g}$.
But a grasp is a *movement*: the arm carries the hand to the object while the fingers open
and close. How does the robot learn that movement from a few demonstrations and replay it to
a new object, with the fingers closing *while* the arm still moves? Seed 001 (Ben Amor et
al.) uses **dynamic movement primitives** (DMPs) in the latent space: one DMP per latent
coordinate, one for the wrist position and one for its orientation, all timed by one clock.

This lesson builds it up: one DMP on a 1-D movement, then the latent DMPs and the paper's
Figure 5, then the whole reach and grasp on a Panda arm with the Allegro hand."""),
    md("""## One DMP, in the paper's printed form

Seed 001 prints the DMP as

$$\\ddot{y} = \\alpha_z\\big(\\beta_z\\,\\tau^{-2}(g - y) - \\tau^{-1}\\dot{y}\\big) + a\\,\\tau^{-2}
f(x), \\qquad f(x) = \\frac{\\sum_{i=1}^N \\psi_i(x)\\,\\theta_i}{\\sum_{j=1}^N \\psi_j(x)},
\\qquad a = g - y_0,$$

a critically damped spring towards the goal $g$ ($\\beta_z = \\alpha_z/4$, here
$\\alpha_z = 25$) plus a **forcing term** $f$ that gives the movement its shape, written in
the **phase** $x$ of a *canonical system* that all DMPs share. $\\tau$ is the movement's
duration (seconds) and the amplitude $a$ scales the shape to any start and goal.

**graspviz's reading of the canonical system.** The paper prints $\\dot{x} = -\\tau x$; with
$\\tau$ a duration that would make longer movements' clocks run *faster*. graspviz uses
Ijspeert et al. (2013)'s $\\tau\\dot{x} = -\\alpha_x x$, $x(0) = 1$, so
$x(t) = e^{-\\alpha_x t/\\tau}$, with $\\alpha_x = \\ln 100$: the phase is 0.01 at $t = \\tau$.

**Which variant is this?** Substituting $z = \\tau\\dot{y}$ turns it into Ijspeert et al.
(2013)'s Eqs. 2.1-2.2, except that the paper's forcing term has no factor $x$. The
docstring of `graspviz.dmp.DMP` says what that changes; we see it below."""),
    code("""%matplotlib inline
import numpy as np
from graspviz import dmp
from graspviz.plots import dmp as dplots

# the demonstration: a minimum-jerk movement from 0 to 1 in 1 s, 101 samples
t = np.linspace(0.0, 1.0, 101)
y = (10 * t**3 - 15 * t**4 + 6 * t**5)[:, None]
one = dmp.DMP(1).fit(t, y)          # 30 basis functions by default
print(one)
rep = one.rollout()
print(f"reproduction RMS error: {np.sqrt(np.mean((rep.y - y) ** 2)):.2e} "
      f"(amplitude 1)")
for goal in (2.0, -0.5):
    r = one.rollout(goal=[goal])
    print(f"goal {goal:+.1f}: final error {abs(r.y[-1, 0] - goal):.1e}, "
          f"final speed {abs(r.yd[-1, 0]):.1e} /s")"""),
    md("""### The forcing term and the basis

`fit` computes, from the demonstration, the forcing target
$f_{target} = (\\tau^2\\ddot{y} - \\alpha_z(\\beta_z(g - y) - \\tau\\dot{y}))/a$ and regresses the
weights $\\theta_i$ on it.

**graspviz's choices** (the paper says only "Gaussian basis functions" and "regression"):
centres equally spaced in *time*, $c_i = e^{-\\alpha_x i/(N-1)}$; widths
$h_i = 1/(c_{i+1} - c_i)^2$, so neighbours cross at $e^{-1/4} \\approx 0.78$ of their peak;
the weights by *global* least squares on all samples at once (Ijspeert et al. also describe
locally weighted regression per basis function)."""),
    code("""dplots.forcing_and_basis(dmp.DMP(1, n_basis=10).fit(t, y), t, y)"""),
    md("""What the width rule changes: the same fit with narrower and wider Gaussians
(`width_factor` is $h_i (c_{i+1} - c_i)^2$)."""),
    code("""for n_basis in (5, 10, 30):
    row = []
    for wf in (0.25, 1.0, 4.0):
        d = dmp.DMP(1, n_basis=n_basis, width_factor=wf).fit(t, y)
        row.append(f"{np.sqrt(np.mean((d.rollout().y - y) ** 2)):.1e}")
    print(f"N = {n_basis:2d}: RMS error with width factor 0.25 / 1 / 4:  " + "  ".join(row))"""),
    md("""## Play with it

Sliders for the goal, the start, the duration $\\tau$ and the number of basis functions $N$.
The left plot is the forcing term with the basis, the right one the demonstration (grey), its
reproduction and the rollout with the sliders' start, goal and duration. Try the goal equal
to the start: $a = 0$ switches the forcing term off (it is multiplied by $a$, never divided
by it), so the DMP stays where it is, finite, and the demonstrated shape is lost."""),
    code("""from graspviz.viz.lessons import DMPExplorer

explorer = DMPExplorer()
explorer"""),
    md("""### Time scaling, and what the missing factor $x$ does

A rollout with $\\tau = 2$ is the $\\tau = 1$ rollout at half the speed. And after
$t = \\tau$ the paper's form keeps a forcing term $f(x) \\to f(0)$ (a mix of the last few
weights) instead of zero, so it drifts towards $g + a\\,f(0)/(\\alpha_z\\beta_z)$; with Ijspeert's
factor $x$ it would settle at $g$. Measured, for a far goal:"""),
    code("""fast, slow = one.rollout(tau=1.0), one.rollout(tau=2.0)
print("tau = 2 is tau = 1 stretched:", np.allclose(slow.y, fast.y) and
      np.allclose(slow.t, 2 * fast.t))
for n_basis in (10, 30, 50):
    d = dmp.DMP(1, n_basis=n_basis).fit(t, y)
    long = d.rollout(goal=[3.0], dt=0.01, n_steps=301)       # three times tau
    print(f"N = {n_basis}: error at t = tau {abs(long.y[100, 0] - 3) / 3:.1e}, "
          f"at 3 tau {abs(long.y[-1, 0] - 3) / 3:.1e} of the amplitude "
          f"(f(0) / (alpha_z beta_z) = {d.forcing(np.zeros(1))[0, 0] / (25 * 6.25):+.1e})")"""),
    md("""## Exercise: the forcing target yourself

`forcing_exercise_demo()` returns a demonstration `t, y` lasting $\\tau = 2$ s from
$y_0 = 0.2$ to $g = 0.7$. Compute its forcing target with $\\alpha_z = 25$,
$\\beta_z = 6.25$ (`np.gradient` gives the derivatives) and check it."""),
    code("""from graspviz.exercises import check_forcing_target, forcing_exercise_demo

t_ex, y_ex = forcing_exercise_demo()
my_forcing = None   # your array, one value per sample
check_forcing_target(my_forcing)"""),
    md("""## Latent-space DMPs and the paper's Figure 5

"We use a DMP for each of the latent space dimensions as well as DMPs for the wrist position
and orientation [...] learned from human demonstrations by first projecting the tracked
motions into the latent space" (Sec. II-C). `graspviz.dmp.LatentDMP(space)` does exactly
that on **one** canonical system: each demonstration's hand posture is projected,
$\\mathbf{g}(t) = \\mathbf{K}^T(\\mathbf{q}(t) - \\mathbf{m})$, every latent, position and
orientation trajectory is shifted and scaled to run from 0 to 1 over normalised time, and
each DMP learns the **mean** of these normalised trajectories (Figure 5).

> **Synthetic demonstrations.** No human recordings can be fetched here: the trajectories
> are graspviz's **synthetic** reach-and-grasp movements
> (`graspviz.dmp.reach_demonstrations`, built on `graspviz.demos.synthetic_demonstrations`,
> seed 0: a minimum-jerk reach from a relaxed hand to a preshape at about 75 % of the
> movement, then closing onto a grasp made with graspviz's kinematics on an object, and a
> minimum-jerk wrist transport). They are the same data the grasp spaces of lesson 03 are
> fitted on, mapped to the Allegro hand."""),
    code("""from graspviz.synergies import grasp_space

space = grasp_space("tripod", "allegro")
demos = dmp.reach_demonstrations("tripod")
print(demos.source)
print(f"{len(demos)} demonstrations, {demos.t.shape[1]} samples each, "
      f"{demos.durations.min():.2f}-{demos.durations.max():.2f} s")
latent = dmp.LatentDMP(space).fit(demos)
print(latent)
print("one canonical system for all:",
      all(d.canonical is latent.canonical for d in latent.dmps.values()))
dplots.figure5(latent)"""),
    md("""**graspviz's choice: which mean.** A demonstration that barely moves in a latent
dimension (the third to fifth components often move by a few hundredths of the first's
amplitude, with either sign) is *divided by almost nothing* when normalised: its curve
shoots off the plot, and it drags a plain mean with it. graspviz's default is the
least-squares common shape (the mean weighted by each demonstration's squared amplitude,
`weighting="amplitude"`). The paper's Fig. 5 shows the plain mean of the normalised curves;
`weighting="plain"` is that mean, over the demonstrations that move in the dimension by at
least a quarter of the one that moves most. That 25 % threshold (`min_fraction=0.25`) is
graspviz's choice: the paper gives no threshold. Both, for the first three dimensions:"""),
    code("""plain = dmp.LatentDMP(space).fit(demos, weighting="plain")
for k in range(3):
    a, p = latent.shapes["latent"], plain.shapes["latent"]
    print(f"dimension {k + 1}: {int(p.included[:, k].sum())} of {len(demos)} in the plain "
          f"mean; largest difference between the means {np.abs(a.mean[:, k] - p.mean[:, k]).max():.3f}")
dplots.figure5(plain)"""),
    md("""**graspviz's choice: the orientation.** Euler angles wrap at $\\pm\\pi$ and have
singularities, so the wrist orientation is a 3-D DMP on the rotation vector *relative to
the goal*, $\\mathbf{r}(t) = \\log(\\mathbf{R}_g^T\\mathbf{R}(t))$ (Pinocchio's `log3`), mapped
back with $\\mathbf{R} = \\mathbf{R}_g\\exp(\\mathbf{r})$: every output is a rotation and
$\\mathbf{r} = 0$ is the goal. (Ude et al. 2014's quaternion DMPs are another proper choice.)
The alternative, a DMP on yaw from $-170°$ to $+170°$, turns the long way round:"""),
    code("""import pinocchio as pin

R0, Rg = pin.exp3(np.array([0, 0, np.radians(-170)])), pin.exp3(np.array([0, 0, np.radians(170)]))
ours = latent.orientation.rollout(R0=R0, R_goal=Rg)
turn = max(np.linalg.norm(pin.log3(R0.T @ R)) for R in ours.R)
yaw = dmp.DMP(1).fit(t, y).rollout(y0=[np.radians(-170)], goal=[np.radians(170)])
print(f"log-map DMP: turns at most {np.degrees(turn):.0f} degrees; "
      f"Euler-yaw DMP: sweeps {np.degrees(np.ptp(yaw.y)):.0f} degrees")
Rs = ours.R
print("all rotations:", np.allclose(np.einsum("tji,tjk->tik", Rs, Rs), np.eye(3)),
      np.allclose(np.linalg.det(Rs), 1.0))"""),
    md("""## The reach and grasp on Panda + Allegro

`graspviz.dmp.reach_and_grasp(robot, latent_dmp, T_wrist_goal, g_goal)` makes the wrist goal
the goal of the wrist DMPs and the latent goal the goal of the latent DMPs, rolls them out on
the one phase, maps the hand back with $\\mathbf{q} = \\mathbf{m} + \\mathbf{K}\\mathbf{g}$, and has
the arm follow the wrist by **differential inverse kinematics** (damped least-squares steps
with Pinocchio's frame Jacobian at every sample, joint limits kept by an active set), then
lifts 10 cm. Here the goal is graspviz's **default** (the palm facing down 5 cm above the
object, the latent goal at the space's mean); lesson 06 estimates the goal from warped
contacts instead (Sec. II-D). Because the phase is shared, the fingers close while the arm is
still moving:"""),
    code("""from graspviz.controller import Controller

ctrl = Controller(robot="panda+allegro", grasp_type="tripod")
result = ctrl.run_stage("rollout")
reach = result.reach
print(result.goal_source)
print(f"wrist at the grasp: {1000 * reach.position_error:.3f} mm and "
      f"{np.degrees(reach.rotation_error):.3f} degrees from its goal; largest tracking "
      f"error on the way {1000 * reach.max_tracking_error:.3f} mm")
lo, hi = ctrl.robot_model.model.lowerPositionLimit, ctrl.robot_model.model.upperPositionLimit
print("every joint within its limits:", bool(np.all((reach.q >= lo) & (reach.q <= hi))))
dplots.synchronisation(reach)"""),
    md("""Press **Run reach and grasp** to run it in the 3-D view: the arm reaches, the hand
closes on the way, and it lifts. The wrist's path is drawn coloured by phase (blue at the
start, red as the phase decays); the frame at its end is the goal. The viewer's *Save HTML*
keeps the animation as a standalone page."""),
    code("""from graspviz.viz.lessons import ReachExplorer

reach_panel = ReachExplorer()
reach_panel"""),
    md("""## What to notice

* The DMP is a spring with a learned push: the push $a f(x)$ scales with the amplitude, so a
  new goal gives the same shape, stretched; a new $\\tau$ the same movement, slower or faster.
* One canonical system times everything: the hand's latent coordinates, the wrist position and
  its orientation share $x(t)$, so the preshape and the closing keep their place in the reach.
* The DMP learns from the *mean* normalised trajectory (Figure 5): how that mean is taken is
  a choice once some demonstrations barely move.
* Timings: `python benchmarks/bench_dmp.py` (a DMP's fit and rollout beside the
  `movement_primitives` package, the latent DMP and the reach and grasp).

Next: [lesson 06, goal estimation](06_goal_estimation.ipynb): the wrist pose and the latent
goal from warped contact points, the over-constrained inverse kinematics of Sec. II-D."""),
    md("""Back to the [tour](00_tour.ipynb)."""),
]
write(cells, "notebooks/05_dmps.ipynb")
