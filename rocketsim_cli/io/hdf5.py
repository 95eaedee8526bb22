"""HDF5: /flight/<series> with units, /events, the summary as attributes, the resolved config and version."""

from __future__ import annotations

import contextlib
import json

import numpy as np

from rocketsim_cli.version import __version__
from rocketsim_cli.flight.result import SERIES_UNITS
from rocketsim_cli.io.atomic import atomic_write_bytes


IN_MEMORY_MAX_BYTES = 32 * 2**20  # larger files (a million runs' dispersion) are written on disk


@contextlib.contextmanager
def new_hdf5(target, size_hint: int = 0):
    """An HDF5 file written atomically when the block ends: a full disk or a read-only folder is an OutputError,
    never a crash inside the HDF5 library (which a full disk caused). A file is built in memory, unless
    ``size_hint`` (its expected bytes) passes IN_MEMORY_MAX_BYTES: then it is written to a temporary file next to
    the target once the disk is seen to hold twice that (a million runs' file in memory cost 150 MB)."""
    import io

    import h5py

    if size_hint <= IN_MEMORY_MAX_BYTES:
        buf = io.BytesIO()
        with h5py.File(buf, "w") as f:
            yield f
        with buf.getbuffer() as view:
            atomic_write_bytes(target, view)
        return
    import shutil
    from pathlib import Path

    from rocketsim_cli.errors import OutputError
    from rocketsim_cli.io.atomic import atomic_path, ensure_folder

    target = Path(target)
    ensure_folder(target.parent)
    free = shutil.disk_usage(target.parent).free
    if free < 2 * size_hint:
        raise OutputError(f"cannot write {target}: about {size_hint / 1e6:.0f} MB are needed and "
                          f"{free / 1e6:.0f} MB are free")
    with atomic_path(target) as tmp:
        with h5py.File(tmp, "w") as f:
            yield f


def _attr(value):
    if value is None:
        return "none"
    if isinstance(value, (list, dict)):
        return json.dumps(value)
    return value


def write_hdf5(result, path, config_path: str | None = None) -> None:
    import h5py

    with new_hdf5(path) as f:
        f.attrs["program"] = "rocketsim"
        f.attrs["version"] = __version__
        f.attrs["name"] = result.name
        f.attrs["complete"] = bool(result.complete)
        f.attrs["status"] = result.status
        f.attrs["reason"] = result.reason
        f.attrs["config"] = result.config_text
        f.attrs["config_path"] = config_path or ""
        _write_flight(f, result)
        summ = f.create_group("summary")
        for k, v in result.summary.items():
            summ.attrs[k] = _attr(v)
        f.attrs["summary_json"] = json.dumps(result.summary)
        if result.bodies:  # the parts the rocket dropped: /bodies/<n>/flight, /bodies/<n>/events, their summary
            grp = f.create_group("bodies")
            for i, body in enumerate(result.bodies):
                g = grp.create_group(str(i))
                g.attrs["name"] = body.name
                g.attrs["complete"] = bool(body.complete)
                g.attrs["summary_json"] = json.dumps(result.summary["bodies"][i])
                _write_flight(g, body)


def _write_flight(f, result) -> None:
    """The series (with units) and the events of a flight into group f."""
    import h5py

    grp = f.create_group("flight")
    for n, unit in SERIES_UNITS.items():
        if n in result.series:
            ds = grp.create_dataset(n, data=np.asarray(result.series[n], float), compression="gzip",
                                    compression_opts=1, shuffle=True)
            ds.attrs["units"] = unit
    ev = f.create_group("events")
    ev.create_dataset("name", data=np.array([e.name for e in result.events], dtype=h5py.string_dtype()))
    ev.create_dataset("time", data=np.array([e.time_s for e in result.events], float)).attrs["units"] = "s"
    ev.create_dataset("altitude", data=np.array([e.altitude_m for e in result.events], float)).attrs[
        "units"] = "m"
    ev.create_dataset("kind", data=np.array([e.kind for e in result.events], dtype=h5py.string_dtype()))


def _read_flight(f):
    from rocketsim_cli.flight.result import FlightEvent

    series = {k: f["flight"][k][()] for k in f["flight"]}
    ev = f["events"]
    names = [n.decode() if isinstance(n, bytes) else n for n in ev["name"][()]]
    kinds = [n.decode() if isinstance(n, bytes) else n for n in ev["kind"][()]]
    events = [FlightEvent(n, float(t), float(a), k) for n, t, a, k in
              zip(names, ev["time"][()], ev["altitude"][()], kinds)]
    return series, events


def read_hdf5(path):
    """Read a stored flight back into a FlightResult."""
    import h5py

    from rocketsim_cli.errors import OutputError
    from rocketsim_cli.flight.result import FlightResult

    try:
        with h5py.File(path, "r") as f:
            series, events = _read_flight(f)
            summary = json.loads(f.attrs["summary_json"])
            bodies = []
            for i in sorted(f.get("bodies", {}), key=int):
                g = f["bodies"][i]
                b_series, b_events = _read_flight(g)
                b_summary = json.loads(g.attrs["summary_json"])
                bodies.append(FlightResult(str(g.attrs["name"]), b_series, b_events, b_summary,
                                           bool(g.attrs["complete"]), "landed" if g.attrs["complete"] else "",
                                           b_summary.get("reason", ""), ""))
            return FlightResult(str(f.attrs["name"]), series, events, summary, bool(f.attrs["complete"]),
                                str(f.attrs["status"]), str(f.attrs["reason"]), str(f.attrs["config"]),
                                bodies=bodies)
    except (OSError, KeyError) as exc:
        raise OutputError(f"{path} is not a rocketsim flight file: {exc}") from None


def stored_config_path(path) -> str | None:
    """The path of the config a stored flight or dispersion came from (None if it names none)."""
    import h5py

    from rocketsim_cli.errors import OutputError

    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("program") != "rocketsim":
                raise OutputError(f"{path} is not a rocketsim result file")
            text = f.attrs.get("config_path", "")
            return str(text) or None
    except OSError as exc:
        raise OutputError(f"{path} is not a rocketsim result file: {exc}") from None
