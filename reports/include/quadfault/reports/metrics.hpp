#pragma once
// Step-response and disturbance-rejection metrics of one flight (the numbers of the paper's
// Fig 7-14: settling into the 2 % bounds, steady-state error in % of the step).
//
// Notation. The trace holds samples (t_k, y_k, r_k), k = 0..N-1, in increasing time, where
// y_k = faults::MetricSpec::measured and r_k = faults::MetricSpec::reference of sample k: for the position quantity
// (the default) y_k = pos_m[axis] and r_k = ref_pos_m[axis]; for the velocity quantity (the
// speed-control study, Fig 8) y_k = vel_mps[axis] and, since the trace records no reference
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

#include "quadfault/plant/trace.hpp"
#include "quadfault/faults/metric_spec.hpp"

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

/// All metrics of one flight. Windows: "post-step" is t_k >= step_time_s; "pre-fault" ends before
/// fault_onset_s (t_k < fault_onset_s) when the fault comes after the step, otherwise it is the
/// whole post-step part; "post-fault" is t_k >= fault_onset_s.
struct FlightMetrics {
  plant::FlightOutcome outcome = plant::FlightOutcome::completed;  ///< copied from the flight
  std::string message;                                             ///< copied from the flight
  double end_time_s = 0.0;                                         ///< t_end (0 without samples)
  int sample_count = 0;                                            ///< N

  /// Settling time (s) from step_time_s, in the pre-fault window (a fault's effect is the recovery
  /// time's business): with j the last pre-fault post-step sample outside the band (|e_j| > B), the
  /// time t* in (t_j, t_{j+1}] where the linear interpolation of e crosses the band edge, minus
  /// step_time_s; 0 when every sample of the window is inside the band. never_settled when the last
  /// sample of the window is outside (the signal is not inside the band for good before the fault,
  /// or before the end); not_applicable when the window holds no sample.
  Metric settling_time_s;
  /// Recovery time (s) from fault_onset_s: the settling time rule applied to post-fault samples and
  /// measured from the onset; 0 when the signal never leaves the band after the onset.
  /// not_applicable without a fault onset (or without post-fault samples).
  Metric recovery_time_s;
  /// Steady-state error (% of |S|): the time average of |e| over the final window
  /// [MetricSpec::window_start(t_end), MetricSpec::window_end(t_end)], i.e. the scenario's window
  /// (slid back to end at t_end when the flight ends early), never before the step (trapezoid rule on
  /// the samples, the window's start interpolated), divided by |S|, times 100. not_applicable if the window is empty.
  Metric sse_abs_pct;
  /// Signed steady-state error (% of S): the time average of e over the same window divided by S
  /// (not |S|), times 100: negative = short of the target, positive = beyond it.
  Metric sse_signed_pct;
  /// Overshoot (% of |S|): max(0, max over pre-fault post-step samples of e_k / S) times 100;
  /// 0 when the response never passes the target. Sample maxima, no interpolation.
  Metric overshoot_pct;
  /// Rise time (s), 10-90 %: with progress p = (y - initial) / S, the first time p reaches 0.9
  /// minus the first time it reaches 0.1, each linearly interpolated between the post-step samples
  /// around the crossing (the first post-step sample's time if it already is at the level), searched
  /// in the pre-fault window. never_reached if either level is not reached there.
  Metric rise_time_s;
  /// Vibration (m): the RMS of e about its mean over the steady-state error's window, sqrt of the
  /// time average of (e - ebar)^2 with ebar the time average of e there (trapezoid rule): how much
  /// the response moves about where it sits (the paper's "less vibration", Fig 14).
  /// not_applicable as sse_abs_pct.
  Metric vibration_m;
  Metric vibration_mps;  ///< the same for a velocity study (m/s)
  /// RMSE (m) of the tracking error d over the whole trace: sqrt of the time average of d^2
  /// (trapezoid rule). not_applicable with fewer than two samples.
  Metric rmse_m;
  Metric rmse_mps;  ///< the same for a velocity study (m/s)
  /// RMSE (m) of d over the post-fault samples [fault_onset_s, t_end]. not_applicable without fault.
  Metric rmse_after_fault_m;
  Metric rmse_after_fault_mps;  ///< the same for a velocity study (m/s)
  /// Peak deviation (m) after the fault: max |d_k| over post-fault samples (sample maximum).
  Metric peak_deviation_after_fault_m;
  Metric peak_deviation_after_fault_mps;  ///< the same for a velocity study (m/s)
  /// The same peak deviation in % of |S|.
  Metric peak_deviation_after_fault_pct;
  /// Impact speed (m/s): the descent speed at the ground contact that crashed the flight
  /// (plant::Impact::speed_mps); not_applicable for a completed flight, flight_aborted for one
  /// that diverged or failed.
  Metric impact_speed_mps;
  /// Time to impact (s): the impact's time minus fault_onset_s (the first fault onset after the
  /// step); not_applicable for a crash without one, otherwise as impact_speed_mps.
  Metric time_to_impact_s;
};

/// Sets m's impact metrics from a crashed flight (see FlightMetrics::impact_speed_mps,
/// time_to_impact_s); leaves them as they are for any other outcome.
void measure_impact(const plant::FlightResult& flight, const std::optional<double>& fault_onset_s,
                    FlightMetrics& m);

/// Computes every metric of `flight` on spec.axis and spec.quantity(). Validates `spec` (throws
/// std::invalid_argument naming the field). A flight whose outcome is not completed, or whose trace
/// holds a non-finite measured value or reference on the axis, gets every metric as flight_aborted
/// but the impact metrics (measure_impact).
/// Outcomes are written in CSV and JSON as plant::to_string(outcome).
[[nodiscard]] FlightMetrics compute_metrics(const plant::FlightResult& flight, const faults::MetricSpec& spec);

}  // namespace quadfault::reports
