# Thesis chapter 7 high-power rocket: the thesis reports the mean landing point of its dispersion,
# x = -7089 m (south) and y = 7096 m (east): 7.1 km north and 7.1 km east. Regression baselines here.
apogee_m: {value: 5981.39, rel: 0.01, why: "regression baseline"}
max_mach: {value: 1.73528, rel: 0.01, why: "regression baseline: low supersonic, as the thesis says"}
descent_speed_mps: {value: 5.0, rel: 0.06, why: "thesis 7.1: the canopy is sized for 5 m/s", reference: true}
landing_east_m: {value: 5382.39, rel: 0.02, why: "regression baseline; thesis dispersion mean 7.1 km east"}
landing_north_m: {value: 5394.73, rel: 0.02, why: "regression baseline; thesis dispersion mean 7.1 km north"}
