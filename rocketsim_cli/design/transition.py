"""Connectors, shoulders, reducers and boat tails: hollow conical frusta (App. B, eq. 4.15, 4.35, 4.46, 4.47)."""

from __future__ import annotations

import math


def slant_length(length, r_fore, r_aft):
    return math.hypot(length, r_aft - r_fore)


def shell_mass(length, r_fore, r_aft, thickness, density):
    """eq. B.11: m = rho t pi L_s (r1 + r2)."""
    return density * thickness * math.pi * slant_length(length, r_fore, r_aft) * (r_fore + r_aft)


def cm_from_fore(length, d_fore, d_aft):
    """eq. 4.15 / B.7."""
    return length / 3 * (d_fore + 2 * d_aft) / (d_fore + d_aft)


def inertia_about_fore(mass, length, d_fore, d_aft):
    """eq. 4.35 / B.12: about the fore (smaller-diameter) end."""
    return mass * length**2 / 6 * (d_fore + 3 * d_aft) / (d_fore + d_aft)


def central_inertia(mass, length, d_fore, d_aft):
    x = cm_from_fore(length, d_fore, d_aft)
    return inertia_about_fore(mass, length, d_fore, d_aft) - mass * x * x


def barrowman_cna(d_fore, d_aft, d_ref):
    """eq. 4.46, on the area of d_ref: negative for a reducer or boat tail."""
    return 2.0 * ((d_aft / d_ref) ** 2 - (d_fore / d_ref) ** 2)


def barrowman_cp(length, d_fore, d_aft):
    """eq. 4.47, from the fore end."""
    ratio = d_fore / d_aft
    return length / 3 * (1 + (1 - ratio) / (1 - ratio**2)) if abs(1 - ratio) > 1e-9 else length / 2


def wetted_area(length, d_fore, d_aft):
    return math.pi * (d_fore + d_aft) / 2 * slant_length(length, d_fore / 2, d_aft / 2)
