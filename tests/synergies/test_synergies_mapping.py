"""Human-to-robot mapping (graspviz.synergies.mapping): direct joints, thumb offset, limits."""

import numpy as np
import pytest

from graspviz import demos, robots, synergies


def test_mapping_to_allegro_stays_within_limits_for_every_demonstration():
    allegro = robots.load_hand("allegro")
    d = synergies.default_demonstrations("multi")
    q, clipped = synergies.map_to_robot(d.q, "allegro", return_clipped=True)
    assert q.shape == (d.n_demos, d.n_steps, 16) and clipped == []
    assert np.all(q >= allegro.lower) and np.all(q <= allegro.upper)


def test_mapping_is_direct_for_fingers_with_an_offset_at_the_thumb_cmc():
    names = demos.human_joints()[0]
    allegro = robots.load_hand("allegro")
    qh = np.radians(np.linspace(5, 40, 20))
    qr = synergies.map_to_robot(qh, allegro)
    for human, robot in [("index_mcp", "joint_1.0"), ("middle_pip", "joint_6.0"),
                         ("ring_dip", "joint_11.0"), ("index_mcp_abd", "joint_0.0")]:
        assert qr[allegro.q_index(robot)] == pytest.approx(qh[names.index(human)])
    thumb = qr[allegro.q_index("joint_12.0")] - qh[names.index("thumb_cmc_abd")]
    assert abs(thumb) > np.radians(5)  # the thumb's CMC is offset
    out, clipped = synergies.map_to_robot(np.full(20, 1.55), "allegro", return_clipped=True)
    assert "joint_13.0" in clipped and np.all(out <= allegro.upper)
    with pytest.raises(ValueError, match=r"q_human must have shape \(\.\.\., 20\)"):
        synergies.map_to_robot(np.zeros(16), "allegro")
