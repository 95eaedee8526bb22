# Imported from clustered-motors.ork (OpenRocket) by rocketsim import, simulation 0: Simulation 1
# Approximations (check them before trusting the results):
#   - Sustainer: the 4-motor cluster is flown as a core motor and 3 around it at 14.8 mm, the ring of its tubes
#   - Sustainer: the fins reach past the tube's end and are moved up to it
# Drag: the default build-up (`rocketsim inspect FILE --drag` shows its terms), with each part's
# finish and each fin set's section as the design gives them.
# The expect: block holds OpenRocket's stored results, for `rocketsim check`.
name: 'Clustered motors: Simulation 1'
rocket:
  name: Clustered motors
  stages:
  - name: Sustainer
    body:
      length: 0.6
      outer_diameter: 0.055
      inner_diameter: 0.053
      mass: 0.069215569
      roughness: 6.0e-05
    nose:
      shape: elliptical
      length: 0.1
      diameter: 0.055
      mass: 0.041636022
      roughness: 6.0e-05
      override:
        cm: 0.078397
    cluster:
      count: 3
      radial_distance: 0.014779
    fins:
      count: 3
      thickness: 0.003
      edges: square
      density: 680.0
      position: 0.54
      roughness: 6.0e-05
      override:
        cm: 0.03
      outline:
      - - 0.0
        - 0.0
      - - 9.248e-05
        - 0.004707546
      - - 0.00036935
        - 0.009386068
      - - 0.000828902
        - 0.014006722
      - - 0.001468305
        - 0.01854102
      - - 0.002283614
        - 0.022961006
      - - 0.003269804
        - 0.02723943
      - - 0.004420795
        - 0.031349914
      - - 0.00572949
        - 0.035267115
      - - 0.007187821
        - 0.038966883
      - - 0.008786797
        - 0.042426407
      - - 0.010516559
        - 0.045624358
      - - 0.012366442
        - 0.04854102
      - - 0.014325043
        - 0.05115841
      - - 0.016380285
        - 0.053460391
      - - 0.018519497
        - 0.055432772
      - - 0.02072949
        - 0.057063391
      - - 0.022996639
        - 0.058342195
      - - 0.025306966
        - 0.0592613
      - - 0.027646227
        - 0.05981504
      - - 0.03
        - 0.06
      - - 0.032353773
        - 0.05981504
      - - 0.034693034
        - 0.0592613
      - - 0.037003361
        - 0.058342195
      - - 0.03927051
        - 0.057063391
      - - 0.041480503
        - 0.055432772
      - - 0.043619715
        - 0.053460391
      - - 0.045674957
        - 0.05115841
      - - 0.047633558
        - 0.04854102
      - - 0.049483441
        - 0.045624358
      - - 0.051213203
        - 0.042426407
      - - 0.052812179
        - 0.038966883
      - - 0.05427051
        - 0.035267115
      - - 0.055579205
        - 0.031349914
      - - 0.056730196
        - 0.02723943
      - - 0.057716386
        - 0.022961006
      - - 0.058531695
        - 0.01854102
      - - 0.059171098
        - 0.014006722
      - - 0.05963065
        - 0.009386068
      - - 0.05990752
        - 0.004707546
      - - 0.06
        - 0.0
    launch_lugs:
    - length: 0.035
      outer_diameter: 0.007
      inner_diameter: 0.005
      count: 1
      position: 0.2825
      mass: 0.000448619431
    - length: 0.035
      outer_diameter: 0.007
      inner_diameter: 0.005
      count: 1
      position: 0.555
      mass: 0.000448619431
    point_masses:
    - name: Clustered Inner Tube
      mass: 0.005928185
      position: 0.5675
    - name: Engine block
      mass: 0.000480664
      position: 0.5345
    - name: Centering ring
      mass: 0.002573153
      position: 0.599
    - name: Centering ring
      mass: 0.002573153
      position: 0.554
    - name: Shock cord
      mass: 0.00258
      position: 0.061
    - name: Wadding
      mass: 0.002
      position: 0.105
    - name: Pressure distribution tube
      mass: 0.007914929
      position: 0.31
    - name: Centering ring
      mass: 0.002573153
      position: 0.494
    - name: Centering ring
      mass: 0.002573153
      position: 0.129
    motor:
      name: Estes A8
      position: 0.538
      delay: 3.0
  recovery:
  - type: parachute
    name: Parachute
    diameter: 0.4
    cd: 0.8
    mass: 0.010219468
    deploy:
      at: motor_delay
      delay: 0.0
    position: 0.061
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
    value: 57.857
    rel: 0.05
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_speed_mps:
    value: 32.36
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  max_mach:
    value: 0.095
    rel: 0.035
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  apogee_time_s:
    value: 3.622
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  landing_time_s:
    value: 13.745
    rel: 0.05
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  ground_hit_speed_mps:
    value: 6.27
    rel: 0.03
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
  rail_exit_speed_mps:
    value: 16.358
    rel: 0.04
    why: OpenRocket's stored result of 'Simulation 1' (one turbulence draw, about
      ±0.3 %)
    reference: true
