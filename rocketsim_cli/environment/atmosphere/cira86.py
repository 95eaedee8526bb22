"""CIRA-86 zonal-mean tables in height coordinates (the corrected ASCII `twp.lsn` / `twp.dat`).

No copy of the data can be shipped (see rocketsim_cli/data/atmospheres/README.md); a user points `cira86_dir` at the folder
holding the official file. Format: 12 monthly blocks of 92 lines; in each block temperature (lines 7-31)
and zonal wind (39-63) at 0, 5, ..., 120 km for 17 latitudes 80S..80N, and pressure (71-91) at
20, ..., 120 km as mantissas with an exponent token. Thesis section 5.3 corrections: missing or 999.9 K
values at the lowest levels (70S-80S) are replaced by linear extrapolation from the levels above, and
pressure below 20 km is extrapolated hydrostatically down to 0 km.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rocketsim_cli.constants import G0_MPS2
from rocketsim_cli.errors import EnvironmentModelError

HEIGHTS_KM = np.arange(0, 121, 5.0)
P_HEIGHTS_KM = np.arange(20, 121, 5.0)
LATITUDES = np.arange(-80, 81, 10.0)
BLOCK = 92
OFFICIAL = ("CIRA-86 tables are published by NASA CCMC ModelWeb (cira86ascii), BADC/CEDA (dataset 'CIRA-86: "
            "Global Climatology of Atmospheric Parameters') and the SPARC data centre (ref_clim/fleming, twp.dat)")


@dataclass(frozen=True)
class CiraTables:
    temperature_k: np.ndarray  # (12, 25, 17)
    zonal_wind_mps: np.ndarray  # (12, 25, 17), positive eastward
    pressure_pa: np.ndarray  # (12, 25, 17), extrapolated below 20 km


def _fields(line: str, first: int, width: int, count: int):
    out = []
    for j in range(count):
        tok = line[first + j * width: first + (j + 1) * width].strip()
        out.append(float(tok) if tok else np.nan)
    return out


def _fill_column(col: np.ndarray) -> np.ndarray:
    """Replace missing (nan, 0, 999.9) values at the bottom by linear extrapolation of the two levels above."""
    col = col.copy()
    bad = ~np.isfinite(col) | (col <= 0) | (col >= 999.0)
    if not bad.any():
        return col
    good = np.flatnonzero(~bad)
    if len(good) < 2:
        raise EnvironmentModelError("a CIRA-86 column has fewer than two valid values")
    i0, i1 = good[0], good[1]
    slope = (col[i1] - col[i0]) / (HEIGHTS_KM[i1] - HEIGHTS_KM[i0])
    for i in np.flatnonzero(bad):
        if i < i0:
            col[i] = col[i0] + slope * (HEIGHTS_KM[i] - HEIGHTS_KM[i0])
        else:  # interior gap: interpolate
            col[i] = np.interp(HEIGHTS_KM[i], HEIGHTS_KM[good], col[good])
    return col


def parse_twp(text: str, source: str = "twp.lsn") -> CiraTables:
    lines = text.splitlines()
    if len(lines) < 12 * BLOCK - 1:
        raise EnvironmentModelError(f"{source}: expected 12 monthly blocks of {BLOCK} lines, found {len(lines)} "
                                    "lines")
    temp = np.empty((12, 25, 17))
    wind = np.empty((12, 25, 17))
    pres = np.empty((12, 25, 17))
    for m in range(12):
        base = m * BLOCK
        try:
            for i in range(25):
                temp[m, i] = _fields(lines[base + 6 + i], 4, 7, 17)
                wind[m, i] = _fields(lines[base + 38 + i], 4, 7, 17)
            p20 = np.empty((21, 17))
            for i in range(21):
                line = lines[base + 70 + i]
                mant = _fields(line, 4, 7, 17)
                exp_tok = line[4 + 17 * 7:].strip().upper().replace(" ", "")
                exponent = float(exp_tok.lstrip("E")) if exp_tok else 0.0
                p20[i] = np.array(mant) * 10.0**exponent * 100.0  # mb -> Pa
        except (ValueError, IndexError) as exc:
            raise EnvironmentModelError(f"{source}: month {m + 1}: unreadable table row ({exc})") from None
        for j in range(17):
            temp[m, :, j] = _fill_column(temp[m, :, j])
            wind[m, :, j] = np.where(np.isfinite(wind[m, :, j]), wind[m, :, j], 0.0)
        pres[m, 4:] = p20
        # hydrostatic extrapolation below 20 km with the (corrected) temperatures (thesis 5.3)
        g, r = G0_MPS2, 287.0
        for i in range(3, -1, -1):
            tm = 0.5 * (temp[m, i] + temp[m, i + 1])
            pres[m, i] = pres[m, i + 1] * np.exp(g * 5000.0 / (r * tm))
    return CiraTables(temp, wind, pres)


def read_twp(folder: str | Path) -> CiraTables:
    folder = Path(folder)
    for name in ("twp.lsn", "twp.dat", "TWP.LSN", "TWP.DAT"):
        if (folder / name).exists():
            return parse_twp((folder / name).read_text(encoding="latin-1"), str(folder / name))
    raise EnvironmentModelError(f"no twp.lsn or twp.dat in {folder}. {OFFICIAL}")


_MONTH_START = np.cumsum([0, 31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30])


def _month_weights(month: int, day: int):
    """Linear interpolation in time between mid-month values (the tables are monthly means), continuous
    across month ends: position in months from the middle of January, by day of year."""
    doy = _MONTH_START[month - 1] + day - 0.5
    mids = _MONTH_START + np.array([31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31]) / 2.0
    k = int(np.searchsorted(mids, doy) - 1)
    if k < 0:
        m0, m1 = 11, 0
        w = (doy + 365 - mids[11]) / (mids[0] + 365 - mids[11])
    elif k >= 11:
        m0, m1 = 11, 0
        w = (doy - mids[11]) / (mids[0] + 365 - mids[11])
    else:
        m0, m1 = k, k + 1
        w = (doy - mids[k]) / (mids[k + 1] - mids[k])
    return m0, m1, float(w)


def cira86_profile(tables: CiraTables, z_m, latitude_deg: float, month: int, day: int = 15):
    """Temperature [K], pressure [Pa] and zonal wind [m/s] at geometric altitudes z [m]."""
    from rocketsim_cli.environment.atmosphere.us1976 import geopotential

    lat = float(np.clip(latitude_deg, -80, 80))
    m0, m1, w = _month_weights(month, day)
    j = min(int((lat + 80) // 10), 15)
    wl = (lat - LATITUDES[j]) / 10.0

    def at(field):
        a = (1 - wl) * field[:, :, j] + wl * field[:, :, j + 1]
        return (1 - w) * a[m0] + w * a[m1]

    h_km = np.clip(geopotential(np.atleast_1d(z_m)) / 1000.0, 0.0, 120.0)
    t = np.interp(h_km, HEIGHTS_KM, at(tables.temperature_k))
    p = np.exp(np.interp(h_km, HEIGHTS_KM, np.log(at(tables.pressure_pa))))
    u = np.interp(h_km, HEIGHTS_KM, at(tables.zonal_wind_mps))
    return t, p, u
