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
