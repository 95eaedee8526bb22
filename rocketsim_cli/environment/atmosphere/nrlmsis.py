"""NRLMSIS 2.1 through pymsis: a climatology by date, latitude and longitude, standing where the thesis used
CIRA-86. Runs offline: the solar and geomagnetic indices are passed in (defaults F10.7 = 150, Ap = 4).
Pressure comes from the total number density: p = n k T.
"""

from __future__ import annotations

import numpy as np

BOLTZMANN = 1.380649e-23


def nrlmsis(z_m, date, latitude_deg, longitude_deg, f107=150.0, f107a=150.0, ap=4.0):
    """Temperature [K] and pressure [Pa] at geometric altitudes z [m] above the ellipsoid."""
    t, p, _ = nrlmsis_full(z_m, date, latitude_deg, longitude_deg, f107, f107a, ap)
    return t, p


def nrlmsis_full(z_m, date, latitude_deg, longitude_deg, f107=150.0, f107a=150.0, ap=4.0):
    """Temperature [K], pressure [Pa] (p = n k T) and the model's mass density [kg/m^3]."""
    from pymsis import msis

    z = np.atleast_1d(np.asarray(z_m, float))
    alt_km = np.clip(z / 1000.0, 0.0, 1000.0)
    when = np.datetime64(date if "T" in str(date) else f"{date}T12:00")
    out = msis.calculate(when, longitude_deg, latitude_deg, alt_km, f107s=f107, f107as=f107a,
                         aps=[[ap] * 7], version=2.1)
    out = np.asarray(out).reshape(len(alt_km), -1)
    species = [msis.Variable.N2, msis.Variable.O2, msis.Variable.O, msis.Variable.HE, msis.Variable.H,
               msis.Variable.AR, msis.Variable.N, msis.Variable.ANOMALOUS_O, msis.Variable.NO]
    n = np.nansum(out[:, [int(s) for s in species]], axis=1)
    t = out[:, int(msis.Variable.TEMPERATURE)]
    return t, n * BOLTZMANN * t, out[:, int(msis.Variable.MASS_DENSITY)]
