# Analytic: burnout speed of eq. 5.2's rocket, v = ve ln(m0/(m0 - mdot tb)) - g0 tb with m0 = 560 kg,
# mdot = 289/32 kg/s, ve = 13000/mdot: 1439.45 * ln(560/271) - 9.80665 * 32 = 730.96 m/s.
max_speed_mps: {value: 730.96, abs: 0.01, why: "eq. 5.2 at burnout (the flight stops at 40 s, in vacuum)", reference: true}
# the burn only: the flight stops at max_time (40 s), on purpose
complete: false
