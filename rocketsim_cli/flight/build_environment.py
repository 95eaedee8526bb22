"""Config -> atmosphere and wind, exact (for `rocketsim environment`) and tabulated (for the kernel).

The kernel's altitude table is uniform in u = ln(1 + h/H0) with h the height above the site: spacing is
a few millimetres at the ground, where the boundary-layer profile curves most, and 170 m at 100 km (to 1000 km).
Interpolation error of the kernel's linear lookups on this grid, against the exact profiles at 6,000 random
heights from 0.1 m to 100 km (tests/unit/test_tabulation.py): 6e-5 relative in density, 1 mK in temperature
and 1.2 mm/s in the boundary-layer wind, far below the models' own errors.
"""

from __future__ import annotations

import datetime as dt
import functools
import math
from dataclasses import dataclass

import numpy as np

from rocketsim_cli.environment.atmosphere import properties
from rocketsim_cli.environment.atmosphere.local_correction import blend
from rocketsim_cli.environment.atmosphere.us1976 import us1976_full
from rocketsim_cli.environment.wind import abl as ablmod
from rocketsim_cli.environment.wind.profiles import Veer, WindProfile, constant_speed, table_vector
from rocketsim_cli.errors import EnvironmentModelError

H0_M = 10.0
N_GRID = 9301  # u steps of 1.238e-3: 12 m at 10 km, 170 m at 100 km, 1.6 km at 1000 km
TOP_M = 1000e3  # the top of US 1976 and of NRLMSIS's thermosphere


@dataclass
class EnvironmentTables:
    u_step: float  # grid step in u = ln(1 + h/H0)
    height_m: np.ndarray  # above the site
    temperature_k: np.ndarray
    pressure_pa: np.ndarray
    density_kgm3: np.ndarray
    sound_speed_mps: np.ndarray
    viscosity_pas: np.ndarray
    wind_east_mps: np.ndarray
    wind_north_mps: np.ndarray
    site_altitude_m: float
    abl: object | None
    model: str
    wind_model: str


def _date(env):
    if env.date is not None:
        return env.date
    return dt.date(2015, env.month or 6, 15)


def atmosphere_function(cfg):
    """callable(z above the ellipsoid [m]) -> (T [K], p [Pa], rho [kg/m^3]), with the local correction applied.

    Density comes from the model where it knows the gas (US 1976 above 86 km, NRLMSIS: the mixture's mean
    molecular weight falls with height), else from the ideal gas with R = 287 (eq. 3.3)."""
    env, site = cfg.environment, cfg.site
    atm = env.atmosphere
    date = _date(env)
    cira = None
    if atm.model == "us1976":
        base = us1976_full
    elif atm.model == "nrlmsis":
        from rocketsim_cli.environment.atmosphere.nrlmsis import nrlmsis_full

        def base(z):
            return nrlmsis_full(z, date.isoformat(), site.latitude, site.longitude, atm.f107, atm.f107a, atm.ap)
    elif atm.model == "cira86":
        cira = load_cira(atm)
        from rocketsim_cli.environment.atmosphere.cira86 import cira86_profile

        def base(z):
            t, p, _ = cira86_profile(cira, z, site.latitude, date.month, date.day)
            return t, p, properties.density(p, t)
    elif atm.model in PROFILE_MODELS:
        prof = atmosphere_profile(cfg)
        model = reference_function(cfg)

        def base(z):
            return prof.air(z, model, atm.blend_depth)
    elif atm.model == "constant":
        def base(z):
            z = np.asarray(z, float)
            t, p = np.full_like(z, atm.temperature), np.full_like(z, atm.pressure)
            return t, p, properties.density(p, t)
    else:  # vacuum
        def base(z):
            z = np.asarray(z, float)
            return np.full_like(z, 288.15), np.zeros_like(z), np.zeros_like(z)

    loc = atm.local
    if loc is None or (loc.temperature is None and loc.pressure is None) or atm.model == "vacuum":
        return base
    zl = loc.altitude if loc.altitude is not None else site.altitude
    tl_model, pl_model, _ = (float(v[0]) for v in base(np.array([zl])))

    def corrected(z):
        t_m, p_m, rho_m = base(z)
        t, p = t_m, p_m
        if loc.temperature is not None:
            t = blend(t_m, z, zl, loc.temperature, tl_model, loc.temperature_rate)  # eq. 5.1
        if loc.pressure is not None:
            p = blend(p_m, z, zl, loc.pressure, pl_model, loc.pressure_rate)  # eq. 5.1 for pressure
        rho = rho_m * (p / np.where(p_m > 0, p_m, 1.0)) * (t_m / t)  # the same gas, new p and T (eq. 3.3)
        return t, p, rho

    return corrected


