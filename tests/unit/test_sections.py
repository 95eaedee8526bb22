"""Several tubes and transitions in one stage (issue #16): a payload tube and a reducer above the motor tube."""

import math

import pytest

from rocketsim_cli.config.issues import load_config
from rocketsim_cli.errors import DesignError
from rocketsim_cli.flight.build import build_flight_model
from rocketsim_cli.flight.build_rocket import build_assembly
from rocketsim_cli.flight.solve import solve
from tests.conftest import CONFIGS

CALISTO = CONFIGS / "examples" / "calisto.yaml"
ENG = CONFIGS / "examples" / "data" / "Cesaroni_M1670_rocketpy.eng"
STAGE = ("[{nose: {shape: von_karman, length: 0.7 m, mass: 3 kg}, upper_sections: [{length: 0.8 m, outer_diameter: "
         "157 mm, inner_diameter: 153 mm, mass: 1.2 kg}, {length: 0.1 m, fore_diameter: 157 mm, aft_diameter: 127 mm, "
         "mass: 0.2 kg}], body: {length: 1.2 m, outer_diameter: 127 mm, inner_diameter: 123 mm, mass: 1.5 kg}, "
         "fins: {count: 4, root_chord: 0.12 m, tip_chord: 0.06 m, span: 0.11 m, mass: 0.4 kg}, motor: {file: "
         f"{ENG}}}}}]")


def _assembly(stage=STAGE):
    cfg, _ = load_config(CALISTO, [f"rocket.stages={stage}"])
    return cfg, build_assembly(cfg)


def test_a_reducer_between_two_tubes_is_barrowmans_transition():
    cfg, asm = _assembly()
    conf = asm.configurations[0]
    pieces = {p.name: p for p in conf.pieces}
    tube, reducer, body = pieces["rocket tube 1"], pieces["rocket transition 2"], pieces["rocket body"]
    assert (tube.x_top, tube.x_bottom) == pytest.approx((0.7, 1.5))
    assert (reducer.x_top, reducer.x_bottom) == pytest.approx((1.5, 1.6))
    assert body.x_top == pytest.approx(1.6)
    assert conf.length == pytest.approx(2.8)
    # eq. 4.30-4.33 on the nose's reference diameter (157 mm): CNa = 2 ((d_aft/d)^2 - (d_fore/d)^2), the CP at
    # x_top + L/3 (1 + (1 - r) / (1 - r^2)) with r = d_fore / d_aft
    d, df, da, L = 0.157, 0.157, 0.127, 0.1
    assert reducer.cna_area / (math.pi * d * d / 4) == pytest.approx(2 * ((da / d) ** 2 - (df / d) ** 2), rel=1e-9)
    r = df / da
    assert reducer.cp == pytest.approx(1.5 + L / 3 * (1 + (1 - r) / (1 - r * r)), rel=1e-9)
    assert conf.reference_area == pytest.approx(math.pi * d * d / 4)
    assert sum(p.mass for p in conf.pieces if p.group != "motor") == pytest.approx(3 + 1.2 + 0.2 + 1.5 + 0.4)
    assert solve(build_flight_model(cfg)).complete


@pytest.mark.parametrize("change, words", [
    (("fore_diameter: 157 mm", "fore_diameter: 140 mm"), "upper section 2 (140.0 mm at its top) does not meet"),
    (("aft_diameter: 127 mm", "aft_diameter: 120 mm"), "does not meet the body (127.0 mm): add a transition"),
])
def test_sections_that_do_not_meet_are_refused(change, words):
    with pytest.raises(DesignError) as exc:
        _assembly(STAGE.replace(*change))
    assert words in str(exc.value)
