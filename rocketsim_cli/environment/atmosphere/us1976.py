"""U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562).

Below 86 km: the exact defining equations (seven geopotential layers, M0 = 28.9644 g/mol).
Above 86 km: the report's temperature definition (isothermal 86-91 km, elliptical 91-110 km, linear
110-120 km, exponential above) and pressure and density from the species number densities of its
diffusion equations, tabulated by tools/generate_us1976_upper.py into rocketsim_cli/data/atmospheres/us1976-upper.csv
(within 0.05 % of the report's tables from 86 to 1000 km).
"""

from __future__ import annotations

import functools

import numpy as np

from rocketsim_cli.data import data_path

R0_M = 6356766.0  # effective Earth radius of the standard
from rocketsim_cli.constants import G0_MPS2 as G0  # the standard's g0
R_STAR = 8.31432  # J/(mol K), the value of the standard
M0 = 28.9644e-3  # kg/mol
GMR = G0 * M0 / R_STAR  # K/m, hydrostatic constant 34.1632

# geopotential layer bases [m], lapse rates [K/m]
H_BASE = np.array([0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0])
LAPSE = np.array([-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3])
T_BASE = np.empty(8)
P_BASE = np.empty(8)
T_BASE[0], P_BASE[0] = 288.15, 101325.0
for _i in range(7):
    _dh = H_BASE[_i + 1] - H_BASE[_i]
    T_BASE[_i + 1] = T_BASE[_i] + LAPSE[_i] * _dh
    if LAPSE[_i] == 0.0:
        P_BASE[_i + 1] = P_BASE[_i] * np.exp(-GMR * _dh / T_BASE[_i])
    else:
        P_BASE[_i + 1] = P_BASE[_i] * (T_BASE[_i] / T_BASE[_i + 1]) ** (GMR / LAPSE[_i])


def geopotential(z_m):
    """Geometric -> geopotential altitude [m]."""
    return R0_M * np.asarray(z_m, float) / (R0_M + np.asarray(z_m, float))


def _lower(z_m):
    h = geopotential(z_m)
    i = np.clip(np.searchsorted(H_BASE, h, side="right") - 1, 0, 6)
    dh = h - H_BASE[i]
    lapse = LAPSE[i]
    t = T_BASE[i] + lapse * dh
    with np.errstate(divide="ignore", invalid="ignore"):
        p_grad = P_BASE[i] * (T_BASE[i] / t) ** (GMR / np.where(lapse == 0, 1.0, lapse))
    p_iso = P_BASE[i] * np.exp(-GMR * dh / T_BASE[i])
    return t, np.where(lapse == 0.0, p_iso, p_grad)


def _upper_temperature(z_m):
    z = np.asarray(z_m, float) / 1000.0
    t = np.full_like(z, 186.8673)
    tc, a, b = 263.1905, -76.3232, -19.9429  # 91-110 km ellipse
    m = (z > 91) & (z <= 110)
    t[m] = tc + a * np.sqrt(np.clip(1 - ((z[m] - 91) / b) ** 2, 0, None))
    m = (z > 110) & (z <= 120)
    t[m] = 240.0 + 12.0 * (z[m] - 110)
    m = z > 120
    xi = (z[m] - 120) * (6356.766 + 120) / (6356.766 + z[m])
    t[m] = 1000.0 - (1000.0 - 360.0) * np.exp(-0.01875 * xi)
    return t


_Z86 = 86000.0
UPPER_TABLE = data_path("atmospheres", "us1976-upper.csv")
R_AIR_1976 = R_STAR / M0  # 287.053 J/(kg K)


@functools.lru_cache(maxsize=1)
def _upper_table():
    data = np.loadtxt(UPPER_TABLE, delimiter=",", comments="#", skiprows=2)
    return data[:, 0] * 1000.0, np.log(data[:, 2]), np.log(data[:, 3])


def us1976_full(z_m):
    """Temperature [K], pressure [Pa] and density [kg/m^3] at geometric altitudes z [m] (0-1000 km)."""
    z = np.atleast_1d(np.asarray(z_m, float))
    t, p = _lower(np.minimum(z, _Z86))
    rho = p / (R_AIR_1976 * t)
    up = z > _Z86
    if up.any():
        zt, lnp, lnrho = _upper_table()
        t, p, rho = t.copy(), p.copy(), rho.copy()
        t[up] = _upper_temperature(z[up])
        p[up] = np.exp(np.interp(z[up], zt, lnp))
        rho[up] = np.exp(np.interp(z[up], zt, lnrho))
    return t, p, rho


def us1976(z_m):
    """Temperature [K] and pressure [Pa] at geometric altitudes z [m] (0-1000 km)."""
    t, p, _ = us1976_full(z_m)
    return t, p
