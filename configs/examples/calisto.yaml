# Calisto, the getting-started rocket of RocketPy's documentation, as a user with only that description
# writes it: the default drag build-up, no drag curve. configs/examples/calisto-curve.yaml flies the same
# rocket on the drag curve RocketPy ships for it; tests/unit/test_drag.py holds the two within 5 % in apogee.
# Given by RocketPy: radius 63.5 mm, 14.426 kg and 6.321 kg m^2 without motor (its CM 1.278 m behind the nose
# tip), von Karman nose 0.55829 m, four trapezoidal fins (root 0.120, tip 0.060, span 0.110 m, root leading
# edge 2.32756 m behind the tip), a 0.060 m tail from 63.5 to 43.5 mm radius, Cesaroni M1670, 5.2 m rail at
# 85 deg heading north, drogue CdS 1 m^2 at apogee and main CdS 10 m^2 at 800 m, both 1.5 s after the trigger.
# Not given, so left at rocketsim's defaults: fin thickness (2 mm) and edges (rounded), finish (regular
# paint); the rail buttons (RocketPy counts no drag for them). RocketPy's Calisto cants its fins 0.5 deg: so
# here (the 6-DOF default rolls with it; the pitch model has no roll).
# The motor as RocketPy's example gives it: 1.815 kg dry (CM 0.317 m from the nozzle, 0.125 kg m^2), five grains
# of 2.956 kg in all, a 33 mm nozzle exit radius (the .eng header's 3.101 + 2.13 kg are replaced).
name: Calisto (RocketPy's getting-started rocket), default drag build-up
rocket:
  name: Calisto
  stages:
    - nose: {shape: von_karman, length: 0.55829 m}
      body: {length: 1.914366 m, outer_diameter: 127 mm, inner_diameter: 123 mm}
      boattail: {length: 0.06 m, fore_diameter: 127 mm, aft_diameter: 87 mm}
      fins:
        count: 4
        root_chord: 0.120 m
        tip_chord: 0.060 m
        span: 0.110 m
        position: 1.76927 m        # from the body tube's top: 2.32756 m - 0.55829 m
        cant: 0.5 deg
      motor:                       # RocketPy's description of the M1670: dry motor, grains, nozzle
        file: data/Cesaroni_M1670_rocketpy.eng
        dry_mass: 1.815 kg
        dry_cm_from_nozzle: 0.317 m
        dry_inertia: 0.125 kg m^2
        grains: {count: 5, outer_radius: 33 mm, inner_radius: 15 mm, height: 120 mm, density: 1815 kg/m^3,
                 separation: 5 mm, center_from_nozzle: 0.397 m}
        nozzle_diameter: 66 mm
      # the rocket without motor; its CM from the stage's top, the nose tip
      override: {mass: 14.426 kg, cm: 1.278 m, inertia: 6.321 kg m^2}
  recovery:
    - {name: drogue, area: 1 m^2, cd: 1.0, deploy: {at: apogee, delay: 1.5 s}}
    - {name: main, area: 10 m^2, cd: 1.0, deploy: {at: altitude, value: 800 m, delay: 1.5 s}}
site:
  latitude: 32.990254              # Spaceport America, as in RocketPy's example
  longitude: -106.974998
  altitude: 1400 m
  rail: {length: 5.2 m, elevation: 85 deg, azimuth: 0 deg}
environment:
  atmosphere: {model: us1976}
  wind: {model: constant, speed: 0 m/s, from_direction: 0 deg}
simulation:
  output_rate: 20 Hz
