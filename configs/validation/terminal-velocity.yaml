# Thesis section 5.7, eq. 5.4 and Fig. 5.18: a 59.7 g, 2.5 cm rocket with CD 0.6 in air of 1.225 kg/m^3
# falls at 57.0 m/s, and at 40.2 m/s after losing 30 g at 25 s. The lower stage (30 g after burnout) is
# dropped at 25 s; the upper stage (29.7 g) has no motor.
name: terminal velocity (eq. 5.4, Fig. 5.18)
rocket:
  name: falling test body
  drag: {model: constant, value: 0.6}
  stages:
    - name: dropped mass
      body: {length: 10 cm, outer_diameter: 2.5 cm, mass: 10 g}
      fins: {count: 3, root_chord: 4 cm, tip_chord: 2 cm, span: 2 cm, mass: 1 g}
      motor:
        name: test motor
        thrust: 320 N
        burn_time: 0.6 s
        propellant_mass: 1 g
        total_mass: 20 g
        diameter: 2.4 cm
        length: 7 cm
      delays: {body: 24.4 s}          # burnout at 0.6 s, drop at 25 s
    - name: remaining mass
      nose: {shape: conical, length: 5 cm, mass: 4.7 g}
      body: {length: 20 cm, outer_diameter: 2.5 cm, mass: 20 g}
      fins: {count: 3, root_chord: 4 cm, tip_chord: 2 cm, span: 2 cm, mass: 5 g}
site: {latitude: 38.72, longitude: -9.14, altitude: 0, rail: {length: 0.5 m}}
environment:
  atmosphere: {model: constant, temperature: 288.15 K, pressure: 101307.3 Pa}   # rho = p/(R T) = 1.225
simulation:
  earth_rotation: false
  gravity: constant
  attitude: false
  max_time: 60 s
  output_rate: 20 Hz
