# Thesis section 7.2: the landing dispersion of the high-power rocket (Table 7.3, Fig. 7.2), with the full
# drag model (the thesis had to use a constant CD 0.70 for speed). Distributions as in Table 7.3;
# the full run of Fig. 7.2 varies wind speed N(4.3, 1), direction N(45, 7) and roughness in {4, 10} cm.
extends: hpr.yaml
name: thesis high-power rocket, landing dispersion
dispersion:
  runs: 10000
  seed: 2015
  parameters:
    # N(4.3, 1) truncated at 0: a wind speed cannot be negative (one draw in 30,000 was, and failed)
    environment.wind.speed: {distribution: truncnormal, mean: 4.3 m/s, std: 1 m/s, low: 0 m/s, high: 20 m/s}
    environment.wind.to_direction: {distribution: normal, mean: 45 deg, std: 7 deg}
    environment.wind.roughness: {distribution: choice, values: [4 cm, 10 cm]}
environment:
  wind:
    surface: null
    roughness: 7 cm
