// Recovery time (s) from fault_onset_s: the settling time's rule applied to the post-fault samples
// and measured from the onset; 0 when the signal never leaves the band after the onset.
// not_applicable without a fault onset (or without post-fault samples).
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric recovery_time(const detail::MetricInput& in) {
  if (!in.spec.fault_onset_s) return Metric();
  return detail::settling_from(in, *in.spec.fault_onset_s, in.series.t_s.size());
}

}  // namespace

constinit const MetricDefinition metric_definitions::recovery_time_s{
    "Recovery (s)", 2, "s", "from the fault onset until it enters the band and stays there to the end", true,
    std::nullopt, MetricDefinition::Source::trace, &recovery_time};

}  // namespace quadfault::reports
