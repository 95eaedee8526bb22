# The example rocket: regression baselines (C6-5, ejection at the motor delay).
apogee_m: {value: 278.976, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 255.041, rel: 0.02, why: "regression baseline"}
optimum_delay_s: {value: 4.76479, rel: 0.02, why: "regression baseline: the C6-5's 5 s delay is close"}
