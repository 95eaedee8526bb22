"""Air brakes (issue #16): a CD added against deployment and Mach, moved at a sampling rate by a schedule in time or
altitude or by the apogee controller, with a travel-time limit."""

import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.errors import ConfigError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALISTO = CONFIGS / "examples" / "calisto.yaml"
BRAKE_CD = "[[0, 0, 0], [0, 1, 0], [1, 0, 0.8], [1, 1, 0.9]]"  # on 0.01 m^2; Calisto's reference area 0.01267 m^2


def _fly(*sets):
    cfg, _ = load_config(CALISTO, list(sets))
    return solve(build_flight_model(cfg))


@pytest.mark.parametrize("attitude", ["pitch", "6dof"])
@pytest.mark.parametrize("target", [2600.0, 3000.0])
def test_the_controller_holds_the_target_apogee_within_one_per_cent(attitude, target):
    free = _fly(f"simulation.attitude={attitude}").summary["apogee_m"]
    r = _fly(f"simulation.attitude={attitude}",
             f"rocket.air_brakes={{cd: {BRAKE_CD}, reference_area: 0.01 m^2, target_apogee: {target} m}}")
    s = r.summary
    assert free > 3250  # without the brake Calisto climbs 3290 m: the brake has 10-20 % to take off
    assert s["apogee_m"] == pytest.approx(target, rel=0.01)
    d = r.series["air_brake_deployment"]
    t = r.series["time"]
    assert np.all(d[t < s["burnout_time_s"] - 1e-9] == 0.0)  # the controller starts at the last burnout
    assert 0.1 < s["air_brake_max_deployment"] <= 1.0
    # at 20 Hz and 0.5 s from closed to open, one sample moves it by at most 0.1
    assert np.max(np.abs(np.diff(d))) <= 0.1 + 1e-12


def test_a_brake_open_from_the_start_adds_its_cd_to_the_rockets():
    # hand calculation: a constant CD 0.5 and a brake of CD 0.3 on the same reference area, open from lift-off,
    # fly as a constant CD 0.8. Tight tolerances: at the default rtol the brake's sampling instants, which cut the
    # steps, alone move the apogee by 7e-6 (2512.3026 m converged; the plain flight at rtol 1e-7 is 0.018 m off)
    tight = ["simulation.attitude=pitch", "simulation.rtol=1e-10", "simulation.atol=1e-9"]
    braked = _fly(*tight, "rocket.drag={model: constant, value: 0.5}",
                  "rocket.air_brakes={cd: [[0, 0, 0.3], [1, 0, 0.3]], schedule: [[0, 1]], travel_time: 0}")
    plain = _fly(*tight, "rocket.drag={model: constant, value: 0.8}")
    assert braked.summary["apogee_m"] == pytest.approx(plain.summary["apogee_m"], rel=1e-7)
    assert braked.summary["apogee_time_s"] == pytest.approx(plain.summary["apogee_time_s"], rel=1e-7)
    assert np.all(braked.series["air_brake_deployment"] == 1.0)


def test_a_time_schedule_moves_at_the_travel_rate():
    r = _fly("simulation.attitude=pitch", "simulation.output_rate=100 Hz",
             "rocket.air_brakes={cd: [[0, 0, 0], [1, 0, 0.5]], schedule: [[6, 0], [6.001, 1]], sampling_rate: 10 Hz, "
             "travel_time: 1 s}")
    t, d = r.series["time"], r.series["air_brake_deployment"]
    at = lambda x: float(d[np.searchsorted(t, x + 1e-6) - 1])  # noqa: E731 (the value held after instant x)
    assert at(5.95) == 0.0
    assert at(6.0) == 0.0  # the schedule is 0 at 6.0 s exactly
    assert at(6.1) == pytest.approx(0.1)  # then 0.1 per sample of 0.1 s
    assert at(6.5) == pytest.approx(0.5)
    assert at(7.0) == pytest.approx(1.0)
    assert at(9.0) == 1.0
    # the brake's CD shows in the drag coefficient: 0.5 more on 0.01267 m^2 at full deployment (same area)
    i, j = np.searchsorted(t, 5.9), np.searchsorted(t, 9.0)
    assert r.series["cd"][j] - r.series["cd"][i] > 0.4


