"""The ``graspviz`` command line: headless runs that print text or JSON.

* ``graspviz info [--json]``: the hands, robots, objects and grasp types graspviz knows;
* ``graspviz preshape [--radius R] [--inclination DEG] [--hand NAME] [--include-thumb]
  [--json]``: seed 000's power-grasp preshape (the paper's planar model, or a Pinocchio hand
  in 3-D), both minima of Eq. 1;
* ``graspviz synergies [--grasp-type T] [--hand NAME] [--json]``: seed 001's grasp space
  (fitted on the synthetic demonstrations) and its explained variance;
* ``graspviz table1 [--n N] [--seed S] [--no-rollout] [--json]``: seed 001's Table I
  (fingertip-to-contact distance after grasping per grasp space, on N random target mugs)
  beside the paper's.
* ``graspviz class [NOTEBOOK] [--root DIR] [--port 8866] [--ip 127.0.0.1] [--pool N]
  [--max-kernels N] [--cull-idle S] ...``: serve the whole course (or one lesson) to a
  class as a Voila app (``graspviz.classroom``).
* ``graspviz hub [--ip 127.0.0.1] [--port 8000] [--password P] [--cull-servers S]
  [--cull-idle S] [--auth shared-password|dummy] [--root DIR]``: a JupyterHub, one server
  per student landing on the tour (``graspviz.hub``, ``deploy/jupyterhub/``).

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
        "robots": list(robots.ROBOT_NAMES),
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
             include_thumb: bool = False, model: str = "exact") -> dict:
    """Seed 000's optimum as plain data (metres, degrees): the lower minimum (``x``,
    ``alpha_deg``, ...) and, when the search found two, the other (``other_x``, ...), each
    with which grasp it is, whether it lies on a bound or a kink and which fingers do not
    wrap (``not_wrapped``, comma-separated names).

    ``inclination_deg`` (the index finger's inclination, degrees) and ``model`` apply to the
    paper's planar model only, ``include_thumb`` to a 3-D ``hand`` only: a combination that
    would ignore one of them is refused (``ValueError``), as is any result that is not a
    finite number.
    """
    import math

    from .preshape import optimize_power_grasp, optimize_power_grasp_3d

    if hand is None:
        if include_thumb:
            raise ValueError("--include-thumb needs --hand: the paper's planar model has no "
                             "thumb")
        res = optimize_power_grasp(radius, inclination=math.radians(inclination_deg),
                                   model=model)
        extra = {"model": f"planar (seed 000, Table 1), {model} reading"}
        fingers = ["index", "middle", "ring", "little"]
    else:
        if inclination_deg != 0.0:
            raise ValueError("--inclination applies to the paper's planar model only; with "
                             "--hand the 3-D hand's fingers keep their own abduction (drop "
                             "--inclination, or drop --hand)")
        if model != "exact":
            raise ValueError("model applies to the paper's planar model only (not with a "
                             "hand)")
        res = optimize_power_grasp_3d(robots.load_hand(hand), objects.Cylinder(radius=radius),
                                      include_thumb=include_thumb)
        extra = {"model": f"3-D {hand} hand"}
        fingers = list(res.wrap.finger_names)

    def minimum(m, prefix: str) -> dict:
        loose = [f for f, w in zip(fingers, m.wrapped, strict=True) if not w]
        return {f"{prefix}x": m.x, f"{prefix}alpha_deg": math.degrees(m.alpha),
                f"{prefix}objective": m.objective, f"{prefix}grasp": m.grasp,
                f"{prefix}human_diagonal": m.human_diagonal,
                f"{prefix}on_bound": bool(m.on_bound), f"{prefix}bound_reason": m.bound_reason,
                f"{prefix}not_wrapped": ", ".join(loose)}

    data = {"radius": radius, **minimum(res, ""), "n_evaluations": res.n_evaluations,
            "converged": bool(res.converged),
            "wrapped": all(bool(w) for f, w in zip(fingers, res.wrapped, strict=True)
                           if f != "thumb"),
            **extra, "n_minima": len(res.minima)}
    for m in res.minima[1:2]:
        data.update(minimum(m, "other_"))
    numbers = [v for v in data.values() if isinstance(v, float)]
    if not all(math.isfinite(v) for v in numbers):  # never Infinity or NaN in the output
        raise ValueError(f"the preshape of radius {radius:.4g} m has no finite optimum")
    return data


def synergy_summary(grasp_type: str, hand: str) -> dict:
    """Seed 001's grasp space of one type as plain data."""
    from . import synergies

    space = synergies.grasp_space(grasp_type, hand)
    return {"grasp_type": grasp_type, "hand": hand, "n_components": space.n_components,
            "explained_variance_ratio": [float(v) for v in space.explained_variance_ratio],
            "data": "synthetic demonstrations (graspviz.demos.synthetic_demonstrations, "
                    "seed 0)"}


def table1(n: int = 50, seed: int = 0, rollout: bool = True) -> dict:
    """Seed 001's Table I (:func:`graspviz.experiments.fingertip_error_table`) as plain data,
    with its text form under ``"text"``; ``rollout=False`` (``--no-rollout``): the goal
    postures' fingertips, without the Panda's reach and grasp."""
    from .experiments import fingertip_error_table

    table = fingertip_error_table(n=n, seed=seed, rollout=rollout)
    return {**table.as_dict(), "text": table.format()}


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
                       help="index finger inclination, degrees, |.| < 80 (planar model only)")
    p_pre.add_argument("--hand", choices=robots.HAND_NAMES, default=None,
                       help="a Pinocchio hand in 3-D (default: the paper's planar model)")
    p_pre.add_argument("--include-thumb", action="store_true",
                       help="3-D: count the thumb's joints in the objective")
    p_pre.add_argument("--json", action="store_true", help="print JSON for machines")
    p_syn = sub.add_parser("synergies", help="seed 001: a grasp space's explained variance")
    p_syn.add_argument("--grasp-type", default="multi")
    p_syn.add_argument("--hand", choices=robots.HAND_NAMES, default="allegro")
    p_syn.add_argument("--json", action="store_true", help="print JSON for machines")
    p_t1 = sub.add_parser("table1", help="seed 001: Table I, fingertip error after grasping")
    p_t1.add_argument("--n", type=int, default=50, help="random target mugs (>= 50 for the "
                      "paper's table)")
    p_t1.add_argument("--seed", type=int, default=0, help="seed of the targets")
    p_t1.add_argument("--no-rollout", action="store_true", help="fingertips of the goal "
                      "postures, without the arm's reach and grasp (much faster)")
    p_t1.add_argument("--json", action="store_true", help="print JSON for machines")
    _add_class_parser(sub)
    _add_hub_parser(sub)
    return parser


