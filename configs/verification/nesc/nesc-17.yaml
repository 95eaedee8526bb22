# NASA/TM-2015-218675 atmospheric check-case 17: a two-stage rocket launched east from the equator (the DAVE-ML
# models of NESC_data/All_models/two-stage_package: twostage_aero, twostage_prop, twostage_inertia).
# Stage 1: 17 MN, Isp 360 s: mass flow 17e6 / (360 x 9.8066) = 4815.351 kg/s burns its 180,000 kg in 37.38045 s;
# a coast of 96.79 s (the package README), the stage dropped at 134.17045 s; stage 2: 5 MN, Isp 390 s,
# 1307.335 kg/s, 80,000 kg in 61.19318 s. The mass properties are linear in the fuel burned, so in time.
# The start follows the reference trajectory (NESC's sim_06): 0.1 m/s straight up, which the README gives as
# 0.1 ft/s along the body axis; pitch 55.22 deg, heading east, at rest in rotation relative to the Earth.
name: NESC 17 two-stage rocket
body:
  name: NESC two-stage rocket
  aero:
    # twostage_aero.dml gives 7 m^2; the reference trajectory's aerodynamic forces are 0.98 % above its tables' at
    # 7 m^2 over the first seconds (at t = 1, 2, 5 s: the forces over qbar from its own columns), which is the area
    # of the 3 m diameter, pi (1.5 m)^2: the case is flown with the area the reference flew with
    reference_area: 7.0685835 m^2
    span: 3 m
    chord: 3 m
    cd: [[0, 0.21], [2, 0.23], [4, 0.25], [6, 0.31], [8, 0.38], [10, 0.48]]            # against the total angle
    cl: [[-10, -1.6], [-8, -1.0], [-6, -0.73], [-4, -0.49], [-2, -0.24], [0, 0], [2, 0.24], [4, 0.49], [6, 0.73],
         [8, 1.0], [10, 1.6]]
    cy: [[-10, 1.6], [-8, 1.0], [-6, 0.73], [-4, 0.49], [-2, 0.24], [0, 0], [2, -0.24], [4, -0.49], [6, -0.73],
         [8, -1.0], [10, -1.6]]
    cm: [[-20, 0.6], [20, -0.6]]
    cn: [[-20, -0.6], [20, 0.6]]
  phases:   # cm and the moment reference aft of the nose [m]; masses [kg], inertias [kg m^2]
    - name: stage 1 ignition
      duration: 37.38045176 s
      thrust: 17 MN
      mass: [314000, 134000]
      cm: [16.91879, 9.421642]
      inertia: {xx: [353250, 150750], yy: [33501637.47, 10886636.57], zz: [33501637.47, 10886636.57]}
      moment_reference: 16.91879 m
    - name: stage 1 burnout
      duration: 96.79 s
      mass: 134000
      cm: 9.421642
      inertia: {xx: 150750, yy: 10886636.57, zz: 10886636.57}
      moment_reference: 16.91879 m
    - name: staging, stage 2 ignition
      duration: 61.193184 s
      thrust: 5 MN
      mass: [99000, 19000]
      cm: [4.79798, 3.947368]
      inertia: {xx: [111375, 21375], yy: [941063.76, 212384.87], zz: [941063.76, 212384.87]}
      moment_reference: 4.79798 m
    - name: stage 2 burnout
      mass: 19000
      cm: 3.947368
      inertia: {xx: 21375, yy: 212384.87, zz: 212384.87}
      moment_reference: 4.79798 m
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 0 m
  velocity: {down: -0.1 m/s}
  attitude: {yaw: 90 deg, pitch: 55.22 deg, roll: 0 deg}
  rates_relative_to: earth
environment:
  atmosphere: {model: us1976}
  wind: {model: none}
simulation:
  attitude: 6dof
  earth: wgs84
  gravity: j2
  max_time: 200 s
  output_rate: 10 Hz
  rtol: 1.0e-10
  atol: 1.0e-9
