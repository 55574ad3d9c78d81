// Mean path error (m): the time average of the distance from pos_k to the reference's path (the
// polyline through every ref_pos_j of the flight), not to the point of the same instant: a vehicle
// late on the path has tracking error but no path error.
#include "../series.hpp"
#include "quadfault/reports/tracking_metrics.hpp"
#include "tracking_input.hpp"

namespace quadfault::reports {
namespace {

Metric mean_path_error(const detail::TrackingInput& in) {
  const std::optional<double> mean = detail::time_average(in.t_s, in.path_error_m, in.t_s.front());
  return mean ? Metric::of(*mean) : Metric();
}

}  // namespace

constinit const TrackingMetricDefinition tracking_metric_definitions::mean_path_error_m{
    "Mean path err. (m)", 4, "m", "time average of the distance to the reference's path (the polyline of every recorded reference point)",
    &mean_path_error, nullptr};

}  // namespace quadfault::reports
