"""Console helpers: rich output that stays readable when piped; made on first use (rich costs start-up time)."""

from __future__ import annotations

import functools
import sys


@functools.lru_cache(maxsize=1)
def console():
    from rich.console import Console

    return Console(highlight=False, width=None if sys.stdout.isatty() else 140)


@functools.lru_cache(maxsize=1)
def err_console():
    from rich.console import Console

    return Console(stderr=True, highlight=False, soft_wrap=True)


def print_warnings(warnings) -> None:
    for w in dict.fromkeys(warnings):
        from rich.markup import escape

        err_console().print(f"[yellow]warning:[/yellow] {escape(w)}", markup=True, highlight=False)
