#pragma once
// What a tracking metric's computation reads (internal to quadfault_reports): one flight with its
// tracking spec and per-sample series (tracking_metrics.hpp's notation), or, for the fault-effect
// metrics, the flight and its paired fault-free flight.
#include <optional>
#include <vector>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/tracking_spec.hpp"
#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/reports/tracking_metrics.hpp"

namespace quadfault::reports::detail {

/// One completed flight with a finite trace of at least two samples.
struct TrackingInput {
  const plant::FlightResult& flight;
  const faults::TrackingSpec& spec;
  std::vector<double> t_s;           ///< t_k
  std::vector<core::Vec3> d_m;       ///< d_k = pos_k - ref_pos_k (world frame)
  std::vector<double> d2_m2;         ///< |d_k|^2, for the RMS metrics
  std::vector<double> path_error_m;  ///< distance from pos_k to the reference's path
};

[[nodiscard]] TrackingInput tracking_input(const plant::FlightResult& flight, const faults::TrackingSpec& spec);

/// sqrt of the time average of f (already squared) over [t0_s, t_end], or not_applicable.
[[nodiscard]] Metric root_mean(const std::vector<double>& t_s, const std::vector<double>& f, double t0_s);

/// A flight and its paired fault-free flight (same scenario and seed, no faults), each with its
/// tracking and step metrics.
struct PairInput {
  const TrackingMetrics& faulty;
  const plant::FlightResult& faulty_flight;
  const FlightMetrics& faulty_step;
  const TrackingMetrics& fault_free;
  const plant::FlightResult& fault_free_flight;
  const FlightMetrics& fault_free_step;
  std::optional<double> fault_onset_s;
};

/// a - b: flight_aborted when either is, not_applicable when either has no value.
[[nodiscard]] Metric difference(const Metric& a, const Metric& b) noexcept;

}  // namespace quadfault::reports::detail
