# The failures catalog (faults/failures/: every failure mode on a hover and a step study) in the
# Bullet plant, the product's plant, with every registered controller; no sweeps (failures.yaml
# sweeps the severities in the fast reference plant). The gates are failures.yaml's on the
# studies, so both plants are held to the same expectations.
name: failures-bullet
description: the failures catalog, hover and step, in the Bullet plant x {dob, bs, bs-hi, pid, se3, indi}
catalog: ../../faults/failures
scenarios: all
controllers: [dob, bs, bs-hi, pid, se3, indi]
store_traces: false
gates:
  - {name: actuator-loss-crashes, kind: threshold, metric: impact_speed_mps, min: 1.0,
     scenarios: [rotor-off-hover, rotor-off-step, power-loss-hover, power-loss-step, rotor-stuck-step, battery-sag-hover,
                 battery-sag-step]}
  - {name: power-loss-falls-freely, kind: threshold, metric: impact_speed_mps, min: 7.26, max: 7.608,
     scenarios: [power-loss-hover]}
  - {name: sensor-and-link-faults-do-not-crash, kind: no_crash,
     scenarios: [mocap-freeze-hover, mocap-freeze-step, position-bias-hover, position-bias-step, position-drift-hover,
                 position-drift-step, attitude-bias-hover, attitude-bias-step, link-outage-hover, link-outage-step,
                 packet-garbage-hover, packet-garbage-step, thrust-ceiling-step, mocap-dropout-hover, burst-loss-hover]}
  # On-board sensor errors at the studies' sizes bring no controller down.
  - {name: onboard-sensor-faults-do-not-crash, kind: no_crash, nominal_only: true,
     scenarios: [gyro-bias-hover, gyro-bias-step, gyro-drift-hover, gyro-drift-step, gyro-noise-hover, gyro-noise-step,
                 accel-bias-hover, accel-bias-step, attitude-estimate-bias-hover, attitude-estimate-bias-step,
                 telemetry-dropout-hover, telemetry-dropout-step]}
  # The equilibria derived in the studies' files, for the PD position loop of se3 and indi
  # (Kx/m = 6.5/s^2): a pitch-rate bias b = 0.05 rad/s tilts the attitude loop by -b kOmega/kR,
  # x = -g sin(0.05 x 46.64 / 544) / 6.5 = -6.47 mm (0.647 %); an attitude estimate 0.02 rad off
  # tilts it by -0.02, x = -g sin(0.02) / 6.5 = -30.2 mm (3.02 %).
  - {name: pd-loops-hold-the-gyro-bias-offset, kind: threshold, metric: sse_abs_pct, min: 0.62, max: 0.67,
     controllers: [se3, indi], nominal_only: true, scenarios: [gyro-bias-hover]}
  - {name: pd-loops-hold-the-attitude-estimate-offset, kind: threshold, metric: sse_abs_pct, min: 2.97, max: 3.07,
     controllers: [se3, indi], nominal_only: true, scenarios: [attitude-estimate-bias-hover]}
  # DOB's observer takes the tilt's horizontal force for a disturbance and cancels it (eq 19).
  - {name: dob-observer-removes-onboard-biases, kind: threshold, metric: sse_abs_pct, max: 0.2,
     controllers: [dob], nominal_only: true, scenarios: [gyro-bias-hover, attitude-estimate-bias-hover]}
