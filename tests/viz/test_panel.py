"""The widget panel, driven headless: each widget action is one controller call."""

import numpy as np
import pytest

from graspviz.controller import Controller
from graspviz.errors import InputError
from graspviz.pipeline import Stage
from graspviz.viz import App, Viewer


class Boom(Stage):
    name = "boom"
    title = "Boom"

    def run(self, controller, options, progress):
        progress(0.5, "about to fail")
        raise RuntimeError("the engine failed on purpose")


@pytest.fixture
def app(tmp_path):
    return App(Controller(stages=[]), Viewer(), html_dir=tmp_path)


def test_pose_slider_moves_object_in_controller_and_scene(app):
    app.sections["pose"].sliders["object_x"].value = 0.2
    assert app.controller.object_x == pytest.approx(0.2)
    assert app.controller.scene().get("object").T_mesh_to_world[0, 3] == pytest.approx(0.2)
    assert app.error_area.value == ""


def test_joint_slider_moves_hand_and_fingertip_table(app):
    before = app.sections["fingertips"].view.value
    app.joint_sliders["index_mcp"].value = 1.2
    k = app.controller.hand.q_index("index_mcp")
    assert app.controller.hand_q[k] == pytest.approx(1.2)
    assert app.sections["fingertips"].view.value != before


def test_model_dropdown_switches_hand_and_rebuilds_joint_sliders(app):
    app.sections["model"].dropdown.value = "Allegro hand"
    assert app.controller.hand.name == "allegro"
    assert set(app.joint_sliders) == set(app.controller.hand.joint_names)
    app.sections["model"].dropdown.value = "Panda + Allegro"
    assert app.controller.robot == "panda+allegro"
    assert app.controller.scene().robots[0].model == "panda+allegro"


def test_engine_error_is_shown_next_to_step_not_raised(tmp_path):
    app = App(Controller(stages=[Boom()]), Viewer(), html_dir=tmp_path)
    app.sections["stages"].step_button.click()  # must not raise
    stages = app.sections["stages"]
    assert "the engine failed on purpose" in stages.message.value  # under the buttons
    assert "graspviz-error" in stages.message.value and app.error_area.value == ""
    assert app.errors[-1] == "RuntimeError: the engine failed on purpose"
    assert app.sections["stages"].progress.value == pytest.approx(0.5)
    assert "failed after" in app.sections["stages"].status.value
    # the stage did not run: Step stays available
    assert not app.sections["stages"].step_button.disabled


def test_synergy_sliders_disabled_until_grasp_space(app):
    assert all(s.disabled for s in app.sections["grasp"].synergy)
    assert "grasp space" in app.sections["grasp"].note.value


def test_save_html_writes_standalone_page(app, tmp_path):
    app.save_button.click()
    page = (tmp_path / "graspviz_scene.html").read_text()
    assert "<html" in page.lower() and len(page) > 100_000  # carries the viewer JS
    assert "saved" in app.save_result.value and app.error_area.value == ""
    app.save_name.value = "scene.txt"
    app.save_button.click()
    assert "must end in .html" in app.error_area.value


# -- issue 11, item 7: "Save HTML" writes only inside html_dir, never overwrites silently --
@pytest.fixture
def boxed(tmp_path):
    """An app whose html_dir is tmp_path/out, beside a directory it must never write to."""
    out, outside = tmp_path / "out", tmp_path / "outside"
    out.mkdir()
    outside.mkdir()
    return App(Controller(stages=[]), Viewer(), html_dir=out), out, outside


def _files(root):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*"))


