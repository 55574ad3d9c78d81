#include "quadfault/reports/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "quadfault/reports/metric_columns.hpp"
#include "series.hpp"

namespace quadfault::reports {
namespace {

using detail::first_at_or_after;

/// The trace on one axis as plain arrays, with the errors of metrics.hpp's notation (e and d in the
/// spec's unit: m, or m/s for velocity).
struct AxisSeries {
  std::vector<double> t_s, e, d, progress;
};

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

bool trace_is_finite(const AxisSeries& s) {
  const auto finite = [](double v) { return std::isfinite(v); };
  return std::all_of(s.t_s.begin(), s.t_s.end(), finite) && std::all_of(s.e.begin(), s.e.end(), finite) &&
         std::all_of(s.d.begin(), s.d.end(), finite);
}

/// Settling into the band from event_s, staying there for samples [.., to).
Metric settling_from(const AxisSeries& s, double event_s, std::size_t to, double band) {
  const std::size_t from = first_at_or_after(s.t_s, event_s);
  if (from >= to) return Metric::missing(MetricStatus::not_applicable);
  const std::optional<double> instant = detail::settle_instant(s.t_s, s.e, from, to, band);
  if (!instant) return Metric::missing(MetricStatus::never_settled);
  return Metric::of(*instant - event_s);
}

std::vector<double> mapped(const std::vector<double>& v, double (*f)(double)) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), f);
  return out;
}

double square(double v) { return v * v; }
double absolute(double v) { return std::abs(v); }

Metric rms_from(const AxisSeries& s, double t0_s) {
  const std::vector<double> d2 = mapped(s.d, square);
  const std::optional<double> mean = detail::time_average(s.t_s, d2, t0_s);
  if (!mean) return Metric::missing(MetricStatus::not_applicable);
  return Metric::of(std::sqrt(*mean));
}

/// Settling, SSE, overshoot and rise time: the step-response part.
void measure_step(const AxisSeries& s, const faults::MetricSpec& spec, FlightMetrics& m) {
  const double step = spec.step();
  const double step_abs = std::abs(step);

  const double window_start_s = spec.window_start(s.t_s.back());
  // The window ends at the last sample at or before window_end (samples after it are dropped).
  const auto window_n = static_cast<std::size_t>(
      std::upper_bound(s.t_s.begin(), s.t_s.end(), spec.window_end(s.t_s.back())) - s.t_s.begin());
  const std::vector<double> abs_e = mapped(s.e, absolute);
  const std::optional<double> mean_abs =
      detail::time_average(std::span(s.t_s).first(window_n), std::span(abs_e).first(window_n), window_start_s);
  const std::optional<double> mean_signed =
      detail::time_average(std::span(s.t_s).first(window_n), std::span(s.e).first(window_n), window_start_s);
  m.sse_abs_pct = mean_abs ? Metric::of(*mean_abs / step_abs * 100.0) : Metric::missing(MetricStatus::not_applicable);
  m.sse_signed_pct = mean_signed ? Metric::of(*mean_signed / step * 100.0) : Metric::missing(MetricStatus::not_applicable);
  if (mean_signed) {
    std::vector<double> spread2(window_n);
    for (std::size_t k = 0; k < window_n; ++k) spread2[k] = square(s.e[k] - *mean_signed);
    const std::optional<double> variance =
        detail::time_average(std::span(s.t_s).first(window_n), std::span(spread2), window_start_s);
    m.vibration_m = variance ? Metric::of(std::sqrt(*variance)) : Metric::missing(MetricStatus::not_applicable);
  }

  const std::size_t from = first_at_or_after(s.t_s, spec.step_time_s);
  std::size_t to = s.t_s.size();
  if (spec.fault_onset_s && *spec.fault_onset_s > spec.step_time_s) to = first_at_or_after(s.t_s, *spec.fault_onset_s);
  if (from >= to) return;  // no pre-fault sample: settling, overshoot and rise stay not_applicable
  m.settling_time_s = settling_from(s, spec.step_time_s, to, spec.band());
  const double peak_progress = *std::max_element(s.progress.begin() + static_cast<std::ptrdiff_t>(from),
                                                 s.progress.begin() + static_cast<std::ptrdiff_t>(to));
  // e_k / S = progress_k - 1.
  m.overshoot_pct = Metric::of(std::max(0.0, peak_progress - 1.0) * 100.0);
  const std::optional<double> t10 = detail::first_reaching(s.t_s, s.progress, from, to, 0.1);
  const std::optional<double> t90 = detail::first_reaching(s.t_s, s.progress, from, to, 0.9);
  m.rise_time_s = (t10 && t90) ? Metric::of(*t90 - *t10) : Metric::missing(MetricStatus::never_reached);
}

