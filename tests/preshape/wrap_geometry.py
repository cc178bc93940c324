"""Independent 3-D geometry for the preshape tests (numpy only, no use of the projected plane).

Shared by the tests of :mod:`graspviz.preshape.contact` and :mod:`graspviz.preshape.planar`:
axis distances, finger frames and the straight rest of a finger computed directly in 3-D,
and the no-penetration check of a :class:`graspviz.preshape.Wrap` built on them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspviz.preshape import HandParams, Wrap


def axis_distance(points: np.ndarray, wrap: Wrap) -> np.ndarray:
    """Distance of points (..., 3) to the object's axis line, m."""
    d = points - wrap.axis_point
    e = wrap.axis_direction / np.linalg.norm(wrap.axis_direction)
    return np.linalg.norm(d - (d @ e)[..., None] * e, axis=-1)


def finger_frame(inclination: float) -> tuple[np.ndarray, np.ndarray]:
    """Finger direction in the palm (paper frame) and palmar direction."""
    return np.array([math.cos(inclination), -math.sin(inclination), 0.0]), np.array([0, 0, 1.0])


def straight_rest(mcp, u, n, lengths, start_angles_sum, joint_index, joints, theta):
    """Joint positions of one finger when joint ``joint_index`` is at ``theta`` and the rest
    of the finger is straight (brute force, 3-D)."""
    pts = [joints[k] for k in range(joint_index + 1)]
    phi = start_angles_sum + theta
    p = joints[joint_index].copy()
    for k in range(joint_index, 3):
        p = p + lengths[k] * (math.cos(phi) * u + math.sin(phi) * n)
        pts.append(p)
    return np.array(pts)


def link_min_distances(pts: np.ndarray, wrap: Wrap, n_samples: int = 400) -> np.ndarray:
    """Minimum axis distance along each of the three links (polyline pts (4, 3)), m."""
    t = np.linspace(0.0, 1.0, n_samples)[:, None]
    return np.array(
        [axis_distance(pts[k] + t * (pts[k + 1] - pts[k]), wrap).min() for k in range(3)]
    )


def link_bounds(radius: float, params: HandParams) -> np.ndarray:
    return radius + 0.5 * params.link_thickness


def check_no_penetration(wrap: Wrap, radius: float, params: HandParams):
    d = axis_distance(wrap.joints, wrap)  # (4, 4), independent of wrap.distances
    np.testing.assert_allclose(d, wrap.distances, atol=1e-12)
    assert np.all(d >= wrap.bounds - 1e-6)
    for i in range(4):
        gaps = link_min_distances(wrap.joints[i], wrap) - link_bounds(radius, params)
        assert np.all(gaps >= -1e-6)
    # the palm lies on the cylinder: its centre plane (CMC, MCPs) is r + t0/2 from the axis
    h0 = radius + 0.5 * params.palm_thickness
    assert wrap.axis_point[2] - wrap.cmc[2] == pytest.approx(h0)
    np.testing.assert_allclose(wrap.joints[:, 0, 2], wrap.cmc[2])

