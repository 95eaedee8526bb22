# Check-case 2: a brick tumbling without aerodynamics (rotational equations, attitude kinematics, Euler angles).
name: NESC 02 tumbling brick, no damping
body:
  name: brick                        # brick_inertia.dml: 8 x 4 x 2.25 in, 5 lbm
  mass: 0.155404754 slug
  inertia: {xx: 0.00189422 slug*ft^2, yy: 0.006211019 slug*ft^2, zz: 0.007194665 slug*ft^2}
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 30000 ft
  rates: {roll: 10 deg/s, pitch: 20 deg/s, yaw: 30 deg/s}   # inertial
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
