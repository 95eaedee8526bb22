"""`rocketsim motors search TEXT` and `rocketsim motors show NAME`."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from rocketsim_cli.cli import options as opt
from rocketsim_cli.cli.boundary import guarded
from rocketsim_cli.cli.render import console

app = typer.Typer(help="The motor library: search and show thrust curves.", no_args_is_help=True,
                  rich_markup_mode=None)


def motor_record(entry) -> dict:
    from rocketsim_cli.propulsion.designation import impulse_class

    d = entry.data
    return {
        "manufacturer": entry.manufacturer, "designation": d.designation,
        "impulse_class": impulse_class(d.total_impulse_ns), "total_impulse_ns": round(d.total_impulse_ns, 4),
        "average_thrust_n": round(d.average_thrust_n, 4), "max_thrust_n": round(d.max_thrust_n, 4),
        "burn_time_s": round(d.burn_time_s, 4), "diameter_m": d.diameter_m, "length_m": d.length_m,
        "propellant_mass_kg": d.propellant_mass_kg, "total_mass_kg": d.total_mass_kg, "delays_s": d.delays_s,
        "source": d.source,
    }


def _library(motors: list[Path]):
    from rocketsim_cli.propulsion.library import MotorLibrary

    return MotorLibrary([str(m) for m in motors])


def _table(records: list[dict]):
    from rich.table import Table

    t = Table(show_header=True, header_style="bold")
    for col in ("manufacturer", "designation", "class", "I tot N s", "F avg N", "t burn s", "dia mm", "len mm",
                "prop g", "total g", "delays s"):
        t.add_column(col, justify="left" if col in ("manufacturer", "designation", "delays s") else "right")
    for r in records:
        t.add_row(r["manufacturer"], r["designation"], r["impulse_class"], f"{r['total_impulse_ns']:.2f}",
                  f"{r['average_thrust_n']:.2f}", f"{r['burn_time_s']:.3f}", f"{r['diameter_m']*1000:.0f}",
                  f"{r['length_m']*1000:.0f}", f"{r['propellant_mass_kg']*1000:.1f}",
                  f"{r['total_mass_kg']*1000:.1f}", "-".join(f"{x:g}" for x in r["delays_s"]) or "-")
    return t


@app.command("search", epilog='Examples: rocketsim motors search D12; rocketsim motors search 54 (54 mm motors)')
@guarded
def search(text: str = typer.Argument("", metavar="TEXT",
                                      help="part of a name or an impulse class (D, M1550); a number, or a "
                                           "number with mm, is a diameter in millimetres; empty lists all"),
           motors: list[Path] = opt.motor_folders(),
           as_json: bool = opt.as_json("the motors (a list)")):
    """Find motors by name, manufacturer, class or diameter."""
    records = [motor_record(e) for e in _library(motors).search(text)]
    if as_json:
        typer.echo(json.dumps(records, indent=2))
        return
    console().print(_table(records))
    console().print(f"{len(records)} motor{'s' if len(records) != 1 else ''}")


def text_plot(t, f, width: int = 60, height: int = 12) -> str:
    import numpy as np

    grid = np.linspace(0, t[-1], width)
    vals = np.interp(grid, t, f)
    top = vals.max() or 1.0
    rows = []
    for level in range(height, 0, -1):
        thr = top * (level - 0.5) / height
        label = f"{top * level / height:8.1f} |" if level in (height, height // 2, 1) else " " * 9 + "|"
        rows.append(label + "".join("#" if v >= thr else " " for v in vals))
    rows.append(" " * 9 + "+" + "-" * width)
    rows.append(" " * 10 + f"0 s{'':{width - 12}}{t[-1]:.2f} s   (thrust N vs time)")
    return "\n".join(rows)


@app.command("show", epilog='Example: rocketsim motors show "AeroTech M1550R" --plot --out out/')
@guarded
def show(name: str = typer.Argument(..., metavar="NAME", help="designation, e.g. 'Estes D12-5' or 'M1550R'"),
         motors: list[Path] = opt.motor_folders(),
         plot: bool = opt.plot("the thrust curve"),
         fmt: str = opt.figure_format(),
         out: Path = opt.out_dir(),
         as_json: bool = opt.as_json("the motor and its curve")):
    """One motor: its data and thrust curve."""
    entry, _ = _library(motors).find(name)
    rec = motor_record(entry)
    rec["curve"] = [[float(a), float(b)] for a, b in zip(entry.data.time_s, entry.data.thrust_n)]
    if as_json:
        typer.echo(json.dumps(rec, indent=2))
    else:
        console().print(_table([rec]))
        console().print(text_plot(entry.data.time_s, entry.data.thrust_n), markup=False)
        console().print(f"source: {rec['source']}")
    if plot:
        import re

        from rocketsim_cli.plots.motor import plot_thrust_curve

        opt.check_format(fmt)
        path = out / (re.sub(r"[^A-Za-z0-9_-]+", "-", entry.label).strip("-") + f"-thrust.{fmt}")
        plot_thrust_curve(entry, path)
        if not as_json:
            console().print(f"wrote {path}")
