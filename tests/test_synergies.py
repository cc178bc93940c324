"""Grasp spaces: PCA recovers known subspaces, synthetic synergies, mapping, recording, plots."""

import time

import matplotlib
import numpy as np
import pytest
from scipy.linalg import subspace_angles

from graspviz import demos, robots, synergies
from graspviz.synergies import GRASP_TYPES, GraspLibrary, GraspSpace

matplotlib.use("Agg")

FLEX = ("_mcp", "_pip", "_dip")


def _known_subspace(seed=0, n=20, k=5, N=400, noise=1e-3):
    rng = np.random.default_rng(seed)
    basis, _ = np.linalg.qr(rng.normal(size=(n, k)))
    latent = rng.normal(size=(N, k)) * np.array([1.0, 0.8, 0.6, 0.4, 0.3])[:k]
    mean = rng.normal(size=n)
    return mean + latent @ basis.T + noise * rng.normal(size=(N, n)), basis, mean


def test_pca_recovers_a_known_five_dimensional_subspace():
    X, basis, _ = _known_subspace()
    space = GraspSpace.fit(X, 5)
    angles = np.degrees(subspace_angles(space.basis, basis))
    assert angles.max() < 1.0
    assert space.mean.shape == (20,) and space.basis.shape == (20, 5)
    assert space.explained_variance_ratio.shape == (5,)
    assert np.allclose(space.basis.T @ space.basis, np.eye(5), atol=1e-12)
    assert space.cumulative_variance_ratio[-1] > 0.999


def test_latent_round_trip_is_exact():
    X, _, _ = _known_subspace(seed=1)
    space = GraspSpace.fit(X, 5)
    g = np.random.default_rng(2).normal(size=(7, 5))
    assert np.allclose(space.to_latent(space.to_joints(g)), g, atol=1e-10, rtol=0)
    assert np.allclose(space.to_latent(space.to_joints(g[0])), g[0], atol=1e-10, rtol=0)
    assert space.to_joints(g).shape == (7, 20) and space.to_latent(X[:3]).shape == (3, 5)


def test_fit_is_deterministic_with_sign_convention():
    X, _, _ = _known_subspace(seed=3)
    a, b = GraspSpace.fit(X, 5), GraspSpace.fit(X.copy(), 5)
    assert np.array_equal(a.basis, b.basis)
    assert np.all(a.basis.sum(axis=0) > 0)


@pytest.mark.parametrize("postures, k, match", [
    (np.zeros((10, 4, 2)), 2, r"postures must have shape \(N, n_joints\)"),
    (np.full((10, 4), np.nan), 2, r"non-finite value at index \(0, 0\)"),
    (np.random.default_rng(0).normal(size=(10, 4)), 0, r"n_components must be in \[1, 4\]"),
    (np.random.default_rng(0).normal(size=(10, 4)), 7, r"n_components must be in \[1, 4\].*7"),
    (np.random.default_rng(0).normal(size=(3, 6)), 5, r"allowed range \[1, 2\]"),
    (np.random.default_rng(0).normal(size=(10, 4)), 2.5, "n_components must be an integer"),
])
def test_fit_rejects_bad_input_naming_the_range(postures, k, match):
    with pytest.raises(ValueError, match=match):
        GraspSpace.fit(postures, k)


def test_fit_with_few_postures_reduces_and_says_so():
    X = np.random.default_rng(0).normal(size=(3, 6))
    space = GraspSpace.fit(X, 5, allow_fewer=True)
    assert space.n_components == 2 and "reduced to 2 component(s)" in space.notes[0]


def test_maps_reject_wrong_shapes_and_non_finite():
    space = synergies.grasp_space("tripod", "humanlike")
    with pytest.raises(ValueError, match=r"g must have shape \(5,\) or \(M, 5\)"):
        space.to_joints(np.zeros(4))
    with pytest.raises(ValueError, match="g contains non-finite"):
        space.to_joints(np.array([0, 0, np.inf, 0, 0]))
    with pytest.raises(ValueError, match=r"q must have shape \(20,\)"):
        space.to_latent(np.zeros(16))


def _flexion(names):
    return [i for i, n in enumerate(names) if n.endswith(FLEX) and not n.startswith("thumb")]


@pytest.mark.parametrize("grasp_type", GRASP_TYPES)
@pytest.mark.parametrize("on", ["trajectory", "final"])
def test_synthetic_spaces_have_santello_like_variance_and_a_closing_first_synergy(grasp_type,
                                                                                   on):
    space = synergies.grasp_space(grasp_type, "humanlike", on=on)
    cum = np.cumsum(space.variance_ratio_all)
    assert cum[1] > 0.80  # Santello et al. 1998: 84.4 % for two components (human data)
    assert cum[4] > 0.93  # five components reach a plateau ...
    assert cum[6] - cum[4] < 0.03  # ... beyond which little is gained
    pc1 = space.basis[_flexion(space.joint_names), 0]
    assert np.all(pc1 > 0)  # all finger flexion joints close together
    assert any("synthetic" in n for n in space.notes)


