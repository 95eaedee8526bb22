"""Which config a result file belongs to, so one config's run never silently replaces another's files.

HDF5 files carry the config's path as the attribute ``config_path``; CSV files on their first line,
``# rocketsim <version>; config: <path>``.
"""

from __future__ import annotations

import os
from pathlib import Path

from rocketsim_cli.errors import OutputError

CSV_MARK = "# rocketsim "
_UNKNOWN = object()


def csv_first_line(version: str, config_path: str | None) -> str:
    return f"{CSV_MARK}{version}; config: {config_path or '-'}\n"


def owner_of(path: Path):
    """The config path a result file names, None when it names none, _UNKNOWN when it is not ours."""
    if path.suffix == ".h5":
        from rocketsim_cli.io.hdf5 import stored_config_path

        try:
            return stored_config_path(path)
        except OutputError:
            return _UNKNOWN
    try:
        with open(path, encoding="utf-8", errors="replace") as fh:
            first = fh.readline()
    except OSError:
        return _UNKNOWN
    if not first.startswith(CSV_MARK):
        return _UNKNOWN
    text = first.split("; config: ", 1)[-1].strip()
    return None if text in ("", "-") else text


def claim(path: Path, config_path: str | None, overwrite: bool) -> None:
    """Refuse (OutputError) to replace ``path`` if it holds the result of another config, unless ``overwrite``."""
    path = Path(path)
    if overwrite or not path.exists():
        return
    if path.is_dir():
        raise OutputError(f"{path} is a folder, not a result file")
    owner = owner_of(path)
    if owner is _UNKNOWN:
        raise OutputError(f"{path} exists and is not a rocketsim result: choose another --out folder, or "
                          "--overwrite to replace it")
    if owner is None or config_path is None or os.path.abspath(owner) == os.path.abspath(config_path):
        return
    raise OutputError(f"{path} holds the result of {owner}, not of {config_path}: choose another --out folder, "
                      "or --overwrite to replace it")
