"""Motor designation codes (thesis section 2.2.1, Table 2.1, extended to O)."""

from __future__ import annotations

import re
from dataclasses import dataclass

LETTERS = "ABCDEFGHIJKLMNO"


def class_limits(code: str) -> tuple[float, float]:
    """Total-impulse range [N s] of an impulse class: A = 1.26-2.50 N s, doubling each letter (Table 2.1)."""
    code = code.upper()
    if code == "1/4A":
        return 0.0, 0.625
    if code == "1/2A":
        return 0.626, 1.25
    if code == "1/8A":
        return 0.0, 0.3125
    k = LETTERS.index(code)
    high = 2.5 * 2.0**k
    return (high / 2 + 0.01 if k > 0 else 1.26), high


def impulse_class(total_impulse_ns: float) -> str:
    """The class letter of a total impulse [N s]."""
    if total_impulse_ns <= 0.3125:
        return "1/8A"
    if total_impulse_ns <= 0.625:
        return "1/4A"
    if total_impulse_ns <= 1.25:
        return "1/2A"
    for letter in LETTERS:
        if total_impulse_ns <= class_limits(letter)[1] + 1e-9:
            return letter
    return "beyond O"


_CODE = re.compile(
    r"^(?P<frac>1/[248])?(?P<letter>[A-O])(?P<thrust>\d+(?:\.\d+)?)(?P<prop>[A-Z]*)"
    r"(?:-(?:(?P<delay>\d+|P)(?P<suffix>[A-Z]*)|(?P<prop2>[A-Z]+)))?$", re.I)


@dataclass(frozen=True)
class Designation:
    code: str  # class code: "1/2A", "D", "M"
    average_thrust_n: float
    propellant: str  # "W", "T", "R", "BS", ""
    delay_s: float | None  # None when not given
    plugged: bool
    suffix: str  # after the delay ("A" adjustable, "T")

    @property
    def booster(self) -> bool:
        """Delay '0': no delay charge, no ejection charge (a booster for the next stage)."""
        return self.delay_s == 0.0

    @property
    def base(self) -> str:
        return f"{self.code}{self.average_thrust_n:g}{self.propellant}".upper()


def parse_designation(text: str) -> Designation:
    """Parse 'C6-5', '1/2A3-2T', 'D12-0', 'F15-P', 'M1550R', 'H128W-14A', 'M1670-BS'."""
    t = text.strip().replace(" ", "")
    m = _CODE.match(t)
    if not m:
        raise ValueError(f"not a motor designation: {text!r}")
    code = (m["frac"] or "") + m["letter"].upper()
    delay = m["delay"]
    plugged = delay is not None and delay.upper() == "P"
    return Designation(
        code=code,
        average_thrust_n=float(m["thrust"]),
        propellant=(m["prop"] or m["prop2"] or "").upper(),
        delay_s=None if delay is None or plugged else float(delay),
        plugged=plugged,
        suffix=(m["suffix"] or "").upper(),
    )
