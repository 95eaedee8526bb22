# The 10k ft competition rocket: the air brake's target, the main's terminal speed, regression baselines.
apogee_m: {value: 3048.0, abs: 3.0, reference: true, why: "the air brake's target apogee, 10,000 ft (the issue asks 1 %, the controller holds 0.2 m: 3048.2 m flown; without the brake about 3300 m)"}
descent_speed_mps: {value: 5.455, rel: 0.01, reference: true, why: "terminal speed under the main alone (it replaced the drogue): sqrt(2 m g / (rho CdS)), m 16.241 kg (14.426 + the motor's 1.815 dry), g 9.802, rho 1.0687 kg/m^3 (US 1976 at 1400 m), CdS 10 m^2"}
air_brake_max_deployment: {range: [0.2, 1.0], why: "the brake opens (it must take about 250 m off)"}
max_mach: {value: 0.8588, rel: 0.01, why: "regression baseline"}
landing_time_s: {value: 226.64, rel: 0.03, why: "regression baseline (main at 300 m on the condition vz < 0 and altitude < 300 m)"}
landing_distance_m: {value: 1039.8, rel: 0.05, why: "regression baseline (4 m/s from 240 deg)"}
