"""`rocketsim inspect`"""
from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.errors import NotBuiltError


def inspect_command(file: Path = typer.Argument(..., help="config file")):
    """(being built)"""
    raise NotBuiltError("`rocketsim inspect` is not built yet")
