"""RASP .eng reader: `parse_eng(text, source)` (pure) and `read_eng(path)`."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rocketsim_cli.errors import MotorFileError
from rocketsim_cli.propulsion.curve import MotorData, check_curve, check_motor, read_motor_text


def _num(text: str, source: str, line: int, what: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise MotorFileError(source, line, f"{what}: expected a number, found {text!r}") from None


def parse_eng(text: str, source: str = "<eng>") -> list[MotorData]:
    """All motors in a RASP file (several may follow each other). CRLF, comments and blank lines are fine."""
    motors: list[MotorData] = []
    header = None
    comments: list[str] = []
    points: list[tuple[float, float, int]] = []

    def finish():
        nonlocal header, points, comments
        if header is None:
            return
        if not points:
            raise MotorFileError(source, header["line"], f"motor {header['name']} has no thrust points")
        t = [p[0] for p in points]
        f = [p[1] for p in points]
        lines = [p[2] for p in points]
        check_curve(t, f, source, lines)
        if t[0] > 0:
            t, f = [0.0] + t, [0.0] + f
        motors.append(MotorData(
            designation=header["name"], manufacturer=header["mfr"], diameter_m=header["dia"] / 1000,
            length_m=header["len"] / 1000, delays=header["delays"], propellant_mass_kg=header["prop"],
            total_mass_kg=header["total"], time_s=np.array(t, float), thrust_n=np.array(f, float),
            source=source, comments="\n".join(comments)))
        header, points, comments = None, [], []

    pending_comments: list[str] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith(";"):
            (comments if header is not None and not points else pending_comments).append(line.lstrip("; "))
            continue
        line = line.split(";")[0].strip()
        parts = line.split()
        is_point = len(parts) == 2 and all(_is_float(p) for p in parts)
        if header is not None and is_point:
            points.append((_num(parts[0], source, lineno, "time"), _num(parts[1], source, lineno, "thrust"), lineno))
            continue
        if header is not None and points:
            finish()
        if header is not None and not points:
            raise MotorFileError(source, lineno, f"expected a 'time thrust' point, found {line!r}")
        if len(parts) < 7:
            raise MotorFileError(source, lineno, "header needs 7 fields: name diameter_mm length_mm delays "
                                                 f"propellant_kg total_kg manufacturer; found {len(parts)}")
        header = {
            "name": parts[0], "dia": _num(parts[1], source, lineno, "diameter"),
            "len": _num(parts[2], source, lineno, "length"),
            "delays": tuple(d for d in parts[3].split("-") if d),
            "prop": _num(parts[4], source, lineno, "propellant mass"),
            "total": _num(parts[5], source, lineno, "total mass"), "mfr": " ".join(parts[6:]), "line": lineno,
        }
        check_motor(source, lineno, header["name"], header["dia"], header["len"], header["prop"], header["total"])
        comments, pending_comments = pending_comments, []
    finish()
    if not motors:
        raise MotorFileError(source, None, "no motor header found")
    return motors


def _is_float(text: str) -> bool:
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_eng(path: str | Path) -> list[MotorData]:
    path = Path(path)
    return parse_eng(read_motor_text(path), str(path))
