# NASA's check-case 10 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_10_sim_04.csv; sim_06 differs by 125.7 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 3082.99272, abs: 0.5, why: "NESC case 10, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 0.0621356267, abs: 8.98315e-06, why: "NESC case 10, sim_04, t = 30 s (1 m)", reference: true}
end_longitude_deg: {value: -7.847590507e-05, abs: 8.98315e-06, why: "NESC case 10, sim_04, t = 30 s (1 m)", reference: true}
end_velocity_north_mps: {value: 186.3960557, abs: 0.01, why: "NESC case 10, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: -0.3242378279, abs: 0.01, why: "NESC case 10, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -56.21928853, abs: 0.01, why: "NESC case 10, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
