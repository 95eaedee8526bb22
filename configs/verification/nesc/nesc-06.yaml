# Check-case 6: the cannonball over the rotating WGS-84 ellipsoid with J2 gravity, still air, no spin.
name: NESC 06 dropped cannonball, ellipsoidal Earth
body:
  name: cannonball                   # cannonball_inertia.dml and cannonball_aero.dml: 6 in sphere, 1 slug
  mass: 1 slug
  inertia: {xx: 3.6 slug*ft^2, yy: 3.6 slug*ft^2, zz: 3.6 slug*ft^2}
  aero: {reference_area: 0.1963495 ft^2, cd: 0.1}
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 30000 ft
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
