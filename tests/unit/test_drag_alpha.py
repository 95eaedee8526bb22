"""CD against Mach and the angle of attack (issue #16), as RocketPy >= 1.12 and RASAero users give it."""

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.errors import DesignError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.kernel import layout as L
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALISTO = CONFIGS / "examples" / "calisto.yaml"


def _table(tmp_path, rows="0,0,0.40\n0,10,0.70\n2,0,0.40\n2,10,0.70\n"):
    path = tmp_path / "cd_alpha.csv"
    path.write_text("mach,alpha,cd\n" + rows)
    return path


@pytest.mark.parametrize("attitude", ["thesis", "6dof"])
def test_the_flights_cd_follows_the_table_at_its_angle_of_attack(tmp_path, attitude):
    # a crosswind makes the angle of attack; the CD is 0.40 + 0.03 per degree, bilinear in the table
    cfg, _ = load_config(CALISTO, [f"simulation.attitude={attitude}", f"rocket.drag={{model: table, file: "
                                   f"{_table(tmp_path)}}}", "environment.wind.speed=8 m/s"])
    model = build_flight_model(cfg)
    assert model.kernel.flags[L.FL_CD_AOA] == 1
    r = solve(model)
    s = r.series
    up = (s["time"] > r.summary["rail_exit_time_s"]) & (s["time"] < r.summary["apogee_time_s"] - 1.0)
    alpha = np.abs(s["angle_of_attack"][up])
    assert alpha.max() > 1.0  # the table's axis is exercised
    assert np.allclose(s["cd"][up], 0.40 + 0.03 * np.minimum(alpha, 10.0), atol=1e-6)


def test_a_power_on_table_against_alpha_needs_a_power_off_one_against_alpha(tmp_path):
    cfg, _ = load_config(CALISTO, [f"rocket.drag={{model: table, points: [[0, 0.4], [2, 0.4]], power_on: {{file: "
                                   f"{_table(tmp_path)}}}}}"])
    with pytest.raises(DesignError) as exc:
        build_flight_model(cfg)
    assert "angle of attack beside a power-off CD that has none" in str(exc.value)


def test_a_table_with_a_missing_row_is_refused(tmp_path):
    path = _table(tmp_path, "0,0,0.4\n0,10,0.7\n2,0,0.4\n")
    cfg, _ = load_config(CALISTO, [f"rocket.drag={{model: table, file: {path}}}"])
    with pytest.raises(DesignError) as exc:
        build_flight_model(cfg)
    assert "every Mach number with every angle of attack" in str(exc.value)


@pytest.mark.parametrize("header, rows, words", [
    ("mach,aoa,cd", "0,0,0.4\n0,10,0.7\n", "expected the columns mach, cd (or mach, alpha, cd"),
    ("mach,alpha,cd", "0,-10,0.7\n0,0,0.4\n0,10,0.7\n", "expected angles of attack from 0 deg"),
])
def test_a_table_with_unknown_columns_or_negative_angles_is_named(tmp_path, header, rows, words):
    path = tmp_path / "t.csv"
    path.write_text(header + "\n" + rows)
    cfg, _ = load_config(CALISTO, [f"rocket.drag={{model: table, file: {path}}}"])
    with pytest.raises(DesignError) as exc:
        build_flight_model(cfg)
    assert words in str(exc.value)


def test_inspect_reads_an_alpha_table_at_zero_angle(tmp_path):
    from rocketsim_cli.api.reports import drag_breakdown
    from rocketsim_cli.flight.build_rocket import build_assembly

    cfg, _ = load_config(CALISTO, [f"rocket.drag={{model: table, file: {_table(tmp_path)}}}"])
    info = drag_breakdown(cfg, build_assembly(cfg), machs=(0.3, 1.0))
    assert info["configurations"][0]["total"] == pytest.approx([0.40, 0.40])
