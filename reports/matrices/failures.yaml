# The failure library (issue 16) on every registered controller, in the fast reference plant: each
# failure mode on a hover and on a step study (faults/failures/, whose README states what each
# controller is expected to do) and sweeps of severity with their breaking points (first severity
# outside the 2 % band): slow-rotor factor, thrust ceiling, dropout and outage durations, burst
# length, bias sizes, gyro noise. failures-bullet.yaml flies the same studies in the Bullet plant.
name: failures
description: actuator, sensor, on-board sensor and link failures, hover and step, x {dob, bs, bs-hi, pid, se3, indi}
catalog: ../../faults/failures
scenarios: [rotor-off-hover, rotor-off-step, power-loss-hover, power-loss-step, rotor-stuck-hover, rotor-stuck-step,
            rotor-slow-hover, rotor-slow-step, thrust-ceiling-hover, thrust-ceiling-step, battery-sag-hover,
            battery-sag-step, mocap-dropout-hover, mocap-dropout-step, mocap-freeze-hover, mocap-freeze-step,
            position-bias-hover, position-bias-step, position-drift-hover, position-drift-step, attitude-bias-hover,
            attitude-bias-step, gyro-bias-hover, gyro-bias-step, gyro-drift-hover, gyro-drift-step, gyro-noise-hover,
            gyro-noise-step, accel-bias-hover, accel-bias-step, telemetry-dropout-hover, telemetry-dropout-step,
            attitude-estimate-bias-hover, attitude-estimate-bias-step, burst-loss-hover, burst-loss-step,
            link-outage-hover, link-outage-step, packet-garbage-hover, packet-garbage-step]
controllers: [dob, bs, bs-hi, pid, se3, indi]
plant: reference
store_traces: false
sweeps:
  - {parameter: "faults[0].time_constant_factor", values: [1, 2, 5, 10, 20, 40], scenarios: [rotor-slow-hover, rotor-slow-step]}
  - {parameter: "faults[0].max_speed_rpm", values: [8000, 5000, 4000, 3500, 3200, 3000, 2900, 2800],
     scenarios: [thrust-ceiling-hover, thrust-ceiling-step]}
  - {parameter: "faults[0].end_s", values: [2.05, 2.1, 2.2, 2.3, 2.5, 3], scenarios: [mocap-dropout-hover, mocap-dropout-step]}
  - {parameter: "faults[0].end_s", values: [2.05, 2.1, 2.2, 2.3, 2.5, 3], scenarios: [link-outage-hover, link-outage-step]}
  - {parameter: "faults[0].end_s", values: [2.05, 2.1, 2.2, 2.5, 3, 4], scenarios: [telemetry-dropout-hover, telemetry-dropout-step]}
  - {parameter: "faults[0].mean_burst_packets", values: [1, 2, 5, 10, 20, 50], scenarios: [burst-loss-hover, burst-loss-step]}
  - {parameter: "faults[0].bias_W_m[0]", values: [0, 0.005, 0.01, 0.02, 0.03, 0.05], scenarios: [position-bias-hover, position-bias-step]}
  - {parameter: "faults[0].bias_rad[2]", values: [0, 0.05, 0.1, 0.2, 0.3, 0.5], scenarios: [attitude-bias-hover, attitude-bias-step]}
  - {parameter: "faults[0].bias_B_radps[1]", values: [0, 0.02, 0.05, 0.1, 0.2, 0.5, 1], scenarios: [gyro-bias-hover, gyro-bias-step]}
  - {parameter: "faults[0].gyro_std_radps", values: [0, 0.02, 0.05, 0.1, 0.2, 0.5, 1], scenarios: [gyro-noise-hover, gyro-noise-step]}
  - {parameter: "faults[0].bias_B_mps2[0]", values: [0, 0.5, 2, 5, 10], scenarios: [accel-bias-hover, accel-bias-step]}
  - {parameter: "faults[0].error_W_rad[1]", values: [0, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2],
     scenarios: [attitude-estimate-bias-hover, attitude-estimate-bias-step]}
gates:
  # Losing a rotor, all power, a rotor stuck through a climb or the battery: every controller crashes
  # (a threshold on the impact speed needs it: a flight that did not crash has none).
  - {name: actuator-loss-crashes, kind: threshold, metric: impact_speed_mps, min: 1.0,
     scenarios: [rotor-off-hover, rotor-off-step, power-loss-hover, power-loss-step, rotor-stuck-step, battery-sag-hover,
                 battery-sag-step]}
  # Power loss from 3 m is a fall with drag: vt sqrt(1 - exp(-2 g h / vt^2)) = 7.27 m/s <= impact
  # <= sqrt(2 g h) = 7.61 m/s (h = 2.95 m, vt = 17.8 m/s; a step of g dt = 0.01 m/s below allowed).
  - {name: power-loss-falls-freely, kind: threshold, metric: impact_speed_mps, min: 7.26, max: 7.608,
     scenarios: [power-loss-hover]}
  # Measurement errors, a 1 s outage and 5 % garbage packets do not bring any controller down.
  - {name: sensor-and-link-faults-do-not-crash, kind: no_crash,
     scenarios: [mocap-freeze-hover, mocap-freeze-step, position-bias-hover, position-bias-step, position-drift-hover,
                 position-drift-step, attitude-bias-hover, attitude-bias-step, link-outage-hover, link-outage-step,
                 packet-garbage-hover, packet-garbage-step, thrust-ceiling-step, mocap-dropout-hover, burst-loss-hover]}
  # On-board sensor errors at the studies' sizes bring no controller down.
  - {name: onboard-sensor-faults-do-not-crash, kind: no_crash, nominal_only: true,
     scenarios: [gyro-bias-hover, gyro-bias-step, gyro-drift-hover, gyro-drift-step, gyro-noise-hover, gyro-noise-step,
                 accel-bias-hover, accel-bias-step, attitude-estimate-bias-hover, attitude-estimate-bias-step,
                 telemetry-dropout-hover, telemetry-dropout-step]}
  # The derived equilibria of the gyro-bias and attitude-estimate studies and DOB's cancelling
  # of them are gated at the studies' own sizes in failures-bullet.yaml (here those studies are
  # sweep points only).
