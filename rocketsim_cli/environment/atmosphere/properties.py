"""Quantities derived from temperature and pressure (thesis eq. 3.3, 4.60, 4.63)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.constants import GAMMA_AIR, R_AIR_J_KGK, SUTHERLAND_C1, SUTHERLAND_S_K


def density(pressure_pa, temperature_k):
    """Ideal gas, eq. 3.3: rho = p / (R T)."""
    return np.asarray(pressure_pa) / (R_AIR_J_KGK * np.asarray(temperature_k))


def speed_of_sound(temperature_k):
    """eq. 4.63: a = sqrt(gamma R T)."""
    return np.sqrt(GAMMA_AIR * R_AIR_J_KGK * np.asarray(temperature_k))


def sutherland_viscosity(temperature_k):
    """eq. 4.60: mu = 1.458e-6 T^1.5 / (T + 110.4) [Pa s]."""
    t = np.asarray(temperature_k, dtype=float)
    return SUTHERLAND_C1 * t**1.5 / (t + SUTHERLAND_S_K)
