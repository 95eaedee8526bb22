# Thesis section 6.4.3, L = 30 m (stable): regression baselines; the ordering of the landing distances is
# asserted in tests/reference/test_thesis_cases.py.
apogee_m: {value: 523.679, rel: 0.01, why: "regression baseline"}
landing_distance_m: {value: 753.566, rel: 0.02, why: "regression baseline"}
