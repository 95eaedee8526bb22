"""Subcommands of DESIGN.md that are not built yet: each says so in one line and exits 2."""

from __future__ import annotations

import typer

from rocketsim_cli.errors import NotBuiltError

PENDING = {
    "import": "OpenRocket .ork import",
}


def make(name: str, what: str):
    def command(ctx: typer.Context):
        raise NotBuiltError(f"`rocketsim {name}` ({what}) is not built yet in this version")

    command.__name__ = f"{name}_command"
    command.__doc__ = f"(not built yet: {what})"
    return command
