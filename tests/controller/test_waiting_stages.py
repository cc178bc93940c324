"""What the controller says about the stages that do not apply (``Controller.waiting``):
each default stage states what it needs, and the objects it names are exactly those it
applies to."""

import itertools

from graspviz import Controller

OBJECTS = ("cylinder", "box", "sphere", "mug")


def _applying_objects() -> dict[str, set[str]]:
    """Per default stage, the objects with which it applies in some configuration."""
    seen: dict[str, set[str]] = {}
    for model in ({"hand": "humanlike"}, {"hand": "allegro"}, {"robot": "panda+allegro"},
                  {"robot": "alex_psyonic"}):
        c = Controller(**model)
        for obj, plan, goal in itertools.product(OBJECTS, (False, True), (False, True)):
            c.set(object=obj, plan_grasps=plan, estimate_goal=goal)
            for name in c.stages:
                seen.setdefault(name, set()).add(obj)
    return seen


def test_every_stage_says_what_it_needs_and_names_the_objects_it_takes():
    c = Controller()
    applying = _applying_objects()
    waiting = Controller(robot="alex_psyonic").waiting()
    assert set(waiting) == {s for s in c.waiting()} | set(c.stages)  # every stage, there
    for name, needs in waiting.items():
        assert needs, f"stage {name!r} says nothing of what it needs"
        named = {obj for obj in OBJECTS if obj in needs}
        takes = applying.get(name, set())
        assert takes, f"stage {name!r} never applies"
        if takes != set(OBJECTS):  # a stage for some objects names them
            assert named == takes, (name, needs, takes)
        else:
            assert named == set(), (name, needs)


def test_the_app_lists_what_each_stage_needs_when_none_applies(tmp_path):
    from graspviz.viz import App, Viewer

    app = App(Controller(robot="alex_psyonic"), Viewer(), html_dir=tmp_path)
    text = app.sections["stages"].stage_view.value
    assert "no stage applies to these inputs" in text
    assert "preshape: needs a cylinder, and a hand whose fingers wrap one" in text
    assert "select: needs plan_grasps on" in text
