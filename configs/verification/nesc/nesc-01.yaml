# NASA/TM-2015-218675 atmospheric check-case 1: a sphere released at rest at 30,000 ft over 0 N 0 E, no aerodynamic
# force or moment: gravitation (WGS-84, J2) and the translational equations over the rotating ellipsoid.
name: NESC 01 dropped sphere
body:
  name: sphere without aerodynamics
  mass: 1 slug                       # cannonball_inertia.dml (mass and inertia do not matter here)
  inertia: {xx: 3.6 slug*ft^2, yy: 3.6 slug*ft^2, zz: 3.6 slug*ft^2}
site: {latitude: 0, longitude: 0, altitude: 0}
start:
  altitude: 30000 ft                 # at rest relative to the Earth, body x north, inertial rates zero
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