def _add_hub_parser(sub) -> None:
    from . import hub as h

    p = sub.add_parser("hub", help="a JupyterHub for a class: one server per student",
                       description="Start JupyterHub (deploy/jupyterhub/jupyterhub_config.py): "
                       "one single-user server per student with Voila, landing on the tour; "
                       "idle servers stopped by jupyterhub-idle-culler; a class password.")
    p.add_argument("--ip", default="127.0.0.1", help="address to bind (default 127.0.0.1, "
                   "this machine only)")
    p.add_argument("--port", type=int, default=h.PORT,
                   help=f"port, {h.PORT_RANGE[0]}-{h.PORT_RANGE[1]} (default {h.PORT}; the "
                   f"hub's API takes port+81, the proxy's API port+1, both on 127.0.0.1)")
    p.add_argument("--auth", choices=h.AUTHENTICATORS, default="shared-password",
                   help="shared-password (default: any name, the class password) or dummy "
                   "(any name, any password; loopback only, for tests)")
    p.add_argument("--password", default=None, help="the class password, 8 characters or "
                   "more (default: generated and printed; better: GRASPVIZ_HUB_PASSWORD in "
                   "the environment, which other users cannot read in the process list)")
    p.add_argument("--cull-servers", type=int, default=h.CULL_SERVERS,
                   help=f"seconds, {h.CULL_SERVERS_RANGE[0]}-{h.CULL_SERVERS_RANGE[1]}, after "
                   f"which an idle student's server is stopped (default {h.CULL_SERVERS})")
    p.add_argument("--cull-idle", type=int, default=h.CULL_IDLE,
                   help=f"seconds, 1-86400, after which a closed page's kernel is shut down "
                   f"(default {h.CULL_IDLE}, as graspviz class)")
    p.add_argument("--root", default=None, help="the course folder (default: graspviz's own "
                   "lessons)")


