"""Serve one lesson to a class: the command line of ``graspviz class`` (issue 15).

A teacher's machine runs one Voila server; every student opens the same page. This module
only *builds* the Voila command line and its environment, then replaces itself with Voila
(``os.execve``): every behaviour comes from Voila's and Jupyter Server's own settings.

* **Warm kernels**: Voila's kernel preheating (``VoilaConfiguration.preheat_kernel``,
  ``default_pool_size``): ``pool`` kernels run the notebook before anyone asks, and a
  student's page takes one of them instead of waiting for the notebook to run. Voila
  refills the pool ``refill_delay`` seconds after each page takes a kernel
  (``VoilaKernelManager.fill_delay``; Voila's default is 1 s, ours :data:`REFILL_DELAY`):
  a refill costs about 4 s of CPU (a kernel starts and runs the notebook), so refills that
  start while a class is still arriving slow down the pages that are loading.
* **No leaked kernels**: Jupyter Server's idle culling (``MappingKernelManager.
  cull_idle_timeout``, ``cull_interval``, ``cull_connected=False``): a kernel with no page
  connected and no activity for ``cull_idle`` seconds is shut down; open pages and the warm
  pool are never culled. Voila's own shutdown on page close fails (``403 '_xsrf' argument
  missing``, voila#1458): its ``beforeunload`` beacon sends the ``_xsrf`` cookie, which the
  page handler never sets, so culling is what ends a closed page's kernel. The kernel
  manager is Jupyter Server's with one race closed (:mod:`graspviz.classroom_kernels`: a
  warm kernel just handed to a page is not culled before the page can connect).
* **Nothing fetched from outside**: Voila's ``lab`` template links Font Awesome (the
  buttons' icons) from a CDN. :func:`prepare_template` writes a template of our own that
  extends ``lab`` and points those two links at a copy served by this server, from the
  ``fontawesomefree`` package (Font Awesome Free, installed by ``scripts/setup``).
* **Loopback by default**; another address must be asked for with ``ip`` and prints
  :data:`OPEN_WARNING`.
"""

from __future__ import annotations

import hashlib
import importlib.util
import ipaddress
import os
import shutil
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ._checks import check_int, check_real
from .errors import GraspvizError, InputError

__all__ = ["CULL_IDLE", "LESSONS_DIR", "OPEN_WARNING", "POOL", "PORT", "REFILL_DELAY",
           "TEMPLATE_NAME",
           "ClassServer", "MissingDependencyError", "build", "cull_interval",
           "find_notebook", "is_loopback", "lessons", "prepare_template", "serve"]

LESSONS_DIR = Path(__file__).resolve().parent.parent / "notebooks"
PORT = 8866  # Voila's own default
POOL = 4  # warm kernels kept ready (about 0.3 GB each; raise it to the class size)
CULL_IDLE = 600  # seconds without a page and without activity before a kernel is culled
#: Seconds after a page takes a warm kernel before Voila starts its replacement: after the
#: rush of a class arriving, not during it (a page beyond the pool waits this long too).
REFILL_DELAY = 10.0
REFILL_RANGE = (0.0, 3600.0)
PORT_RANGE = (1, 65535)
POOL_RANGE = (0, 64)
CULL_RANGE = (1, 86400)
TEMPLATE_NAME = "graspviz-class"
OPEN_WARNING = ("graspviz class: warning: serving on {ip}:{port}, not on loopback: anyone "
                "who can reach this machine on port {port} can open and use the app (there "
                "is no password). Use the default --ip 127.0.0.1 to serve this machine only.")

# Voila's lab template (0.5) links Font Awesome 5 from this CDN folder; ours serves the same
# two style sheets (all.min.css, v4-shims.min.css) from the fontawesomefree package.
FONT_AWESOME_CDN = "https://cdn.jsdelivr.net/npm/@fortawesome/fontawesome-free@^5/css/"
FONT_AWESOME_SHEETS = ("all.min.css", "v4-shims.min.css")
_INDEX = """{%- extends 'lab/index.html.j2' -%}
{#- graspviz class: Voila's lab template, with Font Awesome served by this server (the
    fontawesomefree package) instead of a CDN. Written by graspviz.classroom. -#}
{%- block notebook_css -%}
{{ super() | replace('@CDN@',
                     resources.base_url ~ 'voila/templates/@NAME@/static/fontawesome/css/') }}
{%- endblock notebook_css -%}
""".replace("@CDN@", FONT_AWESOME_CDN).replace("@NAME@", TEMPLATE_NAME)
_CONF = '{"base_template": "lab"}\n'