/// Recovery, RMSE and peak deviation after the fault.
void measure_fault(const AxisSeries& s, const faults::MetricSpec& spec, FlightMetrics& m) {
  if (!spec.fault_onset_s) return;
  const double onset_s = *spec.fault_onset_s;
  m.recovery_time_s = settling_from(s, onset_s, s.t_s.size(), spec.band());
  m.rmse_after_fault_m = rms_from(s, onset_s);
  const std::size_t from = first_at_or_after(s.t_s, onset_s);
  if (from >= s.t_s.size()) return;
  double peak = 0.0;
  for (std::size_t k = from; k < s.d.size(); ++k) peak = std::max(peak, std::abs(s.d[k]));
  m.peak_deviation_after_fault_m = Metric::of(peak);
  m.peak_deviation_after_fault_pct = Metric::of(peak / std::abs(spec.step()) * 100.0);
}

void set_all(FlightMetrics& m, MetricStatus status) {
  for (const MetricColumn& c : kMetricColumns) m.*c.member = Metric::missing(status);
}

/// The metrics in the spec's unit, as (position member, velocity member).
constexpr std::pair<Metric FlightMetrics::*, Metric FlightMetrics::*> kUnitPairs[] = {
    {&FlightMetrics::vibration_m, &FlightMetrics::vibration_mps},
    {&FlightMetrics::rmse_m, &FlightMetrics::rmse_mps},
    {&FlightMetrics::rmse_after_fault_m, &FlightMetrics::rmse_after_fault_mps},
    {&FlightMetrics::peak_deviation_after_fault_m, &FlightMetrics::peak_deviation_after_fault_mps},
};

/// Measured into the _m members; a velocity study's values move to the _mps members, and the
/// other quantity's members say not_applicable.
void assign_units(const faults::MetricSpec& spec, FlightMetrics& m) {
  for (const auto& [position, velocity] : kUnitPairs) {
    if (spec.quantity() == faults::MeasuredQuantity::velocity) m.*velocity = m.*position;
    (spec.quantity() == faults::MeasuredQuantity::velocity ? m.*position : m.*velocity) = Metric();
  }
}

}  // namespace

std::string_view to_string(MetricStatus status) noexcept {
  switch (status) {
    case MetricStatus::ok: return "ok";
    case MetricStatus::never_settled: return "never_settled";
    case MetricStatus::never_reached: return "never_reached";
    case MetricStatus::flight_aborted: return "flight_aborted";
    case MetricStatus::not_applicable: return "not_applicable";
  }
  return "unknown";
}

void measure_impact(const plant::FlightResult& flight, const std::optional<double>& fault_onset_s,
                    FlightMetrics& m) {
  if (flight.outcome != plant::FlightOutcome::crashed || !flight.impact) return;
  m.time_to_impact_s = Metric::missing(MetricStatus::not_applicable);
  m.impact_speed_mps = Metric::of(flight.impact->speed_mps);
  if (fault_onset_s && flight.impact->t_s >= *fault_onset_s)
    m.time_to_impact_s = Metric::of(flight.impact->t_s - *fault_onset_s);
}

FlightMetrics compute_metrics(const plant::FlightResult& flight, const faults::MetricSpec& spec) {
  spec.validate_resolved();
  FlightMetrics m;
  m.outcome = flight.outcome;
  m.message = flight.message;
  m.end_time_s = flight.trace.empty() ? 0.0 : flight.trace.back().t_s;
  m.sample_count = static_cast<int>(flight.trace.size());
  const AxisSeries s = extract(flight, spec);
  if (flight.outcome != plant::FlightOutcome::completed || !trace_is_finite(s)) {
    set_all(m, MetricStatus::flight_aborted);
    assign_units(spec, m);
    measure_impact(flight, spec.fault_onset_s, m);
    return m;
  }
  if (s.t_s.empty()) return m;  // every metric stays not_applicable
  measure_step(s, spec, m);
  measure_fault(s, spec, m);
  m.rmse_m = rms_from(s, s.t_s.front());
  assign_units(spec, m);
  return m;
}

}  // namespace quadfault::reports
