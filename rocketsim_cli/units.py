"""The only module that touches the units library: "30 cm" -> 0.3 (SI float).

Plain numbers are taken as SI, except angles, which are taken as degrees as in
every rocketry tool; angles are returned in radians.
"""

from __future__ import annotations

import functools
import math

DIMENSIONS = {
    "length": ("[length]", "m"),
    "mass": ("[mass]", "kg"),
    "time": ("[time]", "s"),
    "speed": ("[length] / [time]", "m/s"),
    "acceleration": ("[length] / [time] ** 2", "m/s^2"),
    "force": ("[mass] * [length] / [time] ** 2", "N"),
    "impulse": ("[mass] * [length] / [time]", "N*s"),
    "pressure": ("[mass] / [length] / [time] ** 2", "Pa"),
    "temperature": ("[temperature]", "K"),
    "density": ("[mass] / [length] ** 3", "kg/m^3"),
    "area": ("[length] ** 2", "m^2"),
    "inertia": ("[mass] * [length] ** 2", "kg*m^2"),
    "angle": ("", "rad"),
    "frequency": ("1 / [time]", "Hz"),
    "dimensionless": ("", ""),
}


class UnitError(ValueError):
    """A quantity string could not be parsed or has the wrong dimension."""


@functools.lru_cache(maxsize=1)
def _registry():
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.define("mbar_ = millibar")
    return ureg


def to_si(value, dimension: str) -> float:
    """Convert a number or a quantity string to an SI float of the given dimension.

    Numbers pass through (angles: degrees -> radians). Strings are parsed with pint.
    """
    if isinstance(value, bool):
        raise UnitError(f"a {dimension} (number or string with units)")
    if isinstance(value, (int, float)):
        v = float(value)
        if not math.isfinite(v):
            raise UnitError(f"a finite {dimension}")
        return math.radians(v) if dimension == "angle" else v
    if not isinstance(value, str):
        raise UnitError(f"a {dimension} (number or string with units)")
    return _parse_cached(value.strip(), dimension)


@functools.lru_cache(maxsize=65536)
def _parse_cached(text: str, dimension: str) -> float:
    """Parsing with pint costs ~0.2 ms; configs and dispersion samples repeat the same strings."""
    try:
        return float(text) if dimension != "angle" else math.radians(float(text))
    except ValueError:
        pass
    ureg = _registry()
    try:
        q = ureg.Quantity(text)
    except Exception as exc:  # pint raises many types for bad strings
        raise UnitError(f"a {dimension} with a known unit such as {DIMENSIONS[dimension][1] or 'none'}") from exc
    target = DIMENSIONS[dimension][1]
    try:
        if dimension == "angle":
            return float(q.to("radian").magnitude)
        if dimension == "dimensionless":
            return float(q.to("dimensionless").magnitude)
        if dimension == "temperature":
            return float(q.to("kelvin").magnitude)
        return float(q.to(target).magnitude)
    except Exception as exc:
        raise UnitError(f"a {dimension} (convertible to {target})") from exc
