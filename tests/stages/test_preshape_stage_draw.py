"""What the preshape stage draws beside a robot: its optimum as a hand of its own, told
apart from the arm's hand (translucent, labelled), and nothing of the kind without a robot."""

import numpy as np
import pytest

from graspviz import Controller
from graspviz.stages.preshape import GHOST_COLOR, GHOST_OPACITY


def test_beside_a_robot_the_optimum_is_a_translucent_labelled_hand():
    c = Controller(robot="panda+allegro")
    c.run_stage("preshape")
    scene = c.scene()
    ghost, arm = scene.get("preshape/hand"), scene.get("robot")
    assert ghost.opacity == pytest.approx(GHOST_OPACITY) and GHOST_OPACITY < 1.0 == arm.opacity
    assert np.allclose(ghost.color, GHOST_COLOR) and arm.color is None
    assert scene.get("preshape/label").text.startswith("preshape optimum (translucent")


def test_the_hand_alone_moves_to_the_optimum_itself():
    c = Controller(hand="allegro")
    c.run_stage("preshape")
    scene = c.scene()
    assert "preshape/hand" not in scene.names()
    assert scene.get("preshape/label").text.startswith("objective ")
    np.testing.assert_allclose(scene.get("hand").q, c.results["preshape"].wrap.q)
