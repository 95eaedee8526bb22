# NASA's check-case 17 has one reference trajectory (sim_06, tests/data/nesc/Atmos_17_sim_06.csv), which
# tests/reference/test_nesc.py follows to staging (altitude 0.22 %, speed 0.05 %, flight-path angle 0.43 %).
# At the staging event (134.17 s) the reference is at 140,095 m; at 200 s, after the second stage's burn, at
# 234,477 m, pitch 12.16 deg, longitude 4.7512 deg: rocketsim is 2.3 % higher there (the reference's pitching
# moment after staging that its aerodynamic model lacks: tests/reference/test_nesc.py). The values here are
# rocketsim's own (regression).
end_altitude_msl_m: {value: 239846.1, rel: 0.001, why: "regression; the reference at 200 s: 234477 m"}
end_longitude_deg: {value: 4.73125, abs: 0.001, why: "regression; the reference at 200 s: 4.75123 deg"}
end_pitch_deg: {value: 18.06, abs: 0.05, why: "regression; the reference at 200 s: 12.16 deg"}
burnout_time_s: {value: 195.3636, abs: 1.0e-3, why: "61.193 s of stage 2 after the 134.170 s staging (the package README)", reference: true}
# the flight stops at 200 s, as the reference does
complete: false
