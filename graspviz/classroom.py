"""Serve the course to a class: the command line of ``graspviz class``.

A teacher's machine runs one Voila server; every student opens the same pages. This module
only *builds* the Voila command line and its environment, then replaces itself with Voila
(``os.execve``; the application is :mod:`graspviz.classroom_app`, Voila's own with two
handlers tightened): every behaviour comes from Voila's and Jupyter Server's own settings.

* **The whole course as one app**: with no notebook, the server serves the lessons'
  folder (the package's ``notebooks/``, or ``--root DIR``, printed at start-up): ``/`` is
  the course index (our template's ``tree.html``), ``/voila/render/00_tour.ipynb`` the
  tour, whose relative links open the lessons, which link back to the tour. With a
  notebook, that one notebook is served (it must lie in the served folder).
* **Nothing served but the course**: Voila's ``file_allowlist`` is :data:`LESSON_FILES`
  (the files the lessons' pages load: none), so ``/voila/files/...`` serves nothing;
  Voila serves notebooks from the served folder only; error pages (403, 404, 503) come
  from our template with local styles.
* **Warm kernels**: Voila's kernel preheating (``preheat_kernel``; per notebook
  ``kernel_pools_config``): ``pool`` kernels of the entry notebook (the tour) and
  ``lesson_pool`` of every other lesson run the notebook before anyone asks; a page takes
  one instead of waiting. Voila refills a pool ``refill_delay`` seconds after a page takes
  a kernel (``VoilaKernelManager.fill_delay``; Voila's default is 1 s, ours
  :data:`REFILL_DELAY`): a refill runs a whole notebook, so refills that start while a
  class is still arriving slow down the pages that are loading (``bench_class.py``
  measures it).
* **A cap on kernels**: at most ``max_kernels`` kernels run (pools included; default
  :func:`default_max_kernels`, from the machine's memory); past it a page gets HTTP 503,
  "the class is full" (:mod:`graspviz.classroom_kernels`).
* **No leaked kernels**: Jupyter Server's idle culling (``cull_idle_timeout``,
  ``cull_interval``, ``cull_connected=False``): a kernel whose page closed is shut down
  after ``cull_idle`` seconds without activity; one that no page ever connected to after
  ``connect_grace`` seconds. Voila's own shutdown on page close fails (``403 '_xsrf'
  argument missing``, voila#1458), so culling is what ends a closed page's kernel.
* **Nothing written by a student**: the kernels run with ``GRASPVIZ_CLASS=1`` (and under
  Voila), so the apps' "Save HTML" sends the page to the student's browser as a download
  (:mod:`graspviz.viz.panel`); no widget writes on the server's disk.
* **Nothing fetched from outside**: Voila's ``lab`` template links Font Awesome (the
  buttons' icons) from a CDN. :func:`prepare_template` writes a template of our own that
  extends ``lab`` and points those two links at a copy served by this server, from the
  ``fontawesomefree`` package (Font Awesome Free, installed by ``scripts/setup``).
* **Loopback by default**; another address must be asked for with ``ip`` and prints
  :data:`OPEN_WARNING`: what a student on the network can and cannot do, and the address
  to give them.
"""

from __future__ import annotations

import hashlib
import importlib.util
import ipaddress
import json
import os
import shutil
import socket
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ._checks import check_int, check_real
from .errors import GraspvizError, InputError

__all__ = ["CONNECT_GRACE", "CULL_IDLE", "GB_PER_KERNEL", "LESSONS_DIR", "LESSON_FILES",
           "LESSON_POOL", "OPEN_WARNING", "POOL", "PORT", "REFILL_DELAY", "TEMPLATE_NAME",
           "ClassServer", "MissingDependencyError", "build", "cull_interval",
           "default_max_kernels", "find_notebook", "is_loopback", "lessons",
           "prepare_template", "serve", "student_address"]

