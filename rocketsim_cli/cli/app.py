"""The typer root: one module per subcommand."""

from __future__ import annotations

import typer

from rocketsim_cli import __version__
from rocketsim_cli.cli import check as check_cmd
from rocketsim_cli.cli import dispersion as dispersion_cmd
from rocketsim_cli.cli import optimize as optimize_cmd
from rocketsim_cli.cli import plot as plot_cmd
from rocketsim_cli.cli import sensitivity as sensitivity_cmd
from rocketsim_cli.cli import environment as environment_cmd
from rocketsim_cli.cli import fly as fly_cmd
from rocketsim_cli.cli import importer as import_cmd
from rocketsim_cli.cli import inspect as inspect_cmd
from rocketsim_cli.cli import motors as motors_cmd
from rocketsim_cli.cli.boundary import guarded
from rocketsim_cli.cli.schema import schema_command
from rocketsim_cli.cli.validate import validate_command

app = typer.Typer(
    name="rocketsim",
    help="Trajectory simulator for passively stable rockets: files in, flights, dispersions and plots out.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
)


def _version(value: bool):
    if value:
        typer.echo(f"rocketsim {__version__}")
        raise typer.Exit()


@app.callback()
def root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                      help="print the version and exit")):
    """rocketsim command line."""


app.command("validate")(guarded(validate_command))
app.command("schema")(guarded(schema_command))
app.command("fly")(guarded(fly_cmd.fly_command))
app.command("inspect")(guarded(inspect_cmd.inspect_command))
app.command("environment")(guarded(environment_cmd.environment_command))
app.command("check")(guarded(check_cmd.check_command))
app.command("dispersion")(guarded(dispersion_cmd.dispersion_command))
app.command("sensitivity")(guarded(sensitivity_cmd.sensitivity_command))
app.command("optimize")(guarded(optimize_cmd.optimize_command))
app.command("plot")(guarded(plot_cmd.plot_command))
app.command("export")(guarded(plot_cmd.export_command))
app.command("import")(guarded(import_cmd.import_command))
app.add_typer(motors_cmd.app, name="motors")


def main():
    app()
