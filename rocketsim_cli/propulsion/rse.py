"""RockSim .rse (XML) reader: `parse_rse(text, source)` and `read_rse(path)`."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from rocketsim_cli.errors import MotorFileError
from rocketsim_cli.propulsion.curve import MotorData, check_curve, check_motor, read_motor_text


def parse_rse(text: str, source: str = "<rse>") -> list[MotorData]:
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise MotorFileError(source, exc.position[0], f"not valid XML: {exc}") from None
    motors = []
    for eng in root.iter("engine"):
        a = eng.attrib
        for key in ("code", "dia", "len", "propWt", "initWt", "mfg"):
            if key not in a:
                raise MotorFileError(source, None, f"engine element lacks the {key!r} attribute")
        try:
            dia, length, prop, total = (float(a[k]) for k in ("dia", "len", "propWt", "initWt"))
        except ValueError:
            raise MotorFileError(source, None, f"{a['code']}: expected numbers in dia, len, propWt and initWt, "
                                               f"found {[a[k] for k in ('dia', 'len', 'propWt', 'initWt')]}") from None
        check_motor(source, None, a["code"], dia, length, prop / 1000, total / 1000)
        pts = eng.findall("./data/eng-data")
        try:
            t = np.array([float(p.get("t")) for p in pts])
            f = np.array([float(p.get("f")) for p in pts])
            m = [p.get("m") for p in pts]
            cg = [p.get("cg") for p in pts]
        except (TypeError, ValueError):
            raise MotorFileError(source, None, f"{a['code']}: every eng-data needs numeric t and f") from None
        check_curve(list(t), list(f), source)
        try:
            mass_curve = np.array([float(x) for x in m]) / 1000 if all(x is not None for x in m) else None
            cg_curve = np.array([float(x) for x in cg]) / 1000 if all(x is not None for x in cg) else None
        except ValueError:
            raise MotorFileError(source, None, f"{a['code']}: expected numbers in the eng-data m and cg") from None
        if t[0] > 0:
            t, f = np.r_[0.0, t], np.r_[0.0, f]
            if mass_curve is not None:
                mass_curve = np.r_[mass_curve[0], mass_curve]
            if cg_curve is not None:
                cg_curve = np.r_[cg_curve[0], cg_curve]
        comments = (eng.findtext("comments") or "").strip()
        motors.append(MotorData(
            designation=a["code"], manufacturer=a["mfg"], diameter_m=dia / 1000,
            length_m=length / 1000, delays=tuple(d.strip() for d in a.get("delays", "").split(",") if d),
            propellant_mass_kg=prop / 1000, total_mass_kg=total / 1000,
            time_s=t, thrust_n=f, source=source, comments=comments,
            propellant_mass_curve_kg=mass_curve, cg_curve_m=cg_curve))
    if not motors:
        raise MotorFileError(source, None, "no <engine> element")
    return motors


def read_rse(path: str | Path) -> list[MotorData]:
    path = Path(path)
    return parse_rse(read_motor_text(path), str(path))
