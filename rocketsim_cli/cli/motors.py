"""`rocketsim motors search|show`"""
from __future__ import annotations

import typer

app = typer.Typer(help="The motor library.", no_args_is_help=True)
