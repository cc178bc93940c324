"""A JupyterHub for a class: the command line of ``graspviz hub``.

``graspviz class`` serves the course from one Voila server; a class larger than one
machine needs a hub, one server per student. This module checks the options, writes a
per-run state folder and replaces itself with ``jupyterhub -f
deploy/jupyterhub/jupyterhub_config.py`` (``os.execve``); the config file reads its
settings from the ``GRASPVIZ_HUB_*`` variables :func:`build` sets, and every behaviour is
JupyterHub's, Jupyter Server's or Voila's own:

* **One server per student**, started by JupyterHub's ``SimpleLocalProcessSpawner`` (a
  local process of this machine's user, for one machine and the tests) running
  ``jupyterhub-singleuser`` with Voila; its landing page (``default_url``) is the tour
  as an app, ``/voila/render/00_tour.ipynb`` (:data:`DEFAULT_URL`).
* **A student's server runs the lessons only** (:func:`singleuser_args`): Voila's class
  template (local Font Awesome, no CDN), kernel websockets that pass widget messages but
  no code (Voila's own ``allowed_message_types``), the course read only
  (:mod:`graspviz.hub_contents`), no terminals, at most :data:`KERNELS_PER_STUDENT`
  kernels, and kernels culled with ``graspviz class``'s settings.
* **Idle servers stopped** by ``jupyterhub-idle-culler``, a hub service, after
  ``cull_servers`` seconds without activity (:data:`CULL_SERVERS`).
* **Authentication**: JupyterHub's shared-password authenticator, one class password
  (given, or generated into the state folder and printed); ``auth="dummy"`` (any name,
  any password) for tests on loopback only.
* **Loopback by default**; the hub's API and the proxy's API always on 127.0.0.1.
* **Secrets in the state folder only** (:func:`make_state`): the cookie secret, the
  proxy's token, the password and the hub's database live in a new folder per run
  (``$XDG_STATE_HOME/graspviz``, mode 0700), never in the course folder or the
  repository.
* **Memory per student** (:data:`MEM_GUARANTEE_GB`, :data:`MEM_LIMIT_GB`): the spawner's
  ``mem_guarantee`` and ``mem_limit``, from measured sizes; KubeSpawner (Zero to
  JupyterHub) and DockerSpawner enforce them, the local spawner does not.
"""

from __future__ import annotations

import importlib.util
import json
import math
import os
import secrets
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ._checks import check_int
from .classroom import (
    CULL_IDLE,
    GB_PER_KERNEL,
    LESSON_FILES,
    LESSONS_DIR,
    TEMPLATE_NAME,
    MissingDependencyError,
    check_ip,
    cull_interval,
    is_loopback,
    prepare_template,
)
from .errors import InputError

__all__ = ["ALLOWED_MESSAGES", "AUTHENTICATORS", "CONFIG_FILE", "CULL_SERVERS",
           "DEFAULT_URL", "DEPLOY_DIR", "GB_SERVER", "KERNELS_PER_STUDENT", "MEM_GUARANTEE_GB",
           "MEM_LIMIT_GB", "PORT", "PROXY", "Hub", "activity_interval", "build", "cull_every",
           "make_state", "mem_text", "proxy_command", "serve", "singleuser_args"]

REPO = Path(__file__).resolve().parent.parent
DEPLOY_DIR = REPO / "deploy" / "jupyterhub"
CONFIG_FILE = DEPLOY_DIR / "jupyterhub_config.py"
#: configurable-http-proxy, installed by ``scripts/setup`` (``npm ci`` in DEPLOY_DIR)
PROXY = DEPLOY_DIR / "node_modules" / ".bin" / "configurable-http-proxy"
PORT = 8000  # JupyterHub's own default
PORT_RANGE = (1, 65535)
#: A student's landing page: the tour as an app (the lessons' folder is the server's root).
DEFAULT_URL = "/voila/render/00_tour.ipynb"
#: Seconds without activity after which the idle culler stops a student's server (Zero to
#: JupyterHub's default).
CULL_SERVERS = 3600
CULL_SERVERS_RANGE = (5, 7 * 86400)
AUTHENTICATORS = ("shared-password", "dummy")
#: Kernel websocket messages a student's page may send: Voila's own list (widgets, no code).
ALLOWED_MESSAGES = ("comm_open", "comm_close", "comm_msg", "comm_info_request",
                    "kernel_info_request", "shutdown_request")
