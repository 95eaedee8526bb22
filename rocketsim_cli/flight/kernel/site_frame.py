"""The 6-DOF states on the launch site's axes, the form every flight's outputs and summaries take: east, north
and the geodetic height above the site, and the velocity relative to the Earth on the local east/north/up axes
where the rocket is, with its latitude, longitude and height above the ellipsoid."""

import numpy as np

from rocketsim_cli.flight.kernel.geodesy import geodetic, ned_axes
from rocketsim_cli.flight.kernel.jit import njit
from rocketsim_cli.flight.kernel.layout import (
    JRX, JRY, JRZ, JVX, JVY, JVZ, FL_EARTH, PR_A_EARTH, PR_E2, PR_GROUND_H, PR_ORIGIN_X, PR_ORIGIN_Y, PR_ORIGIN_Z,
    PR_SITE_EX, PR_SITE_EY, PR_SITE_EZ, PR_SITE_NX, PR_SITE_NY, PR_SITE_NZ, PR_SITE_X, PR_SITE_Y, PR_SITE_Z,
)

NSITE = 9  # east, north, up, v_east, v_north, v_up, latitude [rad], longitude [rad], height [m]


@njit
def site_states(p, fl, y):
    """The rows of y (Earth-fixed 6-DOF states) as (NSITE) values each."""
    n = y.shape[0]
    out = np.empty((n, NSITE))
    earth = fl[FL_EARTH]
    for i in range(n):
        rx, ry, rz = p[PR_ORIGIN_X] + y[i, JRX], p[PR_ORIGIN_Y] + y[i, JRY], p[PR_ORIGIN_Z] + y[i, JRZ]
        lat, lon, h = geodetic(earth, p[PR_A_EARTH], p[PR_E2], rx, ry, rz)
        nx, ny, nz, ex, ey, ez, dx, dy, dz = ned_axes(earth, lat, lon)
        sx, sy, sz = rx - p[PR_SITE_X], ry - p[PR_SITE_Y], rz - p[PR_SITE_Z]
        vx, vy, vz = y[i, JVX], y[i, JVY], y[i, JVZ]
        out[i, 0] = sx * p[PR_SITE_EX] + sy * p[PR_SITE_EY] + sz * p[PR_SITE_EZ]
        out[i, 1] = sx * p[PR_SITE_NX] + sy * p[PR_SITE_NY] + sz * p[PR_SITE_NZ]
        out[i, 2] = h - p[PR_GROUND_H]
        out[i, 3] = vx * ex + vy * ey + vz * ez
        out[i, 4] = vx * nx + vy * ny + vz * nz
        out[i, 5] = -(vx * dx + vy * dy + vz * dz)
        out[i, 6] = lat
        out[i, 7] = lon
        out[i, 8] = h
    return out
