# Thesis Fig. 6.5: launched east at 75 deg, carried north by the veered wind. Regression baselines.
apogee_m: {value: 474.751, rel: 0.01, why: "regression baseline"}
landing_east_m: {value: 330.584, rel: 0.02, why: "regression baseline"}
landing_north_m: {value: 427.805, rel: 0.02, why: "regression baseline: north of east, as Fig. 6.5"}
