"""CSV: one row per output sample, a header with units, the same series names as HDF5.

Line 1 names the program and the config (``# rocketsim 0.1.0; config: PATH``), an incomplete flight says so
on line 2, then the header ``name [unit],...`` and the rows.
"""

from __future__ import annotations

import numpy as np

from rocketsim_cli.version import __version__
from rocketsim_cli.flight.result import SERIES_UNITS
from rocketsim_cli.io.atomic import atomic_path
from rocketsim_cli.io.ownership import csv_first_line


ROWS_PER_WRITE = 20_000  # rows formatted at once: one format call each, memory flat for a million rows


def format_rows(data: np.ndarray) -> str:
    """Rows of numbers as CSV text with 10 significant digits (one format call for the whole block)."""
    if data.size == 0:
        return ""
    row = ",".join(["%.10g"] * data.shape[1]) + "\n"
    return (row * data.shape[0]) % tuple(data.ravel().tolist())


def write_rows(fh, data: np.ndarray, suffixes=None) -> None:
    """``data`` to an open text file in blocks of ROWS_PER_WRITE rows; ``suffixes``: text appended to each row
    (after a comma), one per row."""
    for a in range(0, data.shape[0], ROWS_PER_WRITE):
        block = format_rows(data[a:a + ROWS_PER_WRITE])
        if suffixes is None:
            fh.write(block)
        else:
            fh.writelines(f"{line},{s}\n" for line, s in zip(block.splitlines(), suffixes[a:a + ROWS_PER_WRITE]))


def write_csv(result, path, config_path: str | None = None) -> None:
    names = [n for n in SERIES_UNITS if n in result.series]
    data = np.column_stack([np.asarray(result.series[n], float) for n in names])
    header = ",".join(f"{n} [{SERIES_UNITS[n]}]" for n in names)
    with atomic_path(path) as tmp:
        with open(tmp, "w", newline="") as fh:
            fh.write(csv_first_line(__version__, config_path))
            if not result.complete:
                fh.write(f"# INCOMPLETE flight: {result.reason}\n")
            fh.write(header + "\n")
            write_rows(fh, data)
