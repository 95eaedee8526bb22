# A 10,000 ft competition rocket written the way a university team describes theirs: the motor as dry casing and
# propellant grains, the drag as the power-off and power-on curves from their aerodynamics tool, fins on the boat
# tail, a drogue at apogee that the main replaces at 300 m, and an air brake that steers the apogee to the
# category's 10,000 ft (3048 m).
# The airframe is Calisto's (configs/examples/calisto.yaml; RocketPy's getting-started rocket) with the fins moved
# 8 cm aft so that their roots reach onto the boat tail; the drag curves and the air brake's CD table are the ones
# RocketPy ships for Calisto and its air-brake example (data/PROVENANCE.md; RocketPy's power-on curve has the
# power-off curve's numbers). Without the brake it would climb to about 3300 m.
name: 10k ft competition rocket (Calisto airframe) with an air brake
rocket:
  name: Calisto 10k
  drag:
    model: table
    file: data/calisto_power_off_drag.csv       # power off: the coast
    power_on: {file: data/calisto_power_on_drag.csv}   # while the motor burns
  stages:
    - nose: {shape: von_karman, length: 0.55829 m}
      body: {length: 1.914366 m, outer_diameter: 127 mm, inner_diameter: 123 mm}
      boattail: {length: 0.06 m, fore_diameter: 127 mm, aft_diameter: 87 mm}
      fins:
        count: 4
        root_chord: 0.120 m
        tip_chord: 0.060 m
        span: 0.110 m
        position: 1.85 m           # from the body tube's top: the last 5.6 cm of the root sit on the boat tail
        cant: 0.5 deg
      motor:                       # Cesaroni M1670 as the team measured it: dry motor, five BATES grains, nozzle
        file: data/Cesaroni_M1670_rocketpy.eng
        dry_mass: 1.815 kg
        dry_cm_from_nozzle: 0.317 m
        dry_inertia: 0.125 kg m^2
        grains: {count: 5, outer_radius: 33 mm, inner_radius: 15 mm, height: 120 mm, density: 1815 kg/m^3,
                 separation: 5 mm, center_from_nozzle: 0.397 m}
        nozzle_diameter: 66 mm
      # the rocket without motor, weighed and swung: mass, CM from the nose tip, inertia
      override: {mass: 14.426 kg, cm: 1.278 m, inertia: 6.321 kg m^2}
  air_brakes:
    file: data/calisto_air_brakes_cd.csv   # deployment_level, mach, cd on the rocket's reference area
    target_apogee: 3048 m                  # the controller runs from burnout to apogee
    sampling_rate: 20 Hz
    travel_time: 0.8 s                     # closed to fully open
  recovery:
    - {name: drogue, cds: 1 m^2, deploy: {at: apogee, delay: 1 s}}
    - name: main
      cds: 10 m^2
      replaces: drogue                     # the drogue is cut away when the main comes out
      deploy: {when: "vertical_speed < 0 and altitude < 300 m"}
site:
  latitude: 32.990254              # Spaceport America
  longitude: -106.974998
  altitude: 1400 m
  rail: {length: 5.2 m, elevation: 84 deg, azimuth: 0 deg}
environment:
  atmosphere: {model: us1976}
  wind: {model: constant, speed: 4 m/s, from_direction: 240 deg}
simulation:
  output_rate: 20 Hz
