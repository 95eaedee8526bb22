"""A radiosonde-style sounding: CSV of altitude_m, pressure_pa, temperature_k [, wind_speed_mps, wind_from_deg]."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass

import numpy as np

from rocketsim_cli.errors import EnvironmentModelError


@dataclass(frozen=True)
class Sounding:
    altitude_m: np.ndarray  # above the ellipsoid
    pressure_pa: np.ndarray
    temperature_k: np.ndarray
    wind_speed_mps: np.ndarray | None
    wind_from_deg: np.ndarray | None


def parse_sounding(text: str, source: str = "sounding.csv") -> Sounding:
    rows = [r for r in csv.reader(io.StringIO(text)) if r and not r[0].lstrip().startswith("#")]
    if len(rows) < 3:
        raise EnvironmentModelError(f"{source}: expected a header and at least two rows")
    header = [h.strip().lower() for h in rows[0]]
    need = ["altitude_m", "pressure_pa", "temperature_k"]
    for n in need:
        if n not in header:
            raise EnvironmentModelError(f"{source}: missing column {n!r} (columns: {', '.join(header)})")
    try:
        data = np.array([[float(x) for x in r] for r in rows[1:]])
    except ValueError as exc:
        raise EnvironmentModelError(f"{source}: {exc}") from None
    col = {h: data[:, i] for i, h in enumerate(header)}
    z = col["altitude_m"]
    if np.any(np.diff(z) <= 0):
        raise EnvironmentModelError(f"{source}: altitude_m must increase")
    return Sounding(z, col["pressure_pa"], col["temperature_k"], col.get("wind_speed_mps"), col.get("wind_from_deg"))