PROFILE_MODELS = ("table", "sounding", "netcdf", "grib")


def reference_function(cfg):
    """The model atmosphere above the top of a profile: US 1976 or NRLMSIS (at the launch date)."""
    atm, site = cfg.environment.atmosphere, cfg.site
    if atm.above == "us1976":
        return us1976_full
    from rocketsim_cli.environment.atmosphere.nrlmsis import nrlmsis_full

    date = atm.time.date() if atm.time is not None and cfg.environment.date is None else _date(cfg.environment)

    def msis(z):
        return nrlmsis_full(z, date.isoformat(), site.latitude, site.longitude, atm.f107, atm.f107a, atm.ap)
    return msis


def atmosphere_profile(cfg):
    """The Profile of a table, sounding or weather file atmosphere (None for the models)."""
    atm, site = cfg.environment.atmosphere, cfg.site
    if atm.model not in PROFILE_MODELS:
        return None
    return _profile(atm.model, atm.file, atm.format, atm.time, atm.member, site.latitude, site.longitude)


@functools.lru_cache(maxsize=16)
def _profile(model, file, fmt, time, member, latitude, longitude):
    if model in ("netcdf", "grib"):
        from rocketsim_cli.environment.atmosphere.gridded import weather_profile

        return weather_profile(file, model, latitude, longitude, time, member)
    from rocketsim_cli.environment.atmosphere.sounding import read_sounding

    return read_sounding(file, "csv" if model == "table" else fmt, time)


def atmosphere_sources(cfg) -> list[tuple[float, float, str]]:
    """(from, to, what) height bands above the site: where each part of the air comes from."""
    atm, site = cfg.environment.atmosphere, cfg.site
    prof = atmosphere_profile(cfg)
    name = {"us1976": "US Standard Atmosphere 1976", "nrlmsis": "NRLMSIS 2.1", "cira86": "CIRA-86",
            "constant": "constant air", "vacuum": "vacuum"}
    if prof is None:
        text = name.get(atm.model, atm.model)
        if atm.local is not None and (atm.local.temperature is not None or atm.local.pressure is not None):
            text += " with the local conditions blended in (eq. 5.1)"
        if cfg.environment.turbulence.model != "none":
            text += f"; {cfg.environment.turbulence.model} turbulence on the wind (horizontal, to 30 km)"
        return [(0.0, math.inf, text)]
    top = prof.top_m - site.altitude
    out = []
    if prof.altitude_m[0] > site.altitude + 1e-6:
        out.append((0.0, prof.altitude_m[0] - site.altitude, f"below the lowest level of the {prof.source}: its "
                                                             f"temperature held, hydrostatic pressure"))
    out.append((max(prof.altitude_m[0] - site.altitude, 0.0), top, prof.source))
    text = (f"{name[atm.above]}, blended from the profile's top ({prof.top_m:.0f} m above sea level) with e-folding "
            f"height {atm.blend_depth:.0f} m")
    if prof.has_wind and cfg.environment.wind.model == "atmosphere":
        e, n = prof.wind(np.array([prof.wind_top_m]))
        text += (f"; the wind above the profile's wind top ({prof.wind_top_m:.0f} m) held at "
                 f"{float(np.hypot(e, n)[0]):.1f} m/s (no upper-wind climatology ships)")
    out.append((top, math.inf, text))
    tb = cfg.environment.turbulence
    if tb.model != "none":
        out = [(lo, hi, t + f"; {tb.model} turbulence on the wind (horizontal, to 30 km)") for lo, hi, t in out]
    return [b for b in out if b[1] - b[0] > 0.5]


