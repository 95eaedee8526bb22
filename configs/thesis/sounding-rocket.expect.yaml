# Thesis section 6.4.2, Figs. 6.6-6.8: apogee about 80 km at about 150 s, max Mach about 3.5, 23 minutes.
apogee_m: {value: 80000, rel: 0.15, why: "thesis Fig. 6.8a: 80 km", reference: true}
apogee_time_s: {value: 150, rel: 0.15, why: "thesis Fig. 6.8a: about 150 s", reference: true}
max_mach: {value: 3.5, rel: 0.15, why: "thesis Fig. 6.8d: about 3.5", reference: true}
landing_time_s: {value: 1380, rel: 0.15, why: "thesis: the flight lasts about 23 min", reference: true}
descent_speed_mps: {value: 11.4835, rel: 0.02, why: "regression baseline (7.3 m canopy, CD 0.775, 271 kg)"}
landing_distance_m: {value: 56559.4, rel: 0.02, why: "regression baseline (thesis Fig. 6.6: up to ~60 km)"}
