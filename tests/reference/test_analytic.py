"""Thesis section 5.7 validation cases with exact numbers, plus Earth rotation and convergence."""

import dataclasses
import math

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.kernel import layout as L
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

G0 = 9.80665


def _fly(path, overrides=()):
    cfg, _ = load_config(path, list(overrides))
    return solve(build_flight_model(cfg))


def test_vacuum_burn_matches_eq_5_2():
    r = _fly(CONFIGS / "validation" / "vacuum-burn.yaml")
    s = r.series
    t = s["time"]
    m0, mdot = 560.0, 289.0 / 32.0
    ve = 13000.0 / mdot
    burn = (t > 0.5) & (t <= 32.0)
    h = (ve / mdot) * ((m0 - mdot * t) * np.log((m0 - mdot * t) / m0) + mdot * t) - 0.5 * G0 * t**2  # eq. 5.2
    z = s["altitude"] - 9.0
    rel = np.abs(z[burn] - h[burn]) / h[burn]
    assert rel.max() < 1e-6  # thesis Fig. 5.17: ~3e-8 (3e-6 %)


def test_terminal_velocity_matches_eq_5_4_before_and_after_the_mass_loss():
    r = _fly(CONFIGS / "validation" / "terminal-velocity.yaml")
    s = r.series
    t, v = s["time"], s["velocity_up"]
    rho, cd, area = 1.225, 0.6, math.pi * 0.025**2 / 4
    from rocketsim_cli.design.recovery import terminal_velocity

    vt1 = terminal_velocity(0.0597, area * cd, rho)  # eq. 5.4
    vt2 = terminal_velocity(0.0297, area * cd, rho)
    assert vt1 == pytest.approx(57.0, abs=0.05) and vt2 == pytest.approx(40.2, abs=0.05)  # thesis values
    t_apo = r.summary["apogee_time_s"]
    fall = (t > t_apo) & (t < 25.0)
    exact = -vt1 * np.tanh(G0 * (t[fall] - t_apo) / vt1)  # free fall with quadratic drag from rest
    assert np.max(np.abs(v[fall] - exact)) < 0.005 * vt1
    after = t > 25.0
    v25 = -np.interp(25.0, t, v)
    exact2 = -vt2 / np.tanh(G0 * (t[after] - 25.0) / vt2 + math.atanh(vt2 / v25))  # faster than terminal
    assert np.max(np.abs(v[after] - exact2)) < 0.005 * vt2
    assert -v[-1] == pytest.approx(vt2, rel=0.005)  # Fig. 5.18: settles at 40.2 m/s


def _ballistic_model(speed, elevation_deg, rotation=False, lat=38.72):
    cfg, _ = load_config(CONFIGS / "validation" / "vacuum-burn.yaml",
                         [f"simulation.earth_rotation={'true' if rotation else 'false'}", f"site.latitude={lat}",
                          "simulation.max_time=100", "simulation.output_rate=100"])
    model = build_flight_model(cfg)
    km = model.kernel
    props = km.props.copy()
    props[:, L.P_THRUST] = 0.0
    props[:, L.P_MDOT] = 0.0
    props[:, L.P_MASS] = 560.0
    params = km.params.copy()
    params[L.PR_RAIL_LEN] = 0.0
    params[L.PR_T0] = 0.0
    km = km._replace(props=props, params=params)
    y0 = np.zeros(L.NSTATE)
    el = math.radians(elevation_deg)
    y0[L.IVY] = speed * math.cos(el)
    y0[L.IVZ] = speed * math.sin(el)
    return dataclasses.replace(model, kernel=km, y0=y0, liftoff_s=0.0)


def test_projectile_matches_eq_5_5_and_lands_at_minus_70_degrees():
    r = solve(_ballistic_model(30.0, 70.0))
    s = r.series
    t = s["time"]
    vh0 = 30.0 * math.sin(math.radians(70))
    z_exact = vh0 * t - 0.5 * G0 * t**2  # eq. 5.5 with h0 = 0
    mask = (t > 0.05) & (t < 2 * vh0 / G0 - 0.05)
    assert np.max(np.abs(s["altitude"][mask] - z_exact[mask]) / z_exact[mask]) < 1e-6
    assert r.summary["landing_time_s"] == pytest.approx(2 * vh0 / G0, rel=1e-9)
    assert s["flight_path_angle"][-1] == pytest.approx(-70.0, abs=1e-6)  # Fig. 5.20


