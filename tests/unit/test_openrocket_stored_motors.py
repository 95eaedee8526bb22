"""Motors the library lacks, recovered from OpenRocket's stored series where they burn alone."""

import numpy as np
import pytest

from rocketsim_cli.config.issues import validate
from rocketsim_cli.config.loader import RawDocument
from rocketsim_cli.io.openrocket import import_ork, read_ork_xml
from rocketsim_cli.io.openrocket.motors import _mounts
from rocketsim_cli.io.openrocket.stored_motors import recover_motors, stored_series
from rocketsim_cli.propulsion.library import MotorLibrary
from tests.conftest import ROOT

DATA = ROOT / "tests" / "data" / "openrocket"


def _library_masses(label):
    try:
        d = MotorLibrary().find(label)[0].data
    except Exception:
        return None
    return d.propellant_mass_kg, d.total_mass_kg


def _recover(stem, wanted, prefer=None):
    root = read_ork_xml(DATA / f"{stem}.ork")
    sims = list(root.iter("simulation"))
    return root, sims, recover_motors(sims, lambda cid: _mounts(root, cid), set(wanted), _library_masses, prefer)


def test_an_air_started_cluster_motor_is_recovered_where_the_core_has_burnt_out():
    # Airstart timing, simulation 5: the K550W core burns 0-3.356 s, the three I211W 6-8.324 s: in that window
    # the thrust is the three I211W alone, and the motor mass is theirs plus the K550W's empty case
    root, sims, found = _recover("airstart-timing", {"AeroTech I211W"}, prefer=4)
    m = found["AeroTech I211W"]
    assert m.simulation == 4 and (m.start_s, m.end_s) == (6.0, 8.324)
    t, f = (np.array(c) for c in zip(*m.thrust_curve))
    impulse = np.trapezoid(f, t)
    assert 320 < impulse < 640  # an I motor
    burning = np.diff(t)[(f[1:] > 0.05 * f.max()) & (f[:-1] > 0.05 * f.max())].sum()
    assert impulse / burning == pytest.approx(211, rel=0.25)  # "I211": 211 N average (as tests of the library)
    # independent check: at lift-off of simulation 1 the motor mass is the loaded K550W and three I211W
    mm0 = stored_series(sims[0])["Motor mass"][0]
    k550_total = _library_masses("AeroTech K550W")[1]
    assert m.total_mass == pytest.approx((mm0 - k550_total) / 3, rel=0.005)
    assert 0 < m.propellant_mass < m.total_mass


def test_a_window_with_another_motor_burning_is_not_used():
    # Airstart timing, simulation 1 lights all four motors at launch: nothing burns alone there, so the I211W
    # comes from another simulation (the first, in file order, where the core has burnt out: simulation 4)
    _, _, found = _recover("airstart-timing", {"AeroTech I211W"}, prefer=0)
    assert found["AeroTech I211W"].simulation == 3


def test_two_stage_motors_are_recovered_stage_by_stage():
    # Two stage high power rocket, simulation 2: an I357T booster (0-1.515 s) below an I59WN sustainer lit at
    # separation. The sustainer's window is alone aboard; the booster's needs the sustainer's loaded mass,
    # which is then known from its own window
    root, sims, found = _recover("two-stage-high-power", {"AeroTech I357T", "AeroTech I59WN"}, prefer=1)
    booster, sustainer = found["AeroTech I357T"], found["AeroTech I59WN"]
    mm = stored_series(sims[1])["Motor mass"]
    assert booster.total_mass + sustainer.total_mass == pytest.approx(mm[0], rel=1e-9)
    for m, avg in ((booster, 357), (sustainer, 59)):
        t, f = (np.array(c) for c in zip(*m.thrust_curve))
        burning = np.diff(t)[(f[1:] > 0.05 * f.max()) & (f[:-1] > 0.05 * f.max())].sum()
        assert np.trapezoid(f, t) / burning == pytest.approx(avg, rel=0.25)  # the designation's average thrust
    # simulation 1 flies an H148R in each stage: the loaded mass is half the motor mass at lift-off
    _, sims, found = _recover("two-stage-high-power", {"AeroTech H148R"}, prefer=0)
    assert found["AeroTech H148R"].total_mass == pytest.approx(stored_series(sims[0])["Motor mass"][0] / 2,
                                                              rel=1e-6)


@pytest.mark.parametrize("i", [0, 1])
def test_the_two_stage_design_flies_with_recovered_motors(i):
    from rocketsim_cli.flight.build import build_flight_model
    from rocketsim_cli.flight.solve import solve

    path = DATA / "two-stage-high-power.ork"
    imp = import_ork(path, i)
    # the booster's chute leaves with the booster (its descent is not flown): carried as a mass, not opened
    names = [r["name"] for r in imp.config["rocket"]["recovery"]]
    assert "Booster Chute" not in names and any("Booster Chute recovers the separated" in w for w in imp.warnings)
    res = solve(build_flight_model(validate(RawDocument(imp.config, {}, path))))
    fd = imp.simulations[i]["flightdata"]
    # measured 2026-12-13: apogee +4.8 % / +3.9 %, flight time +4.4 % / +3.3 %
    assert res.summary["apogee_m"] == pytest.approx(float(fd["maxaltitude"]), rel=0.07)
    assert res.summary["landing_time_s"] == pytest.approx(float(fd["flighttime"]), rel=0.07)
    # OpenRocket's ground-hit velocity is the speed over the ground, drift included (measured +0.9 %)
    assert res.summary["ground_hit_speed_mps"] == pytest.approx(float(fd["groundhitvelocity"]), rel=0.05)
    assert res.summary["ground_hit_speed_mps"] > res.summary["descent_speed_mps"]


def test_parts_nested_at_any_depth_count():
    # Two stage high power rocket: bulkheads inside couplers inside the switch band, and in the booster a
    # coupler inside a coupler inside the inner tube (59.5 g: 0.1397 m of 3.2 mm wall at 603.3 kg/m^3)
    import math

    from rocketsim_cli.flight.build_rocket import build_assembly

    path = DATA / "two-stage-high-power.ork"
    imp = import_ork(path, 0)
    booster = imp.config["rocket"]["stages"][0]
    nested = math.pi * (0.0365506**2 - (0.0365506 - 0.0032131) ** 2) * 0.1397 * 603.3
    assert any(pm["mass"] == pytest.approx(nested, rel=1e-6) for pm in booster["point_masses"])
    sustainer = imp.config["rocket"]["stages"][1]
    assert sum(pm["name"] == "Bulkhead" for pm in sustainer["point_masses"]) == 6  # four in the switch band
    seg = build_assembly(validate(RawDocument(imp.config, {}, path))).segments[0]
    # OpenRocket's stored lift-off mass 2.574 kg; measured 2026-12-13: +0.0 % (-4.4 % with one level of
    # nesting, -1.4 % before the fin tabs' 35 g)
    assert seg.mass[0] == pytest.approx(2.574, rel=0.005)
