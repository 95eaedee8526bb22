"""Figures checked through matplotlib objects, not pixels; KML validity and coordinate round trips."""

import xml.etree.ElementTree as ET

import matplotlib
import numpy as np
import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from rocketsim_cli.plots import flight as pf
from rocketsim_cli.plots import dispersion as pd
from rocketsim_cli.plots.style import finish
from tests.conftest import CONFIGS

matplotlib.use("Agg")


@pytest.fixture(scope="module")
def result():
    cfg, _ = load_config(CONFIGS / "thesis" / "model-rocket.yaml", ["simulation.output_rate=10"])
    return solve(build_flight_model(cfg))


@pytest.mark.parametrize("name", list(pf.FLIGHT_FIGURES))
def test_each_flight_figure_has_labels_and_contains_the_data(result, name, tmp_path):
    fig = pf.FLIGHT_FIGURES[name](result)
    for ax in fig.axes:
        if not ax.has_data():
            continue
        assert ax.get_xlabel() and ax.get_ylabel()
    path = tmp_path / f"{name}.svg"
    finish(fig, path, result.name)
    assert path.stat().st_size > 1000


def test_profile_axis_limits_contain_the_apogee(result):
    fig = pf.figure_profile(result)
    ax = fig.axes[0]
    assert ax.get_ylim()[1] >= result.summary["apogee_m"]
    assert ax.get_legend() is not None


def test_flight_data_panel_has_the_eight_quantities_of_fig_6_4(result):
    fig = pf.figure_flight_data(result)
    titles = [ax.get_title() for ax in fig.axes]
    assert len(titles) == 8 and "(e) angle of attack" in titles and "(g) CD until apogee" in titles


def test_compare_overlays_one_line_per_flight(result):
    fig = pf.figure_compare([result, result])
    assert len(fig.axes[0].get_lines()) == 3  # two flights and the launch site marker


def test_dispersion_figures(tmp_path):
    from rocketsim_cli.dispersion.stats import landing_statistics

    rng = np.random.default_rng(1)
    e, n = rng.normal(5000, 1000, 300), rng.normal(5000, 500, 300)
    st = {"landing": landing_statistics(e, n)}
    fig = pd.figure_landing(e, n, st)
    assert len(fig.axes[0].get_lines()) == 5  # points, three ellipses, the site
    assert fig.axes[0].get_aspect() == 1.0
    written = pd.plot_dispersion(e, n, rng.normal(5000, 50, 300), np.hypot(e, n), st, tmp_path, "test", "pdf")
    assert len(written) == 3 and all(p.stat().st_size > 1000 for p in written)


def test_flight_kml_is_valid_and_round_trips_to_enu_within_1_cm(result):
    from rocketsim_cli.environment.earth import geodetic_to_enu
    from rocketsim_cli.io.kml import NS, flight_kml

    root = ET.fromstring(flight_kml(result).encode())
    line = root.find(f".//{{{NS}}}LineString/{{{NS}}}coordinates").text.split()
    lon, lat, alt = (np.array(v, float) for v in zip(*(c.split(",") for c in line)))
    e, n, u = geodetic_to_enu(lat, lon, alt, 38.72, -9.14, 53.0)
    s = result.series
    assert np.max(np.abs(e - s["east"][: len(e)])) < 0.01 and np.max(np.abs(n - s["north"][: len(n)])) < 0.01
    assert np.max(np.abs(u - s["altitude"][: len(u)])) < 0.01
    names = [p.text for p in root.iter(f"{{{NS}}}name")]
    assert any(x.startswith("apogee") for x in names) and "landing" in names


def test_dispersion_kml_ellipses_are_closed_polygons():
    from rocketsim_cli.dispersion.stats import landing_statistics
    from rocketsim_cli.io.kml import NS, dispersion_kml

    rng = np.random.default_rng(2)
    st = {"landing": landing_statistics(rng.normal(0, 100, 200), rng.normal(0, 50, 200))}
    root = ET.fromstring(dispersion_kml("d", st, {"latitude_deg": 38.7, "longitude_deg": -9.1,
                                                  "altitude_m": 50}).encode())
    rings = root.findall(f".//{{{NS}}}LinearRing/{{{NS}}}coordinates")
    assert len(rings) == 3
    for r in rings:
        pts = r.text.split()
        assert pts[0] == pts[-1]
