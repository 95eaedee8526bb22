"""Config -> the kernel's condition programs: each device's tree (config/conditions.py) in postfix rows
(flight/kernel/conditions.py evaluates them)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.config.conditions import QUANTITIES
from rocketsim_cli.flight.kernel import layout as L

QUANTITY_INDEX = {name: i for i, name in enumerate(QUANTITIES)}  # the order of layout.Q_*
assert QUANTITY_INDEX["north"] == L.Q_NORTH and QUANTITY_INDEX["dynamic_pressure"] == L.Q_DYNQ
MAX_DEPTH = 60  # the kernel's stack holds 64 margins


def _rows(node, out: list, depth: int = 1) -> int:
    """Appends the node's postfix rows; returns the stack depth it needs."""
    kind = node[0]
    if kind == "cmp":
        _, q, op, v = node
        out.append((L.OP_ABOVE if op == ">" else L.OP_BELOW, QUANTITY_INDEX[q], v))
        return depth
    if kind == "not":
        need = _rows(node[1], out, depth)
        out.append((L.OP_NOT, 0, 0.0))
        return need
    need = max(_rows(node[1], out, depth), _rows(node[2], out, depth + 1))
    out.append(({"and": L.OP_AND, "or": L.OP_OR}[kind], 0, 0.0))
    return need


def condition_program(conditions: list) -> tuple[np.ndarray, list[int]]:
    """One program array for the devices' conditions (None for a device without one) and each one's start row."""
    rows, starts = [], []
    for node in conditions:
        starts.append(len(rows))
        if node is None:
            continue
        part = []
        depth = _rows(node, part)
        if depth > MAX_DEPTH:
            raise ValueError(f"a condition nested {depth} deep: at most {MAX_DEPTH}")
        rows += part + [(L.OP_END, 0, 0.0)]
    if not rows:
        return np.zeros((1, 3)), starts
    return np.ascontiguousarray(np.array(rows, float)), starts


def conditions_at_liftoff(cfg, t0: float, env) -> None:
    """A condition that already holds at lift-off would open its device on the pad: refused, with the values."""
    import math

    from rocketsim_cli.config.conditions import holds
    from rocketsim_cli.errors import DesignError

    z0 = cfg.site.nose_height or 0.0
    we = float(np.interp(z0, env.height_m, env.wind_east_mps))
    wn = float(np.interp(z0, env.height_m, env.wind_north_mps))
    air = math.hypot(we, wn)
    rho = float(np.interp(z0, env.height_m, env.density_kgm3))
    sound = float(np.interp(z0, env.height_m, env.sound_speed_mps))
    values = {"time": t0, "altitude": z0, "vertical_speed": 0.0, "speed": 0.0, "air_speed": air,
              "mach": air / sound, "dynamic_pressure": 0.5 * rho * air * air, "east": 0.0, "north": 0.0}
    for i, dev in enumerate(cfg.rocket.recovery):
        node = dev.deploy.condition()
        if node is not None and holds(node, values):
            raise DesignError(f"{dev.name}: its condition {dev.deploy.when!r} already holds at lift-off (time "
                              f"{t0:.3f} s, altitude {z0:g} m, at rest): it would open on the pad; say what must "
                              "have happened first, e.g. 'vertical_speed < 0 and ...'").at(
                f"rocket.recovery[{i}].deploy.when")
