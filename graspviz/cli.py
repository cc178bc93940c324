"""The ``graspviz`` command line: headless runs that print text or JSON.

``graspviz info [--json]`` lists the hands, robots, objects and grasp types graspviz
knows. Later subcommands run the engine's stages without a display.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from . import __version__, objects, robots


def _grasp_types() -> list[str]:
    try:
        from .synergies import GRASP_TYPES
    except ImportError:  # the synergies module is optional at this stage
        return []
    return list(GRASP_TYPES)


def info() -> dict:
    """What graspviz knows, as plain data (names only: nothing is loaded)."""
    return {
        "version": __version__,
        "hands": list(robots.HAND_NAMES),
        "robots": [f"{arm}+{hand}" for arm in ("panda", "ur5") for hand in robots.HAND_NAMES]
        + ["alex_psyonic"],
        "objects": list(objects.OBJECT_TYPES),
        "grasp_types": _grasp_types(),
    }


def _print_info(as_json: bool) -> None:
    data = info()
    if as_json:
        print(json.dumps(data, indent=2))
        return
    print(f"graspviz {data['version']}")
    for key in ("hands", "robots", "objects", "grasp_types"):
        values = ", ".join(data[key]) or "(none yet)"
        print(f"  {key.replace('_', ' '):12s} {values}")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed so that tests and docs can inspect it)."""
    parser = argparse.ArgumentParser(prog="graspviz", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"graspviz {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    p_info = sub.add_parser("info", help="list hands, robots, objects and grasp types")
    p_info.add_argument("--json", action="store_true", help="print JSON for machines")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``graspviz`` command; returns the exit status."""
    args = build_parser().parse_args(argv)
    if args.command == "info":
        _print_info(args.json)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
