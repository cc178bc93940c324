"""The human-like five-finger hand that graspviz owns, generated from a parameter file.

The four fingers follow seed 000's Table 1: palm (CMC-MCP) length ``a0 = 75 mm``,
proximal/medial/distal phalanges ``45 / 25 / 23 mm``, thicknesses ``10 / 7.5 / 7 mm``
and a 25 mm thick palm. Table 1 prints the distal thickness as 25 mm, as thick as the
palm and three times the medial link; we *assume* a typo and use 7 mm, a value that
continues the printed decrease 10 -> 7.5 mm. No source gives 7 mm: it is our choice
(:mod:`graspviz.preshape.params` and lesson 02 show what the printed value gives). The
printed value stays available as ``graspviz.preshape.HandParams.table1(printed=True)``.

Kinematics (all revolute):

* index, middle, ring, little: ``<f>_mcp_abd`` (abduction, axis ``+z``), ``<f>_mcp``,
  ``<f>_pip``, ``<f>_dip`` (flexion, axis ``+y``, 0 to 90 degrees);
* thumb: ``thumb_cmc_abd`` (palmar abduction), ``thumb_cmc_flex`` (flexion across the
  palm), ``thumb_mcp`` and ``thumb_ip`` (flexion).

Hand frame (the ``palm`` link): origin at the CMC, the root of the palm on the middle
finger's line; ``+x`` distal along the fingers, ``+y`` radial (towards the thumb),
``+z`` dorsal, so the palm faces ``-z`` and positive flexion curls the fingers towards
``-z``. Finger joint centres lie in the palm's mid-plane ``z = 0``.

Geometry is simple and display-ready: a box palm, each phalanx a cylinder with a sphere
at its distal end (capsule-like; URDF has no capsule), the same shapes for collision.

``python -m graspviz.humanlike`` prints the URDF; ``robots/humanlike_hand.urdf`` is that
output, kept in the repository for users of other tools (a test checks they agree).
"""

from __future__ import annotations

import math
from pathlib import Path

from ._files import read_json
from .errors import DataFileError

#: Directory of the robot descriptions the project owns.
ROBOTS_DIR = Path(__file__).resolve().parent.parent / "robots"
PARAMS_FILE = ROBOTS_DIR / "humanlike_hand.json"
URDF_FILE = ROBOTS_DIR / "humanlike_hand.urdf"

FINGERS = ("index", "middle", "ring", "little")
SKIN = "0.93 0.76 0.64 1"
PALM = "0.85 0.66 0.55 1"


def load_params(path: Path | str = PARAMS_FILE) -> dict:
    """Read the hand parameter file (JSON; lengths in metres, angles in degrees) through the
    hardened reader (:func:`graspviz._files.read_json`: a size cap, UTF-8, and a
    :class:`~graspviz.errors.DataFileError` naming the file, line and column)."""
    table = read_json(Path(path), DataFileError)
    if not isinstance(table, dict):
        raise DataFileError(path, f"must hold a JSON object, got {type(table).__name__}")
    return table


def _fmt(values) -> str:
    return " ".join(f"{float(v):.6g}" for v in values)


def _joint(name: str, parent: str, child: str, xyz, rpy, axis, limit_deg) -> str:
    lo, hi = (math.radians(a) for a in limit_deg)
    return (
        f'  <joint name="{name}" type="revolute">\n'
        f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        f'    <origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>\n'
        f'    <axis xyz="{_fmt(axis)}"/>\n'
        f'    <limit lower="{lo:.6f}" upper="{hi:.6f}" effort="5" velocity="3"/>\n'
        "  </joint>\n"
    )


def _fixed(name: str, parent: str, child: str, xyz) -> str:
    return (
        f'  <joint name="{name}" type="fixed">\n'
        f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
        f'    <origin xyz="{_fmt(xyz)}" rpy="0 0 0"/>\n'
        "  </joint>\n"
    )


def _shapes(elements: list[tuple[str, str, tuple]], rgba: str) -> str:
    """Visual and collision blocks; each element ``(geometry_xml, xyz, rpy)``."""
    out = []
    for geometry, xyz, rpy in elements:
        origin = f'<origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>'
        out.append(
            f"    <visual>{origin}<geometry>{geometry}</geometry>"
            f'<material name="c{rgba.replace(" ", "_")}">'
            f'<color rgba="{rgba}"/></material></visual>\n'
        )
        out.append(f"    <collision>{origin}<geometry>{geometry}</geometry></collision>\n")
    return "".join(out)


def _phalanx_link(name: str, length: float, thickness: float) -> str:
    """A link whose frame sits at its proximal joint; the bone runs along ``+x``."""
    r = thickness / 2
    shapes = [
        (f'<cylinder radius="{r:.6g}" length="{length:.6g}"/>', (length / 2, 0, 0),
         (0, math.pi / 2, 0)),
        (f'<sphere radius="{r:.6g}"/>', (length, 0, 0), (0, 0, 0)),
    ]
    mass = 0.01
    inertia = (
        f'    <inertial><origin xyz="{length / 2:.6g} 0 0"/><mass value="{mass}"/>'
        '<inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>\n'
    )
    return f'  <link name="{name}">\n{inertia}{_shapes(shapes, SKIN)}  </link>\n'