class MissingDependencyError(GraspvizError):
    """A package ``graspviz class`` needs (Voila, fontawesomefree) is not installed."""


def lessons(directory: Path = LESSONS_DIR) -> list[str]:
    """The lesson notebooks' file names in ``directory``, sorted."""
    return sorted(p.name for p in Path(directory).glob("*.ipynb"))


def find_notebook(name: str, directory: Path = LESSONS_DIR) -> Path:
    """The notebook ``name`` names: a path to an ``.ipynb`` file, or a lesson of
    ``directory`` by file name (``01_meet_the_hands.ipynb``), stem, number (``01``) or
    title (``meet_the_hands``, ``tour``). Raises :class:`InputError` naming the lessons."""
    path = Path(name).expanduser()
    if path.suffix == ".ipynb" and path.is_file():
        return path.resolve()
    found = lessons(directory)
    key = name.removesuffix(".ipynb")
    for file in found:
        stem = file.removesuffix(".ipynb")
        number, _, title = stem.partition("_")
        if key in (stem, number, title):
            return (Path(directory) / file).resolve()
    names = ", ".join(found) or f"(none: {directory} holds no notebook)"
    raise InputError(f"notebook {name!r} is neither a .ipynb file nor a lesson; the lessons "
                     f"are {names} (give a file name, its number such as 01, or a path)",
                     "notebook", name)


def is_loopback(ip: str) -> bool:
    """Whether ``ip`` (an address or ``localhost``) reaches this machine only."""
    if ip == "localhost":
        return True
    return ipaddress.ip_address(ip).is_loopback


def _check_ip(ip: str) -> str:
    if ip == "localhost":
        return ip
    try:
        ipaddress.ip_address(ip)
    except ValueError:
        raise InputError(f"ip must be an IP address (127.0.0.1 serves this machine only, "
                         f"0.0.0.0 every network) or localhost, got {ip!r}", "ip",
                         ip) from None
    return ip


def cull_interval(cull_idle: int) -> int:
    """How often (seconds) Jupyter Server looks for idle kernels: half the idle timeout,
    between 1 and 60 s, so that a closed page's kernel ends at most ``1.5 cull_idle``
    seconds (and at most a minute past ``cull_idle``) after the page closed."""
    return max(1, min(60, cull_idle // 2))


def _font_awesome() -> Path:
    """The folder of Font Awesome Free's ``css/`` and ``webfonts/`` (fontawesomefree)."""
    spec = importlib.util.find_spec("fontawesomefree")
    if spec is None or not spec.submodule_search_locations:
        raise MissingDependencyError(
            "the fontawesomefree package (Font Awesome Free, the buttons' icons served "
            "locally) is not installed: run bash scripts/setup, or pip install "
            "fontawesomefree")
    root = Path(next(iter(spec.submodule_search_locations))) / "static" / "fontawesomefree"
    for sheet in FONT_AWESOME_SHEETS:
        if not (root / "css" / sheet).is_file():
            raise MissingDependencyError(f"fontawesomefree has no css/{sheet} in {root}")
    return root


def prepare_template(cache: Path | None = None) -> Path:
    """Write the ``graspviz-class`` Voila template (once per content) and return the Jupyter
    data folder that holds it (to put on ``JUPYTER_PATH``).

    The folder is ``<cache>/graspviz/class-<hash>/`` (``cache``: ``$XDG_CACHE_HOME`` or
    ``~/.cache``) with ``voila/templates/graspviz-class/{conf.json, index.html.j2}`` and
    ``static/fontawesome/{css, webfonts}``, a copy of the installed Font Awesome Free's
    style sheets and fonts (about 1 MB).
    """
    fa = _font_awesome()
    if cache is None:
        cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    digest = hashlib.sha256(f"copy:{_INDEX}{_CONF}{fa}".encode()).hexdigest()[:12]
    root = Path(cache) / "graspviz" / f"class-{digest}"
    if (root / "voila" / "templates" / TEMPLATE_NAME / "index.html.j2").is_file():
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".class-", dir=root.parent))
    template = tmp / "voila" / "templates" / TEMPLATE_NAME
    (template / "static").mkdir(parents=True)
    (template / "conf.json").write_text(_CONF)
    (template / "index.html.j2").write_text(_INDEX)
    # a copy, not a link: Tornado's static handler refuses links that leave its folder
    fa_copy = template / "static" / "fontawesome"
    (fa_copy / "css").mkdir(parents=True)
    for sheet in FONT_AWESOME_SHEETS:
        shutil.copy2(fa / "css" / sheet, fa_copy / "css" / sheet)
    shutil.copytree(fa / "webfonts", fa_copy / "webfonts")
    try:
        tmp.rename(root)
    except OSError:  # another launch wrote the same folder meanwhile: keep theirs
        shutil.rmtree(tmp, ignore_errors=True)
    return root