#: Lessons a student may keep open at once (one kernel each); a further page gets HTTP 503.
KERNELS_PER_STUDENT = 3
#: Memory of a student's single-user server without kernels (GB, resident: the
#: ``jupyterhub-singleuser`` process with Voila loaded, after serving a lesson; measured by
#: ``benchmarks/bench_hub.py``, /proc's VmRSS, shared libraries counted in full).
GB_SERVER = 0.22


def _up(gb: float) -> float:
    return math.ceil(round(gb * 10, 6)) / 10


#: Memory guaranteed per student (GB): the server and one lesson kernel
#: (:data:`graspviz.classroom.GB_PER_KERNEL`), rounded up to 0.1 GB.
MEM_GUARANTEE_GB = _up(GB_SERVER + GB_PER_KERNEL)
#: Memory limit per student (GB): the server and :data:`KERNELS_PER_STUDENT` kernels,
#: rounded up to 0.1 GB.
MEM_LIMIT_GB = _up(GB_SERVER + KERNELS_PER_STUDENT * GB_PER_KERNEL)


def mem_text(gb: float) -> str:
    """A memory size (GB) as JupyterHub's spawners and Kubernetes read it: ``"512M"``."""
    return f"{round(gb * 1000):d}M"


def activity_interval(cull_servers: int) -> int:
    """How often (s) a server reports activity and the hub polls the proxy's: a quarter of
    the idle timeout, between 1 and 300 s (JupyterHub's default), so that a server in use
    is never seen idle for as long as ``cull_servers``."""
    return max(1, min(300, cull_servers // 4))


def cull_every(cull_servers: int) -> int:
    """How often (s) the idle culler looks for idle servers: half the idle timeout,
    between 1 and 300 s, so that an idle server stops at most ``1.5 cull_servers`` seconds
    (and at most 5 minutes past ``cull_servers``) after its last activity."""
    return max(1, min(300, cull_servers // 2))


def singleuser_args(cull_idle: int = CULL_IDLE,
                    kernels: int = KERNELS_PER_STUDENT) -> list[str]:
    """The options of a student's ``jupyterhub-singleuser`` (Jupyter Server with Voila).

    ``cull_idle`` (s): a kernel whose page closed is shut down after that long idle, as in
    ``graspviz class``; ``kernels``: at most that many kernels at once.
    """
    extensions = [f"--ServerApp.jpserver_extensions={name}={name == 'voila.server_extension'}"
                  for name in ("jupyterlab", "notebook", "notebook_shim",
                               "jupyter_server_terminals", "jupyter_lsp",
                               "jupyterlab_jupytext", "voila.server_extension")]
    return [
        # Voila with the class template (Font Awesome served locally), no files but none
        f"--VoilaConfiguration.template={TEMPLATE_NAME}",
        f"--VoilaConfiguration.file_allowlist={json.dumps(list(LESSON_FILES))}",
        # the lessons only: no JupyterLab, no terminals, no writes, no code over websockets
        *extensions,
        "--ServerApp.terminals_enabled=False",
        "--ServerApp.contents_manager_class=graspviz.hub_contents.ReadOnlyContents",
        f"--MappingKernelManager.allowed_message_types={json.dumps(list(ALLOWED_MESSAGES))}",
        # a cap on kernels, and graspviz class's culling of a closed page's kernel
        "--ServerApp.kernel_manager_class=graspviz.classroom_kernels.ClassKernelManager",
        f"--ClassKernelManager.max_kernels={kernels}",
        f"--MappingKernelManager.cull_idle_timeout={cull_idle}",
        f"--MappingKernelManager.cull_interval={cull_interval(cull_idle)}",
        "--MappingKernelManager.cull_connected=False",
    ]


def proxy_command() -> list[str]:
    """configurable-http-proxy's command; :class:`MissingDependencyError` if missing."""
    if not PROXY.exists():
        raise MissingDependencyError(
            f"configurable-http-proxy is not installed in {PROXY.parent.parent}: run bash "
            f"scripts/setup (npm ci in {DEPLOY_DIR})")
    return [str(PROXY)]


def make_state(parent: Path | None = None) -> Path:
    """A new state folder for one run of the hub (mode 0700): ``<parent>/hub-XXXXXXXX``,
    ``parent`` ``$XDG_STATE_HOME/graspviz`` or ``~/.local/state/graspviz`` by default. It
    gets the proxy's token (``proxy_token``, 0600) here; JupyterHub writes its cookie
    secret and database there. Never in the course folder (refused) nor the repository."""
    if parent is None:
        base = os.environ.get("XDG_STATE_HOME") or Path.home() / ".local" / "state"
        parent = Path(base) / "graspviz"
    parent = Path(parent).expanduser().resolve()
    for forbidden in (REPO, LESSONS_DIR.resolve()):
        if parent == forbidden or parent.is_relative_to(forbidden):
            raise InputError(f"the hub's state folder must lie outside {forbidden} (it holds "
                             f"secrets), got {str(parent)!r}", "state", str(parent))
    parent.mkdir(parents=True, exist_ok=True)
    state = Path(tempfile.mkdtemp(prefix="hub-", dir=parent))
    token = state / "proxy_token"
    token.touch(mode=0o600)
    token.write_text(secrets.token_hex(32))
    return state


@dataclass(frozen=True)
class Hub:
    """A JupyterHub command line and its environment, ready to run."""

    url: str  # the hub's address, for students
    argv: list[str]
    env: dict[str, str]
    state: Path  # this run's state folder (secrets, database)
    password: str | None  # the class password (shared-password), else None
    warning: str | None  # the open-address warning, if ``ip`` is not loopback


OPEN_WARNING = ("graspviz hub: warning: serving on {ip}:{port}, beyond this machine. With "
                "the local spawner every student's server runs as this machine's user "
                "{user}, with no memory limit; students run the lessons only (no code, no "
                "file written), but for a real class use Zero to JupyterHub "
                "(deploy/z2jh/config.yaml), whose servers are containers with limits.")


def build(ip: str = "127.0.0.1", port: int = PORT, auth: str = "shared-password",
          password: str | None = None, cull_servers: int = CULL_SERVERS,
          cull_idle: int = CULL_IDLE, state_parent: Path | None = None,
          api_port: int | None = None, proxy_api_port: int | None = None,
          root: str | Path | None = None, env: dict[str, str] | None = None,
          python: str = sys.executable) -> Hub:
    """Check the options, make the state folder and build the ``jupyterhub`` command.

    ``ip`` an address (loopback by default; ``auth="dummy"`` is refused elsewhere);
    ``port`` in 1-65535, the hub's API on ``api_port`` and the proxy's API on
    ``proxy_api_port`` (both on 127.0.0.1; default ``port + 81`` and ``port + 1``);
    ``auth`` one of :data:`AUTHENTICATORS`; ``password`` the class password (at least 8
    characters; default: generated); ``cull_servers`` s in 5-604800 before an idle
    server is stopped; ``cull_idle`` s in 1-86400 before a closed page's kernel is;
    ``root`` the course folder (the package's lessons by default). Raises
    :class:`InputError` for a bad value and :class:`MissingDependencyError` if
    JupyterHub, the idle culler, Voila or the proxy is missing.
    """
    ip = check_ip(ip)
    port = check_int("port", port, *PORT_RANGE)
    api_port = check_int("api_port", port + 81 if api_port is None else api_port, *PORT_RANGE)
    proxy_api_port = check_int("proxy_api_port", port + 1 if proxy_api_port is None
                               else proxy_api_port, *PORT_RANGE)
    if len({port, api_port, proxy_api_port}) < 3:
        raise InputError(f"port, api_port and proxy_api_port must differ, got {port}, "
                         f"{api_port}, {proxy_api_port}", "port", port)
    cull_servers = check_int("cull_servers", cull_servers, *CULL_SERVERS_RANGE)
    cull_idle = check_int("cull_idle", cull_idle, 1, 86400)
    if auth not in AUTHENTICATORS:
        raise InputError(f"auth must be one of {', '.join(AUTHENTICATORS)}, got {auth!r}",
                         "auth", auth)
    if auth == "dummy" and not is_loopback(ip):
        raise InputError(f"auth 'dummy' lets anyone in with any name: loopback only, got ip "
                         f"{ip!r} (use the shared password beyond this machine)", "ip", ip)
    if password is not None and len(password) < 8:
        raise InputError(f"the class password must have at least 8 characters, got "
                         f"{len(password)}", "password", "*" * len(password))
    course = LESSONS_DIR if root is None else Path(root).expanduser().resolve()
    if not course.is_dir():
        raise InputError(f"root must be a folder of notebooks, got {str(root)!r}", "root",
                         str(root))
    for module in ("jupyterhub", "jupyterhub_idle_culler", "voila"):
        if importlib.util.find_spec(module) is None:
            raise MissingDependencyError(f"{module} is not installed: run bash scripts/setup "
                                         f"(pip install -e '.[hub]')")
    proxy = proxy_command()
    state = make_state(state_parent)
    if auth == "shared-password":
        password = password or secrets.token_urlsafe(9)
        secret = state / "password"
        secret.touch(mode=0o600)
        secret.write_text(password)
    else:
        password = None
    template = prepare_template(state / "cache")
    base = dict(os.environ if env is None else env)
    base.update({
        "GRASPVIZ_HUB_IP": ip, "GRASPVIZ_HUB_PORT": str(port),
        "GRASPVIZ_HUB_API_PORT": str(api_port),
        "GRASPVIZ_HUB_PROXY_API_PORT": str(proxy_api_port),
        "GRASPVIZ_HUB_STATE": str(state), "GRASPVIZ_HUB_AUTH": auth,
        "GRASPVIZ_HUB_CULL_SERVERS": str(cull_servers),
        "GRASPVIZ_HUB_CULL_IDLE": str(cull_idle), "GRASPVIZ_HUB_ROOT": str(course),
        "GRASPVIZ_HUB_TEMPLATE": str(template), "GRASPVIZ_HUB_PROXY": json.dumps(proxy),
        "GRASPVIZ_HUB_PYTHON": python,
    })
    argv = [python, "-m", "jupyterhub", "-f", str(CONFIG_FILE)]
    host = f"[{ip}]" if ":" in ip else ip
    warning = None
    if not is_loopback(ip):
        warning = OPEN_WARNING.format(ip=host, port=port, user=os.environ.get("USER", "?"))
    return Hub(f"http://{host}:{port}/", argv, base, state, password, warning)


def serve(ip: str = "127.0.0.1", port: int = PORT, auth: str = "shared-password",
          password: str | None = None, cull_servers: int = CULL_SERVERS,
          cull_idle: int = CULL_IDLE, root: str | Path | None = None) -> None:
    """Build the command (:func:`build`), print the address and password, become
    JupyterHub."""
    hub = build(ip, port, auth, password, cull_servers, cull_idle, root=root)
    if hub.warning:
        print(hub.warning, file=sys.stderr)
    who = (f"any name, class password {hub.password}" if hub.password
           else "any name, any password (dummy authenticator, tests only)")
    print(f"graspviz hub: {hub.url} ({who})\n"
          f"  one server per student, landing on the tour ({DEFAULT_URL}); idle servers "
          f"stopped after {cull_servers} s, closed pages' kernels after {cull_idle} s\n"
          f"  state (secrets, database): {hub.state}", flush=True)
    sys.stderr.flush()
    os.execve(hub.argv[0], hub.argv, hub.env)
