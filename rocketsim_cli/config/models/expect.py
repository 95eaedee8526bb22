"""Expected results next to a config, for `rocketsim check`."""

from __future__ import annotations

from pydantic import model_validator

from rocketsim_cli.config.models.base import Field, Model


class Expectation(Model):
    value: float | None = Field(None, description="expected value, SI units of the metric")
    abs: float | None = Field(None, ge=0, description="absolute tolerance")
    rel: float | None = Field(None, ge=0, description="relative tolerance (0.15 = 15 %)")
    range: tuple[float, float] | None = Field(None, description="accepted [low, high]")
    why: str | None = Field(None, description="where the value comes from")
    reference: bool = Field(False, description="a value from a reference (thesis, analytic solution): "
                                               "`rocketsim check --update` leaves it as it is")

    @model_validator(mode="after")
    def _tolerance(self):
        if self.range is None and (self.value is None or (self.abs is None and self.rel is None)):
            raise ValueError("expected a range, or a value with abs or rel")
        if self.range is not None and not self.range[0] <= self.range[1]:
            raise ValueError(f"expected a range [low, high] with low <= high, found {list(self.range)}")
        return self
