# eq. 5.4 after the 30 g drop: sqrt(2 * 0.0297 * 9.80665 / (1.225 * 4.909e-4 * 0.6)) = 40.19 m/s (the thesis
# quotes 40.2 m/s); the body lands at that speed.
descent_speed_mps: {value: 40.19, rel: 0.005, why: "thesis eq. 5.4 and Fig. 5.18", reference: true}
