"""A motor's data as read from a file: header values and the thrust curve."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MotorData:
    designation: str  # as in the file: "D12", "M1550R"
    manufacturer: str
    diameter_m: float
    length_m: float
    delays: tuple[str, ...]  # as listed: ("0", "3", "5", "7"), "P" plugged
    propellant_mass_kg: float
    total_mass_kg: float
    time_s: np.ndarray  # thrust curve times, starting with 0
    thrust_n: np.ndarray
    source: str
    comments: str = ""
    propellant_mass_curve_kg: np.ndarray | None = None  # .rse: propellant mass at time_s
    cg_curve_m: np.ndarray | None = None  # .rse: motor CG from its top at time_s

    @property
    def total_impulse_ns(self) -> float:
        return float(np.trapezoid(self.thrust_n, self.time_s))  # eq. 4.5

    @property
    def burn_time_s(self) -> float:
        return float(self.time_s[-1])

    @property
    def average_thrust_n(self) -> float:
        return self.total_impulse_ns / self.burn_time_s

    @property
    def nar_burn_time_s(self) -> float:
        """Burn time as certification data define it: while the thrust is at least 5 % of its peak."""
        t = np.linspace(0.0, self.burn_time_s, 20001)
        f = np.interp(t, self.time_s, self.thrust_n)
        on = t[f >= 0.05 * f.max()]
        return float(on[-1] - on[0])

    @property
    def nar_average_thrust_n(self) -> float:
        """Total impulse over the 5 %-of-peak burn time: the number a designation carries."""
        return self.total_impulse_ns / self.nar_burn_time_s

    @property
    def max_thrust_n(self) -> float:
        return float(self.thrust_n.max())

    @property
    def delays_s(self) -> list[float]:
        out = []
        for d in self.delays:
            try:
                v = float(d)
            except ValueError:
                continue
            if v < 99:  # '100'/'1000' mean none in some files
                out.append(v)
        return out


def check_motor(source: str, line: int | None, name: str, diameter_mm: float, length_mm: float,
                propellant_kg: float, total_kg: float):
    """Reject a motor header no motor can have: sizes and masses must be positive and finite, the propellant
    lighter than the loaded motor."""
    import math

    from rocketsim_cli.errors import MotorFileError

    for what, v in (("diameter", diameter_mm), ("length", length_mm), ("propellant mass", propellant_kg),
                    ("total mass", total_kg)):
        if not (math.isfinite(v) and 0 < v < 1e6):
            raise MotorFileError(source, line, f"{name}: expected a positive {what}, found {v:g}")
    if total_kg <= propellant_kg:
        raise MotorFileError(source, line, f"{name}: expected the propellant ({propellant_kg:g} kg) lighter than "
                                           f"the loaded motor ({total_kg:g} kg)")


def check_curve(time_s, thrust_n, source: str, lines: list[int] | None = None):
    """Reject non-finite or non-monotonic times, times before 0 and negative or non-finite thrust, naming the
    line."""
    import math

    from rocketsim_cli.errors import MotorFileError

    for i in range(len(time_s)):
        line = lines[i] if lines else None
        if not (math.isfinite(time_s[i]) and math.isfinite(thrust_n[i])):
            raise MotorFileError(source, line, f"expected finite numbers, found t = {time_s[i]:g} s, "
                                               f"F = {thrust_n[i]:g} N")
        if time_s[i] < 0:
            raise MotorFileError(source, line, f"expected times from 0 s on, found {time_s[i]:g} s")
        if thrust_n[i] < 0:
            raise MotorFileError(source, line, f"negative thrust {thrust_n[i]:g} N")
        if i > 0 and time_s[i] <= time_s[i - 1]:
            raise MotorFileError(source, line, f"time {time_s[i]:g} s does not increase (previous {time_s[i-1]:g} s)")
    if len(time_s) < 2:
        raise MotorFileError(source, None, "fewer than two thrust points")


MAX_MOTOR_FILE_BYTES = 5_000_000  # the largest .rse in circulation is a few hundred kB


def read_motor_text(path) -> str:
    """The text of a motor file, or a MotorFileError naming what is wrong with the path."""
    from pathlib import Path

    from rocketsim_cli.errors import MotorFileError

    path = Path(path)
    try:
        exists, is_file = path.exists(), path.is_file()
    except OSError as exc:  # a name the file system cannot hold
        raise MotorFileError(str(path)[:200], None, f"cannot be opened: {exc.strerror or exc}") from None
    if not exists:
        raise MotorFileError(str(path), None, "no such file")
    if not is_file:
        raise MotorFileError(str(path), None, "expected a motor file, found a folder or a device")
    try:
        if path.stat().st_size > MAX_MOTOR_FILE_BYTES:
            raise MotorFileError(str(path), None, f"expected a motor file under {MAX_MOTOR_FILE_BYTES // 1000000} MB")
        return path.read_text(encoding="latin-1")
    except OSError as exc:
        raise MotorFileError(str(path), None, f"cannot be read: {exc.strerror or exc}") from None
