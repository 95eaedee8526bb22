# Check-case 5: case 4 over the rotating sphere (the body rates are inertial).
name: NESC 05 dropped cannonball, rotating round Earth
body:
  name: cannonball                   # cannonball_inertia.dml and cannonball_aero.dml: 6 in sphere, 1 slug
  mass: 1 slug
  inertia: {xx: 3.6 slug*ft^2, yy: 3.6 slug*ft^2, zz: 3.6 slug*ft^2}
  aero: {reference_area: 0.1963495 ft^2, cd: 0.1}
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 30000 ft
  rates: {roll: 10 deg/s, pitch: 20 deg/s, yaw: 30 deg/s}
environment:
  atmosphere: {model: us1976}
  wind: {model: none}
simulation:
  attitude: 6dof
  earth: sphere
  earth_rotation: true
  gravity: inverse_square
  damping_rates: air
  max_time: 30 s
  output_rate: 10 Hz
  rtol: 1.0e-10
  atol: 1.0e-9
