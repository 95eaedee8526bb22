"""`rocketsim optimize FILE`: the best design within bounds (thesis section 7.3)."""

from __future__ import annotations

import json
from pathlib import Path

import typer
from rich.table import Table

from rocketsim_cli.cli.boundary import fail
from rocketsim_cli.cli.render import make_console

console = make_console()


def optimize_command(file: Path = typer.Argument(..., help="config file with an optimize: section"),
                     as_json: bool = typer.Option(False, "--json", help="print JSON"),
                     plot: Path = typer.Option(None, "--plot", help="write the altitude traces (Fig. 7.4) here"),
                     set_: list[str] = typer.Option([], "--set", help="override a field: path=value")):
    """Vary the optimize: parameters within their bounds; print every evaluation and the best design."""
    from rocketsim_cli.config.issues import load_config
    from rocketsim_cli.config.loader import apply_overrides, load_document
    from rocketsim_cli.dispersion.optimize import optimize_design

    cfg, doc = load_config(file, set_)
    if cfg.optimize is None:
        fail(f"{file}: expected an optimize: section (parameters with bounds and an objective)")
    if set_:
        doc = apply_overrides(load_document(file), set_)
    res = optimize_design(doc, cfg, keep_series=plot is not None)
    names = [f"{p[0]} ({p[1] or 'config units'})" for p in res.parameters]
    if plot is not None:
        from rocketsim_cli.plots.dispersion import plot_optimization

        plot_optimization(res, plot, cfg.name or "")
    if as_json:
        typer.echo(json.dumps({"objective": res.objective, "parameters": names,
                               "evaluations": [{"x": e.x, "apogee_m": e.apogee_m, "landing_distance_m":
                                                e.landing_distance_m, "status": e.status} for e in res.evaluations],
                               "best": None if res.best is None else {"x": res.best.x, "apogee_m": res.best.apogee_m,
                                                                      "landing_distance_m":
                                                                          res.best.landing_distance_m}}, indent=2))
        return
    t = Table(title=f"{len(res.evaluations)} evaluations, objective {res.objective}", header_style="bold")
    for n in names:
        t.add_column(n, justify="right")
    t.add_column("apogee m", justify="right")
    t.add_column("landing distance m", justify="right")
    t.add_column("status")
    for e in sorted(res.evaluations, key=lambda e: e.objective)[:30]:
        t.add_row(*(f"{v:.4g}" for v in e.x), f"{e.apogee_m:.1f}", f"{e.landing_distance_m:.1f}", e.status)
    console.print(t)
    if res.best is not None:
        console.print("best: " + ", ".join(f"{n} = {v:.4g}" for n, v in zip(names, res.best.x))
                      + f" -> apogee {res.best.apogee_m:.1f} m")
