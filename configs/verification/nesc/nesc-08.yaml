# Check-case 8: case 6 in an eastward wind linear in height: -20 ft/s (from the east) at sea level to +70 ft/s
# (from the west) at 30,000 ft, W_E = -20 ft/s + 0.003/s h. The table interpolates components, so two points
# give the line.
name: NESC 08 cannonball in a wind shear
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
  wind:
    model: table
    points: [[0.0, 6.096, 90.0], [9144.0, 21.336, 270.0]]   # [height m, speed m/s, from deg]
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