@pytest.mark.parametrize("name, match", [
    ("../outside/evil.html", "no path separator"),
    ("..", "must not contain '..'"),
    ("..html", "must not contain '..'"),
    ("sub/page.html", "no path separator"),
    ("sub\\page.html", "no path separator"),
    ("/tmp/evil.html", "no path separator"),
    ("{outside}/evil.html", "no path separator"),
    (".hidden.html", "nor start with '.'"),
    ("evil\x00.html", "control characters"),
    ("line\nbreak.html", "control characters"),
    ("", "give a file name"),
    ("   ", "give a file name"),
    ("x" * 250 + ".html", "at most 200 bytes"),
    ("page.htm", "must end in .html"),
])
def test_save_button_refuses_names_that_leave_html_dir(boxed, tmp_path, name, match):
    app, out, outside = boxed
    before = _files(tmp_path)
    app.save_name.value = name.format(outside=outside)
    app.save_button.click()  # the widget's own button, as a Voila viewer presses it
    assert app.errors[-1].startswith("InputError: ") and match in app.errors[-1]
    assert app.error_area.value  # shown to the viewer
    assert _files(tmp_path) == before  # nothing written anywhere
    assert app.save_result.value == ""


def test_save_button_never_overwrites_silently(boxed):
    app, out, _ = boxed
    target = out / "mine.html"
    target.write_text("my notes")
    app.save_name.value = "mine.html"
    app.save_button.click()
    assert target.read_text() == "my notes"
    assert "mine.html exists" in app.errors[-1] and "tick 'overwrite'" in app.errors[-1]
    assert "mine.html exists" in app.error_area.value
    app.save_overwrite.value = True  # the viewer asks for it
    app.save_button.click()
    assert "<html" in target.read_text().lower() and app.error_area.value == ""
    assert app.save_overwrite.value is False  # asked for again next time
    app.save_button.click()
    assert "mine.html exists" in app.error_area.value
    assert _files(out) == ["mine.html"]  # no temporary file left behind


def test_save_button_replaces_a_symlink_never_writes_through_it(boxed):
    app, out, outside = boxed
    victim = outside / "victim.html"
    victim.write_text("keep me")
    (out / "link.html").symlink_to(victim)
    app.save_name.value = "link.html"
    app.save_button.click()  # without overwrite: refused, even though the target exists
    assert "link.html exists" in app.error_area.value
    (out / "dangling.html").symlink_to(outside / "new.html")
    app.save_name.value = "dangling.html"
    app.save_button.click()  # a dangling link is not followed either
    assert not (outside / "new.html").exists() and "exists" in app.error_area.value
    app.save_name.value = "link.html"
    app.save_overwrite.value = True
    app.save_button.click()  # overwrite: the link itself is replaced by a file
    assert victim.read_text() == "keep me"
    assert not (out / "link.html").is_symlink() and "<html" in (out / "link.html").read_text()


def test_save_html_python_api_refuses_to_overwrite_unless_asked(app, tmp_path):
    path = app.save_html(tmp_path / "a.html")
    first = path.read_text()
    with pytest.raises(FileExistsError, match="overwrite=True"):
        app.save_html(path)
    path.write_text("changed")
    assert app.save_html(path, overwrite=True) == path and path.read_text() == first


def test_bad_object_size_error_names_value(app):
    app.guard(lambda: app.controller.set(object_size={"radius": -0.01}))()
    assert "radius must be a positive" in app.error_area.value and "-0.01" in app.error_area.value
    assert app.controller.object.radius > 0
    assert np.isfinite(app.controller.fingertips()).all()


def test_step_syncs_joint_sliders_to_the_stage_result(tmp_path):
    app = App(Controller(), Viewer(), html_dir=tmp_path)
    app.sections["stages"].step_button.click()  # preshape: the hand closes on the cylinder
    assert app.controller.done == ["preshape"]
    for name, value in zip(app.controller.hand.joint_names, app.controller.hand_q, strict=True):
        assert app.joint_sliders[name].value == pytest.approx(value, abs=1e-9)
    assert "&#10003; preshape" in app.sections["stages"].stage_view.value


def test_model_label_follows_a_robot_controller(tmp_path):
    app = App(Controller(robot="alex_psyonic", stages=[]), Viewer(), html_dir=tmp_path)
    assert app.sections["model"].dropdown.value == "Alex (Psyonic hands)"


# -- issue 20, item 1: on a served app Save HTML is a download, never a file ---------------
@pytest.mark.parametrize(("env", "mode"), [
    ({}, "file"), ({"VOILA_BASE_URL": "/"}, "download"), ({"VOILA_KERNEL_ID": "k"}, "download"),
    ({"GRASPVIZ_CLASS": "1"}, "download"), ({"VOILA_BASE_URL": ""}, "file"),
])
def test_save_mode_follows_the_kernel_environment(env, mode):
    from graspviz.viz.panel import default_save_mode

    assert default_save_mode(env) == mode


