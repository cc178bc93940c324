"""deploy/z2jh/config.yaml against the Zero to JupyterHub chart's schema (issue 27).

Helm validates the chart's default values merged with the user's file; so does this test,
with the schema and default values fetched once from jupyterhub/zero-to-jupyterhub-k8s
(deploy/z2jh/SOURCE.md). The validation is shown to bite: a misspelt key and a value of
the wrong type each fail. The numbers of the file are graspviz.hub's.
"""

from __future__ import annotations

import copy
import json
import re
from pathlib import Path

import pytest

from graspviz import hub

jsonschema = pytest.importorskip("jsonschema")
yaml = pytest.importorskip("yaml")

Z2JH = Path(__file__).resolve().parent.parent.parent / "deploy" / "z2jh"


def merged(defaults: dict, override: dict) -> dict:
    """Helm's merge of values: mappings merge key by key, anything else is replaced."""
    out = copy.deepcopy(defaults)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


@pytest.fixture(scope="module")
def schema() -> dict:
    return json.loads((Z2JH / "values.schema.json").read_text())


@pytest.fixture(scope="module")
def defaults() -> dict:
    return yaml.safe_load((Z2JH / "chart-values.yaml").read_text())


@pytest.fixture(scope="module")
def config() -> dict:
    return yaml.safe_load((Z2JH / "config.yaml").read_text())


def errors(schema: dict, values: dict) -> list[str]:
    validator = jsonschema.Draft7Validator(schema)
    return [f"{'.'.join(map(str, e.absolute_path))}: {e.message}"
            for e in validator.iter_errors(values)]


def test_the_schema_and_defaults_are_the_charts_with_their_licence(schema, defaults):
    jsonschema.Draft7Validator.check_schema(schema)
    assert errors(schema, defaults) == []  # the chart's own defaults pass its schema
    licence = (Z2JH / "LICENSE.zero-to-jupyterhub").read_text()
    assert licence.startswith("BSD 3-Clause License") and "Project Jupyter" in licence
    source = (Z2JH / "SOURCE.md").read_text()
    assert re.search(r"\b[0-9a-f]{40}\b", source), "SOURCE.md names the commit"


def test_config_passes_the_charts_schema(schema, defaults, config):
    assert errors(schema, merged(defaults, config)) == []


@pytest.mark.parametrize("path, value, expected", [
    (("singleuser", "memroy"), {"limit": "1G"}, "Additional properties"),  # misspelt key
    (("cull", "timeout"), "an hour", "is not of type"),  # a string for an integer
    (("singleuser", "memory", "guarantee"), ["500M"], "is not of type"),
    (("prePuller", "hook", "enabled"), "yes", "is not of type"),
])
def test_the_validation_bites(schema, defaults, config, path, value, expected):
    bad = copy.deepcopy(config)
    node = bad
    for key in path[:-1]:
        node = node.setdefault(key, {})
    node[path[-1]] = value
    found = errors(schema, merged(defaults, bad))
    assert found and any(expected in e for e in found), found


def test_config_numbers_are_graspviz_hubs(config):
    single = config["singleuser"]
    assert single["defaultUrl"] == "/voila/render/notebooks" + hub.DEFAULT_URL.removeprefix(
        "/voila/render")
    assert single["memory"] == {"guarantee": hub.mem_text(hub.MEM_GUARANTEE_GB),
                                "limit": hub.mem_text(hub.MEM_LIMIT_GB)}
    assert config["cull"] == {"enabled": True, "timeout": hub.CULL_SERVERS,
                              "every": hub.cull_every(hub.CULL_SERVERS)}
    # the students' servers get graspviz hub's options, but Voila's stock template (the
    # image has no graspviz-class template)
    local = [a for a in hub.singleuser_args() if not a.startswith("--VoilaConfiguration.t")]
    assert config["hub"]["config"]["KubeSpawner"]["args"] == local
    assert config["hub"]["config"]["JupyterHub"]["authenticator_class"] == "shared-password"
    assert config["prePuller"]["hook"]["enabled"] and config["prePuller"]["continuous"][
        "enabled"]
    assert "user_password" not in json.dumps(config)  # the password is never in the file
