"""Deployment on a condition over the flight state (issue #16): `deploy: {when: "vertical_speed < 5 m/s and altitude
> 1000 m"}`, parsed without eval, located like any other state event."""

import numpy as np
import pytest

from rocketsim_cli.config.conditions import holds, parse_condition
from rocketsim_cli.config.issues import load_config
from rocketsim_cli.errors import ConfigError, DesignError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALISTO = CONFIGS / "examples" / "calisto.yaml"


def _fly(attitude, *devices):
    recovery = ", ".join(devices)
    cfg, _ = load_config(CALISTO, [f"simulation.attitude={attitude}", f"rocket.recovery=[{recovery}]"])
    return solve(build_flight_model(cfg))


def _event(r, name):
    return next(e for e in r.events if e.name == name)


def _at(r, t, series):
    return float(np.interp(t, r.series["time"], r.series[series]))


def test_the_language_reads_units_aliases_and_precedence():
    node = parse_condition("vz < 5 m/s and altitude > 1 km or not (q > 50 kPa)")
    assert node == ("or", ("and", ("cmp", "vertical_speed", "<", 5.0), ("cmp", "altitude", ">", 1000.0)),
                    ("not", ("cmp", "dynamic_pressure", ">", 50000.0)))
    assert parse_condition("1000 m < altitude") == ("cmp", "altitude", ">", 1000.0)
    assert holds(node, {"vertical_speed": 0.0, "altitude": 1500.0, "dynamic_pressure": 1e6})
    assert not holds(node, {"vertical_speed": 0.0, "altitude": 500.0, "dynamic_pressure": 1e6})
    assert holds(node, {"vertical_speed": 9.0, "altitude": 500.0, "dynamic_pressure": 10.0})


@pytest.mark.parametrize("text, words", [
    ("vz < 5 kg", "expected a speed"),
    ("speed > 3 m/s and", "expected a comparison at the end"),
    ("vx > 3 m/s", "expected a flight quantity (time, altitude"),
    ("__import__('os') > 1", "expected a comparison"),  # never evaluated: no Python in the language
    ("altitude > 3 km)", "expected 'and', 'or' or the end"),
])
def test_a_wrong_condition_is_one_clear_message(text, words):
    with pytest.raises(ConfigError) as exc:
        load_config(CALISTO, [f'rocket.recovery[0].deploy={{when: "{text}"}}'])
    msg = str(exc.value)
    assert "rocket.recovery[0].deploy" in msg and words in msg


@pytest.mark.parametrize("attitude", ["pitch", "6dof"])
def test_a_condition_fires_at_the_state_it_names(attitude):
    # a drogue on "falling faster than 20 m/s": no device before it, so the rocket falls ballistic from apogee
    r = _fly(attitude, '{name: drogue, cds: 1 m^2, deploy: {when: "vertical_speed < -20 m/s"}}')
    e = _event(r, "drogue deployed")
    assert e.time_s > r.summary["apogee_time_s"]
    assert _at(r, e.time_s - 1e-9, "velocity_up") == pytest.approx(-20.0, abs=1e-4)
    # "and": the same instant as the altitude trigger at 3000 m on the way down
    r1 = _fly(attitude, '{name: drogue, cds: 1 m^2, deploy: {when: "vz < 0 and altitude < 3000 m"}}')
    r2 = _fly(attitude, '{name: drogue, cds: 1 m^2, deploy: {at: altitude, value: 3000 m}}')
    assert _event(r1, "drogue deployed").time_s == pytest.approx(_event(r2, "drogue deployed").time_s, abs=1e-6)
    assert r1.summary["landing_time_s"] == pytest.approx(r2.summary["landing_time_s"], rel=1e-6)


def test_or_fires_at_the_first_and_not_negates():
    # Calisto passes 2000 m at about 7.5 s: "or time > 10 s" fires there; "not altitude < 1000 m" at 1000 m going up
    r = _fly("pitch", '{name: early, cds: 0.01 m^2, deploy: {when: "altitude > 2000 m or time > 10 s"}}',
             '{name: main, cds: 10 m^2, deploy: {when: "not altitude < 1000 m"}}')
    early, main = _event(r, "early deployed"), _event(r, "main deployed")
    assert main.altitude_m == pytest.approx(1000.0, abs=1e-3)
    assert main.time_s < r.summary["apogee_time_s"]
    # the main opened first (at 1000 m) and brought the rocket down: "time > 10 s" fired at 10 s
    assert early.time_s == pytest.approx(10.0, abs=1e-6)


def test_a_condition_true_on_the_pad_is_refused():
    with pytest.raises(DesignError) as exc:
        _fly("pitch", '{name: main, cds: 10 m^2, deploy: {when: "altitude < 300 m"}}')
    assert "already holds at lift-off" in str(exc.value)