def test_a_voila_kernel_gets_download_mode(monkeypatch, tmp_path):
    monkeypatch.setenv("VOILA_BASE_URL", "/")
    app = App(Controller(stages=[]), Viewer(), html_dir=tmp_path)
    assert app.save_mode == "download" and app.save_overwrite.layout.display == "none"


def test_download_mode_sends_the_page_and_writes_nothing(tmp_path, monkeypatch):
    """The button, pressed with any name a client can type, sends the standalone page over
    the comm (the browser saves it) and no file appears, in html_dir or the working
    directory."""
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    app = App(Controller(stages=[]), Viewer(), html_dir=out, save_mode="download")
    sent = []
    monkeypatch.setattr(app.viewer.widget, "send",
                        lambda msg, buffers=None: sent.append((msg, buffers)))
    app.save_name.value = "mine.html"
    app.save_button.click()
    (msg, buffers), = sent
    assert msg["type"] == "download" and msg["name"] == "mine.html"
    page = buffers[0].decode()
    assert page == app.viewer.static_html() and "<html" in page[:2000].lower()
    assert "sent" in app.save_result.value and "mine.html" in app.save_result.value
    app.save_button.click()  # twice: two messages with distinct ids (the page saves both)
    assert len(sent) == 2 and sent[0][0]["id"] != sent[1][0]["id"]
    for name in ["../up.html", "x\u202elmth.exe.html", "a.txt", "evil\x00.html"]:
        app.save_name.value = name
        app.save_button.click()
        assert len(sent) == 2 and app.errors, name  # refused, shown beside the control
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["out"]
    with pytest.raises(InputError, match="download"):
        app.save_named("mine.html")  # the file path is closed in download mode


def test_save_mode_must_be_known(tmp_path):
    with pytest.raises(InputError, match="'disk'"):
        App(Controller(stages=[]), Viewer(), html_dir=tmp_path, save_mode="disk")


def test_right_to_left_override_is_refused_in_file_mode_too(boxed):
    app, out, _ = boxed
    app.save_name.value = "x\u202elmth.exe.html"
    app.save_button.click()
    assert list(out.iterdir()) == [] and "right-to-left" in app.errors[-1]


@pytest.mark.parametrize("name", ["scene.txt", "scene.html.exe", "scene", "scene.htm"])
def test_viewer_save_html_refuses_other_suffixes(tmp_path, name):
    with pytest.raises(InputError, match=".html"):
        Viewer().save_html(tmp_path / name)
    assert list(tmp_path.iterdir()) == []


def test_viewer_save_html_refuses_symlinks(tmp_path):
    target = tmp_path / "target.txt"
    target.write_text("keep")
    link = tmp_path / "link.html"
    link.symlink_to(target)
    dangling = tmp_path / "dangling.html"
    dangling.symlink_to(tmp_path / "nowhere.html")
    for path in (link, dangling):
        with pytest.raises(InputError, match="symbolic link"):
            Viewer().save_html(path)
    assert target.read_text() == "keep" and not (tmp_path / "nowhere.html").exists()
    written = Viewer().save_html(tmp_path / "ok.html")  # a plain file is written
    assert "<html" in written.read_text()[:2000].lower()


def test_a_file_that_exists_beside_the_notebook_is_named_in_words(boxed, tmp_path,
                                                                    monkeypatch):
    # a bare file name is relative to the notebook's folder: the message says so (never
    # a bare ".")
    app, _, _ = boxed
    monkeypatch.chdir(tmp_path)
    (tmp_path / "page.html").write_text("mine")
    with pytest.raises(FileExistsError) as info:
        app.save_html("page.html")
    message = str(info.value)
    assert "page.html exists already in the notebook's folder" in message
    assert " in .;" not in message and (tmp_path / "page.html").read_text() == "mine"
    with pytest.raises(FileExistsError, match=f"in {tmp_path}"):
        app.save_html(tmp_path / "page.html")
