# NASA's check-case 04 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_04_sim_04.csv; sim_06 differs by 3.3 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4947.302046, abs: 0.1, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 6.952294817e-21, abs: 8.98315e-08, why: "NESC case 04, sim_04, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 1.740656065e-20, abs: 8.98315e-08, why: "NESC case 04, sim_04, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: 3.226426767e-17, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 2.588175822e-16, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -264.293581, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_yaw_deg: {value: 37.45322079, abs: 0.1, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_pitch_deg: {value: 17.74663279, abs: 0.1, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_roll_deg: {value: 17.92530217, abs: 0.1, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_roll_rate_dps: {value: 10, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_pitch_rate_dps: {value: 20, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
end_yaw_rate_dps: {value: 30, abs: 0.01, why: "NESC case 04, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
