# NASA's check-case 07 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_07_sim_04.csv; sim_06 differs by 3.3 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4963.717148, abs: 0.1, why: "NESC case 07, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 0, abs: 8.98315e-08, why: "NESC case 07, sim_04, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 0.0001285417351, abs: 8.98315e-08, why: "NESC case 07, sim_04, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: 0, abs: 0.01, why: "NESC case 07, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 1.435112974, abs: 0.01, why: "NESC case 07, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -263.3371345, abs: 0.01, why: "NESC case 07, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
