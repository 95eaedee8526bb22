"""The single place where library exceptions become messages and exit codes."""

from __future__ import annotations

import functools
import os

import typer

from rocketsim_cli import errors
from rocketsim_cli.cli.exit_codes import ExitStatus
from rocketsim_cli.cli.render import err_console

_KINDS = {errors.DesignError: "design", errors.MotorFileError: "motor file", errors.MotorNotFoundError: "motor",
          errors.EnvironmentModelError: "environment", errors.OutputError: "output",
          errors.ControllerError: "controller"}


def escape(text: str) -> str:
    from rich.markup import escape as rich_escape

    return rich_escape(text)


def report(exc: BaseException, label: str | None = None) -> ExitStatus:
    """Print a library error; ``label`` names the file in the closing count when several are checked."""
    if isinstance(exc, errors.ConfigError):
        n = len(exc.issues)
        for issue in exc.issues:  # the user's text may hold [brackets]: never rich markup
            err_console().print(f"[red]error:[/red] {escape(issue.format())}", markup=True, highlight=False)
        err_console().print(f"{n} problem{'s' if n != 1 else ''} found" + (f" in {label}." if label else "."))
        return ExitStatus.BAD_INPUT
    if type(exc) in _KINDS:
        err_console().print(f"[red]{_KINDS[type(exc)]} error:[/red] {escape(str(exc))}")
        return ExitStatus.BAD_INPUT
    if isinstance(exc, errors.IntegrationError):
        err_console().print(f"[red]flight failed:[/red] {escape(str(exc))}")
        return ExitStatus.SIMULATION_FAILED
    if isinstance(exc, KeyboardInterrupt):
        err_console().print(f"interrupted: {escape(str(exc))}" if str(exc) else "interrupted")
        return ExitStatus.INTERRUPTED
    raise exc


def guarded(func):
    """Decorate a command: typed library errors -> one message and an exit status, no traceback."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except typer.Exit:
            raise
        except (errors.RocketsimError, KeyboardInterrupt) as exc:
            if os.environ.get("ROCKETSIM_TRACEBACK"):
                raise
            raise typer.Exit(int(report(exc))) from None

    return wrapper


def fail(message: str, status: ExitStatus = ExitStatus.BAD_INPUT):
    err_console().print(f"[red]error:[/red] {escape(message)}")
    raise typer.Exit(int(status))
