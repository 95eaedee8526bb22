"""Rockets in 6-DOF (simulation.attitude: 6dof): the same rocket flown by the pitch model and by the rigid body,
the roll of canted fins against the equilibrium its coefficients imply, the frames' and the Earth's conversions."""

import math

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALM = ["environment.wind.speed=0"]


def fly(path, overrides=()):
    cfg, _ = load_config(CONFIGS / path, list(overrides))
    model = build_flight_model(cfg)
    return model, solve(model)


@pytest.mark.parametrize("path", ["thesis/model-rocket.yaml", "thesis/hpr.yaml"])
def test_six_dof_and_the_pitch_model_agree_without_wind(path):
    """The issue's check: apogees within 1 % (found: 0.1 % and 0.01 %); rail exit and Mach within 0.2 %. The
    descent speeds at landing differ by 0.23 % at the default tolerances, 0.13 % converged (rtol 1e-10: 4.9971 and
    4.9906 m/s for the model rocket): the descent's ROS2 steps run at 10000 times rtol in both models (1000 times
    in the last relaxation times above the ground)."""
    _, pitch = fly(path, CALM + ["simulation.attitude=pitch"])
    _, six = fly(path, CALM + ["simulation.attitude=6dof"])
    a, b = pitch.summary, six.summary
    assert six.complete and pitch.complete
    assert b["apogee_m"] == pytest.approx(a["apogee_m"], rel=0.01)
    assert b["apogee_time_s"] == pytest.approx(a["apogee_time_s"], rel=0.01)
    assert b["rail_exit_speed_mps"] == pytest.approx(a["rail_exit_speed_mps"], rel=2e-3)
    assert b["descent_speed_mps"] == pytest.approx(a["descent_speed_mps"], rel=3e-3)
    assert b["max_mach"] == pytest.approx(a["max_mach"], rel=2e-3)


def test_canted_fins_spin_the_rocket_up_to_the_equilibrium_roll_rate():
    """Roll moment qbar F - rho V p D / 2 (F the cant's forcing, D the damping integral, design/fins.py): Ixx p' =
    rho V D (p_eq - p) / 2 with p_eq = V F / D, a first-order lag of time constant tau = 2 Ixx / (rho V D) (a few
    ms low down, 40 ms at 5 km) behind an equilibrium that falls with the speed: p = p_eq - tau p_eq' to first
    order. A positive cant rolls positively."""
    model, r = fly("thesis/hpr.yaml", CALM + ["simulation.attitude=6dof", "rocket.stages[0].fins.cant=1deg"])
    s = r.series
    seg = [g for g in model.assembly.segments if g.t0 <= 10.0 < g.t1][0]
    assert seg.roll_forcing > 0 and seg.roll_damping > 0
    coast = (s["time"] > 6.0) & (s["time"] < 20.0)
    p_eq = np.degrees(s["air_speed"] * seg.roll_forcing / seg.roll_damping)
    with np.errstate(divide="ignore"):  # at rest on the pad
        tau = 2 * seg.axial_inertia[0] / (s["air_density"] * s["air_speed"] * seg.roll_damping)
    lagged = p_eq - tau * np.gradient(p_eq, s["time"])
    assert np.all(s["roll_rate"][coast] > 0)
    assert np.max(np.abs(s["roll_rate"][coast] / p_eq[coast] - 1)) < 0.02  # the lag alone: 0.3 -> 1.4 %
    assert np.max(np.abs(s["roll_rate"][coast] / lagged[coast] - 1)) < 1e-3
    # the damping integral by hand for the HPR's three fins (root 12, tip 6, span 12 cm on a 7.5 cm body)
    r_b, cr, ct, b, n = 0.0375, 0.12, 0.06, 0.12, 3
    y = np.linspace(0.0, b, 20001)
    chord = cr + (ct - cr) * y / b
    damping = n * 2 * math.pi * np.trapezoid(chord * (r_b + y) ** 2, y)
    assert seg.roll_damping == pytest.approx(damping, rel=1e-3)