def load_cira(atm):
    from rocketsim_cli.environment.atmosphere.cira86 import OFFICIAL, read_twp

    if atm.cira86_dir is None:
        raise EnvironmentModelError("the cira86 atmosphere (and the cira86 upper wind) need environment.atmosphere."
                                    f"cira86_dir: a folder with the official twp.lsn or twp.dat table. {OFFICIAL}. "
                                    "Without them use model: nrlmsis, the climatology this tool ships.")
    return read_twp(atm.cira86_dir)


def _to_direction(w) -> float:
    return w.to_direction if w.to_direction is not None else (w.from_direction + math.pi) % (2 * math.pi)


def wind_model(cfg):
    """(WindProfile or None, ABLProfile or None) for heights above ground."""
    w = cfg.environment.wind
    site = cfg.site
    if w.model == "none":
        return None, None
    if w.model == "atmosphere":
        prof = atmosphere_profile(cfg)
        if prof is None or not prof.has_wind:
            return None, None
        scale = w.speed_scale

        def from_profile(z):
            e, n = prof.wind(np.asarray(z, float) + site.altitude)
            return e * scale, n * scale
        return WindProfile(constant_speed(0.0), 0.0, None, upper_fn=from_profile, constant_to_m=-1.0,
                           blend_height_m=1e-9), None
    if w.model == "table":
        if w.points is not None:
            h, s, f = (np.array(c, float) for c in zip(*w.points))
        else:
            h, s, f = _read_wind_csv(w.file)
        fn = table_vector(h, s * w.speed_scale, f)
        return WindProfile(constant_speed(0.0), 0.0, None, upper_fn=fn, constant_to_m=-1.0, blend_height_m=1e-9), None
    veer = Veer(_to_direction(w.veer), w.veer.altitude) if w.veer is not None else None
    if w.model == "constant":
        return WindProfile(constant_speed(w.speed), _to_direction(w), veer), None
    # boundary layer (eq. 3.7-3.20)
    z0 = w.roughness if w.roughness is not None else ablmod.roughness_of(w.surface)
    stability = w.stability
    if stability == "auto":
        stability = ablmod.deduce_stability(w.time_of_day, w.sky, w.temperature_gradient)
        if stability != "neutral":
            cls = ablmod.stability_class(w.obukhov_length)
            if (stability == "stable") != (w.obukhov_length > 0):
                raise EnvironmentModelError(
                    f"the weather given (a {w.time_of_day} with {w.sky} sky) means a {stability} atmosphere, but the "
                    f"Obukhov length {w.obukhov_length:g} m is {cls} (Table 3.2)")
    prof = ablmod.abl_profile(w.speed, w.height, z0, site.latitude, stability, w.obukhov_length, w.kappa, w.c,
                              w.abl_depth, form="thesis" if w.model == "abl_thesis" else "gryning")
    upper_fn = None
    up = w.upper
    if up.profile == "cira86":
        cira = load_cira(cfg.environment.atmosphere)
        from rocketsim_cli.environment.atmosphere.cira86 import cira86_profile

        date = _date(cfg.environment)

        def upper_fn(z):
            _, _, u = cira86_profile(cira, np.asarray(z) + site.altitude, site.latitude, date.month, date.day)
            return u, np.zeros_like(u)
    elif up.profile == "table":
        h, s, f = _read_wind_csv(up.file)
        upper_fn = table_vector(h, s, f)
    return WindProfile(prof.speed, _to_direction(w), veer, top_m=prof.depth_m,
                       constant_to_m=up.constant_to if upper_fn else math.inf, blend_height_m=up.blend_height,
                       upper_fn=upper_fn), prof


