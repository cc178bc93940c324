"""graspviz hub without a hub running: options, state folder, the config file's settings,
the students' read-only contents, the command line (issue 27)."""

from __future__ import annotations

import asyncio
import os
import stat
from pathlib import Path

import pytest
from traitlets.config import Config

from graspviz import classroom, cli, hub
from graspviz.errors import InputError


def built(tmp_path: Path, **kw) -> hub.Hub:
    kw.setdefault("auth", "dummy")
    return hub.build(state_parent=tmp_path, **kw)


def load_config(h: hub.Hub, monkeypatch) -> Config:
    """deploy/jupyterhub/jupyterhub_config.py as JupyterHub reads it, with ``h``'s
    environment."""
    for key, value in h.env.items():
        if key.startswith("GRASPVIZ_HUB_"):
            monkeypatch.setenv(key, value)
    c = Config()
    code = compile(hub.CONFIG_FILE.read_text(), str(hub.CONFIG_FILE), "exec")
    exec(code, {"c": c, "__file__": str(hub.CONFIG_FILE)})
    return c


@pytest.mark.parametrize("kw, name, shown", [
    ({"port": 0}, "port", "[1, 65535]"),
    ({"port": 70000}, "port", "70000"),
    ({"cull_servers": 2}, "cull_servers", "[5, 604800]"),
    ({"cull_idle": 0}, "cull_idle", "[1, 86400]"),
    ({"auth": "pam"}, "auth", "shared-password, dummy"),
    ({"ip": "not-an-ip"}, "ip", "'not-an-ip'"),
    ({"ip": "0.0.0.0"}, "ip", "loopback only"),  # the dummy authenticator off this machine
    ({"auth": "shared-password", "password": "short"}, "password", "at least 8"),
    ({"port": 9000, "api_port": 9001}, "port", "must differ"),  # 9001 is the proxy's API
])
def test_bad_options_name_the_value_and_the_range(tmp_path, kw, name, shown):
    with pytest.raises(InputError) as err:
        built(tmp_path, **kw)
    assert shown in str(err.value) and name in str(err.value)
    assert list(tmp_path.iterdir()) == []  # nothing written for a refused start


def test_state_folder_is_private_per_run_and_never_in_the_repository(tmp_path):
    a, b = built(tmp_path), built(tmp_path)
    assert a.state != b.state and a.state.parent == b.state.parent == tmp_path.resolve()
    for h in (a, b):
        assert stat.S_IMODE(h.state.stat().st_mode) == 0o700
        token = h.state / "proxy_token"
        assert stat.S_IMODE(token.stat().st_mode) == 0o600
        assert len(token.read_text()) == 64 and int(token.read_text(), 16) >= 0
    assert (a.state / "proxy_token").read_text() != (b.state / "proxy_token").read_text()
    for inside in (hub.REPO, hub.LESSONS_DIR, hub.REPO / "deploy"):
        with pytest.raises(InputError, match="outside"):
            hub.make_state(inside)


def test_shared_password_is_generated_or_given_and_kept_private(tmp_path, monkeypatch):
    generated = built(tmp_path, auth="shared-password")
    assert generated.password and len(generated.password) >= 8
    secret = generated.state / "password"
    assert secret.read_text() == generated.password
    assert stat.S_IMODE(secret.stat().st_mode) == 0o600
    given = built(tmp_path, auth="shared-password", password="correct horse")
    c = load_config(given, monkeypatch)
    assert c.JupyterHub.authenticator_class == "shared-password"
    assert c.SharedPasswordAuthenticator.user_password == "correct horse"
    assert "correct horse" not in " ".join(given.argv)  # not in the process list
    assert built(tmp_path).password is None  # the dummy authenticator has none


def test_config_file_settings(tmp_path, monkeypatch):
    h = built(tmp_path, port=18123, cull_servers=40, cull_idle=90)
    c = load_config(h, monkeypatch)
    assert c.JupyterHub.bind_url == "http://127.0.0.1:18123/" == h.url
    assert c.JupyterHub.hub_ip == "127.0.0.1" and c.JupyterHub.hub_port == 18123 + 81
    assert c.ConfigurableHTTPProxy.api_url == f"http://127.0.0.1:{18123 + 1}"
    assert c.ConfigurableHTTPProxy.auth_token == (h.state / "proxy_token").read_text()
    assert c.ConfigurableHTTPProxy.command == [str(hub.PROXY)]
    for path in (c.JupyterHub.cookie_secret_file, c.JupyterHub.db_url.removeprefix(
            "sqlite:///"), c.SimpleLocalProcessSpawner.home_dir_template):
        assert Path(path).is_relative_to(h.state), path
    assert c.JupyterHub.authenticator_class == "dummy"
    assert c.JupyterHub.spawner_class == "simple"
    assert c.Spawner.default_url == hub.DEFAULT_URL == "/voila/render/00_tour.ipynb"
    assert Path(c.Spawner.notebook_dir) == hub.LESSONS_DIR
    assert (hub.LESSONS_DIR / "00_tour.ipynb").is_file()
    # the idle culler is a hub service with the timeout asked for, and the rights it needs
    (culler,) = c.JupyterHub.services
    assert culler["name"] == "idle-culler"
    assert "--timeout=40" in culler["command"] and "--cull-every=20" in culler["command"]
    (role,) = c.JupyterHub.load_roles
    assert role["services"] == ["idle-culler"] and "delete:servers" in role["scopes"]
    # activity reaches the hub often enough that a server in use is never 40 s stale
    assert c.JupyterHub.last_activity_interval == 10
    assert c.Spawner.environment["JUPYTERHUB_ACTIVITY_INTERVAL"] == "10"
    # the kernels' culling: graspviz class's settings for the same idle time
    assert "--MappingKernelManager.cull_idle_timeout=90" in c.Spawner.args
    assert f"--MappingKernelManager.cull_interval={classroom.cull_interval(90)}" in \
        c.Spawner.args
    assert "--MappingKernelManager.cull_connected=False" in c.Spawner.args
    # memory recorded for spawners that enforce it
    assert c.Spawner.mem_guarantee == "600M" and c.Spawner.mem_limit == "1300M"
    # the class template (no CDN) on the servers' Jupyter path
    template = Path(c.Spawner.environment["JUPYTER_PATH"]) / "voila" / "templates" / \
        classroom.TEMPLATE_NAME
    assert (template / "index.html.j2").is_file()
    assert Path(c.Spawner.environment["JUPYTER_PATH"]).is_relative_to(h.state)


