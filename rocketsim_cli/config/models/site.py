"""The launch site and its rail (thesis section 6.3)."""

from __future__ import annotations

import math

from rocketsim_cli.config.models.base import Angle, Field, Length, Model


class Rail(Model):
    length: Length = Field(1.0, gt=0, le=100, description="distance the rocket travels guided by the rail or rod [m] "
                                                          "(thesis section 6.3: not the full rod length)")
    elevation: Angle = Field(90.0, ge=math.radians(10.0), le=math.radians(90.0) + 1e-12,
                             description="rail elevation above the horizon [deg]; 90 = vertical")
    azimuth: Angle = Field(0.0, ge=-math.radians(360.0), le=math.radians(360.0), description="rail azimuth from north, clockwise [deg]")


class Site(Model):
    latitude: float = Field(ge=-90, le=90, description="geodetic latitude [deg]")
    longitude: float = Field(ge=-180, le=360, description="longitude, east positive [deg]")
    altitude: Length = Field(0.0, ge=-500, le=9000, description="ground altitude above the WGS-84 ellipsoid [m]")
    rail: Rail = Field(default_factory=Rail, description="the launch rail or rod")
    nose_height: Length | None = Field(None, gt=0, le=200, description="initial height of the nose tip above the "
                                                                       "ground [m]; default: the rocket's length")
