"""Solver and output options."""

from __future__ import annotations

from typing import Literal

from rocketsim_cli.config.models.base import Field, Frequency, Model, Time


class Outputs(Model):
    hdf5: bool = Field(True, description="write RESULT.h5")
    csv: bool = Field(True, description="write RESULT.csv")


class Simulation(Model):
    rtol: float = Field(1e-7, gt=1e-13, lt=1e-2, description="relative tolerance of the RK 5(4) error control")
    atol: float = Field(1e-6, gt=0, lt=1.0, description="absolute tolerance [SI units of the state]")
    step: Time | None = Field(None, gt=0, description="fixed step [s] instead of error control")
    max_step: Time = Field(5.0, gt=0, description="largest step [s]")
    max_time: Time = Field(7200.0, gt=0, description="stop after this time [s] (flight incomplete)")
    output_rate: Frequency = Field(50.0, gt=0, le=10000, description="output samples per second [Hz]")
    earth_rotation: bool = Field(True, description="Coriolis and centripetal terms of eq. 3.29")
    gravity: Literal["inverse_square", "constant"] = Field("inverse_square", description="mu/(R0+z)^2 (eq. 3.34) "
                                                                                         "or constant g0")
    attitude: bool = Field(True, description="angle-of-attack oscillator (eq. 3.47); off = thrust along the air speed")
    outputs: Outputs = Field(default_factory=Outputs, description="which result files `fly` writes")
