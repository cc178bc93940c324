"""Issue 9 (items 7 and 8): every synthetic grasp is one the hand could really perform.

Checked with the hand's forward kinematics (``hand.fingertips``, ``hand.joint_centres``)
at the last sample of each demonstration, its wrist pose, and the object it grasps
(``Demonstrations.object(i)``) through its signed distance, never with the generator's
own variables. A fingertip's pad: the tip frame lies on the distal link's centre line, so
the pad's distance from the surface is ``signed_distance(tip) - t_distal / 2``.
"""

import numpy as np
import pinocchio as pin
import pytest

from graspviz import demos, robots

TOL = 3e-3            # issue 9: 3 mm
LIMIT = np.radians(0.5)  # a joint value this close to a limit "sits at the limit"


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


@pytest.fixture(scope="module")
def multi():
    return demos.synthetic_demonstrations("multi")


def _wrist(d, i):
    return pin.XYZQUATToSE3(d.wrist[i, -1]).homogeneous


def _pads(hand, d, i):
    """Each finger's pad distance from demonstration i's object, m, and the fingertips."""
    tips = hand.fingertips(d.q[i, -1], _wrist(d, i))
    half = 0.5 * np.array([hand.link_thickness[f][-1] for f in hand.finger_names])
    return d.object(i).signed_distance(tips) - half, tips


def _links(hand, d, i):
    """Per finger, the smallest clearance of its links (capsules) from the object, m."""
    obj, out = d.object(i), {}
    u = np.linspace(0.0, 1.0, 25)[:, None]
    for finger, pts in hand.joint_centres(d.q[i, -1], _wrist(d, i)).items():
        pts = pts[-4:]  # the closing joints' centres and the tip
        half = 0.5 * np.array(hand.link_thickness[finger][-3:])
        out[finger] = min(float((obj.signed_distance(a + (b - a) * u) - t).min())
                          for a, b, t in zip(pts[:-1], pts[1:], half, strict=True))
    return out


def _chord_between(obj, a, b, n=20001):
    """The length (m) of the segment from ``a`` to ``b`` that lies inside the object
    (the width the pads hold between them: for a mug's handle, its tube alone)."""
    s = np.linspace(0.0, 1.0, n)[:, None]
    inside = obj.signed_distance(a + (b - a) * s) < 0.0
    return float(inside.mean() * np.linalg.norm(b - a))


def test_the_taxonomy_decides_power_and_precision_per_type():
    # Feix et al. 2016: wraps and the power sphere and hook are power grasps, the tripod
    # and the palmar pinch precision grasps, the lateral grasp intermediate
    assert {g for g, c in demos.GRASP_CLASS.items() if c == "power"} == {
        "surrounding", "sphere", "hook"}
    assert {g for g, c in demos.GRASP_CLASS.items() if c == "precision"} == {"tripod", "pinch"}
    assert demos.GRASP_CLASS["lateral"] == "intermediate"
    for g in ("surrounding", "sphere"):
        assert set(demos.CONTACT_FINGERS[g]) == set(robots.load_hand("humanlike").finger_names)
    assert set(demos.CONTACT_FINGERS["hook"]) == set(demos.FINGERS)  # Feix's hook: no thumb


@pytest.mark.parametrize("grasp_type", ["surrounding", "sphere", "hook"])
def test_every_fingertip_of_a_power_grasp_rests_on_the_object(hand, multi, grasp_type):
    d = multi.select(grasp_type=grasp_type)
    worst_pad, worst_link = 0.0, 0.0
    for i in range(d.n_demos):
        # a hook through a mug's handle: the index and middle pass through it and rest on
        # the body, the ring and little do not fit (demos.CONTACT_FINGERS_ON)
        fingers = demos.contact_fingers(grasp_type, d.object_name[i])
        rows = [hand.finger_names.index(f) for f in fingers]
        pads, _ = _pads(hand, d, i)
        worst_pad = max(worst_pad, float(np.abs(pads[rows]).max()))
        worst_link = min(worst_link, min(_links(hand, d, i).values()))
    assert worst_pad <= TOL, f"a pad {1e3 * worst_pad:.2f} mm from the surface"
    assert worst_link >= -TOL, f"a link {1e3 * -worst_link:.2f} mm inside the object"


@pytest.mark.parametrize("grasp_type", demos.SYNTHETIC_TYPES)
def test_fewer_than_two_percent_of_joint_values_sit_at_a_limit(hand, multi, grasp_type):
    q = multi.select(grasp_type=grasp_type).final_postures()
    at_limit = (q - hand.lower < LIMIT) | (hand.upper - q < LIMIT)
    assert at_limit.mean() < 0.02, dict(zip(multi.joint_names, at_limit.sum(0), strict=True))


@pytest.mark.parametrize("grasp_type", ["tripod", "pinch"])
def test_a_precision_grasps_aperture_is_the_objects_width(hand, multi, grasp_type):
    d = multi.select(grasp_type=grasp_type)
    opposing = [hand.finger_names.index(f) for f in demos.OPPOSING[grasp_type]]
    half = 0.5 * np.array([hand.link_thickness[f][-1] for f in hand.finger_names])
    misfit, widths = [], []
    for i in range(d.n_demos):
        pads, tips = _pads(hand, d, i)
        assert np.abs(pads[[0, *opposing]]).max() <= TOL   # thumb and opposing pads on it
        centre = tips[opposing].mean(axis=0)
        aperture = np.linalg.norm(centre - tips[0]) - half[0] - half[opposing].mean()
        width = _chord_between(d.object(i), tips[0], centre)
        misfit.append(aperture - width)
        widths.append(width)
    assert np.max(np.abs(misfit)) <= TOL, f"worst misfit {1e3 * np.max(np.abs(misfit)):.2f} mm"
    # and the width is the one the demonstration names: twice its object_size
    assert np.allclose(widths, 2 * d.object_size, atol=TOL)


def test_a_lateral_grasp_presses_the_object_against_the_side_of_the_index(hand, multi):
    d = multi.select(grasp_type="lateral")
    for i in range(d.n_demos):
        pads, _ = _pads(hand, d, i)
        links = _links(hand, d, i)
        assert abs(pads[0]) <= TOL                # the thumb's pad on one face
        assert abs(links["index"]) <= TOL         # the index's side on the other
        assert min(links.values()) >= -TOL


def test_the_fingers_that_touch_nothing_stay_out_of_the_object(hand, multi):
    worst = min(min(_links(hand, multi, i).values()) for i in range(0, multi.n_demos, 3))
    assert worst >= -TOL
