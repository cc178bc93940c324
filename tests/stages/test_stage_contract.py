"""The typed stage contract (:mod:`graspviz.pipeline`): a stage reads the controller only
through a :class:`~graspviz.pipeline.StageContext` that serves what it declares.

* toy stages: an undeclared input, derived value or upstream result raises a
  :class:`StageError` naming the stage, what it read and what it declares; declarations
  are checked when the controller is built; results are checked against ``Stage[R]``;
* every default stage, run and drawn through a recording context (``strict=False``, which
  serves everything and notes what the strict one would refuse), reads only what it
  declares, in the configurations the lessons use;
* a static check of the stage modules' source: every ``ctx.<name>`` read in ``run`` and
  ``follow`` (and in the helpers they pass the context to) is declared, whichever branch
  a run takes.
"""

from __future__ import annotations

import ast
import inspect
from dataclasses import dataclass
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import graspviz.controller as controller_module
from graspviz import Controller
from graspviz.errors import StageError
from graspviz.pipeline import DERIVED, OBJECT_POSE, Stage, StageContext
from graspviz.stages import default_stages

STAGES_DIR = Path(__file__).resolve().parents[2] / "graspviz" / "stages"


@dataclass(frozen=True)
class Mark:
    """A toy result: one number, metres."""

    value: float


class Reads(Stage[Mark]):
    """Declares ``object_x`` and reads what ``read`` (an instance attribute) says."""

    name = "reads"
    inputs = ("object_x",)

    def __init__(self, read):
        self.read = read

    def run(self, ctx):
        return Mark(float(self.read(ctx)))


class Upstream(Stage[Mark]):
    name = "up"
    inputs = ("object_y",)

    def run(self, ctx):
        return Mark(ctx.object_y)


class Downstream(Stage[Mark]):
    name = "down"
    inputs = ("object_x",)
    after = (Upstream,)

    def run(self, ctx):
        return Mark(ctx.result(Upstream).value + ctx.object_x)


def _refused(read, match):
    ctrl = Controller(stages=[Reads(read)])
    with pytest.raises(StageError, match=match) as info:
        ctrl.step()
    assert info.value.stage == "reads" and ctrl.results == {}  # nothing was stored
    return str(info.value)


def test_a_declared_input_is_served_and_an_undeclared_one_raises_naming_all_three():
    ctrl = Controller(stages=[Reads(lambda c: c.object_x)], object_x=0.25)
    assert ctrl.step() == Mark(0.25)
    message = _refused(lambda c: c.object_y, "reads input 'object_y'")
    assert "stage 'reads'" in message and "declares inputs ['object_x']" in message
    assert "in run()" in message
    # the same through the inputs mapping, and through its get()
    _refused(lambda c: c.inputs["object_z"], "reads input 'object_z'")
    _refused(lambda c: c.inputs.get("object_yaw", 0.0), "reads input 'object_yaw'")


def test_a_derived_value_needs_every_input_it_depends_on():
    message = _refused(lambda c: c.object.centre_of_mass[0], r"reads ctx.object, which depends")
    for missing in ("'object'", "'object_size'", "'object_y'", "'object_z'", "'object_yaw'"):
        assert missing in message
    assert "'object_x'" not in message.split("depends on")[1].split("]")[0]  # declared
    _refused(lambda c: c.object_shape.radius, r"ctx.object_shape, which depends on inputs "
                                               r"\['object', 'object_size'\]")
    _refused(lambda c: c.hand.nq, r"ctx.hand, which depends on inputs \['hand', 'robot'\]")
    # the hand's pose as shown depends on other stages' results: not in run()
    _refused(lambda c: c.T_hand_to_world[0, 3], "the state as shown")


def test_a_stage_declaring_no_pose_sees_the_object_in_its_own_frame():
    class Shape(Stage[Mark]):
        name = "shape"
        inputs = ("object", "object_size")

        def run(self, ctx):
            return Mark(float(ctx.object.centre_of_mass[0]) + ctx.object.radius)

    ctrl = Controller(stages=[Shape()], object_x=0.3, object_size={"radius": 0.02})
    assert ctrl.step() == Mark(pytest.approx(0.02))  # centred at its own origin
    assert ctrl.set(object_x=0.1) == [] and ctrl.set(object_size={"radius": 0.03}) == ["shape"]
    ctx = ctrl.context("shape", "draw")  # the view sees it where it stands
    assert ctx.object.centre_of_mass[0] == pytest.approx(0.1)


