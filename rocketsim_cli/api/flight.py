"""A Flight: one flight's result with its series, events and summary, as frames, figures and files."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rocketsim_cli.errors import OutputError
from rocketsim_cli.flight.result import SERIES_UNITS, FlightResult


class Flight:
    """What :meth:`Case.fly` returns and :func:`read` reads back from HDF5."""

    def __init__(self, result: FlightResult, stem: str = "flight", config_path: str | None = None):
        self.result = result
        self.stem = stem
        self.config_path = config_path

    def __repr__(self) -> str:
        s = self.summary
        apo = f"{s['apogee_m']:.1f} m" if s.get("apogee_m") is not None else "-"
        return f"<Flight {self.name!r}: apogee {apo}, {self.status}>"

    # ------------------------------------------------------------------ the result
    name = property(lambda self: self.result.name)
    summary = property(lambda self: self.result.summary, doc="the summary of `rocketsim fly --json` (SI keys)")
    series = property(lambda self: self.result.series, doc="name -> array; units in :attr:`units`")
    complete = property(lambda self: self.result.complete)
    status = property(lambda self: self.result.status)
    reason = property(lambda self: self.result.reason)
    warnings = property(lambda self: list(self.result.warnings))

    @property
    def units(self) -> dict[str, str]:
        return {k: SERIES_UNITS[k] for k in self.result.series if k in SERIES_UNITS}

    @property
    def events(self) -> list[dict]:
        return [{"name": e.name, "time_s": e.time_s, "altitude_m": e.altitude_m, "kind": e.kind}
                for e in self.result.events]

    # ------------------------------------------------------------------ frames
    def to_dataframe(self):
        """The series as a pandas DataFrame indexed by time [s]; ``df.attrs["units"]`` maps column -> unit."""
        try:
            import pandas as pd
        except ImportError:
            raise OutputError("to_dataframe needs pandas: pip install pandas") from None
        cols = {k: np.asarray(v) for k, v in self.result.series.items() if k != "time"}
        df = pd.DataFrame(cols, index=pd.Index(np.asarray(self.result.series["time"]), name="time"))
        df.attrs["units"] = self.units
        df.attrs["name"] = self.name
        return df

    def events_dataframe(self):
        try:
            import pandas as pd
        except ImportError:
            raise OutputError("events_dataframe needs pandas: pip install pandas") from None
        return pd.DataFrame(self.events, columns=["name", "time_s", "altitude_m", "kind"])

    def to_xarray(self):
        """The series as an xarray Dataset on the time coordinate, each variable with a ``units`` attribute."""
        try:
            import xarray as xr
        except ImportError:
            raise OutputError("to_xarray needs xarray: pip install xarray") from None
        t = np.asarray(self.result.series["time"])
        data = {k: ("time", np.asarray(v), {"units": SERIES_UNITS.get(k, "")})
                for k, v in self.result.series.items() if k != "time"}
        return xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})},
                          attrs={"name": self.name, "status": self.status})

    # ------------------------------------------------------------------ figures
    def figures(self, only=None) -> dict:
        """The figures of `rocketsim fly --plot` as matplotlib Figures, name -> Figure (for notebooks)."""
        from rocketsim_cli.plots.flight import flight_figures

        figures = flight_figures(self.result)
        check_figure_names(only, figures)
        return {name: fn(self.result) for name, fn in figures.items() if not only or name in only}

    def plot(self, out_dir, fmt: str = "png", only=None) -> list[Path]:
        """Write the figures to ``out_dir`` as ``STEM-NAME.FORMAT``; returns the paths."""
        from rocketsim_cli.plots.flight import flight_figures, plot_flight

        check_figure_names(only, flight_figures(self.result))
        return plot_flight(self.result, Path(out_dir), fmt, only, stem=self.stem)

    # ------------------------------------------------------------------ files
    def write_hdf5(self, path, overwrite: bool = True) -> Path:
        from rocketsim_cli.io.hdf5 import write_hdf5
        from rocketsim_cli.io.ownership import claim

        path = Path(path)
        claim(path, self.config_path, overwrite)
        write_hdf5(self.result, path, self.config_path)
        return path

    def write_csv(self, path, overwrite: bool = True) -> Path:
        from rocketsim_cli.io.csv_writer import write_csv
        from rocketsim_cli.io.ownership import claim

        path = Path(path)
        claim(path, self.config_path, overwrite)
        write_csv(self.result, path, self.config_path)
        return path

    def write_kml(self, path) -> Path:
        from rocketsim_cli.io.kml import flight_kml, write_kml

        write_kml(flight_kml(self.result), Path(path))
        return Path(path)

    def save(self, out_dir, hdf5: bool = True, csv: bool = True, overwrite: bool = False) -> list[Path]:
        """``STEM.h5`` and ``STEM.csv`` in ``out_dir``. Without ``overwrite``, refuses to replace files that
        another config wrote (raises OutputError), so runs of different configs never clobber each other."""
        out_dir = Path(out_dir)
        targets = ([out_dir / f"{self.stem}.h5"] if hdf5 else []) + ([out_dir / f"{self.stem}.csv"] if csv else [])
        from rocketsim_cli.io.ownership import claim

        for t in targets:
            claim(t, self.config_path, overwrite)
        written = []
        for t in targets:
            written.append(self.write_hdf5(t) if t.suffix == ".h5" else self.write_csv(t))
        return written


def check_figure_names(only, known) -> None:
    if only:
        bad = [n for n in only if n not in known]
        if bad:
            from rocketsim_cli.errors import ConfigError, ConfigIssue

            raise ConfigError([ConfigIssue("--only", None, None, n, "one of " + ", ".join(known), repr(n))
                               for n in bad])


def read(path) -> Flight:
    """A flight stored by `rocketsim fly` (HDF5) read back."""
    from rocketsim_cli.io.hdf5 import read_hdf5, stored_config_path

    path = Path(path)
    return Flight(read_hdf5(path), path.stem, stored_config_path(path))
