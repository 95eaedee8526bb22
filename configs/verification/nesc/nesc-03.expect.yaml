# NASA's check-case 03 at t = 30 s: the values of the tool labelled sim_06 (tests/data/nesc/Atmos_03_sim_06.csv; sim_04 differs by 0.0 mm in altitude).
# Tolerances: the issue's, from the tools' spread;
# tests/reference/test_nesc.py holds the whole time histories.
end_altitude_msl_m: {value: 4754.546047, abs: 0.1, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_latitude_deg: {value: 0, abs: 8.98315e-08, why: "NESC case 03, sim_06, t = 30 s (0.01 m)", reference: true}
end_longitude_deg: {value: 5.745522131e-05, abs: 8.98315e-08, why: "NESC case 03, sim_06, t = 30 s (0.01 m)", reference: true}
end_velocity_north_mps: {value: -1.882327627e-15, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_velocity_east_mps: {value: 0.6403881792, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_velocity_up_mps: {value: -292.6973261, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_yaw_deg: {value: -111.3583639, abs: 0.1, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_pitch_deg: {value: -38.69970978, abs: 0.1, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_roll_deg: {value: -5.148413928, abs: 0.1, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_roll_rate_dps: {value: -0.001187561045, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_pitch_rate_dps: {value: 0.003790049812, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
end_yaw_rate_dps: {value: 0.001314337122, abs: 0.01, why: "NESC case 03, sim_06, t = 30 s", reference: true}
# the flight stops at max_time (30 s), on purpose
complete: false