def _empty_link(name: str) -> str:
    return (
        f'  <link name="{name}"><inertial><mass value="0.001"/>'
        '<inertia ixx="1e-8" ixy="0" ixz="0" iyy="1e-8" iyz="0" izz="1e-8"/></inertial></link>\n'
    )


def urdf_from_params(params: dict | None = None) -> str:
    """The human-like hand's URDF text from its parameters (see module docstring)."""
    p = load_params() if params is None else params
    t0 = float(p["palm_thickness"])
    width = float(p["palm_width"])
    a0 = max(float(f["mcp"][0]) for f in p["fingers"].values())
    ys = [float(f["mcp"][1]) for f in p["fingers"].values()]
    palm_centre = (a0 / 2, (max(ys) + min(ys)) / 2, 0.0)
    parts = ['<?xml version="1.0"?>\n<robot name="graspviz_humanlike_hand">\n']
    parts.append(
        '  <link name="palm">\n'
        '    <inertial><origin xyz="0.0375 0 0"/><mass value="0.4"/>'
        '<inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>\n'
        + _shapes([(f'<box size="{_fmt((a0, width, t0))}"/>', palm_centre, (0, 0, 0))], PALM)
        + "  </link>\n"
    )
    flex = p["flexion_limit"]

    # Thumb first, so that Pinocchio's joint order starts with it.
    th = p["thumb"]
    yaw = math.radians(float(th["cmc_yaw_deg"]))
    names = ("thumb_metacarpal", "thumb_proximal", "thumb_distal")
    parts.append(_empty_link("thumb_cmc_abd_link"))
    parts.append(
        _joint("thumb_cmc_abd", "palm", "thumb_cmc_abd_link", th["cmc"], (0, 0, yaw), (0, 1, 0),
               th["cmc_abduction_limit"])
    )
    # Flexion across the palm: rotation about -z turns the thumb towards the little finger.
    parts.append(_phalanx_link(names[0], th["lengths"][0], th["thickness"][0]))
    parts.append(
        _joint("thumb_cmc_flex", "thumb_cmc_abd_link", names[0], (0, 0, 0), (0, 0, 0), (0, 0, -1),
               th["cmc_flexion_limit"])
    )
    parts.append(_phalanx_link(names[1], th["lengths"][1], th["thickness"][1]))
    parts.append(
        _joint("thumb_mcp", names[0], names[1], (th["lengths"][0], 0, 0), (0, 0, 0), (0, 0, -1),
               th["mcp_flexion_limit"])
    )
    parts.append(_phalanx_link(names[2], th["lengths"][2], th["thickness"][2]))
    parts.append(
        _joint("thumb_ip", names[1], names[2], (th["lengths"][1], 0, 0), (0, 0, 0), (0, 0, -1),
               th["ip_flexion_limit"])
    )
    parts.append(_empty_link("thumb_tip"))
    parts.append(_fixed("thumb_tip_joint", names[2], "thumb_tip", (th["lengths"][2], 0, 0)))

    for finger in FINGERS:
        f = p["fingers"][finger]
        lengths, thick = f["lengths"], f["thickness"]
        abd = f"{finger}_mcp_abd_link"
        links = (f"{finger}_proximal", f"{finger}_medial", f"{finger}_distal")
        parts.append(_empty_link(abd))
        parts.append(_joint(f"{finger}_mcp_abd", "palm", abd, f["mcp"], (0, 0, 0), (0, 0, 1),
                            f["abduction_limit"]))
        parts.append(_phalanx_link(links[0], lengths[0], thick[0]))
        parts.append(_joint(f"{finger}_mcp", abd, links[0], (0, 0, 0), (0, 0, 0), (0, 1, 0), flex))
        parts.append(_phalanx_link(links[1], lengths[1], thick[1]))
        parts.append(_joint(f"{finger}_pip", links[0], links[1], (lengths[0], 0, 0), (0, 0, 0),
                            (0, 1, 0), flex))
        parts.append(_phalanx_link(links[2], lengths[2], thick[2]))
        parts.append(_joint(f"{finger}_dip", links[1], links[2], (lengths[1], 0, 0), (0, 0, 0),
                            (0, 1, 0), flex))
        parts.append(_empty_link(f"{finger}_tip"))
        parts.append(_fixed(f"{finger}_tip_joint", links[2], f"{finger}_tip", (lengths[2], 0, 0)))
    parts.append("</robot>\n")
    return "".join(parts)


if __name__ == "__main__":  # pragma: no cover - a generator script
    print(urdf_from_params(), end="")
