"""A body beside the core (an external booster, a pod): its normal-force slope and centre of pressure from
Barrowman's nose (eq. 4.42) and fins, on the core's reference area, for the config's `boosters:` cna and cp."""

from __future__ import annotations

from rocketsim_cli.design import fins as finmod
from rocketsim_cli.design.nose import NOSE_CNA, barrowman_cp


def side_body_aerodynamics(nose_shape: str | None, nose_length: float, radius: float, core_radius: float,
                           fin_sets: list[tuple]) -> tuple[float, float]:
    """(CNa on the core's reference area, CP from the body's nose tip [m]). ``fin_sets``: (count, root chord,
    tip chord, span, sweep length, thickness, position of the root's leading edge from the nose tip) each.
    A body with neither a nose nor fins has no normal force: its CP is then taken at its middle by the caller."""
    cna = cp_moment = 0.0
    if nose_shape is not None and nose_length > 0:
        cna_n = NOSE_CNA * (radius / core_radius) ** 2  # eq. 4.42, rescaled to the core's reference area
        cna += cna_n
        cp_moment += cna_n * barrowman_cp(nose_shape, nose_length, radius)
    for count, root, tip, span, sweep, thickness, x_le in fin_sets:
        g4 = finmod.FinGeometry(4, root, tip, span, sweep, thickness)
        cna_f = finmod.barrowman_cna(g4, radius, 2 * core_radius) / 4 * count  # per fin of a planar set
        cna += cna_f
        cp_moment += cna_f * (x_le + finmod.barrowman_cp(g4))
    return cna, (cp_moment / cna if cna else 0.0)
