"""``graspviz class`` compiles its page templates once (``graspviz.classroom_app``'s
:class:`CompiledTemplates`): a new template environment of the same options reuses the
compiled code, other options or a changed source compile again, and the output is Jinja's."""

from __future__ import annotations

import jinja2

from graspviz.classroom_app import COMPILED_TEMPLATES, CompiledTemplates, _page_environment


class CountingEnvironment(jinja2.Environment):
    compiled = 0

    def compile(self, *args, **kwargs):
        CountingEnvironment.compiled += 1
        return super().compile(*args, **kwargs)


def render(cache: CompiledTemplates, source: str, is_async: bool = False) -> str:
    env = CountingEnvironment(loader=jinja2.DictLoader({"page.html": source}),
                              enable_async=is_async, bytecode_cache=cache)
    template = env.get_template("page.html")
    if is_async:
        import asyncio

        return asyncio.run(template.render_async(name="Ada"))
    return template.render(name="Ada")


def test_a_new_environment_reuses_the_code_and_a_changed_source_compiles_again():
    cache, source = CompiledTemplates(), "{% for k in range(2) %}{{ name }}{{ k }} {% endfor %}"
    CountingEnvironment.compiled = 0
    assert render(cache, source) == "Ada0 Ada1 "
    assert CountingEnvironment.compiled == 1
    assert render(cache, source) == "Ada0 Ada1 "  # a page's new environment: no compiling
    assert CountingEnvironment.compiled == 1
    assert render(cache, source, is_async=True) == "Ada0 Ada1 "  # async code is other code
    assert CountingEnvironment.compiled == 2
    assert render(cache, source.replace("{{ k }}", "!")) == "Ada! Ada! "  # edited: again
    assert CountingEnvironment.compiled == 3
    assert render(CompiledTemplates(), source) == "Ada0 Ada1 "  # another cache shares nothing
    assert CountingEnvironment.compiled == 4


def test_voilas_page_environment_gets_the_servers_cache():
    from voila.exporter import VoilaExporter

    env = _page_environment(VoilaExporter())
    assert env.bytecode_cache is COMPILED_TEMPLATES and env.is_async
