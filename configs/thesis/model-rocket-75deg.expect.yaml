# Thesis Fig. 6.5: launched east at 75 deg, carried north by the veered wind. Regression baselines.
apogee_m: {value: 576.049, rel: 0.01, why: "regression baseline"}
landing_east_m: {value: 341.933, rel: 0.02, why: "regression baseline"}
landing_north_m: {value: 559.084, rel: 0.02, why: "regression baseline: north of east, as Fig. 6.5"}
