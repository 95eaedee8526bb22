"""Hypothesis: random corruptions of valid configs give a ConfigError with a field path, never another exception."""

import copy

import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from rocketsim_cli.config.issues import validate
from rocketsim_cli.config.loader import RawDocument, _compose_yaml
from rocketsim_cli.errors import ConfigError
from tests.conftest import CONFIGS

VALID = yaml.safe_load((CONFIGS / "thesis" / "model-rocket.yaml").read_text())


def _paths(node, prefix=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield prefix + (k,)
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield prefix + (i,)
            yield from _paths(v, prefix + (i,))


ALL_PATHS = list(_paths(VALID))
BAD_VALUES = [-1, -0.5, 0, "3 kg", "fast", "-2 cm", [], {}, None, True, "12 parsecs", 1e308, "nan cm"]


def _get_parent(data, path):
    node = data
    for p in path[:-1]:
        node = node[p]
    return node


@settings(max_examples=150, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(ALL_PATHS) - 1), st.sampled_from(["delete", "wrong", "unknown"]),
       st.sampled_from(BAD_VALUES))
def test_mutations_give_config_errors(idx, action, bad):
    data = copy.deepcopy(VALID)
    path = ALL_PATHS[idx]
    parent = _get_parent(data, path)
    key = path[-1]
    if action == "delete":
        if isinstance(parent, list):
            parent.pop(key)
        else:
            parent.pop(key)
    elif action == "wrong":
        parent[key] = bad
    else:
        if isinstance(parent, dict):
            parent["not_a_field"] = 1
        else:
            return
    doc = RawDocument(data, {}, None)
    try:
        validate(doc)
    except ConfigError as exc:
        assert exc.issues
        for issue in exc.issues:
            assert isinstance(issue.path, str) and issue.expected


@settings(max_examples=60, deadline=None, derandomize=True)
@given(st.binary(min_size=1, max_size=200))
def test_garbage_yaml_never_crashes(blob):
    text = blob.decode("latin-1")
    try:
        data, source = _compose_yaml(text, "fuzz.yaml")
        validate(RawDocument(data if isinstance(data, dict) else {"x": data}, source, None))
    except ConfigError:
        pass