def test_controller_methods_and_other_stages_options_are_not_served():
    _refused(lambda c: len(c.set(object_x=0.1)), "reads controller.set")
    _refused(lambda c: len(c.options_for("grasp_space")), "options of stage 'grasp_space'")
    _refused(lambda c: len(c.stage_cache("grasp_space")), "cache of stage 'grasp_space'")
    with pytest.raises(AttributeError, match="has no 'colour'"):
        Controller(stages=[Reads(lambda c: c.colour)]).step()


def test_a_result_is_served_only_from_a_declared_upstream_stage_and_is_typed():
    ctrl = Controller(stages=[Upstream(), Downstream()], object_x=0.1, object_y=0.2)
    assert ctrl.run_stage("down") == Mark(pytest.approx(0.3))  # runs "up" first
    assert ctrl.set(object_y=0.0) == ["up", "down"]  # invalidation from the declarations
    # reading a stage it does not declare, by name or in the mapping, raises
    ctrl = Controller(stages=[Upstream(), Reads(lambda c: c.results["up"].value)])
    ctrl.run_stage("up")
    with pytest.raises(StageError, match="reads the result of 'up', a stage it does not"):
        ctrl.run_stage("reads")
    ctrl = Controller(stages=[Upstream(), Reads(lambda c: "up" in c.results)])
    with pytest.raises(StageError, match="result of 'up'"):
        ctrl.run()


def test_a_missing_upstream_result_raises_unless_a_default_is_given():
    ctrl = Controller(stages=[Upstream(), Downstream()])
    ctx = ctrl.context("down")
    with pytest.raises(StageError, match="needs the result of 'up', which is not current"):
        ctx.result(Upstream)
    assert ctx.result(Upstream, None) is None and dict(ctx.results) == {}
    ctrl.run_stage("up")
    assert ctx.result("up") is ctrl.results["up"] and dict(ctx.results) == {"up": Mark(0.0)}


def test_a_result_of_the_wrong_type_is_refused_and_not_stored():
    ctrl = Controller(stages=[Reads(lambda c: c.object_x)])
    ctrl.stage("reads").run = lambda ctx: {"value": 0.0}
    with pytest.raises(StageError, match="returned a dict; it declares results of type Mark"):
        ctrl.step()
    assert ctrl.results == {}
    assert Reads.result_type is Mark and Stage.result_type is None


def test_declarations_are_checked_when_the_controller_is_built():
    class Unknown(Upstream):
        name = "unknown"
        inputs = ("object_colour",)

    with pytest.raises(StageError, match=r"'unknown' declares inputs \['object_colour'\], "
                                         r"which are not inputs"):
        Controller(stages=[Unknown()])
    with pytest.raises(StageError, match="reads the result of 'up', which is a later stage"):
        Controller(stages=[Downstream(), Upstream()])
    with pytest.raises(StageError, match="reads the result of 'up', which is not in the "):
        Controller(stages=[Downstream()])


def test_draw_reads_any_input_but_results_only_of_declared_stages():
    seen = {}

    class Drawing(Upstream):
        name = "drawing"

        def draw(self, ctx, result, scene):
            seen["z"] = ctx.object_z  # undeclared, but read afresh on every scene
            seen["shown"] = ctx.T_hand_to_world
            seen["results"] = dict(ctx.results)

    class Peeking(Upstream):
        name = "peeking"

        def draw(self, ctx, result, scene):
            ctx.results["drawing"]  # noqa: B018 - not declared

    ctrl = Controller(stages=[Drawing()], object_z=0.3)
    ctrl.run()
    ctrl.scene()
    assert seen["z"] == pytest.approx(0.3) and seen["results"] == {}
    assert np.allclose(seen["shown"], ctrl.T_hand_to_world)
    ctrl = Controller(stages=[Drawing(), Peeking()])
    ctrl.run()
    with pytest.raises(StageError, match="'peeking' reads the result of 'drawing'.*in draw"):
        ctrl.scene()


def test_a_stage_with_the_older_run_signature_runs_unchanged():
    class Older(Stage):
        name = "older"
        inputs = ("object_x",)
        options = {"gain": 2.0}

        def run(self, controller, options, progress):
            progress(0.5, "halfway")
            return controller.object_x * options["gain"]

    events = []
    ctrl = Controller(stages=[Older()], object_x=0.1,
                      progress=lambda stage, fraction, message: events.append(fraction))
    assert Older.legacy_run and ctrl.step() == pytest.approx(0.2)
    assert 0.5 in events
    assert ctrl.set(object_x=0.2) == ["older"]


