"""Generate rocketsim_cli/data/atmospheres/us1976-upper.csv: the U.S. Standard Atmosphere 1976 from 86 to 1000 km.

Number densities of N2, O, O2, Ar and He from the report's diffusion equations, starting from their 86 km
values: molecular diffusion D_i = a_i (T/273.15)^b_i / n_c through each gas's carrier mixture (N2 for O
and O2; N2 + O + O2 for Ar and He, whose mean molecular weight M_c also replaces 28.9644 in the eddy term
above 100 km), eddy diffusion K = 120 m^2/s below 95 km decaying to 0 at 115 km, thermal diffusion
alpha(He) = -0.4, and the vertical flux terms Q (z - U)^2 exp(-W (z - U)^3) of O, O2, Ar and He (Table 7);
hydrogen in diffusive equilibrium through all five with an escape flux of 7.2e11 m^-2 s^-1 and 8.0e10 m^-3
at 500 km. Within 0.05 % of the report's p and rho from 86 to 1000 km. (An earlier version diffused every
gas through N2 alone: with the helium flux that put He 14 % high at 1000 km; the carrier mixture was the
missing piece, not the flux constants.)

Run: python tools/generate_us1976_upper.py  (takes a few seconds; the result is committed).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from rocketsim_cli.environment.atmosphere.us1976 import _upper_temperature  # noqa: E402

R0_KM = 6356.766
G0 = 9.80665
R_STAR = 8.31432  # J/(mol K)
M0 = 28.9644
M = {"N2": 28.0134, "O": 15.9994, "O2": 31.9988, "Ar": 39.948, "He": 4.0026, "H": 1.00797}
N86 = {"N2": 1.129794e20, "O": 8.6e16, "O2": 3.030898e19, "Ar": 1.351400e18, "He": 7.5817e14}
ALPHA = {"He": -0.4, "H": -0.25}
A = {"O": 6.986e20, "O2": 4.863e20, "Ar": 4.487e20, "He": 1.7e21, "H": 3.305e21}
B = {"O": 0.75, "O2": 0.75, "Ar": 0.87, "He": 0.691, "H": 0.5}
Q = {"O": -5.809644e-4, "O2": 1.366212e-4, "Ar": 9.434079e-5, "He": -2.457369e-4}
U = {"O": 56.90311, "O2": 86.0, "Ar": 86.0, "He": 86.0}
W = {"O": 2.706240e-5, "O2": 8.333333e-5, "Ar": 8.333333e-5, "He": 6.666667e-4}
Q_O_LOW, U_O_LOW, W_O_LOW = -3.416248e-3, 97.0, 5.008765e-4
H_FLUX = 7.2e11
N_H_500 = 8.0e10
SPECIES = ("N2", "O", "O2", "Ar", "He")


def temperature(z_km):
    return float(_upper_temperature(np.array([z_km * 1000.0]))[0])


def dtdz(z_km, h=1e-4):
    return (temperature(z_km + h) - temperature(z_km - h)) / (2 * h)


def gravity(z_km):
    return G0 * (R0_KM / (R0_KM + z_km)) ** 2


def eddy(z_km):
    if z_km < 95:
        return 120.0
    if z_km < 115:
        return 120.0 * math.exp(1 - 400 / (400 - (z_km - 95) ** 2))
    return 0.0


def rhs(z, y):
    n = np.exp(y)
    t, dt, g = temperature(z), dtdz(z), gravity(z)
    out = np.empty(len(SPECIES))
    out[0] = -(g * (M0 if z < 100 else M["N2"]) / (R_STAR * t) + dt / t)  # N2: mixed below 100 km
    for i, s in enumerate(SPECIES[1:], start=1):
        # O and O2 diffuse through N2; Ar and He through N2 + O + O2 (the report's mixture for each gas)
        carriers = 1 if s in ("O", "O2") else 3
        n_carrier = n[:carriers].sum()
        m_mix = M0 if z < 100 else sum(n[j] * M[SPECIES[j]] for j in range(carriers)) / n_carrier
        d = A[s] * (t / 273.15) ** B[s] / n_carrier
        k = eddy(z)
        molecular = g * M[s] / (R_STAR * t) + (1 + ALPHA.get(s, 0.0)) * dt / t
        mixing = g * m_mix / (R_STAR * t) + dt / t
        flux = Q[s] * (z - U[s]) ** 2 * math.exp(-W[s] * (z - U[s]) ** 3)
        if s == "O" and z < U_O_LOW:
            flux += Q_O_LOW * (U_O_LOW - z) ** 2 * math.exp(-W_O_LOW * (U_O_LOW - z) ** 3)
        out[i] = -(d / (d + k) * molecular + k / (d + k) * mixing + flux)
    return out


def main():
    z = np.concatenate([np.arange(86.0, 150.0, 0.25), np.arange(150.0, 1000.0001, 1.0)])
    sol = solve_ivp(rhs, (86.0, 1000.0), np.log([N86[s] for s in SPECIES]), t_eval=z, rtol=1e-10, atol=1e-10,
                    max_step=0.05, method="LSODA")
    n = np.exp(sol.y)
    t = np.array([temperature(v) for v in z])
    f_h = np.array([gravity(v) * M["H"] / (R_STAR * temperature(v)) + (1 + ALPHA["H"]) * dtdz(v) / temperature(v)
                    for v in z])
    ln_tau = np.concatenate([[0.0], np.cumsum(0.5 * (f_h[1:] + f_h[:-1]) * np.diff(z))])
    i500 = int(np.argmin(abs(z - 500)))
    ln_tau -= ln_tau[i500]
    d_h = A["H"] * (t / 273.15) ** B["H"] / n.sum(axis=0)  # H diffuses through all the other gases
    integrand = np.exp(ln_tau) / d_h * 1000.0
    integral = np.concatenate([[0.0], np.cumsum(0.5 * (integrand[1:] + integrand[:-1]) * np.diff(z))])
    integral -= integral[i500]
    n_h = np.where(z >= 150.0, (N_H_500 - H_FLUX * integral) / np.exp(ln_tau), 0.0)
    kb, na = 1.380622e-23, 6.022169e26
    total = n.sum(axis=0) + n_h
    p = total * kb * t
    rho = (sum(n[i] * M[s] for i, s in enumerate(SPECIES)) + n_h * M["H"]) / na
    out = ROOT / "rocketsim_cli" / "data" / "atmospheres" / "us1976-upper.csv"
    with out.open("w") as fh:
        fh.write("# U.S. Standard Atmosphere 1976, 86-1000 km: generated by tools/generate_us1976_upper.py from the "
                 "report's diffusion equations (see that file's docstring).\n")
        fh.write("z_km,T_K,p_Pa,rho_kg_m3\n")
        for row in zip(z, t, p, rho):
            fh.write(f"{row[0]:.2f},{row[1]:.4f},{row[2]:.7e},{row[3]:.7e}\n")
    print(f"wrote {out} ({len(z)} rows)")


if __name__ == "__main__":
    main()
