#include "metric_input.hpp"

#include <algorithm>
#include <cmath>

#include "../series.hpp"

namespace quadfault::reports::detail {

AxisSeries extract(const plant::FlightResult& flight, const faults::MetricSpec& spec) {
  AxisSeries s;
  const std::size_t n = flight.trace.size();
  s.t_s.reserve(n);
  s.e.reserve(n);
  s.d.reserve(n);
  s.progress.reserve(n);
  for (const plant::TraceSample& sample : flight.trace) {
    const double y = spec.measured(sample);
    s.t_s.push_back(sample.t_s);
    s.e.push_back(y - spec.target);
    s.d.push_back(y - spec.reference(sample));
    s.progress.push_back((y - spec.initial) / spec.step());
  }
  return s;
}

bool is_finite(const AxisSeries& s) noexcept {
  const auto finite = [](double v) { return std::isfinite(v); };
  return std::all_of(s.t_s.begin(), s.t_s.end(), finite) && std::all_of(s.e.begin(), s.e.end(), finite) &&
         std::all_of(s.d.begin(), s.d.end(), finite);
}

SampleRange pre_fault_samples(const MetricInput& in) noexcept {
  const std::vector<double>& t = in.series.t_s;
  const std::optional<double>& onset = in.spec.fault_onset_s;
  const std::size_t to =
      onset && *onset > in.spec.step_time_s ? first_at_or_after(t, *onset) : t.size();
  return {first_at_or_after(t, in.spec.step_time_s), to};
}

std::optional<double> final_window_average(const MetricInput& in, std::span<const double> f) {
  const std::span<const double> t = in.series.t_s;
  const double t_end_s = t.back();
  // The window ends at the last sample at or before window_end (samples after it are dropped).
  const auto n = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), in.spec.window_end(t_end_s)) - t.begin());
  return time_average(t.first(n), f.first(n), in.spec.window_start(t_end_s));
}

std::optional<double> final_window_mean_error(const MetricInput& in) {
  return final_window_average(in, in.series.e);
}

Metric settling_from(const MetricInput& in, double event_s, std::size_t to) {
  const std::size_t from = first_at_or_after(in.series.t_s, event_s);
  if (from >= to) return Metric::missing(MetricStatus::not_applicable);
  const std::optional<double> instant = settle_instant(in.series.t_s, in.series.e, from, to, in.spec.band());
  if (!instant) return Metric::missing(MetricStatus::never_settled);
  return Metric::of(*instant - event_s);
}

Metric rms_deviation_from(const MetricInput& in, double t0_s) {
  std::vector<double> d2(in.series.d.size());
  std::transform(in.series.d.begin(), in.series.d.end(), d2.begin(), [](double d) { return d * d; });
  const std::optional<double> mean = time_average(in.series.t_s, d2, t0_s);
  if (!mean) return Metric::missing(MetricStatus::not_applicable);
  return Metric::of(std::sqrt(*mean));
}

std::optional<double> peak_deviation_after_fault(const MetricInput& in) noexcept {
  if (!in.spec.fault_onset_s) return std::nullopt;
  const std::size_t from = first_at_or_after(in.series.t_s, *in.spec.fault_onset_s);
  if (from >= in.series.d.size()) return std::nullopt;
  double peak = 0.0;
  for (std::size_t k = from; k < in.series.d.size(); ++k) peak = std::max(peak, std::abs(in.series.d[k]));
  return peak;
}

}  // namespace quadfault::reports::detail
