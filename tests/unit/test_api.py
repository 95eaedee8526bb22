"""The Python API: load a config (file or mapping), override fields, fly, frames with units, figures, files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

import rocketsim_cli as rs
from rocketsim_cli.errors import ConfigError, OutputError

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "configs" / "examples" / "model-rocket.yaml"


@pytest.fixture(scope="module")
def flight():
    return rs.fly(EXAMPLE)


def test_fly_from_a_file_gives_the_summary_of_the_cli(flight):
    s = flight.summary
    assert flight.complete and flight.status == "landed"
    assert 150 < s["apogee_m"] < 500 and s["landing_time_s"] > s["apogee_time_s"] > 0
    names = [e["name"] for e in flight.events]
    assert names.index("lift-off") < names.index("rail exit") < names.index("apogee") < names.index("landing")
    assert flight.units["altitude"] == "m" and flight.units["thrust"] == "N"
    t = flight.series["time"]
    assert np.all(np.diff(t) > 0)  # strictly increasing, events and samples merged


def test_a_mapping_and_overrides_fly_like_the_file_with_the_same_change(flight):
    data = yaml.safe_load(EXAMPLE.read_text())
    case = rs.load(data, {"site.rail.length": "2 m"})
    from_file = rs.load(EXAMPLE, ["site.rail.length=2m"])
    a, b = case.fly().summary, from_file.fly().summary
    assert a["apogee_m"] == b["apogee_m"] and a["rail_exit_speed_mps"] == b["rail_exit_speed_mps"]
    assert a["rail_exit_speed_mps"] > flight.summary["rail_exit_speed_mps"]  # a longer rail, a faster exit
    assert case.stem == "example-model-rocket" and from_file.stem == "model-rocket"


def test_an_override_error_names_its_origin_not_the_file():
    with pytest.raises(ConfigError) as err:
        rs.load(EXAMPLE, {"rocket.stages[0].body.length": "-3 cm"})
    (issue,) = err.value.issues
    assert issue.file == "override" and issue.path == "rocket.stages[0].body.length" and "-3 cm" in issue.found


def test_the_series_as_a_dataframe_and_an_xarray_dataset(flight):
    df = flight.to_dataframe()
    assert df.index.name == "time" and len(df) == len(flight.series["time"])
    assert df.attrs["units"]["altitude"] == "m"
    assert df["altitude"].max() == pytest.approx(flight.summary["apogee_m"], abs=0.5)
    ds = flight.to_xarray()
    assert ds["altitude"].attrs["units"] == "m" and ds["time"].attrs["units"] == "s"
    assert float(ds["mach"].max()) == pytest.approx(flight.summary["max_mach"])
    ev = flight.events_dataframe()
    assert list(ev.columns) == ["name", "time_s", "altitude_m", "kind"] and "apogee" in set(ev["kind"])


def test_files_and_reading_them_back(flight, tmp_path):
    written = flight.save(tmp_path)
    assert [p.name for p in written] == ["model-rocket.h5", "model-rocket.csv"]
    back = rs.read(tmp_path / "model-rocket.h5")
    assert back.summary["apogee_m"] == flight.summary["apogee_m"]
    assert back.config_path == str(EXAMPLE)
    np.testing.assert_array_equal(back.series["altitude"], flight.series["altitude"])


def test_another_configs_files_are_not_overwritten(flight, tmp_path):
    flight.save(tmp_path)
    other = rs.fly(ROOT / "configs" / "thesis" / "model-rocket.yaml")
    with pytest.raises(OutputError, match="holds the result of .*examples/model-rocket.yaml"):
        other.save(tmp_path)
    assert other.save(tmp_path, overwrite=True)
    assert rs.read(tmp_path / "model-rocket.h5").config_path.endswith("thesis/model-rocket.yaml")
    flight.save(tmp_path, overwrite=True)
    flight.save(tmp_path)  # the same config replaces its own files
    (tmp_path / "notes").mkdir()
    (tmp_path / "notes" / "model-rocket.csv").write_text("mine\n")
    with pytest.raises(OutputError, match="not a rocketsim result"):
        flight.save(tmp_path / "notes", hdf5=False)


def test_figures_for_a_notebook(flight):
    import matplotlib

    matplotlib.use("Agg")
    figs = flight.figures(only=["profile"])
    assert list(figs) == ["profile"]
    line = figs["profile"].axes[0].lines[0]
    assert len(line.get_xdata()) > 10
    with pytest.raises(ConfigError):
        flight.figures(only=["profil"])


def test_inspect_and_environment_reports():
    case = rs.load(EXAMPLE)
    info = case.inspect()
    assert info["gross_mass_kg"] > 0 and info["configurations"][0]["static_margin_cal"] > 1
    env = case.environment([0.0, 1000.0])
    assert env[0]["pressure_pa"] > env[1]["pressure_pa"]


def test_dispersion_results_as_a_dataframe():
    case = rs.load(ROOT / "tests" / "data" / "dispersion-small.yaml")
    disp = case.dispersion(runs=6, executor="serial")
    df = disp.to_dataframe()
    assert len(df) == 6 and (df["status"] == "ok").all()
    assert df.attrs["units"]["apogee_m"] == "m"
    assert disp.summary["runs"] == 6 and disp.summary["landing_mean_east_m"] == pytest.approx(
        df["landing_east_m"].mean())


def test_the_readme_python_example_runs(tmp_path, monkeypatch):
    """The README's notebook example, as written (its output folder and run count made small)."""
    import re

    text = (ROOT / "README.md").read_text()
    code = re.search(r"## From Python.*?```python\n(.*?)```", text, re.S)[1]
    code = code.replace('"out/', f'"{tmp_path}/').replace("runs=500", "runs=8")
    monkeypatch.chdir(ROOT)
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["back"].summary == scope["flight"].summary
    assert scope["other"].summary["apogee_m"] < scope["flight"].summary["apogee_m"]  # 22 g heavier
    assert len(scope["disp"].to_dataframe()) == 8
