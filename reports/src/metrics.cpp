#include "quadfault/reports/metrics.hpp"

#include "metrics/metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {

using Source = MetricDefinition::Source;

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
  // A crash metric reads only the flight and the onset it counts from.
  static const faults::MetricSpec kNoSpec{};
  static const detail::AxisSeries kNoSeries{};
  const detail::MetricInput in{flight, kNoSpec, kNoSeries, fault_onset_s};
  for (const MetricColumn& c : kMetricColumns)
    if (c.definition->source == Source::crash) m.*c.member = c.definition->compute(in);
}

FlightMetrics compute_metrics(const plant::FlightResult& flight, const faults::MetricSpec& spec) {
  spec.validate_resolved();
  FlightMetrics m;
  m.outcome = flight.outcome;
  m.message = flight.message;
  m.end_time_s = flight.trace.empty() ? 0.0 : flight.trace.back().t_s;
  m.sample_count = static_cast<int>(flight.trace.size());
  const detail::AxisSeries series = detail::extract(flight, spec);
  const bool aborted = flight.outcome != plant::FlightOutcome::completed || !detail::is_finite(series);
  const detail::MetricInput in{flight, spec, series, spec.fault_onset_s};
  for (const MetricColumn& c : kMetricColumns) {
    if (!c.definition->applies_to(spec.quantity())) continue;  // stays not_applicable
    if (aborted)
      m.*c.member = Metric::missing(MetricStatus::flight_aborted);
    else if (c.definition->source == Source::trace && !series.t_s.empty())
      m.*c.member = c.definition->compute(in);
  }
  if (aborted) measure_impact(flight, spec.fault_onset_s, m);
  return m;
}

}  // namespace quadfault::reports
