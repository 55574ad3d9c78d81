// RMSE after the fault (m): the 3D RMSE over [fault onset, end]; not_applicable without a fault
// onset before the flight's end.
#include <algorithm>

#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric rmse_after_fault_3d(const detail::TrackingInput& in) {
  const std::optional<double>& onset_s = in.spec.fault_onset_s;
  if (!onset_s || *onset_s >= in.t_s.back()) return Metric();
  return detail::root_mean(in.t_s, in.d2_m2, std::max(*onset_s, in.t_s.front()));
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::rmse_after_fault_3d_m{
    "RMSE after fault (m)", 4, "m", "RMS of \\|d\\| from the first fault onset on", &rmse_after_fault_3d, nullptr};

}  // namespace quadfault::reports
