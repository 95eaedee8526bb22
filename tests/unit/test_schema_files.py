"""The committed JSON Schema accepts every shipped config (what editors validate against), and the
schema is current."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

jsonschema = pytest.importorskip("jsonschema")

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = json.loads((ROOT / "schemas" / "rocketsim.schema.json").read_text())
CONFIGS = sorted(p for p in (ROOT / "configs").rglob("*.yaml") if not p.name.endswith(".expect.yaml"))


def _as_json(node):
    """YAML's dates are strings to a JSON Schema validator (as in an editor's YAML language server)."""
    import datetime

    if isinstance(node, dict):
        return {k: _as_json(v) for k, v in node.items()}
    if isinstance(node, list):
        return [_as_json(v) for v in node]
    return node.isoformat() if isinstance(node, (datetime.date, datetime.datetime)) else node


def _document(path: Path) -> dict:
    """The file as an editor sees it, with `extends:` resolved the way the loader resolves it."""
    from rocketsim_cli.config.loader import load_document

    return _as_json(load_document(path).data)


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: str(p.relative_to(ROOT / "configs")))
def test_every_shipped_config_validates_against_the_committed_schema(path):
    errors = sorted(jsonschema.Draft202012Validator(SCHEMA).iter_errors(_document(path)), key=str)
    assert not errors, "\n".join(f"{'.'.join(map(str, e.absolute_path))}: {e.message}" for e in errors[:5])


def test_the_schema_rejects_what_the_loader_rejects():
    doc = yaml.safe_load((ROOT / "configs" / "examples" / "model-rocket.yaml").read_text())
    validator = jsonschema.Draft202012Validator(SCHEMA)
    assert not list(validator.iter_errors(doc))
    doc["rocket"]["stages"][0]["body"]["lenght"] = "40 cm"
    assert any("lenght" in e.message for e in validator.iter_errors(doc))
    doc["rocket"]["stages"][0]["body"].pop("lenght")
    doc["rocket"]["recovery"][0]["type"] = "parashute"
    assert list(validator.iter_errors(doc))
