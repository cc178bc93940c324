"""The stages the lesson explorers run (planar_preshape, synergy_pair, medial, dmp_demo):
each against a direct call of the engine function it wraps, and its bad inputs."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from graspviz import preshape
from graspviz.controller import Controller, hand_pose_facing_down
from graspviz.dmp import DMP
from graspviz.errors import CannotWrapError, InputError
from graspviz.human import paper_object
from graspviz.medial import local_symmetry, medial_spheres
from graspviz.robots import load_hand
from graspviz.stages.dmp_demo import DMPDemoStage, minimum_jerk_demo
from graspviz.stages.medial import MedialStage, angle_colors
from graspviz.stages.planar_preshape import PlanarPreshapeStage
from graspviz.stages.synergy_pair import HANDS, SynergyPairStage, latent_at
from graspviz.synergies import grasp_space


# -- planar_preshape ------------------------------------------------------------------------
def test_planar_preshape_is_the_planar_optimiser_on_the_controllers_cylinder():
    c = Controller(stages=[PlanarPreshapeStage()], object="cylinder",
                   object_size={"radius": 0.03},
                   options={"planar_preshape": {"inclination": 0.1, "palm_thickness": 0.02}})
    got = c.run_stage("planar_preshape")
    params = replace(preshape.HandParams.table1(), palm_thickness=0.02)
    ref = preshape.optimize_power_grasp(0.03, params, inclination=0.1)
    assert (got.x, got.alpha, got.objective) == pytest.approx((ref.x, ref.alpha,
                                                               ref.objective), abs=1e-12)
    assert c.set(object_size={"radius": 0.025}) == ["planar_preshape"]


def test_planar_preshape_refuses_what_the_hand_cannot_wrap_and_caches_per_hand():
    c = Controller(stages=[PlanarPreshapeStage()], object="cylinder",
                   object_size={"radius": 0.059})
    largest = preshape.largest_wrappable_radius()
    with pytest.raises(CannotWrapError, match=f"{1000 * largest:.1f}"):
        c.run_stage("planar_preshape")
    cache = c.stage_cache("planar_preshape")
    assert cache["largest"][(False, 0.025)] == pytest.approx(largest)
    c.set(object_size={"radius": 0.02})
    assert c.run_stage("planar_preshape").radius == pytest.approx(0.02)


def test_planar_preshape_options_are_checked_at_set_and_it_needs_a_cylinder():
    c = Controller(stages=[PlanarPreshapeStage()], object="cylinder")
    with pytest.raises(InputError, match=r"planar_preshape\.palm_thickness must be in "
                                         r"\[0\.01, 0\.04\] m, got 0\.5"):
        c.set(options={"planar_preshape": {"palm_thickness": 0.5}})
    with pytest.raises(InputError, match="planar_preshape.printed must be True or False"):
        c.set(options={"planar_preshape": {"printed": "yes"}})
    c.set(object="box")
    assert c.stages == []


# -- synergy_pair ---------------------------------------------------------------------------
def _poses():
    return {h: hand_pose_facing_down(load_hand(h)) for h in HANDS}


def test_latent_at_spans_the_demonstrations_range():
    space = grasp_space("tripod", "allegro")
    np.testing.assert_allclose(latent_at(space, np.ones(5)), space.latent_upper)
    np.testing.assert_allclose(latent_at(space, -np.ones(5)), space.latent_lower)
    np.testing.assert_allclose(latent_at(space, np.zeros(5)),
                               (space.latent_lower + space.latent_upper) / 2)


def test_synergy_pair_poses_both_hands_through_their_own_grasp_spaces():
    c = Controller(stages=[SynergyPairStage(_poses())], grasp_type="surrounding",
                   synergy_fraction=[1.0, -0.5, 0.0, 0.0, 0.25])
    r = c.run_stage("synergy_pair")
    s = np.array([1.0, -0.5, 0.0, 0.0, 0.25])
    for name in HANDS:
        space, hand = grasp_space("surrounding", name), load_hand(name)
        q, clipped = hand.clip(space.to_joints(latent_at(space, s)))
        np.testing.assert_allclose(r.postures[name][0], q)
        assert r.postures[name][1] == clipped
        end, _ = hand.clip(space.to_joints(latent_at(space, [-1.0, *s[1:]])))
        np.testing.assert_allclose(r.ends[-1.0][name], end)
    scene = c.scene(include_hand=False)
    assert {lab.text for lab in scene.labels} == set(HANDS.values())
    assert c.set(synergy_fraction=[0.0] * 5) == ["synergy_pair"]


def test_synergy_pair_bad_input():
    with pytest.raises(InputError, match="missing"):
        SynergyPairStage({"humanlike": np.eye(4)})
    c = Controller(stages=[SynergyPairStage(_poses())])
    with pytest.raises(InputError, match=r"synergy_fraction must be in \[-1, 1\]"):
        c.set(synergy_fraction=[1.5, 0, 0, 0, 0])
    with pytest.raises(InputError, match="synergy_fraction"):
        c.set(synergy_fraction=[0.0, 0.0])
    with pytest.raises(InputError, match="grasp_type must be one of"):
        c.set(grasp_type="fist")


# -- medial ---------------------------------------------------------------------------------
def test_medial_stage_is_the_engine_on_the_paper_object():
    c = Controller(stages=[MedialStage()], medial_object="cylinder",
                   options={"medial": {"resolution": 0.005, "min_radius": 0.008,
                                       "min_angle": math.radians(100.0)}})
    r = c.run_stage("medial")
    spheres = medial_spheres(paper_object("cylinder"), 0.005)
    kept = spheres.filter(min_radius=0.008, min_angle=math.radians(100.0))
    np.testing.assert_allclose(r.spheres.centres, spheres.centres)
    np.testing.assert_allclose(r.kept.radii, kept.radii)
    assert list(r.symmetry.kinds) == list(local_symmetry(kept).kinds)
    scene = c.scene(include_hand=False)
    np.testing.assert_allclose(scene.get("medial/kept").colors, angle_colors(kept.angles))
    assert np.allclose(angle_colors(np.array([0.0, np.pi])),
                       [[0.15, 0.3, 0.9], [0.85, 0.1, 0.1]])


def test_medial_stage_bad_input():
    c = Controller(stages=[MedialStage()])
    with pytest.raises(InputError, match="medial_object must be one of"):
        c.set(medial_object="mug")
    with pytest.raises(InputError, match=r"medial\.min_angle must be in"):
        c.set(options={"medial": {"min_angle": 4.0}})


# -- dmp_demo -------------------------------------------------------------------------------
def test_minimum_jerk_demo_is_the_quintic():
    t, y = minimum_jerk_demo(5)
    s = t / t[-1]
    np.testing.assert_allclose(y[:, 0], 10 * s**3 - 15 * s**4 + 6 * s**5)
    assert (y[0, 0], y[-1, 0]) == (0.0, 1.0)


def test_dmp_demo_is_a_dmp_fitted_on_the_demo_and_refits_only_for_a_new_basis():
    c = Controller(stages=[DMPDemoStage()],
                   options={"dmp_demo": {"goal": 1.5, "start": 0.2, "tau": 2.0,
                                         "n_basis": 15}})
    r = c.run_stage("dmp_demo")
    t, y = minimum_jerk_demo()
    ref = DMP(1, n_basis=15).fit(t, y)
    np.testing.assert_allclose(r.trajectory.y, ref.rollout(y0=[0.2], goal=[1.5], tau=2.0).y)
    assert r.rms == pytest.approx(float(np.sqrt(np.mean((ref.rollout().y - y) ** 2))))
    assert r.final_error == pytest.approx(abs(r.trajectory.y[-1, 0] - 1.5))
    c.set(options={"dmp_demo": {"goal": 0.5, "n_basis": 15}})
    assert c.run_stage("dmp_demo").dmp is r.dmp  # the same fit
    with pytest.raises(InputError, match=r"dmp_demo\.n_basis"):
        c.set(options={"dmp_demo": {"n_basis": 0}})
