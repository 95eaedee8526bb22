# Thesis two-stage model rocket (Pinto 2015, Tables 6.1-6.3, launch conditions Table 6.7), vertical launch.
# Everything below the first comment line of each block is from the thesis; assumptions it leaves open are
# marked ASSUMED with the reasoning.
name: thesis model rocket, vertical
rocket:
  name: two-stage model rocket (D12-0 + C6-0)
  drag: {model: thesis}        # section 4.5 as printed (the default build-up is for real rockets)
  fin_lift: barrowman        # eq. 4.48 at every Mach number (the default is compressible)
  stages:
    # First stage (fires first): Table 6.1 column 1, fins Table 6.2 column 1.
    - name: booster
      connector:                 # 2.5 cm connector (section 6.1.1), dropped 0.5 s after the body
        length: 2.5 cm
        fore_diameter: 2.5 cm    # ASSUMED: matches the second stage body
        aft_diameter: 4 cm       # ASSUMED: matches the first stage body
        mass: 3.39 g             # ASSUMED: 113.87 g gross - stages (55.62 + 41.66) - nose 13.2 g
      body:
        length: 8 cm
        outer_diameter: 4 cm
        inner_diameter: 3.9 cm   # ASSUMED: 0.5 mm wall
        mass: 9.0 g              # ASSUMED: stage structure 55.62 - 42.6 (D12 loaded) = 13.02 g, split with fins
      fins:
        count: 3
        root_chord: 8 cm
        tip_chord: 8 cm
        span: 3 cm
        sweep_angle: 45 deg
        thickness: 2 mm          # ASSUMED
        mass: 4.02 g             # ASSUMED: remainder of the 13.02 g structure
      motor: Estes D12-0
      delays: {body: 0 s, connector: 0.5 s, next_ignition: 0.5 s}   # Table 6.3: 1.65 / 2.15 / 2.65 s
    # Second stage: Table 6.1 column 2, fins Table 6.2 column 2, ogive nose 10 cm (section 6.1.1).
    - name: sustainer
      nose:
        shape: ogive
        length: 10 cm
        mass: 13.2 g             # ASSUMED: 44.06 g after burnout - 30.86 g stage dry mass (Tables 6.1, 6.3)
      body:
        length: 30 cm
        outer_diameter: 2.5 cm
        inner_diameter: 2.4 cm   # ASSUMED
        mass: 13.56 g            # ASSUMED: stage structure 41.66 - 23.1 (C6 loaded) = 18.56 g, split with fins
      fins:
        count: 3
        root_chord: 5 cm
        tip_chord: 5 cm
        span: 3.4 cm
        sweep_angle: 39.8 deg
        thickness: 2 mm          # ASSUMED
        mass: 5.0 g              # ASSUMED
      motor: Estes C6-0
  recovery:
    - type: parachute            # hemispherical, CD 0.695, 22.7 cm canopy (Table 6.3), at apogee
      shape: hemispherical
      cd: 0.695
      diameter: 22.7 cm
      deploy: {at: apogee}
site:                            # Lisbon, section 6.3
  latitude: 38.72
  longitude: -9.14
  altitude: 53 m
  nose_height: 70 cm
  rail: {length: 50 cm, elevation: 90 deg, azimuth: 0 deg}
environment:
  date: 2015-04-15               # mid-April (section 6.3)
  atmosphere:
    model: nrlmsis               # stands where the thesis used CIRA-86
    local: {temperature: 14.9 degC, pressure: 1018.54 hPa}
  wind:                          # Table 6.7: neutral ABL, 4.3 m/s at 6 m, high grass, downwind 45 deg
    model: abl_thesis             # Gryning et al. as the thesis printed it (eq. 3.7-3.20)
    speed: 4.3 m/s
    height: 6 m
    to_direction: 45 deg
    surface: high_grass
    stability: neutral
    kappa: 0.4
    c: 0.4
simulation:
  # the thesis's attitude model: eq. 3.47's oscillator with the thrust T cos(alpha) along the air speed
  attitude: thesis
  output_rate: 50 Hz