def test_earth_rotation_drifts_a_vertical_shot_west_by_the_coriolis_amount():
    v0, lat = 100.0, 38.72
    r = solve(_ballistic_model(v0, 90.0, rotation=True, lat=lat))
    omega = 7.2921e-5
    expected_east = -4.0 / 3.0 * omega * math.cos(math.radians(lat)) * v0**3 / G0**2  # small-drift formula
    assert r.summary["landing_east_m"] == pytest.approx(expected_east, rel=0.01)
    r0 = solve(_ballistic_model(v0, 90.0, rotation=False, lat=lat))
    assert abs(r0.summary["landing_east_m"]) < 1e-9


THESIS_CASES = ["model-rocket.yaml", "sounding-rocket.yaml", "hpr.yaml", "model-rocket-75deg.yaml"]


@pytest.mark.parametrize("name", THESIS_CASES)
def test_halving_the_tolerance_changes_the_apogee_by_less_than_0_1_percent(name):
    a = _fly(CONFIGS / "thesis" / name).summary["apogee_m"]
    b = _fly(CONFIGS / "thesis" / name, ["simulation.rtol=5e-8", "simulation.atol=5e-7"]).summary["apogee_m"]
    assert b == pytest.approx(a, rel=1e-3)


def test_fixed_step_mode_agrees_with_error_control():
    a = _fly(CONFIGS / "thesis" / "model-rocket.yaml").summary["apogee_m"]
    b = _fly(CONFIGS / "thesis" / "model-rocket.yaml", ["simulation.step=0.002"]).summary["apogee_m"]
    assert b == pytest.approx(a, rel=1e-3)


def test_outputs_do_not_depend_on_internal_steps():
    a = _fly(CONFIGS / "thesis" / "model-rocket.yaml")
    b = _fly(CONFIGS / "thesis" / "model-rocket.yaml", ["simulation.max_step=0.01"])
    ta, tb = a.series["time"], b.series["time"]
    common = np.intersect1d(np.round(ta, 9), np.round(tb, 9))
    za = np.interp(common, ta, a.series["altitude"])
    zb = np.interp(common, tb, b.series["altitude"])
    assert np.max(np.abs(za - zb)) < 0.05  # metres over a 440 m flight


@pytest.mark.parametrize("attitude", ["thesis", "pitch", "6dof"])
def test_landing_in_the_wind_shear_is_the_converged_landing(attitude):
    """Under the canopy ROS2 runs at 10000 times rtol, except in the last five relaxation times (tau = V / 2g)
    above the ground, at 1000 times (stepping.landing_cap): the landing speed depends on them, in the wind's shear
    near the ground. Against the same flight at rtol 1e-12: the landing speed within 2e-4 (found 1e-5 to 3e-5; at
    10000 times all the way down 4e-4 to 7e-4, 1.6e-3 for the thesis HPR in 6dof), the landing point within 0.3 m
    of a 363 m drift (found 0.10-0.12 m)."""
    over = [f"simulation.attitude={attitude}"]
    a = _fly(CONFIGS / "examples" / "model-rocket.yaml", over).summary
    b = _fly(CONFIGS / "examples" / "model-rocket.yaml", over + ["simulation.rtol=1e-12", "simulation.atol=1e-12"]).summary
    assert a["descent_speed_mps"] == pytest.approx(b["descent_speed_mps"], rel=2e-4)
    assert math.hypot(a["landing_east_m"] - b["landing_east_m"], a["landing_north_m"] - b["landing_north_m"]) < 0.3


def test_descent_under_the_canopy_settles_at_the_terminal_velocity_of_eq_5_4():
    # the descent is integrated by the Rosenbrock method ROS2 (dopri54.step_ros2): in still air the rocket
    # must land at sqrt(2 m g / (rho CdA)) with the local density
    r = _fly(CONFIGS / "examples" / "model-rocket.yaml", ['environment.wind={"model": "none"}',
                                                          "simulation.gravity=constant",
                                                          "simulation.earth_rotation=false", "site.rail.elevation=90"])
    s = r.series
    m = s["mass"][-1]
    rho = s["air_density"][-1]
    cda = 0.695 * math.pi * 0.30**2 / 4
    expected = math.sqrt(2 * m * G0 / (rho * cda))
    assert r.summary["descent_speed_mps"] == pytest.approx(expected, rel=0.002)
    assert abs(r.summary["landing_east_m"]) < 0.5 and abs(r.summary["landing_north_m"]) < 0.5
