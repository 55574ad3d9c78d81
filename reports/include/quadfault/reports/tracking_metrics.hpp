#pragma once
// Tracking metrics of one flight against its trajectory (issue 14): how far off the path a fault
// pushes a controller and for how long. Notation: samples k = 0..N-1 at t_k, the 3D tracking error
// d_k = pos_k - ref_pos_k (m, world frame), piecewise linear in time between samples like every
// signal of metrics.hpp; time averages by the trapezoid rule. A flight that did not complete has
// every metric flight_aborted and counts as failed.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "quadfault/faults/tracking_spec.hpp"
#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports {

struct TrackingMetrics {
  Metric rmse_3d_m;                ///< sqrt of the time average of |d|^2 over the flight
  Metric rmse_x_m, rmse_y_m, rmse_z_m;  ///< the same per world axis
  Metric rmse_after_fault_3d_m;    ///< over [fault onset, end]; not_applicable without fault
  /// Path error: the distance from pos_k to the reference's path (the polyline through every
  /// ref_pos_j of the flight), not to the point of the same instant; mean (time average) and max.
  Metric mean_path_error_m, max_path_error_m;
  Metric time_in_tube_fraction;    ///< share of the flight with |d| <= tube (per interval: mean of its two ends' indicators)
  Metric vibration_3d_m;           ///< RMS of d about its time mean over the window: sqrt(mean |d - mean d|^2)
  bool failed = false;             ///< diverged, controller failed, or left the safety tube
  std::string failure;             ///< why ("diverged", "left the 1 m safety tube at t = 4.2 s")

  /// Fault-induced figures of a paired flight (the same scenario and seed without its faults);
  /// not_applicable when the flight was not paired.
  Metric fault_delta_rmse_3d_m;        ///< rmse_3d_m(faulty) - rmse_3d_m(fault-free)
  Metric fault_delta_max_path_error_m; ///< max_path_error_m(faulty) - max_path_error_m(fault-free)
  Metric fault_peak_deviation_m;       ///< max over k with t_k >= onset of |pos_k(faulty) - pos_k(fault-free)|
  Metric fault_delta_sse_abs_pct;      ///< sse_abs_pct(faulty) - sse_abs_pct(fault-free), step studies
};

[[nodiscard]] TrackingMetrics compute_tracking_metrics(const plant::FlightResult& flight, const faults::TrackingSpec& spec);

/// Fills the fault_ fields of faulty from the paired fault-free flight (same sample times expected:
/// samples are matched by index while their times agree to 1e-9 s); the SSE delta from the step
/// metrics of both when both hold one.
void add_fault_effect(TrackingMetrics& faulty, const plant::FlightResult& faulty_flight,
                      const FlightMetrics& faulty_step, const TrackingMetrics& fault_free,
                      const plant::FlightResult& fault_free_flight, const FlightMetrics& fault_free_step,
                      std::optional<double> fault_onset_s);

struct TrackingColumn {
  std::string_view key;    ///< CSV column / JSON key / gate metric "tracking.<key>"
  std::string_view title;  ///< Markdown header
  int decimals;
  Metric TrackingMetrics::*member;
};

/// Every metric of TrackingMetrics, in table order.
inline constexpr std::array<TrackingColumn, 13> kTrackingColumns{{
    {"rmse_3d_m", "RMSE 3D (m)", 4, &TrackingMetrics::rmse_3d_m},
    {"rmse_x_m", "RMSE x (m)", 4, &TrackingMetrics::rmse_x_m},
    {"rmse_y_m", "RMSE y (m)", 4, &TrackingMetrics::rmse_y_m},
    {"rmse_z_m", "RMSE z (m)", 4, &TrackingMetrics::rmse_z_m},
    {"rmse_after_fault_3d_m", "RMSE after fault (m)", 4, &TrackingMetrics::rmse_after_fault_3d_m},
    {"mean_path_error_m", "Mean path err. (m)", 4, &TrackingMetrics::mean_path_error_m},
    {"max_path_error_m", "Max path err. (m)", 4, &TrackingMetrics::max_path_error_m},
    {"time_in_tube_fraction", "In tube", 3, &TrackingMetrics::time_in_tube_fraction},
    {"vibration_3d_m", "Vibration (m)", 4, &TrackingMetrics::vibration_3d_m},
    {"fault_delta_rmse_3d_m", "Fault dRMSE (m)", 4, &TrackingMetrics::fault_delta_rmse_3d_m},
    {"fault_delta_max_path_error_m", "Fault dMax path (m)", 4, &TrackingMetrics::fault_delta_max_path_error_m},
    {"fault_peak_deviation_m", "Fault peak dev. (m)", 4, &TrackingMetrics::fault_peak_deviation_m},
    {"fault_delta_sse_abs_pct", "Fault dSSE (%)", 2, &TrackingMetrics::fault_delta_sse_abs_pct},
}};

/// The column of key, or nullptr.
[[nodiscard]] const TrackingColumn* tracking_column(std::string_view key) noexcept;

/// One line for a terminal: "RMSE 3D 0.0412 m (x 0.03, y 0.02, z 0.01), max path error 0.09 m, 97.1 % in
/// the 0.1 m tube, ok".
[[nodiscard]] std::string tracking_summary_line(const TrackingMetrics& m, const faults::TrackingSpec& spec);

}  // namespace quadfault::reports