def test_the_three_old_hooks_are_refused_where_a_stage_defines_them():
    for hook in ("inputs_after_run", "follow_inputs", "inputs_set"):
        with pytest.raises(TypeError, match=f"the hook {hook}.. is gone; declare follows"):
            type("Old", (Stage,), {hook: lambda self, *a: {}})


def test_follow_serves_the_followed_inputs_and_requests_are_kept_until_the_run():
    ctrl = Controller(object="box")
    g = np.array([0.4, -0.2, 0.0, 0.1, 0.0])
    ctrl.set(synergy=g)  # no grasp space yet: a request
    space = ctrl.run_stage("grasp_space").space
    expected, _ = ctrl.hand.clip(space.mean + space.basis @ g)
    assert np.allclose(ctrl.hand_q, expected) and np.allclose(ctrl.synergy, g)
    ctrl.set(grasp_type="tripod")  # dropped; then the hand is posed after a synergy request
    ctrl.set(synergy=g)
    q = ctrl.hand.q_open.copy()
    ctrl.set(q=q)
    space = ctrl.run_stage("grasp_space").space
    assert np.allclose(ctrl.hand_q, q)  # the later pose wins
    assert np.allclose(ctrl.synergy, np.ravel(space.to_latent(q)))


# -- every default stage reads only what it declares, recorded ------------------------------
#: Configurations the lessons use, with small options, and the stages each runs.
CONFIGURATIONS = {
    "preshape": (dict(options={"preshape": {"animate": False}}), ["preshape", "grasp_space"]),
    "rollout": (dict(robot="panda+allegro", options={"preshape": {"animate": False},
                                                     "rollout": {"n_steps": 20}}),
                ["preshape", "grasp_space", "rollout"]),
    "warp+goal": (dict(object="mug", estimate_goal=True,
                       options={"warp": {"n_points": 30},
                                "goal": {"max_iter": 5, "restarts": 0, "animate": False}}),
                  ["grasp_space", "warp", "goal"]),
    "plan": (dict(robot="alex_psyonic", object="box", object_z=0.2, plan_grasps=True,
                  options={"hypotheses": {"resolution": 0.01, "spacing": 0.05}}),
             ["hypotheses", "rate", "select", "execute"]),
}


def test_the_configurations_run_every_default_stage():
    ran = {name for _, stages in CONFIGURATIONS.values() for name in stages}
    assert ran == {s.name for s in default_stages()}


@pytest.fixture
def recorded(monkeypatch):
    """Every context the controller makes, permissive: it serves everything and notes what
    the strict context would have refused."""
    contexts: list[StageContext] = []

    def recording(controller, stage, phase, **kwargs):
        ctx = StageContext(controller, stage, phase, strict=False, **kwargs)
        contexts.append(ctx)
        return ctx

    monkeypatch.setattr(controller_module, "StageContext", recording)
    return contexts


def _quick_reference_grasp(grasp_type):
    """A stand-in for :func:`graspviz.warping.reference_grasps` (which computes all seven
    reference grasps once per session): three fingers' contacts projected onto the source
    mug, the open hand. What the stages read does not depend on the grasp's values."""
    from graspviz.robots import load_hand
    from graspviz.warping.category import SOURCE_MUG
    from graspviz.warping.reference import project

    R = SOURCE_MUG.radius
    contacts, normals = project(SOURCE_MUG, np.array([[R, 0.0, 0.0], [-R, 0.01, 0.0],
                                                      [-R, -0.01, 0.02]]))
    return SimpleNamespace(grasp_type=grasp_type, object=SOURCE_MUG, contacts=contacts,
                           normals=normals, fingers=("thumb", "index", "middle"),
                           q=load_hand("humanlike").q_open, T_hand_to_world=np.eye(4))


