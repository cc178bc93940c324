"""``graspviz class``: the Voila command line it builds, its checks and messages (issues 15
and 20).

The server itself is exercised in ``tests/browser/test_class_offline.py`` and
``test_class_kernels.py``; here nothing is served: ``os.execve`` is replaced by a recorder.
"""

from __future__ import annotations

import asyncio
import json
import signal
from pathlib import Path

import pytest

from graspviz import classroom, cli
from graspviz.errors import InputError

REPO = Path(__file__).resolve().parents[1]
LESSONS = sorted(p.name for p in (REPO / "notebooks").glob("*.ipynb"))


@pytest.fixture
def execs(monkeypatch, tmp_path):
    """Record ``os.execve`` instead of becoming Voila; the template goes to ``tmp_path``."""
    calls = []
    monkeypatch.setattr(classroom.os, "execve", lambda *a: calls.append(a))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    return calls


def _flag(argv: list[str], name: str) -> str:
    values = [a.split("=", 1)[1] for a in argv if a.startswith(f"--{name}=")]
    assert len(values) == 1, (name, argv)
    return values[0]


def test_default_is_loopback_with_warm_pool_and_culling(execs, capsys):
    assert cli.main(["class", "01"]) == 0
    (path, argv, env), = execs
    assert path == argv[0] and argv[1:3] == ["-m", "graspviz.classroom_app"]
    assert argv[3] == str(REPO / "notebooks" / "01_meet_the_hands.ipynb")
    assert _flag(argv, "Voila.ip") == "127.0.0.1" and _flag(argv, "port") == "8866"
    assert _flag(argv, "preheat_kernel") == "True"
    assert _flag(argv, "pool_size") == str(classroom.POOL)
    assert _flag(argv, "MappingKernelManager.cull_idle_timeout") == str(classroom.CULL_IDLE)
    assert _flag(argv, "MappingKernelManager.cull_connected") == "False"
    assert _flag(argv, "template") == classroom.TEMPLATE_NAME
    assert float(_flag(argv, "VoilaKernelManager.fill_delay")) == classroom.REFILL_DELAY
    captured = capsys.readouterr()
    assert "warning" not in captured.err and "http://127.0.0.1:8866/" in captured.out
    assert str(REPO / "notebooks") in captured.out  # the served folder is printed
    assert env["GRASPVIZ_CLASS"] == "1"  # the kernels' Save HTML is a download
    assert _flag(argv, "VoilaConfiguration.file_allowlist") == "[]"
    # the template folder Voila is told about holds the template and the local icons
    root = Path(env["JUPYTER_PATH"].split(":")[0])
    static = root / "voila" / "templates" / classroom.TEMPLATE_NAME / "static" / "fontawesome"
    assert (static / "css" / "all.min.css").is_file()
    assert (static / "webfonts" / "fa-solid-900.woff2").stat().st_size > 10_000


@pytest.mark.parametrize("ip", ["0.0.0.0", "192.168.1.20", "::"])
def test_another_address_must_be_asked_for_and_prints_the_warning(execs, capsys, ip):
    assert cli.main(["class", "--ip", ip, "--port", "9000", "--max-kernels", "30"]) == 0
    argv = execs[0][1]
    assert _flag(argv, "Voila.ip") == ip
    err = capsys.readouterr().err
    assert "warning" in err and "anyone who can reach this machine on port 9000" in err
    # what a student can do, and cannot
    can = err[err.index("A student can:"):err.index("A student cannot:")]
    assert "every lesson" in can and all(n[:-6] in can for n in LESSONS)
    assert "up to the cap of 30" in can
    cannot = err[err.index("A student cannot:"):]
    assert all(w in cannot for w in ("run code", "read files", "write files"))
    # the address to give students: this machine's, never the any-address
    given = err.split("Give students this address: ")[1].split()[0]
    assert given.startswith("http://") and given.endswith(":9000/")
    assert "0.0.0.0" not in given and "[::]" not in given
    if ip == "192.168.1.20":
        assert given == "http://192.168.1.20:9000/"


