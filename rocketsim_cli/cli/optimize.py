"""`rocketsim optimize FILE`: the best design within bounds (thesis section 7.3)."""

from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.cli import options as opt
from rocketsim_cli.cli.boundary import fail

EXAMPLE = "Example: rocketsim optimize configs/thesis/hpr-optimize.yaml --budget 100 --plot"


def optimize_command(file: Path = opt.config_file("config file with an optimize: section"),
                     budget: int = typer.Option(None, "--budget", metavar="N", show_default=False,
                                                help="most flights the optimizer may fly "
                                                     "[default: optimize.max_evaluations, 200]"),
                     seed: int = opt.seed("optimize.seed, for differential evolution"),
                     as_json: bool = opt.as_json("every evaluation and the best design"),
                     plot: bool = opt.plot("the altitude traces (thesis Fig. 7.4)"),
                     fmt: str = opt.figure_format(),
                     out: Path = opt.out_dir(),
                     set_: list[str] = opt.overrides(),
                     motors: list[Path] = opt.motor_folders()):
    """Vary the optimize: parameters within their bounds; print every evaluation and the best design."""
    from rich.table import Table

    from rocketsim_cli.api import load
    from rocketsim_cli.cli.render import console as _console
    from rocketsim_cli.dispersion.optimize import optimize_design
    from rocketsim_cli.io.json_summary import summary_json

    opt.check_format(fmt)
    console = _console()
    if plot:
        from rocketsim_cli.io.atomic import ensure_folder

        ensure_folder(out)  # before the flights
    case = load(file, set_, motors, origin="--set")
    if case.config.optimize is None:
        fail(f"{file}: expected an optimize: section (parameters with bounds and an objective)")
    extra = {k: v for k, v in (("optimize.max_evaluations", budget), ("optimize.seed", seed)) if v is not None}
    if extra:
        case = case.with_overrides(extra, origin="--budget/--seed")
    case.check_sections()
    res = optimize_design(case.document, case.config, keep_series=plot, motors=case.motors)
    names = [f"{p[0]} ({p[1] or 'as in the config'})" for p in res.parameters]
    if plot:
        from rocketsim_cli.plots.dispersion import plot_optimization

        path = out / f"{case.stem}-optimization.{fmt}"
        plot_optimization(res, path, case.name)
        if not as_json:
            console.print(f"wrote {path}")
    if as_json:
        typer.echo(summary_json({"objective": res.objective, "parameters": names,
                                 "evaluations": [{"x": e.x, "apogee_m": e.apogee_m,
                                                  "landing_distance_m": e.landing_distance_m, "status": e.status}
                                                 for e in res.evaluations],
                                 "best": None if res.best is None else {
                                     "x": res.best.x, "apogee_m": res.best.apogee_m,
                                     "landing_distance_m": res.best.landing_distance_m}}))
        return
    t = Table(title=f"{len(res.evaluations)} evaluations, objective {res.objective}", header_style="bold")
    for n in names:
        t.add_column(n, justify="right")
    t.add_column("apogee m", justify="right")
    t.add_column("landing distance m", justify="right")
    t.add_column("status")
    for e in sorted(res.evaluations, key=lambda e: e.objective)[:30]:
        t.add_row(*(f"{v:.4g}" for v in e.x), _num(e.apogee_m), _num(e.landing_distance_m), e.status)
    console.print(t)
    if res.best is not None:
        b = res.best
        result = (f"landing distance {b.landing_distance_m:.1f} m (apogee {b.apogee_m:.1f} m)"
                  if res.objective == "minimize_landing_distance" else f"apogee {b.apogee_m:.1f} m")
        console.print("best: " + ", ".join(f"{n} = {v:.4g}" for n, v in zip(names, b.x)) + f" -> {result}")
    else:
        from rocketsim_cli.cli.exit_codes import ExitStatus

        reasons = sorted({e.status for e in res.evaluations})
        fail(f"no design flew: {reasons[0] if reasons else 'none evaluated'}", ExitStatus.SIMULATION_FAILED)


def _num(v: float, digits: int = 1) -> str:
    import math

    return f"{v:.{digits}f}" if math.isfinite(v) else "-"
