# Imported from base-drag-hack-boattail.ork (OpenRocket) by rocketsim import, simulation 1: Simulation 2
# Approximations (check them before trusting the results):
#   - Sustainer: an expanding tail (0.0 -> 78.7 mm) flies as a flared boat tail: the rocket's reference area and base are its aft end's
#   - Sustainer: the fins reach past the tube's end and are moved up to it
# Drag: the default build-up (`rocketsim inspect FILE --drag` shows its terms), with each part's
# finish and each fin set's section as the design gives them.
# The expect: block holds OpenRocket's stored results, for `rocketsim check`.
name: 'Base drag hack (short-wide): Simulation 2'
rocket:
  name: Base drag hack (short-wide)
  stages:
  - name: Sustainer
    body:
      length: 0.121138462
      outer_diameter: 0.07874
      inner_diameter: 0.0775286154
      mass: 0.01224714
      roughness: 2.0e-05
    nose:
      shape: elliptical
      length: 0.0454269231
      diameter: 0.07874
      mass: 0.05848394
      roughness: 6.0e-05
      override:
        cm: 0.022811
    boattail:
      length: 0.2474595
      fore_diameter: 0.07874
      aft_diameter: 0.07874
      mass: 1.0e-06
      override:
        cm: 0.0
        cd: 0.0
    fins:
      count: 4
      thickness: 0.003048
      edges: rounded
      density: 500.0
      position: 0.0544634615
      roughness: 2.0e-05
      override:
        cm: 0.046307
      outline:
      - - 0.0
        - 0.0
      - - 0.0
        - 0.003175
      - - 0.00015875
        - 0.005132914
      - - 0.000635
        - 0.006720413
      - - 0.001428749
        - 0.007884579
      - - 0.0022225
        - 0.008863537
      - - 0.049256571
        - 0.051814208
      - - 0.050314903
        - 0.052519763
      - - 0.051681917
        - 0.05335761
      - - 0.052872541
        - 0.053842679
      - - 0.054063165
        - 0.054239554
      - - 0.055165595
        - 0.05446004
      - - 0.056135734
        - 0.054592332
      - - 0.057194066
        - 0.054724623
      - - 0.058340593
        - 0.0547624
      - - 0.0762
        - 0.05476748
      - - 0.0762
        - 0.009525
      - - 0.074149439
        - 0.009525
      - - 0.07271628
        - 0.0094368
      - - 0.07130517
        - 0.009172217
      - - 0.070026351
        - 0.008598954
      - - 0.068879824
        - 0.00771701
      - - 0.067909686
        - 0.006438191
      - - 0.06720413
        - 0.004894789
      - - 0.066851353
        - 0.003439581
      - - 0.066675
        - 0.001653645
      - - 0.066675
        - 0.0
    launch_lugs:
    - length: 0.03175
      outer_diameter: 0.0043942
      inner_diameter: 0.0039624
      count: 1
      position: 0.0446942308
      mass: 8.04780888e-05
    point_masses:
    - name: Shock Cord
      mass: 0.002322576
      position: 0.00791307692
    - name: 9" Nomex Blanket
      mass: 0.015308742
      position: 0.0193430769
    - name: Centering Ring
      mass: 0.005516953
      position: 0.0425572115
    - name: Centering Ring
      mass: 0.005516953
      position: 0.118757212
    - name: 24mm Motor Mount Tube
      mass: 0.002161642
      position: 0.07540625
    - name: Engine Block
      mass: 0.000267648
      position: 0.03254375
    - name: Engine Adapter [Remove for "E" Engine]
      mass: 0.001070593
      position: 0.04841875
    motor:
      name: Estes D12
      position: 0.06065125
      delay: 3.0
  recovery:
  - type: parachute
    name: 18" Mylar Parachute
    diameter: 0.4572
    cd: 0.8
    mass: 0.002899975
    deploy:
      at: motor_delay
      delay: 0.0
    position: 0.014263
site:
  latitude: 28.61
  longitude: -80.6
  altitude: 0.0
  rail:
    length: 3.048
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
    value: 198.192
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_speed_mps:
    value: 73.693
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_mach:
    value: 0.217
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  apogee_time_s:
    value: 5.174
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  landing_time_s:
    value: 52.492
    rel: 0.035
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  ground_hit_speed_mps:
    value: 4.667
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
  rail_exit_speed_mps:
    value: 27.9
    rel: 0.035
    why: OpenRocket's stored result of 'Simulation 2' (one turbulence draw, about
      ±0.3 %)
    reference: true
