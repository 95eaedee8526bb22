"""`rocketsim validate FILE...`: everything `fly` checks before it integrates, for each file."""

from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.cli import options as opt
from rocketsim_cli.cli.exit_codes import ExitStatus

EXAMPLE = "Example: rocketsim validate configs/*/*.yaml (configs and NAME.expect.yaml sidecars)"


def validate_command(files: list[Path] = typer.Argument(..., metavar="FILE...", show_default=False,
                                                        help="config files (.yaml, .yml, .toml)"),
                     set_: list[str] = opt.overrides(),
                     motors: list[Path] = opt.motor_folders(),
                     schema_only: bool = typer.Option(False, "--schema-only",
                                                      help="check the files against the schema only: no motor "
                                                           "look-up, no rocket or environment built")):
    """Check config files as `fly` would before it integrates: the schema, then the motors (found, fitting
    their mounts), the rocket (lifts off, CP and CM) and the environment. Prints OK or every problem; exit 2
    if any file has one."""
    from rocketsim_cli import errors
    from rocketsim_cli.api import load
    from rocketsim_cli.cli.boundary import report
    from rocketsim_cli.cli.render import console, print_warnings

    from rocketsim_cli.check import is_expectation_file, load_expectations

    status = ExitStatus.OK
    for f in files:
        try:
            if is_expectation_file(f):  # a sidecar of expectations (`rocketsim check`)
                load_expectations(f)
                warnings = []
            else:
                case = load(f, set_, motors, origin="--set")
                warnings = [] if schema_only else case.warnings()
        except errors.RocketsimError as exc:
            if not isinstance(exc, errors.ConfigError):
                from rocketsim_cli.cli.render import err_console

                err_console().print(f"[red]{f}:[/red]", end=" ")
            status = ExitStatus(report(exc, label=str(f)))
            continue
        print_warnings(f"{f}: {w}" for w in warnings)
        console().print(f"{f}: OK")
    raise typer.Exit(int(status))