def test_students_servers_run_lessons_only():
    args = hub.singleuser_args()
    assert "--ServerApp.terminals_enabled=False" in args
    assert "--ServerApp.contents_manager_class=graspviz.hub_contents.ReadOnlyContents" in args
    assert "--ServerApp.jpserver_extensions=jupyterlab=False" in args
    assert f"--ClassKernelManager.max_kernels={hub.KERNELS_PER_STUDENT}" in args
    allowed = next(a for a in args if a.startswith("--MappingKernelManager.allowed_message"))
    assert "comm_msg" in allowed and "execute_request" not in allowed


def test_memory_per_student_from_the_measured_sizes():
    # guaranteed: one server and one lesson kernel; limit: the server and its kernel cap
    assert hub.MEM_GUARANTEE_GB >= hub.GB_SERVER + classroom.GB_PER_KERNEL
    assert hub.MEM_GUARANTEE_GB - (hub.GB_SERVER + classroom.GB_PER_KERNEL) < 0.1
    need = hub.GB_SERVER + hub.KERNELS_PER_STUDENT * classroom.GB_PER_KERNEL
    assert need <= hub.MEM_LIMIT_GB < need + 0.1
    assert hub.mem_text(0.5) == "500M" and hub.mem_text(1.25) == "1250M"


def test_missing_proxy_says_how_to_install_it(tmp_path, monkeypatch):
    monkeypatch.setattr(hub, "PROXY", tmp_path / "nothing" / "configurable-http-proxy")
    with pytest.raises(classroom.MissingDependencyError, match="scripts/setup"):
        built(tmp_path / "state")


def test_read_only_contents_refuse_every_write(tmp_path):
    from jupyter_server.services.contents.largefilemanager import AsyncLargeFileManager
    from tornado.web import HTTPError

    from graspviz.hub_contents import ReadOnlyContents

    (tmp_path / "lesson.ipynb").write_text(
        '{"cells": [], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}')
    before = sorted(p.name for p in tmp_path.iterdir())
    cm = ReadOnlyContents(root_dir=str(tmp_path))
    assert isinstance(cm, AsyncLargeFileManager)

    async def run() -> list[int]:
        model = await cm.get("lesson.ipynb")  # reading works
        assert model["type"] == "notebook"
        codes = []
        for write in (lambda: cm.save(model, "new.ipynb"), lambda: cm.save(model,
                      "lesson.ipynb"), lambda: cm.new_untitled("", "notebook"),
                      lambda: cm.new(None, "x.py"), lambda: cm.copy("lesson.ipynb", ""),
                      lambda: cm.rename("lesson.ipynb", "moved.ipynb"),
                      lambda: cm.delete("lesson.ipynb"),
                      lambda: cm.create_checkpoint("lesson.ipynb")):
            with pytest.raises(HTTPError) as err:
                await write()
            codes.append(err.value.status_code)
        return codes

    assert asyncio.run(run()) == [403] * 8
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_cli_hub_bad_input_exits_2(capsys):
    with pytest.raises(SystemExit) as exit_:
        cli.main(["hub", "--port", "0", "--auth", "dummy"])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("graspviz hub: error: port") and "[1, 65535]" in err
    with pytest.raises(SystemExit) as exit_:
        cli.main(["hub", "--auth", "dummy", "--ip", "0.0.0.0"])
    assert exit_.value.code == 2 and "loopback only" in capsys.readouterr().err


def test_cli_hub_becomes_jupyterhub_on_loopback(tmp_path, monkeypatch, capsys):
    calls = []
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    monkeypatch.setenv("GRASPVIZ_HUB_PASSWORD", "a class password")
    monkeypatch.setattr(os, "execve", lambda path, argv, env: calls.append((argv, env)))
    assert cli.main(["hub", "--port", "18555", "--cull-servers", "1800"]) == 0
    (argv, env), = calls
    assert argv[1:] == ["-m", "jupyterhub", "-f", str(hub.CONFIG_FILE)]
    assert env["GRASPVIZ_HUB_IP"] == "127.0.0.1" and env["GRASPVIZ_HUB_PORT"] == "18555"
    assert env["GRASPVIZ_HUB_AUTH"] == "shared-password"
    assert env["GRASPVIZ_HUB_CULL_SERVERS"] == "1800"
    state = Path(env["GRASPVIZ_HUB_STATE"])
    assert state.parent == tmp_path / "graspviz"
    assert (state / "password").read_text() == "a class password"
    out = capsys.readouterr().out
    assert "http://127.0.0.1:18555/" in out and "a class password" in out
