"""`rocketsim validate FILE...`"""

from __future__ import annotations

from pathlib import Path

import typer
from rocketsim_cli.cli.render import make_console

from rocketsim_cli import errors
from rocketsim_cli.cli.boundary import report
from rocketsim_cli.cli.exit_codes import ExitStatus

console = make_console()


def validate_command(files: list[Path] = typer.Argument(..., help="config files (.yaml, .yml, .toml)"),
                     set_: list[str] = typer.Option([], "--set", help="override a field: path=value")):
    """Check config files against the schema; print OK or every problem with file, line and field."""
    from rocketsim_cli.config.issues import load_config

    status = ExitStatus.OK
    for f in files:
        try:
            load_config(f, set_)
        except errors.ConfigError as exc:
            status = ExitStatus(report(exc))
            continue
        console.print(f"{f}: OK")
    raise typer.Exit(int(status))
