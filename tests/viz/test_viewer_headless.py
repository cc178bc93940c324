"""The viewer without a browser: what goes over the widget comm, batching, replay, export."""

from __future__ import annotations

import time

import numpy as np
import pinocchio as pin
import pytest
import umsgpack

from graspviz.scene import Scene
from graspviz.viz import MeshcatWidget, Viewer
from graspviz.viz.widget import meshcat_js

erd = pytest.importorskip("example_robot_data")


@pytest.fixture(scope="module")
def allegro():
    return erd.load("allegro_right_hand")


class FakeFrontEnd:
    """Records every message the widget sends and applies it to a toy scene tree."""

    def __init__(self, widget: MeshcatWidget) -> None:
        self.messages: list[tuple[dict, list[dict]]] = []
        widget.on_batch(self._on_batch)

    def _on_batch(self, content, buffers) -> None:
        self.messages.append((content, [umsgpack.unpackb(b) for b in buffers]))

    def batches(self, replay: bool = False):
        return [(c, cmds) for c, cmds in self.messages if bool(c.get("replay")) == replay]

    @staticmethod
    def apply(commands, tree: dict | None = None) -> dict:
        """Toy meshcat: ``{path: {"object": ..., "matrix": ...}}`` after ``commands``."""
        tree = {} if tree is None else tree
        for cmd in commands:
            path = cmd["path"]
            if cmd["type"] == "delete":
                for p in [p for p in tree if p == path or p.startswith(path + "/")]:
                    del tree[p]
            elif cmd["type"] == "set_object":
                tree.setdefault(path, {})["object"] = cmd["object"]
            elif cmd["type"] == "set_transform":
                tree.setdefault(path, {})["matrix"] = cmd["matrix"]
            elif cmd["type"] == "set_property":
                tree.setdefault(path, {})[cmd["property"]] = cmd["value"]
        return tree


def hand_scene(q: np.ndarray, with_mesh: bool = True) -> Scene:
    scene = Scene()
    if with_mesh:
        vertices = np.array([[0, 0, 0], [0.1, 0, 0], [0, 0.1, 0], [0, 0, 0.1]], dtype=float)
        faces = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]])
        T = np.eye(4)
        T[:3, 3] = [0.1, 0.0, 0.05]
        scene.add_mesh("object", vertices, faces, T)
    scene.add_robot("hand", "allegro", q)
    return scene


def fk_placement(robot, q: np.ndarray, geom_index: int) -> np.ndarray:
    data = robot.model.createData()
    gdata = pin.GeometryData(robot.visual_model)
    pin.framesForwardKinematics(robot.model, data, q)
    pin.updateGeometryPlacements(robot.model, data, robot.visual_model, gdata)
    return gdata.oMg[geom_index].homogeneous


def assert_front_end_ends_at(fe, robot, q: np.ndarray) -> None:
    """Replaying every batch the front end got leaves the last geometry at FK of ``q``."""
    final = FakeFrontEnd.apply(cmd for _, cmds in fe.batches() for cmd in cmds)
    last = len(robot.visual_model.geometryObjects) - 1
    g = robot.visual_model.geometryObjects[last]
    np.testing.assert_allclose(as_matrix(final[f"/meshcat/hand/{g.name}"]["matrix"]),
                               fk_placement(robot, q, last), atol=1e-12)


def as_matrix(flat: list[float]) -> np.ndarray:
    return np.asarray(flat, dtype=float).reshape(4, 4).T  # meshcat matrices are column-major


@pytest.fixture
def viewer(allegro):
    v = Viewer(resolve_robot=lambda name: allegro)
    v.flush()
    yield v
    v.close()


