"""The reference grasps are demonstrations of the generator on the source mug and real
grasps (forward kinematics, signed distance, graspviz.quality); the mug family is valid, including
the square handle (checked against the signed distance and a grid integration)."""

import numpy as np
import pytest
from epsilon_bounds import epsilon_at_least

from graspviz import objects as O
from graspviz import robots
from graspviz.errors import InputError
from graspviz.synergies import GRASP_TYPES
from graspviz.warping import (
    SOURCE_MUG,
    box_family,
    cylinder_family,
    family,
    mug_family,
    reference_grasps,
)


@pytest.fixture(scope="module")
def grasps():
    return reference_grasps()


@pytest.fixture(scope="module")
def hand():
    return robots.load_hand("humanlike")


def capsule_clearance(hand, q, T, obj, finger, n=25):
    """Smallest signed distance minus half thickness along a finger's links (independent of
    close_hand's own sampling)."""
    centres = hand.joint_centres(q, T)[finger]
    thickness = hand.link_thickness[finger][-(len(centres) - 1):]
    u = np.linspace(0.0, 1.0, n)[:, None]
    return min(float(np.min(obj.signed_distance(a + (b - a) * u))) - t / 2
               for a, b, t in zip(centres[:-1], centres[1:], thickness, strict=True))


def pads(hand, g):
    """Per contact finger, the gap (m) between its pad and the mug from the hand's forward
    kinematics: the fingertip frame's signed distance less half the distal link's
    thickness; lateral's index (it holds with its side): its links' smallest clearance."""
    tips = hand.fingertips(g.q, g.T_hand_to_world)
    out = []
    for f in g.fingers:
        if g.grasp_type == "lateral" and f == "index":
            out.append(capsule_clearance(hand, g.q, g.T_hand_to_world, SOURCE_MUG, f, 60))
        else:
            tip = tips[list(hand.finger_names).index(f)]
            out.append(float(SOURCE_MUG.signed_distance(tip[None])[0])
                       - hand.link_thickness[f][-1] / 2)
    return np.array(out)


def outward(p, h=1e-6):
    g = np.column_stack([(SOURCE_MUG.signed_distance(p + h * e)
                          - SOURCE_MUG.signed_distance(p - h * e)) / (2 * h) for e in np.eye(3)])
    return g / np.linalg.norm(g, axis=1, keepdims=True)


def touching(hand, g, n=40, tol=1e-3, palm=True, fingers=None):
    """Every point of the hand (link capsules sampled at ``n`` points, a 24 x 24 grid on
    the palm's face) within ``tol`` of the mug, projected onto the surface, and the normals
    (``palm=False``: the links alone; ``fingers``: those fingers' links, default all)."""
    T = g.T_hand_to_world
    pts = []
    for finger in fingers or hand.finger_names:
        c = hand.joint_centres(g.q, T)[finger]
        th = hand.link_thickness[finger][-(len(c) - 1):]
        u = np.linspace(0.0, 1.0, n)[:, None]
        for a, b, t in zip(c[:-1], c[1:], th, strict=True):
            s = a + (b - a) * u
            d = SOURCE_MUG.signed_distance(s) - t / 2
            pts.append(s[d < tol])
    gx, gy = np.meshgrid(np.linspace(0, 0.075, 24), np.linspace(-0.049, 0.0355, 24))
    face = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, -hand.palm_thickness / 2)])
    face = face @ T[:3, :3].T + T[:3, 3]
    if palm:
        pts.append(face[SOURCE_MUG.signed_distance(face) < tol])
    p = np.vstack(pts)
    for _ in range(4):
        p = p - SOURCE_MUG.signed_distance(p)[:, None] * outward(p)
    return p, outward(p)


@pytest.mark.parametrize("grasp_type, most", [("tripod", 4), ("surrounding", 30)])
def test_the_thinned_epsilon_is_a_lower_bound(grasps, hand, grasp_type, most):
    """On two touching hands whose whole epsilon is cheap (8 and 233 points)."""
    from graspviz import quality

    p, n = touching(hand, grasps[grasp_type])
    whole = quality.epsilon(p, n, 0.5)
    assert epsilon_at_least(p, n, most=len(p)) == pytest.approx(whole, rel=1e-9)
    assert 0.0 < epsilon_at_least(p, n, most=most) < whole
    halves = np.arange(len(p)) % 2                   # every k-th of each of two groups
    assert epsilon_at_least(p, n, most=len(p), groups=halves) == pytest.approx(whole,
                                                                                rel=1e-9)
    assert epsilon_at_least(p, n, most=most, groups=halves) <= whole * (1 + 1e-9)