LESSONS_DIR = Path(__file__).resolve().parent.parent / "notebooks"
PORT = 8866  # Voila's own default
POOL = 4  # warm kernels of the entry notebook (about 0.3 GB each; raise it to the class size)
LESSON_POOL = 1  # warm kernels of every other lesson of the course
CULL_IDLE = 600  # seconds without a page and without activity before a kernel is culled
CONNECT_GRACE = 120  # seconds a kernel no page has connected to lives
#: Seconds after a page takes a warm kernel before Voila starts its replacement: after the
#: rush of a class arriving, not during it (a page beyond the pool waits this long too).
REFILL_DELAY = 10.0
#: Memory of one student's kernel (GB, resident; lesson 01 measured 0.28-0.32 GB).
GB_PER_KERNEL = 0.35
#: Share of the machine's memory the default cap lets kernels take (graspviz's choice: the
#: rest is the system's, the server's and the teacher's).
MEMORY_SHARE = 0.75
#: Files (regular expressions, Voila's ``file_allowlist``) that the lessons' pages load
#: from ``/voila/files/``: none (their images are drawn by the kernels).
LESSON_FILES: tuple[str, ...] = ()
REFILL_RANGE = (0.0, 3600.0)
PORT_RANGE = (1, 65535)
POOL_RANGE = (0, 64)
CULL_RANGE = (1, 86400)
GRACE_RANGE = (1, 3600)
MAX_KERNELS_RANGE = (1, 1024)
TEMPLATE_NAME = "graspviz-class"
OPEN_WARNING = (
    "graspviz class: warning: serving on {ip}:{port}, beyond this machine, with no "
    "password: anyone who can reach this machine on port {port} is a student.\n"
    "  A student can: open every lesson served ({lessons}); start kernels, one per page "
    "open, up to the cap of {max_kernels} (about {gb:.1f} GB; past it pages say the class "
    "is full).\n"
    "  A student cannot: run code of their own (code sent to a kernel is dropped; the "
    "widgets run only the lessons' callbacks), read files (nothing is served but the "
    "lessons), nor write files (Save HTML downloads to the student's own browser).\n"
    "  Give students this address: {student_url}\n"
    "  Use the default --ip 127.0.0.1 to serve this machine only.")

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
_STYLE = """<style>
  body { font-family: system-ui, sans-serif; margin: 3em auto; max-width: 44em;
         padding: 0 1em; color: #222; background: #fff; line-height: 1.5; }
  h1 { font-size: 1.6em; } a { color: #0b5cad; }
  ul.lessons { list-style: none; padding: 0; }
  ul.lessons li { padding: 0.4em 0; border-bottom: 1px solid #ddd; }
</style>"""
#: Our own page skeleton: Voila's ``base/page.html`` links Font Awesome 4 from a CDN.
_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
  <meta charset="utf-8">
  <meta name="viewport" content="width=device-width, initial-scale=1.0">
  <title>{% block title %}graspviz{% endblock %}</title>
  @STYLE@
</head>
<body data-base-url="{{ base_url }}voila/">
{% block body %}{% endblock %}
</body>
</html>
""".replace("@STYLE@", _STYLE)
_ERROR = """{% extends "page.html" %}
{% block title %}graspviz: {{ status_code }}{% endblock %}
{% block body %}
{% if status_code == 503 %}
<h1 class="graspviz-full">The class is full: ask your teacher</h1>
<p>Every place of this class is taken (the server runs as many lesson kernels as it
allows). Ask your teacher, then reload this page in a minute: a place frees up when
another student closes a lesson.</p>
{% elif status_code == 404 %}
<h1>{{ status_code }}: no such page in the course</h1>
{% elif status_code == 403 %}
<h1>{{ status_code }}: this is not part of the course</h1>
{% else %}
<h1>{{ status_code }}: {{ status_message }}</h1>
{% endif %}
<p><a href="{{ base_url }}">The course's lessons</a></p>
{% endblock %}
"""
_TREE = """{% extends "page.html" %}
{% block title %}graspviz: the course{% endblock %}
{% block body %}
<h1>graspviz: the course</h1>
<p>Start with the tour, then follow the lessons in order.</p>
<ul class="lessons">
{% for content in contents.content %}{% if content.type == 'notebook' %}
  <li><a href="{{ base_url }}voila/render/{{ content.path }}">{{
      content.name[:-6].replace('_', ' ') }}</a></li>
{% endif %}{% endfor %}
</ul>
{% endblock %}
"""
#: Our template's files (name -> text), beside its static Font Awesome copy.
_TEMPLATE_FILES = {"conf.json": _CONF, "index.html.j2": _INDEX, "page.html": _PAGE,
                   "error.html": _ERROR, "404.html": _ERROR, "tree.html": _TREE,
                   "tree-lab.html": _TREE}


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


def check_ip(ip: str) -> str:
    """``ip`` if it is an IP address or ``localhost`` (``InputError`` naming it otherwise)."""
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
    ``~/.cache``) with ``voila/templates/graspviz-class/{conf.json, index.html.j2,
    page.html, error.html, 404.html, tree.html, tree-lab.html}`` (the lesson page, our
    error pages and the course index, all with local styles) and
    ``static/fontawesome/{css, webfonts}``, a copy of the installed Font Awesome Free's
    style sheets and fonts (about 1 MB).
    """
    fa = _font_awesome()
    if cache is None:
        cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    text = "".join(f"{k}:{v}" for k, v in sorted(_TEMPLATE_FILES.items()))
    digest = hashlib.sha256(f"copy:{text}{fa}".encode()).hexdigest()[:12]
    root = Path(cache) / "graspviz" / f"class-{digest}"
    if (root / "voila" / "templates" / TEMPLATE_NAME / "index.html.j2").is_file():
        return root
    root.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".class-", dir=root.parent))
    template = tmp / "voila" / "templates" / TEMPLATE_NAME
    (template / "static").mkdir(parents=True)
    for name, content in _TEMPLATE_FILES.items():
        (template / name).write_text(content)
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


