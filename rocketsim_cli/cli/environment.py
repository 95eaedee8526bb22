"""`rocketsim environment FILE [--altitudes ...] [--plot PNG] [--json]`"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import typer
from rich.table import Table

from rocketsim_cli.cli.boundary import fail
from rocketsim_cli.cli.render import make_console

console = make_console()
DEFAULT_ALTITUDES = "0,2,6,10,50,100,200,500,1000,2000,5000,10000,20000,50000,80000"


def environment_records(cfg, heights):
    from rocketsim_cli.flight.build_environment import profiles_at, wind_model

    prof = profiles_at(cfg, heights)
    _, abl = wind_model(cfg)
    out = []
    for i, h in enumerate(prof["height_m"]):
        e, n = float(prof["wind_east_mps"][i]), float(prof["wind_north_mps"][i])
        speed = math.hypot(e, n)
        rec = {"altitude_m": float(h), "temperature_k": float(prof["temperature_k"][i]),
               "pressure_pa": float(prof["pressure_pa"][i]), "density_kgm3": float(prof["density_kgm3"][i]),
               "speed_of_sound_mps": float(prof["speed_of_sound_mps"][i]), "wind_east_mps": e, "wind_north_mps": n,
               "wind_speed_mps": speed, "wind_from_deg": (math.degrees(math.atan2(-e, -n)) % 360) if speed > 0 else 0.0}
        if abl is not None:
            from rocketsim_cli.environment.wind.abl import stability_class

            rec.update({"stability": abl.stability if abl.stability == "neutral" else stability_class(abl.obukhov_length_m),
                        "obukhov_length_m": abl.obukhov_length_m if math.isfinite(abl.obukhov_length_m) else None,
                        "friction_velocity_mps": abl.friction_velocity_mps, "abl_depth_m": abl.depth_m})
        out.append(rec)
    return out


def environment_command(file: Path = typer.Argument(..., help="config file"),
                        altitudes: str = typer.Option(DEFAULT_ALTITUDES, "--altitudes",
                                                      help="heights above the site [m], comma separated"),
                        set_: list[str] = typer.Option([], "--set", help="override a field: path=value"),
                        plot: Path = typer.Option(None, "--plot", help="write the profiles to this image"),
                        as_json: bool = typer.Option(False, "--json", help="print a JSON list")):
    """Atmosphere and wind profiles above the launch site."""
    from rocketsim_cli.config.issues import load_config

    cfg, _ = load_config(file, set_)
    try:
        heights = [float(a) for a in altitudes.split(",") if a.strip()]
    except ValueError:
        fail(f"--altitudes: expected numbers separated by commas, found {altitudes!r}")
    recs = environment_records(cfg, heights)
    if plot is not None:
        from rocketsim_cli.plots.environment import plot_environment

        top = max(max(heights), 1000.0)
        plot_environment(environment_records(cfg, np.unique(np.r_[np.geomspace(0.5, top, 300), 0.0])), plot,
                         cfg.name or "")
    if as_json:
        typer.echo(json.dumps(recs, indent=2))
        return
    t = Table(header_style="bold", title=f"{cfg.environment.atmosphere.model} atmosphere, "
                                         f"{cfg.environment.wind.model} wind")
    for col in ("height m", "T K", "p Pa", "rho kg/m^3", "a m/s", "wind m/s", "from deg", "east m/s", "north m/s"):
        t.add_column(col, justify="right")
    for r in recs:
        t.add_row(f"{r['altitude_m']:g}", f"{r['temperature_k']:.2f}", f"{r['pressure_pa']:.6g}",
                  f"{r['density_kgm3']:.5g}", f"{r['speed_of_sound_mps']:.2f}", f"{r['wind_speed_mps']:.3f}",
                  f"{r['wind_from_deg']:.1f}", f"{r['wind_east_mps']:.3f}", f"{r['wind_north_mps']:.3f}")
    console.print(t)
    if "stability" in recs[0]:
        r = recs[0]
        L = r["obukhov_length_m"]
        console.print(f"boundary layer: {r['stability']}, L = {'inf' if L is None else f'{L:g} m'}, "
                      f"u* = {r['friction_velocity_mps']:.4f} m/s, depth h = {r['abl_depth_m']:.1f} m")
