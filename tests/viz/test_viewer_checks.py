"""The viewer's own checks and furniture, headless: the paths a Scene should leave in a view
(and the comparison with what a view reports), empty groups deleted, the floor, labels,
the lighter animation against meshcat's own, framing."""

from __future__ import annotations

import numpy as np
import pytest
import umsgpack
from test_viewer_headless import FakeFrontEnd, hand_scene

from graspviz.scene import Animation, AnimationFrame, Scene
from graspviz.viz import Viewer
from graspviz.viz import animation as anim

erd = pytest.importorskip("example_robot_data")


@pytest.fixture(scope="module")
def allegro():
    return erd.load("allegro_right_hand")


@pytest.fixture
def viewer(allegro):
    v = Viewer(resolve_robot=lambda name: allegro)
    v.flush()
    yield v
    v.close()


def view_tree(fe: FakeFrontEnd) -> tuple[set[str], set[str]]:
    """What meshcat's scene tree would hold under /meshcat after the batches ``fe`` saw:
    a node per path of every set_object / set_transform (and its parents), an object at
    each set_object; a delete removes the path and everything below it."""
    objects: set[str] = set()
    nodes: set[str] = set()
    for _, cmds in fe.batches():
        for cmd in cmds:
            path = cmd.get("path", "")
            if not path.startswith("/meshcat/"):
                continue
            if cmd["type"] == "delete":
                objects = {p for p in objects if not (p == path or p.startswith(path + "/"))}
                nodes = {p for p in nodes if not (p == path or p.startswith(path + "/"))}
                continue
            parts = path.split("/")
            nodes.update("/".join(parts[:k]) for k in range(3, len(parts) + 1))
            if cmd["type"] == "set_object":
                objects.add(path)
    return objects, nodes


def report_of(fe: FakeFrontEnd, update_id: int) -> dict:
    objects, nodes = view_tree(fe)
    return {"view_id": "v", "update_id": update_id, "objects": sorted(objects),
            "nodes": sorted(nodes)}