def test_one_grasp_per_type_each_a_generator_demonstration_on_the_source_mug(grasps, hand):
    from graspviz.demos.feasible import grasp_faults

    assert list(grasps) == list(GRASP_TYPES)
    for name, g in grasps.items():
        assert g.grasp_type == name and g.hand == "humanlike" and g.object is SOURCE_MUG
        generator_type, part, subject = g.demo
        assert generator_type == (name if name != "multi" else "surrounding")
        assert part in ("mug", "mug handle", "mug top") and subject >= 0
        assert g.contacts.shape == g.normals.shape == (len(g.fingers), 3)
        # the generator's own feasibility checks pass on the source mug
        T_object_in_palm = np.linalg.inv(g.T_hand_to_world)[None]
        assert grasp_faults(hand, generator_type, g.q[None], T_object_in_palm,
                            [SOURCE_MUG], object_names=[part])[0] == 0, name
    # the hook's: the index and middle through the handle (graspviz.demos.CONTACT_FINGERS_ON)
    assert grasps["hook"].demo[:2] == ("hook", "mug handle")
    assert grasps["hook"].fingers == ("index", "middle")


def test_fingertips_on_the_surface_within_1_mm_by_forward_kinematics(grasps, hand):
    for name, g in grasps.items():
        assert np.all(np.abs(pads(hand, g)) <= 1e-3), (name, pads(hand, g))
        assert np.all(np.abs(SOURCE_MUG.signed_distance(g.contacts)) < 1e-6)
        step = SOURCE_MUG.signed_distance(g.contacts + 1e-4 * g.normals)
        assert np.all(step > 0.5e-4)  # outward normals
        # each contact is within its finger's reach of the fingertip frame
        centres = hand.joint_centres(g.q, g.T_hand_to_world)
        for k, finger in enumerate(g.fingers):
            reach = sum(np.linalg.norm(np.diff(centres[finger][-4:], axis=0), axis=1))
            assert np.linalg.norm(g.contacts[k] - g.fingertips[k]) <= reach, name


def test_no_finger_inside_another_using_the_links_thickness(grasps, hand):
    u = np.linspace(0.0, 1.0, 30)[:, None]

    def capsules(g, finger):
        c = hand.joint_centres(g.q, g.T_hand_to_world)[finger]
        th = hand.link_thickness[finger][-(len(c) - 1):]
        return [(a + (b - a) * u, t / 2) for a, b, t in zip(c[:-1], c[1:], th, strict=True)]

    names = list(hand.finger_names)
    for name, g in grasps.items():
        for i, f in enumerate(names):
            for other in names[i + 1:]:
                gap = min(float(np.min(np.linalg.norm(p[:, None] - r[None], axis=-1))) - a - b
                          for p, a in capsules(g, f) for r, b in capsules(g, other))
                assert gap > -5e-4, (name, f, other, gap)


@pytest.mark.parametrize("grasp_type", GRASP_TYPES)
def test_force_closure_at_mu_one_half_from_the_touching_hand(grasps, hand, grasp_type):
    from graspviz import quality

    g = grasps[grasp_type]
    p, n = touching(hand, g)
    assert quality.force_closure(p, n, 0.5)
    assert epsilon_at_least(p, n) > 0.01      # so the whole touching hand's epsilon is
    # epsilon > 0 is decided by the exact closure test (graspviz.quality.epsilon)
    assert g.epsilon > 0.01 and quality.force_closure(g.hold_points, g.hold_normals, 0.5)


def holds_pull(points, normals, direction, mu=0.5):
    """Whether hard contacts with friction ``mu`` can apply a pure force along
    ``direction`` through the contacts' centroid (no torque about it): a linear program
    over the friction cones' edge wrenches (scipy's HiGHS)."""
    from scipy.optimize import linprog

    from graspviz.quality import contact_wrenches

    W = contact_wrenches(points, normals, mu, centre=points.mean(axis=0), torque_scale=1.0)
    target = np.concatenate([direction / np.linalg.norm(direction), np.zeros(3)])
    res = linprog(np.zeros(len(W)), A_eq=W.T, b_eq=target, bounds=(0, None),
                  method="highs")
    return res.status == 0


