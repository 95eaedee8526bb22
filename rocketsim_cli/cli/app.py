"""The typer root: one module per subcommand.

Start-up matters (`rocketsim --help` should answer at once), so the command modules import only typer and the
standard library at their top; numpy, pydantic, h5py, numba and matplotlib are imported inside the commands.
Help is click's plain format (typer's rich help costs 0.1 s of imports at every start).
"""

from __future__ import annotations

import typer

from rocketsim_cli.version import __version__
from rocketsim_cli.cli import check as check_cmd
from rocketsim_cli.cli import dispersion as dispersion_cmd
from rocketsim_cli.cli import environment as environment_cmd
from rocketsim_cli.cli import fly as fly_cmd
from rocketsim_cli.cli import importer as import_cmd
from rocketsim_cli.cli import inspect as inspect_cmd
from rocketsim_cli.cli import motors as motors_cmd
from rocketsim_cli.cli import optimize as optimize_cmd
from rocketsim_cli.cli import plot as plot_cmd
from rocketsim_cli.cli import schema as schema_cmd
from rocketsim_cli.cli import sensitivity as sensitivity_cmd
from rocketsim_cli.cli import validate as validate_cmd
from rocketsim_cli.cli.boundary import guarded

app = typer.Typer(
    name="rocketsim",
    help="Trajectory simulator for passively stable rockets: files in, flights, dispersions and plots out.",
    epilog="Example: rocketsim fly configs/examples/model-rocket.yaml --plot. "
           "Each command's --help shows its options and an example.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=False,
    rich_markup_mode=None,
)


def _version(value: bool):
    if value:
        typer.echo(f"rocketsim {__version__}")
        raise typer.Exit()


@app.callback()
def root(version: bool = typer.Option(False, "--version", callback=_version, is_eager=True,
                                      help="print the version and exit")):
    """rocketsim command line."""


COMMANDS = [
    ("validate", validate_cmd.validate_command, validate_cmd.EXAMPLE),
    ("schema", schema_cmd.schema_command, schema_cmd.EXAMPLE),
    ("fly", fly_cmd.fly_command, fly_cmd.EXAMPLE),
    ("inspect", inspect_cmd.inspect_command, inspect_cmd.EXAMPLE),
    ("environment", environment_cmd.environment_command, environment_cmd.EXAMPLE),
    ("check", check_cmd.check_command, check_cmd.EXAMPLE),
    ("dispersion", dispersion_cmd.dispersion_command, dispersion_cmd.EXAMPLE),
    ("sensitivity", sensitivity_cmd.sensitivity_command, sensitivity_cmd.EXAMPLE),
    ("optimize", optimize_cmd.optimize_command, optimize_cmd.EXAMPLE),
    ("plot", plot_cmd.plot_command, plot_cmd.EXAMPLE),
    ("export", plot_cmd.export_command, plot_cmd.EXPORT_EXAMPLE),
    ("import", import_cmd.import_command, import_cmd.EXAMPLE),
]
for _name, _func, _example in COMMANDS:
    app.command(_name, epilog=_example)(guarded(_func))
app.add_typer(motors_cmd.app, name="motors")


def main():
    """The console script. After the command, the process ends at once: the interpreter's teardown (numba's
    and llvmlite's finalizers, module cleanup) costs 0.4 s and has nothing left to do, since every result file
    is closed and renamed by then. With other threads still running, the normal exit waits for them."""
    import os
    import sys
    import threading

    try:
        app()
        code = 0
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        if not isinstance(exc.code, (int, type(None))):
            print(exc.code, file=sys.stderr)
    if threading.active_count() > 1:
        sys.exit(code)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (BrokenPipeError, ValueError):  # a reader that left early (| head) or a closed stream
            pass
    os._exit(code)
