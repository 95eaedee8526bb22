"""Calisto, RocketPy's getting-started rocket, flown by RocketPy 1.13 and by rocketsim (6dof) with the same inputs,
in still air, in a constant wind, in that wind with a propellant too light to move the CM, and in still air with
an air brake (RocketPy's Calisto air-brake table) held half open from 5 s to apogee, in the same run.

RocketPy is a peer to compare with, never a dependency: this script installs it into its own virtual environment
(.venv-rocketpy, from PyPI) the first time, and runs it there in a child process. The inputs are those of RocketPy's
documentation (the M1670's thrust curve, dry mass and grains, 14.426 kg and (6.321, 6.321, 0.034) kg m^2 without
motor, the power-off drag curve, a von Karman nose, four trapezoidal fins with 0.5 deg cant, the tail, a 5.2 m rail
at 85 deg heading north, drogue CdS 1 m^2 at apogee and main CdS 10 m^2 at 800 m AGL, each 1.5 s after its
trigger, the main replacing the drogue as RocketPy's flight does), the files from configs/examples/data/, and
rocketsim flies configs/examples/calisto-curve.yaml, in 6dof and in the pitch model.

Run: .venv/bin/python benchmarks/rocketpy_compare.py     (the table goes into benchmarks/RESULTS.md by hand)
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
VENV = ROOT / ".venv-rocketpy"
DATA = ROOT / "configs" / "examples" / "data"
# (wind from the west [m/s], grain density [kg/m^3]); the last case's propellant weighs 0.3 g: the CM stays at the dry
# CM, where RocketPy 1.13 takes its aerodynamic moments (see RESULTS.md: its lever arm with a propellant CM offset)
# (wind, density, air brake): the brake half open from 5 s, sampled at 20 Hz (RocketPy's controller sets the level
# at each sample; rocketsim's schedule with no travel time does the same)
CASES = {"still air": (0.0, 1815.0, False), "wind 5 m/s from the west": (5.0, 1815.0, False),
         "wind 5 m/s, propellant 1e-4 as dense": (5.0, 0.1815, False),
         "still air, air brake half open from 5 s": (0.0, 1815.0, True)}
BRAKE_LEVEL, BRAKE_FROM_S = 0.5, 4.975  # the first 20 Hz sample after 4.975 s is 5.0 s

ROCKETPY_SCRIPT = textwrap.dedent("""
    import json, sys, warnings
    warnings.filterwarnings("ignore")
    from rocketpy import Environment, Flight, Rocket, SolidMotor

    data, wind_east, density, brake = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4] == "1"
    level, start = float(sys.argv[5]), float(sys.argv[6])
    env = Environment(latitude=32.990254, longitude=-106.974998, elevation=1400)
    env.set_atmospheric_model(type="custom_atmosphere", pressure=None, temperature=None,
                              wind_u=[(0, wind_east), (30000, wind_east)], wind_v=[(0, 0.0), (30000, 0.0)])
    motor = SolidMotor(
        thrust_source=data + "/Cesaroni_M1670_rocketpy.eng", dry_mass=1.815, dry_inertia=(0.125, 0.125, 0.002),
        nozzle_radius=33 / 1000, grain_number=5, grain_density=density, grain_outer_radius=33 / 1000,
        grain_initial_inner_radius=15 / 1000, grain_initial_height=120 / 1000, grain_separation=5 / 1000,
        grains_center_of_mass_position=0.397, center_of_dry_mass_position=0.317, nozzle_position=0,
        burn_time=3.9, throat_radius=11 / 1000, coordinate_system_orientation="nozzle_to_combustion_chamber")
    import numpy as np
    drag = np.loadtxt(data + "/calisto_power_off_drag.csv", delimiter=",", comments="#").tolist()  # mach, cd
    rocket = Rocket(radius=127 / 2000, mass=14.426, inertia=(6.321, 6.321, 0.034), power_off_drag=drag,
                    power_on_drag=drag, center_of_mass_without_motor=0, coordinate_system_orientation="tail_to_nose")
    rocket.add_motor(motor, position=-1.255)
    rocket.add_nose(length=0.55829, kind="vonKarman", position=1.278)
    rocket.add_trapezoidal_fins(n=4, root_chord=0.120, tip_chord=0.060, span=0.110, position=-1.04956,
                                cant_angle=0.5)
    rocket.add_tail(top_radius=0.0635, bottom_radius=0.0435, length=0.060, position=-1.194656)
    if brake:
        table = np.loadtxt(data + "/calisto_air_brakes_cd.csv", delimiter=",", skiprows=2)  # source line, header

        def schedule(time, sampling_rate, state, state_history, observed_variables, air_brakes):
            air_brakes.deployment_level = level if time > start else 0.0

        rocket.add_air_brakes(drag_coefficient_curve=table, controller_function=schedule, sampling_rate=20,
                              reference_area=None, clamp=True, override_rocket_drag=False)
    rocket.add_parachute("Main", cd_s=10.0, trigger=800, sampling_rate=105, lag=1.5, noise=(0, 0, 0))
    rocket.add_parachute("Drogue", cd_s=1.0, trigger="apogee", sampling_rate=105, lag=1.5, noise=(0, 0, 0))
    f = Flight(rocket=rocket, environment=env, rail_length=5.2, inclination=85, heading=0)
    print(json.dumps({"apogee_m": float(f.apogee - 1400), "apogee_time_s": float(f.apogee_time),
                      "max_mach": float(f.max_mach_number), "rail_exit_speed_mps": float(f.out_of_rail_velocity),
                      "landing_east_m": float(f.x_impact), "landing_north_m": float(f.y_impact),
                      "landing_time_s": float(f.t_final)}))
