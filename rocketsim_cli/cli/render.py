"""Console helpers: rich output that stays readable when piped."""

from __future__ import annotations

import sys

from rich.console import Console


def make_console() -> Console:
    return Console(highlight=False, width=None if sys.stdout.isatty() else 140)
