"""Lesson 03's printed tables (graspviz.plots.synergies_report): an object's width, how
the synthetic demonstrations fit their objects (checked against the pad gaps that
grasp_on_object's legend reads on its own path), and the variance tables' numbers."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pytest

from graspviz import demos, objects, synergies
from graspviz.plots import synergies as splots
from graspviz.plots import synergies_report as report
from graspviz.robots import load_hand

NUMBER = r"(-?\d+\.\d+)"


@pytest.fixture(scope="module")
def hand():
    return load_hand("humanlike")


def test_chord_is_the_width_of_a_box_along_each_axis_and_a_sphere_s_diameter():
    box = objects.Box(0.084, 0.052, 0.154)
    for axis, size in zip(np.eye(3), (0.084, 0.052, 0.154), strict=True):
        assert report.chord(box, axis) == pytest.approx(size, abs=1e-9)
    diagonal = np.array([0.084, 0.052, 0.0]) / np.hypot(0.084, 0.052)
    assert report.chord(box, diagonal) == pytest.approx(np.hypot(0.084, 0.052), abs=1e-9)
    assert report.chord(objects.Sphere(0.03), [0.0, 0.6, 0.8]) == pytest.approx(0.06, abs=1e-9)


@pytest.mark.parametrize("grasp_type", ["pinch", "hook"])
def test_demonstration_fit_matches_the_pad_gaps_grasp_on_object_shows(hand, grasp_type):
    d = demos.synthetic_demonstrations(grasp_type, n_subjects=1, n_per_subject=1)
    fit = report.demonstration_fit(d, hand, grasp_type)
    labels = [t.get_text() for t in
              splots.grasp_on_object(d, 0, hand, n_points=200).axes[0].get_legend().get_texts()]
    gap = {t.split(":")[0]: float(re.search(r"pad ([+-]\d+\.\d+) mm", t).group(1))
           for t in labels}
    shown = max(abs(gap[f]) for f in demos.CONTACT_FINGERS[grasp_type])
    assert 1e3 * fit.max_pad_gap == pytest.approx(shown, abs=0.051)
    assert 0.0 <= fit.at_limit <= 1.0
    assert (fit.max_aperture_misfit is None) == (grasp_type not in demos.OPPOSING)
    line = report.demonstration_fit_table(d, hand, [grasp_type])
    assert line.startswith(grasp_type) and f"{1e3 * fit.max_pad_gap:.1f} mm" in line
    assert ("aperture - width" in line) == (grasp_type in demos.OPPOSING)


def test_at_limit_counts_joint_values_at_their_limits(hand):
    d = demos.synthetic_demonstrations("hook", n_subjects=1, n_per_subject=2)
    n = d.q.shape[2]
    middle = 0.5 * (hand.lower + hand.upper)
    for final, share in ((middle, 0.0), (hand.lower, 1.0),
                         (np.where(np.arange(n) < n // 2, hand.upper, middle), (n // 2) / n),
                         (middle + np.radians(0.4) * (hand.upper > middle), 0.0)):
        q = d.q.copy()
        q[:, -1] = final
        fit = report.demonstration_fit(dataclasses.replace(d, q=q), hand, "hook")
        assert fit.at_limit == pytest.approx(share)
    q = d.q.copy()
    q[:, -1] = hand.upper - np.radians(0.4)  # within half a degree of the limit: counted
    assert report.demonstration_fit(dataclasses.replace(d, q=q), hand, "hook").at_limit == 1.0


def test_variance_tables_print_the_analysis_numbers():
    text = report.explained_variance_table("allegro").splitlines()
    assert len(text) == len(synergies.GRASP_TYPES)
    r = synergies.grasp_space(synergies.GRASP_TYPES[0], "allegro").explained_variance_ratio
    pc1, pc12, pc15 = map(float, re.findall(rf"{NUMBER} %", text[0]))
    assert (pc1, pc12, pc15) == pytest.approx((100 * r[0], 100 * r[:2].sum(), 100 * r.sum()),
                                             abs=0.051)
    k = np.arange(1, 11)
    rms = np.linspace(10.0, 1.0, 10)
    table = report.reconstruction_table(k, rms, chosen=5)
    assert table.count("<- seed 001's choice") == 1 and " 5 components:  6.00" in table
    assert "lowers the error by 5.00 deg, from 1 to 5 by 4.00 deg" in table
    shares = report.size_shares_table({"hook": 0.25})
    assert shares == "hook          25.0 % of the final-posture variance"


def test_subject_variance_table_has_a_row_per_subject_and_the_mean():
    multi = synergies.default_demonstrations("multi")
    result = synergies.per_subject_variance(multi)
    lines = report.subject_variance_table(result).splitlines()
    assert len(lines) == len(result.subjects) + 1
    mean = list(map(float, re.findall(rf"{NUMBER} %", lines[-1])))
    assert mean == pytest.approx(list(100 * result.mean_cumulative[:4]), abs=0.051)
    assert "(Santello: 63.9, 84.4, 90.8, 94.9)" in lines[-1]


def test_first_grasps_draws_the_first_demonstration_of_each_type():
    multi = synergies.default_demonstrations("multi")
    fig = splots.first_grasps(multi, ("surrounding", "pinch"))
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 2 and titles[0].startswith("surrounding") and "pinch" in titles[1]
