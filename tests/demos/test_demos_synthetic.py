"""The synthetic generator (graspviz.demos.synthetic): labels, seeding and its physiology.

Whether the grasps touch their objects is tested in test_demos_grasps.py."""

import numpy as np
import pytest

from graspviz import demos
from graspviz.demos import Demonstrations, synthetic


def _col(d: Demonstrations, name: str) -> int:
    return d.joint_names.index(name)


def test_synthetic_shapes_labels_and_joint_order():
    d = demos.synthetic_demonstrations("surrounding")
    names, lower, upper = demos.human_joints()
    assert d.q.shape == (9 * 8, 50, 20)
    assert d.t.shape == (72, 50) and d.wrist.shape == (72, 50, 7)
    assert d.joint_names == names
    assert d.is_synthetic and all("synthetic" in s and "not human" in s for s in d.source)
    assert all(f"model {synthetic.MODEL_VERSION}" in s and "seed 0" in s for s in d.source)
    assert set(d.subject.tolist()) == set(range(9))
    assert np.all(d.q >= lower - 1e-12) and np.all(d.q <= upper + 1e-12)
    assert np.allclose(np.linalg.norm(d.wrist[..., 3:], axis=-1), 1.0)


def test_synthetic_is_seeded():
    a = demos.synthetic_demonstrations("lateral", seed=3)
    b = demos.synthetic_demonstrations("lateral", seed=3)
    c = demos.synthetic_demonstrations("lateral", seed=4)
    assert np.array_equal(a.q, b.q) and np.array_equal(a.wrist, b.wrist)
    assert not np.allclose(a.q, c.q)


def test_multi_pools_every_type_exactly():
    multi = demos.synthetic_demonstrations("multi", n_subjects=2, n_per_subject=2)
    assert sorted(set(multi.grasp_type)) == sorted(demos.SYNTHETIC_TYPES)
    alone = demos.synthetic_demonstrations("hook", n_subjects=2, n_per_subject=2)
    assert np.array_equal(multi.select("hook").q, alone.q)


def test_every_subject_grasps_every_object():
    d = demos.synthetic_demonstrations("sphere")
    names = {n for n, _ in demos.OBJECTS["sphere"]}
    for s in range(9):
        assert {d.object_name[i] for i in np.flatnonzero(d.subject == s)} == names


@pytest.mark.parametrize("grasp_type", demos.SYNTHETIC_TYPES)
def test_smaller_objects_are_grasped_with_more_flexion(grasp_type):
    d = demos.synthetic_demonstrations(grasp_type)
    flex = [_col(d, f"{f}_{j}") for f in demos.FINGERS for j in ("mcp", "pip")]
    total = d.final_postures()[:, flex].sum(axis=1)
    if grasp_type != "hook":
        assert np.corrcoef(d.object_size, total)[0, 1] < -0.6
        return
    # the hook through a mug's handle is another placement (the fingers through the handle,
    # their MCPs straight: tests/demos/test_demos_hook.py); the bars' hooks (4 bars, 12-13
    # trials each) wrap more the thinner the bar, in the mean of every bar
    keep = np.array([n != "mug handle" for n in d.object_name])
    assert 0 < keep.sum() < len(keep)
    assert np.corrcoef(d.object_size[keep], total[keep])[0, 1] < -0.5
    sizes = np.unique(d.object_size[keep])
    means = [total[keep][d.object_size[keep] == s].mean() for s in sizes]
    assert len(sizes) == 4 and np.all(np.diff(means) < 0), means


def test_dip_follows_pip_and_neighbouring_fingers_move_together():
    d = demos.synthetic_demonstrations("surrounding")
    f = np.degrees(d.final_postures())
    pip, dip = f[:, _col(d, "middle_pip")], f[:, _col(d, "middle_dip")]
    assert 0.5 < np.mean(dip / pip) < 0.95 and np.corrcoef(pip, dip)[0, 1] > 0.8
    mcp = {g: f[:, _col(d, f"{g}_mcp")] for g in demos.FINGERS}
    resid = {g: mcp[g] - np.polyval(np.polyfit(d.object_size, mcp[g], 2), d.object_size)
             for g in demos.FINGERS}
    near = np.corrcoef(resid["index"], resid["middle"])[0, 1]
    far = np.corrcoef(resid["index"], resid["little"])[0, 1]
    assert near > far and near > 0.5