@pytest.mark.parametrize("config", list(CONFIGURATIONS))
def test_every_default_stage_reads_only_what_it_declares(recorded, monkeypatch, config):
    import graspviz.stages.warp as warp_stage

    monkeypatch.setattr(warp_stage, "reference_grasps", _quick_reference_grasp)
    inputs, expected = CONFIGURATIONS[config]
    ctrl = Controller(**inputs)
    assert ctrl.stages == expected
    ctrl.run()
    ctrl.scene()
    if "grasp_space" in expected:  # follow, both ways
        ctrl.set(synergy=np.full(5, 0.1))
        hand = ctrl.hand
        ctrl.set_joint(hand.joint_names[1], float(hand.lower[1] + hand.upper[1]) / 2)
    ran = {c.stage for c in recorded if c.phase == "run"}
    assert ran == set(expected)
    undeclared = [m for c in recorded for m in c.undeclared]
    assert undeclared == []
    for ctx in recorded:  # and what was read is within the declarations, input by input
        stage = ctrl.stage(ctx.stage)
        if ctx.phase == "run":
            assert ctx.reads <= set(stage.inputs), (ctx.stage, ctx.reads - set(stage.inputs))
        if ctx.phase == "follow":
            assert ctx.reads <= {*stage.inputs, *stage.follows}
        assert ctx.results_read <= set(stage.upstream)


def test_the_recording_context_notes_an_undeclared_read(recorded):
    ctrl = Controller(stages=[Reads(lambda c: c.object_y)])
    ctrl.step()  # served
    assert [m for c in recorded for m in c.undeclared] == [
        "stage 'reads' reads input 'object_y', which it does not declare in run(); it "
        "declares inputs ['object_x'] and upstream results [] (Reads.inputs, .after)"]


# -- the same, statically: every branch of every stage module -----------------------------
#: What a context serves besides inputs, derived values and published attributes.
CONTEXT_API = {"options", "progress", "cache", "stage_cache", "options_for", "result",
               "results", "inputs", "input", "stage", "phase"}


def _param_names(fn: ast.FunctionDef) -> list[str]:
    return [a.arg for a in fn.args.args]


def undeclared_reads(source: str, stages: dict[str, Stage], input_names: set[str],
                     published: dict[str, str]) -> list[str]:
    """What the ``run`` and ``follow`` methods of the stage classes in ``source`` (and the
    helpers they hand their context to) read of the context without declaring it:
    ``ctx.<name>``, ``ctx.inputs["name"]`` / ``.get("name")`` / ``ctx.input("name")``.
    ``stages`` maps class names to instances; ``published`` attribute -> stage name."""
    tree = ast.parse(source)
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    problems: list[str] = []

    def check(cls_name: str, method: ast.FunctionDef, param: str, declared: set[str],
              upstream: set[str], seen: set[str]) -> None:
        key = f"{method.name}:{param}"
        if key in seen:
            return
        seen.add(key)
        where = f"{cls_name}.{method.name}"
        for node in ast.walk(method):
            if isinstance(node, ast.Call):  # a helper given the context: follow it
                for i, arg in enumerate(node.args):
                    if not (isinstance(arg, ast.Name) and arg.id == param):
                        continue
                    f = node.func
                    target, offset = None, 0
                    if isinstance(f, ast.Name) and f.id in functions:
                        target = functions[f.id]
                    elif (isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name)
                          and f.value.id in ("self", cls_name) and cls_name in classes):
                        body = {n.name: n for n in classes[cls_name].body
                                if isinstance(n, ast.FunctionDef)}
                        target, offset = body.get(f.attr), 1
                    if target is not None and i + offset < len(_param_names(target)):
                        check(cls_name, target, _param_names(target)[i + offset], declared,
                              upstream, seen)
            if not (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id == param):
                continue
            name = node.attr
            if name in CONTEXT_API:
                continue
            if name in DERIVED:
                if name == "object" and declared.isdisjoint(OBJECT_POSE):
                    name = "object_shape"  # such a stage sees the object in its own frame
                deps = DERIVED[name]
                missing = ["(the state as shown)"] if deps is None else sorted(
                    (set(deps) & input_names) - declared)
                if missing:
                    problems.append(f"{where} reads ctx.{name}: undeclared {missing}")
            elif name in input_names:
                if name not in declared:
                    problems.append(f"{where} reads input {name!r} undeclared")
            elif name in published:
                if published[name] not in upstream:
                    problems.append(f"{where} reads {name!r} of stage {published[name]!r}, "
                                    f"not upstream")
            else:
                problems.append(f"{where} reads ctx.{name}, which a context does not serve")
        for node in ast.walk(method):  # ctx.inputs["x"], ctx.inputs.get("x"), ctx.input("x")
            literal = None
            if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Attribute)
                    and node.value.attr == "inputs" and isinstance(node.value.value, ast.Name)
                    and node.value.value.id == param):
                literal = node.slice
            elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                  and node.args and (
                      (node.func.attr == "get" and isinstance(node.func.value, ast.Attribute)
                       and node.func.value.attr == "inputs"
                       and isinstance(node.func.value.value, ast.Name)
                       and node.func.value.value.id == param)
                      or (node.func.attr == "input" and isinstance(node.func.value, ast.Name)
                          and node.func.value.id == param))):
                literal = node.args[0]
            if isinstance(literal, ast.Constant) and literal.value not in declared:
                problems.append(f"{where} reads input {literal.value!r} undeclared")

    for cls_name, cls in classes.items():
        stage = stages.get(cls_name)
        if stage is None:
            continue
        for method in cls.body:
            if isinstance(method, ast.FunctionDef) and method.name in ("run", "follow"):
                declared = set(stage.inputs) | (set(stage.follows)
                                                if method.name == "follow" else set())
                check(cls_name, method, _param_names(method)[1], declared,
                      set(stage.upstream), set())
    return problems


