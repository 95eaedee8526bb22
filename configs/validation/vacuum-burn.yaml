# Thesis section 5.7, eq. 5.2: vertical burn in vacuum with constant thrust and constant gravity, no Earth
# rotation. The thesis's case: a sounding rocket with 13 kN for 32 s (the Orion stage of Table 6.4).
name: vacuum vertical burn (eq. 5.2)
rocket:
  name: Orion stage alone
  drag: {model: constant, value: 0.5}
  stages:
    - nose: {shape: ogive, length: 1.8 m, mass: 160 kg}
      body: {length: 1.8 m, outer_diameter: 0.35 m, mass: 31 kg}
      fins: {count: 4, root_chord: 50 cm, tip_chord: 20 cm, span: 40 cm, sweep_angle: 20.56 deg, mass: 20 kg}
      motor:
        name: Orion
        thrust: 13 kN
        burn_time: 32 s
        propellant_mass: 289 kg       # Table 6.4: 400 kg gross - 111 kg dry
        total_mass: 349 kg
        diameter: 0.35 m
        length: 1.6 m
site: {latitude: 38.72, longitude: -9.14, altitude: 0, nose_height: 9 m, rail: {length: 0.01 m}}
environment:
  atmosphere: {model: vacuum}
simulation:
  attitude: none        # eq. 5.2 is the point mass's on the tangent plane (6dof's exact cases: verification/nesc)
  earth_rotation: false
  gravity: constant
  rtol: 1.0e-10
  atol: 1.0e-8
  max_time: 40 s
  output_rate: 10 Hz
