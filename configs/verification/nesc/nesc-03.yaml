# Check-case 3: the brick of case 2 with aerodynamic rate damping (brick_aero.dml: Clp = Cmq = Cnr = -1 per rad;
# its CD of 0.01 is not applied in the case). The damping here acts on the rates relative to the air, which turns
# with the Earth (simulation.damping_rates: air), as NESC's sim_06 does; sim_04 damps the inertial rates.
name: NESC 03 tumbling brick, damping
body:
  name: brick
  mass: 0.155404754 slug
  inertia: {xx: 0.00189422 slug*ft^2, yy: 0.006211019 slug*ft^2, zz: 0.007194665 slug*ft^2}
  aero:
    reference_area: 0.22222 ft^2     # the 8 x 4 in face
    span: 0.33333 ft
    chord: 0.66667 ft
    clp: -1.0
    cmq: -1.0
    cnr: -1.0
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 30000 ft
  rates: {roll: 10 deg/s, pitch: 20 deg/s, yaw: 30 deg/s}
environment:
  atmosphere: {model: us1976}
  wind: {model: none}
simulation:
  attitude: 6dof
  earth: wgs84
  earth_rotation: true
  gravity: j2
  damping_rates: air
  max_time: 30 s
  output_rate: 10 Hz
  rtol: 1.0e-10
  atol: 1.0e-9
