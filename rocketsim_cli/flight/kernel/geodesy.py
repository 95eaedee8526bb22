"""The 6-DOF Earth inside the kernel: geodetic coordinates of an Earth-fixed point, the local north/east/down
axes, and gravitation (point mass or with the J2 zonal term), for a flat, spherical or WGS-84 Earth.

Frames: ECEF (Earth-centred, Earth-fixed: X to 0 N 0 E, Z to the north pole) and ECI, which coincides with ECEF
at the flight's start time and does not rotate. Everything is in metres, radians and seconds.
"""

import math

from rocketsim_cli.flight.kernel.jit import njit_inline
from rocketsim_cli.flight.kernel.layout import EARTH_FLAT, EARTH_SPHERE, GRAV_CONSTANT, GRAV_J2
from rocketsim_cli.constants import G0_MPS2


@njit_inline
def _heikkinen(a, e2, p, z):
    """(z + e'^2 z0, h): the numerator of tan(latitude) over p, and the height (Heikkinen 1982, as Zhu 1994)."""
    b = a * math.sqrt(1.0 - e2)
    ep2 = e2 / (1.0 - e2)
    f = 54.0 * b * b * z * z
    g = p * p + (1.0 - e2) * z * z - e2 * (a * a - b * b)
    c = e2 * e2 * f * p * p / (g * g * g)
    s = (1.0 + c + math.sqrt(c * c + 2.0 * c)) ** (1.0 / 3.0)
    k = s + 1.0 + 1.0 / s
    pp = f / (3.0 * k * k * g * g)
    q = math.sqrt(1.0 + 2.0 * e2 * e2 * pp)
    r0 = -pp * e2 * p / (1.0 + q) + math.sqrt(max(0.5 * a * a * (1.0 + 1.0 / q) - pp * (1.0 - e2) * z * z / (q * (1.0 + q))
                                                  - 0.5 * pp * p * p, 0.0))
    u = math.sqrt((p - e2 * r0) ** 2 + z * z)
    v = math.sqrt((p - e2 * r0) ** 2 + (1.0 - e2) * z * z)
    z0 = b * b * z / (a * v)
    return z + ep2 * z0, u * (1.0 - b * b / (a * v))


@njit_inline
def geodetic(earth, a, e2, x, y, z):
    """(latitude, longitude, height) of the Earth-fixed point (x, y, z).

    WGS-84: Heikkinen's closed form (1982; as given by Zhu 1994), exact to well under a millimetre at the
    heights rockets fly. Sphere: geocentric latitude and the height above the radius a. Flat: the point is in
    the site's east/north/up plane, (x, y, z) = (east, north, up): the latitude and longitude are 0 and the
    height is z (the flight's outputs place it on the map)."""
    if earth == EARTH_FLAT:
        return 0.0, 0.0, z
    p = math.sqrt(x * x + y * y)
    lon = math.atan2(y, x)
    if earth == EARTH_SPHERE:
        r = math.sqrt(p * p + z * z)
        return math.atan2(z, p), lon, r - a
    tz, h = _heikkinen(a, e2, p, z)
    return math.atan2(tz, p), lon, h


@njit_inline
def height_and_axes(earth, a, e2, x, y, z):
    """The geodetic height of (x, y, z) and the local north, east and down unit vectors there (as ned_axes of
    geodetic's latitude and longitude, from the same ratios without their angles: the right-hand side's form)."""
    if earth == EARTH_FLAT:
        return z, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0
    p = math.sqrt(x * x + y * y)
    co, so = (x / p, y / p) if p > 0.0 else (1.0, 0.0)
    if earth == EARTH_SPHERE:
        r = math.sqrt(p * p + z * z)
        sl, cl, h = z / r, p / r, r - a
    else:
        tz, h = _heikkinen(a, e2, p, z)
        d = math.sqrt(tz * tz + p * p)
        sl, cl = tz / d, p / d
    return (h, -sl * co, -sl * so, cl,
            -so, co, 0.0,
            -cl * co, -cl * so, -sl)


@njit_inline
def ned_axes(earth, lat, lon):
    """North, east and down unit vectors at (lat, lon) in Earth-fixed axes (flat: the site's ENU plane)."""
    if earth == EARTH_FLAT:
        return 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0
    sl, cl = math.sin(lat), math.cos(lat)
    so, co = math.sin(lon), math.cos(lon)
    return (-sl * co, -sl * so, cl,
            -so, co, 0.0,
            -cl * co, -cl * so, -sl)


@njit_inline
def gravitation(model, earth, mu, a, j2, x, y, z, h, dx, dy, dz):
    """Gravitational acceleration at (x, y, z) (ECI or ECEF: the field is symmetric about the polar axis).

    Constant: g0 along the local down (dx, dy, dz: the ellipsoid's normal, as a plumb line would hang without
    the Earth's rotation to deflect it); inverse square: -mu r / |r|^3 (eq. 3.34 in vector form; on a flat Earth
    mu / (a + h)^2 down); J2: the point mass plus the oblateness term of the second zonal harmonic."""
    if earth == EARTH_FLAT:
        g = G0_MPS2 if model == GRAV_CONSTANT else mu / ((a + h) * (a + h))
        return 0.0, 0.0, -g
    if model == GRAV_CONSTANT:
        return G0_MPS2 * dx, G0_MPS2 * dy, G0_MPS2 * dz
    r2 = x * x + y * y + z * z
    r = math.sqrt(r2)
    k = mu / (r2 * r)
    if model == GRAV_J2:
        s = 1.5 * j2 * a * a / r2
        zz = z * z / r2
        kxy = k * (1.0 + s * (1.0 - 5.0 * zz))
        return -kxy * x, -kxy * y, -k * (1.0 + s * (3.0 - 5.0 * zz)) * z
    return -k * x, -k * y, -k * z