def test_an_altitude_schedule_opens_above_its_altitude():
    r = _fly("simulation.attitude=pitch",
             "rocket.air_brakes={cd: [[0, 0, 0], [1, 0, 0.5]], schedule: [[1500, 0], [1501, 1]], by: altitude, "
             "travel_time: 0}")
    z, d, t = r.series["altitude"], r.series["air_brake_deployment"], r.series["time"]
    up = t < r.summary["apogee_time_s"]
    assert np.all(d[up & (z < 1490)] == 0.0)
    assert np.all(d[up & (z > 1520)] == 1.0)  # one sampling period (0.05 s, about 10 m) after crossing


@pytest.mark.parametrize("sets, words", [
    (["rocket.air_brakes={cd: [[0, 0, 0.5]]}"], "expected one of schedule, target_apogee or controller"),
    (["rocket.air_brakes={target_apogee: 3 km}"], "expected cd or file"),
    (["rocket.air_brakes={cd: [[-0.5, 0, 0.5]], target_apogee: 3 km}"], "a deployment, a Mach number and a CD >= 0"),
    (["rocket.air_brakes={cd: [[0, 0, 0], [1, 0, 0.5]], schedule: [[5, 1.5]]}"], "deployment in [0, 1]"),
    (["rocket.air_brakes={cd: [[0, 0, 0], [1, 0, 0.5]], schedule: [[5, 1], [4, 0]]}"], "increasing times"),
])
def test_a_wrong_air_brake_is_one_clear_message(sets, words):
    with pytest.raises(ConfigError) as exc:
        load_config(CALISTO, sets)
    text = str(exc.value)
    assert "rocket.air_brakes" in text and words in text


def test_a_brake_table_from_a_csv_file(tmp_path):
    csv = tmp_path / "brake.csv"
    csv.write_text("deployment_level,mach,cd\n0,0,0\n0,1,0\n1,0,0.8\n1,1,0.9\n")
    a = _fly("simulation.attitude=pitch",
             f"rocket.air_brakes={{file: {csv}, reference_area: 0.01 m^2, target_apogee: 3000 m}}").summary
    b = _fly("simulation.attitude=pitch",
             f"rocket.air_brakes={{cd: {BRAKE_CD}, reference_area: 0.01 m^2, target_apogee: 3000 m}}").summary
    assert a["apogee_m"] == b["apogee_m"]


def test_a_table_of_the_whole_cd_replaces_the_rockets():
    # override_rocket_drag (RocketPy's, Camoes's table): the table is the rocket's CD with the brake at that
    # deployment; with CD 0.8 at every deployment the rocket flies as a constant CD 0.8, whatever its own
    tight = ["simulation.attitude=pitch", "simulation.rtol=1e-10", "simulation.atol=1e-9"]
    braked = _fly(*tight, "rocket.drag={model: constant, value: 0.5}",
                  "rocket.air_brakes={cd: [[0, 0, 0.8], [1, 0, 0.8]], override_rocket_drag: true, "
                  "target_apogee: 100 m}")
    plain = _fly(*tight, "rocket.drag={model: constant, value: 0.8}")
    assert braked.summary["apogee_m"] == pytest.approx(plain.summary["apogee_m"], rel=1e-7)


def test_the_air_brake_figure_is_drawn_only_with_a_brake():
    from rocketsim_cli.plots.flight import flight_figures

    r = _fly("simulation.attitude=pitch",
             f"rocket.air_brakes={{cd: {BRAKE_CD}, reference_area: 0.01 m^2, target_apogee: 3000 m}}")
    figures = flight_figures(r)
    assert "air_brake" in figures
    fig = figures["air_brake"](r)
    labels = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
    assert any("target apogee 3000 m" in s for s in labels)
    assert "air_brake" not in flight_figures(_fly("simulation.attitude=pitch"))


CONTROLLER = '''
calls = []


def open_after(time, state):
    calls.append((time, dict(state)))
    return 1.0 if time > 5.95 else 0.0


def broken(time, state):
    return state["no such key"]


def not_a_number(time, state):
    return "half"
'''


def _controller_file(tmp_path):
    path = tmp_path / "team_brake.py"
    path.write_text(CONTROLLER)
    return path