def default_max_kernels(pool_total: int = 0, memory_bytes: int | None = None) -> int:
    """The default cap on kernels: :data:`MEMORY_SHARE` of the machine's memory
    (``memory_bytes``, physical memory by default) at :data:`GB_PER_KERNEL` GB per
    kernel, at least ``pool_total`` (the warm kernels) and at most 1024."""
    if memory_bytes is None:
        memory_bytes = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    by_memory = int(MEMORY_SHARE * memory_bytes / (GB_PER_KERNEL * 1e9))
    return max(pool_total, 1, min(MAX_KERNELS_RANGE[1], by_memory))


def student_address(ip: str) -> str:
    """The address students type to reach a server bound to ``ip``: ``ip`` itself, or for
    an any-address bind (``0.0.0.0``, ``::``) this machine's address on its default route
    (no packet is sent), else its host name."""
    if ip not in ("0.0.0.0", "::"):
        return ip
    family = socket.AF_INET6 if ip == "::" else socket.AF_INET
    probe = "2001:db8::1" if ip == "::" else "192.0.2.1"  # documentation ranges (RFC 5737)
    try:
        with socket.socket(family, socket.SOCK_DGRAM) as s:
            s.connect((probe, 9))
            address = s.getsockname()[0]
        if not ipaddress.ip_address(address).is_loopback:
            return address
    except OSError:
        pass
    return socket.gethostname()


@dataclass(frozen=True)
class ClassServer:
    """A Voila command line and its environment, ready to run."""

    notebook: Path | None  # the one notebook served, or None: the whole course
    root: Path  # the served folder
    url: str  # the page to open first: the course index, or the one notebook
    argv: list[str]
    env: dict[str, str]
    warning: str | None  # the open-address warning, if ``ip`` is not loopback
    max_kernels: int = 0
    pools: dict[str, int] | None = None  # warm kernels per notebook (file name)
    student_url: str = ""  # the address to give students


def _served_root(root: str | Path | None) -> Path:
    if root is None:
        return LESSONS_DIR
    path = Path(root).expanduser()
    if not path.is_dir():
        raise InputError(f"root must be a folder of notebooks, got {str(root)!r}", "root",
                         str(root))
    return path.resolve()


