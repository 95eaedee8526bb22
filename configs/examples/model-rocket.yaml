# A single-stage model rocket on an Estes C6-5, the kind a first flight uses.
# Every quantity takes a number in SI units or a string with units.
name: example model rocket
rocket:
  name: Sky Dart
  stages:
    - nose:
        shape: ogive
        length: 10 cm
        mass: 12 g
      body:
        length: 40 cm
        outer_diameter: 2.5 cm
        inner_diameter: 2.4 cm
        mass: 18 g
      fins:
        count: 3
        root_chord: 6 cm
        tip_chord: 3 cm
        span: 4 cm
        sweep_angle: 30 deg
        thickness: 2 mm
        density: 170 kg/m^3      # balsa
      launch_lugs:
        - {length: 3 cm, outer_diameter: 5 mm, inner_diameter: 4 mm, mass: 0.5 g}
      motor: Estes C6-5
  recovery:
    - type: parachute
      diameter: 30 cm
      shape: hemispherical       # CD from Table 4.1 (0.695)
      deploy: {at: motor_delay}  # the ejection charge, 5 s after burnout
site:
  latitude: 38.72
  longitude: -9.14
  altitude: 53 m
  rail: {length: 1 m, elevation: 88 deg, azimuth: 45 deg}
environment:
  atmosphere: {model: us1976}
  wind:
    model: abl
    speed: 3 m/s
    height: 10 m
    from_direction: 270 deg      # a westerly
    surface: cut_grass
simulation:
  output_rate: 50 Hz