def test_the_hook_hangs_the_mug_from_fingers_through_its_handle(grasps, hand):
    """The hook's index and middle pass through the handle: the backs of their proximal
    phalanges press the tube's inner side outwards, their pads press the body inwards
    and the palm rests on the body beside the handle. The four fingers alone hold no push
    of the mug away from the wrist (palm +x); with the palm they hold every pull."""
    from graspviz import quality

    g = grasps["hook"]
    p, n = touching(hand, g)
    assert epsilon_at_least(p, n) > 0.05       # so the whole touching hand's epsilon is
    on = SOURCE_MUG.on_handle(p)
    assert on.any() and (~on).any()
    assert not SOURCE_MUG.on_handle(g.contacts).any()        # the pads on the body
    R = g.T_hand_to_world[:3, :3]
    pf, nf = touching(hand, g, palm=False, fingers=("index", "middle", "ring", "little"))
    assert len(pf) < len(p)                       # the palm touches
    assert quality.epsilon(pf, nf, 0.5) == 0.0
    assert not holds_pull(pf, nf, R[:, 0])        # nothing pushes the mug out along +x
    for d in np.vstack([np.eye(3), -np.eye(3)]):
        assert holds_pull(p, n, d), d
    # the linear program itself: two opposed pads hold a squeeze-free pull along neither
    # normal alone, four around a box hold every direction
    pads = np.array([[0.0, 0.01, 0.0], [0.0, -0.01, 0.0]])
    normals = np.array([[0.0, 1.0, 0.0], [0.0, -1.0, 0.0]])
    assert holds_pull(pads, normals, np.array([0.0, 0.0, 1.0]))   # friction lifts it
    assert not holds_pull(pads[:1], normals[:1], np.array([0.0, 1.0, 0.0]))


@pytest.mark.parametrize("grasp_type", ["tripod", "pinch"])
def test_precision_aperture_equals_the_local_width_within_3_mm(grasps, hand, grasp_type):
    g = grasps[grasp_type]
    names = list(hand.finger_names)
    tips = hand.fingertips(g.q, g.T_hand_to_world)
    thumb = tips[names.index("thumb")]
    opposing = [f for f in g.fingers if f != "thumb"]
    other = np.mean([tips[names.index(f)] for f in opposing], axis=0)
    t = hand.link_thickness
    aperture = np.linalg.norm(other - thumb) - t["thumb"][-1] / 2 - t["index"][-1] / 2
    # the mug's width along the line between the pads: the length of it inside the mug
    s = np.linspace(0.0, 1.0, 20001)[:, None]
    line = thumb + (other - thumb) * s
    inside = SOURCE_MUG.signed_distance(line) < 0
    width = inside.mean() * np.linalg.norm(other - thumb)
    assert width > 0.008
    assert abs(aperture - width) <= 3e-3, (aperture, width)


def test_the_lateral_aperture_equals_the_handles_width_straight_across(grasps, hand):
    """The thumb's pad presses the handle straight against the side of the index: the gap
    between the pad and the nearest point of the index's capsules is the mug's width
    along that line (within 3 mm), and the line crosses the tube (12 mm)."""
    g = grasps["lateral"]
    names = list(hand.finger_names)
    thumb = hand.fingertips(g.q, g.T_hand_to_world)[names.index("thumb")]
    c = hand.joint_centres(g.q, g.T_hand_to_world)["index"]
    th = hand.link_thickness["index"][-(len(c) - 1):]
    u = np.linspace(0.0, 1.0, 200)[:, None]
    best = min(((np.linalg.norm(a + (b - a) * u - thumb, axis=1).min() - t / 2,
                 (a + (b - a) * u)[np.argmin(np.linalg.norm(a + (b - a) * u - thumb, axis=1))])
                for a, b, t in zip(c[:-1], c[1:], th, strict=True)), key=lambda x: x[0])
    aperture = best[0] - hand.link_thickness["thumb"][-1] / 2
    s = np.linspace(0.0, 1.0, 20001)[:, None]
    line = thumb + (best[1] - thumb) * s
    width = (SOURCE_MUG.signed_distance(line) < 0).mean() * np.linalg.norm(best[1] - thumb)
    assert width == pytest.approx(SOURCE_MUG.handle_thickness, abs=1e-3)
    assert abs(aperture - width) <= 3e-3, (aperture, width)


def test_each_reference_posture_projects_inside_its_grasp_space_latent_range(grasps, hand):
    from graspviz.synergies import grasp_space

    for name, g in grasps.items():
        space = grasp_space(name, "humanlike")
        z = space.to_latent(np.asarray(g.q)[[hand.q_index(j) for j in space.joint_names]])
        assert np.all(z >= space.latent_lower) and np.all(z <= space.latent_upper), name


