"""`rocketsim environment`"""
from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.errors import NotBuiltError


def environment_command(file: Path = typer.Argument(..., help="config file")):
    """(being built)"""
    raise NotBuiltError("`rocketsim environment` is not built yet")