def test_first_draw_sends_every_visual_geometry(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    assert len(fe.batches()) == 1, "one draw must be one widget message"
    _, cmds = fe.batches()[0]
    objects = {c["path"] for c in cmds if c["type"] == "set_object"}
    expected = {f"/meshcat/hand/{g.name}" for g in allegro.visual_model.geometryObjects}
    assert expected <= objects
    assert "/meshcat/object" in objects
    # STL files travel as meshcat mesh-file geometries, coloured from meshColor.
    hand_objs = [c["object"] for c in cmds if c["path"].startswith("/meshcat/hand/")
                 and c["type"] == "set_object"]
    assert all(o["geometries"][0]["type"] == "_meshfile_geometry" for o in hand_objs)
    assert all(o["geometries"][0]["format"] == "stl" for o in hand_objs)


def test_second_draw_sends_only_transforms_in_one_message(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    nq = allegro.model.nq
    viewer.draw(hand_scene(np.zeros(nq)))
    viewer.flush()
    q = np.zeros(nq)
    q[1] = 0.8
    viewer.draw(hand_scene(q))
    viewer.flush()
    assert len(fe.batches()) == 2
    _, cmds = fe.batches()[1]
    assert cmds and {c["type"] for c in cmds} == {"set_transform"}
    # Only the bodies downstream of joint 1 moved.
    assert 0 < len(cmds) < len(allegro.visual_model.geometryObjects)


def test_unchanged_draw_sends_nothing(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    assert len(fe.batches()) == 1


def test_changed_mesh_geometry_is_resent(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    scene = hand_scene(np.zeros(allegro.model.nq))
    viewer.draw(scene)
    viewer.flush()
    scene.meshes[0].vertices = scene.meshes[0].vertices * 2.0
    viewer.draw(scene)
    viewer.flush()
    _, cmds = fe.batches()[1]
    assert [c["path"] for c in cmds if c["type"] == "set_object"] == ["/meshcat/object"]


def test_missing_item_is_deleted(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    viewer.flush()
    viewer.draw(hand_scene(np.zeros(allegro.model.nq), with_mesh=False))
    viewer.flush()
    _, cmds = fe.batches()[1]
    assert cmds == [{"type": "delete", "path": "/meshcat/object"}]
    assert not any(k[1].startswith("/meshcat/object") and k[0] != "delete"
                   for k in viewer.cache.keys())


def test_replay_on_view_ready_reproduces_final_state(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    nq = allegro.model.nq
    for k in range(5):
        viewer.draw(hand_scene(np.full(nq, 0.1 * k), with_mesh=k < 3))
        viewer.flush()
    live = FakeFrontEnd.apply(cmd for _, cmds in fe.batches() for cmd in cmds)
    # A view that connects now (Voila: after the notebook ran) announces itself.
    viewer.widget._handle_custom_msg({"type": "ready", "view_id": "v1", "need_js": True}, [])
    replays = fe.batches(replay=True)
    assert len(replays) == 1 and replays[0][0]["target"] == "v1"
    replayed = FakeFrontEnd.apply(replays[0][1])
    hand = {p: n for p, n in live.items() if p.startswith("/meshcat")}
    assert {p: n for p, n in replayed.items() if p.startswith("/meshcat")} == hand
    assert "/meshcat/object" not in replayed
    assert viewer.widget.js_requests == 1


@pytest.mark.serial  # a timed burst of draws
def test_burst_of_draws_coalesces_to_final_state(viewer, allegro):
    fe = FakeFrontEnd(viewer.widget)
    nq = allegro.model.nq
    viewer.draw(hand_scene(np.zeros(nq)))
    viewer.flush()
    start = time.monotonic()
    qs = [np.full(nq, 0.5 * np.sin(0.05 * i)) for i in range(200)]
    for q in qs:
        viewer.draw(hand_scene(q))
    elapsed = time.monotonic() - start
    viewer.flush()  # trailing batch
    n_messages = len(fe.batches()) - 1
    bound = elapsed * 60.0 + 2
    print(f"200 draws in {elapsed * 1e3:.0f} ms -> {n_messages} messages")
    assert n_messages <= bound and n_messages < 50
    final = FakeFrontEnd.apply(cmd for _, cmds in fe.batches() for cmd in cmds)
    for i, g in enumerate(allegro.visual_model.geometryObjects):
        expected = fk_placement(allegro, qs[-1], i)
        got = as_matrix(final[f"/meshcat/hand/{g.name}"]["matrix"])
        np.testing.assert_allclose(got, expected, atol=1e-12)
    # The cache (what a new view gets) is in the final state too.
    last = len(allegro.visual_model.geometryObjects) - 1
    key = ("set_transform", f"/meshcat/hand/{allegro.visual_model.geometryObjects[last].name}", "")
    cached = umsgpack.unpackb(viewer.cache.get(key))
    np.testing.assert_allclose(as_matrix(cached["matrix"]), fk_placement(allegro, qs[-1], last),
                               atol=1e-12)


def test_throttle_in_time(allegro):
    """Draws spread over ~0.5 s stay at or below ~60 messages/s (timer flushes the tail)."""
    v = Viewer(resolve_robot=lambda name: allegro, max_rate=60.0)
    v.flush()
    fe = FakeFrontEnd(v.widget)
    nq = allegro.model.nq
    start = time.monotonic()
    for i in range(100):
        v.draw(hand_scene(np.full(nq, 0.01 * i)))
        time.sleep(0.005)
    elapsed = time.monotonic() - start
    time.sleep(0.1)  # let the trailing timer fire
    n = len(fe.batches())
    assert n <= elapsed * 60 + 2, (n, elapsed)
    assert_front_end_ends_at(fe, allegro, np.full(nq, 0.99))
    v.close()


def test_other_items_and_primitives(viewer):
    import coal

    scene = Scene()
    scene.add_points("points", np.random.default_rng(0).random((10, 3)))
    scene.add_lines("lines", np.zeros((3, 3)), np.ones((3, 3)))
    scene.add_trajectory("traj", np.random.default_rng(1).random((7, 3)))
    scene.add_label("label", "power grasp", np.array([0, 0, 0.2]))
    fe = FakeFrontEnd(viewer.widget)
    viewer.draw(scene)
    viewer.flush()
    types = {c["path"]: c["object"]["object"]["type"]
             for _, cmds in fe.batches() for c in cmds if c["type"] == "set_object"}
    assert types == {"/meshcat/points": "Mesh", "/meshcat/lines": "LineSegments",
                     "/meshcat/traj": "Line", "/meshcat/label": "Sprite"}
    for shape in (coal.Capsule(0.01, 0.05), coal.Cylinder(0.01, 0.05), coal.Box(0.1, 0.2, 0.3),
                  coal.Sphere(0.02)):
        assert Viewer._primitive(shape) is not None


def test_animation(viewer, allegro):
    from graspviz.scene import Animation, AnimationFrame

    nq = allegro.model.nq
    scene = hand_scene(np.zeros(nq))
    viewer.draw(scene)
    frames = [AnimationFrame(t, robots={"hand": np.full(nq, t)}) for t in (0.0, 0.5, 1.0)]
    anim = viewer.make_animation(Animation(frames))
    lowered = anim.lower()
    assert len(lowered) == len(allegro.visual_model.geometryObjects)
    assert len(lowered[0]["clip"]["tracks"][0]["keys"]) == 3
    fe = FakeFrontEnd(viewer.widget)
    viewer.play(Animation(frames))
    viewer.flush()
    assert any(c["type"] == "set_animation" for _, cmds in fe.batches() for c in cmds)


def test_static_html_contains_viewer_and_geometry(viewer, allegro, tmp_path):
    viewer.draw(hand_scene(np.zeros(allegro.model.nq)))
    html = viewer.static_html()
    assert meshcat_js().decode()[:2000] in html
    assert "MeshCat.Viewer" in html and "handle_command_bytearray" in html
    # Every cached command is embedded (base64 msgpack).
    assert html.count('"', html.index("graspvizCommands")) >= 2 * len(viewer.cache)
    path = viewer.save_html(tmp_path / "scene.html")
    assert path.stat().st_size > 1_000_000


@pytest.mark.serial  # two draws must fall inside one ~50 ms streaming window
def test_kernel_event_loop_batches_one_callback_into_one_message(allegro):
    """In a kernel (asyncio loop running) the flush runs from the loop: every draw made
    by one callback ends up in one message, even several draws."""
    import asyncio

    v = Viewer(resolve_robot=lambda name: allegro)
    v.flush()
    fe = FakeFrontEnd(v.widget)
    nq = allegro.model.nq

    async def callback_then_idle():
        v.draw(hand_scene(np.full(nq, 0.1)))
        v.draw(hand_scene(np.full(nq, 0.2)))  # a second draw in the same callback
        assert fe.batches() == []  # nothing sent while the callback runs
        await asyncio.sleep(0.05)

    asyncio.run(callback_then_idle())
    assert len(fe.batches()) == 1
    v.close()


@pytest.mark.serial  # frames every ~50 ms of a blocking loop
def test_long_cell_still_streams(allegro):
    """A long cell that never yields to the loop still gets frames out (every ~50 ms)."""
    import asyncio

    v = Viewer(resolve_robot=lambda name: allegro)
    v.flush()
    fe = FakeFrontEnd(v.widget)
    nq = allegro.model.nq

    async def long_cell():
        for i in range(100):
            v.draw(hand_scene(np.full(nq, 0.01 * i)))
            time.sleep(0.005)  # blocks the loop, like a cell's for-loop
        streamed = len(fe.batches())
        await asyncio.sleep(0.1)
        return streamed

    streamed = asyncio.run(long_cell())
    assert 3 <= streamed <= 40
    assert_front_end_ends_at(fe, allegro, np.full(nq, 0.99))
    v.close()


def test_plain_meshcat_visualizer_on_the_widget():
    """The widget is a meshcat window: meshcat-python's own API works unchanged."""
    import meshcat
    import meshcat.geometry as mg

    w = MeshcatWidget()
    fe = FakeFrontEnd(w)
    vis = meshcat.Visualizer(window=w)
    with w.hold():  # one message; within it a delete drops the pending commands below it
        vis["box"].set_object(mg.Box([0.1, 0.1, 0.1]))
        vis["box"].set_transform(np.eye(4))
        vis["ball"].set_object(mg.Sphere(0.05))
        vis["box"].delete()
    w.flush()
    assert len(fe.batches()) == 1
    assert [c["type"] for _, cmds in fe.batches() for c in cmds] == ["set_object", "delete"]
    assert [k[:2] for k in w.cache.keys()] == [("set_object", "/meshcat/ball"),
                                               ("delete", "/meshcat/box")]
    assert "MeshCat.Viewer" in vis.static_html()
    w.close()
