"""The collision penalty of goal estimation (graspviz.goal.collisions): analytic depths on a
sphere, the Jacobian against central differences, and the fit keeping the links out."""

import numpy as np
import pytest

from graspviz.experiments import random_target_mugs
from graspviz.goal import contacts_for_hand, estimate_goal
from graspviz.goal.collisions import HandCollisions, pad_targets, penetration
from graspviz.goal.kinematics import LatentHand
from graspviz.objects import Mug, Sphere, pose_xyz_yaw
from graspviz.robots import load_hand
from graspviz.synergies import grasp_space
from graspviz.warping import SOURCE_MUG, reference_grasps, warp


@pytest.fixture(scope="module")
def hand():
    return load_hand("allegro")


def test_penetration_of_a_sphere_around_a_fingertip_is_its_radius_plus_the_links(hand):
    tip = hand.fingertips(hand.q_open)[1]                     # the index, palm frame
    r = hand.link_thickness["index"][-1] / 2
    far = Sphere(radius=0.01).with_pose(pose_xyz_yaw(1.0, 1.0, 1.0, 0.0))
    assert penetration(hand, hand.q_open, np.eye(4), far)["object"] == 0.0
    rho = 0.004
    ball = Sphere(radius=rho).with_pose(pose_xyz_yaw(*tip, 0.0))
    # the capsule's axis ends at the tip frame, inside the ball by rho, the capsule r beyond
    assert penetration(hand, hand.q_open, np.eye(4), ball)["object"] == pytest.approx(rho + r)
    # the open hand's fingers do not touch each other
    assert penetration(hand, hand.q_open, np.eye(4))["fingers"] == 0.0


def test_pad_targets_lie_half_a_link_out_along_the_normal(hand):
    ball = Sphere(radius=0.05)
    d = np.array([[1.0, 0, 0], [0, 1.0, 0], [0, 0, -1.0]])
    targets = pad_targets(hand, ball, 0.05 * d, ("thumb", "index", "middle"))
    assert np.allclose(targets, (0.05 + 0.0098) * d, atol=1e-8)


def test_the_penalty_jacobian_matches_central_differences(hand):
    space = grasp_space("tripod", "allegro")
    lh = LatentHand(hand, space, (0, 1, 2))
    mug = Mug().with_pose(pose_xyz_yaw(0.0, 0.0, 0.0, 0.3))
    pen = HandCollisions(lh, mug)
    rng = np.random.default_rng(1)
    checked = 0
    for _ in range(4):
        y = np.concatenate([rng.normal(0, 0.03, 3), rng.normal(0, 1, 3),
                            rng.normal(0, 0.3, space.n_components)])
        d, J = pen.residual_and_jacobian(y)
        J_fd = np.zeros_like(J)
        for k in range(len(y)):
            e = np.zeros(len(y))
            e[k] = 1e-6
            J_fd[:, k] = (pen.depths(lh.integrate(y, e)) - pen.depths(lh.integrate(y, -e))) / 2e-6
        deep = d > 1e-4          # away from the kink at zero depth
        checked += deep.sum()
        if deep.any():
            assert np.abs(J[deep] - J_fd[deep]).max() < 1e-6
        assert np.all(J[d == 0] == 0.0)
    assert checked > 20


def test_with_the_mug_as_obstacle_the_fit_keeps_the_links_out(hand):
    target = random_target_mugs(1, seed=0)[0]
    w = warp(SOURCE_MUG, target, n_points=500, seed=0)
    contacts, names = contacts_for_hand(hand, w.map_contacts(reference_grasps("tripod")))
    space = grasp_space("tripod", "allegro")
    free = estimate_goal(hand, space, contacts, fingers=names)
    held = estimate_goal(hand, space, contacts, fingers=names, obstacle=target)
    deep_free = penetration(hand, free.q, free.T_hand_to_world, target)
    deep_held = penetration(hand, held.q, held.T_hand_to_world, target)
    assert max(deep_free.values()) > 5e-3          # the pads half a link inside the mug
    assert max(deep_held.values()) < 2e-3
    # the errors are measured to the pad points, half a link out from the contacts
    aim = pad_targets(hand, target, contacts, names)
    tips = hand.fingertips(held.q, held.T_hand_to_world)[[hand.finger_names.index(f)
                                                          for f in names]]
    assert np.allclose(held.errors, np.linalg.norm(tips - aim, axis=1))
    assert held.mean_error < 5e-3


#: Table I's trial 14 (seed 0) of the multi space: the target mug and the warped reference
#: contacts on it (inputs), where every start of the fit at the default penalty ends with a
#: link 7.5 mm inside the mug.
TRIAL_14_MUG = Mug(radius=0.04620989313054688, height=0.08516412427877959,
                   handle_radius=0.02784430035312953, handle_thickness=0.010498218823341135,
                   wall=0.0045861230648127325, handle_shape="square").with_pose(np.array(
                       [[0.9286714555034268, -0.3709033940706756, 0.0, 0.5108181004346536],
                        [0.3709033940706756, 0.9286714555034268, 0.0, 0.1238843103651111],
                        [0.0, 0.0, 1.0, 0.03551379198214442], [0.0, 0.0, 0.0, 1.0]]))
TRIAL_14_CONTACTS = np.array([[0.5475834798722623, 0.11436889353314036, 0.07845040689208574],
                              [0.4744235964841666, 0.08918596417628784, 0.07509434928049818],
                              [0.4799848917606145, 0.08454745728594304, 0.047209111077125734],
                              [0.48356188440991466, 0.08225105720007334, 0.028512864196144155]])


def test_a_fit_that_ends_inside_the_mug_is_run_again_with_a_stiffer_penalty(hand):
    from graspviz.goal.collisions import DEFAULT_PENETRATION_LIMIT

    space = grasp_space("multi", "allegro")
    names = ("thumb", "index", "middle", "ring")
    goal = estimate_goal(hand, space, TRIAL_14_CONTACTS, fingers=names, obstacle=TRIAL_14_MUG)
    deep = max(penetration(hand, goal.q, goal.T_hand_to_world, TRIAL_14_MUG).values())
    assert deep <= DEFAULT_PENETRATION_LIMIT
    assert goal.starts > 4                      # the four starts, then again
    # without the escalation (a limit of a metre) the same fit stays deep
    stiff_off = estimate_goal(hand, space, TRIAL_14_CONTACTS, fingers=names,
                              obstacle=TRIAL_14_MUG, penetration_limit=1.0)
    assert stiff_off.starts == 4
    assert max(penetration(hand, stiff_off.q, stiff_off.T_hand_to_world,
                           TRIAL_14_MUG).values()) > 2e-3
