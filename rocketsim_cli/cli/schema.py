"""`rocketsim schema [--out DIR]`"""

from __future__ import annotations

import json
from pathlib import Path

import typer


BOUNDS = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum", "le": "maximum"}


def _json_bounds(node):
    """pydantic writes a quantity's bounds (a number or a string with units) under its own names; JSON Schema's
    keywords, which apply to the number and leave a string to the program, are these."""
    if isinstance(node, dict):
        return {BOUNDS.get(k, k) if k in BOUNDS and isinstance(v, (int, float)) else k: _json_bounds(v)
                for k, v in node.items()}
    if isinstance(node, list):
        return [_json_bounds(v) for v in node]
    return node


def schema_json() -> str:
    from rocketsim_cli.config.models import Config

    schema = _json_bounds(Config.model_json_schema())
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "rocketsim configuration"
    return json.dumps(schema, indent=2, sort_keys=True) + "\n"


EXAMPLE = "Example: rocketsim schema --out schemas/"


def schema_command(out: Path = typer.Option(None, "--out", metavar="DIR", show_default=False,
                                            help="folder to write rocketsim.schema.json into [default: print it]")):
    """Print (or write) the JSON Schema of the config files, for editors."""
    text = schema_json()
    if out is None:
        typer.echo(text, nl=False)
        return
    from rocketsim_cli.io.atomic import atomic_write_text

    atomic_write_text(out / "rocketsim.schema.json", text)
    typer.echo(f"wrote {out / 'rocketsim.schema.json'}")