def test_student_address_of_an_any_address_bind_is_this_machine():
    import socket

    for ip in ("0.0.0.0", "::"):
        address = classroom.student_address(ip)
        assert address not in ("0.0.0.0", "::", "")
        if address != socket.gethostname():  # an address on the default route
            assert not classroom.is_loopback(address)
    assert classroom.student_address("10.1.2.3") == "10.1.2.3"


@pytest.mark.parametrize("ip", ["127.0.0.1", "127.0.0.2", "::1", "localhost"])
def test_loopback_addresses_print_no_warning(execs, capsys, ip):
    assert cli.main(["class", "01", "--ip", ip]) == 0
    assert "warning" not in capsys.readouterr().err


@pytest.mark.parametrize(("option", "value", "allowed"), [
    ("--port", "0", "[1, 65535]"), ("--port", "65536", "[1, 65535]"),
    ("--pool", "-1", "[0, 64]"), ("--pool", "65", "[0, 64]"),
    ("--cull-idle", "0", "[1, 86400]"), ("--cull-idle", "86401", "[1, 86400]"),
    ("--refill-delay", "-1", "[0, 3600]"), ("--refill-delay", "3601", "[0, 3600]"),
    ("--max-kernels", "0", "[1, 1024]"), ("--max-kernels", "1025", "[1, 1024]"),
    ("--connect-grace", "0", "[1, 3600]"), ("--connect-grace", "3601", "[1, 3600]"),
    ("--lesson-pool", "-1", "[0, 64]"), ("--lesson-pool", "65", "[0, 64]"),
])
def test_out_of_range_values_exit_2_naming_value_and_range(execs, capsys, option, value,
                                                          allowed):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "01", option, value])
    assert exc.value.code == 2 and execs == []
    err = capsys.readouterr().err
    name = option[2:].replace("-", "_")
    assert err.startswith("graspviz class: error: ")
    assert name in err and allowed in err and f"got {value}" in err
    assert "Traceback" not in err


@pytest.mark.parametrize("option", ["--port", "--pool", "--cull-idle"])
def test_non_integers_exit_2_naming_the_value(execs, capsys, option):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "01", option, "1.5"])
    assert exc.value.code == 2 and execs == []
    assert "'1.5'" in capsys.readouterr().err


def test_bad_ip_exits_2(execs, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "01", "--ip", "my-laptop"])
    assert exc.value.code == 2 and "'my-laptop'" in capsys.readouterr().err


def test_unknown_notebook_names_the_lessons_that_exist(execs, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "05_missing"])
    assert exc.value.code == 2 and execs == []
    err = capsys.readouterr().err
    assert "'05_missing'" in err
    assert len(LESSONS) >= 7 and all(name in err for name in LESSONS)


@pytest.mark.parametrize("name", ["01", "01_meet_the_hands", "01_meet_the_hands.ipynb",
                                  "meet_the_hands"])
def test_a_lesson_by_number_stem_file_name_or_title(name):
    assert classroom.find_notebook(name) == REPO / "notebooks" / "01_meet_the_hands.ipynb"


def test_a_notebook_by_path(tmp_path):
    nb = tmp_path / "mine.ipynb"
    nb.write_text("{}")
    assert classroom.find_notebook(str(nb)) == nb.resolve()
    with pytest.raises(InputError, match="mine2.ipynb"):
        classroom.find_notebook(str(tmp_path / "mine2.ipynb"))


def test_a_notebook_outside_the_lessons_needs_root(execs, tmp_path, capsys):
    """Issue 20, item 3: a path elsewhere is not served (its folder would become the
    server's root) unless --root names that folder, which is printed."""
    home = tmp_path / "home"
    home.mkdir()
    nb = home / "mine.ipynb"
    nb.write_text("{}")
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", str(nb)])
    assert exc.value.code == 2 and execs == []
    err = capsys.readouterr().err
    assert "outside the served folder" in err and "--root" in err
    assert cli.main(["class", str(nb), "--root", str(home)]) == 0
    argv = execs[0][1]
    assert _flag(argv, "Voila.root_dir") == str(home.resolve())
    assert str(home.resolve()) in capsys.readouterr().out
    with pytest.raises(InputError, match="folder"):
        classroom.build(root=nb)  # a file is no root
    with pytest.raises(InputError, match="no notebook"):
        classroom.build(root=tmp_path / "home" / ".." / "home" / "..")  # none at top


