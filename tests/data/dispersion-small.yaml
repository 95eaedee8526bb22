# A small dispersion of the example rocket for the tests.
extends: ../../configs/examples/model-rocket.yaml
name: example dispersion
environment:
  wind: {surface: null, roughness: 1 cm}
simulation: {output_rate: 5 Hz}
dispersion:
  runs: 24
  seed: 7
  parameters:
    environment.wind.speed: {distribution: normal, mean: 3 m/s, std: 1 m/s}
    environment.wind.from_direction: {distribution: normal, mean: 270 deg, std: 10 deg}
    environment.wind.roughness: {distribution: choice, values: [0.5 cm, 2 cm]}
    rocket.drag.scale: {distribution: uniform, low: 0.9, high: 1.1}
  recovery_area: {radius: 400 m}
