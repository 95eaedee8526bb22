# Calisto on the default drag build-up: regression baselines. The same rocket on RocketPy's drag curve
# (configs/examples/calisto-curve.yaml: 3305.2 m, -0.4 % from here) is the test of the build-up,
# tests/unit/test_drag.py.
apogee_m: {value: 3290.83, rel: 0.01, why: "regression baseline"}
max_mach: {value: 0.8601, rel: 0.01, why: "regression baseline"}
rail_exit_speed_mps: {value: 30.47, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 647.65, rel: 0.03, why: "regression baseline (6dof; the pitch model: 681.9 m)"}
