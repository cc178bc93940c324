"""Tests of graspviz.preshape.params: Table 1 of seed 000 and where its numbers come from."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from graspviz import humanlike
from graspviz import preshape as ps

ROOT = Path(__file__).resolve().parents[2]


def test_table1_values_and_the_printed_distal_thickness():
    p = ps.HandParams.table1()
    assert p.palm_length == 0.075 and p.palm_thickness == 0.025
    np.testing.assert_array_equal(p.link_lengths, [0.045, 0.025, 0.023])
    np.testing.assert_array_equal(p.link_thickness, [0.010, 0.0075, 0.007])
    printed = ps.HandParams.table1(printed=True)
    assert printed.link_thickness[2] == 0.025
    assert p.with_distal_thickness(0.009).link_thickness[2] == 0.009
    # the same hand as robots/humanlike_hand.json (y flips: paper frame y is ulnar)
    table = json.loads((ROOT / "robots" / "humanlike_hand.json").read_text())
    for i, name in enumerate(ps.FINGER_NAMES):
        finger = table["fingers"][name]
        np.testing.assert_allclose(p.link_lengths, finger["lengths"])
        np.testing.assert_allclose(p.link_thickness, finger["thickness"])
        np.testing.assert_allclose(p.mcp_positions[i], [finger["mcp"][0], -finger["mcp"][1]])
    assert table["palm_thickness"] == p.palm_thickness


def test_table1_numbers_are_those_of_the_humanlike_parameter_file():
    """HandParams.table1() reads robots/humanlike_hand.json: every number equal, not close."""
    table = json.loads((ROOT / "robots" / "humanlike_hand.json").read_text())
    assert ps.FINGER_NAMES == humanlike.FINGERS == ("index", "middle", "ring", "little")
    p = ps.HandParams.table1()
    assert p.palm_thickness == table["palm_thickness"]
    upper = math.radians(table["flexion_limit"][1])
    np.testing.assert_array_equal(p.flexion_upper, [upper] * 3)
    assert upper == math.pi / 2
    for i, name in enumerate(ps.FINGER_NAMES):
        finger = table["fingers"][name]
        assert p.palm_length == finger["mcp"][0]  # a0: every MCP at the end of the palm
        np.testing.assert_array_equal(p.link_lengths, finger["lengths"])
        np.testing.assert_array_equal(p.link_thickness, finger["thickness"])
        # the file's y is radial, the paper's ulnar
        np.testing.assert_array_equal(p.mcp_positions[i], [finger["mcp"][0], -finger["mcp"][1]])
    assert ps.DEFAULT_DISTAL_THICKNESS == table["fingers"]["index"]["thickness"][2]
    # the defaults of HandParams are Table 1 too, with Table 1's printed numbers
    default = ps.HandParams()
    for field in ("palm_length", "palm_thickness", "link_lengths", "link_thickness",
                  "mcp_positions", "flexion_upper"):
        np.testing.assert_array_equal(getattr(default, field), getattr(p, field))
    np.testing.assert_array_equal(
        p.mcp_positions, [[0.075, -0.025], [0.075, 0.0], [0.075, 0.020], [0.075, 0.038]])
    np.testing.assert_array_equal(p.flexion_upper, np.full(3, math.pi / 2))


def test_the_humanlike_docstring_names_a_call_that_works():
    """It used to name table1(distal_thickness="printed"), which raises TypeError."""
    assert "HandParams.table1(printed=True)" in humanlike.__doc__
    assert ps.HandParams.table1(printed=True).link_thickness[2] == 0.025
    assert "assume" in humanlike.__doc__  # the 7 mm reading is called an assumption
