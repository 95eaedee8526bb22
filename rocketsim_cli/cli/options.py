"""The options every subcommand spells the same way: one definition each, so `--plot` or `--out` means the same
thing everywhere (a flag draws the figures into `--out`; `--out` is a folder)."""

from __future__ import annotations

from pathlib import Path

import typer


def config_file(help: str = "config file (.yaml, .yml or .toml)"):
    return typer.Argument(..., metavar="FILE", help=help, show_default=False)


def out_dir(default: str = "out"):
    return typer.Option(Path(default), "--out", metavar="DIR", help="folder for the result files and figures")


def overrides():
    return typer.Option([], "--set", metavar="PATH=VALUE", show_default=False,
                        help="override a config field, e.g. --set site.rail.length=2m (repeatable)")


def motor_folders():
    return typer.Option([], "--motors", metavar="PATH", show_default=False,
                        help="extra motor folder or .eng/.rse file (repeatable)")


def as_json(what: str = "the result"):
    return typer.Option(False, "--json", help=f"print {what} as one JSON object instead of tables")


def plot(what: str = "the figures"):
    return typer.Option(False, "--plot", help=f"draw {what} into --out")


def figure_format():
    return typer.Option("png", "--format", metavar="png|svg|pdf", help="file format of the figures")


def kml(what: str = "the result"):
    return typer.Option(False, "--kml", help=f"write {what} as KML for Google Earth into --out")


def seed(what: str = "the config's dispersion seed"):
    return typer.Option(None, "--seed", metavar="INT", help=f"master seed [default: {what}]", show_default=False)


def workers():
    return typer.Option(None, "--workers", metavar="N", help="local processes [default: all cores]",
                        show_default=False)


def serial():
    return typer.Option(False, "--serial", help="run in this process (no worker processes)")


def overwrite():
    return typer.Option(False, "--overwrite",
                        help="replace result files in --out even if another config wrote them")


def check_format(fmt: str) -> None:
    from rocketsim_cli.cli.boundary import fail

    if fmt not in ("png", "svg", "pdf"):
        fail(f"--format: expected png, svg or pdf, found {fmt!r}")
