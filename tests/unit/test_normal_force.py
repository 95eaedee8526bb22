"""A measured normal force (issue #16): CNa and CP against Mach from CFD or RASAero replace Barrowman's sums."""

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.design import drag as dragmod
from rocketsim_cli.errors import ConfigError, DesignError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.kernel import layout as L
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALISTO = CONFIGS / "examples" / "calisto.yaml"
TABLE = "rocket.normal_force={points: [[0, 8.0, 1.80], [1.0, 10.0, 2.00]]}"


def test_the_table_gives_the_flights_cna_and_cp_at_its_mach_numbers():
    cfg, _ = load_config(CALISTO, ["simulation.attitude=pitch", TABLE])
    model = build_flight_model(cfg)
    lift = model.kernel.lift[0]
    i = int(np.argmin(np.abs(dragmod.MACH_GRID - 0.5)))
    m = dragmod.MACH_GRID[i]
    cna, cp = 8.0 + 2.0 * m, 1.80 + 0.2 * m
    assert lift[i, L.LF_CNA] == pytest.approx(cna, rel=1e-12)
    assert lift[i, L.LF_CNA_X] / lift[i, L.LF_CNA] == pytest.approx(cp, rel=1e-12)
    # the damping sum keeps Barrowman's spread of the parts about their CP
    plain = build_flight_model(load_config(CALISTO, ["simulation.attitude=pitch"])[0]).kernel.lift[0]
    spread = plain[i, L.LF_CNA_X2] / plain[i, L.LF_CNA] - (plain[i, L.LF_CNA_X] / plain[i, L.LF_CNA]) ** 2
    assert lift[i, L.LF_CNA_X2] == pytest.approx(cna * (cp * cp + spread), rel=1e-9)
    r = solve(model)
    s = r.series
    up = (s["time"] > r.summary["rail_exit_time_s"]) & (s["time"] < r.summary["apogee_time_s"])
    assert np.allclose(s["cp"][up], np.interp(s["mach"][up], [0, 1], [1.8, 2.0]), rtol=0, atol=2e-3)
    assert r.complete


def test_a_rocket_that_drops_parts_refuses_one_table():
    with pytest.raises(DesignError) as exc:
        build_flight_model(load_config(CONFIGS / "thesis" / "sounding-rocket.yaml", [TABLE])[0])
    assert "changes as it drops parts" in str(exc.value)


def test_a_wrong_table_is_one_clear_message():
    with pytest.raises(ConfigError) as exc:
        load_config(CALISTO, ["rocket.normal_force={points: [[0, -8.0, 1.8]]}"])
    assert "a CNa > 0" in str(exc.value)


def test_a_cp_past_the_rocket_or_a_repeated_mach_is_refused(tmp_path):
    for table in ("{points: [[0, 9, 180]]}", "{points: [[0, 9, 1.8], [0, 8, 1.9]]}"):
        cfg, _ = load_config(CALISTO, [f"rocket.normal_force={table}"])
        with pytest.raises(DesignError) as exc:
            build_flight_model(cfg)
        assert "expected CPs within the rocket and one row per Mach number" in str(exc.value)
    path = tmp_path / "nf.csv"
    path.write_text("mach,cp,cna\n0,1.8,9\n1,2.0,10\n")
    cfg, _ = load_config(CALISTO, [f"rocket.normal_force={{file: {path}}}"])
    lift = build_flight_model(cfg).kernel.lift[0]
    assert lift[0, L.LF_CNA] == pytest.approx(9.0)  # the header's order, not the columns' positions