def build(notebook: str | None = None, port: int = PORT, ip: str = "127.0.0.1",
          pool: int = POOL, cull_idle: int = CULL_IDLE, cache: Path | None = None,
          python: str = sys.executable, env: dict[str, str] | None = None,
          refill_delay: float = REFILL_DELAY, root: str | Path | None = None,
          max_kernels: int | None = None, connect_grace: int = CONNECT_GRACE,
          lesson_pool: int = LESSON_POOL) -> ClassServer:
    """Check the options and build the Voila command serving the course (``notebook``
    None) or one ``notebook`` to a class.

    ``root`` is the served folder (the package's lessons by default); ``notebook`` must
    lie in it. ``port`` in 1-65535; ``ip`` an address (loopback by default); ``pool``
    warm kernels in 0-64 of the entry notebook (the course's first notebook, the tour, or
    the one notebook), ``lesson_pool`` in 0-64 of every other lesson; ``max_kernels`` in
    1-1024, at least the warm kernels in total (default :func:`default_max_kernels`);
    ``cull_idle`` seconds in 1-86400 after which a kernel whose page closed is shut down;
    ``connect_grace`` seconds in 1-3600 after which a kernel no page connected to is;
    ``refill_delay`` seconds in 0-3600 from a page taking a warm kernel to the start of its
    replacement. Raises :class:`InputError` for a bad value and
    :class:`MissingDependencyError` if Voila or fontawesomefree is missing.
    """
    served = _served_root(root)
    port = check_int("port", port, *PORT_RANGE)
    pool = check_int("pool", pool, *POOL_RANGE)
    lesson_pool = check_int("lesson_pool", lesson_pool, *POOL_RANGE)
    cull_idle = check_int("cull_idle", cull_idle, *CULL_RANGE)
    connect_grace = check_int("connect_grace", connect_grace, *GRACE_RANGE)
    refill_delay = check_real("refill_delay", refill_delay, *REFILL_RANGE, unit="s")
    ip = check_ip(ip)
    if notebook is None:
        found = lessons(served)
        if not found:
            raise InputError(f"the served folder {served} holds no notebook", "root",
                             str(served))
        pools = {name: (pool if i == 0 else lesson_pool) for i, name in enumerate(found)}
        path = None
    else:
        path = find_notebook(notebook, served)
        if not path.is_relative_to(served.resolve()):
            raise InputError(f"notebook {notebook!r} is outside the served folder {served}; "
                             f"serving another folder needs --root DIR", "notebook",
                             notebook)
        pools = {str(path.relative_to(served.resolve())): pool}
    total = sum(pools.values())
    if max_kernels is None:
        max_kernels = default_max_kernels(total)
    max_kernels = check_int("max_kernels", max_kernels, *MAX_KERNELS_RANGE)
    if max_kernels < total:
        raise InputError(f"max_kernels must be at least the {total} warm kernel(s) the pools "
                         f"keep ({pools}), got {max_kernels}", "max_kernels", max_kernels)
    if importlib.util.find_spec("voila") is None:
        raise MissingDependencyError("Voila is not installed: run bash scripts/setup, or "
                                     "pip install voila")
    data = prepare_template(cache)
    config = {"default": {"pool_size": 0}} | {k: {"pool_size": v} for k, v in pools.items()}
    argv = [
        python, "-m", "graspviz.classroom_app", str(served if path is None else path),
        "--no-browser", f"--Voila.root_dir={served}", f"--Voila.ip={ip}", f"--port={port}",
        f"--template={TEMPLATE_NAME}",
        # nothing under /voila/files/ but what the lessons load (nothing)
        f"--VoilaConfiguration.file_allowlist={json.dumps(list(LESSON_FILES))}",
        # Jupyter Server's kernel manager with a cap on kernels, its culler sparing a kernel
        # Voila just handed to a page that has not connected yet (graspviz.classroom_kernels)
        "--VoilaConfiguration.multi_kernel_manager_class="
        "graspviz.classroom_kernels.ClassKernelManager",
        f"--ClassKernelManager.max_kernels={max_kernels}",
        f"--ClassKernelManager.connect_grace={connect_grace}",
        # warm kernels: Voila's preheating, one pool per notebook
        f"--preheat_kernel={total > 0}", f"--pool_size={pool if path is not None else 0}",
        f"--VoilaKernelManager.kernel_pools_config={json.dumps(config)}",
        f"--VoilaKernelManager.fill_delay={refill_delay:g}",
        # Jupyter Server's culling: kernels with no page connected, idle for cull_idle s
        f"--MappingKernelManager.cull_idle_timeout={cull_idle}",
        f"--MappingKernelManager.cull_interval={cull_interval(min(cull_idle, connect_grace))}",
        "--MappingKernelManager.cull_connected=False",
    ]
    base = dict(os.environ if env is None else env)
    paths = [str(data)] + [p for p in base.get("JUPYTER_PATH", "").split(os.pathsep) if p]
    base["JUPYTER_PATH"] = os.pathsep.join(paths)
    base["GRASPVIZ_CLASS"] = "1"  # the kernels' Save HTML: a download, never a file
    host = f"[{ip}]" if ":" in ip else ip
    url = f"http://{host}:{port}/"
    student = student_address(ip)
    student_url = f"http://{f'[{student}]' if ':' in student else student}:{port}/"
    warning = None
    if not is_loopback(ip):
        names = ", ".join(n.removesuffix(".ipynb") for n in pools)
        warning = OPEN_WARNING.format(ip=host, port=port, lessons=names,
                                      max_kernels=max_kernels,
                                      gb=max_kernels * GB_PER_KERNEL,
                                      student_url=student_url)
    return ClassServer(path, served, url, argv, base, warning, max_kernels, pools,
                       student_url)


def serve(notebook: str | None = None, port: int = PORT, ip: str = "127.0.0.1",
          pool: int = POOL, cull_idle: int = CULL_IDLE, refill_delay: float = REFILL_DELAY,
          root: str | Path | None = None, max_kernels: int | None = None,
          connect_grace: int = CONNECT_GRACE, lesson_pool: int = LESSON_POOL) -> None:
    """Build the command (:func:`build`), print what is served, and become Voila."""
    server = build(notebook, port, ip, pool, cull_idle, refill_delay=refill_delay, root=root,
                   max_kernels=max_kernels, connect_grace=connect_grace,
                   lesson_pool=lesson_pool)
    if server.warning:
        print(server.warning, file=sys.stderr)
    what = (f"the course ({len(server.pools)} notebooks)" if server.notebook is None
            else server.notebook.name)
    pools = ", ".join(f"{k} {v}" for k, v in server.pools.items())
    print(f"graspviz class: serving {what} from {server.root} at {server.url}\n"
          f"  warm kernels: {pools}; refilled {refill_delay:g} s after a page takes one\n"
          f"  at most {server.max_kernels} kernels (past them a page says the class is "
          f"full); kernels no page connected to end after {connect_grace} s, kernels of "
          f"closed pages after {cull_idle} s idle", flush=True)
    sys.stderr.flush()
    os.execve(server.argv[0], server.argv, server.env)
