# Thesis section 6.4.3, L = -150 m (unstable): regression baselines; the ordering of the landing distances is
# asserted in tests/reference/test_thesis_cases.py.
apogee_m: {value: 535.541, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 452.225, rel: 0.02, why: "regression baseline"}
