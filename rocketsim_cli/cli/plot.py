"""`rocketsim plot RESULT.h5...` and `rocketsim export RESULT.h5 --kml`."""

from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.cli.boundary import fail
from rocketsim_cli.cli.render import make_console

console = make_console()


def _kind(path: Path) -> str:
    import h5py

    try:
        with h5py.File(path, "r") as f:
            return "dispersion" if "dispersion" in f else "flight" if "flight" in f else "unknown"
    except OSError:
        return "unknown"


def make_plots(paths: list[Path], out: Path, fmt: str, only: list[str] | None) -> list[Path]:
    from rocketsim_cli.io.dispersion_files import read_dispersion_hdf5
    from rocketsim_cli.io.hdf5 import read_hdf5
    from rocketsim_cli.plots.dispersion import plot_dispersion
    from rocketsim_cli.plots.flight import figure_compare, plot_flight
    from rocketsim_cli.plots.style import finish

    written, flights = [], []
    for p in paths:
        kind = _kind(p)
        if kind == "flight":
            r = read_hdf5(p)
            flights.append(r)
            written += plot_flight(r, out, fmt, only)
        elif kind == "dispersion":
            d = read_dispersion_hdf5(p)
            written += plot_dispersion(d["east"], d["north"], d["apogee"], d["distance"], d["statistics"], out,
                                       d["name"], fmt, only)
        else:
            fail(f"{p}: not a rocketsim result file (HDF5 with /flight or /dispersion)")
    if len(flights) > 1 and (not only or "compare" in only):
        path = out / f"compare.{fmt}"
        finish(figure_compare(flights), path, "comparison")
        written.append(path)
    return written


def plot_command(results: list[Path] = typer.Argument(..., help="result files (.h5) of fly or dispersion"),
                 out: Path = typer.Option(Path("out"), "--out", help="folder for the figures"),
                 fmt: str = typer.Option("png", "--format", help="png, svg or pdf"),
                 only: str = typer.Option(None, "--only", help="comma-separated figure names (trajectory, profile, "
                                                               "ground_track, flight_data, properties, environment, "
                                                               "landing, density, histograms, compare)")):
    """Figures from stored results; several flights are also overlaid in one comparison figure."""
    if fmt not in ("png", "svg", "pdf"):
        fail(f"--format: expected png, svg or pdf, found {fmt!r}")
    for p in results:
        if not p.exists():
            fail(f"{p}: no such file")
    written = make_plots(results, out, fmt, only.split(",") if only else None)
    for w in written:
        console.print(f"wrote {w}")


def export_command(result: Path = typer.Argument(..., help="a result file (.h5) of fly or dispersion"),
                   kml: Path = typer.Option(None, "--kml", help="write KML for Google Earth here"),
                   out: Path = typer.Option(None, "--out", help="folder (default: next to the result)")):
    """Export a stored result: KML with the trajectory, events and landing ellipses."""
    from rocketsim_cli.io.kml import dispersion_kml, flight_kml, write_kml

    kind = _kind(result)
    target = kml or (out or result.parent) / (result.name.rsplit(".", 1)[0] + ".kml")
    if kind == "flight":
        from rocketsim_cli.io.hdf5 import read_hdf5

        write_kml(flight_kml(read_hdf5(result)), target)
    elif kind == "dispersion":
        from rocketsim_cli.io.dispersion_files import read_dispersion_hdf5

        d = read_dispersion_hdf5(result)
        write_kml(dispersion_kml(d["name"], d["statistics"], d["site"]), target)
    else:
        fail(f"{result}: not a rocketsim result file")
    console.print(f"wrote {target}")