def test_the_whole_course_by_default_one_pool_per_lesson(execs, capsys):
    """Issue 20, item 4: no notebook serves the lessons' folder, a warm pool per lesson
    (the tour's ``--pool``, the others' ``--lesson-pool``), the cap above their total."""
    assert cli.main(["class", "--pool", "3", "--lesson-pool", "2", "--max-kernels",
                     "40"]) == 0
    (_, argv, _), = execs
    assert argv[3] == str(REPO / "notebooks") and len(LESSONS) == 9
    pools = json.loads(_flag(argv, "VoilaKernelManager.kernel_pools_config"))
    assert pools.pop("default") == {"pool_size": 0}  # nothing else gets a pool
    assert pools == {n: {"pool_size": 3 if n.startswith("00_") else 2} for n in LESSONS}
    assert _flag(argv, "ClassKernelManager.max_kernels") == "40"
    out = capsys.readouterr().out
    assert "the course (9 notebooks)" in out and "at most 40 kernels" in out


def test_the_cap_must_hold_the_warm_pools(execs, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "--pool", "4", "--lesson-pool", "1", "--max-kernels", "11"])
    assert exc.value.code == 2 and execs == []
    err = capsys.readouterr().err
    assert "at least the 12 warm kernel(s)" in err and "got 11" in err
    assert classroom.build("01", pool=4, max_kernels=4).max_kernels == 4  # one pool of 4


def test_default_cap_follows_the_memory_with_the_pools_as_floor():
    gb = 1e9
    for memory in (1 * gb, 4 * gb, 16 * gb, 64 * gb, 1000 * gb):
        cap = classroom.default_max_kernels(0, int(memory))
        expected = memory * classroom.MEMORY_SHARE / (classroom.GB_PER_KERNEL * gb)
        assert cap == max(1, min(1024, int(expected)))
    assert classroom.default_max_kernels(12, int(1 * gb)) == 12  # the floor: the pools
    assert classroom.default_max_kernels(0) >= 1  # this machine's memory


def test_cull_interval_is_half_the_timeout_between_1_and_60_s():
    for idle in range(1, 2000):
        interval = classroom.cull_interval(idle)
        assert 1 <= interval <= 60 and interval <= max(1, idle / 2)
    assert classroom.cull_interval(600) == 60 and classroom.cull_interval(6) == 3


def test_template_replaces_the_cdn_links_of_its_parent(tmp_path):
    """Our template, rendered over a stand-in for Voila's lab template with Jinja's
    autoescaping (as Voila does), links the local copy and nothing on the CDN."""
    import jinja2

    root = classroom.prepare_template(tmp_path)
    ours = root / "voila" / "templates" / classroom.TEMPLATE_NAME
    cdn = classroom.FONT_AWESOME_CDN
    parent = ("<head>{% block notebook_css %}"
              f'<link rel="stylesheet" href="{cdn}all.min.css">'
              f'<link rel="stylesheet" href="{cdn}v4-shims.min.css">'
              "<style>a&b</style>{% endblock notebook_css %}</head>")
    env = jinja2.Environment(autoescape=True, loader=jinja2.ChoiceLoader([
        jinja2.FileSystemLoader(str(ours)),
        jinja2.DictLoader({"lab/index.html.j2": parent})]))
    html = env.get_template("index.html.j2").render(resources={"base_url": "/base/"})
    local = f"/base/voila/templates/{classroom.TEMPLATE_NAME}/static/fontawesome/css/"
    assert "cdn.jsdelivr" not in html and "https://" not in html
    assert f'href="{local}all.min.css"' in html and f'href="{local}v4-shims.min.css"' in html
    assert "<style>a&b</style>" in html  # the parent's markup is not escaped
    for sheet in classroom.FONT_AWESOME_SHEETS:  # and the links resolve to files
        assert (ours / "static" / "fontawesome" / "css" / sheet).is_file()
    assert classroom.prepare_template(tmp_path) == root  # written once


