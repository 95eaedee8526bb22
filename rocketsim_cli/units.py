"""The only module that touches the units library: "30 cm" -> 0.3 (SI float).

Plain numbers are taken as SI, except angles, which are taken as degrees as in
every rocketry tool, and angular rates, taken as degrees per second; both are returned in radians.
"""

from __future__ import annotations

import functools
import math
import re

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
    "angular_rate": ("1 / [time]", "rad/s"),
    "frequency": ("1 / [time]", "Hz"),
    "dimensionless": ("", ""),
}


MAX_TEXT = 100  # a quantity string longer than this is not a quantity (pint's parser is quadratic in it)
MAX_MAGNITUDE = 1e15  # no quantity of a rocket flight comes near it; beyond it arithmetic overflows
MIN_MAGNITUDE = 1e-30  # nor this small (other than 0); below it squares and products underflow


def _a(word: str) -> str:
    return f"an {word}" if word[:1] in "aeiou" else f"a {word}"


class UnitError(ValueError):
    """A quantity string could not be parsed or has the wrong dimension."""


@functools.lru_cache(maxsize=1)
def registry():
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    ureg.define("mbar_ = millibar")
    return ureg


def to_si(value, dimension: str) -> float:
    """Convert a number or a quantity string to an SI float of the given dimension.

    Numbers pass through (angles: degrees -> radians). Strings are parsed with pint.
    """
    if isinstance(value, bool):
        raise UnitError(f"{_a(dimension)} (number or string with units)")
    if isinstance(value, (int, float)):
        try:
            v = float(value)
        except OverflowError:
            v = math.inf
        if not (abs(v) <= MAX_MAGNITUDE and (v == 0 or abs(v) >= MIN_MAGNITUDE)):
            raise UnitError(f"a finite {dimension} of magnitude between {MIN_MAGNITUDE:g} and {MAX_MAGNITUDE:g}, "
                            "or 0")
        return math.radians(v) if dimension in _DEGREES else v
    if not isinstance(value, str):
        raise UnitError(f"{_a(dimension)} (number or string with units)")
    if len(value) > MAX_TEXT:
        raise UnitError(f"{_a(dimension)} written in at most {MAX_TEXT} characters")
    v = _parse_cached(value.strip(), dimension)
    if not (abs(v) <= MAX_MAGNITUDE and (v == 0 or abs(v) >= MIN_MAGNITUDE)):
        raise UnitError(f"a finite {dimension} of magnitude between {MIN_MAGNITUDE:g} and {MAX_MAGNITUDE:g} in SI "
                        "units, or 0")
    return v


# The units files use most, with their SI factor (and offset, for temperatures): "30 cm" needs no pint, whose
# import and registry cost 0.4 s at every start of the command line. Everything else goes to pint; a test
# checks every entry here against pint.
_COMMON = {
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "km": 1e3, "in": 0.0254, "inch": 0.0254, "ft": 0.3048,
               "mi": 1609.344, "um": 1e-6, "µm": 1e-6},
    "mass": {"kg": 1.0, "g": 1e-3, "mg": 1e-6, "t": 1e3, "lb": 0.45359237, "oz": 0.028349523125},
    "time": {"s": 1.0, "ms": 1e-3, "min": 60.0, "h": 3600.0},
    "speed": {"m/s": 1.0, "km/h": 1 / 3.6, "ft/s": 0.3048, "mph": 0.44704, "kn": 1852 / 3600, "knot": 1852 / 3600},
    "acceleration": {"m/s^2": 1.0, "m/s**2": 1.0},
    "force": {"N": 1.0, "kN": 1e3, "mN": 1e-3, "MN": 1e6, "lbf": 4.4482216152605},
    "impulse": {"N*s": 1.0, "N s": 1.0, "kN*s": 1e3, "N·s": 1.0},
    "pressure": {"Pa": 1.0, "hPa": 100.0, "kPa": 1e3, "MPa": 1e6, "mbar": 100.0, "bar": 1e5, "atm": 101325.0,
                 "psi": 6894.757293168361},
    "temperature": {"K": 1.0, "degC": 1.0, "°C": 1.0, "degF": 5 / 9, "°F": 5 / 9},
    "density": {"kg/m^3": 1.0, "kg/m**3": 1.0, "g/cm^3": 1e3, "g/cm**3": 1e3},
    "area": {"m^2": 1.0, "m**2": 1.0, "cm^2": 1e-4, "cm**2": 1e-4, "mm^2": 1e-6, "mm**2": 1e-6},
    "inertia": {"kg*m^2": 1.0, "kg m^2": 1.0, "kg*m**2": 1.0, "kg m**2": 1.0, "g*cm^2": 1e-7, "g cm^2": 1e-7},
    "angle": {"deg": math.pi / 180, "degree": math.pi / 180, "degrees": math.pi / 180, "°": math.pi / 180,
              "rad": 1.0, "radian": 1.0},
    "frequency": {"Hz": 1.0, "kHz": 1e3, "1/s": 1.0},
    "angular_rate": {"deg/s": math.pi / 180, "rad/s": 1.0, "rpm": math.pi / 30},
}
_DEGREES = ("angle", "angular_rate")  # plain numbers in degrees (per second)
_OFFSET_K = {"degC": 273.15, "°C": 273.15, "degF": 273.15 - 32 * 5 / 9, "°F": 273.15 - 32 * 5 / 9}
_NUMBER_UNIT = re.compile(r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*)")


def split_number_unit(value) -> tuple[float, str]:
    """'4.3 m/s' -> (4.3, 'm/s'); 4.3 -> (4.3, ''); ValueError for anything else. The one place that splits a
    quantity's number from its unit (the dispersion's distributions use it too)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value), ""
    m = _NUMBER_UNIT.fullmatch(str(value).strip())
    if m is None:
        raise ValueError(f"not a number with a unit: {value!r}")
    return float(m[1]), m[2].strip()


def _common(text: str, dimension: str) -> float | None:
    """The SI value of 'number unit' for a unit of _COMMON, else None (pint decides)."""
    try:
        number, unit = split_number_unit(text)
    except ValueError:
        return None
    factor = _COMMON.get(dimension, {}).get(unit)
    if factor is None:
        return None
    return number * factor + _OFFSET_K.get(unit, 0.0)


@functools.lru_cache(maxsize=65536)
def _parse_cached(text: str, dimension: str) -> float:
    """Parsing with pint costs ~0.2 ms; configs and dispersion samples repeat the same strings."""
    try:
        return float(text) if dimension not in _DEGREES else math.radians(float(text))
    except ValueError:
        pass
    fast = _common(text, dimension)
    if fast is not None:
        if not math.isfinite(fast):
            raise UnitError(f"a finite {dimension}")
        return fast
    ureg = registry()
    try:
        q = ureg.Quantity(text)
    except Exception as exc:  # pint raises many types for bad strings
        raise UnitError(f"{_a(dimension)} with a known unit such as {DIMENSIONS[dimension][1] or 'none'}") from exc
    target = DIMENSIONS[dimension][1]
    try:
        if dimension == "angle":
            return float(q.to("radian").magnitude)
        if dimension == "angular_rate":
            return float(q.to("radian / second").magnitude)
        if dimension == "dimensionless":
            return float(q.to("dimensionless").magnitude)
        if dimension == "temperature":
            return float(q.to("kelvin").magnitude)
        return float(q.to(target).magnitude)
    except Exception as exc:
        raise UnitError(f"{_a(dimension)} (convertible to {target})") from exc
