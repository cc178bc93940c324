"""Shared fixtures of the goal-estimation tests: the Allegro hand and synthetic goals."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspviz.goal import LatentHand, downward_start
from graspviz.robots import load_hand
from graspviz.synergies import grasp_space


@pytest.fixture(scope="session")
def allegro():
    return load_hand("allegro")


def _synthetic_goal(hand, space, seed: int, tilt_deg: float = 90.0):
    """A known wrist pose and latent vector and the contacts they give (synthetic, seeded).

    ``g`` ~ N(0, diag(explained variance)) clipped into the space's range; the wrist is
    the downward hand turned by a uniform yaw and tilted about a random horizontal axis
    by up to ``tilt_deg`` (up to horizontal for 90), at a uniform position in a 60 cm cube.
    """
    rng = np.random.default_rng(seed)
    g = np.clip(rng.normal(size=space.n_components) * np.sqrt(space.explained_variance),
                space.latent_lower, space.latent_upper)
    lh = LatentHand(hand, space, range(len(hand.finger_names)))
    R0 = Rotation.from_rotvec(downward_start(lh, np.zeros((4, 3)))[3:6])
    yaw = Rotation.from_rotvec([0.0, 0.0, rng.uniform(-np.pi, np.pi)])
    axis = rng.normal(size=3)
    axis[2] = 0.0
    tilt = Rotation.from_rotvec(axis / np.linalg.norm(axis)
                                * rng.uniform(0.0, np.radians(tilt_deg)))
    y = np.concatenate([rng.uniform(-0.3, 0.3, 3), (tilt * yaw * R0).as_rotvec(), g])
    return y, lh.fingertips(y)


@pytest.fixture(scope="session")
def spaces():
    return {t: grasp_space(t, "allegro") for t in ("multi", "tripod", "surrounding", "lateral")}


@pytest.fixture(scope="session")
def synthetic_goal():
    """:func:`_synthetic_goal`: ``(y (11,), contacts (4, 3))`` of a seeded known goal."""
    return _synthetic_goal
