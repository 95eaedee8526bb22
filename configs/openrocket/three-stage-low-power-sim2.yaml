# Imported from three-stage-low-power.ork (OpenRocket) by rocketsim import, simulation 2: Simulation 3
# Approximations (check them before trusting the results):
#   - Booster stage: the fins reach past the tube's end and are moved up to it
# Drag: the default build-up (`rocketsim inspect FILE --drag` shows its terms), with each part's
# finish and each fin set's section as the design gives them.
# The expect: block holds OpenRocket's stored results, for `rocketsim check`.
name: 'Three stage low power rocket: Simulation 3'
rocket:
  name: Three stage low power rocket
  stages:
  - name: Booster stage
    body:
      length: 0.08
      outer_diameter: 0.025
      inner_diameter: 0.023
      mass: 0.004101663
      roughness: 6.0e-05
    fins:
      count: 3
      root_chord: 0.08
      tip_chord: 0.03
      span: 0.04
      sweep_length: 0.025
      thickness: 0.002
      edges: rounded
      density: 680.0
      position: 0.0
      roughness: 6.0e-05
    launch_lugs:
    - length: 0.035
      outer_diameter: 0.007
      inner_diameter: 0.005
      count: 1
      position: 0.0225
      mass: 0.000448619431
    point_masses:
    - name: Inner Tube
      mass: 0.001383243
      position: 0.045
    - name: Centering ring
      mass: 0.000179448
      position: 0.0208628
    - name: Centering ring
      mass: 0.000179448
      position: 0.079
    motor:
      name: Estes C6
      position: 0.01
      delay: 0.0
    delays:
      body: 0.0
  - name: Booster stage
    body:
      length: 0.08
      outer_diameter: 0.025
      inner_diameter: 0.023
      mass: 0.004101663
      roughness: 6.0e-05
    fins:
      count: 3
      thickness: 0.002
      edges: rounded
      density: 680.0
      position: 0.0
      roughness: 6.0e-05
      override:
        cm: 0.054302
      outline:
      - - 0.0
        - 0.0
      - - 0.025
        - 0.03
      - - 0.105009498
        - 0.04
      - - 0.08
        - 0.0
    point_masses:
    - name: Inner Tube
      mass: 0.001383243
      position: 0.045
    - name: Centering ring
      mass: 0.000179448
      position: 0.0208628
    - name: Centering ring
      mass: 0.000179448
      position: 0.0591372
    motor:
      name: Estes C6
      position: 0.01
      delay: 0.0
    delays:
      body: 0.0
  - name: Sustainer
    body:
      length: 0.3
      outer_diameter: 0.025
      inner_diameter: 0.023
      mass: 0.015381238
      roughness: 6.0e-05
    nose:
      shape: ogive
      length: 0.1
      diameter: 0.025
      mass: 0.01315614
      roughness: 6.0e-05
      override:
        cm: 0.07602
    fins:
      count: 3
      root_chord: 0.05
      tip_chord: 0.05
      span: 0.03
      sweep_length: 0.025
      thickness: 0.002
      edges: rounded
      density: 680.0
      position: 0.25
      roughness: 6.0e-05
    launch_lugs:
    - length: 0.035
      outer_diameter: 0.007
      inner_diameter: 0.005
      count: 1
      position: 0.1325
      mass: 0.000448619431
    point_masses:
    - name: Shock cord
      mass: 0.00072
      position: 0.046
    - name: Wadding
      mass: 0.002
      position: 0.095
    - name: Inner Tube
      mass: 0.001482046
      position: 0.2625
    - name: Engine block
      mass: 0.000480664
      position: 0.2295
    - name: Centering ring
      mass: 0.000179448
      position: 0.232325
    - name: Centering ring
      mass: 0.000179448
      position: 0.2791372
    motor:
      name: Estes C6
      position: 0.233
      delay: 7.0
  recovery:
  - type: parachute
    name: Parachute
    diameter: 0.3
    cd: 0.8
    mass: 0.007975951
    deploy:
      at: motor_delay
      delay: 0.0
    position: 0.053
site:
  latitude: 45.0
  longitude: 0.0
  altitude: 0.0
  rail:
    length: 1.0
    elevation: 90.0
    azimuth: 90.0
environment:
  atmosphere:
    model: us1976
  wind:
    model: constant
    speed: 2.0
    from_direction: 90.0
simulation:
  max_time: 1200.0
  output_rate: 20.0
expect:
  apogee_m:
    value: 644.89
    rel: 0.06
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_speed_mps:
    value: 129.625
    rel: 0.025
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_mach:
    value: 0.385
    rel: 0.025
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  apogee_time_s:
    value: 11.937
    rel: 0.035
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  landing_time_s:
    value: 165.909
    rel: 0.05
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  ground_hit_speed_mps:
    value: 4.722
    rel: 0.06
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
  rail_exit_speed_mps:
    value: 10.34
    rel: 0.045
    why: OpenRocket's stored result of 'Simulation 3' (one turbulence draw, about
      ±0.3 %)
    reference: true
