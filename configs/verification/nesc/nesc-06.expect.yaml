# NASA's check-case 06 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_06_sim_04.csv; sim_06 differs by 3.3 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4963.498462, abs: 0.1, why: "NESC case 06, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 0, abs: 8.98315e-08, why: "NESC case 06, sim_04, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 5.337982514e-05, abs: 8.98315e-08, why: "NESC case 06, sim_04, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: 0, abs: 0.01, why: "NESC case 06, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 0.5617253249, abs: 0.01, why: "NESC case 06, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -263.350524, abs: 0.01, why: "NESC case 06, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
