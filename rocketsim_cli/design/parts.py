"""Mass properties of parts and their combination (thesis eq. 4.9, 4.30, 4.31)."""

from __future__ import annotations



def combine(masses, cms, inertias):
    """Total mass, CM (eq. 4.9) and inertia about that CM (eq. 4.30, 4.31). Arrays broadcast (time tables)."""
    m = sum(masses)
    xcm = sum(mi * xi for mi, xi in zip(masses, cms)) / m
    inertia = sum(ii + mi * (xi - xcm) ** 2 for mi, xi, ii in zip(masses, cms, inertias))
    return m, xcm, inertia


def ring_inertia(mass: float, radius: float) -> float:
    """Extra transverse inertia of n >= 3 equal masses spread evenly on a ring of radius r: m_total r^2 / 2."""
    return 0.5 * mass * radius**2
