# NASA's check-case 02 at t = 30 s: the values of the tool labelled sim_04 (tests/data/nesc/Atmos_02_sim_04.csv; sim_06 differs by 0.0 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4754.546047, abs: 0.1, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_latitude_deg: {value: 0, abs: 8.98315e-08, why: "NESC case 02, sim_04, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 5.745522133e-05, abs: 8.98315e-08, why: "NESC case 02, sim_04, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: 0, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_velocity_east_mps: {value: 0.6403881791, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_velocity_up_mps: {value: -292.6973261, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_yaw_deg: {value: -4.289355042, abs: 0.1, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_pitch_deg: {value: -3.819654922, abs: 0.1, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_roll_deg: {value: -56.15130759, abs: 0.1, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_roll_rate_dps: {value: 12.61839078, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_pitch_rate_dps: {value: -17.39747476, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
end_yaw_rate_dps: {value: 31.11958889, abs: 0.01, why: "NESC case 02, sim_04, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
