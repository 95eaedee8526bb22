"""CSV: one row per output sample, a header with units, the same series names as HDF5."""

from __future__ import annotations

import numpy as np

from rocketsim_cli.flight.result import SERIES_UNITS
from rocketsim_cli.io.atomic import atomic_path


def write_csv(result, path) -> None:
    names = [n for n in SERIES_UNITS if n in result.series]
    data = np.column_stack([result.series[n] for n in names])
    header = ",".join(f"{n} [{SERIES_UNITS[n]}]" for n in names)
    with atomic_path(path) as tmp:
        with open(tmp, "w", newline="") as fh:
            if not result.complete:
                fh.write(f"# INCOMPLETE flight: {result.reason}\n")
            fh.write(header + "\n")
            np.savetxt(fh, data, delimiter=",", fmt="%.10g")
