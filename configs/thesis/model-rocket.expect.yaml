# Thesis section 6.4.1, Figs. 6.3-6.4, with the bands of the flights issue (+-15 % apogee, +-30 % landing
# distance), and regression baselines of this version.
apogee_m: {value: 560, rel: 0.15, why: "thesis Fig. 6.4a: about 560 m", reference: true}
apogee_time_s: {value: 9.5, rel: 0.15, why: "thesis Fig. 6.4b: about 9.5 s", reference: true}
landing_time_s: {value: 120, rel: 0.15, why: "thesis Fig. 6.4a: lands about 120 s after lift-off", reference: true}
landing_distance_m: {value: 538.6, rel: 0.30, why: "thesis: 380 m north and 382 m east", reference: true}
max_mach: {value: 0.4, rel: 0.15, why: "thesis Fig. 6.4d: subsonic, about 0.4", reference: true}
descent_speed_mps: {value: 5.0, rel: 0.05, why: "thesis 6.1.1: the canopy is sized for 5 m/s", reference: true}
rail_exit_speed_mps: {value: 10.1643, rel: 0.01, why: "regression baseline"}
landing_east_m: {value: 350.671, rel: 0.02, why: "regression baseline; thesis 382 m east"}
landing_north_m: {value: 351.133, rel: 0.02, why: "regression baseline; thesis 380 m north"}
