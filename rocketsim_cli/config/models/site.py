"""The launch site and its rail (thesis section 6.3)."""

from __future__ import annotations

import math

from pydantic import model_validator

from rocketsim_cli.config.models.base import Angle, Field, Length, Model


class Rail(Model):
    length: Length = Field(1.0, gt=0, le=100, description="distance the rocket travels guided by the rail or rod [m] "
                                                          "(thesis section 6.3: not the full rod length)")
    rail_length: Length | None = Field(None, gt=0, le=100, description="instead of length: the whole rail or rod "
                                       "[m], the rocket's aft end at its lower end; the rocket leaves it when its "
                                       "last rail button or lug does (the stages' rail_buttons or launch_lugs)")
    elevation: Angle = Field(90.0, ge=math.radians(10.0), le=math.radians(90.0) + 1e-12,
                             description="rail elevation above the horizon [deg]; 90 = vertical")
    azimuth: Angle = Field(0.0, ge=-math.radians(360.0), le=math.radians(360.0), description="rail azimuth from north, clockwise [deg]")

    @model_validator(mode="after")
    def _one_length(self):
        if self.rail_length is not None and "length" in self.model_fields_set:
            raise ValueError(f"expected length (the travel) or rail_length (the whole rail), not both, found "
                             f"length: {self.length:g} m and rail_length: {self.rail_length:g} m")
        return self


class Site(Model):
    latitude: float = Field(ge=-90, le=90, description="geodetic latitude [deg]")
    longitude: float = Field(ge=-180, le=360, description="longitude, east positive [deg]")
    altitude: Length = Field(0.0, ge=-500, le=9000, description="ground altitude above the WGS-84 ellipsoid [m]")
    rail: Rail = Field(default_factory=Rail, description="the launch rail or rod")
    nose_height: Length | None = Field(None, gt=0, le=200, description="initial height of the nose tip above the "
                                                                       "ground [m]; default: the rocket's length")
