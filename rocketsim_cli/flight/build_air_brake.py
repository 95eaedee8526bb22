"""Config -> the kernel's air brake: its CD on the drag tables' Mach grid against a uniform deployment grid, its
schedule and its parameters (flight/kernel/air_brake.py flies them)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.design import drag as dragmod
from rocketsim_cli.errors import DesignError
from rocketsim_cli.flight.kernel import layout as L

DEPLOYMENT_LEVELS = 41  # the kernel's deployment grid: steps of 0.025 (a table at 0, 0.1, 0.25, 0.5 ... is exact)
WHERE = "rocket.air_brakes"


def _points(brakes) -> np.ndarray:
    """The (deployment, mach, cd) rows of the inline table or the CSV file."""
    if brakes.cd is not None:
        return np.array(brakes.cd, float)
    from rocketsim_cli.flight.build_rocket import _drag_rows

    _, data = _drag_rows(brakes, WHERE)
    rows = np.array([r[:3] for r in data if len(r) >= 3], float) if data else np.zeros((0, 3))
    if len(rows) != len(data) or len(rows) == 0:
        raise DesignError(f"{brakes.file}: expected three numeric columns deployment, mach, cd on every row"
                          ).at(f"{WHERE}.file")
    if not np.any(rows[:, 0] == 0.0):
        raise DesignError(f"{brakes.file}: expected rows at deployment 0 (the closed brake's CD: 0 for a brake that "
                          f"adds none), found deployments from {rows[:, 0].min():g}").at(f"{WHERE}.file")
    bad = (rows[:, 0] < 0) | (rows[:, 1] < 0) | (rows[:, 2] < 0)
    if bad.any():
        r = rows[int(np.flatnonzero(bad)[0])]
        raise DesignError(f"{brakes.file}: expected deployments, Mach numbers and CDs >= 0, found "
                          f"{r[0]:g}, {r[1]:g}, {r[2]:g}").at(f"{WHERE}.file")
    return rows


def brake_table(brakes, aref_m2: float) -> np.ndarray:
    """(DEPLOYMENT_LEVELS, len(MACH_GRID)): the brake's CD on the rocket's reference area: for each deployment
    given, its CD against Mach (linear, held beyond the ends), then linear between the deployments (held below
    the lowest and above the highest). Rows beyond deployment 1 are allowed (RocketPy's tables have them) and not
    reached: the brake opens to 1."""
    rows = _points(brakes)
    scale = (brakes.reference_area / aref_m2) if brakes.reference_area is not None else 1.0
    levels = np.unique(rows[:, 0])
    curves = []
    for d in levels:
        r = rows[rows[:, 0] == d]
        r = r[np.argsort(r[:, 1])]
        curves.append(np.interp(dragmod.MACH_GRID, r[:, 1], r[:, 2]))
    curves = np.array(curves)  # (len(levels), nmach)
    grid = np.linspace(0.0, 1.0, DEPLOYMENT_LEVELS)
    table = np.empty((DEPLOYMENT_LEVELS, len(dragmod.MACH_GRID)))
    for j in range(curves.shape[1]):
        table[:, j] = np.interp(grid, levels, curves[:, j])
    return np.ascontiguousarray(table * scale)


def air_brake_arrays(cfg, asm, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The kernel's brake table and schedule; the brake's parameters into p (none: mode BRK_NONE)."""
    brakes = cfg.rocket.air_brakes if cfg.rocket is not None else None
    if brakes is None:
        p[L.PR_BRK_MODE] = L.BRK_NONE
        return np.zeros((1, 1)), np.zeros((1, 2))
    aref = asm.configurations[-1].reference_area
    table = brake_table(brakes, aref)
    dt = 1.0 / brakes.sampling_rate
    p[L.PR_BRK_DT] = dt
    p[L.PR_BRK_OVERRIDE] = 1.0 if brakes.override_rocket_drag else 0.0
    p[L.PR_BRK_STEP] = dt / brakes.travel_time if brakes.travel_time > 0 else 0.0
    if brakes.controller is not None:
        p[L.PR_BRK_MODE] = L.BRK_PYTHON
        p[L.PR_BRK_T0] = asm.last_burnout_s  # the user's function runs from the last burnout
        sched = np.zeros((1, 2))
    elif brakes.target_apogee is not None:
        p[L.PR_BRK_MODE] = L.BRK_APOGEE
        p[L.PR_BRK_TARGET] = brakes.target_apogee
        p[L.PR_BRK_T0] = asm.last_burnout_s  # the controller runs in the coast
        sched = np.zeros((1, 2))
    else:
        p[L.PR_BRK_MODE] = L.BRK_TIME if brakes.by == "time" else L.BRK_ALTITUDE
        p[L.PR_BRK_T0] = 0.0
        sched = np.ascontiguousarray(np.array(brakes.schedule, float))
    return table, sched


def initial_deployment(cfg, t0: float) -> float:
    """The deployment at lift-off: a schedule's value there (time t0, or the nose's height above the ground);
    the controller starts closed."""
    brakes = cfg.rocket.air_brakes if cfg.rocket is not None else None
    if brakes is None or brakes.schedule is None:
        return 0.0
    x = t0 if brakes.by == "time" else (cfg.site.nose_height or 0.0)
    rows = np.array(brakes.schedule, float)
    return float(np.interp(x, rows[:, 0], rows[:, 1]))


def air_brake_controller(cfg):
    """The user's controller function, or None."""
    brakes = cfg.rocket.air_brakes if cfg.rocket is not None else None
    if brakes is None or brakes.controller is None:
        return None
    from rocketsim_cli.flight.controller import load_controller

    return load_controller(brakes.controller)


def air_brake_warnings(cfg, model_brake_table: np.ndarray) -> list[str]:
    """An override table whose CD with the brake closed is nearly 0: the rocket would fly without drag."""
    brakes = cfg.rocket.air_brakes if cfg.rocket is not None else None
    if brakes is None or not brakes.override_rocket_drag:
        return []
    closed = float(np.max(model_brake_table[0]))
    if closed < 0.05:
        return [f"rocket.air_brakes: with override_rocket_drag the table is the rocket's whole CD, and closed it is "
                f"{closed:.3g} or less: the rocket flies nearly without drag until the brake opens (a table of the "
                "brake's own CD, 0 when closed, wants override_rocket_drag: false)"]
    return []