def test_allegro_first_synergy_also_closes_all_fingers():
    space = synergies.grasp_space("multi", "allegro")
    flex = [i for i, n in enumerate(space.joint_names)
            if n not in ("joint_0.0", "joint_4.0", "joint_8.0") and float(n[6:]) < 12]
    assert len(flex) == 9 and np.all(space.basis[flex, 0] > 0)
    assert space.joint_names == tuple(robots.load_hand("allegro").joint_names)


def test_grasp_space_is_cached_read_only_and_fast_on_second_call():
    a = synergies.grasp_space("tripod")
    t0 = time.perf_counter()
    b = synergies.grasp_space("tripod")
    assert a is b and time.perf_counter() - t0 < 0.01
    with pytest.raises(ValueError):
        a.mean[0] = 1.0


@pytest.mark.parametrize("kwargs, match", [
    ({"grasp_type": "karate"}, r"unknown grasp type 'karate'; grasp types are \('multi'"),
    ({"grasp_type": "tripod", "hand": "shadow"}, r"no human-to-robot mapping for hand 'shadow'"),
    ({"grasp_type": "tripod", "on": "start"}, "on must be one of"),
    ({"grasp_type": "tripod", "n_components": 30}, r"n_components must be in \[1, 16\]"),
])
def test_grasp_space_rejects_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        synergies.grasp_space(**kwargs)


def test_latent_bounds_cover_the_data():
    d = synergies.default_demonstrations("lateral")
    space = synergies.grasp_space("lateral", "humanlike")
    g = space.to_latent(d.postures())
    assert np.all(g >= space.latent_lower) and np.all(g <= space.latent_upper)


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


def test_robot_space_is_the_pca_of_the_mapped_demonstrations():
    d = synergies.default_demonstrations("pinch")
    mapped = synergies.map_to_robot(d.postures(), "allegro")
    space = synergies.grasp_space("pinch", "allegro")
    direct = GraspSpace.fit(mapped, 5)
    assert np.allclose(space.mean, direct.mean)
    assert np.degrees(subspace_angles(space.basis, direct.basis)).max() < 1e-6


def test_library_records_a_new_type_and_refits_on_the_spot():
    lib = GraspLibrary()
    q = demos.synthetic_demonstrations("tripod", n_subjects=1, n_per_subject=1).final_postures()[0]
    lib.record("my_grip", q)
    assert lib.custom_types() == ["my_grip"] and "my_grip" in lib.grasp_types
    one = lib.space("my_grip", "humanlike")
    assert one.n_components == 5 and "padded 1 recorded" in " ".join(one.notes)
    assert np.allclose(one.reconstruct(q), q, atol=np.radians(3))
    multi_before = lib.space("multi", "humanlike")
    q2 = q.copy()
    q2[demos.human_joints()[0].index("index_pip")] += 0.2
    lib.record("my_grip", q2)
    two = lib.space("my_grip", "humanlike")
    assert two is not one and lib.n_recorded("my_grip") == 2
    assert lib.space("multi", "humanlike") is not multi_before
    assert lib.space("multi", "humanlike").n_samples == multi_before.n_samples + 50
    assert lib.space("tripod", "allegro") is synergies.grasp_space("tripod", "allegro")


def test_library_reduce_mode_reduces_components_and_says_so():
    lib = GraspLibrary(few="reduce")
    q = demos.rest_posture() + 0.3
    lib.record("flat", np.clip(q, *demos.human_joints()[1:]))
    space = lib.space("flat", "humanlike")
    assert space.n_components < 5 and "reduced to" in " ".join(space.notes)


def test_library_rejects_bad_records():
    lib = GraspLibrary()
    with pytest.raises(ValueError, match="not 'multi'"):
        lib.record("multi", demos.rest_posture())
    with pytest.raises(ValueError, match="non-empty string"):
        lib.record("", demos.rest_posture())
    with pytest.raises(ValueError, match="unknown grasp type 'nothing'"):
        lib.space("nothing")


def test_plots_return_figures_headless():
    from matplotlib.figure import Figure

    from graspviz.plots import synergies as plots

    fig = plots.explained_variance(hand="humanlike")
    assert isinstance(fig, Figure) and len(fig.axes[0].lines) >= len(GRASP_TYPES)
    d = synergies.default_demonstrations("tripod")
    space = synergies.grasp_space("tripod", "allegro")
    s, g, _ = plots.normalised_latent(d, space)
    valid = ~np.isnan(g[:, 0, 0])
    assert valid.all() and np.allclose(g[:, 0, 0], 0) and np.allclose(g[:, -1, 0], 1)
    mean = np.nanmean(g[:, :, 0], axis=0)
    assert np.all(np.diff(mean) > -1e-9)  # sigmoid: monotone on average (Fig. 5)
    fig = plots.latent_trajectories(d, space)
    assert isinstance(fig, Figure) and len(fig.axes) == 3
    fig = plots.synergy_grid(space, robots.load_hand("allegro"), n=3)
    assert isinstance(fig, Figure) and len(fig.axes) == 9
    fig.canvas.draw()
    with pytest.raises(ValueError, match="does not match the space's joints"):
        plots.synergy_grid(space, robots.load_hand("humanlike"))
