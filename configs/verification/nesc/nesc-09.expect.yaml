# NASA's check-case 09 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_09_sim_04.csv; sim_06 differs by 100.8 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 3097.06968, abs: 0.5, why: "NESC case 09, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 0, abs: 8.98315e-06, why: "NESC case 09, sim_04, t = 30 s (1 m)", reference: true}
end_longitude_deg: {value: 0.06164785071, abs: 8.98315e-06, why: "NESC case 09, sim_04, t = 30 s (1 m)", reference: true}
end_velocity_north_mps: {value: 1.141461446e-14, abs: 0.01, why: "NESC case 09, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 186.1555582, abs: 0.01, why: "NESC case 09, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -55.39686021, abs: 0.01, why: "NESC case 09, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