def test_a_gust_turns_the_rigid_body_as_it_turns_the_pitch_model():
    """A 25 m/s gust at 2 s (thesis Fig. 5.14): the body noses into the gusted air speed, so the angle of attack
    right after it is eq. 2.2's angle between the air speeds with and without the gust, the pitch model's start
    (found 16.171 deg against 16.151: the rigid body's wind is taken at the CM, the pitch model's at the nose), and
    the oscillation that follows has the pitch model's period (peaks found at the same instants to 10 ms) and
    nearly its damping (the first three peaks 2.6-6.2 % higher: the rigid body's damping moment)."""
    from scipy.signal import find_peaks

    gust = ['environment.gusts=[{"time": 2.0, "speed": 25}]', "simulation.output_rate=200"]
    peaks = {}
    for attitude in ("pitch", "6dof"):
        r = fly("thesis/model-rocket.yaml", gust + [f"simulation.attitude={attitude}"])[1]
        t, a = r.series["time"], np.abs(r.series["angle_of_attack"])
        m = (t >= 2.0) & (t < 2.6)
        i = find_peaks(a[m])[0][:3]
        peaks[attitude] = (a[np.searchsorted(t, 2.0 - 1e-9)], t[m][i], a[m][i])
        assert "gust 1" in [e.name for e in r.events]
    (a0, tp, ap), (b0, tq, bq) = peaks["pitch"], peaks["6dof"]
    assert b0 == pytest.approx(a0, abs=0.05) and b0 > 15.0
    assert np.abs(tq - tp).max() <= 0.011
    assert np.all(np.abs(bq / ap - 1.0) < 0.08)


def test_a_rail_elevation_sample_flies_the_same_fast_and_rebuilt():
    """dispersion/apply.py's fast path for a rail sample takes the rail and the start state from the same place as
    a full build (flight/build.launch_state), in 6dof as in the pitch model."""
    from rocketsim_cli.config.loader import load_document
    from rocketsim_cli.dispersion.apply import ModelFactory
    from rocketsim_cli.dispersion.run import lean_flight

    for attitude in ("pitch", "6dof"):
        doc = load_document(CONFIGS / "thesis" / "hpr.yaml")
        doc.data["simulation"]["attitude"] = attitude
        fac = ModelFactory(doc)
        over = ["site.rail.elevation=80deg"]
        fast = lean_flight(fac.model_for(over, ["site.rail.elevation"]))[0]
        cfg = fac.config_for(over)
        full = lean_flight(build_flight_model(cfg))[0]
        assert np.allclose(fast, full, rtol=1e-9, equal_nan=True), attitude


def test_a_thrust_scale_sample_flies_the_same_fast_and_rebuilt():
    """A sample that scales a motor's thrust only rescales that motor's thrust rows (dispersion/apply.py) instead
    of rebuilding the rocket: the same flight to 1e-9 as a full build, for the stage motor of a one-stage rocket
    (with a misaligned motor in 6dof: the lateral thrust scales too) and for one stage of the two-stage model
    rocket, and with the rail moved in the same sample."""
    from rocketsim_cli.config.loader import load_document
    from rocketsim_cli.dispersion.apply import ModelFactory
    from rocketsim_cli.dispersion.run import lean_flight

    cases = [("thesis/hpr.yaml", ["rocket.stages[0].motor.thrust_scale=1.07"], "pitch"),
             ("thesis/hpr.yaml", ["rocket.stages[0].motor.thrust_scale=0.93", "site.rail.elevation=84deg"], "6dof"),
             ("thesis/model-rocket.yaml", ["rocket.stages[0].motor.thrust_scale=1.05"], "6dof")]
    for path, over, attitude in cases:
        doc = load_document(CONFIGS / path)
        doc.data["simulation"]["attitude"] = attitude
        if attitude == "6dof" and path.endswith("hpr.yaml"):
            doc.data["rocket"]["stages"][0]["motor"] = dict(doc.data["rocket"]["stages"][0]["motor"],
                                                            misalignment="0.1 deg")
        elif isinstance(doc.data["rocket"]["stages"][0]["motor"], str):
            doc.data["rocket"]["stages"][0]["motor"] = {"name": doc.data["rocket"]["stages"][0]["motor"]}
        fac = ModelFactory(doc)
        model = fac.model_for(over, [o.split("=")[0] for o in over])
        assert model.kernel.props is not fac.base.kernel.props  # the fast path, not a rebuild
        fast = lean_flight(model)[0]
        full = lean_flight(build_flight_model(fac.config_for(over)))[0]
        assert np.allclose(fast, full, rtol=1e-9, equal_nan=True), (path, over)
        assert not np.allclose(fast, lean_flight(fac.base)[0], rtol=1e-4, equal_nan=True)  # and it changed it


