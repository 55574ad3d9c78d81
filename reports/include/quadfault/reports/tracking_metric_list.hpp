#pragma once
// Every tracking metric, one registration line each. X(key) names a TrackingMetrics member, a CSV
// column, JSON key and gate metric "tracking.<key>"; its definition (title, unit, meaning,
// computation) is the TrackingMetricDefinition `tracking_metric_definitions::key` in
// reports/src/tracking/, the metric's own file. The list's order is the column order of every
// output (reports/SCHEMA.md lists them in this order).
#define QUADFAULT_TRACKING_METRICS(X) \
  X(rmse_3d_m)                        \
  X(rmse_x_m)                         \
  X(rmse_y_m)                         \
  X(rmse_z_m)                         \
  X(rmse_after_fault_3d_m)            \
  X(mean_path_error_m)                \
  X(max_path_error_m)                 \
  X(time_in_tube_fraction)            \
  X(vibration_3d_m)                   \
  X(fault_delta_rmse_3d_m)            \
  X(fault_delta_max_path_error_m)     \
  X(fault_peak_deviation_m)           \
  X(fault_delta_sse_abs_pct)
