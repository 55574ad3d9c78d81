// Fault-induced path error (m): max_path_error_m of the flight minus that of its fault-free pair.
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric fault_delta_max_path_error(const detail::PairInput& in) {
  return detail::difference(in.faulty.max_path_error_m, in.fault_free.max_path_error_m);
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::fault_delta_max_path_error_m{
    "Fault dMax path (m)", 4, "m", "max_path_error_m minus that of the fault-free pair", nullptr,
    &fault_delta_max_path_error};

}  // namespace quadfault::reports