def _read_wind_csv(path):
    import csv

    try:
        with open(path, newline="") as fh:
            rows = [r for r in csv.reader(fh) if r and not r[0].lstrip().startswith("#")]
        head = [c.strip().lower() for c in rows[0]]
        data = np.array([[float(x) for x in r] for r in rows[1:]])
        col = {h: data[:, i] for i, h in enumerate(head)}
        return col["altitude_m"], col["wind_speed_mps"], col["wind_from_deg"]
    except (OSError, KeyError, ValueError, IndexError) as exc:
        raise EnvironmentModelError(f"cannot read the wind table {path}: expected columns altitude_m, wind_speed_mps,"
                                    f" wind_from_deg ({exc})") from None


def wind_vectors(cfg, heights_m):
    """(east, north) at heights above the site: the mean wind and, if on, the turbulence's gusts."""
    h = np.asarray(heights_m, float)
    wind, _ = wind_model(cfg)
    if wind is None:
        e = n = np.zeros_like(h)
    else:
        e, n = (np.asarray(v, float) for v in wind.vector(h))
    field = gust_field(cfg, wind)
    if field is not None:
        e, n = field.add_to(h, e, n)
    return e, n


W20_HEIGHT_M = 20 * 0.3048


def gust_field(cfg, wind=None):
    """The turbulence's frozen GustField, or None when it is off."""
    tb = cfg.environment.turbulence
    if tb.model == "none":
        return None
    from rocketsim_cli.environment.wind.turbulence import W20_BY_INTENSITY_MPS

    if tb.intensity is not None:
        w20 = W20_BY_INTENSITY_MPS[tb.intensity]
    elif tb.wind_at_6m is not None:
        w20 = tb.wind_at_6m
    else:
        e, n = wind.vector(np.array([W20_HEIGHT_M])) if wind is not None else (np.zeros(1), np.zeros(1))
        w20 = float(np.hypot(e, n)[0])
    return _gust_field(tb.model, round(w20, 12), tb.seed, tb.realization)


@functools.lru_cache(maxsize=64)
def _gust_field(model, w20, seed, realization):
    from rocketsim_cli.environment.wind.turbulence import GustField

    return GustField(model, w20, seed, realization)


def profiles_at(cfg, heights_m):
    """Exact (untabulated) profiles at heights above the site: dict of arrays."""
    h = np.asarray(heights_m, float)
    t, p, rho = atmosphere_function(cfg)(h + cfg.site.altitude)
    e, n = wind_vectors(cfg, h)
    return {"height_m": h, "temperature_k": t, "pressure_pa": p, "density_kgm3": rho,
            "speed_of_sound_mps": properties.speed_of_sound(t), "viscosity_pas": properties.sutherland_viscosity(t),
            "wind_east_mps": np.asarray(e, float), "wind_north_mps": np.asarray(n, float)}


def build_environment(cfg) -> EnvironmentTables:
    u_top = math.log(1 + TOP_M / H0_M)
    u = np.linspace(0.0, u_top, N_GRID)
    h = H0_M * np.expm1(u)
    prof = profiles_at(cfg, h)
    _, abl = wind_model(cfg)
    t = prof["temperature_k"]
    if np.any(~np.isfinite(t)) or np.any(t <= 0):
        raise EnvironmentModelError("the atmosphere model gave non-physical temperatures")
    return EnvironmentTables(
        u_step=u[1] - u[0], height_m=h, temperature_k=t, pressure_pa=prof["pressure_pa"],
        density_kgm3=prof["density_kgm3"], sound_speed_mps=prof["speed_of_sound_mps"],
        viscosity_pas=prof["viscosity_pas"], wind_east_mps=prof["wind_east_mps"],
        wind_north_mps=prof["wind_north_mps"], site_altitude_m=cfg.site.altitude, abl=abl,
        model=cfg.environment.atmosphere.model, wind_model=cfg.environment.wind.model)
