"""Wind vector profiles against height above ground: constant, boundary layer + upper wind, tables, veer.

Directions are azimuths from north, clockwise; internally the 'to' direction (downwind, thesis Table 6.7).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def components(speed, to_direction_rad):
    """(east, north) of a wind of ``speed`` blowing towards ``to_direction``."""
    return speed * np.sin(to_direction_rad), speed * np.cos(to_direction_rad)


@dataclass(frozen=True)
class Veer:
    """Direction turning linearly with height from the ground direction to ``to_direction`` at ``height_m``."""

    to_direction_rad: float
    height_m: float

    def direction(self, z_m, ground_to_rad):
        d = (self.to_direction_rad - ground_to_rad + np.pi) % (2 * np.pi) - np.pi  # shortest turn
        frac = np.clip(np.asarray(z_m, float) / self.height_m, 0.0, 1.0)
        return ground_to_rad + d * frac


@dataclass(frozen=True)
class WindProfile:
    """speed(z) along a direction(z), optionally blended above ``constant_to`` into an upper profile."""

    speed_fn: object  # callable z -> speed
    to_direction_rad: float
    veer: Veer | None = None
    top_m: float = np.inf  # above: the speed is held at speed_fn(top)
    constant_to_m: float = np.inf
    blend_height_m: float = 2000.0
    upper_fn: object | None = None  # callable z -> (east, north)

    def vector(self, z_m):
        z = np.atleast_1d(np.asarray(z_m, float))
        speed = np.asarray(self.speed_fn(np.minimum(z, self.top_m)), float)
        if self.veer is not None:
            e, n = components(speed, self.veer.direction(z, self.to_direction_rad))
        else:
            e, n = speed * np.sin(self.to_direction_rad), speed * np.cos(self.to_direction_rad)
        if self.upper_fn is not None and np.isfinite(self.constant_to_m):
            w = np.exp(-np.clip(z - self.constant_to_m, 0.0, None) / self.blend_height_m)
            ue, un = self.upper_fn(z)
            e = w * e + (1 - w) * ue  # section 5.4: vector sum, ABL fading, upper growing
            n = w * n + (1 - w) * un
        return e, n


def constant_speed(value):
    return lambda z: np.full_like(np.asarray(z, float), value)


def table_vector(heights_m, speeds_mps, from_deg):
    """Interpolate a tabulated wind by components (no wrap-around jumps)."""
    h = np.asarray(heights_m, float)
    to = np.radians(np.asarray(from_deg, float) + 180.0)
    e, n = components(np.asarray(speeds_mps, float), to)

    def fn(z):
        z = np.asarray(z, float)
        return np.interp(z, h, e), np.interp(z, h, n)

    return fn
