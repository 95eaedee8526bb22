"""The Earth: gravity (eq. 3.34), rotation in the local ENU frame (eq. 3.29), WGS-84 geodesy."""

from __future__ import annotations

import math

import numpy as np

from rocketsim_cli.constants import OMEGA_EARTH_RAD_S, WGS84_A_M, WGS84_F

E2 = WGS84_F * (2 - WGS84_F)


def geocentric_radius(latitude_deg: float) -> float:
    """Distance from the Earth's centre to the ellipsoid at a geodetic latitude [m] (R0 of eq. 3.34)."""
    phi = math.radians(latitude_deg)
    a = WGS84_A_M
    b = a * (1 - WGS84_F)
    c, s = math.cos(phi), math.sin(phi)
    return math.sqrt(((a * a * c) ** 2 + (b * b * s) ** 2) / ((a * c) ** 2 + (b * s) ** 2))


def rotation_vector_enu(latitude_deg: float) -> np.ndarray:
    """Earth's angular velocity in the local East-North-Up frame [rad/s]."""
    phi = math.radians(latitude_deg)
    return np.array([0.0, OMEGA_EARTH_RAD_S * math.cos(phi), OMEGA_EARTH_RAD_S * math.sin(phi)])


def geodetic_to_ecef(lat_deg, lon_deg, h_m):
    lat, lon = np.radians(lat_deg), np.radians(lon_deg)
    n = WGS84_A_M / np.sqrt(1 - E2 * np.sin(lat) ** 2)
    return np.stack([(n + h_m) * np.cos(lat) * np.cos(lon), (n + h_m) * np.cos(lat) * np.sin(lon),
                     (n * (1 - E2) + h_m) * np.sin(lat)], axis=-1)


def ecef_to_geodetic(xyz):
    """Iterative inverse (converges to < 1e-9 m in a few steps for near-surface points)."""
    x, y, z = xyz[..., 0], xyz[..., 1], xyz[..., 2]
    lon = np.arctan2(y, x)
    p = np.hypot(x, y)
    lat = np.arctan2(z, p * (1 - E2))
    h = np.zeros_like(p)
    for _ in range(8):
        n = WGS84_A_M / np.sqrt(1 - E2 * np.sin(lat) ** 2)
        h = p / np.cos(lat) - n
        lat = np.arctan2(z, p * (1 - E2 * n / (n + h)))
    return np.degrees(lat), np.degrees(lon), h


def enu_to_geodetic(east, north, up, lat0_deg, lon0_deg, h0_m):
    """Local ENU coordinates about a site -> latitude, longitude [deg] and ellipsoidal height [m]."""
    lat0, lon0 = math.radians(lat0_deg), math.radians(lon0_deg)
    sl, cl, so, co = math.sin(lat0), math.cos(lat0), math.sin(lon0), math.cos(lon0)
    e, n, u = (np.asarray(v, float) for v in (east, north, up))
    dx = -so * e - sl * co * n + cl * co * u
    dy = co * e - sl * so * n + cl * so * u
    dz = cl * n + sl * u
    origin = geodetic_to_ecef(lat0_deg, lon0_deg, h0_m)
    return ecef_to_geodetic(np.stack([origin[0] + dx, origin[1] + dy, origin[2] + dz], axis=-1))


def geodetic_to_enu(lat_deg, lon_deg, h_m, lat0_deg, lon0_deg, h0_m):
    lat0, lon0 = math.radians(lat0_deg), math.radians(lon0_deg)
    sl, cl, so, co = math.sin(lat0), math.cos(lat0), math.sin(lon0), math.cos(lon0)
    d = geodetic_to_ecef(lat_deg, lon_deg, h_m) - geodetic_to_ecef(lat0_deg, lon0_deg, h0_m)
    e = -so * d[..., 0] + co * d[..., 1]
    n = -sl * co * d[..., 0] - sl * so * d[..., 1] + cl * d[..., 2]
    u = cl * co * d[..., 0] + cl * so * d[..., 1] + sl * d[..., 2]
    return e, n, u
