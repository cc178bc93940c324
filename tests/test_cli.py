"""The command line."""

import json
import subprocess
import sys

from graspviz import cli


def test_info_json_lists_hands_robots_objects(capsys):
    assert cli.main(["info", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["hands"] == ["humanlike", "allegro"]
    assert "panda+allegro" in data["robots"] and "alex_psyonic" in data["robots"]
    assert data["objects"] == ["cylinder", "box", "sphere", "mug"]


def test_info_text_and_installed_entry_point():
    out = subprocess.run([sys.executable, "-m", "graspviz.cli", "info"], capture_output=True,
                         text=True, check=True).stdout
    assert "humanlike" in out and "mug" in out


def test_preshape_json_matches_engine(capsys):
    from graspviz.preshape import optimize_power_grasp

    assert cli.main(["preshape", "--radius", "0.03", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    res = optimize_power_grasp(0.03)
    assert data["x"] == res.x and data["objective"] == res.objective
    assert data["converged"] is True


def test_preshape_with_a_hand_json_matches_the_3d_engine(capsys):
    from graspviz.objects import Cylinder
    from graspviz.preshape import optimize_power_grasp_3d
    from graspviz.robots import load_hand

    assert cli.main(["preshape", "--radius", "0.03", "--hand", "humanlike", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    res = optimize_power_grasp_3d(load_hand("humanlike"), Cylinder(radius=0.03))
    assert data["x"] == res.x and data["objective"] == res.objective
    assert data["model"] == "3-D humanlike hand" and data["converged"] is True


def test_synergies_json_lists_five_ratios(capsys):
    assert cli.main(["synergies", "--grasp-type", "lateral", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert len(data["explained_variance_ratio"]) == 5 and "synthetic" in data["data"]


def test_bad_input_exits_2_with_a_message():
    proc = subprocess.run([sys.executable, "-m", "graspviz.cli", "preshape", "--radius", "-1"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "radius must be" in proc.stderr
    assert "Traceback" not in proc.stderr


# -- issue 11, item 12: output that cannot be written ends in a message, not a traceback ---
def test_output_to_a_full_disk_exits_1_with_a_message():
    for args in (["info"], ["info", "--json"], ["synergies", "--json"]):
        with open("/dev/full", "w") as full:  # every write: ENOSPC
            proc = subprocess.run([sys.executable, "-m", "graspviz.cli", *args], stdout=full,
                                  stderr=subprocess.PIPE, text=True)
        assert proc.returncode == 1, proc.stderr
        assert proc.stderr == (f"graspviz {args[0]}: error: cannot write the output "
                               "(No space left on device)\n")


class _Full:
    """A stdout whose writes fail like a full disk's."""

    def write(self, text):
        raise OSError(28, "No space left on device")

    def flush(self):
        pass


def test_main_reports_an_unwritable_stdout(monkeypatch, capsys):
    monkeypatch.setattr(sys, "stdout", _Full())
    assert cli.main(["info"]) == 1
    assert capsys.readouterr().err == ("graspviz info: error: cannot write the output "
                                       "(No space left on device)\n")


def test_a_closed_pipe_is_reported_too():
    proc = subprocess.Popen([sys.executable, "-m", "graspviz.cli", "info", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader went away (as with `| head -0`)
    err = proc.stderr.read().decode()
    assert proc.wait() == 1 and "cannot write the output (Broken pipe)" in err
    assert "Traceback" not in err and "Exception ignored" not in err
