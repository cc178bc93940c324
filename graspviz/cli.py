"""The ``graspviz`` command line: headless runs that print text or JSON.

* ``graspviz info [--json]``: the hands, robots, objects and grasp types graspviz knows;
* ``graspviz preshape [--radius R] [--inclination DEG] [--hand NAME] [--json]``: seed 000's
  power-grasp preshape (the paper's planar model, or a Pinocchio hand in 3-D);
* ``graspviz synergies [--grasp-type T] [--hand NAME] [--json]``: seed 001's grasp space
  (fitted on the synthetic demonstrations) and its explained variance.

Bad input ends with a one-line message on stderr and exit status 2; output that cannot
be written (a full disk, ``/dev/full``, a closed pipe) with a one-line message and exit
status 1; neither prints a traceback.
"""

from __future__ import annotations

import argparse
import json
import os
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


def _print_info(data: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(data, indent=2))
        return
    print(f"graspviz {data['version']}")
    for key in ("hands", "robots", "objects", "grasp_types"):
        values = ", ".join(data[key]) or "(none yet)"
        print(f"  {key.replace('_', ' '):12s} {values}")


def preshape(radius: float, inclination_deg: float = 0.0, hand: str | None = None,
             include_thumb: bool = False) -> dict:
    """Seed 000's optimum as plain data (metres, degrees)."""
    import math

    from .preshape import optimize_power_grasp, optimize_power_grasp_3d

    if hand is None:
        res = optimize_power_grasp(radius, inclination=math.radians(inclination_deg))
        extra = {"model": "planar (seed 000, Table 1)", "wrapped": res.wrap.wrapped}
    else:
        res = optimize_power_grasp_3d(robots.load_hand(hand), objects.Cylinder(radius=radius),
                                      include_thumb=include_thumb)
        extra = {"model": f"3-D {hand} hand"}
    return {"radius": radius, "x": res.x, "alpha_deg": math.degrees(res.alpha),
            "objective": res.objective, "n_evaluations": res.n_evaluations,
            "converged": bool(res.converged), **extra}


def synergy_summary(grasp_type: str, hand: str) -> dict:
    """Seed 001's grasp space of one type as plain data."""
    from . import synergies

    space = synergies.grasp_space(grasp_type, hand)
    return {"grasp_type": grasp_type, "hand": hand, "n_components": space.n_components,
            "explained_variance_ratio": [float(v) for v in space.explained_variance_ratio],
            "data": "synthetic demonstrations (graspviz.demos.synthetic_demonstrations, "
                    "seed 0)"}


def _print(data: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(data, indent=2))
        return
    for key, value in data.items():
        if isinstance(value, float):
            value = f"{value:.6g}"
        elif isinstance(value, list):
            value = ", ".join(f"{v:.4f}" for v in value)
        print(f"  {key.replace('_', ' '):26s} {value}")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed so that tests and docs can inspect it)."""
    parser = argparse.ArgumentParser(prog="graspviz", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"graspviz {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    p_info = sub.add_parser("info", help="list hands, robots, objects and grasp types")
    p_info.add_argument("--json", action="store_true", help="print JSON for machines")
    p_pre = sub.add_parser("preshape", help="seed 000: optimise a power-grasp preshape")
    p_pre.add_argument("--radius", type=float, default=0.0255, help="cylinder radius, m")
    p_pre.add_argument("--inclination", type=float, default=0.0,
                       help="index finger inclination, degrees (planar model)")
    p_pre.add_argument("--hand", choices=robots.HAND_NAMES, default=None,
                       help="a Pinocchio hand in 3-D (default: the paper's planar model)")
    p_pre.add_argument("--include-thumb", action="store_true",
                       help="3-D: count the thumb's joints in the objective")
    p_pre.add_argument("--json", action="store_true", help="print JSON for machines")
    p_syn = sub.add_parser("synergies", help="seed 001: a grasp space's explained variance")
    p_syn.add_argument("--grasp-type", default="multi")
    p_syn.add_argument("--hand", choices=robots.HAND_NAMES, default="allegro")
    p_syn.add_argument("--json", action="store_true", help="print JSON for machines")
    return parser


def _drop_stdout() -> None:
    """Point stdout at /dev/null, so that the interpreter's last flush cannot fail again."""
    try:
        sys.stdout.flush()
    except (OSError, ValueError):
        pass
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):  # no real file behind stdout (tests)
        pass


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``graspviz`` command; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "info":
            data = info()
        elif args.command == "preshape":
            data = preshape(args.radius, args.inclination, args.hand, args.include_thumb)
        else:  # "synergies" (argparse allows nothing else)
            data = synergy_summary(args.grasp_type, args.hand)
    except ValueError as exc:  # bad input: a clear message and exit status 2, no traceback
        parser.exit(2, f"graspviz {args.command}: error: {exc}\n")
    try:
        if args.command == "info":
            _print_info(data, args.json)
        else:
            _print(data, args.json)
        sys.stdout.flush()
    except OSError as exc:  # a full disk (/dev/full), a closed pipe: say so, exit 1
        _drop_stdout()
        try:
            sys.stderr.write(f"graspviz {args.command}: error: cannot write the output "
                             f"({exc.strerror or exc})\n")
            sys.stderr.flush()
        except OSError:
            pass
        return 1
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
