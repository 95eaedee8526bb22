"""`rocketsim inspect FILE`: mass, CM, CP, CNa, CD per configuration and component."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from rocketsim_cli.cli import options as opt

EXAMPLE = "Example: rocketsim inspect configs/thesis/hpr.yaml --plot --out out/"


def inspect_command(file: Path = opt.config_file(),
                    set_: list[str] = opt.overrides(),
                    motors: list[Path] = opt.motor_folders(),
                    as_json: bool = opt.as_json("the report"),
                    plot: bool = opt.plot("the properties over time (thesis Fig. 6.1)"),
                    fmt: str = opt.figure_format(),
                    out: Path = opt.out_dir()):
    """The rocket's mass, CM, CP, CNa, static margin and CD, per configuration and per component."""
    from rich.table import Table

    from rocketsim_cli.api import load
    from rocketsim_cli.cli.render import console as _console, print_warnings

    opt.check_format(fmt)
    console = _console()
    case = load(file, set_, motors, origin="--set")
    asm = case.assembly()
    info = case.inspect()
    print_warnings(asm.warnings)
    if plot:
        from rocketsim_cli.plots.properties import plot_properties

        path = out / f"{case.stem}-design.{fmt}"  # not -properties: that is fly's figure of the flight
        plot_properties(asm, path, case.name)
        if not as_json:
            console.print(f"wrote {path}")
    if as_json:
        typer.echo(json.dumps(info, indent=2))
        return
    console.print(f"[bold]{info['name']}[/bold]: gross mass {info['gross_mass_kg'] * 1000:.2f} g, "
                  f"length {info['length_m'] * 100:.1f} cm, minimum static margin over the burn "
                  f"{info['min_static_margin_cal']:.2f} cal (from lift-off; `fly` reports it from rail exit, "
                  "at the flight's Mach numbers)")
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