def test_a_mass_sample_flies_the_same_assembled_again_and_rebuilt():
    """A sample that changes a part's mass assembles the rocket again but keeps the base's drag tables and
    atmosphere (dispersion/apply.py): the same flight to 1e-9 as a full build, with the wind changed too."""
    from rocketsim_cli.config.loader import load_document
    from rocketsim_cli.dispersion.apply import ModelFactory
    from rocketsim_cli.dispersion.run import lean_flight

    for attitude in ("pitch", "6dof"):
        doc = load_document(CONFIGS / "thesis" / "hpr.yaml")
        doc.data["simulation"]["attitude"] = attitude
        fac = ModelFactory(doc)
        over = ["rocket.stages[0].nose.mass=0.95 kg", "environment.wind.speed=6 m/s"]
        model = fac.model_for(over, ["rocket.stages[0].nose.mass", "environment.wind.speed"])
        assert model.assembly.drag_tables is fac.base.assembly.drag_tables  # taken, not computed again
        fast = lean_flight(model)[0]
        full = lean_flight(build_flight_model(fac.config_for(over)))[0]
        assert np.allclose(fast, full, rtol=1e-9, equal_nan=True), attitude
        assert not np.allclose(fast, lean_flight(fac.base)[0], rtol=1e-4, equal_nan=True)


def test_heikkinen_geodetic_agrees_with_the_iterative_inverse():
    from rocketsim_cli.constants import WGS84_A_M
    from rocketsim_cli.environment.earth import E2, ecef_to_geodetic, geodetic_to_ecef
    from rocketsim_cli.flight.kernel.geodesy import geodetic
    from rocketsim_cli.flight.kernel.layout import EARTH_WGS84

    rng = np.random.default_rng(1)
    lat = rng.uniform(-89.9, 89.9, 200)
    lon = rng.uniform(-180, 180, 200)
    h = rng.uniform(-400, 300e3, 200)
    xyz = geodetic_to_ecef(lat, lon, h)
    for i in range(len(lat)):
        la, lo, hh = geodetic(EARTH_WGS84, WGS84_A_M, E2, *xyz[i])
        assert math.degrees(la) == pytest.approx(lat[i], abs=1e-9)
        assert math.degrees(lo) == pytest.approx(lon[i], abs=1e-9)
        assert hh == pytest.approx(h[i], abs=1e-4)
    la2, _, h2 = ecef_to_geodetic(xyz)
    assert np.allclose(la2, lat, atol=1e-9) and np.allclose(h2, h, atol=1e-4)


def test_euler_angles_and_quaternions_round_trip():
    from rocketsim_cli.flight import frames

    rng = np.random.default_rng(2)
    for _ in range(100):
        yaw, pitch, roll = rng.uniform(-math.pi, math.pi), rng.uniform(-1.5, 1.5), rng.uniform(-math.pi, math.pi)
        c = frames.euler_to_dcm(yaw, pitch, roll)
        assert np.allclose(c @ c.T, np.eye(3), atol=1e-12)
        q = frames.dcm_to_quaternion(c.T)  # body -> NED
        assert np.allclose(frames.quaternion_to_dcm(q), c.T, atol=1e-12)
        back = frames.dcm_to_euler(c)
        assert np.allclose(back, (yaw, pitch, roll), atol=1e-10)


@pytest.mark.parametrize("attitude", ["pitch", "6dof"])
def test_the_rocket_leaves_the_rail_when_its_last_button_does(attitude):
    """rail.rail_length: the whole rail, the aft end at its foot; the travel ends when the aft-most button passes
    the rail's top: 5.2 m - (2.53266 m rocket - (0.55829 m nose + 1.5 m down the body)) = 4.72563 m."""
    over = [f"simulation.attitude={attitude}", "site.rail.rail_length=5.2m",
            "rocket.stages[0].rail_buttons={count: 2, diameter: 11 mm, height: 8 mm, positions: [0.6 m, 1.5 m]}"]
    model, r = fly("examples/calisto.yaml", over)
    travel = 5.2 - (2.532656 - (0.55829 + 1.5))
    exit_ = next(e for e in r.events if e.kind == "rail_exit")
    lift = next(e for e in r.events if e.kind == "liftoff")
    assert (exit_.altitude_m - lift.altitude_m) / math.sin(math.radians(85)) == pytest.approx(travel, abs=1e-6)
    with pytest.raises(Exception, match="rail_buttons or launch_lugs"):
        fly("examples/calisto.yaml", ["site.rail.rail_length=5.2m"])