""")
KEYS = ("apogee_m", "apogee_time_s", "max_mach", "rail_exit_speed_mps", "landing_east_m", "landing_north_m",
        "landing_time_s")


def rocketpy_python() -> Path:
    py = VENV / "bin" / "python"
    if not py.exists():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", "rocketpy==1.13.0"], check=True)
    return py


def rocketpy_flight(wind_east: float, density: float, brake: bool) -> dict:
    out = subprocess.run([str(rocketpy_python()), "-c", ROCKETPY_SCRIPT, str(DATA), str(wind_east), str(density),
                          "1" if brake else "0", str(BRAKE_LEVEL), str(BRAKE_FROM_S)],
                         check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def rocketsim_flight(wind_east: float, density: float, brake: bool, attitude: str) -> dict:
    from rocketsim_cli.api import load

    sets = {"simulation.attitude": attitude, "rocket.stages[0].fins.cant": "0.5 deg",
            "environment.wind.speed": f"{wind_east} m/s", "environment.wind.from_direction": "270 deg",
            # RocketPy flies the last parachute opened alone: its main replaces the drogue
            "rocket.recovery[1].replaces": "drogue",
            "rocket.stages[0].motor.grains.density": f"{density} kg/m^3"}
    if brake:
        sets["rocket.air_brakes"] = {"file": str(DATA / "calisto_air_brakes_cd.csv"), "sampling_rate": "20 Hz",
                                     "travel_time": 0, "schedule": [[BRAKE_FROM_S - 0.001, 0],
                                                                    [BRAKE_FROM_S, BRAKE_LEVEL]]}
    case = load(ROOT / "configs" / "examples" / "calisto-curve.yaml", sets)
    return case.fly().summary


def main():
    rows = []
    only = sys.argv[1:]  # labels containing any of these words, or all
    for label, (w, density, brake) in CASES.items():
        if only and not any(word in label for word in only):
            continue
        peer = rocketpy_flight(w, density, brake)
        for attitude in ("6dof", "pitch"):
            ours = rocketsim_flight(w, density, brake, attitude)
            rows.append((label, attitude, peer, ours))
    print("| case | rocketsim | " + " | ".join(KEYS) + " |")
    print("|---|---|" + "---|" * len(KEYS))
    for label, attitude, peer, ours in rows:
        cells = []
        for k in KEYS:
            a, b = ours[k], peer[k]
            rel = f" ({(a / b - 1) * 100:+.1f} %)" if k not in ("landing_east_m", "landing_north_m") and b else \
                f" ({a - b:+.0f} m)"
            cells.append(f"{a:.4g} vs {b:.4g}{rel}")
        print(f"| {label} | {attitude} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
