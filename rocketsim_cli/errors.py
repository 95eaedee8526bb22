"""Typed exceptions of the library. Only ``cli/boundary.py`` turns them into messages and exit codes."""

from __future__ import annotations

from dataclasses import dataclass


class RocketsimError(Exception):
    """Base class of every error the library raises on purpose. ``where``: the config path the problem belongs
    to, as a key tuple (("rocket", "stages", 0, "motor")), when the raiser knows it; the API turns such an
    error into a ConfigIssue at that field's line."""

    where: tuple | None = None

    def at(self, *where):
        """Attach the config path (the innermost raiser that knows it wins): keys and indices, or one dotted
        string ("environment.atmosphere.time")."""
        if self.where is None:
            self.where = tuple(p for w in where for p in (w.split(".") if isinstance(w, str) else [w]))
        return self


@dataclass
class ConfigIssue:
    """One problem found in a configuration file."""

    file: str
    line: int | None
    column: int | None
    path: str
    expected: str
    found: str
    suggestion: str | None = None
    message: str | None = None  # a whole sentence instead of expected/found (a design that cannot be built)

    def format(self) -> str:
        where = self.file
        if self.line is not None:
            where += f":{self.line}"
            if self.column is not None:
                where += f":{self.column}"
        if self.message:
            return f"{where} {self.path or '<top level>'}: {self.message}"
        text = f"{where} {self.path or '<top level>'}: expected {self.expected}"
        if self.found:
            text += f", found {self.found}"
        if self.suggestion:
            text += f" ({self.suggestion})"
        return text


class ConfigError(RocketsimError):
    """A configuration file could not be read or did not validate; carries every issue found."""

    def __init__(self, issues: list[ConfigIssue]):
        self.issues = list(issues)
        super().__init__("\n".join(i.format() for i in self.issues))


class DesignError(RocketsimError):
    """The rocket described is physically impossible or outside the models' validity."""


class MotorFileError(RocketsimError):
    """A motor file is broken; names the file and the line."""

    def __init__(self, source: str, line: int | None, message: str):
        self.source, self.line, self.message = source, line, message
        where = f"{source}:{line}" if line is not None else source
        super().__init__(f"{where}: {message}")


class MotorNotFoundError(RocketsimError):
    """A motor name did not match the library; carries the closest names."""

    def __init__(self, name: str, suggestions: list[str], ambiguous: bool = False):
        self.name, self.suggestions, self.ambiguous = name, suggestions, ambiguous
        if ambiguous:
            super().__init__(f"motor {name!r} matches {', '.join(suggestions)}: add the manufacturer")
            return
        hint = f"; closest: {', '.join(suggestions)}" if suggestions else ""
        super().__init__(f"motor {name!r} is not in the motor library{hint}")


class EnvironmentModelError(RocketsimError):
    """An atmosphere or wind model cannot be built from its inputs."""


class IntegrationError(RocketsimError):
    """The flight could not be completed (rail, solver, time limit)."""

    def __init__(self, reason: str, message: str, t: float | None = None, phase: str | None = None):
        self.reason, self.t, self.phase = reason, t, phase
        super().__init__(message)


class ControllerError(RocketsimError):
    """A user's air-brake controller could not be loaded, failed, or returned something that is not a
    deployment."""


class OutputError(RocketsimError):
    """A result file could not be written or read."""


class Interrupted(KeyboardInterrupt):
    """A run stopped by Ctrl-C, with what it kept (a dispersion's checkpoint): ``str()`` says it."""