def test_expected_paths_match_what_the_view_builds(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    scene = hand_scene(np.zeros(allegro.model.nq))
    scene.add_points("preshape/joints", np.zeros((3, 3)))
    scene.add_label("preshape/label", "objective 417 mm", np.array([0.0, 0.0, 0.2]))
    viewer.draw(scene)
    viewer.flush()
    objects, nodes = viewer.expected_paths(scene)
    assert (objects, nodes) == view_tree(fe)
    assert "/meshcat/preshape" in nodes and "/meshcat/preshape" not in objects
    assert len([p for p in objects if p.startswith("/meshcat/hand/")]) == len(
        allegro.visual_model.geometryObjects)
    verdict = viewer.compare(report_of(fe, viewer.widget.update_id))
    assert verdict["matches"] and verdict["settled"] and verdict["stale"] == []
    # a view that kept an old object is told which path is stale
    stale = report_of(fe, viewer.widget.update_id)
    stale["objects"].append("/meshcat/old_hand/palm")
    stale["nodes"] += ["/meshcat/old_hand", "/meshcat/old_hand/palm"]
    verdict = viewer.compare(stale)
    assert not verdict["matches"] and verdict["stale"] == [
        "/meshcat/old_hand", "/meshcat/old_hand/palm"]
    # the scene the panel says it should show is the reference, not the last one drawn
    viewer.scene_source = lambda: hand_scene(np.zeros(allegro.model.nq), with_mesh=False)
    verdict = viewer.compare(report_of(fe, viewer.widget.update_id))
    assert "/meshcat/object" in verdict["stale"]


def test_report_round_trip_through_the_widget(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    sent = []
    viewer.widget._send = lambda msg, buffers=None: sent.append(msg)  # capture the answer
    viewer.widget._handle_custom_msg({"type": "scene_paths",
                                      **report_of(fe, viewer.widget.update_id)}, [])
    assert viewer.last_report["matches"]
    answer = [m["content"] for m in sent if m.get("content", {}).get("type") == "scene_report"]
    assert answer and answer[0]["report"]["matches"]
    assert viewer.widget.front_end_scenes["v"]["update_id"] == viewer.widget.update_id


def test_removed_items_take_their_empty_group_along(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    scene = hand_scene(np.zeros(allegro.model.nq))
    scene.add_points("preshape/joints", np.zeros((3, 3)))
    scene.add_label("preshape/label", "x", np.zeros(3))
    viewer.draw(scene)
    viewer.flush()
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    deleted = [c["path"] for c in fe.batches()[-1][1] if c["type"] == "delete"]
    assert "/meshcat/preshape" in deleted  # (it takes its items with it)
    assert view_tree(fe) == viewer.expected_paths(hand_scene(np.zeros(allegro.model.nq)))


def test_model_switches_leave_exactly_the_current_robot(allegro):
    import graspviz.robots as robots

    v = Viewer()
    fe = FakeFrontEnd(v.widget)
    for model in ("allegro", "ur5+allegro", "alex_psyonic", "humanlike", "panda+allegro",
                  "alex_psyonic", "allegro"):
        robot = robots.load(model)
        scene = Scene()
        name = "hand" if model in ("allegro", "humanlike") else "robot"
        q = robot.q_open if hasattr(robot, "q_open") else robot.q_home
        scene.add_robot(name, model, q)
        v.draw(scene)
        v.flush()
        assert view_tree(fe) == v.expected_paths(scene), model
    v.close()


def test_floor_and_readable_labels(viewer):
    keys = viewer.cache.keys()
    assert ("set_object", "/Floor/plane", "") in keys and ("set_object", "/Floor/grid", "") in keys
    grid_hidden = umsgpack.unpackb(viewer.cache.get(("set_property", "/Grid", "visible")))
    assert grid_hidden["value"] is False
    scene = Scene()
    scene.add_label("label", "surrounding: PC1 64 %", np.zeros(3))
    viewer.draw(scene)
    cmd = umsgpack.unpackb(viewer.cache.get(("set_object", "/meshcat/label", "")))
    assert cmd["object"]["object"]["userData"] == {"graspviz_label": "surrounding: PC1 64 %",
                                                   "graspviz_corner": False}
    # the standalone page carries the code that redraws labels and frames the view
    viewer.frame()
    page = viewer.static_html()
    assert "graspvizExtras.styleLabels(viewer)" in page and '"radius"' in page


def test_light_animation_equals_meshcats_at_the_kept_frames(viewer, allegro):
    nq = allegro.model.nq
    viewer.draw(hand_scene(np.zeros(nq)))
    T = np.eye(4)
    frames = [AnimationFrame(0.1 * k, robots={"hand": np.full(nq, 0.02 * k)},
                             transforms={"hand": T}) for k in range(45)]
    animation = Animation(frames)
    keep = anim.keyframe_indices(len(frames))
    assert len(keep) == anim.MAX_KEYFRAMES and keep[0] == 0 and keep[-1] == 44
    reference = viewer.make_animation(Animation([frames[i] for i in keep])).lower()
    tracks = anim.pose_tracks(animation, viewer._path, viewer._robot_poses, keep)
    times = np.array([int(round(frames[i].time * 30)) for i in keep])
    light = anim.lower_animation(tracks, times, 30)
    by_path = {a["path"]: a for a in reference}
    assert {a["path"] for a in light} == set(by_path)
    for a in light:
        ref = {t["name"]: t for t in by_path[a["path"]]["clip"]["tracks"]}
        for t in a["clip"]["tracks"]:
            got = np.array([k["value"] for k in t["keys"]])
            want = np.array([k["value"] for k in ref[t["name"]]["keys"]])
            if t["name"] == ".quaternion":  # q and -q are one rotation
                signs = np.sign(np.sum(got * want, axis=1))[:, None]
                got = got * signs
            np.testing.assert_allclose(got, want, atol=1e-9)
            assert [k["time"] for k in t["keys"]] == [k["time"] for k in ref[t["name"]]["keys"]]
    # a pose that never moves from where it is drawn is left out
    assert "/meshcat/hand" not in {a["path"] for a in anim.lower_animation(
        tracks, times, 30, {"/meshcat/hand": np.eye(4)})}


def test_replays_leave_animations_out_and_a_new_scene_stops_them(viewer, allegro):
    nq = allegro.model.nq
    scene = hand_scene(np.zeros(nq))
    scene.animation = Animation([AnimationFrame(t, robots={"hand": np.full(nq, t)})
                                 for t in (0.0, 0.5)])
    viewer.draw(scene)
    fe = FakeFrontEnd(viewer.widget)
    viewer.widget._handle_custom_msg({"type": "ready", "view_id": "late"}, [])
    replayed = [c["type"] for c in fe.batches(replay=True)[0][1]]
    assert "set_animation" not in replayed and "set_object" in replayed
    viewer.draw(hand_scene(np.full(nq, 0.1)))  # the result (and its animation) is gone
    viewer.flush()
    cmds = [c for _, cs in fe.batches() for c in cs]
    assert any(c["type"] == "set_animation" and c["animations"] == [] for c in cmds)


def test_frame_holds_the_scene_and_fits_tests_it(viewer, allegro):
    scene = hand_scene(np.zeros(allegro.model.nq))
    viewer.draw(scene)
    cam = viewer.frame()
    pts = viewer.scene_points()
    assert np.all(np.linalg.norm(pts - np.asarray(cam["center"]), axis=1) <= cam["radius"])
    assert viewer.frames() and viewer.widget.camera == cam
    far = Scene()
    far.add_points("far", np.array([[2.0, 0.0, 0.0]]))
    assert not viewer.frames(far)


def test_a_status_line_is_sent_as_one_and_framed_nowhere(viewer):
    # a corner label reaches the front end marked as a status line, and its (unused)
    # position does not pull the framing towards the origin
    scene = Scene()
    scene.add_points("far", np.array([[2.0, 2.0, 2.0], [2.2, 2.0, 2.0]]), size=0.01)
    scene.add_label("status", "3 hypotheses", corner=True)
    viewer.draw(scene)
    cmd = umsgpack.unpackb(viewer.cache.get(("set_object", "/meshcat/status", "")))
    assert cmd["object"]["object"]["userData"] == {"graspviz_label": "3 hypotheses",
                                                   "graspviz_corner": True,
                                                   "graspviz_order": 0}
    pts = viewer.scene_points(scene)
    # the two spheres (centre and extent along each axis, radius 5 mm), nothing else
    assert len(pts) == 14 and np.all(pts[:, 0] >= 2.0 - 0.005 - 1e-12)
    np.testing.assert_allclose(pts.min(axis=0), [1.995, 1.995, 1.995])
    np.testing.assert_allclose(pts.max(axis=0), [2.205, 2.005, 2.005])
    with pytest.raises(ValueError, match="needs a position"):
        Scene().add_label("where", "no position")


def test_the_framing_holds_the_scene_s_box_and_judges_points_by_it(viewer):
    from graspviz.viz import framing

    scene = Scene()
    pts = np.array([[0.1, -0.2, 0.3], [0.4, 0.1, 0.5], [0.2, 0.0, 0.35]])
    scene.add_points("p", pts, size=0.01)
    viewer.draw(scene)
    cam = viewer.frame(scene)
    # the points' box, each sphere's radius (5 mm) around its centre included
    np.testing.assert_allclose(cam["box"], [pts.min(axis=0) - 0.005, pts.max(axis=0) + 0.005])
    assert cam["min_radius"] == framing.MIN_RADIUS
    assert cam["min_half"] == framing.MIN_HALF_HEIGHT
    assert viewer.frames(scene)
    hi = np.asarray(cam["box"][1])
    diag = np.linalg.norm(hi - np.asarray(cam["box"][0]))
    inside = hi + 0.9 * framing.FIT_SLACK * diag  # within the slack
    outside = hi + np.array([1.1 * framing.FIT_SLACK * diag, 0.0, 0.0])
    assert framing.fits(inside[None], cam) and not framing.fits(outside[None], cam)
    # a framing without a box (an older widget state) is judged by its sphere
    sphere = {k: cam[k] for k in ("center", "radius")}
    far = np.asarray(cam["center"]) + np.array([0.0, 0.0, 0.99 * cam["radius"]])
    assert framing.fits(far[None], sphere) and not framing.fits(far[None], cam)


def test_the_outline_keeps_the_hull_s_vertices_only():
    from scipy.spatial import ConvexHull

    from graspviz.viz import framing

    rng = np.random.default_rng(7)
    cloud = rng.normal(size=(400, 3)) * [0.1, 0.05, 0.2]
    hull = np.array(framing.outline(cloud))
    assert 4 <= len(hull) < 60  # a few points stand for the cloud
    # every vertex is a point of the cloud (to 0.1 mm), every point inside their hull
    assert np.all(np.min(np.linalg.norm(hull[:, None] - cloud[None], axis=2), axis=1) < 1e-4)
    # (inside the hull's faces, to the rounding: no face has a point 0.1 mm beyond it)
    faces = ConvexHull(hull).equations
    assert (cloud @ faces[:, :3].T + faces[:, 3]).max() < 1e-4
    # flat, or too few: the box's corners
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0.0]])
    np.testing.assert_allclose(np.unique(np.array(framing.outline(flat)), axis=0),
                               np.unique(flat, axis=0))
    assert framing.outline(np.zeros((0, 3))) == []
