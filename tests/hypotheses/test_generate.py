"""Grasp hypotheses on the paper's cylinder and box, checked independently."""

import numpy as np
import pytest

from graspviz import robots
from graspviz.contact import project_to_surface
from graspviz.human import paper_object
from graspviz.hypotheses import Approach, generate, hand_geometry, place_hand
from graspviz.quality import epsilon, force_closure


def test_cylinder_hypotheses_wrap_round_the_axis(cylinder_hypotheses):
    obj, H = cylinder_hypotheses
    assert len(H) >= 32 and H.tried >= len(H)
    for h in H:
        assert abs(h.approach[2]) < 1e-9                    # perpendicular to the axis
        assert abs(abs(h.orientation[2]) - 1.0) < 1e-9      # parallel to it
        assert h.kind == "axis"


def test_box_hypotheses_lie_in_its_biggest_symmetry_plane(box_hypotheses):
    obj, H = box_hypotheses
    assert len(H) >= 20
    for h in H:
        assert abs(h.approach[1]) < 1e-9 and abs(h.orientation[1]) < 1e-9  # in the xz plane
        assert h.kind == "plane"
        # thumb and fingers on opposite sides of the plane y = 0
        thumb = h.finger_names.index("thumb")
        ys = h.contacts[:, 1]
        t = int(np.sum(h.touching[:thumb + 1])) - 1
        assert h.touching[thumb]
        others = np.delete(ys, t)
        assert np.all(np.sign(others[np.abs(others) > 0.02]) == -np.sign(ys[t]))


@pytest.mark.parametrize("which", ["cylinder_hypotheses", "box_hypotheses"])
def test_every_kept_hypothesis_is_in_force_closure_and_touches_the_surface(which, request):
    obj, H = request.getfixturevalue(which)
    rho = 0.5 * obj.size
    for h in H:
        assert h.force_closure and h.epsilon > 0.0
        # independent: project the contacts again and test closure afresh
        on, normals = project_to_surface(obj, h.contacts)
        assert np.allclose(on, h.contacts, atol=1e-7)
        assert force_closure(on, normals, 0.5, centre=np.zeros(3), torque_scale=rho)
        assert epsilon(on, normals, 0.5, centre=np.zeros(3), torque_scale=rho) == \
            pytest.approx(h.epsilon, rel=1e-6)
        assert h.touching.sum() >= 2


@pytest.mark.parametrize("which", ["cylinder_hypotheses", "box_hypotheses"])
def test_the_preshaped_hand_is_collision_free_and_the_closed_fingers_outside(which, request,
                                                                             psyonic):
    obj, H = request.getfixturevalue(which)
    g = hand_geometry(psyonic)
    for h in H:
        T = h.T_hand_to_object
        pts = g.spheres[~g.is_thumb] @ T[:3, :3].T + T[:3, 3]
        assert np.min(obj.signed_distance(pts) - g.radii[~g.is_thumb]) >= 1e-3 - 1e-12
        # every closed link stays outside the object by at least most of its half thickness
        for finger, chain in psyonic.joint_centres(h.q, T).items():
            t = np.array(psyonic.link_thickness[finger][-(len(chain) - 1):])
            u = np.linspace(0, 1, 7)[:, None]
            for k in range(len(chain) - 1):
                seg = chain[k] + (chain[k + 1] - chain[k]) * u
                assert np.min(obj.signed_distance(seg)) >= t[k] / 2 - 1.5e-3, finger


def test_the_planner_holds_the_objects_low_and_high(cylinder_hypotheses, box_hypotheses):
    # so where the most human-like sit (the paper's Figure 3) depends on the human data:
    # tests/hypotheses/test_figure3_finding.py measures it
    for obj, H in (cylinder_hypotheses, box_hypotheses):
        heights = np.array([h.fingertips[:, 2].mean() for h in H])
        top = obj.bounds()[1][2]
        assert heights.min() < -0.3 * top and heights.max() > 0.3 * top


def test_a_four_finger_hand_gets_hypotheses_on_the_cylinder():
    allegro = robots.load_hand("allegro")
    H = generate(paper_object("cylinder"), allegro)
    assert len(H) > 0 and all(h.finger_names == ("thumb", "index", "middle", "ring") for h in H)


def test_placing_backs_off_until_free_and_reports_none_when_impossible(psyonic):
    g = hand_geometry(psyonic)
    obj = paper_object("box")
    app = Approach(np.zeros(3), np.array([-1.0, 0, 0]), np.array([0, 0, -1.0]), "plane", 0.026)
    T, back = place_hand(g, obj, app)
    T2, back2 = place_hand(g, obj, app, step=0.001)
    assert abs(back - back2) <= 0.002
    huge = paper_object("box").__class__(size_x=1.0, size_y=1.0, size_z=1.0)  # the size limit
    assert place_hand(g, huge, app) is None


def test_the_torque_scale_is_half_the_bounding_box_diagonal_not_the_largest_radius(
        cylinder_hypotheses):
    # the docstring's figures for the paper's cylinder: rho = 75.5 mm, largest radius 68.7 mm
    obj, H = cylinder_hypotheses
    rho = 0.5 * float(np.linalg.norm(np.subtract(*obj.bounds()[::-1])))
    assert 1000 * rho == pytest.approx(75.5, abs=0.05)
    largest = float(np.hypot(obj.radius, obj.height / 2))
    assert 1000 * largest == pytest.approx(68.7, abs=0.05)
    h = H.hypotheses[0]
    on, normals = project_to_surface(obj, h.contacts)
    assert epsilon(on, normals, 0.5, centre=np.zeros(3), torque_scale=rho) == \
        pytest.approx(h.epsilon, rel=1e-6)
    assert epsilon(on, normals, 0.5, centre=np.zeros(3), torque_scale=largest) != \
        pytest.approx(h.epsilon, rel=1e-3)


def test_closing_placements_in_batches_keeps_the_one_at_a_time_result(psyonic, monkeypatch):
    # generate closes the placements the next approaches will need in batches, guessing
    # from the current order; one approach at a time (a batch of one) is the plain
    # algorithm of the module notes, and must give the same hypotheses bit for bit. The
    # box needs it most: about half its approaches close no placement in force closure
    import importlib

    module = importlib.import_module("graspviz.hypotheses.generate")
    obj = paper_object("box")
    batched = generate(obj, psyonic, spacing=0.08, n_directions=4)
    monkeypatch.setattr(module, "CLOSING_BATCH", 1)
    plain = generate(obj, psyonic, spacing=0.08, n_directions=4)
    assert batched.rejected == plain.rejected and batched.rejected["no_force_closure"] > 0
    assert len(batched) == len(plain) > 0
    for b, p in zip(batched, plain, strict=True):
        for field in ("T_hand_to_object", "q", "q_preshape", "contacts", "normals", "tcp"):
            assert np.array_equal(getattr(b, field), getattr(p, field)), field
        assert b.epsilon == p.epsilon and b.backoff == p.backoff
