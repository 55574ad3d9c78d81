#pragma once
// Step-response and disturbance-rejection metrics of one flight (the numbers of the paper's
// Fig 7-14: settling into the 2 % bounds, steady-state error in % of the step).
//
// Notation. The trace holds samples (t_k, y_k, r_k), k = 0..N-1, in increasing time, where
// y_k = faults::MetricSpec::measured and r_k = faults::MetricSpec::reference of sample k: for the position quantity
// (the default) y_k = pos_W_m[axis] and r_k = ref_pos_W_m[axis]; for the velocity quantity (the
// speed-control study, Fig 8) y_k = vel_W_mps[axis] and, since the trace records no reference
// velocity, r_k is the velocity step itself: initial before step_time_s, target from it on.
// With S = faults::MetricSpec::step(), T = faults::MetricSpec::target and B = faults::MetricSpec::band():
//   e_k = y_k - T      the error against the target (band metrics: settling, SSE, overshoot, rise),
//   d_k = y_k - r_k    the tracking error against the commanded reference (RMSE, peak deviation),
// and t_end = t_{N-1}. The metrics in the spec's unit come in pairs: the _m member for a position
// study and the _mps member for a velocity study, the other one not_applicable; the % and s
// metrics are the same for both quantities. Between samples every signal is linear in time (linear
// interpolation); that is the only interpolation used, for threshold crossings and for time
// averages (trapezoid rule).
//
// A metric that cannot be measured says why in its status and holds no value (never a zero or a
// made-up number): see MetricStatus.
#include <optional>
#include <string>
#include <string_view>

#include "quadfault/faults/metric_spec.hpp"
#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/metric_list.hpp"

namespace quadfault::reports {

/// Why a metric holds a value or not.
enum class MetricStatus {
  ok,              ///< the value is the metric
  never_settled,   ///< settling/recovery: the last sample lies outside the band, so there is no
                   ///< time after which the signal stays inside it
  never_reached,   ///< rise time: the signal never reached 10 % or 90 % of the step
  flight_aborted,  ///< the flight diverged, crashed or its controller failed (or the trace holds a
                   ///< non-finite value): the trace is incomplete, no metric is measured on it
  not_applicable,  ///< the metric needs what this flight lacks: no fault onset, or no sample in
                   ///< its time window
};

/// Stable lower-case name of the status, as written in CSV and JSON ("ok", "never_settled", ...).
[[nodiscard]] std::string_view to_string(MetricStatus status) noexcept;

/// One metric: a value exactly when status == ok.
class Metric {
 public:
  /// No value: not_applicable.
  Metric() noexcept : Metric(MetricStatus::not_applicable, std::nullopt) {}
  /// A measured value (status ok).
  [[nodiscard]] static Metric of(double value) noexcept { return Metric(MetricStatus::ok, value); }
  /// No value, for the given reason; `status` must not be ok.
  [[nodiscard]] static Metric missing(MetricStatus status) noexcept { return Metric(status, std::nullopt); }

  [[nodiscard]] MetricStatus status() const noexcept { return status_; }
  [[nodiscard]] const std::optional<double>& value() const noexcept { return value_; }
  [[nodiscard]] bool ok() const noexcept { return status_ == MetricStatus::ok; }

 private:
  Metric(MetricStatus status, std::optional<double> value) noexcept : status_(status), value_(value) {}
  MetricStatus status_;
  std::optional<double> value_;
};

/// All metrics of one flight: one Metric member per line of QUADFAULT_FLIGHT_METRICS
/// (metric_list.hpp), named by its key. Each metric is defined where it is computed, in its own
/// file of reports/src/metrics/. The windows they use: "post-step" is t_k >= step_time_s;
/// "pre-fault" ends before fault_onset_s (t_k < fault_onset_s) when the fault comes after the step,
/// otherwise it is the whole post-step part; "post-fault" is t_k >= fault_onset_s; the "final
/// window" is [MetricSpec::window_start(t_end), MetricSpec::window_end(t_end)].
struct FlightMetrics {
  plant::FlightOutcome outcome = plant::FlightOutcome::completed;  ///< copied from the flight
  std::string message;                                             ///< copied from the flight
  double end_time_s = 0.0;                                         ///< t_end (0 without samples)
  int sample_count = 0;                                            ///< N

#define QUADFAULT_METRIC_MEMBER(key) Metric key;
  QUADFAULT_FLIGHT_METRICS(QUADFAULT_METRIC_MEMBER)
#undef QUADFAULT_METRIC_MEMBER
};

/// Sets m's impact metrics (impact_speed_mps, time_to_impact_s, counted from fault_onset_s) from a
/// crashed flight; leaves them as they are for any other outcome.
void measure_impact(const plant::FlightResult& flight, const std::optional<double>& fault_onset_s,
                    FlightMetrics& m);

/// Computes every metric of `flight` on spec.axis and spec.quantity(). Validates `spec` (throws
/// std::invalid_argument naming the field). A flight whose outcome is not completed, or whose trace
/// holds a non-finite measured value or reference on the axis, gets every metric as flight_aborted
/// but the impact metrics (measure_impact).
/// Outcomes are written in CSV and JSON as plant::to_string(outcome).
[[nodiscard]] FlightMetrics compute_metrics(const plant::FlightResult& flight, const faults::MetricSpec& spec);

}  // namespace quadfault::reports