def test_no_link_and_no_palm_inside_the_mug(grasps, hand):
    gx, gy, gz = np.meshgrid(np.linspace(0, 0.075, 16), np.linspace(-0.049, 0.0355, 16),
                             np.linspace(-0.0125, 0.0125, 5), indexing="ij")
    palm = np.column_stack([gx.ravel(), gy.ravel(), gz.ravel()])  # the palm box, palm frame
    for name, g in grasps.items():
        T = g.T_hand_to_world
        for finger in hand.finger_names:
            assert capsule_clearance(hand, g.q, T, SOURCE_MUG, finger) > -5e-4, (name, finger)
        assert SOURCE_MUG.signed_distance(palm @ T[:3, :3].T + T[:3, 3]).min() > -5e-4, name


def test_handle_grasps_touch_the_handle(grasps):
    for name in ("tripod", "lateral", "pinch"):
        assert grasps[name].on_handle.all(), name
    for name in ("multi", "surrounding", "sphere"):
        assert not grasps[name].on_handle.any(), name
    # the hook holds the handle with the backs of its fingers, the body with its pads
    hook = grasps["hook"]
    assert not hook.on_handle.any()
    assert SOURCE_MUG.on_handle(hook.hold_points).any()


def test_one_grasp_by_name_and_a_bad_name(grasps):
    assert reference_grasps("tripod") is grasps["tripod"]
    with pytest.raises(InputError, match="no reference grasp of type 'pen'"):
        reference_grasps("pen")


def test_the_families_hold_valid_distinct_objects():
    mugs = mug_family()
    assert {"source", "wide", "tall", "small", "big handle", "square handle"} <= set(mugs)
    sizes = {(m.radius, m.height, m.handle_radius, m.handle_shape) for m in mugs.values()}
    assert len(sizes) == len(mugs)
    assert len(cylinder_family()) >= 3 and len(box_family()) >= 3
    assert set(family("box")) == set(box_family())
    with pytest.raises(InputError, match="no family of 'torus'"):
        family("torus")


@pytest.mark.parametrize("mug", [O.Mug(handle_shape="square"),
                                 O.Mug(radius=0.035, height=0.11, handle_radius=0.035,
                                       handle_thickness=0.01, wall=0.004,
                                       handle_shape="square")])
def test_square_handle_mug_surface_normals_mass_centre_and_mesh(mug):
    posed = mug.with_pose(O.pose_xyz_yaw(0.1, 0.2, 0.3, 1.0))
    p, n = posed.sample_surface(3000, seed=1)
    assert np.abs(posed.signed_distance(p)).max() < 1e-9
    h = 1e-6
    grad = np.column_stack([(posed.signed_distance(p + h * e) - posed.signed_distance(p - h * e))
                            / (2 * h) for e in np.eye(3)])
    assert np.mean(np.linalg.norm(grad - n, axis=1) < 1e-3) > 0.995
    on = posed.on_handle(p, 1e-9)
    assert on.sum() > 100
    # the bounds hold every sample, and the handle reaches them (as far out as a round
    # handle of the same size)
    local, _ = mug.sample_surface(3000, seed=1)
    lo, hi = mug.bounds()
    assert np.all(local >= lo - 1e-12) and np.all(local <= hi + 1e-12)
    assert hi[0] - local[:, 0].max() < 1e-3
    lo, hi = mug.bounds()
    step = 0.0008
    axes = [np.arange(a + step / 2, b, step) for a, b in zip(lo, hi, strict=True)]
    X, Y, Z = np.meshgrid(*axes, indexing="ij")
    cells = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    inside = cells[mug.signed_distance(cells) < 0]
    assert np.linalg.norm(inside.mean(axis=0)) < 5e-4  # the origin is the centre of mass
    vertices, faces = mug.mesh()
    assert faces.min() >= 0 and faces.max() < len(vertices)
    assert mug.signed_distance(vertices).max() < 1e-6  # no vertex outside the solid


def test_handle_shape_is_checked_and_the_default_mug_is_unchanged():
    with pytest.raises(InputError, match="handle_shape must be one of"):
        O.Mug(handle_shape="oval")
    assert O.Mug().handle_shape == "round"
    mug = O.Mug()
    side = mug.body_centre + np.array([0.0, -mug.radius, 0.0])  # outer wall, away from the
    body, handle = mug.part_distances(side[None])                # handle
    assert abs(body[0]) < 1e-12 and handle[0] > 0.02
    assert not mug.on_handle(side[None])[0]