def test_a_python_controller_flies_as_the_same_schedule(tmp_path):
    # the user's function opens the brake after 5.95 s; the built-in schedule does the same: the same flight (the
    # function is called from the last burnout, 3.9 s, at 10 Hz, so on the schedule's instants). The two step
    # sequences differ (a pause restarts the step): 3.9e-6 apart at the default rtol, 3.4e-8 at 1e-10, 1e-9 at 1e-12
    path = _controller_file(tmp_path)
    brake = "cd: [[0, 0, 0], [1, 0, 0.5]], sampling_rate: 10 Hz, travel_time: 1 s"
    tight = ["simulation.attitude=pitch", "simulation.rtol=1e-12", "simulation.atol=1e-11"]
    mine = _fly(*tight, f"rocket.air_brakes={{{brake}, controller: '{path}:open_after'}}")
    built_in = _fly(*tight, f"rocket.air_brakes={{{brake}, schedule: [[5.95, 0], [5.9500001, 1]]}}")
    assert mine.summary["apogee_m"] == pytest.approx(built_in.summary["apogee_m"], rel=1e-8)
    t, d = mine.series["time"], mine.series["air_brake_deployment"]
    assert float(d[np.searchsorted(t, 6.0 + 1e-6) - 1]) == pytest.approx(0.1)  # travel-limited as the schedule's
    import sys

    calls = sys.modules["rocketsim_controller_team_brake"].calls
    assert calls[0][0] == pytest.approx(3.9)  # from the last burnout
    state = calls[0][1]
    assert set(state) >= {"altitude", "vertical_speed", "mach", "dynamic_pressure", "deployment", "sampling_period",
                          "apogee_reached", "velocity_east"}
    assert state["sampling_period"] == pytest.approx(0.1)
    i = np.searchsorted(t, 3.9)
    assert state["altitude"] == pytest.approx(float(mine.series["altitude"][i]), rel=1e-6)


@pytest.mark.parametrize("name, words", [
    ("broken", "failed at t = 3.900 s: KeyError"),
    ("not_a_number", "returned 'half' (str) at t = 3.900 s: expected a deployment"),
    ("missing", "has no function 'missing'"),
])
def test_a_failing_controller_is_named_with_the_time(tmp_path, name, words):
    from rocketsim_cli.errors import ControllerError, IntegrationError

    path = _controller_file(tmp_path)
    with pytest.raises(ControllerError if name == "missing" else IntegrationError) as exc:
        _fly("simulation.attitude=pitch", f"rocket.air_brakes={{cd: {BRAKE_CD}, controller: '{path}:{name}'}}")
    assert words in str(exc.value)


def test_a_dispersion_flies_a_python_controller(tmp_path):
    from rocketsim_cli.dispersion.batch import run_dispersion

    path = _controller_file(tmp_path)
    cfg, doc = load_config(CALISTO, ["simulation.attitude=pitch",
                                     f"rocket.air_brakes={{cd: {BRAKE_CD}, controller: '{path}:open_after'}}",
                                     "dispersion={runs: 3, seed: 1, parameters: {environment.wind.speed: "
                                     "{distribution: uniform, low: 0 m/s, high: 4 m/s}}}"])
    r = run_dispersion(doc, cfg, executor="serial")
    assert not r.failures
    assert np.all(r.column("apogee_m") < 3000)  # braked from 6 s on (3290 m without)


def test_a_table_without_a_closed_row_is_refused_and_an_empty_override_warned(tmp_path):
    with pytest.raises(ConfigError) as exc:
        load_config(CALISTO, ["rocket.air_brakes={cd: [[0.5, 0, 0.3]], target_apogee: 3 km}"])
    assert "expected rows at deployment 0" in str(exc.value)
    r = _fly("simulation.attitude=pitch", f"rocket.air_brakes={{cd: {BRAKE_CD}, override_rocket_drag: true, "
                                          "target_apogee: 3 km}")
    assert any("flies nearly without drag" in w for w in r.warnings)


def test_a_target_out_of_reach_is_warned():
    r = _fly("simulation.attitude=pitch", f"rocket.air_brakes={{cd: {BRAKE_CD}, reference_area: 0.001 m^2, "
                                          "target_apogee: 2500 m}")
    assert r.summary["apogee_m"] > 2600
    assert any("above the target 2500.0 m: the brake cannot take that much off" in w for w in r.warnings)
