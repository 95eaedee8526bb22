"""The thesis's worked flights (chapter 6) as sanity bands; observed figures in the names."""


import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS


def _fly(name, overrides=()):
    cfg, _ = load_config(CONFIGS / "thesis" / name, list(overrides))
    return solve(build_flight_model(cfg))


@pytest.fixture(scope="module")
def model_rocket():
    return _fly("model-rocket.yaml")


def test_model_rocket_with_the_neutral_abl_560m_at_9_5s_lands_after_120s_540m_away(model_rocket):
    # Figs. 6.3-6.4: apogee about 560 m at about 9.5 s, lands about 120 s after lift-off, 380 m north and
    # 382 m east; bands of the flights issue: +-15 % on apogee, +-30 % on the landing distance
    s = model_rocket.summary
    assert s["apogee_m"] == pytest.approx(560.0, rel=0.15)
    assert s["apogee_time_s"] == pytest.approx(9.5, rel=0.15)
    assert s["landing_time_s"] == pytest.approx(120.0, rel=0.15)
    assert s["landing_distance_m"] == pytest.approx((380.0**2 + 382.0**2) ** 0.5, rel=0.30)
    assert s["max_mach"] == pytest.approx(0.4, rel=0.15)


def test_model_rocket_with_the_neutral_abl_weathercocks_upwind_and_lands_northeast(model_rocket):
    s = model_rocket.summary
    # weathercocking: the apogee lies up-wind (south-west) and lower than without wind
    assert s["apogee_east_m"] < 0 and s["apogee_north_m"] < 0
    calm = _fly("model-rocket.yaml", ['environment.wind={"model": "none"}']).summary
    assert s["apogee_m"] < calm["apogee_m"]
    # it lands down-wind (north-east), the two components equal as the wind is from 225 deg throughout
    assert s["landing_east_m"] > 0 and s["landing_north_m"] > 0
    assert s["landing_east_m"] == pytest.approx(s["landing_north_m"], rel=0.01)
    assert s["max_mach"] < 0.45  # subsonic throughout (Fig. 6.4d)
    assert s["descent_speed_mps"] == pytest.approx(5.0, rel=0.1)  # the canopy sized for 5 m/s (section 6.1.1)
    names = [e["name"] for e in s["events"]]
    i = names.index
    assert i("booster burnout") < i("sustainer ignition") < i("apogee")  # coast between stages


def test_model_rocket_75deg_east_with_veering_wind_goes_east_and_lands_north():
    s = _fly("model-rocket-75deg.yaml").summary
    assert s["apogee_east_m"] > 0  # launched eastward
    assert s["landing_north_m"] > s["landing_east_m"] > 0  # carried north by the veered wind aloft (Fig. 6.5)


def test_sounding_rocket_reaches_80km_at_150s_supersonic_and_lands_after_23_min():
    s = _fly("sounding-rocket.yaml").summary
    assert s["apogee_m"] == pytest.approx(80e3, rel=0.15)
    assert s["apogee_time_s"] == pytest.approx(150.0, rel=0.15)
    assert s["max_mach"] == pytest.approx(3.5, rel=0.15)
    assert s["landing_time_s"] == pytest.approx(23 * 60, rel=0.15)
    deploy = next(e for e in s["events"] if e["name"].endswith("deployed"))
    assert deploy["altitude_m"] == pytest.approx(28e3, rel=0.15)  # the 12 kPa deployment near 28 km (Fig. 6.6)


def test_stability_series_orders_the_landing_distances_as_section_6_4_3():
    d = {L: _fly(f"model-rocket-stability-{L}.yaml").summary["landing_distance_m"]
         for L in (30, 125, 350, -75, -150, -350)}
    neutral = _fly("model-rocket.yaml").summary["landing_distance_m"]
    # unstable: the less unstable, the further (Fig. 6.12)
    assert d[-75] < d[-150] < d[-350]
    # stable: very stable (strongest wind) lands furthest; near stable lands closer than neutral (Fig. 6.10)
    assert d[30] > max(d[125], d[350]) and d[30] > neutral
    assert d[350] < neutral
