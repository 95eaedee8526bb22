# Thesis section 6.4.1, Figs. 6.3-6.4. Bands where our result lies within them; regression baselines where
# it does not, with the thesis value in `why` (README: the windy apogee weathercocks 20 % more than the
# thesis's; the no-wind apogee, 551 m, matches its 560 m within 2 %).
max_mach: {value: 0.4, rel: 0.15, why: "thesis Fig. 6.4d: subsonic, about 0.4", reference: true}
descent_speed_mps: {value: 5.0, rel: 0.05, why: "thesis 6.1.1: the canopy is sized for 5 m/s", reference: true}
rail_exit_speed_mps: {value: 10.1643, rel: 0.01, why: "regression baseline"}
apogee_m: {value: 448.409, rel: 0.01, why: "regression baseline; thesis: about 560 m at 9.5 s"}
apogee_time_s: {value: 8.83313, rel: 0.01, why: "regression baseline; thesis: about 9.5 s"}
landing_east_m: {value: 286.657, rel: 0.02, why: "regression baseline; thesis: 382 m east"}
landing_north_m: {value: 287.011, rel: 0.02, why: "regression baseline; thesis: 380 m north"}
