"""`rocketsim dispersion FILE`: Monte Carlo landing dispersion."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn
from rich.table import Table

from rocketsim_cli.cli.render import make_console

console = make_console()


def dispersion_command(file: Path = typer.Argument(..., help="config file with a dispersion: section"),
                       runs: int = typer.Option(None, "--runs", help="number of samples (default: the config's)"),
                       seed: int = typer.Option(None, "--seed", help="master seed (default: the config's)"),
                       workers: int = typer.Option(None, "--workers", help="local processes (default: all cores)"),
                       serial: bool = typer.Option(False, "--serial", help="run in this process"),
                       scheduler: str = typer.Option(None, "--scheduler", help="Dask scheduler, tcp://host:8786"),
                       dask_local: bool = typer.Option(False, "--dask-local", help="start a Dask LocalCluster"),
                       out: Path = typer.Option(Path("out"), "--out", help="folder for the result files"),
                       resume: bool = typer.Option(False, "--resume", help="continue from the checkpoint in --out"),
                       as_json: bool = typer.Option(False, "--json", help="print the results as one JSON object"),
                       set_: list[str] = typer.Option([], "--set", help="override a field: path=value"),
                       motors: list[Path] = typer.Option([], "--motors", help="extra motor folder or file"),
                       plot: bool = typer.Option(False, "--plot", help="draw the dispersion figures into --out"),
                       kml: bool = typer.Option(False, "--kml", help="write the ellipses as KML into --out"),
                       keep_trajectories: int = typer.Option(0, "--keep-trajectories",
                                                             help="store the full trajectories of the first N "
                                                                  "samples in the HDF5 file")):
    """Fly the samples of FILE's dispersion: landing mean, ellipses, apogee statistics; HDF5 and CSV."""
    import yaml

    from rocketsim_cli.config.issues import load_config
    from rocketsim_cli.config.loader import apply_overrides, load_document
    from rocketsim_cli.dispersion.batch import run_dispersion
    from rocketsim_cli.io.dispersion_files import write_dispersion_csv, write_dispersion_hdf5

    cfg, doc = load_config(file, set_)
    if set_:
        doc = apply_overrides(load_document(file), set_)
    executor = "serial" if serial else ("dask" if (scheduler or dask_local) else "processes")
    stem = file.name.rsplit(".", 1)[0]
    checkpoint = out / f"{stem}.dispersion.checkpoint.h5"
    progress = Progress(TextColumn("flights"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[rate]}"),
                        TimeRemainingColumn(), console=console, disable=as_json, transient=True)
    import time

    t0 = time.perf_counter()
    with progress:
        task = progress.add_task("fly", total=runs or (cfg.dispersion.runs if cfg.dispersion else 0), rate="")

        def report(done, total):
            rate = done / max(time.perf_counter() - t0, 1e-9)
            progress.update(task, completed=done, total=total, rate=f"{rate:,.0f} flights/s")

        result = run_dispersion(doc, cfg, runs, seed, executor, workers, scheduler, checkpoint, resume, report,
                                [str(m) for m in motors])
    site = {"latitude_deg": cfg.site.latitude, "longitude_deg": cfg.site.longitude, "altitude_m": cfg.site.altitude}
    trajectories = []
    if keep_trajectories > 0:
        from rocketsim_cli.dispersion.batch import sample_trajectories

        trajectories = sample_trajectories(doc, cfg, result, keep_trajectories, [str(m) for m in motors])
    write_dispersion_hdf5(result, out / f"{stem}.dispersion.h5", yaml.safe_dump(doc.data, sort_keys=False), site,
                          trajectories)
    if plot:
        from rocketsim_cli.plots.dispersion import plot_dispersion

        plot_dispersion(result.column("landing_east_m"), result.column("landing_north_m"),
                        result.column("apogee_m"), result.column("landing_distance_m"), result.statistics, out,
                        result.name)
    if kml:
        from rocketsim_cli.io.kml import dispersion_kml, write_kml

        write_kml(dispersion_kml(result.name, result.statistics, site), out / f"{stem}.dispersion.kml")
    write_dispersion_csv(result, out / f"{stem}.dispersion.csv")
    checkpoint.unlink(missing_ok=True)
    st = result.statistics
    land = st["landing"]
    apo = st["summary"].get("apogee_m", {})
    summary = {"name": result.name, "runs": result.runs, "failures": len(result.failures),
               "failure_reasons": sorted({s for _, s in result.failures}),
               "landing_mean_east_m": land.get("mean_east_m"), "landing_mean_north_m": land.get("mean_north_m"),
               "landing_std_east_m": land.get("std_east_m"), "landing_std_north_m": land.get("std_north_m"),
               "ellipses": land.get("ellipses", []), "max_landing_distance_m": land.get("max_distance_m"),
               "apogee_mean_m": apo.get("mean"), "apogee_std_m": apo.get("std"),
               "apogee_p05_m": apo.get("p05"), "apogee_p95_m": apo.get("p95"),
               "outside_recovery_area": st.get("outside_recovery_area"),
               "elapsed_s": result.elapsed_s, "flights_per_s": result.runs / max(result.elapsed_s, 1e-9),
               "executor": executor, "seed": result.seed}
    for e in summary["ellipses"]:
        summary[f"ellipse{int(round(e['level'] * 100))}_semi_major_m"] = e["semi_major_m"]
    if as_json:
        typer.echo(json.dumps(summary, indent=2))
        return
    t = Table(title=f"{result.name}: {result.runs} flights in {result.elapsed_s:.1f} s "
                    f"({summary['flights_per_s']:,.0f}/s, {executor})", header_style="bold", show_header=False)
    t.add_column("quantity")
    t.add_column("value", justify="right")
    t.add_row("landing mean east / north", f"{land.get('mean_east_m', float('nan')):.1f} m / "
                                           f"{land.get('mean_north_m', float('nan')):.1f} m")
    t.add_row("landing std east / north", f"{land.get('std_east_m', float('nan')):.1f} m / "
                                          f"{land.get('std_north_m', float('nan')):.1f} m")
    for e in summary["ellipses"]:
        t.add_row(f"{e['level'] * 100:.0f} % ellipse (axes, azimuth)",
                  f"{2 * e['semi_major_m']:.0f} m x {2 * e['semi_minor_m']:.0f} m, {e['azimuth_deg']:.1f} deg")
    t.add_row("largest landing distance", f"{summary['max_landing_distance_m'] or float('nan'):.0f} m")
    t.add_row("apogee mean ± std", f"{summary['apogee_mean_m'] or float('nan'):.1f} ± "
                                   f"{summary['apogee_std_m'] or float('nan'):.1f} m")
    if summary["outside_recovery_area"] is not None:
        t.add_row("P(outside recovery area)", f"{summary['outside_recovery_area'] * 100:.2f} %")
    t.add_row("failed samples", str(summary["failures"]))
    console.print(t)
    for r in summary["failure_reasons"][:5]:
        console.print(f"[yellow]failure:[/yellow] {r}")
    console.print(f"wrote {out / (stem + '.dispersion.h5')} and {out / (stem + '.dispersion.csv')}")
