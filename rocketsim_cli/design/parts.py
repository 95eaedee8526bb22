"""Mass properties of parts and their combination (thesis eq. 4.9, 4.30, 4.31)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MassPart:
    """A part's mass [kg], CM from the nose tip [m] and transverse inertia about its own CM [kg m^2]."""

    name: str
    mass: float
    cm: float
    inertia: float

    def shifted(self, dx: float) -> "MassPart":
        return MassPart(self.name, self.mass, self.cm + dx, self.inertia)


def combine(masses, cms, inertias):
    """Total mass, CM (eq. 4.9) and inertia about that CM (eq. 4.30, 4.31). Arrays broadcast (time tables)."""
    m = sum(masses)
    xcm = sum(mi * xi for mi, xi in zip(masses, cms)) / m
    inertia = sum(ii + mi * (xi - xcm) ** 2 for mi, xi, ii in zip(masses, cms, inertias))
    return m, xcm, inertia


def combine_parts(parts: list[MassPart], name: str = "total") -> MassPart:
    m, x, i = combine([p.mass for p in parts], [p.cm for p in parts], [p.inertia for p in parts])
    return MassPart(name, float(m), float(x), float(i))


def ring_inertia(mass: float, radius: float) -> float:
    """Extra transverse inertia of n >= 3 equal masses spread evenly on a ring of radius r: m_total r^2 / 2."""
    return 0.5 * mass * radius**2


def trapz(y, x):
    return float(np.trapezoid(y, x))
