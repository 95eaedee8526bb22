"""Config -> rocket assembly with drag tables. With build_environment and build, the only modules that import
both config and physics."""

from __future__ import annotations

import csv

import numpy as np

from rocketsim_cli.design import drag as dragmod
from rocketsim_cli.design.assembly import Assembly, assemble
from rocketsim_cli.errors import DesignError
from rocketsim_cli.propulsion.library import MotorLibrary
from rocketsim_cli.propulsion.resolve import resolve_motor


def motor_library(cfg, extra: list[str] | None = None) -> MotorLibrary:
    return MotorLibrary(list(cfg.motors) + list(extra or []))


def _drag_points(drag):
    if drag.points is not None:
        pts = sorted(drag.points)
    else:
        try:
            with open(drag.file, newline="") as fh:
                rows = [r for r in csv.reader(fh) if r and not r[0].startswith("#")]
        except OSError as exc:
            raise DesignError(f"cannot read the drag table {drag.file}: {exc}") from None
        start = 0 if _is_num(rows[0][0]) else 1
        try:
            pts = sorted((float(r[0]), float(r[1])) for r in rows[start:])
        except (ValueError, IndexError):
            raise DesignError(f"{drag.file}: expected two numeric columns mach, cd") from None
    m = np.array([p[0] for p in pts])
    cd = np.array([p[1] for p in pts])
    if len(m) < 1 or np.any(cd <= 0):
        raise DesignError("a drag table needs positive CD values")
    return m, cd


def _is_num(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def build_assembly(cfg, library: MotorLibrary | None = None) -> Assembly:
    library = library or motor_library(cfg)
    rocket = cfg.rocket
    motor_labels = {}

    def resolve(ref):
        label, data, tables = resolve_motor(ref, library)
        motor_labels[label] = data
        return label, tables

    asm = assemble(rocket, resolve, rocket.drag.transition_reynolds,
                   {"friction_length": rocket.drag.friction_length, "nose_pressure": rocket.drag.nose_pressure})
    drag = rocket.drag
    shape = (len(dragmod.MACH_GRID), len(dragmod.LOG10_RE_GRID))
    for conf in asm.configurations:
        if drag.model == "buildup":
            table = dragmod.cd_table(conf.drag_model)
        elif drag.model == "constant":
            table = np.full(shape, drag.value)
        else:
            m, cd = _drag_points(drag)
            table = np.repeat(np.interp(dragmod.MACH_GRID, m, cd)[:, None], shape[1], axis=1)
        conf.cd_table = table * drag.scale
        if drag.model != "buildup":
            conf.induced_factor = 0.0
    asm.motor_data = motor_labels
    return asm
