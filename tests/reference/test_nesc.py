"""NASA's 6-DOF check-cases (NASA/TM-2015-218675, atmospheric cases 01-10 and 17): the whole time histories of
configs/verification/nesc/ against the two NASA simulation tools' trajectories (tests/data/nesc/).

Tolerances are the issue's, from the spread between the two tools (tests/data/nesc/PROVENANCE.md; the spread is in
the comments): each case holds against both tools, and against sim_04 - which models what rocketsim models in
every case but 03 - with a tolerance a tenth as wide, so that a change far inside the tools' band still shows.
"""

import csv
import functools
import math

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS, ROOT

FT = 0.3048
DATA = ROOT / "tests" / "data" / "nesc"
M_PER_DEG = 6378137.0 * math.pi / 180  # on the equator


@functools.lru_cache(maxsize=None)
def reference(case: int, sim: str) -> dict:
    with open(DATA / f"Atmos_{case:02d}_sim_{sim}.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@functools.lru_cache(maxsize=None)
def flown(case: int, overrides: tuple = ()) -> dict:
    cfg, _ = load_config(CONFIGS / "verification" / "nesc" / f"nesc-{case:02d}.yaml", list(overrides))
    r = solve(build_flight_model(cfg))
    return r.series


def at_reference_times(s: dict, ref: dict) -> dict:
    """Our series at the reference's sample times (both every 0.1 s; the reference's times carry round-off)."""
    idx = np.searchsorted(s["time"], np.round(ref["time"], 6) - 1e-9)
    assert np.allclose(s["time"][idx], ref["time"], atol=1e-6)
    return {k: v[idx] for k, v in s.items()}


def wrap(d):
    return (np.asarray(d) + 180.0) % 360.0 - 180.0


def deviations(case: int, sim: str, overrides: tuple = ()) -> dict:
    ref = reference(case, sim)
    s = at_reference_times(flown(case, overrides), ref)
    return {
        "altitude_m": np.max(np.abs(s["altitude_msl"] - ref["altitudeMsl_ft"] * FT)),
        "ground_m": np.max(np.hypot(s["latitude"] - ref["latitude_deg"],
                                    (s["longitude"] - ref["longitude_deg"]) * np.cos(np.radians(ref["latitude_deg"])))
                           ) * M_PER_DEG,
        "velocity_mps": np.max(np.abs(np.stack([s["velocity_north"] - ref["feVelocity_ft_s_X"] * FT,
                                                s["velocity_east"] - ref["feVelocity_ft_s_Y"] * FT,
                                                -s["velocity_up"] - ref["feVelocity_ft_s_Z"] * FT]))),
        "euler_deg": max(np.max(np.abs(wrap(s[a] - ref[f"eulerAngle_deg_{b}"])))
                         for a, b in (("yaw", "Yaw"), ("pitch", "Pitch"), ("roll", "Roll"))),
        "rates_dps": max(np.max(np.abs(s[a] - ref[f"bodyAngularRateWrtEi_deg_s_{b}"]))
                         for a, b in (("roll_rate", "Roll"), ("pitch_rate", "Pitch"), ("yaw_rate", "Yaw"))),
    }


# cases 01-08: altitude within 0.1 m over the 30 s (the tools differ by 3.3 mm in 04-08: their air densities)
@pytest.mark.parametrize("case", [1, 2, 3, 4, 5, 6, 7, 8])
@pytest.mark.parametrize("sim", ["04", "06"])
def test_drops_follow_both_nasa_tools_in_altitude(case, sim):
    d = deviations(case, sim)
    assert d["altitude_m"] < 0.1
    assert d["ground_m"] < 0.01  # the drifts of 05-08: the tools agree to 0.85 mm
    if sim == "04":
        assert d["altitude_m"] < 0.01
        assert d["velocity_mps"] < 1e-3


# cases 09-10: ground position within 1 m and altitude within 0.5 m (the tools: 0.10 m and 0.33-0.41 ft)
@pytest.mark.parametrize("case", [9, 10])
@pytest.mark.parametrize("sim", ["04", "06"])
def test_cannonballs_follow_both_nasa_tools(case, sim):
    d = deviations(case, sim)
    assert d["ground_m"] < 1.0
    assert d["altitude_m"] < 0.5
    assert d["velocity_mps"] < 0.01
    if sim == "04":
        assert d["ground_m"] < 0.1 and d["altitude_m"] < 0.05


# cases 02-03: Euler angles within 0.1 deg and body rates within 0.01 deg/s (the tools: 0.001-0.09 deg, 0.003 deg/s)
@pytest.mark.parametrize("sim", ["04", "06"])
def test_tumbling_brick_follows_both_nasa_tools(sim):
    d = deviations(2, sim)
    assert d["euler_deg"] < 0.1 and d["rates_dps"] < 0.01
    if sim == "04":
        assert d["euler_deg"] < 0.001 and d["rates_dps"] < 0.001


@pytest.mark.parametrize("damping, sim", [("air", "06"), ("inertial", "04")])
def test_damped_brick_follows_the_tool_that_damps_the_same_rates(damping, sim):
    """Case 03 is ambiguous about the rates the damping acts on: sim_06 damps those relative to the air (the
    configs' reading, simulation.damping_rates: air), sim_04 the inertial ones. Each reading follows its tool."""
    d = deviations(3, sim, (f"simulation.damping_rates={damping}",))
    assert d["euler_deg"] < 0.01 and d["rates_dps"] < 0.005
    other = deviations(3, "04" if sim == "06" else "06", (f"simulation.damping_rates={damping}",))
    assert other["euler_deg"] > 0.05  # the readings differ by the tools' spread: the test tells them apart


def test_torque_free_tumbling_keeps_energy_and_angular_momentum():
    """Case 02 without aerodynamics: Euler's equations conserve the rotational energy and |I w| (sim_04 holds
    them to 1e-12)."""
    s = flown(2)
    inertia = np.array([0.00189422, 0.006211019, 0.007194665]) * 1.3558179483314004  # slug ft^2 -> kg m^2
    w = np.radians(np.stack([s["roll_rate"], s["pitch_rate"], s["yaw_rate"]], -1))
    energy = 0.5 * np.sum(inertia * w**2, axis=1)
    momentum = np.linalg.norm(inertia * w, axis=1)
    assert np.ptp(energy) / energy[0] < 1e-8
    assert np.ptp(momentum) / momentum[0] < 1e-8


def test_two_stage_rocket_follows_nasa_through_the_first_stage_and_the_coast():
    """Case 17 up to staging (134.17 s): altitude, inertial speed and flight-path angle within 0.5 % (found:
    0.22 %, 0.05 %, 0.43 %; with the DAVE-ML file's 7 m^2 instead of the 3 m circle the reference flew with, the
    config's note, 0.30 %, 0.04 %, 0.56 %). After staging the one reference trajectory holds a
    pitching moment proportional to the pitch rate that its aerodynamic model does not have (an artefact that adds
    -4.4 deg of pitch by 200 s), and the undamped pitch oscillation of the ascent leaves a coast rate that is
    sensitive to everything before it: the second stage's burn is not compared."""
    ref = reference(17, "06")
    s = at_reference_times(flown(17), ref)
    stage1 = (ref["time"] <= 134.1) & (ref["altitudeMsl_ft"] * FT > 1000.0)
    alt = s["altitude_msl"][stage1] / (ref["altitudeMsl_ft"][stage1] * FT) - 1
    v = np.linalg.norm(np.stack([s["eci_velocity_x"], s["eci_velocity_y"], s["eci_velocity_z"]]), axis=0)[stage1]
    v_ref = np.linalg.norm(np.stack([ref["eiVelocity_ft_s_X"], ref["eiVelocity_ft_s_Y"],
                                     ref["eiVelocity_ft_s_Z"]]), axis=0)[stage1] * FT
    fpa_ref = np.degrees(np.arctan2(-ref["feVelocity_ft_s_Z"], np.hypot(ref["feVelocity_ft_s_X"],
                                                                         ref["feVelocity_ft_s_Y"])))[stage1]
    fpa = s["flight_path_angle"][stage1]
    assert np.max(np.abs(alt)) < 0.005
    assert np.max(np.abs(v / v_ref - 1)) < 0.005
    assert np.max(np.abs(fpa / fpa_ref - 1)) < 0.005
