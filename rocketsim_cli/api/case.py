"""A Case: one validated config (file or mapping) with its overrides and motor folders, and what it can do."""

from __future__ import annotations

import re
from pathlib import Path

from rocketsim_cli.config.issues import validate
from rocketsim_cli.config.loader import RawDocument, apply_overrides, load_document


def _stem_of(text: str) -> str:
    """A short, safe file stem: letters, digits, '-' and '_' only, at most 40 characters."""
    stem = re.sub(r"[^A-Za-z0-9_-]+", "-", text).strip("-_").lower()
    return stem[:40].rstrip("-_") or "rocket"


class Case:
    """A config that validated. ``overrides`` are applied before validation, as ``--set`` does."""

    def __init__(self, document: RawDocument, motors=(), origin: str = "override"):
        self.document = document
        self.config = validate(document)
        self.motors = [str(m) for m in motors]
        self._origin = origin

    # ------------------------------------------------------------------ identity
    @property
    def path(self) -> Path | None:
        return self.document.path

    @property
    def name(self) -> str:
        return self.config.name or self.config.rocket.name or (self.path.stem if self.path else "rocket")

    @property
    def stem(self) -> str:
        """The stem of the result files: the config file's, or the name's for a mapping."""
        return _stem_of(self.path.name.rsplit(".", 1)[0] if self.path else self.name)

    def config_text(self) -> str:
        """The resolved config as YAML (stored in every result file)."""
        import yaml

        return yaml.safe_dump(self.document.data, sort_keys=False)

    def with_overrides(self, overrides, origin: str | None = None) -> "Case":
        """A new case with ``overrides`` applied: ``{"path": value}`` or ``["path=value", ...]``."""
        origin = origin or self._origin
        return Case(apply_overrides(self.document, overrides, origin), self.motors, self._origin)

    # ------------------------------------------------------------------ models
    def motor_library(self):
        from rocketsim_cli.flight.build_rocket import motor_library

        return motor_library(self.config, self.motors)

    def assembly(self):
        """The rocket's timeline of configurations (mass, CM, CP, drag tables), no environment."""
        from rocketsim_cli.flight.build_rocket import build_assembly

        with self._located():
            return build_assembly(self.config, self.motor_library())

    def build(self):
        """The flight model: everything `fly` checks before it integrates (motors found and fitting their
        mounts, the rocket leaving the rail, the environment built). Raises the library's typed errors."""
        from rocketsim_cli.flight.build import build_flight_model

        with self._located():
            return build_flight_model(self.config, self.motor_library())

    def _located(self):
        """A context in which a library error that names its config path becomes a ConfigError at that field's
        line in the file (file:line path: message), like every other problem of a config."""
        import contextlib

        from rocketsim_cli.errors import ConfigError, ConfigIssue, RocketsimError

        @contextlib.contextmanager
        def ctx():
            try:
                yield
            except ConfigError:
                raise
            except RocketsimError as exc:
                if exc.where is None:
                    raise
                from rocketsim_cli.config.loader import format_path

                file, line, col = self.document.locate(exc.where)
                raise ConfigError([ConfigIssue(file, line, col, format_path(exc.where), "", "",
                                               message=str(exc))]) from None

        return ctx()

    def warnings(self) -> list[str]:
        """Build everything `fly`, `dispersion` and `optimize` would build before flying (raising the first
        problem) and return the warnings."""
        self.check_sections()
        model = self.build()
        reach = []
        if self.config.dispersion is not None:
            from rocketsim_cli.dispersion.sampling import normal_reach, parameters_of

            reach = normal_reach(self.document, parameters_of(self.config.dispersion))
        return list(dict.fromkeys(list(model.warnings) + list(model.assembly.warnings) + reach))

    def check_sections(self) -> None:
        """The `dispersion:` and `optimize:` sections against the config: every varied path exists and takes the
        unit given (the config with each parameter at its centre validates). Raises ConfigError."""
        from rocketsim_cli.dispersion.sampling import (central_values, check_parameters, located,
                                                       parameters_and_issues)
        from rocketsim_cli.errors import ConfigError

        cfg = self.config
        issues = []
        if cfg.dispersion is not None:
            params, issues = parameters_and_issues(cfg.dispersion)
            try:
                check_parameters(self.document, central_values(params), "dispersion")
            except ConfigError as exc:
                issues += exc.issues
        if cfg.optimize is not None:
            from rocketsim_cli.dispersion.optimize import bounds_of

            try:
                centres = {path: [f"{x!r} {unit}" if unit else x for x in (lo, hi)]
                           for path, unit, lo, hi in bounds_of(cfg.optimize)}
                check_parameters(self.document, centres, "optimize")
            except ConfigError as exc:
                issues += exc.issues
        if issues:
            raise located(located(ConfigError(issues), self.document, "dispersion"), self.document, "optimize")

    # ------------------------------------------------------------------ what it does
    def fly(self):
        """One flight from the rail to the ground, as :class:`~rocketsim_cli.api.Flight`."""
        from rocketsim_cli.api.flight import Flight
        from rocketsim_cli.flight.solve import solve

        result = solve(self.build(), self.config_text())
        return Flight(result, self.stem, str(self.path) if self.path else None)

    def inspect(self, at_mach: float | None = None) -> dict:
        """Mass, CM, CP, CNa, static margin and CD per configuration and component (`rocketsim inspect`); with
        ``at_mach`` also the CNa, CP and margin at that Mach number (the fins' lift changes with it)."""
        from rocketsim_cli.api.reports import inspection

        return inspection(self.config, self.assembly(), at_mach)

    def drag(self, machs=None) -> dict:
        """The CD build-up by component and term against Mach, per configuration (`rocketsim inspect --drag`)."""
        from rocketsim_cli.api.reports import DRAG_MACHS, drag_breakdown

        with self._located():
            return drag_breakdown(self.config, self.assembly(), DRAG_MACHS if machs is None else machs)

    def environment(self, altitudes_m) -> list[dict]:
        """Atmosphere and wind at heights above the site (`rocketsim environment`)."""
        from rocketsim_cli.api.reports import environment_records

        return environment_records(self.config, altitudes_m)

    def dispersion(self, runs: int | None = None, seed: int | None = None, executor: str = "processes",
                   workers: int | None = None, scheduler: str | None = None, checkpoint=None, resume: bool = False,
                   progress=None, until: float | None = None, confidence: float = 0.95,
                   max_runs: int | None = None):
        """The Monte Carlo dispersion of the config's ``dispersion:`` section (`rocketsim dispersion`).
        ``executor``: "serial", "processes" or "dask" (``scheduler`` an address, or None for a local cluster).
        ``until``: instead of a count, fly until the 95 % ellipse's axes (and P(outside)) are known to this
        relative precision at ``confidence`` (``runs`` is then the first round's size, ``max_runs`` the cap)."""
        from rocketsim_cli.api.dispersion import Dispersion
        from rocketsim_cli.dispersion.batch import run_dispersion, run_until

        self.check_sections()
        if until is not None:
            result = run_until(self.document, self.config, until, confidence, max_runs, runs, seed, executor,
                               workers, scheduler, progress, self.motors,
                               Path(checkpoint) if checkpoint is not None else None, resume)
        else:
            result = run_dispersion(self.document, self.config, runs, seed, executor, workers, scheduler,
                                    Path(checkpoint) if checkpoint is not None else None, resume, progress,
                                    self.motors)
        site = {"latitude_deg": self.config.site.latitude, "longitude_deg": self.config.site.longitude,
                "altitude_m": self.config.site.altitude}
        return Dispersion(result, self, site)


def load(source, overrides=None, motors=(), origin: str = "override") -> Case:
    """Load a config: a file path (YAML or TOML, ``extends:`` followed) or a mapping of the same content.

    ``overrides``: ``{"environment.wind.speed": "5 m/s"}`` or ``["environment.wind.speed=5 m/s"]``.
    ``motors``: extra motor folders or files. Raises :class:`rocketsim_cli.errors.ConfigError` listing every
    problem (file, line, field path, expected, found)."""
    if isinstance(source, dict):
        import copy

        doc = RawDocument(copy.deepcopy(source), {(): ("<mapping>", None, None)}, None)
    else:
        doc = load_document(source)
    if overrides:
        doc = apply_overrides(doc, overrides, origin)
    return Case(doc, motors, origin)


def fly(source, overrides=None, motors=()):
    """Load and fly in one call: ``rs.fly("rocket.yaml", {"site.rail.length": "2 m"})``."""
    return load(source, overrides, motors).fly()
