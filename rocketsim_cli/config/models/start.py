"""A flight that starts from a given state instead of the launch rail (attitude: 6dof)."""

from __future__ import annotations

from typing import Literal

from rocketsim_cli.config.models.base import Angle, AngularRate, Field, Length, Model, Speed


class Velocity(Model):
    """Velocity relative to the Earth's surface in local north/east/down axes."""

    north: Speed = Field(0.0, description="northward [m/s]")
    east: Speed = Field(0.0, description="eastward [m/s]")
    down: Speed = Field(0.0, description="downward [m/s] (negative: climbing)")


class Attitude(Model):
    """Euler angles from local north/east/down to body axes (x forward, y right, z down), yaw-pitch-roll order."""

    yaw: Angle = Field(0.0, description="heading of the body x axis from north, clockwise [deg]")
    pitch: Angle = Field(0.0, description="elevation of the body x axis above the horizon [deg]")
    roll: Angle = Field(0.0, description="roll about the body x axis [deg]")


class Rates(Model):
    """Angular rates in body axes."""

    roll: AngularRate = Field(0.0, description="p, about body x [deg/s]")
    pitch: AngularRate = Field(0.0, description="q, about body y [deg/s]")
    yaw: AngularRate = Field(0.0, description="r, about body z [deg/s]")


class Start(Model):
    latitude: float | None = Field(None, ge=-90, le=90, description="geodetic latitude [deg]; default: the site's")
    longitude: float | None = Field(None, ge=-180, le=360, description="longitude [deg]; default: the site's")
    altitude: Length = Field(description="height above the WGS-84 ellipsoid (the sphere on a round Earth) [m]")
    velocity: Velocity = Field(default_factory=Velocity, description="relative to the Earth, north/east/down")
    attitude: Attitude = Field(default_factory=Attitude, description="yaw, pitch, roll from north/east/down")
    rates: Rates = Field(default_factory=Rates, description="body angular rates")
    rates_relative_to: Literal["inertial", "earth"] = Field(
        "inertial", description="the rates are relative to inertial space, or to the Earth (at rest on the ground: "
                                "zero relative to the Earth)")
