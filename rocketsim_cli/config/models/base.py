"""Shared base model and quantity types: numbers in SI or strings with units."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, WithJsonSchema

from rocketsim_cli.units import DIMENSIONS, UnitError, to_si


class Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True, validate_default=True)


def _quantity(dimension: str):
    def convert(value):
        try:
            return to_si(value, dimension)
        except UnitError as exc:
            raise ValueError(f"expected {exc}") from None

    unit = DIMENSIONS[dimension][1]
    note = {"angle": "degrees when a plain number", "angular_rate": "deg/s when a plain number"}.get(
        dimension, unit or "dimensionless")
    schema = {
        "anyOf": [{"type": "number"}, {"type": "string"}],
        "description": f"{dimension} [{note}]; a number or a string with units",
    }
    return Annotated[float, BeforeValidator(convert), WithJsonSchema(schema)]


Length = _quantity("length")
Mass = _quantity("mass")
Time = _quantity("time")
Speed = _quantity("speed")
Force = _quantity("force")
Pressure = _quantity("pressure")
Temperature = _quantity("temperature")
Density = _quantity("density")
Area = _quantity("area")
Inertia = _quantity("inertia")
Angle = _quantity("angle")
Frequency = _quantity("frequency")
AngularRate = _quantity("angular_rate")
Impulse = _quantity("impulse")

__all__ = ["Model", "Field", "Length", "Mass", "Time", "Speed", "Force", "Pressure", "Temperature",
           "Density", "Area", "Inertia", "Angle", "AngularRate", "Frequency", "Impulse"]
