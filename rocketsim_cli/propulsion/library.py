"""The motor library: the shipped `rocketsim_cli/data/motors/` folder plus user folders; forgiving lookup by name."""

from __future__ import annotations

import difflib
import functools
import os
import re
from dataclasses import dataclass
from pathlib import Path

from rocketsim_cli.errors import MotorFileError, MotorNotFoundError
from rocketsim_cli.propulsion.curve import MotorData
from rocketsim_cli.propulsion.designation import Designation, parse_designation

ENV_VAR = "ROCKETSIM_MOTORS"  # extra folders, separated by os.pathsep

MANUFACTURERS = {
    "aerotech": "AeroTech", "at": "AeroTech", "aero": "AeroTech", "aerotech/rcs": "AeroTech", "rcs": "AeroTech",
    "cesaroni": "Cesaroni", "cti": "Cesaroni", "estes": "Estes", "e": "Estes", "quest": "Quest", "q": "Quest",
    "qu": "Quest", "apogee": "Apogee", "a": "Apogee", "custom": "custom",
}


def canonical_manufacturer(name: str) -> str:
    return MANUFACTURERS.get(name.strip().lower(), name.strip())


def shipped_folder() -> Path:
    from rocketsim_cli.data import data_path

    return data_path("motors")


@dataclass(frozen=True)
class Entry:
    data: MotorData
    manufacturer: str
    base: str  # normalised designation without delay: "D12", "M1670BS"

    @property
    def label(self) -> str:
        return f"{self.manufacturer} {self.data.designation}"


def read_motor_file(path: Path) -> list[MotorData]:
    from rocketsim_cli.propulsion.eng import read_eng
    from rocketsim_cli.propulsion.rse import read_rse

    if path.suffix.lower() == ".eng":
        return read_eng(path)
    if path.suffix.lower() == ".rse":
        return read_rse(path)
    raise MotorFileError(str(path), None, "expected a .eng or .rse file")


@functools.lru_cache(maxsize=4096)
def _file_entries(path: str, mtime_ns: int) -> tuple[Entry, ...]:
    """Parsed once per file version and process (dispersion builds many models)."""
    return tuple(Entry(m, canonical_manufacturer(m.manufacturer), _base_of(m.designation))
                 for m in read_motor_file(Path(path)))


def _base_of(designation: str) -> str:
    try:
        return parse_designation(designation).base
    except ValueError:
        return designation.upper().replace("-", "").replace(" ", "")


class MotorLibrary:
    def __init__(self, folders: list[Path | str] | None = None, include_shipped: bool = True):
        paths: list[Path] = []
        if include_shipped:
            paths.append(shipped_folder())
        extra = [(Path(p), ENV_VAR) for p in os.environ.get(ENV_VAR, "").split(os.pathsep) if p]
        extra += [(Path(p), "motor folders") for p in (folders or [])]
        for p, origin in extra:
            try:
                exists = p.exists()
            except OSError:
                exists = False
            if not exists:  # a typo in a motor path would otherwise go unnoticed
                raise MotorFileError(str(p), None, f"no such motor folder or file (from {origin})")
        paths += [p for p, _ in extra]
        self.paths = paths
        self._entries: list[Entry] | None = None

    @property
    def entries(self) -> list[Entry]:
        if self._entries is None:
            entries = []
            for p in self.paths:
                files = sorted(p.glob("*.eng")) + sorted(p.glob("*.rse")) if p.is_dir() else [p] if p.exists() else []
                for f in files:
                    entries.extend(_file_entries(str(f), f.stat().st_mtime_ns))
            # the first file of a motor wins (.eng before .rse); other files stay reachable by `file:`
            by_key: dict = {}
            for e in entries:
                key = (e.manufacturer, e.base)
                if key not in by_key:
                    by_key[key] = e
            self._entries = sorted(by_key.values(), key=lambda e: (e.manufacturer, e.base))
        return self._entries

    def find(self, name: str, manufacturer: str | None = None) -> tuple[Entry, Designation | None]:
        """Look up 'D12-0', 'Estes D12-0', 'aerotech m1550r', 'Cesaroni M1670'; returns the entry and the
        parsed query (for its delay)."""
        text = " ".join(name.split())
        parts = text.split(" ")
        if manufacturer is None and len(parts) > 1 and parts[0].lower() in MANUFACTURERS:
            manufacturer, text = parts[0], "".join(parts[1:])
        text = text.replace(" ", "")
        try:
            query = parse_designation(text)
            qbase = query.base
        except ValueError:
            query, qbase = None, text.upper().replace("-", "")
        mfr = canonical_manufacturer(manufacturer) if manufacturer else None
        pool = [e for e in self.entries if mfr is None or e.manufacturer.lower() == mfr.lower()]
        exact = [e for e in pool if e.base == qbase]
        if not exact:
            exact = [e for e in pool if e.base.startswith(qbase) and e.base[len(qbase):].isalpha()]
        if len(exact) == 1:
            return exact[0], query
        if len(exact) > 1:
            raise MotorNotFoundError(name, [e.label for e in exact], ambiguous=True)
        labels = [e.label for e in self.entries]
        close = difflib.get_close_matches(f"{mfr + ' ' if mfr else ''}{text}", labels, n=3, cutoff=0.3)
        if not close:
            close = [e.label for e in self.entries if e.base[:1] == qbase[:1]][:3]
        raise MotorNotFoundError(name, close)

    def search(self, text: str) -> list[Entry]:
        """Motors whose label or designation contains ``text``; a number (``54``, ``54mm``, ``54 mm``) finds
        the motors of that diameter in millimetres (to within half a millimetre: catalogues round)."""
        t = text.strip().lower().replace(" ", "")
        if not t:
            return list(self.entries)
        m = re.fullmatch(r"(\d+(?:\.\d+)?)(mm)?", t)
        if m:
            d = float(m[1])
            return [e for e in self.entries if abs(e.data.diameter_m * 1000 - d) <= 0.5]
        return [e for e in self.entries if t in e.label.lower().replace(" ", "") or t in e.base.lower()]
