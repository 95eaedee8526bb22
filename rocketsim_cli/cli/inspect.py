"""`rocketsim inspect FILE`: mass, CM, CP, CNa, CD per configuration and component."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import typer
from rich.table import Table

from rocketsim_cli.cli.render import make_console

console = make_console()
RE_MACH03_PER_M = 1.225 * 0.3 * 340.294 / 1.7894e-5  # Reynolds number per metre at Mach 0.3, sea level (US 1976)


def inspection(cfg, asm) -> dict:
    from rocketsim_cli.design import drag as dragmod

    out = {"name": cfg.rocket.name, "gross_mass_kg": asm.gross_mass, "length_m": asm.length, "configurations": [],
           "events": [{"name": e.name, "time_s": e.time_s} for e in asm.events]}
    for i, conf in enumerate(asm.configurations):
        seg = next(s for s in asm.segments if s.configuration == i)
        cd03 = float(dragmod.cd_build_up(conf.drag_model, 0.3, RE_MACH03_PER_M)) if cfg.rocket.drag.model == "buildup" \
            else float(np.interp(0.3, dragmod.MACH_GRID, conf.cd_table[:, 0]))
        comps = []
        for p in conf.pieces:
            comps.append({"name": p.name, "mass_kg": p.mass, "cm_m": p.cm, "cp_m": p.cp if p.cna_area else None,
                          "cna": p.cna_area / conf.reference_area, "inertia_kgm2": p.inertia})
        for m in conf.motors:
            mm, xc, ii, _, _ = m.state(np.array([seg.t0 + 1e-9]))
            comps.append({"name": f"motor {m.name}", "mass_kg": float(mm[0]), "cm_m": float(xc[0]), "cp_m": None,
                          "cna": 0.0, "inertia_kgm2": float(ii[0])})
        out["configurations"].append({
            "name": conf.name, "start_event": conf.start_event, "start_time_s": seg.t0, "mass_kg": float(seg.mass[0]),
            "cm_m": float(seg.cm[0]), "cp_m": conf.cp, "cna": conf.cna,
            "static_margin_cal": float((conf.cp - seg.cm[0]) / conf.reference_diameter),
            "inertia_kgm2": float(seg.inertia[0]), "reference_area_m2": conf.reference_area,
            "reference_diameter_m": conf.reference_diameter, "length_m": conf.length, "cd_mach03": cd03,
            "components": comps})
    margins = [(s.t0, float(np.min((s.cp - s.cm) / math.sqrt(4 * s.reference_area[0] / math.pi))))
               for s in asm.segments]
    out["min_static_margin_cal"] = min(m for _, m in margins)
    out["static_margin_over_time"] = [{"time_s": t, "static_margin_cal": m} for t, m in margins]
    return out


def inspect_command(file: Path = typer.Argument(..., help="config file"),
                    set_: list[str] = typer.Option([], "--set", help="override a field: path=value"),
                    motors: list[Path] = typer.Option([], "--motors", help="extra motor folder or file"),
                    as_json: bool = typer.Option(False, "--json", help="print one JSON object"),
                    plot: Path = typer.Option(None, "--plot", help="write the properties over time (Fig. 6.1) here")):
    """The rocket's mass, CM, CP, CNa, static margin and CD, per configuration and per component."""
    from rocketsim_cli.config.issues import load_config
    from rocketsim_cli.flight.build_rocket import build_assembly

    cfg, _ = load_config(file, set_)
    from rocketsim_cli.flight.build_rocket import motor_library

    asm = build_assembly(cfg, motor_library(cfg, [str(m) for m in motors]))
    info = inspection(cfg, asm)
    if plot is not None:
        from rocketsim_cli.plots.properties import plot_properties

        plot_properties(asm, plot, cfg.name or cfg.rocket.name)
    if as_json:
        typer.echo(json.dumps(info, indent=2))
        return
    console.print(f"[bold]{info['name']}[/bold]: gross mass {info['gross_mass_kg'] * 1000:.2f} g, "
                  f"length {info['length_m'] * 100:.1f} cm, minimum static margin {info['min_static_margin_cal']:.2f} cal")
    t = Table(title="configurations", header_style="bold")
    for col in ("from", "t s", "mass g", "CM cm", "CP cm", "CNa", "margin cal", "I g m^2", "A ref cm^2", "length cm",
                "CD M0.3"):
        t.add_column(col, justify="right" if col != "from" else "left")
    for c in info["configurations"]:
        t.add_row(c["start_event"], f"{c['start_time_s']:.2f}", f"{c['mass_kg'] * 1000:.2f}", f"{c['cm_m'] * 100:.2f}",
                  f"{c['cp_m'] * 100:.2f}", f"{c['cna']:.3f}", f"{c['static_margin_cal']:.2f}",
                  f"{c['inertia_kgm2'] * 1000:.3f}", f"{c['reference_area_m2'] * 1e4:.2f}", f"{c['length_m'] * 100:.1f}",
                  f"{c['cd_mach03']:.3f}")
    console.print(t)
    for c in info["configurations"]:
        t = Table(title=f"components from {c['start_event']}", header_style="bold")
        for col in ("component", "mass g", "CM cm", "CP cm", "CNa", "I g m^2"):
            t.add_column(col, justify="right" if col != "component" else "left")
        for p in c["components"]:
            t.add_row(p["name"], f"{p['mass_kg'] * 1000:.2f}", f"{p['cm_m'] * 100:.2f}",
                      f"{p['cp_m'] * 100:.2f}" if p["cp_m"] is not None else "-", f"{p['cna']:.3f}",
                      f"{p['inertia_kgm2'] * 1000:.4f}")
        console.print(t)
    t = Table(title="events", header_style="bold")
    t.add_column("t s", justify="right")
    t.add_column("event")
    for e in info["events"]:
        t.add_row(f"{e['time_s']:.3f}", e["name"])
    console.print(t)
