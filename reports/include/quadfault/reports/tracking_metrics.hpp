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
#include "quadfault/reports/tracking_metric_list.hpp"

namespace quadfault::reports {

/// The tracking metrics of one flight: one Metric member per line of QUADFAULT_TRACKING_METRICS
/// (tracking_metric_list.hpp), named by its key and defined where it is computed, in its own file
/// of reports/src/tracking/. The fault_ metrics compare the flight with its paired fault-free flight
/// (add_fault_effect); they are not_applicable when the flight was not paired.
struct TrackingMetrics {
#define QUADFAULT_TRACKING_MEMBER(key) Metric key;
  QUADFAULT_TRACKING_METRICS(QUADFAULT_TRACKING_MEMBER)
#undef QUADFAULT_TRACKING_MEMBER
  bool failed = false;             ///< the flight did not complete (diverged, crashed, controller failed),
                                   ///< its trace holds a non-finite value, or it left the safety tube
  std::string failure;             ///< why ("diverged", "left the 1 m safety tube at t = 4.2 s")
};

[[nodiscard]] TrackingMetrics compute_tracking_metrics(const plant::FlightResult& flight, const faults::TrackingSpec& spec);

/// Fills the fault_ fields of faulty from the paired fault-free flight (same sample times expected:
/// samples are matched by index while their times agree to 1e-9 s); the SSE delta from the step
/// metrics of both when both hold one.
void add_fault_effect(TrackingMetrics& faulty, const plant::FlightResult& faulty_flight,
                      const FlightMetrics& faulty_step, const TrackingMetrics& fault_free,
                      const plant::FlightResult& fault_free_flight, const FlightMetrics& fault_free_step,
                      std::optional<double> fault_onset_s);

namespace detail {
struct TrackingInput;  // one flight, its spec and series (src/tracking/tracking_input.hpp)
struct PairInput;      // a flight and its fault-free pair (the same file)
}  // namespace detail

/// One tracking metric, defined in its own file of reports/src/tracking/ as
/// `tracking_metric_definitions::<key>`.
struct TrackingMetricDefinition {
  std::string_view title;    ///< Markdown header
  int decimals;              ///< Markdown decimals
  std::string_view unit;     ///< as reports/SCHEMA.md states it
  std::string_view meaning;  ///< what it measures, one line (SCHEMA.md's tracking metric table)
  /// Exactly one is set: a metric of the flight (compute_tracking_metrics, on a completed flight
  /// with a finite trace of two samples or more), or of the flight and its fault-free pair
  /// (add_fault_effect).
  Metric (*of_flight)(const detail::TrackingInput& in);
  Metric (*of_pair)(const detail::PairInput& in);
};

/// The definitions, one per line of QUADFAULT_TRACKING_METRICS.
namespace tracking_metric_definitions {
#define QUADFAULT_TRACKING_DECLARATION(key) extern const TrackingMetricDefinition key;
QUADFAULT_TRACKING_METRICS(QUADFAULT_TRACKING_DECLARATION)
#undef QUADFAULT_TRACKING_DECLARATION
}  // namespace tracking_metric_definitions

struct TrackingColumn {
  std::string_view key;  ///< CSV column / JSON key / gate metric "tracking.<key>"
  Metric TrackingMetrics::*member;
  const TrackingMetricDefinition* definition;
};

/// Every metric of TrackingMetrics, in table order; tests/reports/schema_test.cpp checks that
/// reports/SCHEMA.md's tracking metric table says the same.
#define QUADFAULT_TRACKING_COLUMN(key) \
  TrackingColumn{#key, &TrackingMetrics::key, &tracking_metric_definitions::key},
inline constexpr std::array kTrackingColumns{QUADFAULT_TRACKING_METRICS(QUADFAULT_TRACKING_COLUMN)};
#undef QUADFAULT_TRACKING_COLUMN

/// The column of key, or nullptr.
[[nodiscard]] const TrackingColumn* tracking_column(std::string_view key) noexcept;

/// One line for a terminal: "RMSE 3D 0.0412 m (x 0.0300, y 0.0200, z 0.0100), max path error 0.0900 m,
/// time in the 0.1 m tube 97.1 %, vibration 0.0008 m, ok"; a metric without a value is its status word.
[[nodiscard]] std::string tracking_summary_line(const TrackingMetrics& m, const faults::TrackingSpec& spec);

}  // namespace quadfault::reports
