# Thesis section 6.4.3, L = -75 m (unstable): regression baselines; the ordering of the landing distances is
# asserted in tests/reference/test_thesis_cases.py.
apogee_m: {value: 534.825, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 445.224, rel: 0.02, why: "regression baseline"}