def _catalogue():
    stages = {type(s).__name__: s for s in default_stages()}
    ctrl = Controller()
    published = {a: s.name for s in stages.values() for a in s.attributes}
    return stages, set(ctrl.input_specs), published


def test_the_static_check_finds_undeclared_reads_in_every_branch():
    stages, inputs, published = _catalogue()

    class Toy(Stage):
        name = "toy"
        inputs = ("object_x",)

    source = '''
class Toy:
    def run(self, ctx):
        if ctx.object_x > 0:
            return helper(ctx, 1) + ctx.inputs["object_y"]
        return self.other(ctx) + ctx.grasp_space + ctx.T_hand_to_world

    def other(self, c):
        return c.hand.nq + c.input("object_z")

def helper(context, k):
    return context.object_yaw + context.frobnicate
'''
    problems = undeclared_reads(source, {**stages, "Toy": Toy()}, inputs, published)
    text = "\n".join(problems)
    for expected in ("reads input 'object_y'", "reads input 'object_yaw'",
                     "ctx.frobnicate, which a context does not serve",
                     "'grasp_space' of stage 'grasp_space', not upstream",
                     "ctx.T_hand_to_world: undeclared ['(the state as shown)']",
                     "ctx.hand: undeclared ['hand', 'robot']", "reads input 'object_z'"):
        assert expected in text, expected
    assert len(problems) == 7


def test_no_stage_module_reads_what_its_stage_does_not_declare():
    stages, inputs, published = _catalogue()
    problems = []
    for path in sorted(STAGES_DIR.glob("*.py")):
        problems += undeclared_reads(path.read_text(), stages, inputs, published)
    assert problems == []
    # every default stage's class was found and checked
    found = {n.name for p in STAGES_DIR.glob("*.py") for n in ast.parse(p.read_text()).body
             if isinstance(n, ast.ClassDef)}
    assert set(stages) <= found
    for stage in stages.values():
        assert "ctx" in inspect.signature(type(stage).run).parameters  # the new signature


def test_moving_the_hand_drops_the_reach_that_started_from_its_old_posture():
    """The rollout starts from the hand's posture (its latent coordinates); it now declares
    ``q``, so a moved hand drops the reach (before, the old reach stayed current)."""
    ctrl = Controller(robot="panda+allegro", options={"preshape": {"animate": False},
                                                     "rollout": {"n_steps": 20}})
    first = ctrl.run_stage("rollout")
    hand = ctrl.hand
    i = hand.q_index(hand.joint_names[1])
    value = float(hand.lower[i] + 0.7 * (hand.upper[i] - hand.lower[i]))
    assert "rollout" in ctrl.set_joint(hand.joint_names[1], value)
    again = ctrl.run_stage("rollout")
    start = np.ravel(ctrl.grasp_space.to_latent(ctrl.hand_q))  # where the hand is now
    assert np.allclose(again.reach.g[0], start, atol=1e-9)
    assert not np.allclose(first.reach.g[0], start, atol=1e-3)


def test_whether_a_hand_wraps_a_cylinder_is_kept_per_controller():
    """The preshape stage's applicability cache lives in its controller's stage cache (it
    was a module global keyed by ``id(hand)``)."""
    a, b = Controller(), Controller()
    assert a.stage_cache("preshape")["wraps_a_cylinder"] == {"humanlike": True}
    a.stage_cache("preshape")["wraps_a_cylinder"]["humanlike"] = False  # a's alone
    assert "preshape" not in a.stages and "preshape" in b.stages
    c = Controller(robot="alex_psyonic")
    assert c.stage_cache("preshape")["wraps_a_cylinder"] == {c.hand.name: False}
    assert "preshape" not in c.stages
