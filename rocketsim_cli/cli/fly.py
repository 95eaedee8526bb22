"""`rocketsim fly`"""
from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.errors import NotBuiltError


def fly_command(file: Path = typer.Argument(..., help="config file")):
    """(being built)"""
    raise NotBuiltError("`rocketsim fly` is not built yet")