@dataclass(frozen=True)
class ClassServer:
    """A Voila command line and its environment, ready to run."""

    notebook: Path
    url: str
    argv: list[str]
    env: dict[str, str]
    warning: str | None  # the open-address warning, if ``ip`` is not loopback


def build(notebook: str, port: int = PORT, ip: str = "127.0.0.1", pool: int = POOL,
          cull_idle: int = CULL_IDLE, cache: Path | None = None,
          python: str = sys.executable, env: dict[str, str] | None = None,
          refill_delay: float = REFILL_DELAY) -> ClassServer:
    """Check the options and build the Voila command serving ``notebook`` to a class.

    ``port`` in 1-65535; ``ip`` an address (loopback by default); ``pool`` warm kernels in
    0-64 (0: no preheating, every page runs the notebook); ``cull_idle`` seconds in 1-86400
    after which a kernel with no page connected is shut down; ``refill_delay`` seconds in
    0-3600 from a page taking a warm kernel to the start of its replacement. Raises
    :class:`InputError` for a bad value and :class:`MissingDependencyError` if Voila or
    fontawesomefree is missing.
    """
    path = find_notebook(notebook)
    port = check_int("port", port, *PORT_RANGE)
    pool = check_int("pool", pool, *POOL_RANGE)
    cull_idle = check_int("cull_idle", cull_idle, *CULL_RANGE)
    refill_delay = check_real("refill_delay", refill_delay, *REFILL_RANGE, unit="s")
    ip = _check_ip(ip)
    if importlib.util.find_spec("voila") is None:
        raise MissingDependencyError("Voila is not installed: run bash scripts/setup, or "
                                     "pip install voila")
    data = prepare_template(cache)
    argv = [
        python, "-m", "voila", str(path), "--no-browser",
        f"--Voila.root_dir={path.parent}", f"--Voila.ip={ip}", f"--port={port}",
        f"--template={TEMPLATE_NAME}",
        # Jupyter Server's kernel manager, its culler sparing a kernel Voila just handed to a
        # page that has not connected yet (see graspviz.classroom_kernels)
        "--VoilaConfiguration.multi_kernel_manager_class="
        "graspviz.classroom_kernels.ClassKernelManager",
        # warm kernels: Voila's preheating (not compatible with progressive rendering)
        f"--preheat_kernel={pool > 0}", f"--pool_size={pool}",
        f"--VoilaKernelManager.fill_delay={refill_delay:g}",
        # Jupyter Server's culling: kernels with no page connected, idle for cull_idle s
        f"--MappingKernelManager.cull_idle_timeout={cull_idle}",
        f"--MappingKernelManager.cull_interval={cull_interval(cull_idle)}",
        "--MappingKernelManager.cull_connected=False",
    ]
    base = dict(os.environ if env is None else env)
    paths = [str(data)] + [p for p in base.get("JUPYTER_PATH", "").split(os.pathsep) if p]
    base["JUPYTER_PATH"] = os.pathsep.join(paths)
    host = f"[{ip}]" if ":" in ip else ip
    warning = None if is_loopback(ip) else OPEN_WARNING.format(ip=host, port=port)
    return ClassServer(path, f"http://{host}:{port}/", argv, base, warning)


def serve(notebook: str, port: int = PORT, ip: str = "127.0.0.1", pool: int = POOL,
          cull_idle: int = CULL_IDLE, refill_delay: float = REFILL_DELAY) -> None:
    """Build the command (:func:`build`), print what is served, and become Voila."""
    server = build(notebook, port, ip, pool, cull_idle, refill_delay=refill_delay)
    if server.warning:
        print(server.warning, file=sys.stderr)
    print(f"graspviz class: serving {server.notebook.name} at {server.url} with {pool} warm "
          f"kernel(s), refilled {refill_delay:g} s after a page takes one; kernels of closed "
          f"pages end after {cull_idle} s idle", flush=True)
    sys.stderr.flush()
    os.execve(server.argv[0], server.argv, server.env)
