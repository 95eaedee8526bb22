"""Nose cones: profiles (eq. 4.12, 4.13, App. A), CM (4.10, 4.11), inertia (4.32, 4.33), Barrowman CP (4.42-4.45).

Profiles r(xi) use xi, the distance from the tip (the thesis writes x from the base: xi = L - x).
"""

from __future__ import annotations

import math

import numpy as np

N_PROFILE = 2001


def radius(shape: str, xi, length: float, base_radius: float):
    """Nose radius at distance xi from the tip [m]."""
    xi = np.clip(np.asarray(xi, float), 0.0, length)
    L, R = length, base_radius
    if shape == "conical":
        return R * xi / L
    if shape == "ogive":  # eq. 4.13 with x = L - xi (tangent ogive, App. A)
        d = 2 * R
        k = L * L / d - d / 4
        rho = L * L / d + d / 4
        x = L - xi
        return np.sqrt(np.clip(rho * rho - x * x, 0, None)) - k
    if shape == "parabolic":  # eq. 4.12
        x = L - xi
        return R * (1 - x * x / (L * L))
    if shape == "elliptical":
        return R * np.sqrt(np.clip(xi * (2 * L - xi), 0, None)) / L
    if shape in ("haack", "von_karman"):
        c = 1.0 / 3.0 if shape == "haack" else 0.0
        theta = np.arccos(np.clip(1 - 2 * xi / L, -1, 1))
        return R / math.sqrt(math.pi) * np.sqrt(np.clip(theta - np.sin(2 * theta) / 2 + c * np.sin(theta) ** 3, 0,
                                                        None))
    raise ValueError(f"unknown nose shape {shape!r}")


def volume(shape, length, base_radius):
    xi = np.linspace(0, length, N_PROFILE)
    return float(np.trapezoid(math.pi * radius(shape, xi, length, base_radius) ** 2, xi))


def solid_properties(shape, length, base_radius, mass):
    """CM from the tip and inertia about the CM of a solid homogeneous nose (eq. 4.11, 4.33)."""
    xi = np.linspace(0, length, N_PROFILE)
    r = radius(shape, xi, length, base_radius)
    dv = math.pi * r * r
    v = np.trapezoid(dv, xi)
    xc = np.trapezoid(xi * dv, xi) / v  # eq. 4.11 (from the tip)
    rho = mass / v
    inertia = rho * np.trapezoid((r * r / 4 + (xi - xc) ** 2) * dv, xi)  # eq. 4.33 about the CM
    return float(xc), float(inertia), float(v)


def shell_properties(shape, length, base_radius, thickness, mass=None, density=None):
    """A hollow nose of wall ``thickness`` (normal to the surface): mass, CM from the tip and inertia about the
    CM, from annular slices (eq. 4.11, 4.33 with the inner profile taken out). A thick wall near a slender tip
    holds much less material than surface area times thickness."""
    xi = np.linspace(0, length, N_PROFILE)
    r = radius(shape, xi, length, base_radius)
    ri = np.maximum(r - thickness * np.sqrt(1 + np.gradient(r, xi) ** 2), 0.0)
    dv = math.pi * (r * r - ri * ri)
    vol = np.trapezoid(dv, xi)
    if mass is None:
        mass = density * vol
    xc = np.trapezoid(xi * dv, xi) / vol
    inertia = mass / vol * np.trapezoid(((r * r + ri * ri) / 4 + (xi - xc) ** 2) * dv, xi)
    return float(mass), float(xc), float(inertia)


def wetted_area(shape, length, base_radius):
    xi = np.linspace(0, length, N_PROFILE)
    r = radius(shape, xi, length, base_radius)
    return float(np.trapezoid(2 * math.pi * r * np.sqrt(1 + np.gradient(r, xi) ** 2), xi))


def cone_inertia_about_tip(mass, base_radius, length):
    """eq. 4.32."""
    return 0.6 * mass * (base_radius**2 / 4 + length**2)


def barrowman_cp(shape, length, base_radius):
    """CP from the tip: eq. 4.43-4.45 for cone, ogive and paraboloid; slender-body theory L - V/A_base otherwise."""
    if shape == "conical":
        return 2 * length / 3  # eq. 4.43
    if shape == "ogive":
        return 0.466 * length  # eq. 4.45
    if shape == "parabolic":
        return length / 2  # eq. 4.44
    return length - volume(shape, length, base_radius) / (math.pi * base_radius**2)


NOSE_CNA = 2.0  # eq. 4.42, on the nose base area


def half_angle_deg(length, base_radius):
    """Half-vertex angle of the equivalent cone [deg] (eq. 4.52, 4.65)."""
    return math.degrees(math.atan(base_radius / length))
