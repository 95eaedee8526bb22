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


def test_sections_and_the_body_take_their_names():
    named = STAGE.replace("{length: 0.8 m, outer_diameter:", "{name: payload tube, length: 0.8 m, outer_diameter:")
    named = named.replace("{length: 0.1 m, fore_diameter:", "{name: reducer, length: 0.1 m, fore_diameter:")
    named = named.replace("body: {length: 1.2 m", "body: {name: motor tube, length: 1.2 m")
    _, asm = _assembly(named)
    names = [p.name for p in asm.configurations[0].pieces if p.group != "motor"]
    assert names[1:4] == ["payload tube", "reducer", "motor tube"]
    _, plain = _assembly()
    assert [p.name for p in plain.configurations[0].pieces][1:4] == ["rocket tube 1", "rocket transition 2",
                                                                      "rocket body"]


@pytest.mark.parametrize("change, words", [
    (("fore_diameter: 157 mm", "fore_diameter: 140 mm"), "upper section 2 (140.0 mm at its top) does not meet"),
    (("aft_diameter: 127 mm", "aft_diameter: 120 mm"), "does not meet the body (127.0 mm): add a transition"),
])
def test_sections_that_do_not_meet_are_refused(change, words):
    with pytest.raises(DesignError) as exc:
        _assembly(STAGE.replace(*change))
    assert words in str(exc.value)


FINS = "rocket.stages[0].fins={count: 4, %s, position: 1.76927 m}"


def test_fins_given_as_their_outline_fly_as_the_same_trapezoid():
    trapezoid = _assembly_of(FINS % "root_chord: 0.12 m, tip_chord: 0.06 m, span: 0.11 m, sweep_length: 0.09 m")
    outline = _assembly_of(FINS % "outline: [[0, 0], [0.12, 0], [0.15, 0.11], [0.09, 0.11]]")
    a, b = (next(p for p in asm.configurations[0].pieces if p.name == "rocket fins") for asm in (trapezoid, outline))
    assert b.cna_area == pytest.approx(a.cna_area, rel=1e-12)
    assert b.cp == pytest.approx(a.cp, rel=1e-12)


def test_an_elliptical_outline_has_its_cp_at_the_quarter_of_its_mean_chord():
    # a semi-elliptical fin of root 12 cm and span 10 cm: area pi c s / 4, MAC 8 c / (3 pi) with its leading edge at
    # (c / 2)(1 - 8 / (3 pi)) ... for the symmetric ellipse the MAC's leading edge is at c/2 - MAC/2
    pts = [(0.06 - 0.06 * math.cos(th), 0.1 * math.sin(th)) for th in (math.pi * i / 400 for i in range(401))]
    text = "outline: [" + ", ".join(f"[{x:.9f}, {y:.9f}]" for x, y in pts) + "]"
    asm = _assembly_of(FINS % text)
    fins = next(p for p in asm.configurations[0].pieces if p.name == "rocket fins")
    mac = 8 * 0.12 / (3 * math.pi)
    x_le = 0.55829 + 1.76927  # the root's leading edge from the nose tip
    assert fins.cp == pytest.approx(x_le + (0.06 - mac / 2) + mac / 4, abs=2e-5)


@pytest.mark.parametrize("outline, words", [
    ("[[0, 0], [0.1, 0], [0.05, -0.1]]", "expected the outline's y >= 0"),
    ("[[0.02, 0], [0.1, 0], [0.05, 0.1]]", "expected the outline's root leading edge at x = 0"),
    ("[[0, 0], [0.10, 0.11], [0.04, 0.11], [0.12, 0]]", "does not cross itself"),
])
def test_a_wrong_outline_is_one_clear_message(outline, words):
    from rocketsim_cli.errors import ConfigError

    with pytest.raises(ConfigError) as exc:
        load_config(CALISTO, [FINS % f"outline: {outline}"])
    assert words in str(exc.value)


def _assembly_of(setting):
    cfg, _ = load_config(CALISTO, [setting])
    return build_assembly(cfg)


def test_a_notched_outline_has_the_notchs_area_taken_out():
    from rocketsim_cli.design.fin_outline import outline_moments

    pts = [(0, 0), (0.04, 0.11), (0.06, 0.02), (0.10, 0.11), (0.12, 0)]
    area = abs(sum(x1 * y2 - x2 * y1 for (x1, y1), (x2, y2) in zip(pts, pts[1:] + pts[:1]))) / 2  # shoelace
    assert outline_moments(pts)["area"] == pytest.approx(area, rel=1e-12)  # 0.0072 m^2, not the 0.0099 envelope


def test_a_set_outline_replaces_the_files_trapezoid():
    cfg, _ = load_config(CALISTO, ["rocket.stages[0].fins.outline=[[0, 0], [0.12, 0], [0.15, 0.11], [0.09, 0.11]]"])
    fins = cfg.rocket.stages[0].fins
    assert fins.outline is not None and fins.tip_chord == pytest.approx(0.06)
    # and a trapezoid's field given after the outline replaces it (the other fields then needed again)
    back = ["rocket.stages[0].fins.outline=[[0, 0], [0.12, 0], [0.15, 0.11], [0.09, 0.11]]",
            "rocket.stages[0].fins.root_chord=0.1", "rocket.stages[0].fins.tip_chord=0.05", "rocket.stages[0].fins.span=0.2"]
    fins2 = load_config(CALISTO, back)[0].rocket.stages[0].fins
    assert fins2.outline is None and fins2.span == 0.2


def test_a_payload_sits_in_the_upper_tube():
    stage = STAGE.replace("motor: {file:", "point_masses: [{name: payload, mass: 4 kg, position: -0.6 m}], motor: {file:")
    cfg, asm = _assembly(stage)
    pm = next(p for p in asm.configurations[0].pieces if p.name == "rocket payload")
    assert pm.cm == pytest.approx(1.6 - 0.6)  # 0.6 m above the motor tube's top (1.6 m from the tip)
    with pytest.raises(DesignError) as exc:
        _assembly(STAGE.replace("motor: {file:", "point_masses: [{mass: 1 kg, position: -1.0 m}], motor: {file:"))
    assert "expected a position from -0.9 m" in str(exc.value)
