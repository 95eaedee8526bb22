# NASA's check-case 05 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_05_sim_04.csv; sim_06 differs by 3.3 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4961.04201, abs: 0.1, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 4.340966217e-21, abs: 8.98315e-08, why: "NESC case 05, sim_04, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 5.346998237e-05, abs: 8.98315e-08, why: "NESC case 05, sim_04, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: 5.258259717e-18, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 0.5620202132, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -263.4935593, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_yaw_deg: {value: 37.42128267, abs: 0.1, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_pitch_deg: {value: 17.82285988, abs: 0.1, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_roll_deg: {value: 17.82073852, abs: 0.1, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_roll_rate_dps: {value: 10, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_pitch_rate_dps: {value: 20, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
end_yaw_rate_dps: {value: 30, abs: 0.01, why: "NESC case 05, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
