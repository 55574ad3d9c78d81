// Fault-induced RMSE (m): rmse_3d_m of the flight minus that of its fault-free pair.
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric fault_delta_rmse_3d(const detail::PairInput& in) {
  return detail::difference(in.faulty.rmse_3d_m, in.fault_free.rmse_3d_m);
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::fault_delta_rmse_3d_m{
    "Fault dRMSE (m)", 4, "m", "rmse_3d_m minus that of the fault-free pair", nullptr, &fault_delta_rmse_3d};

}  // namespace quadfault::reports
