"""`rocketsim sensitivity FILE`: one parameter at a time (thesis Table 7.3) and variance shares."""

from __future__ import annotations

from pathlib import Path

import typer

from rocketsim_cli.cli import options as opt

EXAMPLE = "Example: rocketsim sensitivity configs/thesis/hpr-dispersion.yaml --runs 1000 --plot"


def sensitivity_command(file: Path = opt.config_file("config file with a dispersion: section"),
                        runs: int = typer.Option(None, "--runs", metavar="N", show_default=False, min=1,
                                                 help="samples of the full run for the variance shares "
                                                      "[default: dispersion.runs]"),
                        seed: int = opt.seed(),
                        workers: int = opt.workers(),
                        serial: bool = opt.serial(),
                        as_json: bool = opt.as_json("both tables"),
                        plot: bool = opt.plot("the variance-share bar chart"),
                        fmt: str = opt.figure_format(),
                        out: Path = opt.out_dir(),
                        set_: list[str] = opt.overrides(),
                        motors: list[Path] = opt.motor_folders()):
    """Landing mean and spread per parameter, each varied alone, and each one's share of the full variance.

    One at a time, each parameter is drawn dispersion.one_at_a_time_samples times (default 20) with the others
    held at their means; the shares come from a full run of --runs samples."""
    from rich.table import Table

    from rocketsim_cli.api import load
    from rocketsim_cli.cli.render import console as _console
    from rocketsim_cli.dispersion.sensitivity import one_at_a_time, variance_shares
    from rocketsim_cli.io.json_summary import summary_json

    opt.check_format(fmt)
    console = _console()
    if plot:
        from rocketsim_cli.io.atomic import ensure_folder

        ensure_folder(out)  # before the flights
    case = load(file, set_, motors, origin="--set")
    if case.config.dispersion is None:
        from rocketsim_cli.cli.boundary import fail

        fail(f"{file}: expected a dispersion: section (the parameters to vary), found none")
    if seed is not None:
        case = case.with_overrides({"dispersion.seed": seed}, origin="--seed")
    executor = "serial" if serial else "processes"
    oat = one_at_a_time(case.document, case.config, executor, workers, motors=case.motors)
    full = case.dispersion(runs, executor=executor, workers=workers).result
    shares = variance_shares(full)
    if plot:
        from rocketsim_cli.plots.dispersion import figure_sensitivity
        from rocketsim_cli.plots.style import finish

        path = out / f"{case.stem}-sensitivity.{fmt}"
        finish(figure_sensitivity(shares), path, case.name)
        if not as_json:
            console.print(f"wrote {path}")
    if as_json:
        typer.echo(summary_json({"one_at_a_time": oat, "variance_shares": shares, "runs": full.runs}))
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
