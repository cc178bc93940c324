"""The command line."""

import json
import math
import re
import shlex
import subprocess
import sys

import pytest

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
    assert data["converged"] is True and data["n_minima"] == len(res.minima)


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


@pytest.mark.parametrize("args", [["info", "--json"], ["info"], ["synergies", "--json"]])
def test_a_closed_stdout_gets_a_message_and_exit_status_1(args):
    # issue 23 item 15: `graspviz info --json >&-` printed an AttributeError traceback
    # (Python sets sys.stdout to None when file descriptor 1 is closed at start)
    command = " ".join(shlex.quote(a) for a in [sys.executable, "-m", "graspviz.cli", *args])
    proc = subprocess.run(f"{command} >&-", shell=True, capture_output=True, text=True)
    assert proc.returncode == 1
    assert proc.stderr == (f"graspviz {args[0]}: error: cannot write the output "
                           "(stdout is closed)\n")


def _strict_json(text):
    """json.loads that refuses Infinity and NaN, as strict parsers do."""
    def refuse(constant):
        raise ValueError(f"not strict JSON: {constant}")

    return json.loads(text, parse_constant=refuse)


def test_preshape_json_reports_both_minima_and_the_flags(capsys):
    from graspviz.preshape import optimize_power_grasp

    assert cli.main(["preshape", "--radius", "0.02", "--json"]) == 0
    data = _strict_json(capsys.readouterr().out)
    res = optimize_power_grasp(0.02)
    other = res.minima[1]
    assert data["n_minima"] == 2 and data["other_x"] == other.x
    assert data["other_objective"] == other.objective > data["objective"]
    assert data["on_bound"] is True and "kink" in data["bound_reason"]
    assert data["not_wrapped"] == "little" and data["other_not_wrapped"] == "index"
    assert data["wrapped"] is False
    assert data["other_human_diagonal"] is True and data["human_diagonal"] is False


def test_preshape_paper_reading():
    from graspviz.preshape import optimize_power_grasp

    data = cli.preshape(0.0255, model="paper")
    assert data["objective"] == optimize_power_grasp(0.0255, model="paper").objective
    assert "paper reading" in data["model"]
    with pytest.raises(ValueError, match="model applies to the paper's planar model only"):
        cli.preshape(0.0255, hand="humanlike", model="paper")


@pytest.mark.parametrize("degrees", ["70", "75", "79.9"])
def test_preshape_every_documented_inclination_works(capsys, degrees):
    assert cli.main(["preshape", "--inclination", degrees, "--json"]) == 0
    data = _strict_json(capsys.readouterr().out)
    assert math.isfinite(data["objective"])


@pytest.mark.parametrize("args, words", [
    (["--inclination", "20", "--hand", "humanlike"], "--inclination applies to the paper's "
                                                     "planar model only"),
    (["--include-thumb"], "--include-thumb needs --hand"),
    (["--inclination", "80"], "inclination must be finite with |inclination| < 80 deg"),
    (["--radius", "1e300"], "radius must be in (0, 1] m, got 1e+300"),
    (["--radius", "1e300", "--hand", "humanlike"], "radius must be a positive size in [0.0001"),
    (["--radius", "0.5", "--hand", "humanlike"], "too large for this hand to wrap"),
    (["--radius", "nan"], "radius must be"),
])
def test_preshape_refuses_what_it_would_ignore_or_cannot_do(args, words, capsys):
    # in this process (test_bad_input_exits_2_with_a_message runs the entry point): an
    # exception other than the parser's exit would fail the test as a traceback would
    try:
        status = cli.main(["preshape", *args, "--json"])
    except SystemExit as exc:
        status = exc.code
    out, err = capsys.readouterr()
    assert status == 2, out
    assert words in err and "Traceback" not in err
    assert out == "" and "Infinity" not in err and "NaN" not in err
    assert all(len(run) < 10 for run in re.findall(r"\d+", err))
