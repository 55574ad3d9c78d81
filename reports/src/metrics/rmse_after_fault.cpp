// RMSE after the fault (m, or m/s for a velocity study): the RMSE of d over the post-fault samples
// [fault_onset_s, t_end]. not_applicable without a fault onset.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric rmse_after_fault(const detail::MetricInput& in) {
  if (!in.spec.fault_onset_s) return Metric();
  return detail::rms_deviation_from(in, *in.spec.fault_onset_s);
}

}  // namespace

constinit const MetricDefinition metric_definitions::rmse_after_fault_m{
    "RMSE after fault (m)", 4, "m", "RMS of y - reference from the fault onset on (position studies)", false,
    faults::MeasuredQuantity::position, MetricDefinition::Source::trace, &rmse_after_fault};
constinit const MetricDefinition metric_definitions::rmse_after_fault_mps{
    "RMSE after fault (m/s)", 4, "m/s", "the same for a velocity study", false, faults::MeasuredQuantity::velocity,
    MetricDefinition::Source::trace, &rmse_after_fault};

}  // namespace quadfault::reports
