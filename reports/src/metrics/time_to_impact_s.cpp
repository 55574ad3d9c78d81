// Time to impact (s): the impact's time minus the fault onset it counts from (measure_impact's
// fault_onset_s: the spec's fault onset in compute_metrics, the first fault's onset in a matrix
// cell). A crash metric as impact_speed_mps; not_applicable for a crash without a fault onset at or
// before the impact.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric time_to_impact(const detail::MetricInput& in) {
  const double impact_s = in.flight.impact->t_s;
  if (!in.impact_onset_s || impact_s < *in.impact_onset_s) return Metric();
  return Metric::of(impact_s - *in.impact_onset_s);
}

}  // namespace

constinit const MetricDefinition metric_definitions::time_to_impact_s{
    "Time to impact (s)", 2, "s", "a crashed flight's impact time minus the first fault's onset", false,
    std::nullopt, MetricDefinition::Source::crash, &time_to_impact};

}  // namespace quadfault::reports
