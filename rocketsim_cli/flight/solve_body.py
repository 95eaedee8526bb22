"""The 6-DOF kernel's Earth-fixed states -> the outputs every flight has (east/north/up about the site, the
velocity relative to the Earth) and the 6-DOF's own (geodetic position, quaternion body -> ECEF, Euler angles,
inertial body rates, the inertial position and velocity)."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.environment.earth import enu_to_geodetic
from rocketsim_cli.flight import frames
from rocketsim_cli.flight.kernel import layout as L
from rocketsim_cli.flight.kernel.site_frame import site_states
from rocketsim_cli.flight.kernel.diagnostics import D_AOA, D_BETA, D_FX, D_FY, D_FZ, D_ML, D_MM, D_MN

# the 6-DOF series and their units (result.SERIES_UNITS holds them too)
BODY_SERIES = ("yaw", "pitch", "roll", "roll_rate", "pitch_rate", "yaw_rate", "quaternion_w", "quaternion_x",
               "quaternion_y", "quaternion_z", "sideslip", "alpha", "aero_force_x", "aero_force_y", "aero_force_z",
               "aero_moment_l", "aero_moment_m", "aero_moment_n", "eci_x", "eci_y", "eci_z", "eci_velocity_x",
               "eci_velocity_y", "eci_velocity_z")


def body_states(model, t: np.ndarray, y: np.ndarray):
    """(y_enu, series): the states in the 3-DOF layout (IX.. east/north/up of the site, height above it, and
    the velocity relative to the Earth on the local east/north/up axes) and the 6-DOF series."""
    p = model.kernel.params
    site = model.site
    y_enu, local = _on_site_axes(model, y)
    lat, lon, h = local[:, 6], local[:, 7], local[:, 8]
    earth = site["earth"]
    if earth == "flat":  # the plane's points placed on the map about the site
        la, lo, _ = enu_to_geodetic(y_enu[:, L.IX], y_enu[:, L.IY], 0.0, site["latitude_deg"],
                                    site["longitude_deg"], site["altitude_m"])
        lat, lon = np.radians(la), np.radians(lo)
    om = p[L.PR_OMEGA]
    origin = np.array([p[L.PR_ORIGIN_X], p[L.PR_ORIGIN_Y], p[L.PR_ORIGIN_Z]])
    r_ecef = origin + y[:, L.JRX:L.JRZ + 1]
    v_rel = y[:, L.JVX:L.JVZ + 1]
    th = om * (t - p[L.PR_T0])  # the Earth's turn since the start, when ECI and ECEF coincide
    r_eci = frames.rotate_z(r_ecef, th)
    v_eci = frames.rotate_z(v_rel + np.stack([-om * r_ecef[:, 1], om * r_ecef[:, 0], np.zeros(len(t))], -1), th)
    ned = frames.ned_axes(earth, lat, lon)  # (n, 3, 3) rows n, e, d in ECEF
    c_be = frames.quaternion_to_dcm(y[:, L.JQ0:L.JQ3 + 1])
    c_nb = np.einsum("nij,njk->nki", ned, c_be)  # NED -> body: (N C)^T, N the rows n, e, d
    yaw, pitch, roll = frames.dcm_to_euler(c_nb)
    series = {
        "latitude": np.degrees(lat), "longitude": np.degrees(lon), "altitude_msl": h,
        "yaw": np.degrees(yaw), "pitch": np.degrees(pitch), "roll": np.degrees(roll),
        "roll_rate": np.degrees(y[:, L.JP]), "pitch_rate": np.degrees(y[:, L.JQ]), "yaw_rate": np.degrees(y[:, L.JR]),
        "quaternion_w": y[:, L.JQ0], "quaternion_x": y[:, L.JQ1], "quaternion_y": y[:, L.JQ2],
        "quaternion_z": y[:, L.JQ3],
        "eci_x": r_eci[:, 0], "eci_y": r_eci[:, 1], "eci_z": r_eci[:, 2],
        "eci_velocity_x": v_eci[:, 0], "eci_velocity_y": v_eci[:, 1], "eci_velocity_z": v_eci[:, 2],
    }
    return y_enu, series


def _on_site_axes(model, y: np.ndarray):
    """(y_enu, site_frame.site_states' rows): 6-DOF states in the 3-DOF layout on the site's axes."""
    local = site_states(model.kernel.params, model.kernel.flags, np.ascontiguousarray(y))
    y_enu = np.zeros((len(y), L.NSTATE))
    for j, i in enumerate((L.IX, L.IY, L.IZ, L.IVX, L.IVY, L.IVZ)):
        y_enu[:, i] = local[:, j]
    y_enu[:, L.IBRK] = y[:, L.IBRK]  # the air brake's deployment is the same component in both layouts
    return y_enu, local


def site_rows(model, y: np.ndarray) -> np.ndarray:
    """Only the 3-DOF layout's rows of 6-DOF states (a dispersion's events)."""
    return _on_site_axes(model, y)[0]


def body_diagnostics(diag: np.ndarray) -> dict:
    return {"alpha": np.degrees(diag[:, D_AOA]), "sideslip": np.degrees(diag[:, D_BETA]),
            "aero_force_x": diag[:, D_FX], "aero_force_y": diag[:, D_FY], "aero_force_z": diag[:, D_FZ],
            "aero_moment_l": diag[:, D_ML], "aero_moment_m": diag[:, D_MM], "aero_moment_n": diag[:, D_MN]}
