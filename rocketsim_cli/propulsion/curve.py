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


def check_curve(time_s, thrust_n, source: str, lines: list[int] | None = None):
    """Reject non-monotonic times and negative thrust, naming the line."""
    from rocketsim_cli.errors import MotorFileError

    for i in range(len(time_s)):
        line = lines[i] if lines else None
        if thrust_n[i] < 0:
            raise MotorFileError(source, line, f"negative thrust {thrust_n[i]:g} N")
        if i > 0 and time_s[i] <= time_s[i - 1]:
            raise MotorFileError(source, line, f"time {time_s[i]:g} s does not increase (previous {time_s[i-1]:g} s)")
    if len(time_s) < 2:
        raise MotorFileError(source, None, "fewer than two thrust points")
