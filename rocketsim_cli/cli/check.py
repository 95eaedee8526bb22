"""`rocketsim check PATH...`: regression of config suites (CI)."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from rocketsim_cli.cli.exit_codes import ExitStatus

EXAMPLE = "Example: rocketsim check configs/ --junit check.xml"


def check_command(paths: list[Path] = typer.Argument(..., metavar="PATH...", show_default=False,
                                                     help="configs or folders to search"),
                  k: str = typer.Option(None, "-k", metavar="PATTERN", show_default=False,
                                        help="only configs whose path matches this regular expression"),
                  junit: Path = typer.Option(None, "--junit", metavar="FILE", show_default=False,
                                             help="write JUnit XML here"),
                  as_json: bool = typer.Option(False, "--json", help="print the results as JSON"),
                  update: bool = typer.Option(False, "--update", help="rewrite the expected values from the results"),
                  jobs: int = typer.Option(None, "--jobs", "-j", metavar="N", show_default=False,
                                           help="parallel processes [default: all cores]")):
    """Run every config with expectations and compare; exit 0 if all hold, 1 if any fails, 2 on bad input."""
    from rich.table import Table

    from rocketsim_cli import check
    from rocketsim_cli.cli.render import console as _console

    console = _console()

    cases, skipped = check.find_cases(paths, k)
    if not cases:  # a gate that checks nothing must not pass
        from rocketsim_cli.cli.boundary import fail

        fail(f"no config with expectations under {', '.join(map(str, paths))}"
             + (f" matching -k {k!r}" if k else "") + f" ({len(skipped)} without expectations)")
    outcomes = check.run_cases(cases, jobs)
    rows = [r for o in outcomes for r in o.rows]
    if update:
        for o in outcomes:
            changed = check.update(o)
            if changed and not as_json:
                console.print(f"updated {o.case.source}: {', '.join(changed)}")
    if junit is not None:
        from rocketsim_cli.io.atomic import atomic_write_text

        atomic_write_text(junit, check.junit_xml(outcomes))
    failed = [r for r in rows if not r.passed]
    if as_json:
        typer.echo(json.dumps({"passed": len(rows) - len(failed), "failed": len(failed),
                               "skipped": [str(s) for s in skipped],
                               "results": [r.__dict__ for r in rows]}, indent=2))
    else:
        t = Table(header_style="bold", title="rocketsim check")
        widest = max((len(_short(r.config)) for r in rows), default=6)
        for col in ("config", "metric", "expected", "got", "difference", "result"):
            t.add_column(col, justify="right" if col in ("got", "difference") else "left",
                         overflow="fold" if col == "config" else "ellipsis",  # a path folds, never cut
                         min_width=min(widest, 44) if col == "config" else None)  # and not mid-name if it fits
        for r in rows:
            t.add_row(_short(r.config), r.metric, r.expected, "-" if r.got is None else f"{r.got:.6g}", r.difference,
                      "[green]pass[/green]" if r.passed else f"[red]FAIL[/red]{' ' + r.error if r.error else ''}")
        console.print(t)
        for s in skipped:
            console.print(f"[dim]no expectations, skipped: {_short(str(s))}[/dim]")
        if update:
            console.print(f"{len(rows) - len(failed)} passed, {len(failed)} failed before the update; the values "
                          "not marked reference: true were rewritten")
        else:
            console.print(f"{len(rows) - len(failed)} passed, {len(failed)} failed")
    bad = [o for o in outcomes if o.bad_input]
    if bad:  # bad input is exit 2, one line per problem, so that CI tells it from a regression
        from rich.markup import escape

        from rocketsim_cli.cli.render import err_console

        for o in bad:
            for line in o.error.splitlines():
                err_console().print(f"[red]error:[/red] {escape(line)}")
        err_console().print(f"{len(bad)} config{'s' if len(bad) != 1 else ''} with bad input.")
        raise typer.Exit(int(ExitStatus.BAD_INPUT))
    if failed and not update:
        raise typer.Exit(int(ExitStatus.CHECK_FAILED))


def _short(path: str) -> str:
    try:
        return str(Path(path).resolve().relative_to(Path.cwd()))
    except ValueError:
        return path
