# The failure library (issue 16) on every registered controller, in the fast reference plant: one
# study per failure mode (faults/failures/, whose README states what each controller is expected
# to do) and sweeps of severity with their breaking points (first severity outside the 2 % band):
# slow-rotor factor, thrust ceiling, dropout duration, outage duration, burst length, bias size.
name: failures
description: actuator, sensor and link failures x {dob, bs, bs-hi, pid, se3, indi}
catalog: ../../faults/failures
scenarios: [rotor-off, power-loss, rotor-stuck, rotor-slow, thrust-ceiling, battery-sag, mocap-dropout, mocap-freeze, position-bias, position-drift, attitude-bias, burst-loss, link-outage, packet-garbage]
controllers: [dob, bs, bs-hi, pid, se3, indi]
plant: reference
store_traces: false
sweeps:
  - {parameter: "faults[0].time_constant_factor", values: [1, 2, 5, 10, 20, 40], scenarios: [rotor-slow]}
  - {parameter: "faults[0].max_speed_rpm", values: [8000, 5000, 4000, 3500, 3200, 3000, 2900, 2800], scenarios: [thrust-ceiling]}
  - {parameter: "faults[0].end_s", values: [2.05, 2.1, 2.2, 2.3, 2.5, 3], scenarios: [mocap-dropout]}
  - {parameter: "faults[0].end_s", values: [2.05, 2.1, 2.2, 2.3, 2.5, 3], scenarios: [link-outage]}
  - {parameter: "faults[0].mean_burst_packets", values: [1, 2, 5, 10, 20, 50], scenarios: [burst-loss]}
  - {parameter: "faults[0].bias_W_m[0]", values: [0, 0.005, 0.01, 0.02, 0.03, 0.05], scenarios: [position-bias]}
  - {parameter: "faults[0].bias_rad[2]", values: [0, 0.05, 0.1, 0.2, 0.3, 0.5], scenarios: [attitude-bias]}
gates:
  # Losing a rotor, all power, a rotor stuck through a climb or the battery: every controller crashes
  # (a threshold on the impact speed needs it: a flight that did not crash has none).
  - {name: actuator-loss-crashes, kind: threshold, metric: impact_speed_mps, min: 1.0,
     scenarios: [rotor-off, power-loss, rotor-stuck, battery-sag]}
  # Power loss from 3 m is a fall with drag: vt sqrt(1 - exp(-2 g h / vt^2)) = 7.27 m/s <= impact
  # <= sqrt(2 g h) = 7.61 m/s (h = 2.95 m, vt = 17.8 m/s; a step of g dt = 0.01 m/s below allowed).
  - {name: power-loss-falls-freely, kind: threshold, metric: impact_speed_mps, min: 7.26, max: 7.608,
     scenarios: [power-loss]}
  # Measurement errors, a 1 s outage and 5 % garbage packets do not bring any controller down.
  - {name: sensor-and-link-faults-do-not-crash, kind: no_crash,
     scenarios: [mocap-freeze, position-bias, position-drift, attitude-bias, link-outage, packet-garbage, thrust-ceiling]}
