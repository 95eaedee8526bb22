# Calisto on RocketPy's drag curve: regression baselines.
apogee_m: {value: 3305.22, rel: 0.01, why: "regression baseline"}
max_mach: {value: 0.8591, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 651.11, rel: 0.03, why: "regression baseline (6dof; RocketPy 1.13: 657.4 m, the pitch model 685.4 m)"}