def test_installed_voila_template_links_the_cdn_we_replace():
    """The string our template replaces is the one the installed Voila writes (if a new
    Voila changes it, this fails rather than the page quietly reaching out)."""
    from jupyter_core.paths import jupyter_path

    found = [Path(d) / "voila" / "templates" / "lab" / "index.html.j2" for d in jupyter_path()]
    text = next(p for p in found if p.is_file()).read_text()
    links = [line for line in text.splitlines() if "https://" in line and "<link" in line]
    assert links and all(classroom.FONT_AWESOME_CDN in line for line in links), links


def test_voila_parses_the_command_into_its_own_settings(execs, monkeypatch):
    """Voila's own application reads every option we pass (nothing is ignored)."""
    from graspviz.classroom_app import ClassVoila as Voila
    from graspviz.classroom_kernels import ClassKernelManager

    server = classroom.build("03", port=8999, pool=7, cull_idle=30, refill_delay=42,
                             max_kernels=9, connect_grace=20)
    monkeypatch.setenv("JUPYTER_PATH", server.env["JUPYTER_PATH"])
    old = signal.getsignal(signal.SIGTERM)
    try:
        app = Voila()
        app.initialize(server.argv[3:])
    finally:
        signal.signal(signal.SIGTERM, old)
    conf = app.voila_configuration
    assert conf.preheat_kernel is True and conf.default_pool_size == 7
    assert conf.multi_kernel_manager_class is ClassKernelManager
    assert app.port == 8999 and app.ip == "127.0.0.1"
    assert Path(app.notebook_path).name == "03_synergies.ipynb"
    km = ClassKernelManager(config=app.config)  # Jupyter Server's traits read the config
    # the culler looks every half of the shorter wait (connect_grace 20 s)
    assert (km.cull_idle_timeout, km.cull_interval, km.cull_connected) == (30, 10, False)
    assert (km.max_kernels, km.connect_grace) == (9, 20.0)
    assert conf.file_allowlist == []  # /voila/files/ serves nothing
    assert any(classroom.TEMPLATE_NAME in p for p in app.template_paths)
    # the pool's refill delay: Voila's own kernel manager (the class it wraps ours in) reads it
    from voila.voila_kernel_manager import voila_kernel_manager_factory

    wrapped = voila_kernel_manager_factory(ClassKernelManager, True, 0)  # 0: nothing starts
    assert wrapped.__name__ == "VoilaKernelManager"
    manager = wrapped(config=app.config, parent=app)
    assert manager.fill_delay == 42.0 and manager.max_kernels == 9
    assert manager.kernel_pools_config["03_synergies.ipynb"] == {"pool_size": 7}


@pytest.mark.parametrize(("given", "passed"), [("0", 0.0), ("2.5", 2.5), ("600", 600.0)])
def test_refill_delay_reaches_voila_as_its_fill_delay(execs, capsys, given, passed):
    assert cli.main(["class", "01", "--refill-delay", given]) == 0
    assert float(_flag(execs[0][1], "VoilaKernelManager.fill_delay")) == passed
    assert f"refilled {passed:g} s after" in capsys.readouterr().out


def test_refill_delay_must_be_a_number(execs, capsys):
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "01", "--refill-delay", "soon"])
    assert exc.value.code == 2 and execs == [] and "'soon'" in capsys.readouterr().err


def test_pool_0_turns_preheating_off(execs):
    argv = classroom.build("01", pool=0).argv
    assert _flag(argv, "preheat_kernel") == "False" and _flag(argv, "pool_size") == "0"


