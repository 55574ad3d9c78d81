#pragma once
// Every metric of a flight, one registration line each. X(key) names a FlightMetrics member, a CSV
// column and JSON key; its definition (title, unit, meaning, computation) is the MetricDefinition
// `metric_definitions::key` in reports/src/metrics/, the metric's own file. The list's order is the
// column order of every table, CSV and JSON (reports/SCHEMA.md lists them in this order).
#define QUADFAULT_FLIGHT_METRICS(X)  \
  X(settling_time_s)                 \
  X(recovery_time_s)                 \
  X(sse_abs_pct)                     \
  X(sse_signed_pct)                  \
  X(overshoot_pct)                   \
  X(rise_time_s)                     \
  X(vibration_m)                     \
  X(vibration_mps)                   \
  X(rmse_m)                          \
  X(rmse_mps)                        \
  X(rmse_after_fault_m)              \
  X(rmse_after_fault_mps)            \
  X(peak_deviation_after_fault_m)    \
  X(peak_deviation_after_fault_mps)  \
  X(peak_deviation_after_fault_pct)  \
  X(impact_speed_mps)                \
  X(time_to_impact_s)
