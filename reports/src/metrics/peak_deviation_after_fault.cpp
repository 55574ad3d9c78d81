// Peak deviation after the fault: max |d_k| over the post-fault samples (sample maximum), in m (or
// m/s for a velocity study) and in % of |S|. not_applicable without a fault onset or without a
// post-fault sample.
#include <cmath>

#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric peak_deviation(const detail::MetricInput& in) {
  const std::optional<double> peak = detail::peak_deviation_after_fault(in);
  return peak ? Metric::of(*peak) : Metric();
}

Metric peak_deviation_pct(const detail::MetricInput& in) {
  const std::optional<double> peak = detail::peak_deviation_after_fault(in);
  return peak ? Metric::of(*peak / std::abs(in.spec.step()) * 100.0) : Metric();
}

}  // namespace

constinit const MetricDefinition metric_definitions::peak_deviation_after_fault_m{
    "Peak dev. (m)", 4, "m", "largest \\|y - reference\\| from the fault onset on (position studies)", false,
    faults::MeasuredQuantity::position, MetricDefinition::Source::trace, &peak_deviation};
constinit const MetricDefinition metric_definitions::peak_deviation_after_fault_mps{
    "Peak dev. (m/s)", 4, "m/s", "the same for a velocity study", false, faults::MeasuredQuantity::velocity,
    MetricDefinition::Source::trace, &peak_deviation};
constinit const MetricDefinition metric_definitions::peak_deviation_after_fault_pct{
    "Peak dev. (%)", 1, "% of \\|step\\|", "the same in % of the step", true, std::nullopt,
    MetricDefinition::Source::trace, &peak_deviation_pct};

}  // namespace quadfault::reports
