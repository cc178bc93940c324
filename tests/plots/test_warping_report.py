"""Lesson 04's printed tables (graspviz.plots.warping_report): a rotation's angle, a scaled
mug's signed distance, the alignment against a known motion, the dummy cost, smoothing
against raw correspondences, and the source mug warped onto itself."""

from __future__ import annotations

import re
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspviz import warping
from graspviz.plots import warping_report as report

SOURCE = warping.SOURCE_MUG


@pytest.fixture(scope="module")
def grasps():
    """Two made-up grasps of surface points of the source mug, one on its handle, one on
    its body (the shipped reference grasps take the generator half a minute)."""
    points, normals = SOURCE.sample_surface(2000, seed=3)
    handle = np.abs(SOURCE.part_distances(points)[1]) < 1e-9
    out = {}
    for name, rows in (("on handle", np.flatnonzero(handle)[:3]),
                       ("on body", np.flatnonzero(~handle)[:4])):
        out[name] = SimpleNamespace(contacts=points[rows], normals=normals[rows],
                                    fingers=tuple(f"f{i}" for i in range(len(rows))),
                                    on_handle=handle[rows],
                                    tip_clearance=np.linspace(0.0, 0.001, len(rows)))
    assert out["on handle"].on_handle.all() and not out["on body"].on_handle.any()
    return out


def test_rotation_error_is_the_angle_between_the_rotations():
    R = Rotation.from_euler("z", 30, degrees=True).as_matrix()
    T = np.eye(4)
    assert report.rotation_error_deg(T, R) == pytest.approx(30.0)
    T[:3, :3] = Rotation.from_euler("x", 10, degrees=True).as_matrix()
    assert report.rotation_error_deg(T, T[:3, :3]) == pytest.approx(0.0, abs=1e-6)


def test_a_scaled_mug_s_signed_distance_scales_with_it():
    big = report.scaled_mug(SOURCE, 1.1)
    assert big.radius == pytest.approx(0.044) and big.wall == pytest.approx(0.0055)
    points = np.random.default_rng(0).uniform(-0.08, 0.08, (200, 3))
    assert np.allclose(big.signed_distance(1.1 * points), 1.1 * SOURCE.signed_distance(points),
                       atol=1e-12)


def test_reference_table_has_a_row_per_grasp(grasps):
    lines = report.reference_table(grasps).splitlines()
    assert len(lines) == len(grasps) + 1
    for line, (name, g) in zip(lines[1:], grasps.items(), strict=True):
        assert line.startswith(name)
        assert line.endswith(f"{int(g.on_handle.sum())} of {len(g.fingers)}")
        gap = float(line.split()[-4])
        assert gap == pytest.approx(1000 * g.tip_clearance.max(), abs=6e-4)


def test_alignment_recovers_a_known_motion():
    errors = report.alignment_trials(SOURCE, trials=(1,), n_points=600)
    assert errors.shape == (1, 2) and errors[0, 0] < 2.0  # graspviz's check


def test_longest_pair_of_made_up_pairs():
    w = SimpleNamespace(aligned=lambda p: p + [0.0, 0.0, 0.001],
                        source_points=np.zeros((3, 3)),
                        target_points=np.array([[0.0, 0.0, 0.001], [0.003, 0.0, 0.001],
                                                [0.0, 0.1, 0.0]]),
                        pairs=np.array([[0, 0], [1, 1]]))
    assert report.longest_pair(w) == pytest.approx(0.003)


def test_a_smaller_dummy_cost_leaves_more_points_unassigned():
    text = report.dummy_cost_table(SOURCE, warping.mug_family()["wide"],
                                   costs=(None, 0.004), n_points=300)
    unassigned = [int(n) for n in re.findall(r"(\d+) unassigned", text)]
    assert unassigned[0] == 0 and unassigned[1] > 0


def test_smoothing_carries_contacts_closer_to_where_they_belong(grasps):
    contacts = np.vstack([g.contacts for g in grasps.values()])
    errors = report.smoothing_errors(SOURCE, contacts, factor=1.1, seeds=(0,), n_points=600)
    assert errors["smoothed"].shape == errors["raw"].shape == (len(contacts),)
    assert errors["smoothed"].mean() < errors["raw"].mean()


def test_the_source_mug_warped_onto_itself_keeps_every_handle_contact(grasps):
    lines = report.family_table(SOURCE, grasps, targets={"itself": SOURCE},
                                n_points=600).splitlines()
    total = sum(int(g.on_handle.sum()) for g in grasps.values())
    assert total == 3 and lines[1].split()[0] == "itself"
    assert lines[1].endswith(f"{total} of {total}")
    assert float(lines[1].split()[1]) < 0.01  # mm: the warped contacts lie on the surface
