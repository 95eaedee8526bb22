# Thesis section 6.4.3, L = -350 m (unstable): regression baselines; the ordering of the landing distances is
# asserted in tests/reference/test_thesis_cases.py.
apogee_m: {value: 535.769, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 459.071, rel: 0.02, why: "regression baseline"}
