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