def _serve_hub(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    """``graspviz hub``: bad input exits 2, a missing package 1; else becomes JupyterHub."""
    from . import hub
    from .errors import GraspvizError

    password = args.password or os.environ.get("GRASPVIZ_HUB_PASSWORD") or None
    try:
        hub.serve(args.ip, args.port, args.auth, password, args.cull_servers,
                  args.cull_idle, root=args.root)
    except ValueError as exc:
        parser.exit(2, f"graspviz hub: error: {exc}\n")
    except GraspvizError as exc:  # JupyterHub, the culler or the proxy missing
        parser.exit(1, f"graspviz hub: error: {exc}\n")
    return 0  # reached only when os.execve is replaced (tests)


def _add_class_parser(sub) -> None:
    from . import classroom as c

    p = sub.add_parser("class", help="serve the course (or one lesson) to a class as a "
                       "Voila app",
                       description="Serve the whole course (the tour and every lesson), or "
                       "one notebook, to a class: Voila with warm kernels, a cap on kernels, "
                       "idle kernels culled, nothing served but the course, nothing fetched "
                       "from outside.")
    p.add_argument("notebook", nargs="?", default=None,
                   help="one notebook only: a lesson (00_tour, 01, meet_the_hands, ...) or a "
                   "path to a .ipynb file in the served folder (default: the whole course)")
    p.add_argument("--root", default=None, help="the folder to serve (default: graspviz's "
                   "own lessons, " + str(c.LESSONS_DIR) + ")")
    p.add_argument("--port", type=int, default=c.PORT,
                   help=f"port, {c.PORT_RANGE[0]}-{c.PORT_RANGE[1]} (default {c.PORT})")
    p.add_argument("--ip", default="127.0.0.1", help="address to bind (default 127.0.0.1, "
                   "this machine only; another address prints a warning)")
    p.add_argument("--pool", type=int, default=c.POOL,
                   help=f"warm kernels of the tour (or the one notebook), "
                   f"{c.POOL_RANGE[0]}-{c.POOL_RANGE[1]} (default {c.POOL}; about the number "
                   f"of students arriving at once)")
    p.add_argument("--lesson-pool", type=int, default=c.LESSON_POOL,
                   help=f"warm kernels of every other lesson, {c.POOL_RANGE[0]}-"
                   f"{c.POOL_RANGE[1]} (default {c.LESSON_POOL})")
    p.add_argument("--max-kernels", type=int, default=None,
                   help=f"most kernels running at once, {c.MAX_KERNELS_RANGE[0]}-"
                   f"{c.MAX_KERNELS_RANGE[1]}, at least the warm kernels (default: "
                   f"{c.MEMORY_SHARE:.0%} of this machine's memory at {c.GB_PER_KERNEL} GB "
                   f"a kernel, {c.default_max_kernels()} here); past it a page says the "
                   f"class is full (HTTP 503)")
    p.add_argument("--cull-idle", type=int, default=c.CULL_IDLE,
                   help=f"seconds, {c.CULL_RANGE[0]}-{c.CULL_RANGE[1]}, after which a kernel "
                   f"whose page closed is shut down (default {c.CULL_IDLE})")
    p.add_argument("--connect-grace", type=int, default=c.CONNECT_GRACE,
                   help=f"seconds, {c.GRACE_RANGE[0]}-{c.GRACE_RANGE[1]}, after which a "
                   f"kernel that no page connected to is shut down (default "
                   f"{c.CONNECT_GRACE})")
    p.add_argument("--refill-delay", type=float, default=c.REFILL_DELAY,
                   help=f"seconds, {c.REFILL_RANGE[0]:g}-{c.REFILL_RANGE[1]:g}, from a page "
                   "taking a warm kernel to the start of its replacement (default "
                   f"{c.REFILL_DELAY:g}: after a class's rush, not during it)")


def _serve_class(parser: argparse.ArgumentParser, args: argparse.Namespace) -> int:
    """``graspviz class``: bad input exits 2, a missing package 1; else becomes Voila."""
    from . import classroom
    from .errors import GraspvizError

    try:
        classroom.serve(args.notebook, args.port, args.ip, args.pool, args.cull_idle,
                        args.refill_delay, root=args.root, max_kernels=args.max_kernels,
                        connect_grace=args.connect_grace, lesson_pool=args.lesson_pool)
    except ValueError as exc:
        parser.exit(2, f"graspviz class: error: {exc}\n")
    except GraspvizError as exc:  # Voila or fontawesomefree missing
        parser.exit(1, f"graspviz class: error: {exc}\n")
    return 0  # reached only when os.execve is replaced (tests)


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
    if args.command == "class":
        return _serve_class(parser, args)
    if args.command == "hub":
        return _serve_hub(parser, args)
    if sys.stdout is None:  # started with stdout closed (`>&-`): nowhere to write the output
        _error(f"graspviz {args.command}: error: cannot write the output (stdout is closed)\n")
        return 1
    try:
        if args.command == "info":
            data = info()
        elif args.command == "preshape":
            data = preshape(args.radius, args.inclination, args.hand, args.include_thumb)
        elif args.command == "table1":
            data = table1(args.n, args.seed, rollout=not args.no_rollout)
        else:  # "synergies" (argparse allows nothing else)
            data = synergy_summary(args.grasp_type, args.hand)
    except ValueError as exc:  # bad input: a clear message and exit status 2, no traceback
        parser.exit(2, f"graspviz {args.command}: error: {exc}\n")
    try:
        if args.command == "info":
            _print_info(data, args.json)
        elif args.command == "table1":
            text = data.pop("text")
            print(json.dumps(data, indent=2) if args.json else text)
        else:
            _print(data, args.json)
        sys.stdout.flush()
    except OSError as exc:  # a full disk (/dev/full), a closed pipe: say so, exit 1
        _drop_stdout()
        _error(f"graspviz {args.command}: error: cannot write the output "
               f"({exc.strerror or exc})\n")
        return 1
    return 0


def _error(message: str) -> None:
    """Write ``message`` to stderr if there is one that takes it (it may be closed too)."""
    if sys.stderr is None:
        return
    try:
        sys.stderr.write(message)
        sys.stderr.flush()
    except (OSError, ValueError):
        pass


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
