// Rise time (s), 10-90 %: with progress p = (y - initial) / S, the first time p reaches 0.9 minus
// the first time it reaches 0.1, each linearly interpolated between the post-step samples around
// the crossing (the first post-step sample's time if it already is at the level), searched in the
// pre-fault window. never_reached if either level is not reached there; not_applicable when the
// window holds no sample.
#include "../series.hpp"
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric rise_time(const detail::MetricInput& in) {
  const auto [from, to] = detail::pre_fault_samples(in);
  if (from >= to) return Metric();
  const std::optional<double> t10 = detail::first_reaching(in.series.t_s, in.series.progress, from, to, 0.1);
  const std::optional<double> t90 = detail::first_reaching(in.series.t_s, in.series.progress, from, to, 0.9);
  return (t10 && t90) ? Metric::of(*t90 - *t10) : Metric::missing(MetricStatus::never_reached);
}

}  // namespace

constinit const MetricDefinition metric_definitions::rise_time_s{
    "Rise 10-90 (s)", 2, "s", "10 % to 90 % of the step, before the fault", false, std::nullopt,
    MetricDefinition::Source::trace, &rise_time};

}  // namespace quadfault::reports