def test_the_last_wrist_pose_holds_the_object_and_the_reach_starts_away_from_it():
    import pinocchio as pin

    from graspviz import robots

    hand = robots.load_hand("humanlike")
    d = demos.synthetic_demonstrations("surrounding", n_subjects=2, n_per_subject=2)
    for i in range(d.n_demos):
        obj = d.object(i)
        start = pin.XYZQUATToSE3(d.wrist[i, 0]).homogeneous
        end = pin.XYZQUATToSE3(d.wrist[i, -1]).homogeneous
        far = obj.signed_distance(hand.fingertips(d.q[i, 0], start))
        near = obj.signed_distance(hand.fingertips(d.q[i, -1], end))
        assert far.min() > 0.05 and near.max() < 0.01


def test_preshape_reached_at_about_75_percent_then_minimum_jerk_closing():
    d = demos.synthetic_demonstrations("surrounding")
    frac = d.t_preshape / d.t[:, -1]
    assert abs(frac.mean() - 0.75) < 0.03 and frac.min() > 0.6 and frac.max() < 0.9
    # aperture (mean finger flexion) is smallest (hand most open) near the preshape time
    flex = [_col(d, f"{f}_mcp") for f in demos.FINGERS]
    aperture_time = d.t[np.arange(d.n_demos), d.q[:, :, flex].mean(axis=2).argmin(axis=1)]
    assert np.median(aperture_time / d.t[:, -1]) == pytest.approx(0.75, abs=0.08)
    assert np.allclose(d.q[:, -1], d.final_postures())
    # the preshape never sits on a flexion joint's lower limit of 0
    q = demos.preshape_of(d.final_postures()[0], 0.045)
    flexion = [i for i, n in enumerate(d.joint_names) if not n.endswith("_abd")
               and not n.startswith("thumb")]
    assert np.degrees(q[flexion]).min() >= 2.0 - 1e-9


def test_wrist_speed_is_bell_shaped_minimum_jerk():
    d = demos.synthetic_demonstrations("sphere", n_subjects=1, n_per_subject=1, n_steps=201)
    p, t = d.wrist[0, :, :3], d.t[0]
    speed = np.linalg.norm(np.gradient(p, t, axis=0), axis=1)
    D, T = np.linalg.norm(p[-1] - p[0]), t[-1]
    assert t[speed.argmax()] == pytest.approx(T / 2, abs=T / 100)
    assert speed.max() == pytest.approx(1.875 * D / T, rel=1e-3)
    assert max(speed[0], speed[-1]) < 1e-3 * speed.max()


def test_minimum_jerk_profile_values():
    s = demos.minimum_jerk(np.array([0.0, 0.5, 1.0, 2.0]))
    assert np.allclose(s, [0.0, 0.5, 1.0, 1.0])


@pytest.mark.parametrize("kwargs, match", [
    ({"grasp_type": "karate"}, "unknown grasp type 'karate'"),
    ({"grasp_type": "tripod", "n_subjects": 0}, r"n_subjects must be an integer in \[1, 100\]"),
    ({"grasp_type": "tripod", "n_per_subject": 2.5}, "n_per_subject"),
    ({"grasp_type": "tripod", "n_steps": 2}, r"n_steps must be an integer in \[3, 10000\]"),
])
def test_synthetic_rejects_bad_arguments(kwargs, match):
    with pytest.raises(ValueError, match=match):
        demos.synthetic_demonstrations(**kwargs)


def test_lesson_03_describes_the_model_with_its_own_constants():
    from pathlib import Path

    from graspviz.demos import placements, synthetic

    text = (Path(__file__).resolve().parents[2] / "lessons" / "03_synergies.md").read_text()
    text = " ".join(text.split())
    assert f"marker noise of {synthetic.MARKER_NOISE_DEG:g} degree" in text
    assert f"({placements.OPENING_DEG_PER_MM:g} degree per mm of its width)" in text
    assert f"(model {synthetic.MODEL_VERSION}; every demonstration's `source` says so)" in text
    d = demos.synthetic_demonstrations("hook", n_subjects=1, n_per_subject=1)
    assert f"model {synthetic.MODEL_VERSION}, seed 0" in d.source[0]
