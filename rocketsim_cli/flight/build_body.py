"""Config with a `body:` -> FlightModel for the 6-DOF kernel (flight/kernel/rigid_body.py): the body's phases as
segments of mass properties and thrust, its coefficients on an angle grid, the Earth and the start state."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from rocketsim_cli.constants import J2_EARTH, MU_EARTH_M3_S2, OMEGA_WGS84_RAD_S
from rocketsim_cli.design.assembly import Event
from rocketsim_cli.flight import frames
from rocketsim_cli.flight.build_environment import H0_M, build_environment
from rocketsim_cli.flight.kernel import layout as L

ANGLE_STEP_DEG = 0.05  # the coefficient tables' grid: breakpoints on multiples of it are kept exactly
COEFFICIENT_COLUMNS = {"cd": L.C_CD, "cl": L.C_CL, "cy": L.C_CY, "cm": L.C_CM, "cn": L.C_CN}


@dataclass
class BodyTimeline:
    """What the outputs need of a body (the part of a rocket's Assembly that applies to it)."""

    events: list[Event]
    last_burnout_s: float | None
    warnings: list[str] = field(default_factory=list)
    drag_mach_max: float | None = None


def _ends(v) -> tuple[float, float]:
    return (float(v[0]), float(v[1])) if isinstance(v, tuple) else (float(v), float(v))


def body_segments(body, default_xref: float):
    """[(t0, t1, rows (2 or 1, NPROP))] and the events at the starts of the phases and at the burnouts."""
    aref = body.aero.reference_area if body.aero is not None else 1.0
    if body.phases is None:
        row = np.zeros(L.NPROP)
        row[[L.P_MASS, L.P_CM, L.P_IXX, L.P_INERTIA, L.P_IZZ, L.P_THRUST, L.P_XREF, L.P_AREF]] = (
            body.mass, body.cm, body.inertia.xx, body.inertia.yy, body.inertia.zz, body.thrust, default_xref, aref)
        return [(0.0, math.inf, row[None, :])], [], None  # no burnout: no thrust, or thrust to the end
    segs, events, t, last_burnout = [], [], 0.0, None
    for i, ph in enumerate(body.phases):
        last = ph.duration is None
        rows = np.zeros((1 if last else 2, L.NPROP))
        for col, value in ((L.P_MASS, ph.mass), (L.P_CM, ph.cm), (L.P_IXX, ph.inertia["xx"]),
                           (L.P_INERTIA, ph.inertia["yy"]), (L.P_IZZ, ph.inertia["zz"])):
            a, b = _ends(value)
            rows[:, col] = (a, b)[:len(rows)]
        rows[:, L.P_THRUST] = ph.thrust
        rows[:, L.P_XREF] = ph.moment_reference if ph.moment_reference is not None else default_xref
        rows[:, L.P_AREF] = aref
        t1 = math.inf if last else t + ph.duration
        segs.append((t, t1, rows))
        if i > 0:
            events.append(Event(t, ph.name or f"phase {i + 1}", "phase"))
        if ph.thrust > 0 and math.isfinite(t1):
            last_burnout = t1
        t = t1
    return segs, events, last_burnout


def coefficient_table(aero) -> tuple[np.ndarray, float, float]:
    """(nangle, NAERO) on a uniform grid from -180 deg, its start and step [rad]."""
    grid_deg = np.arange(-180.0, 180.0 + ANGLE_STEP_DEG / 2, ANGLE_STEP_DEG)
    table = np.zeros((len(grid_deg), L.NAERO))
    if aero is not None:
        for name, col in COEFFICIENT_COLUMNS.items():
            v = getattr(aero, name)
            if isinstance(v, list):
                pts = np.array(v, float)
                table[:, col] = np.interp(grid_deg, pts[:, 0], pts[:, 1])
            else:
                table[:, col] = float(v)
    return table, math.radians(grid_deg[0]), math.radians(ANGLE_STEP_DEG)


def state_6dof(earth: str, omega: float, r: np.ndarray, ned: np.ndarray, v_ned, yaw: float, pitch: float, roll: float,
               rates, rates_relative_to_earth: bool) -> np.ndarray:
    """The 6-DOF state at the start of a body at the Earth-fixed point r with the local north/east/down axes
    ``ned`` (rows), velocity relative to the Earth v_ned, Euler angles and body rates (inertial, or relative to
    the Earth)."""
    v_rel = v_ned[0] * ned[0] + v_ned[1] * ned[1] + v_ned[2] * ned[2]
    c_nb = frames.euler_to_dcm(yaw, pitch, roll)  # NED -> body
    c_bi = ned.T @ c_nb.T  # body -> ECEF
    rates = np.asarray(rates, float)
    if rates_relative_to_earth:
        rates = rates + c_bi.T @ np.array([0.0, 0.0, omega])
    y0 = np.zeros(L.NSTATE)
    y0[L.JVX:L.JVZ + 1] = v_rel
    y0[L.JQ0:L.JQ3 + 1] = frames.dcm_to_quaternion(c_bi)
    y0[L.JP:L.JR + 1] = rates
    return y0


def set_origin(p: np.ndarray, r) -> None:
    p[L.PR_ORIGIN_X], p[L.PR_ORIGIN_Y], p[L.PR_ORIGIN_Z] = r


def start_state(cfg, earth: str, omega: float):
    """A body's state at its `start:` and the start point."""
    st, site = cfg.start, cfg.site
    lat = st.latitude if st.latitude is not None else site.latitude
    lon = st.longitude if st.longitude is not None else site.longitude
    r = frames.earth_fixed(earth, lat, lon, st.altitude, (site.latitude, site.longitude, site.altitude))
    ned = frames.ned_axes(earth, math.radians(lat), math.radians(lon))
    v = (st.velocity.north, st.velocity.east, st.velocity.down)
    rates = (st.rates.roll, st.rates.pitch, st.rates.yaw)
    return state_6dof(earth, omega, r, ned, v, st.attitude.yaw, st.attitude.pitch, st.attitude.roll, rates,
                      st.rates_relative_to == "earth"), r


def rail_state(cfg, p: np.ndarray, x_cm: float, nose_height: float) -> np.ndarray:
    """A rocket's 6-DOF state on its rail: the CM x_cm behind the nose tip, which is nose_height above the site,
    the body axis along the rail, at rest on the turning Earth. Sets the rail's Earth-fixed direction and the start
    point in p."""
    site, rail = cfg.site, cfg.site.rail
    earth = cfg.simulation.earth
    el, az = rail.elevation, rail.azimuth
    ned = frames.ned_axes(earth, math.radians(site.latitude), math.radians(site.longitude))
    e_l = math.cos(el) * math.cos(az) * ned[0] + math.cos(el) * math.sin(az) * ned[1] - math.sin(el) * ned[2]
    site_r = frames.earth_fixed(earth, site.latitude, site.longitude, site.altitude,
                                (site.latitude, site.longitude, site.altitude))
    r = site_r - nose_height * ned[2] - x_cm * e_l
    p[L.PR_EL_X], p[L.PR_EL_Y], p[L.PR_EL_Z] = e_l
    set_origin(p, r)
    return state_6dof(earth, p[L.PR_OMEGA], r, ned, (0.0, 0.0, 0.0), az, el, 0.0, (0.0, 0.0, 0.0), True)


def earth_params(p: np.ndarray, flags: np.ndarray, cfg) -> str:
    """The 6-DOF Earth, gravity and damping reading in p and flags; returns the Earth's name."""
    sim, site = cfg.simulation, cfg.site
    earth = sim.earth
    omega = OMEGA_WGS84_RAD_S if (sim.earth_rotation and earth != "flat") else 0.0
    gravity = sim.gravity or ("j2" if earth == "wgs84" else "inverse_square")
    a, e2 = frames.earth_constants(earth, site.latitude)
    flags[L.FL_ATTITUDE] = L.ATT_6DOF
    p[L.PR_MU] = MU_EARTH_M3_S2
    flags[L.FL_EARTH] = {"flat": L.EARTH_FLAT, "sphere": L.EARTH_SPHERE, "wgs84": L.EARTH_WGS84}[earth]
    flags[L.FL_GRAVITY] = {"constant": L.GRAV_CONSTANT, "inverse_square": L.GRAV_INVERSE_SQUARE, "j2": L.GRAV_J2}[
        gravity]
    flags[L.FL_ROTATION] = 1 if omega != 0.0 else 0
    p[L.PR_OMEGA] = omega
    p[L.PR_A_EARTH], p[L.PR_E2], p[L.PR_J2] = a, e2, J2_EARTH
    p[L.PR_GROUND_H] = site.altitude
    site_r = frames.earth_fixed(earth, site.latitude, site.longitude, site.altitude,
                                (site.latitude, site.longitude, site.altitude))
    ned = frames.ned_axes(earth, math.radians(site.latitude), math.radians(site.longitude))
    p[L.PR_SITE_X], p[L.PR_SITE_Y], p[L.PR_SITE_Z] = site_r
    p[L.PR_SITE_NX], p[L.PR_SITE_NY], p[L.PR_SITE_NZ] = ned[0]
    p[L.PR_SITE_EX], p[L.PR_SITE_EY], p[L.PR_SITE_EZ] = ned[1]
    flags[L.FL_DAMP_AIR] = 1 if sim.damping_rates == "air" else 0
    return earth


def build_body_model(cfg):
    from rocketsim_cli.flight.build import FlightModel, gust_arrays, gust_order

    body, sim, site = cfg.body, cfg.simulation, cfg.site
    env = build_environment(cfg)
    xref = body.aero.moment_reference if body.aero is not None else 0.0
    segs, events, last_burnout = body_segments(body, xref)
    rows = [s[2] for s in segs]
    seg_dt = [(s[1] - s[0]) if len(s[2]) > 1 else 1.0 for s in segs]
    prop_t = np.concatenate([[s[0], s[1]][:len(s[2])] for s in segs])
    aero, ang0, dang = coefficient_table(body.aero)
    atm = np.empty((len(env.height_m), L.NATM))
    atm[:, L.A_T], atm[:, L.A_P], atm[:, L.A_RHO] = env.temperature_k, env.pressure_pa, env.density_kgm3
    atm[:, L.A_SOUND], atm[:, L.A_MU] = env.sound_speed_mps, env.viscosity_pas
    atm[:, L.A_WE], atm[:, L.A_WN] = env.wind_east_mps, env.wind_north_mps
    p = np.zeros(L.NPARAM)
    flags = np.zeros(L.NFLAG, np.int64)
    earth = earth_params(p, flags, cfg)
    y0, origin = start_state(cfg, earth, p[L.PR_OMEGA])
    p[L.PR_H0], p[L.PR_DU] = H0_M, env.u_step
    p[L.PR_RTOL], p[L.PR_ATOL] = sim.rtol, sim.atol
    p[L.PR_HMAX], p[L.PR_HFIX], p[L.PR_TMAX] = sim.max_step, sim.step or 0.0, sim.max_time
    p[L.PR_OUTDT] = 1.0 / sim.output_rate
    p[L.PR_T0] = 0.0
    set_origin(p, origin)
    flags[L.FL_AERO] = L.AERO_COEFFICIENTS
    if body.aero is not None:
        ae = body.aero
        p[L.PR_SPAN], p[L.PR_CHORD] = ae.span, ae.chord
        p[L.PR_CLP], p[L.PR_CMQ], p[L.PR_CNR] = ae.clp, ae.cmq, ae.cnr
        p[L.PR_VMIN_DAMP] = ae.min_damping_speed
    p[L.PR_ANG0], p[L.PR_DANG] = ang0, dang
    gt, ge, gn = gust_arrays(cfg, env)
    km = L.KernelModel(
        params=p, flags=flags, seg_t0=np.array([s[0] for s in segs]), seg_t1=np.array([min(s[1], 1e300) for s in segs]),
        seg_off=np.cumsum([0] + [len(r) for r in rows[:-1]]).astype(np.int64),
        seg_n=np.array([len(r) for r in rows], np.int64), seg_cfg=np.zeros(len(segs), np.int64),
        seg_dt=np.array(seg_dt), prop_t=prop_t, props=np.ascontiguousarray(np.concatenate(rows)),
        cd=np.zeros((1, 2, 2)), lift=np.zeros((1, 2, L.NLIFT)), atm=np.ascontiguousarray(atm),
        dev_trigger=np.zeros(0, np.int64), dev_value=np.zeros(0), dev_delay=np.zeros(0), dev_cda=np.zeros(0),
        dev_replaces=np.zeros(0, np.int64), dev_open=np.zeros(0), gust_t=gt, gust_e=ge, gust_n=gn,
        aero=np.ascontiguousarray(aero), brake=np.zeros((1, 1)), brake_sched=np.zeros((1, 2)),
        cond=np.zeros((1, 3)))
    timeline = BodyTimeline(events=events, last_burnout_s=last_burnout)
    return FlightModel(kernel=km, y0=y0, liftoff_s=0.0, assembly=timeline, environment=env, device_names=[],
                       gust_count=len(gt), gust_index=gust_order(cfg), name=cfg.name or body.name,
                       site={"latitude_deg": site.latitude, "longitude_deg": site.longitude,
                             "altitude_m": site.altitude, "earth": earth},
                       output_rate_hz=sim.output_rate, max_time_s=sim.max_time)
