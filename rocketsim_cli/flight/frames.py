"""Frames of the 6-DOF flight, in numpy (vectorised over samples): the Earth models' Earth-fixed positions and
local north/east/down axes, Euler angles, direction-cosine matrices and quaternions.

Conventions: ECEF X to 0 N 0 E, Z to the north pole; body axes x forward, y right, z down; Euler angles yaw psi,
pitch theta, roll phi in the z-y-x order from north/east/down to body; quaternions scalar first, rotating
body axes into the frame they are given in.
"""

from __future__ import annotations

import math

import numpy as np

from rocketsim_cli.constants import R_AUTHALIC_M, WGS84_A_M
from rocketsim_cli.environment.earth import E2, geocentric_radius, geodetic_to_ecef, geodetic_to_enu


def earth_constants(earth: str, latitude_deg: float) -> tuple[float, float]:
    """(a, e^2) the kernel's Earth uses: the ellipsoid, the sphere of its area, or (flat) the radius under the
    site for an inverse-square gravity."""
    if earth == "wgs84":
        return WGS84_A_M, E2
    if earth == "sphere":
        return R_AUTHALIC_M, 0.0
    return geocentric_radius(latitude_deg), 0.0


def earth_fixed(earth: str, lat_deg, lon_deg, h_m, site: tuple[float, float, float]) -> np.ndarray:
    """Earth-fixed position of geodetic (lat, lon, h); on the flat Earth the site's (east, north, up) plane,
    with up the height above the ellipsoid."""
    if earth == "wgs84":
        return geodetic_to_ecef(lat_deg, lon_deg, h_m)
    if earth == "sphere":
        la, lo = np.radians(lat_deg), np.radians(lon_deg)
        r = R_AUTHALIC_M + np.asarray(h_m, float)
        return np.stack([r * np.cos(la) * np.cos(lo), r * np.cos(la) * np.sin(lo), r * np.sin(la)], axis=-1)
    e, n, _ = geodetic_to_enu(lat_deg, lon_deg, site[2], *site)
    return np.stack(np.broadcast_arrays(e, n, np.asarray(h_m, float)), axis=-1)


def ned_axes(earth: str, lat_rad, lon_rad) -> np.ndarray:
    """(..., 3, 3): rows north, east, down in Earth-fixed axes (flat: in the site's east/north/up plane)."""
    lat, lon = np.broadcast_arrays(np.asarray(lat_rad, float), np.asarray(lon_rad, float))
    if earth == "flat":
        return np.broadcast_to(np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]), lat.shape + (3, 3))
    sl, cl, so, co = np.sin(lat), np.cos(lat), np.sin(lon), np.cos(lon)
    z = np.zeros_like(lat)
    return np.stack([np.stack([-sl * co, -sl * so, cl], -1), np.stack([-so, co, z], -1),
                     np.stack([-cl * co, -cl * so, -sl], -1)], -2)


def euler_to_dcm(yaw, pitch, roll) -> np.ndarray:
    """C from north/east/down to body axes (rows: the body axes in NED), z-y-x order."""
    cy, sy, cp, sp, cr, sr = (math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch), math.cos(roll),
                              math.sin(roll))
    return np.array([[cp * cy, cp * sy, -sp],
                     [sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp],
                     [cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp]])


def dcm_to_euler(c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Yaw, pitch, roll [rad] of NED -> body matrices c (..., 3, 3)."""
    return (np.arctan2(c[..., 0, 1], c[..., 0, 0]), -np.arcsin(np.clip(c[..., 0, 2], -1.0, 1.0)),
            np.arctan2(c[..., 1, 2], c[..., 2, 2]))


def dcm_to_quaternion(c: np.ndarray) -> np.ndarray:
    """The unit quaternion (scalar first) of a rotation matrix that turns body vectors into the frame (Shepperd's
    method: the largest of the four squares first)."""
    tr = np.trace(c)
    cands = [tr, c[0, 0], c[1, 1], c[2, 2]]
    i = int(np.argmax(cands))
    if i == 0:
        w = math.sqrt(1.0 + tr) / 2
        q = [w, (c[2, 1] - c[1, 2]) / (4 * w), (c[0, 2] - c[2, 0]) / (4 * w), (c[1, 0] - c[0, 1]) / (4 * w)]
    elif i == 1:
        x = math.sqrt(1.0 + 2 * c[0, 0] - tr) / 2
        q = [(c[2, 1] - c[1, 2]) / (4 * x), x, (c[0, 1] + c[1, 0]) / (4 * x), (c[0, 2] + c[2, 0]) / (4 * x)]
    elif i == 2:
        y = math.sqrt(1.0 + 2 * c[1, 1] - tr) / 2
        q = [(c[0, 2] - c[2, 0]) / (4 * y), (c[0, 1] + c[1, 0]) / (4 * y), y, (c[1, 2] + c[2, 1]) / (4 * y)]
    else:
        z = math.sqrt(1.0 + 2 * c[2, 2] - tr) / 2
        q = [(c[1, 0] - c[0, 1]) / (4 * z), (c[0, 2] + c[2, 0]) / (4 * z), (c[1, 2] + c[2, 1]) / (4 * z), z]
    q = np.array(q)
    return q * (1.0 if q[0] >= 0 else -1.0) / np.linalg.norm(q)


def quaternion_to_dcm(q: np.ndarray) -> np.ndarray:
    """(..., 3, 3) body -> frame matrices of quaternions (..., 4), normalised first."""
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        np.stack([w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z], -1)], -2)


def rotate_z(v: np.ndarray, angle) -> np.ndarray:
    """Vectors (..., 3) turned by +angle about Z (ECEF -> ECI after the Earth turned by angle)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.stack([c * v[..., 0] - s * v[..., 1], s * v[..., 0] + c * v[..., 1], v[..., 2]], -1)
