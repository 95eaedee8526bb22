# Thesis high-power rocket of chapter 7 (Tables 7.1-7.2) on the AeroTech M1550 (the thesis's "M1550-0"),
# Lisbon site of section 6.3, vertical 2 m rod, nose 3 m above the ground, local conditions of section 7.1
# (1027 hPa, 21 degC; the rates are the thesis's ranges' lower ends), wind of Table 6.7.
# The thesis's Table 7.1 gross 9.59 kg is kept exactly; its dry mass 5.47 kg implies 4.12 kg of propellant,
# but the M1550R file has 3.45 kg: the burnt-out rocket here weighs 6.14 kg (stated, not hidden).
name: thesis high-power rocket
rocket:
  name: HPR M1550
  drag: {model: thesis}        # section 4.5 as printed (the default build-up is for real rockets)
  fin_lift: barrowman        # eq. 4.48 at every Mach number (the default is compressible)
  stages:
    - nose:
        shape: ogive
        length: 38.1 cm
        mass: 0.8 kg               # ASSUMED
      body:
        length: 80 cm
        outer_diameter: 7.5 cm
        inner_diameter: 7.3 cm
        mass: 2.645 kg             # ASSUMED: 9.59 - 5.6448 (M1550R loaded) - nose - fins
      fins:
        count: 3
        root_chord: 12 cm
        tip_chord: 6 cm
        span: 12 cm
        sweep_angle: 63.4 deg
        thickness: 4 mm            # ASSUMED
        mass: 0.5 kg               # ASSUMED
      motor: {name: AeroTech M1550R, grain: core}
  recovery:
    - type: parachute              # hemispherical, CD 0.695, 2.54 m (Table 7.1), at apogee
      shape: hemispherical
      cd: 0.695
      diameter: 2.54 m
      deploy: {at: apogee}
site:
  latitude: 38.72
  longitude: -9.14
  altitude: 53 m
  nose_height: 3 m
  rail: {length: 2 m, elevation: 90 deg}
environment:
  date: 2015-04-15
  atmosphere:
    model: nrlmsis
    local: {temperature: 21 degC, pressure: 1027 hPa, temperature_rate: 0.1 km, pressure_rate: 0.1 km}
  wind:
    model: abl_thesis             # Gryning et al. as the thesis printed it (eq. 3.7-3.20)
    speed: 4.3 m/s
    height: 6 m
    to_direction: 45 deg
    surface: high_grass
    stability: neutral
simulation:
  # the thesis's attitude model: eq. 3.47's oscillator with the thrust T cos(alpha) along the air speed
  attitude: thesis
  output_rate: 20 Hz
