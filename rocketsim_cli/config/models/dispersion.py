"""Monte Carlo dispersion over config paths (thesis chapter 7)."""

from __future__ import annotations

from typing import Literal

from pydantic import model_validator

from rocketsim_cli.config.models.base import Field, Length, Model


class Distribution(Model):
    distribution: Literal["normal", "truncnormal", "uniform", "triangular", "choice", "values"] = Field(
        description="normal(mean, std), truncnormal(mean, std, low, high), uniform(low, high), "
                    "triangular(low, mode, high), choice(values), values (fixed list, factorial mode)")
    mean: float | str | None = Field(None, description="mean, in the units of the path (strings with units allowed)")
    std: float | str | None = Field(None, description="standard deviation")
    low: float | str | None = Field(None, description="lower bound")
    high: float | str | None = Field(None, description="upper bound")
    mode: float | str | None = Field(None, description="most likely value (triangular)")
    values: list[float | str] | None = Field(None, description="the values to choose from or to combine")

    @model_validator(mode="after")
    def _params(self):
        need = {"normal": ("mean", "std"), "truncnormal": ("mean", "std", "low", "high"), "uniform": ("low", "high"),
                "triangular": ("low", "mode", "high"), "choice": ("values",), "values": ("values",)}[self.distribution]
        missing = [n for n in need if getattr(self, n) is None]
        if missing:
            raise ValueError(f"expected {', '.join(missing)} for a {self.distribution} distribution")
        return self


class RecoveryArea(Model):
    """Where the rocket may land: a circle about the pad or a polygon, for the probability of landing outside."""

    radius: Length | None = Field(None, gt=0, description="radius about the launch site [m]")
    polygon: list[tuple[float, float]] | None = Field(None, description="[[east m, north m], ...] around the site")
    polygon_latlon: list[tuple[float, float]] | None = Field(None, description="[[latitude, longitude] deg, ...]")

    @model_validator(mode="after")
    def _one(self):
        if sum(x is not None for x in (self.radius, self.polygon, self.polygon_latlon)) != 1:
            raise ValueError("expected exactly one of radius, polygon or polygon_latlon")
        return self


class Dispersion(Model):
    runs: int = Field(1000, ge=1, le=10_000_000, description="number of Monte Carlo samples")
    seed: int = Field(0, ge=0, description="master seed; per-sample seeds derive from it and the sample index")
    mode: Literal["monte_carlo", "factorial"] = Field("monte_carlo", description="random draws, or every combination "
                                                                                 "of the given values (eq. 7.1)")
    parameters: dict[str, Distribution] = Field(default_factory=dict, description="config path -> distribution")
    recovery_area: RecoveryArea | None = Field(None, description="the area the rocket must land in")
    one_at_a_time_samples: int = Field(20, ge=2, le=100000, description="samples per parameter for "
                                                                        "`rocketsim sensitivity` (Table 7.3: 20)")


class Bounds(Model):
    low: float | str = Field(description="lower bound, in units (\"1 m\") or the path's plain convention")
    high: float | str = Field(description="upper bound")


class Optimize(Model):
    """Design optimization (thesis section 7.3): vary config paths within bounds to meet an objective."""

    parameters: dict[str, Bounds] = Field(description="config path -> bounds")
    objective: Literal["maximize_apogee", "target_apogee", "minimize_landing_distance"] = Field(
        "maximize_apogee", description="what to optimize")
    target: float | str | None = Field(None, description="the apogee to hit for target_apogee [m]")
    method: Literal["grid", "nelder-mead", "differential-evolution"] = Field(
        "differential-evolution", description="grid: every combination of points_per_parameter values "
                                              "(the thesis's nine configurations); or a scipy optimizer")
    points_per_parameter: int = Field(3, ge=2, le=50, description="grid points along each parameter")
    max_evaluations: int = Field(200, ge=1, le=100000, description="upper limit of flights for the optimizers")
    seed: int = Field(0, ge=0, description="seed of differential evolution")

    @model_validator(mode="after")
    def _target(self):
        if self.objective == "target_apogee" and self.target is None:
            raise ValueError("expected target for target_apogee")
        return self
