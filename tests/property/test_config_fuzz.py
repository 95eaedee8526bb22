"""Seeded mutants of the shipped configs end as a typed library error, a landed flight or a flight stopped with
its reason, never another exception (tools/fuzz_configs.py runs ten thousand; here a few hundred). And every
config generated within the schema's ranges validates, builds and flies."""

from __future__ import annotations

import random

import pytest
import yaml
from hypothesis import HealthCheck, given, settings, strategies as st

from rocketsim_cli.api import load
from rocketsim_cli.errors import ConfigError, RocketsimError
from tests.conftest import CONFIGS
from tests.property.mutants import mutant_text

MUTANTS = 300


@pytest.mark.parametrize("chunk", range(6))
def test_mutants_end_in_a_typed_error_or_a_flight(tmp_path, chunk):
    path = tmp_path / "mutant.yaml"
    outcomes = {"error": 0, "flew": 0}
    for i in range(chunk * MUTANTS // 6, (chunk + 1) * MUTANTS // 6):
        path.write_text(mutant_text(random.Random(i)), encoding="utf-8", errors="surrogateescape")
        try:
            flight = load(path).fly()
        except RocketsimError as exc:
            if isinstance(exc, ConfigError):
                assert exc.issues and all(issue.format() for issue in exc.issues), i
            outcomes["error"] += 1
            continue
        assert flight.complete or flight.reason, i
        outcomes["flew"] += 1
    assert outcomes["error"] and outcomes["flew"]  # the mutants reach both ends


EXAMPLE = yaml.safe_load((CONFIGS / "examples" / "model-rocket.yaml").read_text())
MOTORS = ["Estes B6-4", "Estes C6-5", "Estes C6-7", "Estes A8-3", "Estes C11-5"]


@st.composite
def model_rockets(draw):
    """Configs of the example's kind, every choice within the schema's ranges and a flyable design."""
    import copy

    d = copy.deepcopy(EXAMPLE)
    stage = d["rocket"]["stages"][0]
    stage["nose"]["shape"] = draw(st.sampled_from(["conical", "ogive", "parabolic", "elliptical", "haack",
                                                   "von_karman"]))
    stage["nose"]["length"] = f"{draw(st.floats(6, 14)):.2f} cm"
    stage["body"]["length"] = f"{draw(st.floats(35, 55)):.2f} cm"
    root = draw(st.floats(5, 8))
    stage["fins"].update({"count": draw(st.sampled_from([3, 4, 6])), "root_chord": f"{root:.2f} cm",
                          "tip_chord": f"{draw(st.floats(1.5, root)):.2f} cm",
                          "span": f"{draw(st.floats(3.5, 6.5)):.2f} cm",
                          "sweep_angle": f"{draw(st.floats(0, 45)):.1f} deg"})
    stage["motor"] = draw(st.sampled_from(MOTORS))
    d["site"]["rail"] = {"length": f"{draw(st.floats(0.6, 2.0)):.2f} m",
                         "elevation": f"{draw(st.floats(80, 90)):.1f} deg",
                         "azimuth": f"{draw(st.floats(0, 359)):.0f} deg"}
    d["environment"]["wind"]["speed"] = f"{draw(st.floats(0, 8)):.2f} m/s"
    d["environment"]["wind"]["from_direction"] = f"{draw(st.floats(0, 359)):.0f} deg"
    d["simulation"] = {"output_rate": "5 Hz"}
    return d


@settings(max_examples=60, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(model_rockets())
def test_every_generated_valid_config_validates_builds_and_flies(data):
    case = load(data)
    case.warnings()  # all of validate's checks
    flight = case.fly()
    assert flight.complete and flight.summary["apogee_m"] > 10, flight.reason
