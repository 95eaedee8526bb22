"""Recovery devices: parachutes (Table 4.1) and streamers (eq. 4.70)."""

from __future__ import annotations

import math

from rocketsim_cli.constants import G0_MPS2

# Table 4.1: (d_proj/d_ref range, CD range) of solid textile parachutes
PARACHUTE_SHAPES = {
    "flat_circular": ((0.67, 0.70), (0.75, 0.80)),
    "conical": ((0.70, 0.70), (0.75, 0.90)),
    "biconical": ((0.70, 0.70), (0.75, 0.92)),
    "triconical": ((0.70, 0.70), (0.80, 0.96)),
    "hemispherical": ((0.66, 0.66), (0.62, 0.77)),
    "annular": ((0.94, 0.94), (0.85, 0.95)),
    "cross": ((0.66, 0.72), (0.60, 0.85)),
}


def parachute_cd(shape: str) -> float:
    """Middle of the Table 4.1 range (the thesis's choice: 0.695 hemispherical, 0.775 flat circular)."""
    lo, hi = PARACHUTE_SHAPES[shape][1]
    return 0.5 * (lo + hi)


def streamer_cd(surface_density_g_m2: float, length_m: float) -> float:
    """eq. 4.70 (OpenRocket's fit): 0.034 (rho_s + 25)/105 (l_s + 1)/l_s, on length x width."""
    return 0.034 * (surface_density_g_m2 + 25) / 105 * (length_m + 1) / length_m


def terminal_velocity(mass_kg, drag_area_m2, density_kgm3=1.225, g=G0_MPS2):
    """eq. 5.4."""
    return math.sqrt(2 * mass_kg * g / (density_kgm3 * drag_area_m2))
