# Thesis Nike-Orion sounding rocket (MiniTEXUS; Tables 6.4-6.6), vertical, launch conditions of Table 6.7,
# parachute at a dynamic pressure of 12 kPa on the way down (section 6.1.2). The thesis gives each stage's
# gross and dry mass but not how they split between structure and motor casing: ASSUMED splits below keep
# the thesis totals exactly (gross 1171.5 kg, 271 kg after the second burnout).
name: thesis sounding rocket (Nike-Orion), vertical
rocket:
  name: Nike-Orion
  drag: {model: thesis}        # section 4.5 as printed (the default build-up is for real rockets)
  fin_lift: barrowman        # eq. 4.48 at every Mach number (the default is compressible)
  stages:
    - name: Nike
      connector:                     # 30 cm, shaped to fit both stages (section 6.1.2)
        length: 30 cm
        fore_diameter: 0.35 m
        aft_diameter: 0.42 m
        mass: 12.5 kg                # ASSUMED: 1171.5 - 599 - 400 - 160 (nose)
      body:
        length: 3.6 m
        outer_diameter: 0.42 m
        inner_diameter: 0.40 m
        mass: 66 kg                  # ASSUMED: stage structure 106 kg = 599 gross - 493 motor
      fins:                          # Table 6.5
        count: 3
        root_chord: 100 cm
        tip_chord: 40 cm
        span: 80 cm
        sweep_angle: 20.56 deg
        thickness: 2 cm              # ASSUMED
        mass: 40 kg                  # ASSUMED
      motor:                         # Table 6.4: 217 kN average for 3.2 s; propellant 599 - 256 = 343 kg
        name: Nike
        thrust: 217 kN
        burn_time: 3.2 s
        propellant_mass: 343 kg
        total_mass: 493 kg           # ASSUMED casing 150 kg of the 256 kg dry mass
        diameter: 0.42 m
        length: 3.4 m
        grain: core
      delays: {body: 1.45 s, connector: 1.45 s, next_ignition: 2.9 s}   # Table 6.6: 4.65 / 6.1 / 9 s
    - name: Orion
      nose:
        shape: ogive
        length: 1.8 m
        mass: 160 kg                 # section 6.1.2
      body:
        length: 1.8 m
        outer_diameter: 0.35 m
        inner_diameter: 0.33 m
        mass: 31 kg                  # ASSUMED: stage structure 51 kg = 400 gross - 349 motor
      fins:                          # Table 6.5: half the size of the first stage's
        count: 4
        root_chord: 50 cm
        tip_chord: 20 cm
        span: 40 cm
        sweep_angle: 20.56 deg
        thickness: 1.5 cm            # ASSUMED
        mass: 20 kg                  # ASSUMED
      motor:                         # Table 6.4: 13 kN for 32 s; propellant 400 - 111 = 289 kg
        name: Orion
        thrust: 13 kN
        burn_time: 32 s
        propellant_mass: 289 kg
        total_mass: 349 kg           # ASSUMED casing 60 kg of the 111 kg dry mass
        diameter: 0.35 m
        length: 1.6 m
        grain: core
  recovery:
    - type: parachute                # flat circular, 7.3 m, CD 0.775 (Table 6.6)
      shape: flat_circular
      cd: 0.775
      diameter: 7.3 m
      deploy: {at: dynamic_pressure, value: 12 kPa}
site:
  latitude: 38.72
  longitude: -9.14
  altitude: 53 m
  nose_height: 9 m                   # section 6.3
  rail: {length: 7 m, elevation: 90 deg, azimuth: 0 deg}
environment:
  date: 2015-04-15
  atmosphere:
    model: nrlmsis
    local: {temperature: 14.9 degC, pressure: 1018.54 hPa}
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
