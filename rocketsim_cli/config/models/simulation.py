"""Solver and output options."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import WithJsonSchema, field_validator, model_validator

from rocketsim_cli.config.models.base import Field, Frequency, Model, Time


MAX_OUTPUT_SAMPLES = 2_000_000  # 14 states and 36 series each: a few hundred MB at most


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
    gravity: Literal["inverse_square", "constant", "j2"] | None = Field(
        None, description="mu/(R0+z)^2 (eq. 3.34), constant g0, or (6dof) the point mass with the J2 zonal term; "
                          "default: j2 in 6dof on the WGS-84 Earth, inverse_square otherwise")
    earth: Literal["wgs84", "sphere", "flat"] = Field(
        "wgs84", description="6dof: the Earth the position is integrated on: the rotating WGS-84 ellipsoid, a sphere "
                             "of the ellipsoid's area (radius 6,371,007.18 m), or the site's flat east/north/up plane "
                             "(no rotation); the other attitude models fly on the site's tangent plane")
    damping_rates: Literal["air", "inertial"] = Field(
        "air", description="6dof with a body's damping derivatives: the body rates they act on, relative to the "
                           "air (the turning Earth) or to inertial space")
    attitude: Annotated[Literal["pitch", "thesis", "none", "6dof"], WithJsonSchema(
        {"anyOf": [{"enum": ["pitch", "thesis", "none", "6dof"]}, {"type": "boolean"}]})] = Field(
        "6dof", description="6dof (the default): a rigid body (quaternion attitude, Euler's equations) on the real "
        "Earth (earth, gravity), also a `body:` flown from a `start:` state; pitch: the body axis turns under the "
        "restoring and damping moments (eq. 3.38-3.47 in vector form) on the site's tangent plane, the thrust and "
        "normal force along and across it; thesis: the oscillator of eq. 3.47 with the thrust T cos(alpha) along "
        "the air speed (eq. 3.32; configs/thesis use it); none: thrust along the air speed (true and false mean "
        "pitch and none)")

    @field_validator("attitude", mode="before")
    @classmethod
    def _attitude_bool(cls, v):
        return {True: "pitch", False: "none"}.get(v, v) if isinstance(v, bool) else v
    outputs: Outputs = Field(default_factory=Outputs, description="which result files `fly` writes")

    @model_validator(mode="after")
    def _earth(self):
        if self.attitude != "6dof" and self.gravity == "j2":
            raise ValueError("expected gravity inverse_square or constant: j2 needs attitude: 6dof (the other "
                             "models fly on a tangent plane)")
        if self.attitude == "6dof" and self.earth != "wgs84" and self.gravity == "j2":
            raise ValueError(f"expected gravity inverse_square or constant on the {self.earth} Earth (J2 is the "
                             "ellipsoid's)")
        if self.attitude == "6dof" and self.earth == "flat" and self.earth_rotation:
            raise ValueError("expected earth_rotation: false on the flat Earth")
        return self

    @model_validator(mode="after")
    def _output_size(self):
        n = self.max_time * self.output_rate
        if n > MAX_OUTPUT_SAMPLES:
            raise ValueError(f"expected max_time x output_rate of at most {MAX_OUTPUT_SAMPLES:,} output samples "
                             f"(found {n:,.0f}: lower the output_rate or the max_time)")
        return self
