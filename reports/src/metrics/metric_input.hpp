#pragma once
// What a metric's computation reads (internal to quadfault_reports): the flight, its judging spec
// and the trace on the spec's axis as plain arrays, in metrics.hpp's notation, plus the windows
// several metrics share.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "quadfault/faults/metric_spec.hpp"
#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports::detail {

/// The trace on one axis: t_k, e_k = y_k - T, d_k = y_k - r_k and the progress
/// p_k = (y_k - initial) / S, in the spec's unit (m, or m/s for velocity).
struct AxisSeries {
  std::vector<double> t_s, e, d, progress;
};

[[nodiscard]] AxisSeries extract(const plant::FlightResult& flight, const faults::MetricSpec& spec);
[[nodiscard]] bool is_finite(const AxisSeries& s) noexcept;

struct MetricInput {
  const plant::FlightResult& flight;
  const faults::MetricSpec& spec;
  const AxisSeries& series;               ///< never empty for a trace metric
  std::optional<double> impact_onset_s;   ///< what the time to impact counts from (crash metrics)
};

/// Samples [from, to) of the pre-fault post-step window; from >= to when it holds none.
struct SampleRange {
  std::size_t from, to;
};
[[nodiscard]] SampleRange pre_fault_samples(const MetricInput& in) noexcept;

/// Time average of f (one value per sample) over the final window: the samples up to the last one
/// at or before window_end(t_end), from window_start(t_end) (interpolated). nullopt when empty.
[[nodiscard]] std::optional<double> final_window_average(const MetricInput& in, std::span<const double> f);
/// The time average of e over the final window.
[[nodiscard]] std::optional<double> final_window_mean_error(const MetricInput& in);

/// The settling rule: the time from event_s after which |e| stays within the band for samples up
/// to `to` (series.hpp's settle_instant). not_applicable when no sample lies in [event_s, to),
/// never_settled when sample to-1 is outside the band.
[[nodiscard]] Metric settling_from(const MetricInput& in, double event_s, std::size_t to);
/// sqrt of the time average of d^2 over [t0_s, t_end]; not_applicable when that is empty.
[[nodiscard]] Metric rms_deviation_from(const MetricInput& in, double t0_s);
/// max |d_k| over the post-fault samples; nullopt without a fault onset or post-fault sample.
[[nodiscard]] std::optional<double> peak_deviation_after_fault(const MetricInput& in) noexcept;

}  // namespace quadfault::reports::detail
