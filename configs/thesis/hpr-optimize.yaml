# Thesis section 7.3, Fig. 7.4: the body tube's length (1 to 2.5 m) and diameter (7.5 to 13 cm) that give
# the highest apogee in a windless atmosphere, every other property held constant (masses included).
# The thesis drew three values of each at random (1.215/1.686/2.266 m, 8.4/10.1/12.2 cm); a grid over the
# same bounds is used here, and `method: differential-evolution` searches the whole box.
extends: hpr.yaml
name: thesis HPR body-tube optimization
environment:
  wind: {model: none}
rocket:
  stages:
    - nose: {shape: ogive, length: 38.1 cm, mass: 0.8 kg}
      body: {length: 80 cm, outer_diameter: 7.5 cm, inner_diameter: 7.3 cm, mass: 2.645 kg}
      fins: {count: 3, root_chord: 12 cm, tip_chord: 6 cm, span: 12 cm, sweep_angle: 63.4 deg, thickness: 4 mm,
             mass: 0.5 kg}
      motor: {name: AeroTech M1550R, grain: core}
optimize:
  parameters:
    rocket.stages[0].body.length: {low: 1 m, high: 2.5 m}
    rocket.stages[0].body.outer_diameter: {low: 7.5 cm, high: 13 cm}
  objective: maximize_apogee
  method: grid
  points_per_parameter: 3
