"""Data the package ships: the motor library (`motors/`) and atmosphere tables (`atmospheres/`).

Each file names its source in its header; `motors/PROVENANCE.md` and `atmospheres/README.md` list them.
They live inside the package so a wheel carries them; code reaches them through :func:`data_path`.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path


def data_path(*parts: str) -> Path:
    """A shipped data file or folder, as a real path (the package is installed unzipped)."""
    return Path(str(files(__name__).joinpath(*parts)))
