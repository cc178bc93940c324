"""The generator's hook through a mug's handle (graspviz.demos.placements._through_handle).

Checked on the shipped hook demonstrations of the mug handle (with their marker noise),
from the hand's forward kinematics at the last sample, the wrist pose and the mug's signed
distance, never with the generator's own variables: the index and middle pass through the
handle's opening with the backs of their proximal phalanges on the inner side of its tube
and their pads on the body, the palm rests on the body, and the hold (every link sample
and palm point within 1 mm, projected onto the surface) is in force closure at mu = 0.5.
"""

import numpy as np
import pinocchio as pin
import pytest
from epsilon_bounds import epsilon_at_least
from scipy.optimize import linprog

from graspviz import demos, quality, robots
from graspviz.demos.shipped import shipped_demonstrations

TOUCH = 1e-3


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


@pytest.fixture(scope="module")
def hooks():
    d = shipped_demonstrations("hook")
    assert d is not None
    rows = [i for i, n in enumerate(d.object_name) if n == "mug handle"]
    return d, rows


def _outward(obj, p, h=1e-6):
    g = np.column_stack([(obj.signed_distance(p + h * e) - obj.signed_distance(p - h * e))
                         / (2 * h) for e in np.eye(3)])
    return g / np.linalg.norm(g, axis=1, keepdims=True)


def _touching(hand, d, i, n=40):
    """Points of the hand within TOUCH of demonstration i's mug, projected onto it, their
    normals and labels ("index 0": the index's proximal link, ..., "palm")."""
    obj, q = d.object(i), d.q[i, -1]
    T = pin.XYZQUATToSE3(d.wrist[i, -1]).homogeneous
    pts, labels = [], []
    u = np.linspace(0.0, 1.0, n)[:, None]
    for f in hand.finger_names:
        c = hand.joint_centres(q, T)[f]
        th = hand.link_thickness[f][-(len(c) - 1):]
        for k, (a, b, t) in enumerate(zip(c[:-1], c[1:], th, strict=True)):
            s = a + (b - a) * u
            near = obj.signed_distance(s) - t / 2 < TOUCH
            pts.append(s[near])
            labels += [f"{f} {k}"] * int(near.sum())
    gx, gy = np.meshgrid(np.linspace(0, 0.075, 24), np.linspace(-0.049, 0.0355, 24))
    face = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, -hand.palm_thickness / 2)])
    face = face @ T[:3, :3].T + T[:3, 3]
    near = obj.signed_distance(face) < TOUCH
    pts.append(face[near])
    labels += ["palm"] * int(near.sum())
    p = np.vstack(pts)
    for _ in range(4):
        p = p - obj.signed_distance(p)[:, None] * _outward(obj, p)
    return p, _outward(obj, p), np.array(labels)


def test_the_hook_covers_the_mug_handles_of_the_family(hooks):
    d, rows = hooks
    assert {("mug handle", 0.005), ("mug handle", 0.006)} <= set(demos.OBJECTS["hook"])
    assert len(rows) >= 18 and set(np.asarray(d.subject)[rows]) == set(range(9))
    assert demos.contact_fingers("hook", "mug handle") == ("index", "middle")
    assert demos.contact_fingers("hook", "bag handle") == demos.CONTACT_FINGERS["hook"]


def test_index_and_middle_pass_through_the_handle_and_rest_on_the_body(hand, hooks):
    d, rows = hooks
    names = list(hand.finger_names)
    for i in rows:
        mug = d.object(i)
        p, n, labels = _touching(hand, d, i)
        handle = mug.on_handle(p)
        for f in ("index", "middle"):
            # the back of the proximal phalanx on the handle's tube, on its inner side:
            # the tube's outward normal there points back towards the body (mug -x)
            back = labels == f"{f} 0"
            assert back.any() and handle[back].all(), (i, f)
            assert np.all(n[back, 0] < -0.3), (i, f, n[back])
            # and its pad on the body
            T = pin.XYZQUATToSE3(d.wrist[i, -1]).homogeneous
            tip = hand.fingertips(d.q[i, -1], T)[names.index(f)]
            pad = mug.signed_distance(tip[None])[0] - hand.link_thickness[f][-1] / 2
            assert abs(pad) <= 1.5e-3, (i, f, pad)     # 1 mm, plus the marker noise
            assert not mug.on_handle(tip[None])[0]
        # the palm's face rests on the body, not on the handle
        palm = labels == "palm"
        assert palm.any() and not handle[palm].any(), i


def _unresisted(p, n, mu=0.5):
    """The LP of a separating wrench: max over unit-box w of min_i g_i . w <= 0 means no
    contact wrench g_i has a positive component along w (returns w, max_i g_i . w)."""
    W = quality.contact_wrenches(p, n, mu)
    res = linprog(np.r_[np.zeros(6), 1.0], A_ub=np.hstack([W, -np.ones((len(W), 1))]),
                  b_ub=np.zeros(len(W)), bounds=[(-1, 1)] * 6 + [(None, None)],
                  method="highs")
    return res.x[:6], res.x[6]


def test_every_hook_of_a_handle_is_in_force_closure_and_the_palm_is_why(hand, hooks):
    d, rows = hooks
    for i in rows:
        p, n, labels = _touching(hand, d, i)
        eps = epsilon_at_least(p, n, groups=labels)  # so the whole set's epsilon is above
        assert quality.force_closure(p, n, 0.5) and eps > 0.05, (i, eps)
        # the four fingers alone (the backs on the tube push it out, the pads push the body
        # in and towards the wrist): nothing pushes the mug away from the wrist, along the
        # fingers' proximal phalanges; the palm on the body beside the handle does (and in
        # a few trials the thumb's side on the rim)
        fingers = np.array([lb.split()[0] in demos.FINGERS for lb in labels])
        assert quality.epsilon(p[fingers], n[fingers], 0.5) == 0.0
        w, top = _unresisted(p[fingers], n[fingers])
        assert top <= 1e-9
        T = pin.XYZQUATToSE3(d.wrist[i, -1]).homogeneous
        along = T[:3, 0]                      # the palm's +x: from the wrist to the fingers
        assert w[:3] @ along > 0.2, (i, w)
