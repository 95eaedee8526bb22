# Thesis section 6.4.3, L = 125 m (stable): regression baselines; the ordering of the landing distances is
# asserted in tests/reference/test_thesis_cases.py.
apogee_m: {value: 552.343, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 23.2574, rel: 0.02, why: "regression baseline"}