def test_culler_spares_a_handed_out_kernel_until_its_page_had_time_to_connect(monkeypatch):
    """Jupyter Server's rule (delegated to; here a recorder that culls unconnected kernels)
    is asked only once a kernel has had no page for ``connect_grace`` s if no page ever
    connected, ``cull_idle_timeout`` s after its page closed; a connection resets that."""
    from types import SimpleNamespace

    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager

    from graspviz import classroom_kernels

    clock = SimpleNamespace(now=1000.0)
    monkeypatch.setattr(classroom_kernels, "time", SimpleNamespace(monotonic=lambda: clock.now))
    asked, alive, connections = [], {"a", "b"}, {"a": 0, "b": 0}

    async def parent_rule(self, kernel_id):
        asked.append((clock.now, kernel_id))
        if not connections[kernel_id]:
            alive.discard(kernel_id)

    monkeypatch.setattr(AsyncMappingKernelManager, "cull_kernel_if_idle", parent_rule)
    monkeypatch.setattr(classroom_kernels.ClassKernelManager, "__contains__",
                        lambda self, k: k in alive)
    km = classroom_kernels.ClassKernelManager(cull_idle_timeout=10, connect_grace=30)
    monkeypatch.setattr(km, "kernel_model", lambda k: {"connections": connections[k]})
    shut = []

    async def shutdown(kernel_id, *args, **kwargs):
        shut.append((clock.now, kernel_id))
        alive.discard(kernel_id)

    monkeypatch.setattr(km, "shutdown_kernel", shutdown)

    def tick(t, kernel="a"):
        clock.now = t
        asyncio.run(km.cull_kernel_if_idle(kernel))

    tick(1000)  # just handed to a page, stale since the pool ran it: spared
    tick(1020)
    assert asked == [] and "a" in alive
    connections["a"] = 1  # the page connected: Jupyter's rule decides (keeps it)
    tick(1024)
    assert asked == [(1024, "a")] and "a" in alive
    connections["a"] = 0  # the page closed: spared for cull_idle_timeout, then culled
    tick(1026)
    tick(1035)
    assert asked == [(1024, "a")] and "a" in alive
    tick(1036)
    assert asked[-1] == (1036, "a") and "a" not in alive
    assert km.unconnected_since == {} and km.ever_connected == set()
    tick(1040)  # a kernel already gone is left alone
    assert len(asked) == 2
    # a page that never connects: its kernel is shut down after connect_grace, not before,
    # whatever Jupyter's idle rule says (a longer cull_idle_timeout does not keep it); the
    # grace starts once the kernel is no longer busy running the notebook for the page
    km.cull_idle_timeout = 600
    states = {"b": "busy"}
    monkeypatch.setattr(km, "kernel_model", lambda k: {"connections": connections[k],
                                                       "execution_state": states.get(k)})
    tick(1950, "b")
    tick(1990, "b")  # busy for 40 s, longer than connect_grace: spared
    assert "b" in alive and shut == []
    states["b"] = "idle"  # served: the grace runs from the last busy tick
    tick(2000, "b")
    tick(2019, "b")
    assert "b" in alive and len(asked) == 2 and shut == []
    tick(2020, "b")
    assert "b" not in alive and shut == [(2020, "b")] and len(asked) == 2
    assert km.unconnected_since == {} and km.ever_connected == set()


def test_a_missing_font_awesome_package_exits_1_saying_how_to_install_it(execs, capsys,
                                                                          monkeypatch):
    real = classroom.importlib.util.find_spec
    monkeypatch.setattr(classroom.importlib.util, "find_spec",
                        lambda name: None if name == "fontawesomefree" else real(name))
    with pytest.raises(SystemExit) as exc:
        cli.main(["class", "01"])
    assert exc.value.code == 1 and execs == []
    err = capsys.readouterr().err
    assert "fontawesomefree" in err and "scripts/setup" in err


