# The example rocket: regression baselines (C6-5, ejection at the motor delay).
apogee_m: {value: 274.709, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 249.958, rel: 0.02, why: "regression baseline"}
optimum_delay_s: {value: 4.75059, rel: 0.02, why: "regression baseline: the C6-5's 5 s delay is close"}
