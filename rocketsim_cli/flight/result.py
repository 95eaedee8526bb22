"""FlightResult: time series with units, events and the summary of DESIGN.md's output contract."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# series name -> unit (the one table that CSV headers and HDF5 attributes are read from)
SERIES_UNITS = {
    "time": "s", "east": "m", "north": "m", "altitude": "m", "latitude": "deg", "longitude": "deg",
    "altitude_msl": "m", "velocity_east": "m/s", "velocity_north": "m/s", "velocity_up": "m/s", "speed": "m/s",
    "acceleration_east": "m/s^2", "acceleration_north": "m/s^2", "acceleration_up": "m/s^2",
    "acceleration": "m/s^2", "longitudinal_acceleration": "m/s^2", "mach": "1", "dynamic_pressure": "Pa",
    "angle_of_attack": "deg", "flight_path_angle": "deg", "cd": "1", "thrust": "N", "drag": "N", "mass": "kg",
    "cm": "m", "cp": "m", "static_margin": "cal", "reference_area": "m^2", "inertia": "kg m^2",
    "wind_east": "m/s", "wind_north": "m/s", "air_density": "kg/m^3", "air_speed": "m/s", "reynolds_per_m": "1/m",
    "phase": "1",
    "air_brake_deployment": "1",  # 0 closed, 1 open; only with rocket.air_brakes
    # 6-DOF (attitude: 6dof)
    "yaw": "deg", "pitch": "deg", "roll": "deg", "roll_rate": "deg/s", "pitch_rate": "deg/s", "yaw_rate": "deg/s",
    "quaternion_w": "1", "quaternion_x": "1", "quaternion_y": "1", "quaternion_z": "1", "alpha": "deg",
    "sideslip": "deg", "aero_force_x": "N", "aero_force_y": "N", "aero_force_z": "N", "aero_moment_l": "N m",
    "aero_moment_m": "N m", "aero_moment_n": "N m", "eci_x": "m", "eci_y": "m", "eci_z": "m",
    "eci_velocity_x": "m/s", "eci_velocity_y": "m/s", "eci_velocity_z": "m/s",
}


@dataclass
class FlightEvent:
    name: str
    time_s: float
    altitude_m: float
    kind: str


@dataclass
class FlightResult:
    name: str
    series: dict[str, np.ndarray]
    events: list[FlightEvent]
    summary: dict
    complete: bool
    status: str
    reason: str
    config_text: str = ""
    warnings: list[str] = field(default_factory=list)
    bodies: list = field(default_factory=list)  # FlightResults of the parts it dropped (flight/dropped.py)