def test_kernels_past_the_cap_get_503_and_restarts_are_not_counted(monkeypatch):
    """Issue 20, item 2: ``max_kernels`` bounds kernels running or starting; a start past
    it raises HTTP 503 (the "class is full" page), a restart of a running kernel passes."""
    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager

    from graspviz import classroom_kernels

    running: list[str] = []
    numbers = iter(range(100))
    gate = asyncio.Event()

    async def parent_start(self, *args, kernel_id=None, **kwargs):
        if kernel_id is None:
            await gate.wait()  # a start under way counts before it ends
            kernel_id = f"k{next(numbers)}"
            running.append(kernel_id)
        return kernel_id

    monkeypatch.setattr(AsyncMappingKernelManager, "start_kernel", parent_start)
    km = classroom_kernels.ClassKernelManager(max_kernels=3)
    monkeypatch.setattr(km, "list_kernel_ids", lambda: list(running))
    monkeypatch.setattr(classroom_kernels.ClassKernelManager, "__contains__",
                        lambda self, k: k in running)

    async def scenario():
        starts = [asyncio.create_task(km.start_kernel()) for _ in range(5)]
        await asyncio.sleep(0)
        assert km.kernel_count() == 3  # three under way, two refused at once
        gate.set()
        results = await asyncio.gather(*starts, return_exceptions=True)
        full = [r for r in results if isinstance(r, classroom_kernels.ClassFullError)]
        assert len(full) == 2 and all(e.status_code == 503 for e in full)
        assert sorted(r for r in results if isinstance(r, str)) == ["k0", "k1", "k2"]
        with pytest.raises(classroom_kernels.ClassFullError):
            await km.start_kernel()
        assert await km.start_kernel(kernel_id="k1") == "k1"  # a restart
        running.remove("k0")  # one kernel ends: there is room again
        assert await km.start_kernel() == "k3"

    asyncio.run(scenario())
    assert km.refused == 3 and km.peak == 3 and km.starting == 0
    assert classroom_kernels.ClassKernelManager().max_kernels == 0  # no cap unless asked


def test_a_warm_kernel_s_wait_for_a_page_starts_when_it_is_handed_out(monkeypatch):
    """A tick that saw a warm kernel while it started (before its pool entry was ready)
    must not start its connect grace: the grace starts when Voila hands it to a page
    (else the page's kernel is shut down the moment the page gets it)."""
    from types import SimpleNamespace

    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager

    from graspviz import classroom_kernels

    clock = SimpleNamespace(now=1000.0)
    monkeypatch.setattr(classroom_kernels, "time", SimpleNamespace(monotonic=lambda: clock.now))
    alive = {"p"}

    async def no_parent_tick(self):
        return None

    monkeypatch.setattr(AsyncMappingKernelManager, "cull_kernels", no_parent_tick)
    monkeypatch.setattr(classroom_kernels.ClassKernelManager, "__contains__",
                        lambda self, k: k in alive)
    km = classroom_kernels.ClassKernelManager(cull_idle_timeout=10, connect_grace=30)
    monkeypatch.setattr(km, "kernel_model", lambda k: {"connections": 0})

    async def shutdown(kernel_id, *args, **kwargs):
        alive.discard(kernel_id)

    monkeypatch.setattr(km, "shutdown_kernel", shutdown)

    async def scenario():
        await km.cull_kernel_if_idle("p")  # seen while starting, not yet in the pool
        ready = asyncio.get_running_loop().create_future()
        ready.set_result({"kernel_id": "p"})
        km._pools = {"00_tour.ipynb": [ready]}
        clock.now = 1035.0
        await km.cull_kernels()  # in the pool: what the first tick saw is forgotten
        assert km.pooled() == ["p"] and "p" not in km.unconnected_since
        km._pools["00_tour.ipynb"].clear()  # handed to a page at 1040
        for t, left in ((1040.0, True), (1069.0, True), (1070.0, False)):
            clock.now = t
            await km.cull_kernel_if_idle("p")
            assert ("p" in alive) is left, t

    asyncio.run(scenario())