def test_a_misaligned_motor_trims_the_rocket_at_the_angle_its_moment_balance_gives():
    """A thrust line tilted by delta, lever l behind the CM: at rail exit (no angle of attack, no rate) the pitching
    moment is the thrust's alone, T tan(delta) l on the axial thrust; later the rocket trims where CNa qbar A
    (x_cp - x_cm) alpha = T tan(delta) l. The pitch oscillation from the rail (2.2 Hz, damping ratio 0.07) has not
    died out in the burn, so the trim is compared as a mean over 2.5-3.8 s: 0.186 against 0.178 deg found (the
    trim falls from 0.27 to 0.08 deg as qbar grows). An aligned motor flies at a few hundredths of a degree."""
    # no fin cant (its roll would turn the moment's plane) and CNa at every Mach the one the trim formula takes
    over = CALM + ["rocket.stages[0].fins.cant=0deg", "rocket.fin_lift=barrowman",
                   "simulation.attitude=6dof", "rocket.stages[0].motor.misalignment=0.2deg",
                   "rocket.stages[0].motor.misalignment_roll=90deg", "simulation.output_rate=500Hz",
                   "simulation.max_time=30s"]
    model, r = fly("examples/calisto.yaml", over)
    s = r.series
    seg = [g for g in model.assembly.segments if g.t0 <= 3.0 < g.t1][0]
    k = math.tan(math.radians(0.2))
    i = np.searchsorted(s["time"], next(e.time_s for e in r.events if e.kind == "rail_exit"))
    lever_exit = np.interp(s["time"][i], seg.time_s, seg.x_nozzle - seg.cm)
    assert s["aero_moment_m"][i] == pytest.approx(s["thrust"][i] * k * lever_exit, rel=1e-6)
    burn = (s["time"] > 2.5) & (s["time"] < 3.8)
    lever = np.interp(s["time"][burn], seg.time_s, seg.x_nozzle - seg.cm)
    arm = s["cp"][burn] - s["cm"][burn]
    trim = np.degrees(s["thrust"][burn] * k * lever
                      / (seg.cna[0] * s["dynamic_pressure"][burn] * s["reference_area"][burn] * arm))
    assert np.mean(s["alpha"][burn]) == pytest.approx(np.mean(trim), rel=0.1)
    assert np.max(np.abs(s["sideslip"][burn])) < 0.01 * np.max(np.abs(s["alpha"][burn]))  # in the pitch plane
    _, straight = fly("examples/calisto.yaml", CALM + ["rocket.stages[0].fins.cant=0deg", "simulation.attitude=6dof",
                                                       "simulation.max_time=30s"])
    t = straight.series["time"]
    # what is left of the gravity turn's own transient off the 85 deg rail: 0.022 deg
    assert np.max(np.abs(straight.series["angle_of_attack"][(t > 2.5) & (t < 3.8)])) < 0.05


def test_gusts_are_named_as_listed_and_those_that_cannot_act_are_warned():
    """A gust acts in free flight only: one on the rail and one after the landing each give a warning; gusts are
    numbered in the order the file lists them, whatever their times; a 6dof flight's figures include its
    attitude figure, from the Python API as from `fly --plot`."""
    gusts = ('environment.gusts=[{"time": 3.0, "speed": 20}, {"time": 0.1, "speed": 20}, '
             '{"time": 500.0, "speed": 20}]')
    _, r = fly("examples/model-rocket.yaml", [gusts])
    names = {e.name: e.time_s for e in r.events if e.kind == "gust"}
    assert names == {"gust 1": pytest.approx(3.0), "gust 2": pytest.approx(0.1)}
    assert any("gust 2 at 0.1 s came on the rail" in w for w in r.warnings)
    assert any("gust 3 at 500 s is after the flight's end" in w for w in r.warnings)
    assert not any("gust 1" in w for w in r.warnings)
    from rocketsim_cli.api import load

    assert "attitude" in load(CONFIGS / "examples" / "model-rocket.yaml").fly().figures(only=["attitude"])
