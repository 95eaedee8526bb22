"""`rocketsim sensitivity FILE`: one parameter at a time (thesis Table 7.3) and variance shares."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.table import Table

from rocketsim_cli.cli.render import make_console

console = make_console()


def sensitivity_command(file: Path = typer.Argument(..., help="config file with a dispersion: section"),
                        runs: int = typer.Option(None, "--runs", help="samples of the full run for the shares"),
                        workers: int = typer.Option(None, "--workers", help="local processes"),
                        serial: bool = typer.Option(False, "--serial", help="run in this process"),
                        as_json: bool = typer.Option(False, "--json", help="print JSON"),
                        plot: Path = typer.Option(None, "--plot", help="write the variance-share bar chart here"),
                        set_: list[str] = typer.Option([], "--set", help="override a field: path=value")):
    """Landing mean and spread per parameter, each varied alone, and each one's share of the full variance."""
    from rocketsim_cli.config.issues import load_config
    from rocketsim_cli.config.loader import apply_overrides, load_document
    from rocketsim_cli.dispersion.batch import run_dispersion
    from rocketsim_cli.dispersion.sensitivity import one_at_a_time, variance_shares

    cfg, doc = load_config(file, set_)
    if set_:
        doc = apply_overrides(load_document(file), set_)
    executor = "serial" if serial else "processes"
    oat = one_at_a_time(doc, cfg, executor, workers)
    full = run_dispersion(doc, cfg, runs, executor=executor, workers=workers)
    shares = variance_shares(full)
    if plot is not None:
        from rocketsim_cli.plots.dispersion import figure_sensitivity
        from rocketsim_cli.plots.style import finish

        finish(figure_sensitivity(shares), plot, cfg.name or "")
    if as_json:
        typer.echo(json.dumps({"one_at_a_time": oat, "variance_shares": shares, "runs": full.runs}, indent=2))
        return
    t = Table(title="one parameter at a time (thesis Table 7.3; east/north, not the thesis's south/east)",
              header_style="bold")
    for col in ("parameter", "distribution", "n", "mean east m", "mean north m", "std east m", "std north m"):
        t.add_column(col, justify="left" if col in ("parameter", "distribution") else "right")
    for r in oat:
        t.add_row(r["parameter"], r["distribution"], str(r["samples"]), f"{r['mean_east_m']:.1f}",
                  f"{r['mean_north_m']:.1f}", f"{r['std_east_m']:.3f}", f"{r['std_north_m']:.3f}")
    console.print(t)
    s = Table(title=f"share of the variance in a full run of {full.runs} flights (standardized regression)",
              header_style="bold")
    keys = [k for k in shares[0] if k.startswith("share_")] if shares else []
    s.add_column("parameter")
    for k in keys:
        s.add_column(k.removeprefix("share_"), justify="right")
    for r in shares:
        s.add_row(r["parameter"], *(f"{r[k] * 100:.1f} %" for k in keys))
    console.print(s)
