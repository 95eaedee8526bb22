"""`rocketsim fly FILE`: one flight from the rail to the ground."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.table import Table

from rocketsim_cli.cli.exit_codes import ExitStatus
from rocketsim_cli.cli.render import make_console

console = make_console()


def _fmt(v, unit="", scale=1.0, digits=2):
    if v is None:
        return "-"
    return f"{v * scale:.{digits}f} {unit}".strip()


def print_summary(s: dict, events) -> None:
    t = Table(title=s["name"], header_style="bold", show_header=False)
    t.add_column("quantity")
    t.add_column("value", justify="right")
    rows = [
        ("apogee (above ground)", _fmt(s["apogee_m"], "m", digits=1)),
        ("time to apogee", _fmt(s["apogee_time_s"], "s")),
        ("max speed", _fmt(s["max_speed_mps"], "m/s", digits=1)),
        ("max Mach", _fmt(s["max_mach"], "", digits=3)),
        ("max acceleration", _fmt(s["max_acceleration_mps2"], "m/s^2", digits=1)),
        ("max dynamic pressure", _fmt(s["max_dynamic_pressure_pa"], "Pa", digits=0)),
        ("rail exit speed", _fmt(s["rail_exit_speed_mps"], "m/s", digits=2)),
        ("static margin at rail exit", _fmt(s["static_margin_rail_exit_cal"], "cal")),
        ("min static margin (ascent)", _fmt(s["min_static_margin_cal"], "cal")),
        ("optimum delay after burnout", _fmt(s["optimum_delay_s"], "s")),
        ("descent speed at landing", _fmt(s["descent_speed_mps"], "m/s")),
        ("landing time", _fmt(s["landing_time_s"], "s", digits=1)),
        ("landing east / north", f"{_fmt(s['landing_east_m'], 'm', digits=1)} / {_fmt(s['landing_north_m'], 'm', digits=1)}"),
        ("landing distance", _fmt(s["landing_distance_m"], "m", digits=1)),
        ("landing lat / lon", f"{_fmt(s['landing_latitude_deg'], 'deg', digits=6)} / "
                              f"{_fmt(s['landing_longitude_deg'], 'deg', digits=6)}"),
    ]
    for r in rows:
        t.add_row(*r)
    console.print(t)
    e = Table(header_style="bold", title="events")
    e.add_column("t s", justify="right")
    e.add_column("event")
    e.add_column("altitude m", justify="right")
    for ev in events:
        e.add_row(f"{ev.time_s:.3f}", ev.name, f"{ev.altitude_m:.1f}")
    console.print(e)


def fly_command(file: Path = typer.Argument(..., help="config file"),
                out: Path = typer.Option(Path("out"), "--out", help="folder for the result files"),
                hdf5: bool = typer.Option(None, "--hdf5/--no-hdf5", help="write RESULT.h5 (default: config)"),
                csv: bool = typer.Option(None, "--csv/--no-csv", help="write RESULT.csv (default: config)"),
                as_json: bool = typer.Option(False, "--json", help="print the summary as one JSON object"),
                set_: list[str] = typer.Option([], "--set", help="override a field: path=value"),
                motors: list[Path] = typer.Option([], "--motors", help="extra motor folder or file"),
                plot: bool = typer.Option(False, "--plot", help="draw the flight figures into --out"),
                kml: bool = typer.Option(False, "--kml", help="write NAME.kml for Google Earth into --out")):
    """Fly the rocket of FILE: summary table, HDF5 and CSV files; exit 3 if the flight cannot complete."""
    from rocketsim_cli.config.issues import load_config
    from rocketsim_cli.flight.build import build_flight_model
    from rocketsim_cli.flight.solve import solve
    from rocketsim_cli.io.json_summary import summary_json

    cfg, doc = load_config(file, set_)
    from rocketsim_cli.flight.build_rocket import motor_library

    model = build_flight_model(cfg, motor_library(cfg, [str(m) for m in motors]))
    import yaml

    result = solve(model, yaml.safe_dump(doc.data, sort_keys=False))
    stem = file.name.rsplit(".", 1)[0]
    written = []
    if hdf5 if hdf5 is not None else cfg.simulation.outputs.hdf5:
        from rocketsim_cli.io.hdf5 import write_hdf5

        write_hdf5(result, out / f"{stem}.h5")
        written.append(out / f"{stem}.h5")
    if csv if csv is not None else cfg.simulation.outputs.csv:
        from rocketsim_cli.io.csv_writer import write_csv

        write_csv(result, out / f"{stem}.csv")
        written.append(out / f"{stem}.csv")
    if plot:
        from rocketsim_cli.plots.flight import plot_flight

        written += plot_flight(result, out)
    if kml:
        from rocketsim_cli.io.kml import flight_kml, write_kml

        write_kml(flight_kml(result), out / f"{stem}.kml")
        written.append(out / f"{stem}.kml")
    if as_json:
        typer.echo(summary_json(result.summary))
    else:
        print_summary(result.summary, result.events)
        for w in written:
            console.print(f"wrote {w}")
    if not result.complete:
        from rocketsim_cli.cli.boundary import err_console

        err_console.print(f"[red]flight incomplete:[/red] {result.reason} (t = {result.series['time'][-1]:.2f} s); "
                          "the files written are marked incomplete")
        raise typer.Exit(int(ExitStatus.SIMULATION_FAILED))
