# Thesis section 6.4.1, Fig. 6.5: the model rocket launched at 75 deg elevation toward east, the downwind
# turning from northeast at the ground to north at apogee (ASSUMED: linearly up to 560 m, the thesis's
# apogee).
extends: model-rocket.yaml
name: thesis model rocket, 75 deg east, veering wind
site:
  rail: {elevation: 75 deg, azimuth: 90 deg}
environment:
  wind:
    veer: {to_direction: 0 deg, altitude: 560 m}
